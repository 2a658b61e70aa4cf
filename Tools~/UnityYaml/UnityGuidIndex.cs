using System;
using System.Collections.Generic;
using System.IO;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Readers.UnityMaterial;

namespace MaterialConverter.UnityYaml
{
    /// <summary>
    /// GUID -> asset for one project folder, from every .meta file below it (each begins "fileFormatVersion: 2" then "guid: ...").
    /// Built once per folder; Library, Temp, Logs, obj and hidden folders are skipped, and the scan is bounded in depth and count.
    /// </summary>
    public sealed class UnityGuidIndex
    {
        private static readonly HashSet<string> s_Skipped = new HashSet<string>(StringComparer.OrdinalIgnoreCase)
        {
            "Library", "Temp", "Logs", "obj", "UserSettings", "node_modules", "Build", "Builds",
        };

        private readonly Dictionary<string, string> m_MetaByGuid = new Dictionary<string, string>(StringComparer.OrdinalIgnoreCase);

        private UnityGuidIndex(string root)
        {
            Root = root;
        }

        public string Root { get; }
        public int Count => m_MetaByGuid.Count;
        public bool Truncated { get; private set; }

        public static UnityGuidIndex Build(string root, int maxMetaFiles)
        {
            var index = new UnityGuidIndex(root);
            index.Scan(root, 0, maxMetaFiles);
            return index;
        }

        /// <summary>The .meta file declaring <paramref name="guid"/>, or null.</summary>
        public string? MetaOf(string guid) => m_MetaByGuid.TryGetValue(guid, out var meta) ? meta : null;

        /// <summary>The asset path relative to the root, with '/' separators (Unity's own form).</summary>
        public string Relative(string path)
        {
            var full = Path.GetFullPath(path);
            var root = Root.TrimEnd(Path.DirectorySeparatorChar) + Path.DirectorySeparatorChar;
            return (full.StartsWith(root, StringComparison.Ordinal) ? full.Substring(root.Length) : full).Replace(Path.DirectorySeparatorChar, '/');
        }

        private void Scan(string folder, int depth, int max)
        {
            if (depth > 32 || Truncated) return;
            IEnumerable<string> files, folders;
            try
            {
                files = Directory.EnumerateFiles(folder, "*.meta");
                folders = Directory.EnumerateDirectories(folder);
                foreach (var meta in files)
                {
                    if (m_MetaByGuid.Count >= max)
                    {
                        Truncated = true;
                        return;
                    }
                    var guid = ReadGuid(meta);
                    if (guid != null && !m_MetaByGuid.ContainsKey(guid)) m_MetaByGuid[guid] = meta;
                }
                foreach (var sub in folders)
                {
                    var name = Path.GetFileName(sub);
                    if (name.StartsWith(".", StringComparison.Ordinal) || s_Skipped.Contains(name)) continue;
                    Scan(sub, depth + 1, max);
                }
            }
            catch (Exception e) when (e is IOException || e is UnauthorizedAccessException)
            {
                // An unreadable folder holds no usable .meta; the GUIDs it would have resolved are reported as not found.
            }
        }

        /// <summary>The guid line among the first lines of a .meta (Unity writes it second).</summary>
        private static string? ReadGuid(string meta)
        {
            try
            {
                using (var reader = new StreamReader(meta))
                {
                    for (var i = 0; i < 8; i++)
                    {
                        var line = reader.ReadLine();
                        if (line == null) return null;
                        if (line.StartsWith("guid:", StringComparison.Ordinal)) return line.Substring(5).Trim();
                    }
                }
            }
            catch (Exception e) when (e is IOException || e is UnauthorizedAccessException)
            {
                return null;
            }
            return null;
        }

        internal void ReportTruncation(DiagnosticBag diagnostics, int max)
        {
            if (!Truncated) return;
            diagnostics.Add(Severity.Info, UnityMaterialCodes.IndexTruncated, new SourceLocation(Root),
                "The scan of " + Root + " stopped after " + max + " .meta files.", "GUIDs beyond it are reported as not found; give a narrower --project");
        }
    }
}

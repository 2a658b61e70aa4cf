using System;
using System.Collections.Generic;
using System.IO;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.IO;
using MaterialConverter.Pipeline;
using Newtonsoft.Json;
using Newtonsoft.Json.Linq;

namespace MaterialConverter.Cli
{
    /// <summary>
    /// matconv's side of the converter's one manifest (<see cref="ConversionManifest"/>, as the editor keeps it), saved as
    /// <c>.matconv-manifest.json</c> in the output folder: what matconv wrote there, with each file's SHA-256. A file may be
    /// replaced only when matconv wrote it and it is unchanged since; anything else — a user's file, or ours edited by
    /// hand — is left alone unless the user passes --force. Every write goes to a temporary file renamed over the target,
    /// so a crash or cancel never leaves a partial file. Outputs are not flushed to the disk one by one (a run writes
    /// thousands, and each flush costs more than the write; a run draws them again); the manifest, which vouches for them,
    /// is: after a power cut a lost output reads as edited and is refused, with its reason, until a run with --force. Thread-safe: swatch files are written from the threads that draw them.
    /// </summary>
    public sealed class OutputManifest
    {
        public const string FileName = ".matconv-manifest.json";

        private readonly string m_Root;
        private readonly ConversionManifest m_Manifest;
        /// <summary>What this run wrote or found already written, so the stale files of earlier runs can be told apart.</summary>
        private readonly HashSet<string> m_Written = new HashSet<string>(StringComparer.Ordinal);

        private OutputManifest(string root, ConversionManifest manifest)
        {
            m_Root = root;
            m_Manifest = manifest;
        }

        /// <summary>What an unreadable manifest was (then every existing file counts as the user's), or null.</summary>
        public string? ReadProblem => m_Manifest.ReadProblem;

        public static OutputManifest Load(string root)
        {
            var path = Path.Combine(root, FileName);
            if (!File.Exists(path)) return new OutputManifest(root, new ConversionManifest());
            var text = File.ReadAllText(path);
            return new OutputManifest(root, Legacy(text) ?? ConversionManifest.FromJson(text));
        }

        /// <summary>
        /// A manifest in the format matconv wrote before it shared the editor's (an object of path to hash), or null when the
        /// text is not one: its files stay matconv's, so a new version does not refuse to replace its own output.
        /// </summary>
        private static ConversionManifest? Legacy(string text)
        {
            JObject old;
            try
            {
                old = JObject.Parse(text);
            }
            catch (JsonException)
            {
                return null;
            }
            if (old.Count == 0 || old.ContainsKey("Schema") || old.ContainsKey("Entries")) return null;
            var manifest = new ConversionManifest();
            foreach (var pair in old)
            {
                if (pair.Value?.Type != JTokenType.String) return null;
                manifest.Record(new ManifestEntry { Path = pair.Key, Kind = KindOf(pair.Key), Hash = (string)pair.Value! });
            }
            return manifest;
        }

        /// <summary>
        /// Writes <paramref name="bytes"/> at <paramref name="relative"/> (forward slashes) and records it, for the material
        /// <paramref name="material"/> of <paramref name="source"/> when it is one's graph; returns why not, or null. Bytes equal
        /// to the file's are not written again.
        /// </summary>
        public Diagnostic? Write(string relative, byte[] bytes, bool force, string source = "", string material = "")
        {
            var target = TargetOf(relative, out var outside);
            if (outside != null) return outside;
            try
            {
                var hash = ContentHash.Of(bytes);
                var refused = Classify(relative, target, hash, force, out var action);
                if (refused != null) return refused;
                if (action != WriteAction.Unchanged)
                {
                    Directory.CreateDirectory(Path.GetDirectoryName(target)!);
                    AtomicFile.Write(target, bytes, false);
                }
                Record(relative, hash, source, material);
                return null;
            }
            catch (Exception e) when (e is IOException || e is UnauthorizedAccessException)
            {
                return WriteFailed(target, e);
            }
        }

        /// <summary>
        /// <see cref="Write(string, byte[], bool, string, string)"/> for an output too large to hold as bytes (report.json of a
        /// large run): <paramref name="write"/> streams it into a temporary file beside the target, which then replaces the
        /// target under the same rules, or is dropped when the target already holds the same bytes or may not be replaced.
        /// </summary>
        public Diagnostic? Write(string relative, Action<Stream> write, bool force)
        {
            var target = TargetOf(relative, out var outside);
            if (outside != null) return outside;
            var temporary = Path.Combine(Path.GetDirectoryName(target)!, "." + Path.GetFileName(target) + "." + Guid.NewGuid().ToString("N") + ".tmp");
            try
            {
                Directory.CreateDirectory(Path.GetDirectoryName(target)!);
                using (var file = new FileStream(temporary, FileMode.CreateNew, FileAccess.ReadWrite, FileShare.None))
                {
                    write(file);
                    file.Flush(false);
                }
                string hash;
                using (var file = File.OpenRead(temporary)) hash = ContentHash.Of(file);
                var refused = Classify(relative, target, hash, force, out var action);
                if (refused != null) return refused;
                if (action != WriteAction.Unchanged) File.Move(temporary, target, true);
                Record(relative, hash, "", "");
                return null;
            }
            catch (Exception e) when (e is IOException || e is UnauthorizedAccessException)
            {
                return WriteFailed(target, e);
            }
            finally
            {
                if (File.Exists(temporary)) File.Delete(temporary);
            }
        }

        /// <summary>The full path of <paramref name="relative"/> inside the output folder; <paramref name="outside"/> says when it would leave it.</summary>
        private string TargetOf(string relative, out Diagnostic? outside)
        {
            var target = Path.GetFullPath(Path.Combine(m_Root, relative));
            outside = target.StartsWith(Path.GetFullPath(m_Root) + Path.DirectorySeparatorChar, StringComparison.Ordinal) ? null
                : new Diagnostic(Severity.Error, ConversionCodes.OutputFailed, new SourceLocation(relative), "the output path leaves the output folder", "not written");
            return target;
        }

        /// <summary>What writing <paramref name="hash"/> at the target does, noted as written this run; the refusal of a file the user edited or matconv did not write, unless forced.</summary>
        private Diagnostic? Classify(string relative, string target, string hash, bool force, out WriteAction action)
        {
            var current = File.Exists(target) ? HashOf(target) : null;
            lock (m_Manifest)
            {
                action = m_Manifest.Classify(relative, current, hash);
                m_Written.Add(relative);
            }
            if (force || (action != WriteAction.SkipEdited && action != WriteAction.SkipForeign)) return null;
            return new Diagnostic(Severity.Error, ConversionCodes.OutputExists, new SourceLocation(target),
                action == WriteAction.SkipEdited ? "the file was edited since matconv wrote it" : "the file exists and matconv did not write it",
                "left it unchanged; pass --force to overwrite");
        }

        private void Record(string relative, string hash, string source, string material)
        {
            var entry = new ManifestEntry
            {
                Path = relative,
                Kind = KindOf(relative),
                Source = source,
                Material = material,
                Hash = hash,
                WrittenUtc = DateTime.UtcNow.ToString("o", System.Globalization.CultureInfo.InvariantCulture),
            };
            lock (m_Manifest) m_Manifest.Record(entry);
        }

        private static Diagnostic WriteFailed(string target, Exception e)
            => new Diagnostic(Severity.Error, ConversionCodes.OutputFailed, new SourceLocation(target), "could not write: " + e.Message, "any previous file is unchanged");

        private static string HashOf(string path)
        {
            using var file = File.OpenRead(path);
            return ContentHash.Of(file);
        }

        /// <summary>
        /// Deletes the files below <paramref name="folder"/> (relative, forward slashes) that matconv wrote on an earlier run
        /// and not on this one (a report's old swatches and pages), when they are unchanged since; others are left alone.
        /// </summary>
        public void RemoveStale(string folder)
        {
            var prefix = folder.TrimEnd('/') + "/";
            var stale = new List<ManifestEntry>();
            lock (m_Manifest)
                foreach (var entry in m_Manifest.Entries)
                    if (entry.Path.StartsWith(prefix, StringComparison.Ordinal) && !m_Written.Contains(entry.Path)) stale.Add(entry);
            foreach (var entry in stale)
            {
                var target = Path.Combine(m_Root, entry.Path);
                try
                {
                    if (File.Exists(target))
                    {
                        lock (m_Manifest)
                            if (m_Manifest.Classify(entry.Path, ContentHash.Of(File.ReadAllBytes(target)), null) == WriteAction.SkipEdited) continue;
                        File.Delete(target);
                    }
                    lock (m_Manifest) m_Manifest.Forget(entry.Path);
                }
                catch (Exception e) when (e is IOException || e is UnauthorizedAccessException)
                {
                    // Left for the next run; the manifest still vouches for it.
                }
            }
        }

        /// <summary>Saves the manifest itself; returns why not, or null.</summary>
        public Diagnostic? Save()
        {
            var path = Path.Combine(m_Root, FileName);
            try
            {
                string json;
                lock (m_Manifest) json = m_Manifest.ToJson();
                AtomicFile.Write(path, System.Text.Encoding.UTF8.GetBytes(json));
                return null;
            }
            catch (Exception e) when (e is IOException || e is UnauthorizedAccessException)
            {
                return new Diagnostic(Severity.Error, ConversionCodes.OutputFailed, new SourceLocation(path), "could not write the manifest: " + e.Message, null);
            }
        }

        private static OutputKind KindOf(string relative) => relative.EndsWith(".ocs", StringComparison.OrdinalIgnoreCase) ? OutputKind.Ocs : OutputKind.Report;
    }
}

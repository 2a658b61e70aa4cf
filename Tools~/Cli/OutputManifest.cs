using System;
using System.Collections.Generic;
using System.IO;
using System.Security.Cryptography;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.IO;
using MaterialConverter.Pipeline;
using Newtonsoft.Json;

namespace MaterialConverter.Cli
{
    /// <summary>
    /// What matconv wrote into an output folder, with each file's SHA-256 (<c>.matconv-manifest.json</c>). A file may be
    /// replaced only when matconv wrote it and it is unchanged since; anything else — a user's file, or ours edited by
    /// hand — is left alone unless the user passes --force. Every write goes to a temporary file renamed over the target,
    /// so a crash or cancel never leaves a partial file; a file matconv wrote that already holds the same bytes is left as
    /// it is (a re-run writes nothing new). Thread-safe: swatch files are written from the threads that draw them.
    /// </summary>
    public sealed class OutputManifest
    {
        public const string FileName = ".matconv-manifest.json";

        private readonly string m_Root;
        private readonly SortedDictionary<string, string> m_Hashes;
        /// <summary>What this run wrote or found already written, so stale files of earlier runs can be told apart.</summary>
        private readonly HashSet<string> m_Written = new HashSet<string>(StringComparer.Ordinal);

        private OutputManifest(string root, SortedDictionary<string, string> hashes)
        {
            m_Root = root;
            m_Hashes = hashes;
        }

        public static OutputManifest Load(string root)
        {
            var path = Path.Combine(root, FileName);
            var hashes = new SortedDictionary<string, string>(StringComparer.Ordinal);
            if (!File.Exists(path)) return new OutputManifest(root, hashes);
            try
            {
                var read = JsonConvert.DeserializeObject<Dictionary<string, string>>(File.ReadAllText(path));
                if (read != null) foreach (var pair in read) hashes[pair.Key] = pair.Value;
            }
            catch (JsonException)
            {
                // An unreadable manifest vouches for nothing: every existing file counts as the user's.
            }
            return new OutputManifest(root, hashes);
        }

        /// <summary>Writes <paramref name="bytes"/> at <paramref name="relative"/> (forward slashes) and records it; returns why not, or null.</summary>
        public Diagnostic? Write(string relative, byte[] bytes, bool force)
        {
            var target = Path.GetFullPath(Path.Combine(m_Root, relative));
            if (!target.StartsWith(Path.GetFullPath(m_Root) + Path.DirectorySeparatorChar, StringComparison.Ordinal))
                return new Diagnostic(Severity.Error, ConversionCodes.OutputFailed, new SourceLocation(relative), "the output path leaves the output folder", "not written");
            var hash = Hash(bytes);
            string? recorded;
            lock (m_Hashes)
            {
                m_Hashes.TryGetValue(relative, out recorded);
                m_Written.Add(relative);
            }
            try
            {
                if (File.Exists(target))
                {
                    var current = Hash(File.ReadAllBytes(target));
                    var mine = recorded == current;
                    if (mine && current == hash) return null;
                    if (!mine && !force)
                        return new Diagnostic(Severity.Error, ConversionCodes.OutputExists, new SourceLocation(target),
                            recorded != null ? "the file was edited since matconv wrote it" : "the file exists and matconv did not write it",
                            "left it unchanged; pass --force to overwrite");
                }
                Directory.CreateDirectory(Path.GetDirectoryName(target)!);
                AtomicFile.Write(target, bytes);
                lock (m_Hashes) m_Hashes[relative] = hash;
                return null;
            }
            catch (Exception e) when (e is IOException || e is UnauthorizedAccessException)
            {
                return new Diagnostic(Severity.Error, ConversionCodes.OutputFailed, new SourceLocation(target), "could not write: " + e.Message, "any previous file is unchanged");
            }
        }

        /// <summary>
        /// Deletes the files below <paramref name="folder"/> (relative, forward slashes) that matconv wrote on an earlier run
        /// and not on this one (a report's old swatches and pages), when they are unchanged since; others are left.
        /// </summary>
        public void RemoveStale(string folder)
        {
            var prefix = folder.TrimEnd('/') + "/";
            List<KeyValuePair<string, string>> stale;
            lock (m_Hashes)
            {
                stale = new List<KeyValuePair<string, string>>();
                foreach (var pair in m_Hashes)
                    if (pair.Key.StartsWith(prefix, StringComparison.Ordinal) && !m_Written.Contains(pair.Key)) stale.Add(pair);
            }
            foreach (var pair in stale)
            {
                var target = Path.Combine(m_Root, pair.Key);
                try
                {
                    if (File.Exists(target) && Hash(File.ReadAllBytes(target)) != pair.Value) continue;
                    File.Delete(target);
                    lock (m_Hashes) m_Hashes.Remove(pair.Key);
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
                string text;
                lock (m_Hashes) text = JsonConvert.SerializeObject(m_Hashes, Formatting.Indented) + "\n";
                AtomicFile.Write(path, System.Text.Encoding.UTF8.GetBytes(text));
                return null;
            }
            catch (Exception e) when (e is IOException || e is UnauthorizedAccessException)
            {
                return new Diagnostic(Severity.Error, ConversionCodes.OutputFailed, new SourceLocation(path), "could not write the manifest: " + e.Message, null);
            }
        }

        private static string Hash(byte[] bytes) => Convert.ToHexString(SHA256.HashData(bytes)).ToLowerInvariant();
    }
}

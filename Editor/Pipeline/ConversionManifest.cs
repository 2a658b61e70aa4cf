using System;
using System.Collections.Generic;
using Newtonsoft.Json;
using Newtonsoft.Json.Converters;

namespace MaterialConverter.Pipeline
{
    /// <summary>
    /// Every file the converter wrote, keyed by path relative to the project (Unity) or the output folder (matconv), without
    /// regard to case (as Unity's asset paths, and as the file systems of Windows and macOS; the output names the converter
    /// chooses are unique that way too), saved as JSON. The one record both hosts keep. It is what makes "never lose a user's work" checkable: an existing output whose hash is not
    /// the recorded one was edited by hand; an existing file with no record was never ours. An unreadable manifest vouches
    /// for nothing, so every existing file then counts as the user's.
    /// </summary>
    public sealed class ConversionManifest
    {
        public const int SchemaVersion = 1;

        private static readonly JsonSerializerSettings s_Json = new JsonSerializerSettings
        {
            Converters = { new StringEnumConverter() },
            NullValueHandling = NullValueHandling.Ignore,
            Formatting = Formatting.Indented,
        };

        private readonly SortedDictionary<string, ManifestEntry> m_Entries = new SortedDictionary<string, ManifestEntry>(StringComparer.OrdinalIgnoreCase);

        /// <summary>Entries in path order.</summary>
        public IEnumerable<ManifestEntry> Entries => m_Entries.Values;
        public int Count => m_Entries.Count;
        /// <summary>Why the text <see cref="FromJson"/> was given could not be read, or null when it was read (or there was none).</summary>
        public string? ReadProblem { get; private set; }

        public ManifestEntry? Find(string path) => m_Entries.TryGetValue(path, out var entry) ? entry : null;

        public void Record(ManifestEntry entry) => m_Entries[entry.Path] = entry;

        /// <summary>Drops the entry for <paramref name="path"/> (a file deleted as stale); true when there was one.</summary>
        public bool Forget(string path) => m_Entries.Remove(path);

        /// <summary>
        /// What a file at <paramref name="path"/> is to the converter, given its current hash (null when it does not exist):
        /// missing, ours and untouched, ours but edited, or someone else's. For a PBR Override material holding an Octane graph,
        /// <paramref name="currentGraphHash"/> (that graph, when it can be read) decides instead of the file's hash: it is ours
        /// only if it is the one Apply recorded storing, and Octane for Unity rewrites such a material's own properties (its
        /// preview texture) whenever it renders, which is no edit.
        /// </summary>
        public WriteAction Classify(string path, string? currentHash, string? newHash, string? currentGraphHash = null)
        {
            if (currentHash == null) return WriteAction.Create;
            var entry = Find(path);
            if (entry == null) return WriteAction.SkipForeign;
            if (currentGraphHash != null)
                return entry.GraphHash != null && SameHash(entry.GraphHash, currentGraphHash) ? WriteAction.Update : WriteAction.SkipEdited;
            if (!SameHash(entry.Hash, currentHash)) return WriteAction.SkipEdited;
            return newHash != null && string.Equals(newHash, currentHash, StringComparison.OrdinalIgnoreCase) ? WriteAction.Unchanged : WriteAction.Update;
        }

        /// <summary>True when the material at <paramref name="path"/> holds a graph other than the one Apply stored there (or one where it stored none).</summary>
        public bool IsGraphEdited(string path, string? currentGraphHash)
        {
            var entry = Find(path);
            return entry != null && currentGraphHash != null && (entry.GraphHash == null || !SameHash(entry.GraphHash, currentGraphHash));
        }

        private static bool SameHash(string a, string b) => string.Equals(a, b, StringComparison.OrdinalIgnoreCase);

        public string ToJson()
        {
            var file = new ManifestFile { Schema = SchemaVersion, Entries = new List<ManifestEntry>(m_Entries.Values) };
            return JsonConvert.SerializeObject(file, s_Json) + "\n";
        }

        /// <summary>Reads manifest JSON; text that is not a manifest yields an empty manifest with <see cref="ReadProblem"/> set.</summary>
        public static ConversionManifest FromJson(string? json)
        {
            var manifest = new ConversionManifest();
            if (string.IsNullOrWhiteSpace(json)) return manifest;
            try
            {
                var file = JsonConvert.DeserializeObject<ManifestFile>(json!, s_Json);
                if (file == null || file.Entries == null) throw new JsonSerializationException("no entries");
                foreach (var entry in file.Entries)
                    if (entry != null && entry.Path.Length > 0) manifest.Record(entry);
            }
            catch (JsonException e)
            {
                manifest.m_Entries.Clear();
                manifest.ReadProblem = "the conversion manifest could not be read (" + e.Message + "); every existing output counts as the user's";
            }
            return manifest;
        }

        private sealed class ManifestFile
        {
            public int Schema { get; set; }
            public List<ManifestEntry>? Entries { get; set; }
        }
    }
}

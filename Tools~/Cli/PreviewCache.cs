using System;
using System.Collections.Concurrent;
using System.Collections.Generic;
using System.IO;
using System.Reflection;
using System.Text;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Options;
using MaterialConverter.Pipeline;
using MaterialConverter.Preview;
using Newtonsoft.Json;
using Newtonsoft.Json.Linq;

namespace MaterialConverter.Cli
{
    /// <summary>
    /// What matconv's previews computed, kept between runs (<c>.matconv-cache/</c> in the output folder unless
    /// <c>--cache DIR</c> moves it or <c>--no-cache</c> turns it off): per material its preview (both swatches as PNG, their
    /// difference, notes and diagnostics), so a re-run over unchanged inputs draws nothing. Conversion itself always runs
    /// again: it is cheap, and it says which texture files each material resolves to today.
    /// <para>
    /// An entry is found by a key over everything the preview depends on: this build of matconv (the identity of every
    /// assembly that reads, converts, decodes or draws), the options (all of them, overrides included) and the swatch
    /// settings, the bytes of the source file and of the file that defines the material, the material's place and name,
    /// and every texture it names as written and as resolved. The entry then lists each image the preview loaded with the
    /// SHA-256 of its bytes (or that it was missing), and is used only while every one still matches: a texture edited,
    /// added or removed makes it a miss. Entries are written beside each other as files, atomically; one that cannot be
    /// read is a miss. Nothing in it is ever trusted over the inputs, so deleting the folder only costs time.
    /// </para>
    /// Thread-safe.
    /// </summary>
    public sealed class PreviewCache
    {
        public const string DefaultFolder = ".matconv-cache";
        /// <summary>Bumped whenever what an entry holds or how its key is made changes.</summary>
        public const int FormatVersion = 1;

        private static readonly string s_Build = BuildIdentity();
        private readonly string m_Folder;
        private readonly string m_Settings;
        private readonly ConcurrentDictionary<string, string> m_FileHashes = new ConcurrentDictionary<string, string>(StringComparer.Ordinal);

        public PreviewCache(string folder, ConversionOptions options, PreviewSettings settings)
        {
            m_Folder = folder;
            m_Settings = s_Build + "\n" + options.ToJson() + "\nswatch " + settings.Swatch.Width + "x" + settings.Swatch.Height
                + " threshold " + settings.ReviewThreshold.ToString("R", System.Globalization.CultureInfo.InvariantCulture);
        }

        public string Folder => m_Folder;
        /// <summary>How many previews this run took from the cache, and how many it drew.</summary>
        public int Hits => m_Hits;
        public int Misses => m_Misses;
        private int m_Hits, m_Misses;

        /// <summary>The key of <paramref name="material"/>'s preview (hex SHA-256).</summary>
        public string KeyOf(FileResult file, MaterialResult material)
        {
            var key = new StringBuilder(m_Settings);
            var source = material.Source;
            var definedIn = source.Location.File ?? file.Path;
            key.Append("\nfile ").Append(file.Path).Append(' ').Append(ContentHash(file.Path))
                .Append("\ndefined in ").Append(definedIn).Append(' ').Append(ContentHash(definedIn))
                .Append("\nmaterial ").Append(source.Location).Append(' ').Append(source.Name).Append(" #").Append(source.DuplicateIndex);
            foreach (var texture in source.Textures)
                key.Append("\ntexture ").Append(texture.Slot).Append('|').Append(texture.PathAsWritten).Append('|').Append(texture.ResolvedPath).Append('|').Append(texture.ResolvedHow);
            return MaterialConverter.Pipeline.ContentHash.Of(Encoding.UTF8.GetBytes(key.ToString()));
        }

        /// <summary>The preview stored under <paramref name="key"/>, when every image it loaded is unchanged; null otherwise.</summary>
        public MaterialPreview? Find(string key, ISwatchStore? store)
        {
            var preview = Read(key, store);
            if (preview == null) System.Threading.Interlocked.Increment(ref m_Misses);
            else System.Threading.Interlocked.Increment(ref m_Hits);
            return preview;
        }

        /// <summary>
        /// Stores a preview under <paramref name="key"/>, with the images it loaded. Its swatches' PNGs must already be in the
        /// cache (<see cref="StorePng"/>), named as <see cref="Swatch.File"/> says.
        /// </summary>
        public void Put(string key, MaterialPreview preview, IReadOnlyCollection<string> imagesLoaded)
        {
            try
            {
                var images = new JArray();
                var sorted = new List<string>(imagesLoaded);
                sorted.Sort(StringComparer.Ordinal);
                foreach (var path in sorted) images.Add(new JArray(path, ContentHash(path)));
                var entry = new JObject
                {
                    ["images"] = images,
                    ["threshold"] = preview.Threshold,
                    ["ms"] = preview.Time.TotalMilliseconds,
                    ["source"] = preview.Source != null ? SwatchJson(preview.Source) : null,
                    ["converted"] = SwatchJson(preview.Converted),
                    ["difference"] = preview.Difference == null ? null : new JArray(preview.Difference.Mean, preview.Difference.P95, preview.Difference.Max, preview.Difference.Pixels),
                    ["diagnostics"] = Diagnostics(preview.Diagnostics),
                };
                var file = EntryPath(key);
                Directory.CreateDirectory(Path.GetDirectoryName(file)!);
                Replace(file, Encoding.UTF8.GetBytes(entry.ToString(Formatting.None)));
            }
            catch (Exception e) when (e is IOException || e is UnauthorizedAccessException)
            {
                // A cache that cannot be written costs the next run time, nothing else.
            }
        }

        private MaterialPreview? Read(string key, ISwatchStore? store)
        {
            var path = EntryPath(key);
            try
            {
                if (!File.Exists(path)) return null;
                var entry = JObject.Parse(File.ReadAllText(path));
                foreach (var image in (JArray)entry["images"]!)
                    if (ContentHash((string)image[0]!) != (string)image[1]!) return null;
                var source = entry["source"]!.Type == JTokenType.Null ? null : ReadSwatch((JObject)entry["source"]!, store);
                var converted = ReadSwatch((JObject)entry["converted"]!, store);
                if (converted == null || (entry["source"]!.Type != JTokenType.Null && source == null)) return null;
                AppearanceDifference? difference = null;
                if (entry["difference"] is JArray d)
                    difference = AppearanceDifference.FromFigures((double)d[0]!, (double)d[1]!, (double)d[2]!, (int)d[3]!);
                var diagnostics = new DiagnosticBag();
                foreach (var item in (JArray)entry["diagnostics"]!)
                {
                    var at = (JObject)item["at"]!;
                    diagnostics.Add(new Diagnostic((Severity)(int)item["severity"]!, (string)item["code"]!,
                        new SourceLocation((string?)at["file"], (int)at["line"]!, (int)at["column"]!, (string?)at["path"], (long)at["offset"]!),
                        (string)item["message"]!, (string?)item["action"], (int)item["count"]!));
                }
                return new MaterialPreview(source, converted, difference, (double)entry["threshold"]!, TimeSpan.FromMilliseconds((double)entry["ms"]!), diagnostics);
            }
            catch (Exception e) when (e is IOException || e is UnauthorizedAccessException || e is JsonException || e is InvalidCastException
                || e is NullReferenceException || e is ArgumentException || e is FormatException || e is OverflowException)
            {
                return null;
            }
        }

        /// <summary>Keeps a swatch's PNG under its content name (<see cref="SwatchFiles.NameOf"/>) and returns that name.</summary>
        public string StorePng(byte[] png)
        {
            var name = SwatchFiles.NameOf(png);
            var file = SwatchPath(name);
            try
            {
                if (!File.Exists(file))
                {
                    Directory.CreateDirectory(Path.GetDirectoryName(file)!);
                    Replace(file, png);
                }
            }
            catch (Exception e) when (e is IOException || e is UnauthorizedAccessException)
            {
                // Not kept: an entry naming it will be a miss.
            }
            return name;
        }

        private static JObject SwatchJson(Swatch swatch)
        {
            var name = swatch.File ?? throw new ArgumentException("The swatch's PNG was not stored.");
            var missing = new JArray();
            foreach (var m in swatch.MissingImages) missing.Add(new JArray(m.Key, m.Value));
            return new JObject
            {
                ["width"] = swatch.Width,
                ["height"] = swatch.Height,
                ["model"] = swatch.Model,
                ["png"] = name,
                ["mean"] = swatch.MeanColor is byte[] mean ? new JArray(mean[0], mean[1], mean[2]) : null,
                ["placeholder"] = swatch.HasPlaceholder,
                ["notes"] = new JArray(swatch.Notes),
                ["missing"] = missing,
            };
        }

        /// <summary>A stored swatch, its PNG checked against its name and handed to <paramref name="store"/> when there is one.</summary>
        private Swatch? ReadSwatch(JObject json, ISwatchStore? store)
        {
            var name = (string)json["png"]!;
            string? file = null;
            if (store != null)
            {
                var path = SwatchPath(name);
                if (!File.Exists(path)) return null;
                var png = File.ReadAllBytes(path);
                if (SwatchFiles.NameOf(png) != name) return null;
                file = store.Store(png);
            }
            byte[]? mean = null;
            if (json["mean"] is JArray m) mean = new[] { (byte)m[0]!, (byte)m[1]!, (byte)m[2]! };
            var swatch = Swatch.Stored((int)json["width"]!, (int)json["height"]!, (string)json["model"]!, file, mean, (bool)json["placeholder"]!);
            foreach (var note in (JArray)json["notes"]!) swatch.Notes.Add((string)note!);
            foreach (var missing in (JArray)json["missing"]!) swatch.MissingImages.Add(new KeyValuePair<string, string>((string)missing[0]!, (string)missing[1]!));
            return swatch;
        }

        private static JArray Diagnostics(DiagnosticBag diagnostics)
        {
            var array = new JArray();
            foreach (var d in diagnostics)
                array.Add(new JObject
                {
                    ["severity"] = (int)d.Severity,
                    ["code"] = d.Code,
                    ["at"] = new JObject { ["file"] = d.Location.File, ["line"] = d.Location.Line, ["column"] = d.Location.Column, ["path"] = d.Location.Path, ["offset"] = d.Location.ByteOffset },
                    ["message"] = d.Message,
                    ["action"] = d.Action,
                    ["count"] = d.Count,
                });
            return array;
        }

        /// <summary>SHA-256 of a file's bytes, once per path and run; "missing" when it cannot be read.</summary>
        public string ContentHash(string path)
            => m_FileHashes.GetOrAdd(path, p =>
            {
                try
                {
                    using var stream = File.OpenRead(p);
                    return MaterialConverter.Pipeline.ContentHash.Of(stream);
                }
                catch (Exception e) when (e is IOException || e is UnauthorizedAccessException || e is ArgumentException || e is NotSupportedException)
                {
                    return "missing";
                }
            });

        /// <summary>
        /// Writes a temporary file and renames it over <paramref name="path"/>: a reader sees the old file or the new, never
        /// half of one. Not flushed to disk first, unlike outputs: what a crash loses here is only time, and an entry that
        /// does not parse or a PNG that does not match its name is a miss.
        /// </summary>
        private static void Replace(string path, byte[] bytes)
        {
            var temporary = path + "." + Guid.NewGuid().ToString("N") + ".tmp";
            try
            {
                File.WriteAllBytes(temporary, bytes);
                File.Move(temporary, path, true);
            }
            finally
            {
                if (File.Exists(temporary)) File.Delete(temporary);
            }
        }

        private string EntryPath(string key) => Path.Combine(m_Folder, "previews", key.Substring(0, 2), key + ".json");
        /// <summary>Where a swatch named "swatches/0123abcd....png" is kept.</summary>
        private string SwatchPath(string name) => Path.Combine(m_Folder, name);

        /// <summary>
        /// This build: the module version id of every assembly whose code shapes a preview (a new id whenever it is
        /// recompiled with a change: builds are deterministic) and the product version, so a new matconv never reads an old entry.
        /// </summary>
        private static string BuildIdentity()
        {
            var text = new StringBuilder("matconv preview cache " + FormatVersion);
            foreach (var type in new[] { typeof(PreviewCache), typeof(MaterialPreviewer), typeof(ConversionRunner), typeof(ConversionOptions),
                         typeof(MaterialConverter.Readers.Mtl.MtlReader), typeof(MaterialConverter.Interpretation.Mtl.MtlInterpreter),
                         typeof(MaterialConverter.Octane.Building.OctaneGraphBuilder), typeof(StbImageSharp.ImageResult) })
            {
                var assembly = type.Assembly;
                text.Append('\n').Append(assembly.GetName().Name).Append(' ')
                    .Append(assembly.GetCustomAttribute<AssemblyInformationalVersionAttribute>()?.InformationalVersion).Append(' ')
                    .Append(assembly.ManifestModule.ModuleVersionId);
            }
            return text.ToString();
        }
    }
}

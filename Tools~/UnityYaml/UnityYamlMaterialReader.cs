using System;
using System.Collections.Generic;
using System.IO;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Readers.UnityMaterial;
using YamlDotNet.Core;
using YamlDotNet.RepresentationModel;

namespace MaterialConverter.UnityYaml
{
    /// <summary>
    /// Unity .mat YAML -> <see cref="UnityMaterialSnapshot"/>s. Reads every Material document (class 21): m_Name, m_Shader (GUID
    /// and file id), keywords (m_ShaderKeywords or m_ValidKeywords), m_CustomRenderQueue, stringTagMap, and m_SavedProperties
    /// (m_TexEnvs, m_Ints, m_Floats, m_Colors, in both the serializedVersion 3 "- _Name: value" and the older
    /// "- first: {name: _Name} second: value" forms). Texture GUIDs are looked up in the .meta files of the project folder
    /// (<see cref="UnityProjectRoot"/>), and each texture's importer settings are read from its .meta. Never throws on bad data.
    /// </summary>
    public sealed class UnityYamlMaterialReader : IUnityMaterialFileReader
    {
        private const int k_MaxFlowDepth = 64;
        private const int k_MaxIndent = 256;

        private readonly string? m_ProjectRoot;
        private readonly Dictionary<string, UnityGuidIndex> m_Indexes = new Dictionary<string, UnityGuidIndex>(StringComparer.Ordinal);

        /// <param name="projectRoot">The project (or package) whose .meta files resolve GUIDs; null infers it per file.</param>
        public UnityYamlMaterialReader(string? projectRoot = null)
        {
            m_ProjectRoot = projectRoot;
        }

        public long MaxFileBytes { get; set; } = 16L * 1024 * 1024;
        public int MaxMetaFiles { get; set; } = 200000;

        /// <summary>Reads share only the GUID indexes, built once per project under a lock.</summary>
        public bool ReadsOnAnyThread => true;

        public UnityMaterialFile Read(string path)
        {
            var file = new UnityMaterialFile(path);
            string text;
            try
            {
                var length = new FileInfo(path).Length;
                if (length > MaxFileBytes)
                {
                    file.Diagnostics.Add(Severity.Error, UnityMaterialCodes.FileUnreadable, new SourceLocation(path),
                        "The file is " + length + " bytes, over the limit of " + MaxFileBytes + ".", "read nothing");
                    return file;
                }
                text = File.ReadAllText(path);
            }
            catch (Exception e) when (e is IOException || e is UnauthorizedAccessException || e is ArgumentException || e is NotSupportedException)
            {
                file.Diagnostics.Add(Severity.Error, UnityMaterialCodes.FileUnreadable, new SourceLocation(path), "The file could not be read: " + e.Message, "read nothing");
                return file;
            }
            if (!NestingIsBounded(text, path, file.Diagnostics)) return file;

            var stream = new YamlStream();
            try
            {
                stream.Load(new StringReader(text));
            }
            catch (YamlException e)
            {
                file.Diagnostics.Add(Severity.Error, UnityMaterialCodes.InvalidYaml, SourceLocation.At(path, (int)e.Start.Line, (int)e.Start.Column),
                    "The YAML is invalid: " + e.Message, "read nothing");
                return file;
            }
            catch (Exception e) when (e is InvalidOperationException || e is ArgumentException || e is FormatException || e is OverflowException)
            {
                // YamlDotNet throws these instead of a YamlException on some malformed scalars and tags (found by fuzzing).
                file.Diagnostics.Add(Severity.Error, UnityMaterialCodes.InvalidYaml, new SourceLocation(path), "The YAML is invalid: " + e.Message, "read nothing");
                return file;
            }

            var root = UnityProjectRoot.Find(path, m_ProjectRoot, out var how);
            file.ProjectRoot = root;
            var index = Index(root);
            file.Diagnostics.Add(Severity.Info, UnityMaterialCodes.ProjectRoot, new SourceLocation(path),
                "Texture GUIDs are resolved from the " + index.Count + " .meta files under " + root + " (" + how + ").", null);
            index.ReportTruncation(file.Diagnostics, MaxMetaFiles);

            foreach (var document in stream.Documents)
            {
                var material = UnityYamlNodes.Child(document.RootNode, "Material");
                if (material is YamlMappingNode mapping) file.Materials.Add(ReadMaterial(mapping, path, index));
            }
            if (file.Materials.Count == 0)
                file.Diagnostics.Add(Severity.Error, UnityMaterialCodes.NoMaterial, new SourceLocation(path), "The file holds no Material document (class 21).", "read nothing");
            return file;
        }

        private UnityGuidIndex Index(string root)
        {
            // Parallel reads of one project wait for the first to index it rather than each walking its .meta files.
            lock (m_Indexes)
            {
                if (!m_Indexes.TryGetValue(root, out var index)) m_Indexes[root] = index = UnityGuidIndex.Build(root, MaxMetaFiles);
                return index;
            }
        }

        /// <summary>
        /// YamlDotNet builds its node tree recursively; hostile nesting (thousands of '[' or ever deeper indentation) is refused
        /// before parsing. Real .mat files nest five levels deep.
        /// </summary>
        private static bool NestingIsBounded(string text, string path, DiagnosticBag diagnostics)
        {
            var depth = 0;
            var line = 1;
            var indent = 0;
            var atLineStart = true;
            var quote = '\0';
            foreach (var c in text)
            {
                if (c == '\n')
                {
                    line++;
                    indent = 0;
                    atLineStart = true;
                    continue;
                }
                if (atLineStart && c == ' ')
                {
                    if (++indent > k_MaxIndent) return Refuse(path, line, diagnostics, "is indented more than " + k_MaxIndent + " spaces");
                    continue;
                }
                atLineStart = false;
                if (quote != '\0')
                {
                    if (c == quote) quote = '\0';
                    continue;
                }
                if (c == '"' || c == '\'') quote = c;
                else if (c == '[' || c == '{')
                {
                    if (++depth > k_MaxFlowDepth) return Refuse(path, line, diagnostics, "nests more than " + k_MaxFlowDepth + " brackets deep");
                }
                else if ((c == ']' || c == '}') && depth > 0) depth--;
            }
            return true;
        }

        private static bool Refuse(string path, int line, DiagnosticBag diagnostics, string why)
        {
            diagnostics.Add(Severity.Error, UnityMaterialCodes.InvalidYaml, SourceLocation.At(path, line), "The YAML " + why + "; a material never does.", "read nothing");
            return false;
        }

        private UnityMaterialSnapshot ReadMaterial(YamlMappingNode node, string path, UnityGuidIndex index)
        {
            var name = UnityYamlNodes.Text(UnityYamlNodes.Child(node, "m_Name")) ?? Path.GetFileNameWithoutExtension(path);
            var snapshot = new UnityMaterialSnapshot(name, UnityYamlNodes.At(path, node, "Material"));
            var d = snapshot.Diagnostics;

            var shader = UnityYamlNodes.Child(node, "m_Shader");
            if (shader != null)
            {
                snapshot.ShaderLocation = UnityYamlNodes.At(path, shader, "Material/m_Shader");
                snapshot.ShaderGuid = UnityYamlNodes.Text(UnityYamlNodes.Child(shader, "guid"));
                snapshot.ShaderFileId = UnityYamlNodes.FileId(UnityYamlNodes.Child(shader, "fileID"));
            }
            var keywords = UnityYamlNodes.Text(UnityYamlNodes.Child(node, "m_ShaderKeywords"));
            if (keywords != null) UnitySnapshotRules.AddKeywords(snapshot, keywords);
            if (UnityYamlNodes.Child(node, "m_ValidKeywords") is YamlSequenceNode valid)
                foreach (var k in valid.Children)
                    if (UnityYamlNodes.Text(k) is string keyword) UnitySnapshotRules.AddKeyword(snapshot, keyword);
            var queue = UnityYamlNodes.Number(UnityYamlNodes.Child(node, "m_CustomRenderQueue"));
            if (queue != null) snapshot.RenderQueue = (int)queue.Value;
            if (UnityYamlNodes.Child(node, "stringTagMap") is YamlMappingNode tags)
                foreach (var pair in tags.Children)
                    if (UnityYamlNodes.Text(pair.Key) is string key) snapshot.Tags[key] = UnityYamlNodes.Text(pair.Value) ?? "";

            var saved = UnityYamlNodes.Child(node, "m_SavedProperties");
            foreach (var (entryName, value) in Entries(saved, "m_TexEnvs")) Texture(snapshot, entryName, value, path, index);
            foreach (var (entryName, value) in Entries(saved, "m_Ints")) Number(snapshot.Ints, d, entryName, value, path, "m_Ints");
            foreach (var (entryName, value) in Entries(saved, "m_Floats")) Number(snapshot.Floats, d, entryName, value, path, "m_Floats");
            foreach (var (entryName, value) in Entries(saved, "m_Colors")) Color(snapshot, entryName, value, path);
            return snapshot;
        }

        /// <summary>The (name, value) pairs of a saved-properties list in either serialisation form.</summary>
        private static IEnumerable<(string name, YamlNode value)> Entries(YamlNode? saved, string list)
        {
            if (!(UnityYamlNodes.Child(saved, list) is YamlSequenceNode sequence)) yield break;
            foreach (var item in sequence.Children)
            {
                if (!(item is YamlMappingNode entry) || entry.Children.Count == 0) continue;
                var first = UnityYamlNodes.Child(entry, "first");
                if (first != null)
                {
                    var oldName = UnityYamlNodes.Text(UnityYamlNodes.Child(first, "name"));
                    var second = UnityYamlNodes.Child(entry, "second");
                    if (oldName != null && second != null) yield return (oldName, second);
                    continue;
                }
                foreach (var pair in entry.Children)
                    if (UnityYamlNodes.Text(pair.Key) is string name) yield return (name, pair.Value);
            }
        }

        private static void Number(List<UnityFloatProperty> into, DiagnosticBag d, string name, YamlNode value, string path, string list)
        {
            var at = UnityYamlNodes.At(path, value, "Material/m_SavedProperties/" + list + "/" + name);
            var number = UnityYamlNodes.Number(value);
            if (number == null)
            {
                d.Add(Severity.Error, UnityMaterialCodes.WrongShape, at, name + " is not a number ('" + (UnityYamlNodes.Text(value) ?? "(a structure)") + "').", "ignored it");
                return;
            }
            UnitySnapshotRules.AddNumber(into, d, name, number.Value, UnityYamlNodes.Text(value), at);
        }

        private static void Color(UnityMaterialSnapshot snapshot, string name, YamlNode value, string path)
        {
            var at = UnityYamlNodes.At(path, value, "Material/m_SavedProperties/m_Colors/" + name);
            var r = UnityYamlNodes.Number(UnityYamlNodes.Child(value, "r"));
            var g = UnityYamlNodes.Number(UnityYamlNodes.Child(value, "g"));
            var b = UnityYamlNodes.Number(UnityYamlNodes.Child(value, "b"));
            var a = UnityYamlNodes.Number(UnityYamlNodes.Child(value, "a")) ?? 1;
            if (r == null || g == null || b == null)
            {
                snapshot.Diagnostics.Add(Severity.Error, UnityMaterialCodes.WrongShape, at, name + " is not a colour {r, g, b, a}.", "ignored it");
                return;
            }
            UnitySnapshotRules.AddColor(snapshot, name, r.Value, g.Value, b.Value, a, at);
        }

        private static void Texture(UnityMaterialSnapshot snapshot, string name, YamlNode value, string path, UnityGuidIndex index)
        {
            var at = UnityYamlNodes.At(path, value, "Material/m_SavedProperties/m_TexEnvs/" + name);
            var texture = new UnityTextureProperty(name, at);
            var reference = UnityYamlNodes.Child(value, "m_Texture");
            texture.FileId = UnityYamlNodes.FileId(UnityYamlNodes.Child(reference, "fileID"));
            texture.Guid = UnityYamlNodes.Text(UnityYamlNodes.Child(reference, "guid"));
            var scale = UnityYamlNodes.Child(value, "m_Scale");
            var offset = UnityYamlNodes.Child(value, "m_Offset");
            texture.ScaleU = UnityYamlNodes.Number(UnityYamlNodes.Child(scale, "x")) ?? 1;
            texture.ScaleV = UnityYamlNodes.Number(UnityYamlNodes.Child(scale, "y")) ?? 1;
            texture.OffsetU = UnityYamlNodes.Number(UnityYamlNodes.Child(offset, "x")) ?? 0;
            texture.OffsetV = UnityYamlNodes.Number(UnityYamlNodes.Child(offset, "y")) ?? 0;
            snapshot.Textures.Add(texture);
            if (!texture.IsBound) return;
            if (UnitySnapshotRules.LeaveOutBuiltin(snapshot, texture)) return;
            var meta = index.MetaOf(texture.Guid!);
            if (meta == null)
            {
                // Info here: materials keep stale slots of earlier shaders; a slot the shader uses is reported again, as Lost, when built.
                snapshot.Diagnostics.Add(Severity.Info, UnityMaterialCodes.GuidNotFound, at,
                    name + " names GUID " + texture.Guid + ", which no .meta file under " + index.Root + " declares.", "the texture is reported missing if the shader uses it; give --project if the project is larger");
                return;
            }
            var asset = meta.Substring(0, meta.Length - ".meta".Length);
            texture.AssetPath = index.Relative(asset);
            if (File.Exists(asset)) texture.ResolvedPath = Path.GetFullPath(asset);
            else
                snapshot.Diagnostics.Add(Severity.Info, UnityMaterialCodes.AssetMissing, at,
                    name + " is '" + texture.AssetPath + "', whose .meta exists but the image does not (Git LFS, or left out of a copy).", "the texture is reported missing");
            UnityTextureImporter.Apply(meta, texture, snapshot.Diagnostics);
        }
    }
}

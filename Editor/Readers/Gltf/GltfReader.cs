using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Source;
using Newtonsoft.Json;
using Newtonsoft.Json.Linq;

namespace MaterialConverter.Readers.Gltf
{
    /// <summary>
    /// Reads the materials of a glTF 2.0 file (.gltf JSON or .glb binary) into <see cref="SourceMaterial"/>s, faithfully: values
    /// as written, with JSON pointers and lines; interpretation happens in the glTF interpreter. Meshes, accessors and buffers
    /// are never loaded; the only buffer bytes ever read are those of embedded images, on request. Never throws on bad data.
    /// </summary>
    public static class GltfReader
    {
        /// <summary>Extensions that concern geometry, scenes or compression, not materials: required or not, they change no material.</summary>
        private static readonly HashSet<string> s_NotAboutMaterials = new HashSet<string>(StringComparer.Ordinal)
        {
            "KHR_draco_mesh_compression", "KHR_mesh_quantization", "EXT_meshopt_compression", "EXT_mesh_gpu_instancing", "KHR_lights_punctual",
            "KHR_animation_pointer", "KHR_xmp_json_ld", "KHR_node_visibility", "MSFT_lod", "FB_ngon_encoding", "KHR_materials_variants",
        };

        public static GltfDocument ReadFile(string path, GltfReaderOptions? options = null)
        {
            options ??= new GltfReaderOptions();
            try
            {
                using (var stream = new FileStream(path, FileMode.Open, FileAccess.Read, FileShare.Read))
                    return Read(stream, path, options);
            }
            catch (Exception e) when (e is IOException || e is UnauthorizedAccessException || e is ArgumentException || e is NotSupportedException)
            {
                var document = new GltfDocument(path);
                document.Diagnostics.Add(Severity.Error, GltfCodes.FileUnreadable, new SourceLocation(path), "The file could not be read: " + e.Message, "read nothing");
                return document;
            }
        }

        /// <summary>Reads from bytes already in memory; <paramref name="path"/> names the file for locations and relative URIs.</summary>
        public static GltfDocument Read(byte[] bytes, string path, GltfReaderOptions? options = null)
        {
            using (var stream = new MemoryStream(bytes, false))
                return Read(stream, path, options ?? new GltfReaderOptions());
        }

        private static GltfDocument Read(Stream stream, string path, GltfReaderOptions options)
        {
            var document = new GltfDocument(path);
            GlbContainer? glb = null;
            byte[]? json;
            if (GlbContainer.LooksLikeGlb(stream))
            {
                document.IsBinary = true;
                glb = GlbContainer.Read(stream, path, options, document.Diagnostics);
                json = glb?.Json;
            }
            else if (stream.Length > options.MaxJsonBytes)
            {
                document.Diagnostics.Add(Severity.Error, GltfCodes.TooLarge, new SourceLocation(path),
                    "The glTF JSON is " + stream.Length + " bytes, over the limit of " + options.MaxJsonBytes + ".", "read nothing");
                json = null;
            }
            else
            {
                stream.Position = 0;
                json = GlbContainer.ReadExactly(stream, (int)stream.Length) ?? new byte[0];
            }
            if (json == null) return document;

            var root = Parse(json, path, options, document.Diagnostics);
            if (root == null) return document;
            var reader = new GltfJson(path, document.Diagnostics);
            if (!Asset(root, reader, document)) return document;
            Extensions(root, reader, document);

            var modelFolder = SafeFolder(path);
            var images = new GltfImageTable(root, reader, document, glb, stream, modelFolder, options);
            var textures = new GltfTextureTable(root, reader, images);
            var materials = new GltfMaterialReader(reader, textures);
            var array = reader.Array(root, "materials", "");
            if (array != null)
                for (var i = 0; i < array.Count; i++) document.Materials.Add(materials.Read(i, array[i], document.Generator));
            Usage(root, reader, document);
            if (document.Materials.Count == 0)
                document.Diagnostics.Add(Severity.Info, GltfCodes.NoMaterials, new SourceLocation(path, path: "/materials"),
                    "The file defines no materials" + (document.HasPrimitives ? "; its meshes use the glTF default material." : "."), null);

            images.Extract(textures.ImageOf.Values.Distinct().OrderBy(i => i));
            foreach (var pair in textures.ImageOf)
            {
                var image = images.Get(pair.Value);
                if (image?.ResolvedPath == null || pair.Key.ResolvedPath != null) continue;
                pair.Key.ResolvedPath = image.ResolvedPath;
                pair.Key.ResolvedHow = image.ResolvedHow;
            }
            return document;
        }

        private static JObject? Parse(byte[] bytes, string path, GltfReaderOptions options, DiagnosticBag diagnostics)
        {
            var offset = 0;
            if (bytes.Length >= 3 && bytes[0] == 0xEF && bytes[1] == 0xBB && bytes[2] == 0xBF)
            {
                offset = 3;
                diagnostics.Add(Severity.Info, GltfCodes.ByteOrderMark, new SourceLocation(path, byteOffset: 0),
                    "The JSON starts with a UTF-8 byte-order mark, which glTF 2.0 forbids (§3.2).", "skipped it");
            }
            try
            {
                var text = new UTF8Encoding(false, true).GetString(bytes, offset, bytes.Length - offset);
                using (var reader = new JsonTextReader(new StringReader(text))
                {
                    MaxDepth = options.MaxDepth,
                    DateParseHandling = DateParseHandling.None,
                    FloatParseHandling = FloatParseHandling.Double,
                })
                {
                    var token = JToken.ReadFrom(reader, new JsonLoadSettings
                    {
                        LineInfoHandling = LineInfoHandling.Load,
                        CommentHandling = CommentHandling.Ignore,
                        DuplicatePropertyNameHandling = DuplicatePropertyNameHandling.Replace,
                    });
                    if (reader.Read() && reader.TokenType != JsonToken.Comment)
                        diagnostics.Add(Severity.Error, GltfCodes.InvalidJson, SourceLocation.At(path, reader.LineNumber, reader.LinePosition),
                            "Text follows the end of the JSON document.", "ignored it");
                    if (token is JObject root) return root;
                    diagnostics.Add(Severity.Error, GltfCodes.InvalidJson, new SourceLocation(path, 1, 1, ""), "The JSON root is not an object.", "read nothing");
                    return null;
                }
            }
            catch (JsonReaderException e)
            {
                diagnostics.Add(Severity.Error, GltfCodes.InvalidJson, SourceLocation.At(path, e.LineNumber, e.LinePosition),
                    "The JSON is invalid: " + FirstSentence(e.Message), "read nothing");
                return null;
            }
            catch (DecoderFallbackException)
            {
                diagnostics.Add(Severity.Error, GltfCodes.InvalidJson, new SourceLocation(path), "The JSON is not valid UTF-8.", "read nothing");
                return null;
            }
        }

        private static bool Asset(JObject root, GltfJson reader, GltfDocument document)
        {
            var asset = reader.Object(root, "asset", "");
            if (asset == null)
            {
                reader.Report(Severity.Error, GltfCodes.UnsupportedVersion, root, "/asset", "The file has no asset object, so it is not glTF 2.0.", "read nothing");
                return false;
            }
            document.Generator = reader.Text(asset, "generator", "/asset");
            document.Version = reader.Text(asset, "version", "/asset");
            var version = document.Version ?? "";
            if (!version.StartsWith("2.", StringComparison.Ordinal))
            {
                reader.Report(Severity.Error, GltfCodes.UnsupportedVersion, asset["version"] ?? asset, "/asset/version",
                    "asset.version is " + (document.Version == null ? "missing" : "'" + version + "'") + "; only glTF 2.x is read.", "read nothing");
                return false;
            }
            return true;
        }

        private static void Extensions(JObject root, GltfJson reader, GltfDocument document)
        {
            Names(reader.Array(root, "extensionsUsed", ""), document.ExtensionsUsed);
            var required = reader.Array(root, "extensionsRequired", "");
            Names(required, document.ExtensionsRequired);
            foreach (var name in document.ExtensionsRequired)
            {
                if (GltfMaterialReader.IsKnown(name) || name == "KHR_texture_transform" || s_NotAboutMaterials.Contains(name)) continue;
                var texture = name == "KHR_texture_basisu" || name == "EXT_texture_webp" || name == "EXT_texture_avif" || name == "MSFT_texture_dds";
                reader.Report(texture ? Severity.Info : Severity.Approximated, texture ? GltfCodes.RequiredImageFormat : GltfCodes.RequiredExtension, required, "/extensionsRequired",
                    "The file requires " + name + ", which this reader does not implement" + (texture ? " (its images are in a format Octane does not load)." : "."),
                    texture ? "textures without a PNG/JPEG fallback are left out" : "materials are converted without it and may look different");
            }
        }

        private static void Names(JArray? array, List<string> into)
        {
            if (array == null) return;
            foreach (var item in array)
                if (item.Type == JTokenType.String) into.Add((string)item!);
        }

        /// <summary>
        /// Which materials primitives use by default, and which variants (KHR_materials_variants) map to each material. Only the
        /// JSON of meshes is looked at; their accessors are never read.
        /// </summary>
        private static void Usage(JObject root, GltfJson reader, GltfDocument document)
        {
            var rootExtensions = reader.Object(root, "extensions", "");
            var variantsObject = rootExtensions != null ? reader.Object(rootExtensions, "KHR_materials_variants", "/extensions") : null;
            var variantArray = variantsObject != null ? reader.Array(variantsObject, "variants", "/extensions/KHR_materials_variants") : null;
            if (variantArray != null)
                for (var i = 0; i < variantArray.Count; i++)
                    document.Variants.Add(variantArray[i] is JObject v ? reader.Text(v, "name", "/extensions/KHR_materials_variants/variants/" + i) ?? "variant " + i : "variant " + i);
            if (document.Variants.Count > 0)
                document.Diagnostics.Add(Severity.Info, GltfCodes.Variants, reader.At(variantArray, "/extensions/KHR_materials_variants/variants"),
                    "The file defines " + document.Variants.Count + " material variant" + (document.Variants.Count > 1 ? "s" : "") + ": " + string.Join(", ", document.Variants) + ".",
                    "converted every material; each primitive's default material is its default look");

            var byMaterial = new SortedDictionary<int, SortedSet<string>>();
            var meshes = reader.Array(root, "meshes", "");
            if (meshes == null) return;
            for (var m = 0; m < meshes.Count; m++)
            {
                if (!(meshes[m] is JObject mesh)) continue;
                var meshPointer = GltfJson.Pointer("/meshes", m);
                var primitives = reader.Array(mesh, "primitives", meshPointer);
                if (primitives == null) continue;
                for (var p = 0; p < primitives.Count; p++)
                {
                    if (!(primitives[p] is JObject primitive)) continue;
                    document.HasPrimitives = true;
                    var pointer = GltfJson.Pointer(GltfJson.Pointer(meshPointer, "primitives"), p);
                    var material = reader.Index(primitive, "material", pointer);
                    if (material != null)
                    {
                        if (material.Value < document.Materials.Count) document.MarkUsed(material.Value);
                        else reader.Report(Severity.Error, GltfCodes.BadIndex, primitive["material"], GltfJson.Pointer(pointer, "material"),
                            pointer + " uses material " + material + ", but the file has " + document.Materials.Count + ".", "the primitive gets the default material");
                    }
                    Mappings(reader, primitive, pointer, document, byMaterial);
                }
            }
            foreach (var pair in byMaterial)
            {
                var target = document.Materials[pair.Key];
                target.Properties.Add(new SourceProperty("KHR_materials_variants", SourceValue.Of(string.Join(", ", pair.Value)), new SourceLocation(document.Path, path: "/extensions/KHR_materials_variants")));
            }
        }

        private static void Mappings(GltfJson reader, JObject primitive, string pointer, GltfDocument document, SortedDictionary<int, SortedSet<string>> byMaterial)
        {
            var extensions = reader.Object(primitive, "extensions", pointer);
            var variants = extensions != null ? reader.Object(extensions, "KHR_materials_variants", GltfJson.Pointer(pointer, "extensions")) : null;
            var at = GltfJson.Pointer(GltfJson.Pointer(pointer, "extensions"), "KHR_materials_variants");
            var mappings = variants != null ? reader.Array(variants, "mappings", at) : null;
            if (mappings == null) return;
            for (var i = 0; i < mappings.Count; i++)
            {
                if (!(mappings[i] is JObject mapping)) continue;
                var mappingPointer = GltfJson.Pointer(GltfJson.Pointer(at, "mappings"), i);
                var material = reader.Index(mapping, "material", mappingPointer);
                var indices = reader.Array(mapping, "variants", mappingPointer);
                if (material == null || indices == null) continue;
                if (material.Value >= document.Materials.Count)
                {
                    reader.Report(Severity.Error, GltfCodes.BadIndex, mapping["material"], GltfJson.Pointer(mappingPointer, "material"),
                        mappingPointer + " maps to material " + material + ", but the file has " + document.Materials.Count + ".", "ignored the mapping");
                    continue;
                }
                if (!byMaterial.TryGetValue(material.Value, out var names)) byMaterial[material.Value] = names = new SortedSet<string>(StringComparer.Ordinal);
                foreach (var item in indices)
                {
                    var variant = reader.IndexValue(item, GltfJson.Pointer(mappingPointer, "variants"));
                    if (variant == null) continue;
                    if (variant.Value < document.Variants.Count) names.Add(document.Variants[variant.Value]);
                    else reader.Report(Severity.Error, GltfCodes.BadIndex, item, GltfJson.Pointer(mappingPointer, "variants"),
                        mappingPointer + " names variant " + variant + ", but the file defines " + document.Variants.Count + ".", "ignored it");
                }
            }
        }

        private static string SafeFolder(string path)
        {
            try
            {
                return Path.GetDirectoryName(Path.GetFullPath(path)) ?? "";
            }
            catch (Exception e) when (e is ArgumentException || e is NotSupportedException || e is PathTooLongException)
            {
                return "";
            }
        }

        private static string FirstSentence(string message)
        {
            var cut = message.IndexOf(" Path '", StringComparison.Ordinal);
            return cut > 0 ? message.Substring(0, cut) : message;
        }
    }
}

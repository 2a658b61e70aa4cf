using System;
using System.Collections.Generic;
using System.IO;
using System.Text;
using System.Text.RegularExpressions;
using MaterialConverter.Model.Diagnostics;
using Newtonsoft.Json.Linq;

namespace MaterialConverter.Readers.Gltf
{
    /// <summary>
    /// The images of one glTF file: where each one's bytes are (a file beside the model, a data: URI, a bufferView), finding
    /// external files, and extracting embedded ones on request. Only the byte range of a used image is ever read from a buffer.
    /// </summary>
    internal sealed class GltfImageTable
    {
        private static readonly Regex s_Scheme = new Regex("^([A-Za-z][A-Za-z0-9+.-]*):", RegexOptions.CultureInvariant);
        private static readonly Regex s_UnsafeName = new Regex(@"[^\p{L}\p{Nd}_-]+", RegexOptions.CultureInvariant);

        private readonly JObject m_Root;
        private readonly GltfJson m_Json;
        private readonly GltfDocument m_Document;
        private readonly GlbContainer? m_Glb;
        private readonly Stream m_Stream;
        private readonly string m_ModelFolder;
        private readonly GltfReaderOptions m_Options;
        private readonly JArray? m_Images;
        private readonly Dictionary<int, GltfImage> m_Parsed = new Dictionary<int, GltfImage>();

        public GltfImageTable(JObject root, GltfJson json, GltfDocument document, GlbContainer? glb, Stream stream, string modelFolder, GltfReaderOptions options)
        {
            m_Root = root;
            m_Json = json;
            m_Document = document;
            m_Glb = glb;
            m_Stream = stream;
            m_ModelFolder = modelFolder;
            m_Options = options;
            m_Images = json.Array(root, "images", "");
        }

        public int Count => m_Images?.Count ?? 0;

        /// <summary>The image at <paramref name="index"/>, parsed once; null when the index is outside the array.</summary>
        public GltfImage? Get(int index)
        {
            if (m_Images == null || index < 0 || index >= m_Images.Count) return null;
            if (m_Parsed.TryGetValue(index, out var done)) return done;
            var image = Parse(index);
            m_Parsed[index] = image;
            m_Document.Images.Add(image);
            return image;
        }

        private GltfImage Parse(int index)
        {
            var pointer = GltfJson.Pointer("/images", index);
            var token = m_Images![index];
            if (!(token is JObject o))
            {
                m_Json.Report(Severity.Error, GltfCodes.WrongType, token, pointer, pointer + " should be an object.", "the image is unusable");
                return new GltfImage(index, GltfImageSource.Invalid, m_Json.At(token, pointer));
            }
            var uri = m_Json.Text(o, "uri", pointer);
            var bufferView = m_Json.Index(o, "bufferView", pointer);
            var location = m_Json.At(o, pointer);
            GltfImage image;
            if (uri != null)
            {
                if (uri.StartsWith("data:", StringComparison.OrdinalIgnoreCase))
                {
                    image = new GltfImage(index, GltfImageSource.DataUri, location) { Uri = DataUriHeader(uri) };
                    image.MimeType = DataUriMime(uri);
                    image.ByteLength = DataUriDecodedLength(uri);
                }
                else
                {
                    var scheme = s_Scheme.Match(uri);
                    var remote = scheme.Success && scheme.Groups[1].Value.Length > 1 && !scheme.Groups[1].Value.Equals("file", StringComparison.OrdinalIgnoreCase);
                    image = new GltfImage(index, remote ? GltfImageSource.Remote : GltfImageSource.External, location) { Uri = uri };
                    if (remote)
                        m_Json.Report(Severity.Info, GltfCodes.RemoteImage, o["uri"], GltfJson.Pointer(pointer, "uri"),
                            "The image URI '" + GltfJson.Shorten(uri) + "' is remote.", "not fetched; the texture is left out");
                    else Resolve(image, uri, o);
                }
            }
            else if (bufferView != null)
            {
                image = new GltfImage(index, GltfImageSource.BufferView, location) { BufferView = bufferView };
                image.ByteLength = BufferViewLength(bufferView.Value);
            }
            else
            {
                m_Json.Report(Severity.Error, GltfCodes.ImageInvalid, o, pointer, pointer + " has neither a uri nor a bufferView.", "the image is unusable");
                image = new GltfImage(index, GltfImageSource.Invalid, location);
            }
            image.Name = m_Json.Text(o, "name", pointer);
            image.MimeType ??= m_Json.Text(o, "mimeType", pointer);
            if (image.MimeType == "image/ktx2" || image.MimeType == "image/vnd-ms.dds" || image.MimeType == "image/vnd.ms-dds")
                m_Json.Report(Severity.Lost, GltfCodes.ImageFormat, o, pointer,
                    "Image " + index + " is " + image.MimeType + ", a GPU texture format Octane does not load.", "convert it to PNG or EXR and point the texture at the copy");
            return image;
        }

        private void Resolve(GltfImage image, string uri, JObject o)
        {
            string relative;
            if (uri.StartsWith("file:", StringComparison.OrdinalIgnoreCase) && System.Uri.TryCreate(uri, UriKind.Absolute, out var fileUri))
                relative = fileUri.LocalPath;
            else
                relative = SafeUnescape(uri);
            if (m_Options.ResolveTexture == null) return;
            var found = m_Options.ResolveTexture(relative, m_ModelFolder, null);
            image.ResolvedPath = found.ResolvedPath;
            image.ResolvedHow = found.Found ? found.How : null;
            if (!found.Found)
                m_Json.Report(Severity.Info, GltfCodes.ImageNotFound, o["uri"], GltfJson.Pointer("/images/" + image.Index, "uri"),
                    "The image '" + GltfJson.Shorten(uri) + "' is not at " + SafeCombine(m_ModelFolder, relative) + ".", "the texture is reported missing");
        }

        private static string? SafeCombine(string folder, string relative)
        {
            try
            {
                return Path.GetFullPath(Path.Combine(folder, relative.Replace('/', Path.DirectorySeparatorChar)));
            }
            catch (Exception e) when (e is ArgumentException || e is NotSupportedException || e is PathTooLongException)
            {
                return null;
            }
        }

        private static string SafeUnescape(string uri)
        {
            try
            {
                return System.Uri.UnescapeDataString(uri);
            }
            catch (UriFormatException)
            {
                return uri;
            }
        }

        /// <summary>Writes the embedded images in <paramref name="indices"/> to the extraction folder and points them at the files.</summary>
        public void Extract(IEnumerable<int> indices)
        {
            var folder = m_Options.ExtractImagesTo;
            foreach (var index in indices)
            {
                var image = Get(index);
                if (image == null || (image.Source != GltfImageSource.DataUri && image.Source != GltfImageSource.BufferView)) continue;
                if (folder == null)
                {
                    m_Document.Diagnostics.Add(Severity.Info, GltfCodes.EmbeddedNotExtracted, image.Location,
                        image.Describe() + " is embedded in the file and was not extracted.", "its texture is reported missing; convert with an output folder to extract it");
                    continue;
                }
                var bytes = ReadEmbedded(image);
                if (bytes == null) continue;
                WriteImage(image, bytes, folder);
            }
        }

        private byte[]? ReadEmbedded(GltfImage image)
        {
            var pointer = "/images/" + image.Index;
            if (image.ByteLength > m_Options.MaxImageBytes)
            {
                m_Document.Diagnostics.Add(Severity.Error, GltfCodes.TooLarge, image.Location,
                    image.Describe() + " is " + image.ByteLength + " bytes, over the limit of " + m_Options.MaxImageBytes + ".", "not extracted");
                return null;
            }
            if (image.Source == GltfImageSource.DataUri)
            {
                var uri = m_Json.Text((JObject)m_Images![image.Index], "uri", pointer)!;
                return DecodeDataUri(uri, 0, -1, image.Location, image.Describe());
            }
            return ReadBufferView(image.BufferView!.Value, image);
        }

        private long? BufferViewLength(int index)
        {
            var view = BufferViewObject(index, out _);
            return view == null ? null : m_Json.Length(view, "byteLength", GltfJson.Pointer("/bufferViews", index));
        }

        private JObject? BufferViewObject(int index, out string pointer)
        {
            pointer = GltfJson.Pointer("/bufferViews", index);
            var views = m_Json.Array(m_Root, "bufferViews", "");
            if (views == null || index >= views.Count) return null;
            return views[index] as JObject;
        }

        private byte[]? ReadBufferView(int viewIndex, GltfImage image)
        {
            var view = BufferViewObject(viewIndex, out var viewPointer);
            if (view == null) return Invalid(image, "bufferView " + viewIndex + " does not exist.");
            var bufferIndex = m_Json.Index(view, "buffer", viewPointer);
            var offset = m_Json.Length(view, "byteOffset", viewPointer) ?? 0;
            var length = m_Json.Length(view, "byteLength", viewPointer);
            if (bufferIndex == null || length == null) return Invalid(image, "bufferView " + viewIndex + " lacks buffer or byteLength.");
            var buffers = m_Json.Array(m_Root, "buffers", "");
            if (buffers == null || bufferIndex.Value >= buffers.Count || !(buffers[bufferIndex.Value] is JObject buffer))
                return Invalid(image, "bufferView " + viewIndex + " names buffer " + bufferIndex + ", which does not exist.");
            var bufferPointer = GltfJson.Pointer("/buffers", bufferIndex.Value);
            var declared = m_Json.Length(buffer, "byteLength", bufferPointer);
            if (declared != null && offset + length.Value > declared.Value)
                return Invalid(image, "bufferView " + viewIndex + " (" + offset + "+" + length + ") runs past buffer " + bufferIndex + " (" + declared + " bytes).");
            if (length.Value > m_Options.MaxImageBytes)
            {
                m_Document.Diagnostics.Add(Severity.Error, GltfCodes.TooLarge, image.Location,
                    image.Describe() + " is " + length + " bytes, over the limit of " + m_Options.MaxImageBytes + ".", "not extracted");
                return null;
            }
            var uri = m_Json.Text(buffer, "uri", bufferPointer);
            if (uri == null)
            {
                if (m_Glb == null || bufferIndex.Value != 0 || m_Glb.BinOffset < 0)
                    return Invalid(image, "buffer " + bufferIndex + " has no uri and there is no GLB binary chunk.");
                if (offset + length.Value > m_Glb.BinLength)
                    return Invalid(image, "bufferView " + viewIndex + " runs past the GLB binary chunk (" + m_Glb.BinLength + " bytes).");
                m_Stream.Position = m_Glb.BinOffset + offset;
                return GlbContainer.ReadExactly(m_Stream, (int)length.Value) ?? Invalid(image, "the GLB binary chunk is truncated.");
            }
            if (uri.StartsWith("data:", StringComparison.OrdinalIgnoreCase))
                return DecodeDataUri(uri, offset, length.Value, image.Location, image.Describe());
            var path = SafeCombine(m_ModelFolder, SafeUnescape(uri));
            if (path == null || !File.Exists(path)) return Invalid(image, "buffer file '" + GltfJson.Shorten(uri) + "' was not found.");
            try
            {
                using (var file = new FileStream(path, FileMode.Open, FileAccess.Read, FileShare.Read))
                {
                    if (offset + length.Value > file.Length) return Invalid(image, "buffer file '" + uri + "' is shorter than bufferView " + viewIndex + " needs.");
                    file.Position = offset;
                    return GlbContainer.ReadExactly(file, (int)length.Value) ?? Invalid(image, "buffer file '" + uri + "' could not be read.");
                }
            }
            catch (Exception e) when (e is IOException || e is UnauthorizedAccessException)
            {
                return Invalid(image, "buffer file '" + uri + "' could not be read: " + e.Message);
            }
        }

        private byte[]? Invalid(GltfImage image, string why)
        {
            m_Document.Diagnostics.Add(Severity.Error, GltfCodes.ImageInvalid, image.Location, image.Describe() + " cannot be read: " + why, "not extracted; the texture is left out");
            return null;
        }

        /// <summary>
        /// Decodes <paramref name="length"/> bytes from <paramref name="offset"/> of a base64 data: URI (all of it when length is
        /// -1), decoding only the base64 quads that cover the range.
        /// </summary>
        private byte[]? DecodeDataUri(string uri, long offset, long length, SourceLocation location, string what)
        {
            var comma = uri.IndexOf(',');
            if (comma < 0 || uri.LastIndexOf(";base64", comma, StringComparison.OrdinalIgnoreCase) < 0)
            {
                m_Document.Diagnostics.Add(Severity.Error, GltfCodes.ImageInvalid, location, what + " has a data: URI that is not base64.", "not extracted");
                return null;
            }
            var start = comma + 1;
            var total = DataUriDecodedLength(uri) ?? 0;
            if (length < 0) length = total - offset;
            if (offset < 0 || length < 0 || offset + length > total)
            {
                m_Document.Diagnostics.Add(Severity.Error, GltfCodes.ImageInvalid, location, what + " lies outside its data: URI (" + total + " bytes).", "not extracted");
                return null;
            }
            var firstQuad = offset / 3;
            var skip = (int)(offset % 3);
            var quads = (skip + length + 2) / 3;
            var charStart = start + firstQuad * 4;
            var charCount = Math.Min(quads * 4, uri.Length - charStart);
            try
            {
                var decoded = Convert.FromBase64String(uri.Substring((int)charStart, (int)charCount));
                if (decoded.Length < skip + length) throw new FormatException("short");
                var result = new byte[length];
                Array.Copy(decoded, skip, result, 0, length);
                return result;
            }
            catch (FormatException)
            {
                m_Document.Diagnostics.Add(Severity.Error, GltfCodes.ImageInvalid, location, what + " has invalid base64 data.", "not extracted");
                return null;
            }
        }

        private static string DataUriHeader(string uri)
        {
            var comma = uri.IndexOf(',');
            return (comma >= 0 ? uri.Substring(0, comma + 1) : GltfJson.Shorten(uri)) + "...";
        }

        private static string? DataUriMime(string uri)
        {
            var end = uri.IndexOfAny(new[] { ';', ',' }, 5);
            return end > 5 ? uri.Substring(5, end - 5) : null;
        }

        /// <summary>Bytes a base64 payload decodes to: 3 per 4 characters, less one per '=' of padding.</summary>
        private static long? DataUriDecodedLength(string uri)
        {
            var comma = uri.IndexOf(',');
            if (comma < 0) return null;
            long chars = uri.Length - comma - 1;
            var padding = uri.EndsWith("==", StringComparison.Ordinal) ? 2 : uri.EndsWith("=", StringComparison.Ordinal) ? 1 : 0;
            return chars / 4 * 3 + (chars % 4 == 0 ? 0 : chars % 4 - 1) - (chars % 4 == 0 ? padding : 0);
        }

        private void WriteImage(GltfImage image, byte[] bytes, string folder)
        {
            try
            {
                var root = Path.GetFullPath(folder);
                Directory.CreateDirectory(root);
                var stem = Path.GetFileNameWithoutExtension(m_Document.Path);
                var name = SafeName(stem) + "_image" + image.Index + (string.IsNullOrEmpty(image.Name) ? "" : "_" + SafeName(image.Name!));
                var extension = ExtensionOf(image.MimeType, bytes);
                for (var attempt = 1; attempt <= 1000; attempt++)
                {
                    var candidate = Path.GetFullPath(Path.Combine(root, name + (attempt > 1 ? "_" + attempt : "") + extension));
                    // Defence in depth: the name is sanitised, but the file must land inside the folder whatever happens.
                    if (!candidate.StartsWith(root.TrimEnd(Path.DirectorySeparatorChar) + Path.DirectorySeparatorChar, StringComparison.Ordinal))
                    {
                        m_Document.Diagnostics.Add(Severity.Error, GltfCodes.ExtractionFailed, image.Location, image.Describe() + " would be written outside " + root + ".", "not extracted");
                        return;
                    }
                    if (File.Exists(candidate))
                    {
                        if (!SameBytes(candidate, bytes)) continue;
                        Done(image, candidate, "extracted (identical file reused)");
                        return;
                    }
                    File.WriteAllBytes(candidate, bytes);
                    Done(image, candidate, "extracted");
                    return;
                }
                m_Document.Diagnostics.Add(Severity.Error, GltfCodes.ExtractionFailed, image.Location, "No free file name for " + image.Describe() + " in " + root + ".", "not extracted");
            }
            catch (Exception e) when (e is IOException || e is UnauthorizedAccessException || e is ArgumentException || e is NotSupportedException)
            {
                m_Document.Diagnostics.Add(Severity.Error, GltfCodes.ExtractionFailed, image.Location, image.Describe() + " could not be written to " + folder + ": " + e.Message, "not extracted");
            }
        }

        private void Done(GltfImage image, string path, string how)
        {
            image.ResolvedPath = path;
            image.ResolvedHow = how;
            m_Document.Diagnostics.Add(Severity.Info, GltfCodes.ImageExtracted, image.Location, image.Describe() + " was " + how + " to " + path + ".", null);
        }

        private static bool SameBytes(string path, byte[] bytes)
        {
            var info = new FileInfo(path);
            if (info.Length != bytes.Length) return false;
            var existing = File.ReadAllBytes(path);
            for (var i = 0; i < bytes.Length; i++)
                if (existing[i] != bytes[i]) return false;
            return true;
        }

        /// <summary>Letters, digits, '_' and '-' only (no dots, no separators), at most 48 characters: never a path.</summary>
        internal static string SafeName(string name)
        {
            var safe = s_UnsafeName.Replace(name, "_").Trim('_');
            if (safe.Length > 48) safe = safe.Substring(0, 48);
            return safe.Length == 0 ? "image" : safe;
        }

        private static string ExtensionOf(string? mime, byte[] bytes)
        {
            switch (mime)
            {
                case "image/png": return ".png";
                case "image/jpeg": return ".jpg";
                case "image/webp": return ".webp";
                case "image/ktx2": return ".ktx2";
            }
            if (bytes.Length >= 4 && bytes[0] == 0x89 && bytes[1] == (byte)'P' && bytes[2] == (byte)'N' && bytes[3] == (byte)'G') return ".png";
            if (bytes.Length >= 3 && bytes[0] == 0xFF && bytes[1] == 0xD8 && bytes[2] == 0xFF) return ".jpg";
            if (bytes.Length >= 12 && Encoding.ASCII.GetString(bytes, 8, 4) == "WEBP") return ".webp";
            return ".bin";
        }
    }
}

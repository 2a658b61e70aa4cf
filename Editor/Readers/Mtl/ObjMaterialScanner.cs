using System;
using System.Collections.Generic;
using System.Text;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.IO;
using MaterialConverter.Model.Textures;
using MaterialConverter.Readers.Text;

namespace MaterialConverter.Readers.Mtl
{
    /// <summary>
    /// Reads an OBJ only for what concerns materials: <c>mtllib</c> (all of them, several names per line), <c>usemtl</c>
    /// (in order, with lines) and the exporter header comment. Every other line is skipped on its first bytes and never
    /// decoded, so a 100 MB mesh scans in the time it takes to find its line ends.
    /// <para>
    /// An mtllib line is first tried as ONE file name (Blender 3.3 writes <c>mtllib blender_331_space texture_0_mtl.mtl</c>
    /// for a file with a space), then split at unescaped blanks (<c>a.mtl b\ c.mtl</c> is two names, as tinyobjloader
    /// reads it), each name being the longest run of words that names an existing file (obj2gltf and Blender read names
    /// with spaces). When no mtllib resolves, an .mtl with the OBJ's own name beside it is used (Blender, assimp: "implicit
    /// MTL"), with an Info diagnostic.
    /// </para>
    /// </summary>
    public static class ObjMaterialScanner
    {
        /// <summary>Scans an OBJ's bytes (syntax only; call <see cref="ResolveLibraries"/> to find the files).</summary>
        public static ObjScanResult Scan(byte[] bytes, string fileName, ObjScanOptions? options = null)
        {
            options ??= new ObjScanOptions();
            var result = new ObjScanResult(fileName);
            if (bytes.LongLength > options.MaxFileSize)
            {
                result.Diagnostics.Add(Severity.Error, ObjCodes.FileTooLarge, new SourceLocation(fileName),
                    "file is " + bytes.LongLength + " bytes; the limit is " + options.MaxFileSize, "scanned nothing");
                return result;
            }
            var data = bytes;
            var start = 0;
            if (IsUtf16(bytes))
            {
                var decoded = TextDecoder.Decode(bytes);
                data = System.Text.Encoding.UTF8.GetBytes(decoded.Text);
                result.Encoding = decoded.Encoding;
                result.Diagnostics.Add(Severity.Info, ObjCodes.Encoding, new SourceLocation(fileName),
                    "the OBJ is " + decoded.Encoding + (decoded.GuessedWithoutBom ? " without a byte-order mark" : ""), "decoded it");
            }
            else if (bytes.Length >= 3 && bytes[0] == 0xEF && bytes[1] == 0xBB && bytes[2] == 0xBF)
            {
                start = 3;
            }
            new Scanner(data, start, result, options).Run();
            return result;
        }

        /// <summary>Reads an OBJ through <see cref="ObjScanOptions.FileSystem"/>, scans it and resolves its libraries.</summary>
        public static ObjScanResult ScanFile(string path, ObjScanOptions? options = null)
        {
            options ??= new ObjScanOptions();
            var fileSystem = options.FileSystem;
            var length = fileSystem.GetFileLength(path);
            if (length > options.MaxFileSize)
            {
                var refused = new ObjScanResult(path);
                refused.Diagnostics.Add(Severity.Error, ObjCodes.FileTooLarge, new SourceLocation(path), "file is " + length + " bytes; the limit is " + options.MaxFileSize, "scanned nothing");
                return refused;
            }
            if (length < 0) return Failed(path, "file not found");
            byte[] bytes;
            try
            {
                bytes = fileSystem.ReadAllBytes(path);
            }
            catch (Exception e) when (FileErrors.IsFileSystemError(e))
            {
                return Failed(path, e.Message);
            }
            var result = Scan(bytes, path, options);
            ResolveLibraries(result, path, fileSystem, options.UseImplicitLibrary);
            return result;
        }

        /// <summary>
        /// Fills <see cref="ObjScanResult.Libraries"/> from the mtllib statements, relative to the OBJ at
        /// <paramref name="objPath"/>, and adds the implicit library when none resolves and <paramref name="useImplicit"/>.
        /// </summary>
        public static void ResolveLibraries(ObjScanResult result, string objPath, IFileSystem fileSystem, bool useImplicit = true)
        {
            var objFile = PathText.Normalize(fileSystem.GetFullPath(objPath));
            var folder = PathText.GetDirectory(objFile) ?? "";
            var resolver = new TextureResolver(fileSystem, TextureResolverOptions.NearbyOnly());
            result.Libraries.Clear();
            var found = 0;
            foreach (var statement in result.MtlLibStatements)
            {
                if (statement.Text.Length == 0)
                {
                    result.Diagnostics.Add(Severity.Error, ObjCodes.EmptyMtllib, statement.Location, "mtllib without a file name", "ignored it");
                    continue;
                }
                var whole = resolver.Resolve(statement.Text, folder);
                if (whole.Found)
                {
                    found += Add(result, statement, Unescape(statement.Text), whole) ? 1 : 0;
                    continue;
                }
                var words = SplitNames(statement.Text);
                if (words.Count <= 1)
                {
                    Add(result, statement, words.Count == 1 ? words[0] : statement.Text, whole);
                    continue;
                }
                var foundHere = 0;
                var names = 0;
                for (var i = 0; i < words.Count; names++)
                {
                    var (name, next, resolution) = LongestExistingRun(words, i, folder, resolver);
                    if (Add(result, statement, name, resolution)) foundHere++;
                    i = next;
                }
                if (foundHere == 0)
                    result.Diagnostics.Add(Severity.Info, ObjCodes.LineUnresolved, statement.Location,
                        "none of the " + names + " names on this mtllib line exists, nor the whole line as one file name ('" + statement.Text + "')", "no library from this line");
                found += foundHere;
            }
            if (found > 0 || !useImplicit) return;

            var implicitName = PathText.GetFileNameWithoutExtension(objFile) + ".mtl";
            var implicitFile = resolver.Resolve(implicitName, folder);
            if (!implicitFile.Found) return;
            var location = new SourceLocation(result.FileName);
            result.Libraries.Add(new ObjMaterialLibraryReference(implicitName, location, implicitFile.ResolvedPath, "beside the OBJ, same name", true));
            result.Diagnostics.Add(Severity.Info, ObjCodes.ImplicitLibrary, location,
                (result.MtlLibStatements.Count == 0 ? "the OBJ names no mtllib" : "no mtllib of the OBJ exists") + "; " + implicitName + " sits beside it (implicit MTL)",
                "used " + implicitFile.ResolvedPath);
        }

        /// <summary>Reports usemtl names that none of the libraries defines (a bare usemtl, meaning "no material", is not reported).</summary>
        public static void ReportUndefinedMaterials(ObjScanResult result, IReadOnlyList<MtlLibrary> libraries)
        {
            var reported = new HashSet<string>(StringComparer.Ordinal);
            foreach (var use in result.MaterialUses)
            {
                if (use.Text.Length == 0 || reported.Contains(use.Text)) continue;
                var defined = false;
                foreach (var library in libraries)
                    if (library.Find(use.Text) != null)
                    {
                        defined = true;
                        break;
                    }
                if (defined) continue;
                reported.Add(use.Text);
                result.Diagnostics.Add(Severity.Lost, ObjCodes.UndefinedMaterial, use.Location, "usemtl '" + use.Text + "' is not defined in any of the " + libraries.Count + " MTL libraries",
                    "faces using it get no material from the MTL");
            }
        }

        private static ObjScanResult Failed(string path, string reason)
        {
            var failed = new ObjScanResult(path);
            failed.Diagnostics.Add(Severity.Error, ObjCodes.ReadFailed, new SourceLocation(path), "could not read the file: " + reason, "scanned nothing");
            return failed;
        }

        private static bool Add(ObjScanResult result, ObjStatement statement, string name, TextureResolution resolution)
        {
            if (!resolution.Found)
            {
                result.Libraries.Add(new ObjMaterialLibraryReference(name, statement.Location, null, null, false));
                result.Diagnostics.Add(Severity.Lost, ObjCodes.MissingLibrary, statement.Location, "mtllib '" + name + "' does not exist; looked at " + string.Join(", ", resolution.Tried),
                    "its materials are not read");
                return false;
            }
            foreach (var library in result.Libraries)
                if (string.Equals(library.ResolvedPath, resolution.ResolvedPath, StringComparison.Ordinal))
                {
                    result.Diagnostics.Add(Severity.Info, ObjCodes.DuplicateLibrary, statement.Location, "mtllib '" + name + "' is named more than once", "read it once");
                    return true;
                }
            result.Libraries.Add(new ObjMaterialLibraryReference(name, statement.Location, resolution.ResolvedPath, resolution.How, false));
            if (resolution.Kind != TextureResolutionKind.AsWritten)
                result.Diagnostics.Add(Severity.Info, ObjCodes.LibraryFoundElsewhere, statement.Location, "mtllib '" + name + "' found " + resolution.How + ": " + resolution.ResolvedPath, "used that file");
            return true;
        }

        /// <summary>
        /// The library name that starts at word <paramref name="from"/>: the longest run of words that names an existing file
        /// (<c>mtllib my materials.mtl other.mtl</c> is "my materials.mtl" and "other.mtl" when those exist), else, as obj2gltf
        /// groups names, the words up to the next one ending in ".mtl" (the rest of the line when none does).
        /// </summary>
        private static (string name, int next, TextureResolution resolution) LongestExistingRun(List<string> words, int from, string folder, TextureResolver resolver)
        {
            for (var end = words.Count; end > from; end--)
            {
                var candidate = string.Join(" ", words.GetRange(from, end - from));
                var resolution = resolver.Resolve(candidate, folder);
                if (resolution.Found) return (candidate, end, resolution);
            }
            var last = from;
            while (last < words.Count - 1 && !words[last].EndsWith(".mtl", StringComparison.OrdinalIgnoreCase)) last++;
            var name = string.Join(" ", words.GetRange(from, last + 1 - from));
            return (name, last + 1, resolver.Resolve(name, folder));
        }

        /// <summary>Splits an mtllib line at blanks that are not escaped (<c>a\ b.mtl</c>) nor quoted.</summary>
        private static List<string> SplitNames(string text)
        {
            var names = new List<string>();
            var current = new StringBuilder();
            var quoted = false;
            for (var i = 0; i < text.Length; i++)
            {
                var c = text[i];
                if (c == '\\' && i + 1 < text.Length && (text[i + 1] == ' ' || text[i + 1] == '\t'))
                {
                    current.Append(text[++i]);
                }
                else if (c == '"')
                {
                    quoted = !quoted;
                }
                else if ((c == ' ' || c == '\t') && !quoted)
                {
                    if (current.Length > 0) names.Add(current.ToString());
                    current.Clear();
                }
                else
                {
                    current.Append(c);
                }
            }
            if (current.Length > 0) names.Add(current.ToString());
            return names;
        }

        private static string Unescape(string text)
        {
            var unescaped = text.Replace("\\ ", " ");
            return unescaped.Length >= 2 && unescaped[0] == '"' && unescaped[unescaped.Length - 1] == '"' ? unescaped.Substring(1, unescaped.Length - 2) : unescaped;
        }

        private static bool IsUtf16(byte[] b)
            => (b.Length >= 2 && ((b[0] == 0xFF && b[1] == 0xFE) || (b[0] == 0xFE && b[1] == 0xFF)))
               || (b.Length >= 4 && ((b[0] != 0 && b[1] == 0 && b[2] != 0 && b[3] == 0) || (b[0] == 0 && b[1] != 0 && b[2] == 0 && b[3] != 0)));

        /// <summary>The line loop over raw bytes; only comment-header, mtllib and usemtl lines are decoded.</summary>
        private sealed class Scanner
        {
            private readonly byte[] m_Data;
            private readonly int m_Start;
            private readonly ObjScanResult m_Result;
            private readonly ObjScanOptions m_Options;
            private readonly StringBuilder m_Header = new StringBuilder();
            private int m_InvalidBytes;
            private int m_FirstInvalidLine;

            public Scanner(byte[] data, int start, ObjScanResult result, ObjScanOptions options)
            {
                m_Data = data;
                m_Start = start;
                m_Result = result;
                m_Options = options;
            }

            public void Run()
            {
                var data = m_Data;
                var n = data.Length;
                var pos = m_Start;
                var line = 0;
                var inHeader = true;
                while (pos < n)
                {
                    line++;
                    var eol = FindEol(pos);
                    var p = pos;
                    while (p < eol && (data[p] == ' ' || data[p] == '\t')) p++;
                    if (p < eol && data[p] == '#')
                    {
                        if (inHeader) AppendHeader(p, eol);
                        pos = AfterEol(eol);
                        continue;
                    }
                    if (p < eol)
                    {
                        if (inHeader) Finish(ref inHeader);
                        var keyword = Keyword(p, eol);
                        if (keyword != null)
                        {
                            var startLine = line;
                            var text = Collect(p + 6, ref eol, ref line);
                            if (text != null && keyword == "mtllib") text = StripComment(text);
                            if (text == null)
                                m_Result.Diagnostics.Add(Severity.Error, ObjCodes.LineTooLong, SourceLocation.At(m_Result.FileName, startLine, 1),
                                    keyword + " line longer than " + m_Options.MaxLineLength + " characters", "skipped it");
                            else
                                (keyword == "usemtl" ? m_Result.MaterialUses : m_Result.MtlLibStatements).Add(new ObjStatement(text, SourceLocation.At(m_Result.FileName, startLine, p - pos + 1)));
                        }
                        else
                        {
                            while (Continues(pos, eol) && AfterEol(eol) < n)
                            {
                                pos = AfterEol(eol);
                                eol = FindEol(pos);
                                line++;
                            }
                        }
                    }
                    pos = AfterEol(eol);
                }
                if (inHeader) Finish(ref inHeader);
                m_Result.LineCount = line;
                if (m_InvalidBytes > 0)
                    m_Result.Diagnostics.Add(Severity.Info, ObjCodes.Encoding, SourceLocation.At(m_Result.FileName, m_FirstInvalidLine),
                        m_InvalidBytes + " byte(s) in material names are not valid UTF-8", "decoded them as Windows-1252 / Latin-1");
            }

            private void Finish(ref bool inHeader)
            {
                inHeader = false;
                m_Result.HeaderComment = m_Header.ToString();
                m_Result.Exporter = WavefrontExporter.Detect(m_Result.HeaderComment);
            }

            private int FindEol(int pos)
            {
                var index = m_Data.AsSpan(pos).IndexOfAny((byte)'\r', (byte)'\n');
                return index < 0 ? m_Data.Length : pos + index;
            }

            private int AfterEol(int eol)
            {
                if (eol >= m_Data.Length) return m_Data.Length;
                return m_Data[eol] == '\r' && eol + 1 < m_Data.Length && m_Data[eol + 1] == '\n' ? eol + 2 : eol + 1;
            }

            private bool Continues(int start, int eol)
            {
                var i = eol - 1;
                while (i >= start && (m_Data[i] == ' ' || m_Data[i] == '\t')) i--;
                return i >= start && m_Data[i] == '\\';
            }

            /// <summary>"mtllib" or "usemtl" (any case) followed by a blank or the line end, else null.</summary>
            private string? Keyword(int p, int eol)
            {
                if (eol - p < 6 || (p + 6 < eol && m_Data[p + 6] != ' ' && m_Data[p + 6] != '\t')) return null;
                if (Matches(p, "mtllib")) return "mtllib";
                if (Matches(p, "usemtl")) return "usemtl";
                return null;
            }

            private bool Matches(int p, string word)
            {
                for (var i = 0; i < word.Length; i++)
                    if ((m_Data[p + i] | 0x20) != word[i]) return false;
                return true;
            }

            /// <summary>The statement's argument text, joined over backslash continuations, decoded and trimmed; null when too long.</summary>
            private string? Collect(int from, ref int eol, ref int line)
            {
                var bytes = new List<byte>();
                var start = from;
                while (true)
                {
                    var continued = Continues(start, eol);
                    var end = eol;
                    if (continued)
                    {
                        end = eol - 1;
                        while (m_Data[end] != '\\') end--;
                    }
                    for (var i = start; i < end; i++) bytes.Add(m_Data[i]);
                    if (!continued || AfterEol(eol) >= m_Data.Length) break;
                    bytes.Add((byte)' ');
                    start = AfterEol(eol);
                    eol = FindEol(start);
                    line++;
                }
                if (bytes.Count > m_Options.MaxLineLength) return null;
                var array = bytes.ToArray();
                var decoded = TextDecoder.Decode(array);
                if (decoded.InvalidByteCount > 0)
                {
                    if (m_InvalidBytes == 0) m_FirstInvalidLine = line;
                    m_InvalidBytes += decoded.InvalidByteCount;
                }
                return decoded.Text.Trim();
            }

            /// <summary>
            /// In mtllib, a " #..." after a name that already ends in an extension is a comment; otherwise '#' belongs to the
            /// name. usemtl names keep every '#' (3ds Max names materials "Material #25").
            /// </summary>
            private static string StripComment(string text)
            {
                for (var i = 1; i < text.Length; i++)
                    if (text[i] == '#' && (text[i - 1] == ' ' || text[i - 1] == '\t') && PathText.HasExtension(text.Substring(0, i).TrimEnd()))
                        return text.Substring(0, i).TrimEnd();
                return text;
            }

            private void AppendHeader(int p, int eol)
            {
                var end = eol;
                while (end > p && (m_Data[end - 1] == ' ' || m_Data[end - 1] == '\t')) end--;
                if (m_Header.Length > 0) m_Header.Append('\n');
                m_Header.Append(TextDecoder.Decode(m_Data, p, end - p).Text);
            }
        }
    }
}

using System;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.IO;
using MaterialConverter.Model.Textures;
using MaterialConverter.Readers.Text;

namespace MaterialConverter.Readers.Mtl
{
    /// <summary>
    /// Reads Wavefront MTL material libraries into <see cref="MaterialConverter.Model.Source.SourceMaterial"/> records: every statement of the
    /// specification (File Formats 4.2, 1995), the PBR extension (Pr Pm Ps Pc Pcr aniso anisor, map_Pr..., norm), every map
    /// option with its arity, and the quirks of real exporters (names with spaces and '#', Latin-1 bytes, UTF-16, line
    /// continuations, misspelled newmtl). It reads bytes the caller supplies, never a path of its own choosing; it never
    /// throws on bad data: problems become located diagnostics (<see cref="MtlCodes"/>) and reading goes on.
    /// <para>
    /// Property names are canonical (<c>Kd</c>, <c>Tf</c> for Kt, <c>d</c> plus <c>d_halo</c>, <c>map_Kd</c>, <c>bump</c> for
    /// map_Bump/map_bump/bump, <c>disp</c>, <c>decal</c>, <c>refl</c>, <c>norm</c> for map_norm); a texture's slot is the same
    /// canonical name. Unknown statements keep the keyword as written. Values are kept as written (an XYZ colour keeps its
    /// numbers, marked <see cref="XyzQualifier"/>; no range is applied): their meaning is the interpreter's. See
    /// Documentation~/diagnostics-mtl.md.
    /// </para>
    /// </summary>
    public static class MtlReader
    {
        /// <summary>The value of <see cref="MaterialConverter.Model.Source.SourceMaterial.Format"/>.</summary>
        public const string Format = "mtl";
        /// <summary>Flavour of a material using only the 1995 statements (and Ke, norm, which classic pipelines also write).</summary>
        public const string ClassicFlavour = "MTL classic";
        /// <summary>Flavour of a material with any PBR extension statement: Pr Pm Ps Pc Pcr aniso anisor map_Pr map_Pm map_Ps map_Pc map_Pcr.</summary>
        public const string PbrFlavour = "MTL PBR";
        /// <summary>The <see cref="MaterialConverter.Model.Source.SourceValue.Qualifier"/> of a colour written in CIE XYZ (<c>Kd xyz x y z</c>), kept as written.</summary>
        public const string XyzQualifier = "xyz";

        /// <summary>Reads an MTL file's bytes; <paramref name="fileName"/> is only used to name locations.</summary>
        public static MtlLibrary Read(byte[] bytes, string fileName, MtlReaderOptions? options = null) => Read(bytes, fileName, options, null);

        private static MtlLibrary Read(byte[] bytes, string fileName, MtlReaderOptions? options, Func<string, bool>? fileExists)
        {
            options ??= new MtlReaderOptions();
            var library = new MtlLibrary(fileName);
            if (bytes.LongLength > options.MaxFileSize)
            {
                library.Diagnostics.Add(Severity.Error, MtlCodes.FileTooLarge, new SourceLocation(fileName),
                    "file is " + bytes.LongLength + " bytes; the limit is " + options.MaxFileSize, "read nothing");
                return library;
            }
            var decoded = TextDecoder.Decode(bytes);
            library.Encoding = decoded.Encoding;
            if (decoded.InvalidByteCount > 0)
                library.Diagnostics.Add(Severity.Info, MtlCodes.NotUtf8, new SourceLocation(fileName, decoded.FirstInvalidLine, 0, null, decoded.FirstInvalidByteOffset),
                    decoded.InvalidByteCount + " byte(s) are not valid UTF-8", "decoded them as Windows-1252 / Latin-1");
            if (decoded.GuessedWithoutBom)
                library.Diagnostics.Add(Severity.Info, MtlCodes.Utf16WithoutBom, new SourceLocation(fileName), "UTF-16 text without a byte-order mark", "decoded it as " + decoded.Encoding);
            new MtlParser(ControlCharacters.Replace(decoded.Text, fileName, MtlCodes.ControlCharacter, library.Diagnostics), library, options, fileExists).Parse();
            return library;
        }

        /// <summary>Reads MTL text that is already decoded (tests, editor buffers).</summary>
        public static MtlLibrary Read(string text, string fileName, MtlReaderOptions? options = null)
        {
            var library = new MtlLibrary(fileName);
            new MtlParser(ControlCharacters.Replace(text, fileName, MtlCodes.ControlCharacter, library.Diagnostics), library, options ?? new MtlReaderOptions()).Parse();
            return library;
        }

        /// <summary>
        /// Reads an MTL file through <see cref="MtlReaderOptions.FileSystem"/>, refusing files over the size limit before
        /// reading them, and looks up its textures with <see cref="MtlReaderOptions.ResolveTexture"/> (relative to the MTL's
        /// folder, with <see cref="MtlReaderOptions.ModelFolder"/> as the model's).
        /// </summary>
        public static MtlLibrary ReadFile(string path, MtlReaderOptions? options = null)
        {
            options ??= new MtlReaderOptions();
            var fileSystem = options.FileSystem;
            var length = fileSystem.GetFileLength(path);
            if (length < 0) return Failed(path, "file not found");
            if (length > options.MaxFileSize)
            {
                var refused = new MtlLibrary(path);
                refused.Diagnostics.Add(Severity.Error, MtlCodes.FileTooLarge, new SourceLocation(path),
                    "file is " + length + " bytes; the limit is " + options.MaxFileSize, "read nothing");
                return refused;
            }
            byte[] bytes;
            try
            {
                bytes = fileSystem.ReadAllBytes(path);
            }
            catch (Exception e) when (FileErrors.IsFileSystemError(e))
            {
                return Failed(path, e.Message);
            }
            var lookup = options.ResolveTexture;
            var folder = PathText.GetDirectory(PathText.Normalize(fileSystem.GetFullPath(path))) ?? "";
            // Map names with spaces are settled against the same lookup that resolves the textures.
            var library = Read(bytes, path, options, lookup == null ? (Func<string, bool>?)null : name => lookup(name, folder, options.ModelFolder).Found);
            if (lookup == null) return library;
            foreach (var material in library.Materials)
                foreach (var texture in material.Textures)
                    TextureBinding.Resolve(texture, lookup, folder, options.ModelFolder, material.Diagnostics);
            return library;
        }

        private static MtlLibrary Failed(string path, string reason)
        {
            var library = new MtlLibrary(path);
            library.Diagnostics.Add(Severity.Error, MtlCodes.ReadFailed, new SourceLocation(path), "could not read the file: " + reason, "read nothing");
            return library;
        }
    }
}


namespace MaterialConverter.Readers.Mtl
{
    /// <summary>
    /// Stable diagnostic codes of the OBJ material scan (<see cref="ObjMaterialScanner"/>); documented in
    /// Documentation~/diagnostics-mtl.md. Never renumber, only add.
    /// </summary>
    internal static class ObjCodes
    {
        /// <summary>Error: the OBJ is larger than <see cref="ObjScanOptions.MaxFileSize"/>; nothing was scanned.</summary>
        public const string FileTooLarge = "OBJ001";
        /// <summary>Error: the OBJ could not be read.</summary>
        public const string ReadFailed = "OBJ002";
        /// <summary>Info: the OBJ is not plain UTF-8 (UTF-16, or bytes decoded as Windows-1252 / Latin-1 in names).</summary>
        public const string Encoding = "OBJ003";
        /// <summary>Lost: an mtllib names a file that does not exist (as written, or by its name beside the OBJ).</summary>
        public const string MissingLibrary = "OBJ004";
        /// <summary>Info: no mtllib found a file, but an .mtl with the OBJ's own name sits beside it ("implicit MTL"); it is used.</summary>
        public const string ImplicitLibrary = "OBJ005";
        /// <summary>Info: an mtllib file was found, but not exactly as written (letter case, decoded, by file name).</summary>
        public const string LibraryFoundElsewhere = "OBJ006";
        /// <summary>Error: an mtllib statement without a file name.</summary>
        public const string EmptyMtllib = "OBJ007";
        /// <summary>Info: the same library is named more than once; it is read once.</summary>
        public const string DuplicateLibrary = "OBJ008";
        /// <summary>Lost: a usemtl name that no library defines; those faces get no material from the MTL.</summary>
        public const string UndefinedMaterial = "OBJ009";
        /// <summary>Error: an mtllib or usemtl line longer than <see cref="ObjScanOptions.MaxLineLength"/>; skipped.</summary>
        public const string LineTooLong = "OBJ010";
        /// <summary>Info: no name on an mtllib line exists, nor the whole line as one file name (each name missing is an OBJ004).</summary>
        public const string LineUnresolved = "OBJ020";
    }
}

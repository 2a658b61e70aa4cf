
namespace MaterialConverter.Readers.Mtl
{
    /// <summary>
    /// Stable diagnostic codes of the MTL reader. The table in Documentation~/diagnostics-mtl.md gives each one's severity,
    /// meaning and what the reader did; never renumber, only add. Every code is reported with file:line:column.
    /// </summary>
    internal static class MtlCodes
    {
        /// <summary>Error: the file is larger than <see cref="MtlReaderOptions.MaxFileSize"/>; nothing was read.</summary>
        public const string FileTooLarge = "MTL001";
        /// <summary>Error: the file could not be read (I/O error, access denied).</summary>
        public const string ReadFailed = "MTL002";
        /// <summary>Info: bytes that are not valid UTF-8 were decoded as Windows-1252 / Latin-1 (old Windows exporters).</summary>
        public const string NotUtf8 = "MTL003";
        /// <summary>Info: UTF-16 text without a byte-order mark, recognised from its NUL bytes.</summary>
        public const string Utf16WithoutBom = "MTL004";
        /// <summary>Error: a line is longer than <see cref="MtlReaderOptions.MaxLineLength"/>; it was skipped.</summary>
        public const string LineTooLong = "MTL005";
        /// <summary>Error: more materials than <see cref="MtlReaderOptions.MaxMaterials"/>; reading stopped there.</summary>
        public const string TooManyMaterials = "MTL006";
        /// <summary>Lost: statements before the first newmtl belong to no material; ignored (one entry, counted).</summary>
        public const string StatementBeforeNewmtl = "MTL007";
        /// <summary>Approximated: an unknown keyword that looks like a misspelled newmtl (newmt1, nwemtl, newmtlName) started a new material.</summary>
        public const string MisspelledNewmtl = "MTL008";
        /// <summary>Info: a second material with the same name; both are kept (<see cref="MaterialConverter.Model.Source.SourceMaterial.DuplicateIndex"/>), usemtl finds the first.</summary>
        public const string DuplicateName = "MTL009";
        /// <summary>Info: newmtl without a name (Blender 2.61 writes "newmtl "); the material is kept with the empty name.</summary>
        public const string EmptyName = "MTL010";
        /// <summary>Info: a statement the reader does not know; kept as a text property under its own name (one entry per keyword and material, counted).</summary>
        public const string UnknownStatement = "MTL011";
        /// <summary>Error: a statement without its value; ignored.</summary>
        public const string MissingValue = "MTL012";
        /// <summary>Error: a value that is not a number (or not on/off); the statement was ignored.</summary>
        public const string InvalidValue = "MTL013";
        /// <summary>Error: NaN, infinity or a number too large for a double (1e999); the statement was ignored.</summary>
        public const string NotFinite = "MTL014";
        /// <summary>Approximated: a decimal comma ("0,8") read as a decimal point, as written by exporters in some locales.</summary>
        public const string DecimalComma = "MTL015";
        /// <summary>Info: more values than the statement takes; the extra ones were ignored.</summary>
        public const string ExtraValues = "MTL016";
        // MTL017-MTL022 say what a value means (ranges, two-value and XYZ colours, spectral curves, a fractional illum):
        // the interpreter raises them (MaterialConverter.Interpretation.Mtl.MtlInterpretationCodes), as the reader keeps values as written.
        /// <summary>Error: a map statement without a file name; ignored.</summary>
        public const string MissingFileName = "MTL023";
        /// <summary>Info: an unknown map option (no MTL reader applies it); skipped with the arguments that follow it, kept as written.</summary>
        public const string UnknownOption = "MTL024";
        /// <summary>Error: a map option whose argument is missing or invalid; the option was ignored.</summary>
        public const string BadOptionArgument = "MTL025";
        /// <summary>Info: map options written after the file name (tinyobjloader issue 85); read as options.</summary>
        public const string OptionsAfterFileName = "MTL026";
        /// <summary>Info: a map_ statement the reader does not know; kept as a texture in a slot named as written.</summary>
        public const string UnknownMapStatement = "MTL027";
        /// <summary>Info: a '#' kept as part of a file name because the text before it has no extension.</summary>
        public const string HashInFileName = "MTL028";
        // MTL029 (d and Tr disagree) is retired: the interpreter's MTL103 reports it once, with what it used.
        /// <summary>Info: a quoted file name whose closing quote is missing; the rest of the line was taken.</summary>
        public const string UnclosedQuote = "MTL030";
        /// <summary>A control character (NUL and other C0 codes but tab and line breaks) was read as a space.</summary>
        public const string ControlCharacter = "MTL031";
        /// <summary>A map's file name as read names no file, but a longer or shorter run of its words does (names with spaces); that file is used.</summary>
        public const string FileNameFromDisk = "MTL032";
    }
}


namespace MaterialConverter.Readers.Fbx
{
    /// <summary>
    /// The stable diagnostic codes of the FBX reader, documented in Documentation~/diagnostics-fbx.md. A code never changes
    /// meaning: 001-019 come from the binary and ASCII parsers, 020-039 from the document layer and material extraction.
    /// The interpreter's codes (FBX1xx) are in <c>FbxInterpretationCodes</c>.
    /// </summary>
    public static class FbxCodes
    {
        /// <summary>Error: the file is neither binary FBX (Kaydara magic) nor ASCII FBX; nothing was read.</summary>
        public const string NotFbx = "FBX001";

        /// <summary>Error: the binary header is damaged (its NUL bytes became spaces, as a text-mode transfer does); nothing was read.</summary>
        public const string DamagedHeader = "FBX002";

        /// <summary>Error: the binary version is older than 6000; the file is refused.</summary>
        public const string UnsupportedVersion = "FBX003";

        /// <summary>Error: FBX 5.x and older (no Objects/Connections layout) are not supported; nothing was read.</summary>
        public const string LegacyFormat = "FBX004";

        /// <summary>Info: a big-endian binary file (FBX SDK on PowerPC Macs); it was read with every number byte-swapped.</summary>
        public const string BigEndian = "FBX005";

        /// <summary>Error: a record or value ends beyond its parent record or the end of the file; the rest of that list was not read.</summary>
        public const string Truncated = "FBX006";

        /// <summary>Error: a record header is inconsistent (end offset before its content, property list longer than the record); the record was skipped.</summary>
        public const string BadRecord = "FBX007";

        /// <summary>Error: a property has an unknown type code or does not fit its property list; the record's remaining properties were dropped.</summary>
        public const string BadProperty = "FBX008";

        /// <summary>Error: records nest deeper than the limit (64, as ufbx); the deeper part was skipped.</summary>
        public const string TooDeep = "FBX009";

        /// <summary>Error: an array would inflate beyond the limit, or declares an impossible size; it was not decoded.</summary>
        public const string ArrayTooLarge = "FBX010";

        /// <summary>Error: an array's stored data is corrupt (bad zlib stream, wrong length, unknown encoding).</summary>
        public const string BadArray = "FBX011";

        /// <summary>Info: a list of child records does not end exactly at its declared end (missing or misplaced null record).</summary>
        public const string ListEnd = "FBX012";

        /// <summary>Error: the file could not be opened or read.</summary>
        public const string IoError = "FBX013";

        /// <summary>Error: ASCII syntax the reader cannot follow (unexpected character, unterminated string); it skipped to the next line.</summary>
        public const string AsciiSyntax = "FBX014";

        /// <summary>Error: the ASCII file ends inside an open <c>{</c> block.</summary>
        public const string UnclosedBlock = "FBX015";

        /// <summary>Info: a string is not valid UTF-8; its invalid bytes are shown as \xNN.</summary>
        public const string InvalidUtf8 = "FBX016";

        /// <summary>Error: the ASCII file is larger than the reader's limit; nothing was read.</summary>
        public const string FileTooLarge = "FBX017";

        /// <summary>Info: the binary version is newer than 7700, the newest the reader knows; it was read with the 7.5 layout.</summary>
        public const string NewerVersion = "FBX018";

        /// <summary>Info: the file has no Objects section or no Material objects.</summary>
        public const string NoMaterials = "FBX020";
        /// <summary>Two objects share an id; connections to it are ambiguous.</summary>
        public const string DuplicateObjectId = "FBX035";

        /// <summary>Info: a connection names an object the file does not define; it was ignored.</summary>
        public const string DanglingConnection = "FBX021";

        /// <summary>Error: connections form a cycle (a layered texture containing itself); the walk stopped there.</summary>
        public const string ConnectionCycle = "FBX022";

        /// <summary>Lost: a texture names no file and has no embedded content.</summary>
        public const string TextureWithoutFile = "FBX023";

        /// <summary>Lost: a material property is driven by something other than a texture (a procedural map, a shader node); it was not followed.</summary>
        public const string UnsupportedTextureSource = "FBX024";

        /// <summary>Info: a material property is animated; the value stored on the material (the rest pose) was used.</summary>
        public const string AnimatedProperty = "FBX025";

        /// <summary>Info: two materials have the same name; both were kept.</summary>
        public const string DuplicateName = "FBX026";

        /// <summary>Info: the file has no property template for materials or textures, so values it omits use the FBX SDK defaults.</summary>
        public const string NoTemplate = "FBX027";

        /// <summary>Info: embedded image content was written to the extraction folder.</summary>
        public const string EmbeddedExtracted = "FBX028";

        /// <summary>Lost: embedded content is larger than the extraction limit; it was not written.</summary>
        public const string EmbeddedTooLarge = "FBX029";

        /// <summary>Error: writing embedded content failed (I/O error, permissions).</summary>
        public const string EmbeddedWriteFailed = "FBX030";

        /// <summary>Info: an embedded file's name was unsafe (folders, '..', reserved characters) or taken, and was changed.</summary>
        public const string EmbeddedRenamed = "FBX031";

        /// <summary>Info: the texture is missing on disk but the FBX embeds it; extract embedded content to use it.</summary>
        public const string EmbeddedNotExtracted = "FBX032";

        /// <summary>Error: ASCII embedded content is not valid base64; it was not extracted.</summary>
        public const string BadBase64 = "FBX033";

        /// <summary>Info: a texture's file name was found only in a 3ds Max map parameter (OSL bitmap), not in FileName.</summary>
        public const string FileNameFromMapParameter = "FBX034";
    }
}


namespace MaterialConverter.Readers.UnityMaterial
{
    /// <summary>
    /// Diagnostic codes of reading Unity materials (.mat YAML and .meta GUID lookup in matconv; SerializedObject and the
    /// AssetDatabase in the editor) into snapshots (Documentation~/diagnostics-unity.md).
    /// Reader codes are UMAT0xx; the interpreters' are UMAT1xx (<see cref="MaterialConverter.Interpretation.Unity.UnityInterpretationCodes"/>).
    /// </summary>
    public static class UnityMaterialCodes
    {
        /// <summary>The file could not be read, or is larger than the limit.</summary>
        public const string FileUnreadable = "UMAT001";
        /// <summary>The YAML is malformed (with its line), or nests deeper than the limit.</summary>
        public const string InvalidYaml = "UMAT002";
        /// <summary>The file holds no Material document (class 21).</summary>
        public const string NoMaterial = "UMAT003";
        /// <summary>A material member has an unexpected shape (a colour without r/g/b, a float that is text); it is ignored.</summary>
        public const string WrongShape = "UMAT004";
        /// <summary>A value is not a finite number (NaN, Infinity); Unity writes Infinity for "no limit" in some pipeline properties.</summary>
        public const string NotFinite = "UMAT005";
        /// <summary>Which folder's .meta files resolve GUIDs, and how it was chosen (--project, an Assets folder, a package).</summary>
        public const string ProjectRoot = "UMAT006";
        /// <summary>No .meta file in the project has a texture's GUID.</summary>
        public const string GuidNotFound = "UMAT007";
        /// <summary>A texture's .meta was found but the image beside it is not there (Git LFS, left out of a copy).</summary>
        public const string AssetMissing = "UMAT008";
        /// <summary>A texture is one of Unity's built-in resources, which has no file.</summary>
        public const string BuiltinTexture = "UMAT009";
        /// <summary>The project scan stopped at its limit of .meta files; some GUIDs may be unresolved.</summary>
        public const string IndexTruncated = "UMAT010";
        /// <summary>A texture's .meta could not be read for importer settings (sRGB, wrap); Unity's defaults were assumed.</summary>
        public const string MetaUnreadable = "UMAT011";
        /// <summary>The editor was given a .mat outside the open project's Assets and Packages folders, which Unity cannot load.</summary>
        public const string NotInProject = "UMAT012";
        /// <summary>The material names no shader, or one that is not in the project (the editor tells; a .mat file alone cannot).</summary>
        public const string ShaderMissing = "UMAT013";
    }
}

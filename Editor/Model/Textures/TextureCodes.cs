
namespace MaterialConverter.Model.Textures
{
    /// <summary>
    /// Stable diagnostic codes of texture (and other referenced file) resolution. Each value is documented in
    /// Documentation~/diagnostics-mtl.md; never renumber, only add.
    /// </summary>
    public static class TextureCodes
    {
        /// <summary>Info: found as written except for letter case of a folder or the file name.</summary>
        public const string CaseDiffers = "TEX001";
        /// <summary>Info: found once the written path was decoded (%20, file:// URI, escaped spaces).</summary>
        public const string Decoded = "TEX002";
        /// <summary>Info: not where written; found relative to the model, by file name, or in a textures/ folder nearby.</summary>
        public const string FoundNearby = "TEX003";
        /// <summary>Info: found by file name in a configured search folder.</summary>
        public const string FoundInSearchFolder = "TEX004";
        /// <summary>Info: several files in the search folders have that name; the one whose path matches best was chosen.</summary>
        public const string Ambiguous = "TEX005";
        /// <summary>Info: not found anywhere; the message lists what was tried. Nothing is bound, nothing invented; the graph builder reports the loss (OCB001) where the texture is used.</summary>
        public const string Missing = "TEX006";
        /// <summary>Error: the written path is empty or cannot be a file name.</summary>
        public const string InvalidPath = "TEX007";
        /// <summary>Info: a configured search folder does not exist; it is skipped.</summary>
        public const string SearchFolderMissing = "TEX008";
        /// <summary>Info: the search-folder index reached its file or depth limit; files beyond it are not found by name.</summary>
        public const string SearchIndexTruncated = "TEX009";
    }
}

namespace MaterialConverter.Preview
{
    /// <summary>Diagnostic codes of the visual preview (Documentation~/preview-and-report.md).</summary>
    internal static class PreviewCodes
    {
        /// <summary>A texture exists but the preview cannot decode it (EXR, TIFF, DDS, a damaged file); a marked placeholder tint was drawn.</summary>
        public const string TextureNotDecoded = "PRV001";
        /// <summary>No source-side model exists for the material's format, so only the converted swatch was drawn and no difference measured.</summary>
        public const string SourceNotPreviewed = "PRV002";
    }
}

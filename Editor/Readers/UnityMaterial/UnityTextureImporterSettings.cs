namespace MaterialConverter.Readers.UnityMaterial
{
    /// <summary>
    /// The TextureImporter settings that change how Unity samples a texture, as a host read them: matconv from the texture's
    /// .meta, the editor from its <c>TextureImporter</c>. Null where the host does not know. <see cref="ApplyTo"/> holds the
    /// rules both follow, so a texture slot means the same whichever filled the snapshot.
    /// </summary>
    public sealed class UnityTextureImporterSettings
    {
        /// <summary>TextureImporterType.NormalMap (textureType 1 in a .meta).</summary>
        public const int NormalMapType = 1;

        /// <summary>sRGBTexture: whether Unity decodes the image from sRGB when sampling it.</summary>
        public bool? SrgbTexture { get; set; }
        /// <summary>TextureImporterType as its number (0 Default, 1 Normal map, ...).</summary>
        public int? TextureType { get; set; }
        public bool? FlipGreenChannel { get; set; }
        /// <summary>convertToNormalmap ("Create from Grayscale").</summary>
        public bool? ConvertToNormalMap { get; set; }
        /// <summary>heightmapScale ("Bumpiness"; heightScale in a .meta).</summary>
        public double? HeightmapScale { get; set; }
        /// <summary>TextureWrapMode as its number; -1 is the importer's "default".</summary>
        public int? WrapU { get; set; }
        public int? WrapV { get; set; }

        public void ApplyTo(UnityTextureProperty texture)
        {
            if (SrgbTexture != null) texture.Srgb = SrgbTexture;
            if (TextureType != null)
            {
                texture.IsNormalMap = TextureType == NormalMapType;
                // The Normal map texture type is always sampled linearly, whatever sRGBTexture says.
                if (TextureType == NormalMapType) texture.Srgb = false;
            }
            if (FlipGreenChannel != null) texture.FlipGreenChannel = FlipGreenChannel;
            if (ConvertToNormalMap != null) texture.ConvertToNormalMap = ConvertToNormalMap;
            if (HeightmapScale != null && !double.IsNaN(HeightmapScale.Value) && !double.IsInfinity(HeightmapScale.Value)) texture.HeightmapScale = HeightmapScale;
            texture.WrapU = Wrap(WrapU);
            texture.WrapV = Wrap(WrapV);
        }

        /// <summary>TextureWrapMode Repeat, Clamp, Mirror, MirrorOnce; -1 ("the default") and anything else is Repeat.</summary>
        private static UnityTextureWrap? Wrap(int? value)
        {
            if (value == null) return null;
            return value >= 0 && value <= 3 ? (UnityTextureWrap)value.Value : UnityTextureWrap.Repeat;
        }
    }
}

namespace MaterialConverter.Preview
{
    /// <summary>How big a swatch is. The scene itself (camera, lights, backdrop) is fixed so every swatch compares with every other.</summary>
    public sealed class SwatchOptions
    {
        public const int DefaultSize = 128;
        /// <summary>Beyond this a swatch is no longer a swatch; it bounds memory and time for a careless caller.</summary>
        public const int MaxSize = 1024;

        public int Width { get; set; } = DefaultSize;
        public int Height { get; set; } = DefaultSize;

        /// <summary>
        /// The texels each side of an image must keep for this swatch: one per pixel where the sphere shows the most of it
        /// (<see cref="SwatchScene.PixelsPerUvUnit"/>), at a UV scale of 1. Images are reduced to that as they are decoded
        /// (<see cref="TextureImage.ReductionFactor"/>); a map tiled more often samples a coarser level of it anyway.
        /// </summary>
        public int TexelsNeeded => (int)System.Math.Ceiling(SwatchScene.PixelsPerUvUnit(ClampedHeight));

        internal int ClampedWidth => Clamp(Width);
        internal int ClampedHeight => Clamp(Height);

        private static int Clamp(int size) => size < 8 ? 8 : size > MaxSize ? MaxSize : size;
    }
}

using System;

namespace MaterialConverter.Preview
{
    /// <summary>
    /// A decoded image as the swatch renderer samples it: RGBA in the file's own encoding (sRGB-encoded for 8-bit colour
    /// files, linear for HDR), top row first. It is kept only as large as a swatch needs: reduced by a whole factor on
    /// creation (box filter) while each side stays at least the texels asked for (<see cref="SwatchOptions.TexelsNeeded"/>),
    /// and never larger than <see cref="MaxSize"/>. 8-bit images keep their bytes (4 per pixel), which a swatch samples
    /// through a table per colour space; HDR images keep floats, decoded once per colour space on first use.
    /// </summary>
    public sealed class TextureImage
    {
        /// <summary>The largest width or height kept; bigger images are reduced by a whole factor.</summary>
        public const int MaxSize = 512;

        private static readonly float[] s_SrgbToLinear = SrgbTable();
        private static readonly float[] s_Scaled = ScaledTable();

        private readonly byte[]? m_Bytes;
        private readonly float[]? m_Floats;
        private readonly object m_Lock = new object();
        private TexelLevel? m_Level;
        private TexelLevel? m_LinearLevel;

        private TextureImage(int width, int height, byte[]? bytes, float[]? floats, bool isLinear, bool isPlaceholder)
        {
            Width = width;
            Height = height;
            m_Bytes = bytes;
            m_Floats = floats;
            IsLinear = isLinear;
            IsPlaceholder = isPlaceholder;
        }

        public int Width { get; }
        public int Height { get; }
        /// <summary>A copy of the pixels as RGBA floats, rows top to bottom, values as encoded in the file (0..1, HDR above).</summary>
        public float[] Pixels
        {
            get
            {
                if (m_Floats != null) return (float[])m_Floats.Clone();
                var pixels = new float[m_Bytes!.Length];
                for (var i = 0; i < pixels.Length; i++) pixels[i] = m_Bytes[i] * (1f / 255f);
                return pixels;
            }
        }
        /// <summary>True when the values are already linear light (Radiance HDR); sRGB decoding then does nothing.</summary>
        public bool IsLinear { get; }
        /// <summary>True for the flat tint that stands in for an image that could not be loaded.</summary>
        public bool IsPlaceholder { get; }

        /// <summary>
        /// An 8-bit RGBA image (4 bytes per pixel, rows top to bottom), as PNG, JPEG and TGA decoders give it, reduced to what
        /// <paramref name="texelsNeeded"/> asks (0: only to <see cref="MaxSize"/>). An unreduced image keeps <paramref name="rgba"/> itself.
        /// </summary>
        public static TextureImage FromRgba8(int width, int height, byte[] rgba, int texelsNeeded = 0)
        {
            Check(width, height, rgba.Length, 4);
            var builder = new TextureImageBuilder(width, height, texelsNeeded);
            if (builder.Factor == 1) return new TextureImage(width, height, rgba, null, false, false);
            for (var y = 0; y < height; y++) builder.AddRow(rgba.AsSpan(y * width * 4, width * 4));
            return builder.Build();
        }

        /// <summary>A floating-point RGBA image; <paramref name="isLinear"/> for linear-light data such as Radiance HDR. NaN and infinities read as 0.</summary>
        public static TextureImage FromRgbaFloat(int width, int height, float[] rgba, bool isLinear, int texelsNeeded = 0)
        {
            Check(width, height, rgba.Length, 4);
            var factor = ReductionFactor(width, height, texelsNeeded);
            int w = Math.Max(1, width / factor), h = Math.Max(1, height / factor);
            var pixels = new float[w * h * 4];
            for (var y = 0; y < h; y++)
            for (var x = 0; x < w; x++)
            for (var c = 0; c < 4; c++)
            {
                float sum = 0;
                var count = 0;
                for (var sy = y * factor; sy < Math.Min(height, (y + 1) * factor); sy++)
                for (var sx = x * factor; sx < Math.Min(width, (x + 1) * factor); sx++)
                {
                    var v = rgba[(sy * width + sx) * 4 + c];
                    sum += float.IsNaN(v) || float.IsInfinity(v) ? 0f : v;
                    count++;
                }
                pixels[(y * w + x) * 4 + c] = sum / count;
            }
            return new TextureImage(w, h, null, pixels, isLinear, false);
        }

        /// <summary>
        /// The stand-in for an image that could not be loaded: one flat tint, mid grey for colour and 0.5 for data, so
        /// neither side of a comparison gains from it. Swatches that use one carry a corner mark (see <see cref="Swatch"/>).
        /// </summary>
        public static TextureImage Placeholder()
            => new TextureImage(1, 1, null, new[] { 0.5f, 0.5f, 0.5f, 1f }, false, true);

        /// <summary>
        /// The whole factor (a power of two) an image is reduced by: the first that brings both sides within
        /// <see cref="MaxSize"/>, then doubled while both sides keep at least <paramref name="texelsNeeded"/> texels.
        /// </summary>
        public static int ReductionFactor(int width, int height, int texelsNeeded)
        {
            var factor = 1;
            while (width / factor > MaxSize || height / factor > MaxSize) factor *= 2;
            if (texelsNeeded <= 0) return factor;
            while (width / (factor * 2) >= texelsNeeded && height / (factor * 2) >= texelsNeeded) factor *= 2;
            return factor;
        }

        /// <summary>This image reduced as <see cref="ReductionFactor"/> says for <paramref name="texelsNeeded"/>, or itself when it is small enough.</summary>
        public TextureImage Reduced(int texelsNeeded)
        {
            if (IsPlaceholder || ReductionFactor(Width, Height, texelsNeeded) == 1) return this;
            return m_Bytes != null ? FromRgba8(Width, Height, m_Bytes, texelsNeeded) : FromRgbaFloat(Width, Height, m_Floats!, IsLinear, texelsNeeded);
        }

        internal static TextureImage FromReducedBytes(int width, int height, byte[] rgba) => new TextureImage(width, height, rgba, null, false, false);

        /// <summary>What the image holds now: its pixels and every texel level and slope map built from them.</summary>
        internal long Bytes
        {
            get
            {
                long bytes = m_Bytes?.Length ?? (long)m_Floats!.Length * 4;
                lock (m_Lock) bytes += (m_Level?.Bytes ?? 0) + (m_LinearLevel?.Bytes ?? 0);
                return bytes;
            }
        }

        /// <summary>The full-size level of the mip chain, decoded to linear light or as stored; built once.</summary>
        internal TexelLevel Level(bool linear)
        {
            lock (m_Lock)
            {
                if (linear && m_LinearLevel != null) return m_LinearLevel;
                if (!linear && m_Level != null) return m_Level;
                var decode = linear && !IsLinear;
                TexelLevel level;
                if (m_Bytes != null)
                    // A table per space: the colour channels decoded (or scaled) once per code, alpha always scaled.
                    level = new TexelLevel(Width, Height, m_Bytes, decode ? s_SrgbToLinear : s_Scaled, s_Scaled);
                else
                {
                    var texels = new System.Numerics.Vector4[Width * Height];
                    var p = m_Floats!;
                    for (var i = 0; i < texels.Length; i++)
                    {
                        float r = p[i * 4], g = p[i * 4 + 1], bl = p[i * 4 + 2];
                        if (decode)
                        {
                            r = ColorMath.SrgbToLinear(r);
                            g = ColorMath.SrgbToLinear(g);
                            bl = ColorMath.SrgbToLinear(bl);
                        }
                        texels[i] = new System.Numerics.Vector4(r, g, bl, p[i * 4 + 3]);
                    }
                    level = new TexelLevel(Width, Height, texels);
                }
                if (linear) m_LinearLevel = level;
                else m_Level = level;
                return level;
            }
        }

        private static void Check(int width, int height, int length, int channels)
        {
            if (width <= 0 || height <= 0 || (long)width * height * channels != length)
                throw new ArgumentException("The pixel buffer does not match " + width + " x " + height + " x " + channels + ".");
        }

        /// <summary>The 256 8-bit codes as 0..1, the same floats as code x (1 / 255).</summary>
        private static float[] ScaledTable()
        {
            var table = new float[256];
            for (var i = 0; i < 256; i++) table[i] = i * (1f / 255f);
            return table;
        }

        /// <summary>The 256 8-bit codes decoded as <see cref="ColorMath.SrgbToLinear"/> decodes them, once.</summary>
        private static float[] SrgbTable()
        {
            var table = new float[256];
            for (var i = 0; i < 256; i++) table[i] = ColorMath.SrgbToLinear(i * (1f / 255f));
            return table;
        }
    }
}

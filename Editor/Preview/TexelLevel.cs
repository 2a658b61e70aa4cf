using System;
using System.Buffers;
using System.Collections.Generic;
using System.Numerics;
using System.Runtime.CompilerServices;
using MaterialConverter.Model.Source;

namespace MaterialConverter.Preview
{
    /// <summary>
    /// One level of a <see cref="TextureImage"/>'s mip chain, in linear light or as stored: RGBA texels top row first,
    /// each level a 2 x 2 box filter of the one above, filtered in the space it is sampled in (so colour maps are
    /// averaged as light, not as sRGB codes). A swatch samples the coarsest level that still has a texel per pixel:
    /// less aliasing, and a working set that stays in cache.
    /// An 8-bit image's first level is its own bytes read through a table per channel (<see cref="Texel"/>), not a float
    /// copy: a swatch samples each map some 30,000 times, fewer than the 65,000 texels of a 256-pixel map a copy would
    /// decode, and a copy is 16 bytes a texel (1 MB a map) to hold. Coarser levels, a quarter of the size each, are floats.
    /// A bump map's slopes are a map of their own, built on first use (<see cref="Slopes"/>): a map shared by many
    /// materials is sampled by every swatch of each.
    /// </summary>
    internal sealed class TexelLevel
    {
        private readonly Vector4[]? m_Texels;
        private readonly byte[]? m_Codes;
        private readonly float[]? m_ColourTable, m_AlphaTable;
        private readonly object m_Lock = new object();
        private readonly Dictionary<int, Vector2[]> m_Slopes = new Dictionary<int, Vector2[]>();
        private TexelLevel? m_Next;

        public TexelLevel(int width, int height, Vector4[] texels)
        {
            Width = width;
            Height = height;
            m_Texels = texels;
        }

        /// <summary>A level read from 8-bit RGBA <paramref name="codes"/>: colour through <paramref name="colourTable"/>, alpha through <paramref name="alphaTable"/> (256 entries each).</summary>
        public TexelLevel(int width, int height, byte[] codes, float[] colourTable, float[] alphaTable)
        {
            Width = width;
            Height = height;
            m_Codes = codes;
            m_ColourTable = colourTable;
            m_AlphaTable = alphaTable;
        }

        public int Width { get; }
        public int Height { get; }

        /// <summary>What this level holds of its own (8-bit codes belong to the image), its slope maps and the coarser levels built so far.</summary>
        public long Bytes
        {
            get
            {
                lock (m_Lock) return (m_Texels != null ? (long)m_Texels.Length * 16 : 0) + (long)Width * Height * 8 * m_Slopes.Count + (m_Next?.Bytes ?? 0);
            }
        }

        /// <summary>The texel at <paramref name="index"/> (row x <see cref="Width"/> + column).</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public Vector4 Texel(int index)
        {
            var codes = m_Codes;
            if (codes == null) return m_Texels![index];
            var colour = m_ColourTable!;
            var p = index * 4;
            return new Vector4(colour[codes[p]], colour[codes[p + 1]], colour[codes[p + 2]], m_AlphaTable![codes[p + 3]]);
        }

        /// <summary>Whether there is a coarser level: this one is larger than 1 x 1.</summary>
        public bool HasNext => Width > 1 || Height > 1;
        /// <summary>The size of the next coarser level, known before it is built.</summary>
        public int NextWidth => Math.Max(1, Width / 2);
        public int NextHeight => Math.Max(1, Height / 2);

        /// <summary>The next coarser level (half the size, at least 1 x 1), built on first use, or null when this one is 1 x 1.</summary>
        public TexelLevel? Next
        {
            get
            {
                if (!HasNext) return null;
                lock (m_Lock) return m_Next ?? (m_Next = Halve());
            }
        }

        /// <summary>
        /// Central differences of one scalar channel, in height per texel: X towards the next column, Y towards the next
        /// row (down). Built once per channel and edge mode, so a bump lookup is one bilinear fetch, not sixteen texels.
        /// </summary>
        public Vector2[] Slopes(TextureChannel channel, bool clamp)
        {
            var key = ((int)channel << 1) | (clamp ? 1 : 0);
            lock (m_Lock)
            {
                if (m_Slopes.TryGetValue(key, out var cached)) return cached;
                var count = Width * Height;
                // The heights are needed only while the slopes are built: a pooled buffer, not an allocation per bump map.
                var heights = ArrayPool<float>.Shared.Rent(count);
                try
                {
                    for (var i = 0; i < count; i++) heights[i] = TextureSampler.ScalarOf(Texel(i), channel);
                    var slopes = new Vector2[count];
                    for (var y = 0; y < Height; y++)
                    {
                        int up = Neighbour(y - 1, Height, clamp), down = Neighbour(y + 1, Height, clamp);
                        var dyScale = Spacing(up, down, clamp);
                        for (var x = 0; x < Width; x++)
                        {
                            int left = Neighbour(x - 1, Width, clamp), right = Neighbour(x + 1, Width, clamp);
                            var dx = (heights[y * Width + right] - heights[y * Width + left]) * Spacing(left, right, clamp);
                            var dy = (heights[down * Width + x] - heights[up * Width + x]) * dyScale;
                            slopes[y * Width + x] = new Vector2(dx, dy);
                        }
                    }
                    m_Slopes[key] = slopes;
                    return slopes;
                }
                finally
                {
                    ArrayPool<float>.Shared.Return(heights);
                }
            }
        }

        /// <summary>The neighbour of texel <paramref name="i"/> of <paramref name="n"/> on an axis: clamped to the edge, or wrapped.</summary>
        private static int Neighbour(int i, int n, bool clamp) => clamp ? Math.Max(0, Math.Min(n - 1, i)) : (i + n) % n;

        /// <summary>1 / the distance between two neighbours: 2 texels inside, 1 at a clamped edge, none on a 1-texel axis.</summary>
        private static float Spacing(int before, int after, bool clamp)
        {
            if (before == after) return 0;
            return !clamp || after - before == 2 ? 0.5f : 1f;
        }

        private TexelLevel Halve()
        {
            int w = NextWidth, h = NextHeight;
            var texels = new Vector4[w * h];
            for (var y = 0; y < h; y++)
            {
                // The last row and column of an odd size fold into the last texel, so nothing is dropped.
                int y0 = y * Height / h, y1 = (y + 1) * Height / h;
                for (var x = 0; x < w; x++)
                {
                    int x0 = x * Width / w, x1 = (x + 1) * Width / w;
                    var sum = Vector4.Zero;
                    for (var sy = y0; sy < y1; sy++)
                    for (var sx = x0; sx < x1; sx++)
                        sum += Texel(sy * Width + sx);
                    texels[y * w + x] = sum / ((y1 - y0) * (x1 - x0));
                }
            }
            return new TexelLevel(w, h, texels);
        }
    }
}

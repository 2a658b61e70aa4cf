using System;
using System.Collections.Generic;
using System.Numerics;
using MaterialConverter.Model.Source;

namespace MaterialConverter.Preview
{
    /// <summary>
    /// One level of a <see cref="TextureImage"/>'s mip chain, in linear light or as stored: RGBA texels top row first,
    /// each level a 2 x 2 box filter of the one above, filtered in the space it is sampled in (so colour maps are
    /// averaged as light, not as sRGB codes). A swatch samples the coarsest level that still has a texel per pixel:
    /// less aliasing, and a working set that stays in cache.
    /// </summary>
    internal sealed class TexelLevel
    {
        private readonly Dictionary<int, Vector4[]> m_Slopes = new Dictionary<int, Vector4[]>();
        private TexelLevel? m_Next;

        public TexelLevel(int width, int height, Vector4[] texels)
        {
            Width = width;
            Height = height;
            Texels = texels;
        }

        public int Width { get; }
        public int Height { get; }
        public Vector4[] Texels { get; }

        /// <summary>What this level holds: its texels, its slope maps and the coarser levels built so far.</summary>
        public long Bytes
        {
            get
            {
                lock (m_Slopes) return (long)Texels.Length * 16 * (1 + m_Slopes.Count) + (m_Next?.Bytes ?? 0);
            }
        }

        /// <summary>The next coarser level (half the size, at least 1 x 1), or null when this one is 1 x 1.</summary>
        public TexelLevel? Next
        {
            get
            {
                if (Width == 1 && Height == 1) return null;
                lock (m_Slopes) return m_Next ?? (m_Next = Halve());
            }
        }

        /// <summary>
        /// Central differences of one scalar channel, in height per texel: X towards the next column, Y towards the next
        /// row (down); Z and W are 0. Built once per channel and edge mode, so a bump lookup is one bilinear fetch, not four.
        /// </summary>
        public Vector4[] Slopes(TextureChannel channel, bool clamp)
        {
            var key = ((int)channel << 1) | (clamp ? 1 : 0);
            lock (m_Slopes)
            {
                if (m_Slopes.TryGetValue(key, out var cached)) return cached;
                var heights = new float[Texels.Length];
                for (var i = 0; i < heights.Length; i++) heights[i] = TextureSampler.ScalarOf(Texels[i], channel);
                var slopes = new Vector4[Texels.Length];
                for (var y = 0; y < Height; y++)
                {
                    int up = Neighbour(y - 1, Height, clamp), down = Neighbour(y + 1, Height, clamp);
                    var dyScale = Spacing(up, down, clamp);
                    for (var x = 0; x < Width; x++)
                    {
                        int left = Neighbour(x - 1, Width, clamp), right = Neighbour(x + 1, Width, clamp);
                        var dx = (heights[y * Width + right] - heights[y * Width + left]) * Spacing(left, right, clamp);
                        var dy = (heights[down * Width + x] - heights[up * Width + x]) * dyScale;
                        slopes[y * Width + x] = new Vector4(dx, dy, 0, 0);
                    }
                }
                m_Slopes[key] = slopes;
                return slopes;
            }
        }

        private static int Neighbour(int i, int n, bool clamp) => clamp ? Math.Max(0, Math.Min(n - 1, i)) : (i + n) % n;

        /// <summary>1 / the distance between two neighbours: 2 texels inside, 1 at a clamped edge, none on a 1-texel axis.</summary>
        private static float Spacing(int before, int after, bool clamp)
        {
            if (before == after) return 0;
            return !clamp || after - before == 2 ? 0.5f : 1f;
        }

        private TexelLevel Halve()
        {
            int w = Math.Max(1, Width / 2), h = Math.Max(1, Height / 2);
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
                        sum += Texels[sy * Width + sx];
                    texels[y * w + x] = sum / ((y1 - y0) * (x1 - x0));
                }
            }
            return new TexelLevel(w, h, texels);
        }
    }
}

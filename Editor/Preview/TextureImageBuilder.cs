using System;

namespace MaterialConverter.Preview
{
    /// <summary>
    /// Builds a <see cref="TextureImage"/> from 8-bit RGBA rows as a decoder produces them, top row first, box-filtering
    /// each block of <see cref="Factor"/> x <see cref="Factor"/> pixels as the rows arrive: a decoder that streams its rows
    /// here never holds the full-size image, only the reduced one and one row of sums. A side shorter than the factor (a
    /// 1 x 4096 gradient strip) is one block wide on that side.
    /// </summary>
    public sealed class TextureImageBuilder
    {
        private readonly int m_Width, m_Height;
        private readonly int m_BlockWidth, m_BlockHeight;
        private readonly uint m_BlockPixels;
        private readonly uint[] m_Sums;
        private readonly byte[] m_Reduced;
        private int m_Row;

        /// <param name="texelsNeeded">The texels each side must keep (<see cref="SwatchOptions.TexelsNeeded"/>); 0 reduces only to <see cref="TextureImage.MaxSize"/>.</param>
        public TextureImageBuilder(int width, int height, int texelsNeeded)
        {
            if (width <= 0 || height <= 0) throw new ArgumentException("An image has at least one pixel.");
            m_Width = width;
            m_Height = height;
            Factor = TextureImage.ReductionFactor(width, height, texelsNeeded);
            m_BlockWidth = Math.Min(Factor, width);
            m_BlockHeight = Math.Min(Factor, height);
            m_BlockPixels = (uint)(m_BlockWidth * m_BlockHeight);
            Width = width / m_BlockWidth;
            Height = height / m_BlockHeight;
            m_Sums = new uint[Width * 4];
            m_Reduced = new byte[Width * Height * 4];
        }

        /// <summary>The whole factor each side is reduced by.</summary>
        public int Factor { get; }
        /// <summary>The size of the image built.</summary>
        public int Width { get; }
        public int Height { get; }

        /// <summary>
        /// Adds the next row: <c>width x 4</c> bytes of <paramref name="rgba"/> from <paramref name="offset"/>. Rows and
        /// columns beyond the last whole block are dropped, as a whole-factor reduction does.
        /// </summary>
        public void AddRow(byte[] rgba, int offset)
        {
            if (m_Row >= m_Height) throw new InvalidOperationException("The image has only " + m_Height + " rows.");
            var y = m_Row++ / m_BlockHeight;
            if (y >= Height) return;
            var sums = m_Sums;
            if (Factor == 1)
                for (var i = 0; i < sums.Length; i++) sums[i] = rgba[offset + i];
            else
                for (var x = 0; x < Width; x++)
                {
                    var p = offset + x * m_BlockWidth * 4;
                    uint r = 0, g = 0, b = 0, a = 0;
                    for (var end = p + m_BlockWidth * 4; p < end; p += 4)
                    {
                        r += rgba[p];
                        g += rgba[p + 1];
                        b += rgba[p + 2];
                        a += rgba[p + 3];
                    }
                    sums[x * 4] += r;
                    sums[x * 4 + 1] += g;
                    sums[x * 4 + 2] += b;
                    sums[x * 4 + 3] += a;
                }
            if (m_Row % m_BlockHeight != 0) return;
            var half = m_BlockPixels / 2;
            var row = y * Width * 4;
            for (var i = 0; i < sums.Length; i++)
            {
                m_Reduced[row + i] = (byte)((sums[i] + half) / m_BlockPixels);
                sums[i] = 0;
            }
        }

        /// <summary>The reduced image; every row must have been added.</summary>
        public TextureImage Build()
        {
            if (m_Row < Height * m_BlockHeight) throw new InvalidOperationException("Only " + m_Row + " of " + m_Height + " rows were added.");
            return TextureImage.FromReducedBytes(Width, Height, m_Reduced);
        }
    }
}

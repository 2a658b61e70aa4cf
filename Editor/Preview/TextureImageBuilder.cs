using System;

namespace MaterialConverter.Preview
{
    /// <summary>
    /// Builds a <see cref="TextureImage"/> from 8-bit RGBA rows as a decoder produces them, top row first, box-filtering
    /// each block of <see cref="Factor"/> x <see cref="Factor"/> pixels as the rows arrive: a decoder that streams its rows
    /// here never holds the full-size image, only the reduced one and one row of sums.
    /// </summary>
    public sealed class TextureImageBuilder
    {
        private readonly int m_Width, m_Height;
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
            Width = Math.Max(1, width / Factor);
            Height = Math.Max(1, height / Factor);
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
            var y = m_Row++ / Factor;
            if (y >= Height) return;
            for (var x = 0; x < Width; x++)
            {
                var start = offset + x * Factor * 4;
                uint r = 0, g = 0, b = 0, a = 0;
                for (var i = 0; i < Factor; i++)
                {
                    var p = start + i * 4;
                    r += rgba[p];
                    g += rgba[p + 1];
                    b += rgba[p + 2];
                    a += rgba[p + 3];
                }
                m_Sums[x * 4] += r;
                m_Sums[x * 4 + 1] += g;
                m_Sums[x * 4 + 2] += b;
                m_Sums[x * 4 + 3] += a;
            }
            if (m_Row % Factor != 0) return;
            var count = (uint)(Factor * Factor);
            var row = y * Width * 4;
            for (var i = 0; i < m_Sums.Length; i++)
            {
                m_Reduced[row + i] = (byte)((m_Sums[i] + count / 2) / count);
                m_Sums[i] = 0;
            }
        }

        /// <summary>The reduced image; every row must have been added.</summary>
        public TextureImage Build()
        {
            if (m_Row < Height * Factor) throw new InvalidOperationException("Only " + m_Row + " of " + m_Height + " rows were added.");
            return TextureImage.FromReducedBytes(Width, Height, m_Reduced);
        }
    }
}

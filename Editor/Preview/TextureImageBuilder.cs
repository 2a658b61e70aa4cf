using System;
using System.Numerics;
using System.Runtime.InteropServices;

namespace MaterialConverter.Preview
{
    /// <summary>
    /// Builds a <see cref="TextureImage"/> from 8-bit rows as a decoder produces them, top row first, in the layout the file
    /// stores (grey, grey + alpha, RGB or RGBA), box-filtering each block of <see cref="Factor"/> x <see cref="Factor"/>
    /// pixels as the rows arrive: a decoder that streams its rows here never holds the full-size image, nor an RGBA copy of
    /// a row, only the reduced image and one row of column sums. Each row is added to the column sums byte by byte, whatever
    /// its layout; the sums are folded into texels once per block of rows. A side shorter than the factor (a 1 x 4096
    /// gradient strip) is one block wide on that side.
    /// </summary>
    public sealed class TextureImageBuilder
    {
        private readonly int m_Height;
        private readonly int m_Channels;
        private readonly int m_BlockWidth, m_BlockHeight;
        private readonly uint m_BlockPixels;
        /// <summary>log2 of <see cref="m_BlockPixels"/> when it is a power of two, else -1.</summary>
        private readonly int m_BlockShift;
        /// <summary>The sum down the current block of rows of every byte of the columns kept (those of whole blocks).</summary>
        private readonly uint[] m_Columns;
        private readonly byte[] m_Reduced;
        private int m_Row;

        /// <param name="texelsNeeded">The texels each side must keep (<see cref="SwatchOptions.TexelsNeeded"/>); 0 reduces only to <see cref="TextureImage.MaxSize"/>.</param>
        /// <param name="channels">The rows' layout: 1 (grey), 2 (grey, alpha), 3 (RGB) or 4 (RGBA); grey stands for all three colours, a missing alpha is opaque.</param>
        public TextureImageBuilder(int width, int height, int texelsNeeded, int channels = 4)
        {
            if (width <= 0 || height <= 0) throw new ArgumentException("An image has at least one pixel.");
            if (channels < 1 || channels > 4) throw new ArgumentOutOfRangeException(nameof(channels), "A row has 1 to 4 channels.");
            m_Height = height;
            m_Channels = channels;
            Factor = TextureImage.ReductionFactor(width, height, texelsNeeded);
            m_BlockWidth = Math.Min(Factor, width);
            m_BlockHeight = Math.Min(Factor, height);
            m_BlockPixels = (uint)(m_BlockWidth * m_BlockHeight);
            m_BlockShift = (m_BlockPixels & (m_BlockPixels - 1)) == 0 ? Log2(m_BlockPixels) : -1;
            Width = width / m_BlockWidth;
            Height = height / m_BlockHeight;
            m_Columns = new uint[Width * m_BlockWidth * channels];
            m_Reduced = new byte[Width * Height * 4];
        }

        /// <summary>The whole factor each side is reduced by.</summary>
        public int Factor { get; }
        /// <summary>The size of the image built.</summary>
        public int Width { get; }
        public int Height { get; }

        /// <summary>
        /// Adds the next row: at least width x channels bytes of <paramref name="row"/>. Rows and columns beyond the last
        /// whole block are dropped, as a whole-factor reduction does.
        /// </summary>
        public void AddRow(ReadOnlySpan<byte> row)
        {
            var columns = m_Columns;
            if (row.Length < columns.Length) throw new ArgumentException("The row holds fewer than the image's width x " + m_Channels + " bytes.");
            if (m_Row >= m_Height) throw new InvalidOperationException("The image has only " + m_Height + " rows.");
            var y = m_Row++ / m_BlockHeight;
            if (y >= Height) return;
            Accumulate(row.Slice(0, columns.Length), columns);
            if (m_Row % m_BlockHeight != 0) return;
            Fold(m_Reduced.AsSpan(y * Width * 4, Width * 4));
            Array.Clear(columns, 0, columns.Length);
        }

        /// <summary>
        /// Adds each byte of <paramref name="row"/> to its column's sum: in vector lanes where the runtime has them (the
        /// bytes widened twice to 32 bits), a byte at a time elsewhere (Mono runs <see cref="Vector{T}"/> in software).
        /// </summary>
        private static void Accumulate(ReadOnlySpan<byte> row, uint[] columns)
        {
            var i = 0;
            if (Vector.IsHardwareAccelerated)
            {
                var bytes = MemoryMarshal.Cast<byte, Vector<byte>>(row);
                var sums = MemoryMarshal.Cast<uint, Vector<uint>>(columns.AsSpan());
                var quarter = Vector<uint>.Count;
                for (; i + Vector<byte>.Count <= row.Length; i += Vector<byte>.Count)
                {
                    Vector.Widen(bytes[i / Vector<byte>.Count], out var low, out var high);
                    Vector.Widen(low, out var first, out var second);
                    Vector.Widen(high, out var third, out var fourth);
                    var at = i / quarter;
                    sums[at] += first;
                    sums[at + 1] += second;
                    sums[at + 2] += third;
                    sums[at + 3] += fourth;
                }
            }
            for (; i < row.Length; i++) columns[i] += row[i];
        }

        /// <summary>The column sums of one block of rows as a row of texels: each block's sum, rounded, over its pixels.</summary>
        private void Fold(Span<byte> texels)
        {
            var columns = m_Columns;
            var block = m_BlockWidth * m_Channels;
            var opaque = Average(255u * m_BlockPixels);
            // One loop per layout, so the channel count is a constant inside each.
            switch (m_Channels)
            {
                case 1:
                    for (int x = 0, c = 0; x < Width; x++, c += block)
                    {
                        uint v = 0;
                        for (var p = c; p < c + block; p++) v += columns[p];
                        var grey = Average(v);
                        Store(texels, x, grey, grey, grey, opaque);
                    }
                    return;
                case 2:
                    for (int x = 0, c = 0; x < Width; x++, c += block)
                    {
                        uint v = 0, a = 0;
                        for (var p = c; p < c + block; p += 2)
                        {
                            v += columns[p];
                            a += columns[p + 1];
                        }
                        var grey = Average(v);
                        Store(texels, x, grey, grey, grey, Average(a));
                    }
                    return;
                case 3:
                    for (int x = 0, c = 0; x < Width; x++, c += block)
                    {
                        uint r = 0, g = 0, b = 0;
                        for (var p = c; p < c + block; p += 3)
                        {
                            r += columns[p];
                            g += columns[p + 1];
                            b += columns[p + 2];
                        }
                        Store(texels, x, Average(r), Average(g), Average(b), opaque);
                    }
                    return;
                default:
                    for (int x = 0, c = 0; x < Width; x++, c += block)
                    {
                        uint r = 0, g = 0, b = 0, a = 0;
                        for (var p = c; p < c + block; p += 4)
                        {
                            r += columns[p];
                            g += columns[p + 1];
                            b += columns[p + 2];
                            a += columns[p + 3];
                        }
                        Store(texels, x, Average(r), Average(g), Average(b), Average(a));
                    }
                    return;
            }
        }

        private static void Store(Span<byte> texels, int x, byte r, byte g, byte b, byte a)
        {
            var texel = texels.Slice(x * 4, 4);
            texel[3] = a;
            texel[2] = b;
            texel[1] = g;
            texel[0] = r;
        }

        // A block of a power of two pixels (every block but a narrow strip's) divides by a shift.
        private byte Average(uint sum) => (byte)(m_BlockShift >= 0 ? (sum + m_BlockPixels / 2) >> m_BlockShift : (sum + m_BlockPixels / 2) / m_BlockPixels);

        private static int Log2(uint value)
        {
            var log = 0;
            while ((value >>= 1) != 0) log++;
            return log;
        }

        /// <summary>The reduced image; every row must have been added.</summary>
        public TextureImage Build()
        {
            if (m_Row < Height * m_BlockHeight) throw new InvalidOperationException("Only " + m_Row + " of " + m_Height + " rows were added.");
            return TextureImage.FromReducedBytes(Width, Height, m_Reduced);
        }
    }
}

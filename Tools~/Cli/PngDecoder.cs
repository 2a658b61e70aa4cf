using System;
using System.Buffers.Binary;
using System.Collections.Generic;
using System.IO;
using System.IO.Compression;
using System.Runtime.Intrinsics;
using MaterialConverter.Preview;

namespace MaterialConverter.Cli
{
    /// <summary>
    /// Decodes a PNG (W3C PNG specification, 3rd edition: chunks, zlib stream, the five scanline filters) one scanline at
    /// a time straight into a <see cref="TextureImageBuilder"/>, which reduces it to what the swatch needs as the rows come:
    /// the full-size image never exists, only two scanlines and the reduced image. Inflating goes through .NET's native
    /// zlib, several times faster than a managed inflater. It covers what textures use (8 and 16 bits per channel, grey,
    /// grey + alpha, RGB, RGBA, 8-bit palette with tRNS, not interlaced); anything else is left to StbImageSharp.
    /// 16-bit samples keep their high byte, as StbImageSharp's 8-bit conversion does.
    /// </summary>
    public static class PngDecoder
    {
        public enum Outcome
        {
            Decoded,
            /// <summary>A valid PNG this decoder leaves to another (interlaced, fewer than 8 bits per sample).</summary>
            NotHandled,
            Failed,
        }

        private static readonly byte[] s_Signature = { 137, 80, 78, 71, 13, 10, 26, 10 };

        public static bool IsPng(byte[] bytes) => bytes.Length >= 8 && bytes.AsSpan(0, 8).SequenceEqual(s_Signature);

        /// <summary>Decodes <paramref name="png"/>, reduced for <paramref name="texelsNeeded"/>; on failure <paramref name="problem"/> says why.</summary>
        public static Outcome Decode(byte[] png, int texelsNeeded, long maxPixels, out TextureImage? image, out string? problem)
        {
            image = null;
            problem = null;
            int width = 0, height = 0, depth = 0, colour = -1;
            byte[]? palette = null, transparency = null;
            var data = new IdatStream(png);
            var offset = 8;
            while (offset + 12 <= png.Length)
            {
                var length = BinaryPrimitives.ReadInt32BigEndian(png.AsSpan(offset));
                if (length < 0 || offset + 12L + length > png.Length) return Fail("a chunk runs past the end of the file", out problem);
                var type = png.AsSpan(offset + 4, 4);
                var body = png.AsSpan(offset + 8, length);
                offset += 12 + length;
                if (type.SequenceEqual("IHDR"u8))
                {
                    if (length < 13) return Fail("its header is too short", out problem);
                    width = BinaryPrimitives.ReadInt32BigEndian(body);
                    height = BinaryPrimitives.ReadInt32BigEndian(body.Slice(4));
                    depth = body[8];
                    colour = body[9];
                    if (body[12] != 0 || depth < 8 || (colour == 3 && depth != 8)) return Outcome.NotHandled;
                    if (width <= 0 || height <= 0) return Fail("its header gives no size", out problem);
                    if ((long)width * height > maxPixels) return Fail("its " + width + " x " + height + " pixels exceed the preview's limit", out problem);
                    if (Channels(colour) == 0 || (depth != 8 && depth != 16)) return Fail("its header names colour type " + colour + " at " + depth + " bits", out problem);
                }
                else if (type.SequenceEqual("PLTE"u8)) palette = body.ToArray();
                else if (type.SequenceEqual("tRNS"u8)) transparency = body.ToArray();
                else if (type.SequenceEqual("IDAT"u8)) data.Add(offset - 4 - length, length);
                else if (type.SequenceEqual("IEND"u8)) break;
            }
            if (colour < 0) return Fail("it has no header chunk", out problem);
            if (colour == 3 && (palette == null || palette.Length < 3)) return Fail("its palette is missing", out problem);
            try
            {
                using var zlib = new ZLibStream(data, CompressionMode.Decompress);
                image = Rows(zlib, width, height, depth, colour, palette, transparency, texelsNeeded);
                return Outcome.Decoded;
            }
            // Damaged data surfaces as InvalidDataException, or as an IOException (EndOfStreamException, native zlib's ZLibException).
            catch (Exception e) when (e is InvalidDataException || e is IOException)
            {
                return Fail("its image data is damaged (" + e.Message.TrimEnd('.') + ")", out problem);
            }
        }

        private static Outcome Fail(string why, out string? problem)
        {
            problem = why;
            return Outcome.Failed;
        }

        private static int Channels(int colour) => colour switch { 0 => 1, 2 => 3, 3 => 1, 4 => 2, 6 => 4, _ => 0 };

        private static TextureImage Rows(Stream zlib, int width, int height, int depth, int colour, byte[]? palette, byte[]? transparency, int texelsNeeded)
        {
            var bytesPerSample = depth / 8;
            var pixelBytes = Channels(colour) * bytesPerSample;
            var stride = width * pixelBytes;
            var line = new byte[stride];
            var previous = new byte[stride];
            var rgba = new byte[width * 4];
            var builder = new TextureImageBuilder(width, height, texelsNeeded);
            for (var y = 0; y < height; y++)
            {
                var filter = zlib.ReadByte();
                if (filter < 0) throw new EndOfStreamException("the image data ends after " + y + " of " + height + " rows");
                zlib.ReadExactly(line);
                Unfilter(filter, line, previous, pixelBytes);
                ToRgba(line, rgba, width, bytesPerSample, colour, palette, transparency);
                builder.AddRow(rgba, 0);
                (line, previous) = (previous, line);
            }
            return builder.Build();
        }

        /// <summary>
        /// Undoes one scanline's filter in place (PNG specification, section 7.3 / 9), against the unfiltered line above. The
        /// first pixel has no left neighbour (a = c = 0), so Average and Paeth reduce to the line above there, and the loops
        /// after it need no test.
        /// </summary>
        private static void Unfilter(int filter, byte[] line, byte[] above, int bpp)
        {
            var n = line.Length;
            switch (filter)
            {
                case 0:
                    return;
                case 1:
                    for (var i = bpp; i < n; i++) line[i] += line[i - bpp];
                    return;
                case 2:
                    for (var i = 0; i < n; i++) line[i] += above[i];
                    return;
                case 3:
                    for (var i = 0; i < bpp && i < n; i++) line[i] += (byte)(above[i] >> 1);
                    for (var i = bpp; i < n; i++) line[i] += (byte)((line[i - bpp] + above[i]) >> 1);
                    return;
                case 4:
                    for (var i = 0; i < bpp && i < n; i++) line[i] += above[i];
                    Paeth(line, above, bpp);
                    return;
                default:
                    throw new InvalidDataException("a row has the unknown filter type " + filter);
            }
        }

        /// <summary>
        /// The Paeth predictor after the first pixel. Each byte depends on the one a pixel to its left, so a byte at a time the
        /// chain of a dozen operations per byte is the cost; for RGB and RGBA a whole pixel's channels go through it at once,
        /// as 16-bit lanes of one vector. Without branches either way: on a photo-like map the choice between a, b and c is
        /// unpredictable.
        /// </summary>
        private static void Paeth(byte[] line, byte[] above, int bpp)
        {
            var l = line.AsSpan();
            ReadOnlySpan<byte> u = above.AsSpan(0, l.Length);
            var start = bpp;
            if ((bpp == 3 || bpp == 4) && Vector128.IsHardwareAccelerated && l.Length >= 2 * bpp)
            {
                // The last pixel is left to the scalar loop: a 4-byte load of an RGB pixel reads one byte past it.
                var end = l.Length - bpp;
                var a = Widen(l, 0);
                var c = Widen(u, 0);
                for (var i = bpp; i < end; i += bpp)
                {
                    var b = Widen(u, i);
                    var raw = Widen(l, i);
                    var pa = Vector128.Abs(b - c);
                    var pb = Vector128.Abs(a - c);
                    var pc = Vector128.Abs(a + b - c - c);
                    var useA = Vector128.LessThanOrEqual(pa, pb) & Vector128.LessThanOrEqual(pa, pc);
                    var useB = ~useA & Vector128.LessThanOrEqual(pb, pc);
                    var predicted = Vector128.ConditionalSelect(useA, a, Vector128.ConditionalSelect(useB, b, c));
                    a = (raw + predicted) & Vector128.Create((short)0xFF);
                    var bytes = Vector128.Narrow(a, a).AsUInt32().ToScalar();
                    l[i] = (byte)bytes;
                    l[i + 1] = (byte)(bytes >> 8);
                    l[i + 2] = (byte)(bytes >> 16);
                    if (bpp == 4) l[i + 3] = (byte)(bytes >> 24);
                    c = b;
                }
                start = end;
            }
            for (var i = start; i < l.Length; i++)
            {
                int a = l[i - bpp], b = u[i], c = u[i - bpp];
                // |p - a|, |p - b|, |p - c| for p = a + b - c.
                int pa = Math.Abs(b - c), pb = Math.Abs(a - c), pc = Math.Abs(a + b - c - c);
                var useA = ((pa - pb - 1) >> 31) & ((pa - pc - 1) >> 31);
                var useB = ~useA & ((pb - pc - 1) >> 31);
                l[i] += (byte)((a & useA) | (b & useB) | (c & ~(useA | useB)));
            }
        }

        /// <summary>The 4 bytes at <paramref name="i"/> as the low 16-bit lanes of a vector.</summary>
        private static Vector128<short> Widen(ReadOnlySpan<byte> bytes, int i)
            => Vector128.WidenLower(Vector128.CreateScalarUnsafe(BinaryPrimitives.ReadUInt32LittleEndian(bytes.Slice(i))).AsByte()).AsInt16();

        /// <summary>The IDAT chunks' data read in place, one after the other, as the one zlib stream they are together.</summary>
        private sealed class IdatStream : Stream
        {
            private readonly byte[] m_Png;
            private readonly List<(int Offset, int Length)> m_Chunks = new List<(int, int)>();
            private int m_Chunk, m_Position;

            public IdatStream(byte[] png) => m_Png = png;

            public void Add(int offset, int length) => m_Chunks.Add((offset, length));

            public override int Read(byte[] buffer, int offset, int count) => Read(buffer.AsSpan(offset, count));

            public override int Read(Span<byte> buffer)
            {
                while (m_Chunk < m_Chunks.Count && m_Position == m_Chunks[m_Chunk].Length)
                {
                    m_Chunk++;
                    m_Position = 0;
                }
                if (m_Chunk == m_Chunks.Count) return 0;
                var (start, length) = m_Chunks[m_Chunk];
                var n = Math.Min(buffer.Length, length - m_Position);
                m_Png.AsSpan(start + m_Position, n).CopyTo(buffer);
                m_Position += n;
                return n;
            }

            public override bool CanRead => true;
            public override bool CanSeek => false;
            public override bool CanWrite => false;
            public override long Length => throw new NotSupportedException();
            public override long Position { get => throw new NotSupportedException(); set => throw new NotSupportedException(); }
            public override void Flush() { }
            public override long Seek(long offset, SeekOrigin origin) => throw new NotSupportedException();
            public override void SetLength(long value) => throw new NotSupportedException();
            public override void Write(byte[] buffer, int offset, int count) => throw new NotSupportedException();
        }

        /// <summary>One unfiltered scanline as 8-bit RGBA; 16-bit samples keep their high byte; tRNS makes its colour transparent.</summary>
        private static void ToRgba(byte[] line, byte[] rgba, int width, int bytesPerSample, int colour, byte[]? palette, byte[]? transparency)
        {
            var step = bytesPerSample;
            for (var x = 0; x < width; x++)
            {
                var o = x * 4;
                switch (colour)
                {
                    case 0:
                    {
                        var g = line[x * step];
                        rgba[o] = rgba[o + 1] = rgba[o + 2] = g;
                        rgba[o + 3] = transparency != null && transparency.Length >= 2 && Sample(line, x * step, step) == BinaryPrimitives.ReadUInt16BigEndian(transparency) ? (byte)0 : (byte)255;
                        break;
                    }
                    case 2:
                    {
                        var i = x * 3 * step;
                        rgba[o] = line[i];
                        rgba[o + 1] = line[i + step];
                        rgba[o + 2] = line[i + 2 * step];
                        rgba[o + 3] = transparency != null && transparency.Length >= 6
                            && Sample(line, i, step) == BinaryPrimitives.ReadUInt16BigEndian(transparency)
                            && Sample(line, i + step, step) == BinaryPrimitives.ReadUInt16BigEndian(transparency.AsSpan(2))
                            && Sample(line, i + 2 * step, step) == BinaryPrimitives.ReadUInt16BigEndian(transparency.AsSpan(4)) ? (byte)0 : (byte)255;
                        break;
                    }
                    case 3:
                    {
                        var index = line[x];
                        if (index * 3 + 2 < palette!.Length)
                        {
                            rgba[o] = palette[index * 3];
                            rgba[o + 1] = palette[index * 3 + 1];
                            rgba[o + 2] = palette[index * 3 + 2];
                        }
                        else rgba[o] = rgba[o + 1] = rgba[o + 2] = 0;
                        rgba[o + 3] = transparency != null && index < transparency.Length ? transparency[index] : (byte)255;
                        break;
                    }
                    case 4:
                    {
                        var i = x * 2 * step;
                        rgba[o] = rgba[o + 1] = rgba[o + 2] = line[i];
                        rgba[o + 3] = line[i + step];
                        break;
                    }
                    default:
                    {
                        var i = x * 4 * step;
                        rgba[o] = line[i];
                        rgba[o + 1] = line[i + step];
                        rgba[o + 2] = line[i + 2 * step];
                        rgba[o + 3] = line[i + 3 * step];
                        break;
                    }
                }
            }
        }

        /// <summary>A sample's full value (8 or 16 bits), as tRNS compares it.</summary>
        private static int Sample(byte[] line, int i, int bytesPerSample) => bytesPerSample == 1 ? line[i] : (line[i] << 8) | line[i + 1];
    }
}

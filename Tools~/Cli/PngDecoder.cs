using System;
using System.Buffers;
using System.Buffers.Binary;
using System.Collections.Generic;
using System.IO;
using System.IO.Compression;
using System.Runtime.CompilerServices;
using System.Runtime.InteropServices;
using System.Runtime.Intrinsics;
using System.Runtime.Intrinsics.Arm;
using System.Runtime.Intrinsics.X86;
using MaterialConverter.Preview;

namespace MaterialConverter.Cli
{
    /// <summary>
    /// Decodes a PNG (W3C PNG specification, 3rd edition: chunks, zlib stream, the five scanline filters) one scanline at
    /// a time straight into a <see cref="TextureImageBuilder"/>, which reduces it to what the swatch needs as the rows come:
    /// the full-size image never exists, only a few scanlines (pooled, so a run of a thousand maps does not allocate them a
    /// thousand times) and the reduced image. Inflating goes through .NET's native zlib, several times faster than a
    /// managed inflater. It covers what textures use (8 and 16 bits per channel, grey,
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

        public static bool IsPng(ReadOnlySpan<byte> bytes) => bytes.Length >= 8 && bytes.Slice(0, 8).SequenceEqual(s_Signature);

        /// <summary>Decodes <paramref name="png"/>, reduced for <paramref name="texelsNeeded"/>; on failure <paramref name="problem"/> says why.</summary>
        public static Outcome Decode(byte[] png, int texelsNeeded, long maxPixels, out TextureImage? image, out string? problem)
            => Decode(png, png.Length, texelsNeeded, maxPixels, out image, out problem);

        /// <summary>Decodes the first <paramref name="fileLength"/> bytes of <paramref name="file"/> (a pooled buffer may be longer than its file).</summary>
        public static Outcome Decode(byte[] file, int fileLength, int texelsNeeded, long maxPixels, out TextureImage? image, out string? problem)
        {
            if (fileLength < 0 || fileLength > file.Length) throw new ArgumentOutOfRangeException(nameof(fileLength));
            ReadOnlySpan<byte> png = file.AsSpan(0, fileLength);
            image = null;
            problem = null;
            int width = 0, height = 0, depth = 0, colour = -1;
            byte[]? palette = null, transparency = null;
            var data = new IdatStream(file);
            var offset = 8;
            while (offset + 12 <= png.Length)
            {
                var length = BinaryPrimitives.ReadInt32BigEndian(png.Slice(offset));
                if (length < 0 || offset + 12L + length > png.Length) return Fail("a chunk runs past the end of the file", out problem);
                var type = png.Slice(offset + 4, 4);
                var body = png.Slice(offset + 8, length);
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

        /// <summary>How much inflated data one read asks for: a few rows, so native zlib runs its fast loop on long stretches.</summary>
        private const int ReadBytes = 64 * 1024;

        /// <summary>Slack after each row buffer, so the vector Paeth loop may load and store a whole 4-byte pixel at the row's end.</summary>
        private const int Slack = 4;

        private static TextureImage Rows(Stream zlib, int width, int height, int depth, int colour, byte[]? palette, byte[]? transparency, int texelsNeeded)
        {
            var bytesPerSample = depth / 8;
            var channels = Channels(colour);
            var pixelBytes = channels * bytesPerSample;
            if ((long)width * Math.Max(pixelBytes, 4) + 1 + Slack > int.MaxValue) throw new InvalidDataException("a row of " + width + " pixels is too long");
            var stride = width * pixelBytes;
            var rowBytes = stride + 1;
            // 8-bit rows without a palette or a transparent colour go to the builder as they are; the rest become RGBA first.
            var direct = depth == 8 && colour != 3 && transparency == null;
            var rowsPerRead = (int)Math.Max(1, Math.Min(height, ReadBytes / rowBytes));
            var pool = ArrayPool<byte>.Shared;
            var data = pool.Rent(rowsPerRead * rowBytes + Slack);
            var above = pool.Rent(stride + Slack);
            var line = pool.Rent(stride + Slack);
            var next = pool.Rent(stride + Slack);
            var rgba = direct ? null : pool.Rent(width * 4);
            var pairs = CanPairPaeth(pixelBytes, width);
            try
            {
                Array.Clear(above, 0, stride + Slack);
                var builder = new TextureImageBuilder(width, height, texelsNeeded, direct ? channels : 4);
                void Add(byte[] row)
                {
                    if (direct) builder.AddRow(row.AsSpan(0, stride));
                    else
                    {
                        ToRgba(row, rgba!, width, bytesPerSample, colour, palette, transparency);
                        builder.AddRow(rgba.AsSpan(0, width * 4));
                    }
                }
                for (var y = 0; y < height; y += rowsPerRead)
                {
                    var rows = Math.Min(rowsPerRead, height - y);
                    var wanted = rows * rowBytes;
                    var read = zlib.ReadAtLeast(data.AsSpan(0, wanted), wanted, false);
                    if (read < wanted) throw new EndOfStreamException("the image data ends after " + (y + read / rowBytes) + " of " + height + " rows");
                    for (var k = 0; k < rows; k++)
                    {
                        var start = k * rowBytes;
                        if (pairs && k + 1 < rows && data[start] == 4 && data[start + rowBytes] == 4)
                        {
                            PaethPair(data.AsSpan(start + 1, stride + Slack), data.AsSpan(start + rowBytes + 1, stride + Slack), line, next, above, stride, pixelBytes);
                            Add(line);
                            Add(next);
                            (above, line, next) = (next, above, line);
                            k++;
                            continue;
                        }
                        Unfilter(data[start], data.AsSpan(start + 1, stride + Slack), line, above, stride, pixelBytes);
                        Add(line);
                        (line, above) = (above, line);
                    }
                }
                return builder.Build();
            }
            finally
            {
                pool.Return(data);
                pool.Return(above);
                pool.Return(line);
                pool.Return(next);
                if (rgba != null) pool.Return(rgba);
            }
        }

        /// <summary>
        /// Undoes one scanline's filter (PNG specification, section 7.3 / 9) from <paramref name="raw"/> into
        /// <paramref name="line"/>, against the unfiltered line above. The first pixel has no left neighbour (a = c = 0), so
        /// Sub copies it, and Average and Paeth reduce to the line above there; the loops after it need no test. Every buffer
        /// holds <see cref="Slack"/> bytes past the <paramref name="n"/> of the row.
        /// </summary>
        private static void Unfilter(int filter, ReadOnlySpan<byte> raw, byte[] line, byte[] above, int n, int bpp)
        {
            var l = line.AsSpan(0, n);
            var u = above.AsSpan(0, n);
            var r = raw.Slice(0, n);
            switch (filter)
            {
                case 0:
                    r.CopyTo(l);
                    return;
                case 1:
                    r.Slice(0, Math.Min(bpp, n)).CopyTo(l);
                    for (var i = bpp; i < n; i++) l[i] = (byte)(r[i] + l[i - bpp]);
                    return;
                case 2:
                {
                    var i = 0;
                    for (; i + Vector128<byte>.Count <= n; i += Vector128<byte>.Count)
                        (Vector128.Create(r.Slice(i)) + Vector128.Create(u.Slice(i))).CopyTo(l.Slice(i));
                    for (; i < n; i++) l[i] = (byte)(r[i] + u[i]);
                    return;
                }
                case 3:
                    for (var i = 0; i < bpp && i < n; i++) l[i] = (byte)(r[i] + (u[i] >> 1));
                    for (var i = bpp; i < n; i++) l[i] = (byte)(r[i] + ((l[i - bpp] + u[i]) >> 1));
                    return;
                case 4:
                    for (var i = 0; i < bpp && i < n; i++) l[i] = (byte)(r[i] + u[i]);
                    if ((bpp == 3 || bpp == 4) && n >= 2 * bpp && Vector128.IsHardwareAccelerated) PaethPixels(raw, line, above, n, bpp);
                    else PaethBytes(r, l, u, bpp);
                    return;
                default:
                    throw new InvalidDataException("a row has the unknown filter type " + filter);
            }
        }

        /// <summary>
        /// The Paeth predictor after the first pixel, a whole RGB or RGBA pixel at a time as 16-bit lanes of one vector. Each
        /// pixel depends on the one to its left, so the chain of operations from one pixel to the next is the cost (see
        /// <see cref="Predict(Vector128{short}, Vector128{short}, Vector128{short})"/>). Loads and stores are whole 4-byte
        /// words: an RGB pixel's fourth byte is the next pixel's (or the <see cref="Slack"/>), written before that pixel
        /// overwrites it.
        /// </summary>
        private static void PaethPixels(ReadOnlySpan<byte> raw, byte[] line, byte[] above, int n, int bpp)
        {
            if (raw.Length < n + Slack - 1 || line.Length < n + Slack - 1 || above.Length < n + Slack - 1) throw new ArgumentException("The row buffers lack their slack.");
            ref var r = ref MemoryMarshal.GetReference(raw);
            ref var l = ref MemoryMarshal.GetArrayDataReference(line);
            ref var u = ref MemoryMarshal.GetArrayDataReference(above);
            var low = Vector128.Create((short)0xFF);
            var a = Pixel(ref l, 0);
            var c = Pixel(ref u, 0);
            for (var i = bpp; i < n; i += bpp)
            {
                var b = Pixel(ref u, i);
                a = (Pixel(ref r, i) + Predict(a, b, c)) & low;
                Unsafe.WriteUnaligned(ref Unsafe.Add(ref l, i), Vector128.Narrow(a, a).AsUInt32().ToScalar());
                c = b;
            }
        }

        /// <summary>
        /// The Paeth predictor of each lane from its left (a), upper (b) and upper-left (c) neighbours: with <c>p = b - c</c>
        /// and <c>q = a - c</c> the distances are |p|, |q| and |p + q|, and "a if its distance is the least, else b if b's
        /// is no more than c's, else c" is two comparisons and two selections, without branches (on a photo-like map the
        /// choice is unpredictable).
        /// </summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        private static Vector128<short> Predict(Vector128<short> a, Vector128<short> b, Vector128<short> c)
        {
            var p = b - c;
            var q = a - c;
            var pa = Vector128.Abs(p);
            var pb = Vector128.Abs(q);
            var pc = Vector128.Abs(p + q);
            var bOrC = Vector128.ConditionalSelect(Vector128.LessThanOrEqual(pb, pc), b, c);
            return Vector128.ConditionalSelect(Vector128.LessThanOrEqual(pa, Vector128.Min(pb, pc)), a, bOrC);
        }

        /// <summary>The same predictor for one byte, as masks instead of branches.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        private static int Predict(int a, int b, int c)
        {
            int p = b - c, q = a - c;
            int pa = Math.Abs(p), pb = Math.Abs(q), pc = Math.Abs(p + q);
            var useA = ((pa - pb - 1) >> 31) & ((pa - pc - 1) >> 31);
            var useB = ~useA & ((pb - pc - 1) >> 31);
            return (a & useA) | (b & useB) | (c & ~(useA | useB));
        }

        /// <summary>The 4 bytes at <paramref name="i"/> as the low 16-bit lanes of a vector.</summary>
        private static Vector128<short> Pixel(ref byte row, int i)
            => Vector128.WidenLower(Vector128.CreateScalarUnsafe(Unsafe.ReadUnaligned<uint>(ref Unsafe.Add(ref row, i))).AsByte()).AsInt16();

        /// <summary>Whether <see cref="PaethPair"/> can take two rows: RGB or RGBA pixels, three or more a row, and a way to join two half vectors in one step.</summary>
        private static bool CanPairPaeth(int bpp, int width)
            => (bpp == 3 || bpp == 4) && width >= 3 && Vector128.IsHardwareAccelerated && (Sse2.IsSupported || AdvSimd.Arm64.IsSupported);

        /// <summary>
        /// Two consecutive Paeth rows at once, <paramref name="top"/> and <paramref name="bottom"/>, as a wavefront: one
        /// vector holds pixel j of the top row in its low half and pixel j - 1 of the bottom row in its high half, whose
        /// neighbours above are the top row's pixels j - 1 and j - 2, both known by then. The chain from one step to the
        /// next is as long as <see cref="PaethPixels"/>'s, and each step finishes two pixels.
        /// </summary>
        private static void PaethPair(ReadOnlySpan<byte> rawTop, ReadOnlySpan<byte> rawBottom, byte[] top, byte[] bottom, byte[] above, int n, int bpp)
        {
            if (rawTop.Length < n + Slack - 1 || rawBottom.Length < n + Slack - 1 || top.Length < n + Slack - 1 || bottom.Length < n + Slack - 1 || above.Length < n + Slack - 1)
                throw new ArgumentException("The row buffers lack their slack.");
            for (var i = 0; i < bpp; i++) top[i] = (byte)(rawTop[i] + above[i]);
            PaethBytes(rawTop.Slice(0, 2 * bpp), top.AsSpan(0, 2 * bpp), above.AsSpan(0, 2 * bpp), bpp);
            for (var i = 0; i < bpp; i++) bottom[i] = (byte)(rawBottom[i] + top[i]);
            ref var rt = ref MemoryMarshal.GetReference(rawTop);
            ref var rb = ref MemoryMarshal.GetReference(rawBottom);
            ref var t = ref MemoryMarshal.GetArrayDataReference(top);
            ref var b = ref MemoryMarshal.GetArrayDataReference(bottom);
            ref var u = ref MemoryMarshal.GetArrayDataReference(above);
            var low = Vector128.Create((short)0xFF);
            // a = [T(j-1), B(j-2)], c = [U(j-1), T(j-2)] for j = 2.
            var a = Pixels(ref t, bpp, ref b, 0);
            var c = Pixels(ref u, bpp, ref t, 0);
            for (var i = 2 * bpp; i < n; i += bpp)
            {
                var pixel = Join(Pixel(ref u, i), a);
                a = (Pixels(ref rt, i, ref rb, i - bpp) + Predict(a, pixel, c)) & low;
                var bytes = Vector128.Narrow(a, a).AsUInt64().ToScalar();
                Unsafe.WriteUnaligned(ref Unsafe.Add(ref t, i), (uint)bytes);
                Unsafe.WriteUnaligned(ref Unsafe.Add(ref b, i - bpp), (uint)(bytes >> 32));
                c = pixel;
            }
            PaethBytes(rawBottom.Slice(n - 2 * bpp, 2 * bpp), bottom.AsSpan(n - 2 * bpp, 2 * bpp), top.AsSpan(n - 2 * bpp, 2 * bpp), bpp);
        }

        /// <summary>The 4 bytes at <paramref name="i"/> of one row and at <paramref name="j"/> of another as the 8 16-bit lanes of a vector.</summary>
        private static Vector128<short> Pixels(ref byte first, int i, ref byte second, int j)
        {
            var both = Unsafe.ReadUnaligned<uint>(ref Unsafe.Add(ref first, i)) | ((ulong)Unsafe.ReadUnaligned<uint>(ref Unsafe.Add(ref second, j)) << 32);
            return Vector128.WidenLower(Vector128.CreateScalarUnsafe(both).AsByte()).AsInt16();
        }

        /// <summary>The low halves of two vectors, <paramref name="lower"/>'s first: one instruction on x64 and Arm64.</summary>
        private static Vector128<short> Join(Vector128<short> lower, Vector128<short> upper)
        {
            if (Sse2.IsSupported) return Sse2.UnpackLow(lower.AsInt64(), upper.AsInt64()).AsInt16();
            return AdvSimd.Arm64.ZipLow(lower.AsInt64(), upper.AsInt64()).AsInt16();
        }

        /// <summary>The Paeth predictor after the first pixel a byte at a time: grey and 16-bit rows, and the pixels at the ends of a <see cref="PaethPair"/>.</summary>
        private static void PaethBytes(ReadOnlySpan<byte> r, Span<byte> l, ReadOnlySpan<byte> u, int bpp)
        {
            for (var i = bpp; i < l.Length; i++) l[i] = (byte)(r[i] + Predict(l[i - bpp], u[i], u[i - bpp]));
        }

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
            switch (colour)
            {
                case 0:
                {
                    var key = transparency != null && transparency.Length >= 2 ? BinaryPrimitives.ReadUInt16BigEndian(transparency) : -1;
                    for (var x = 0; x < width; x++)
                    {
                        var o = x * 4;
                        rgba[o] = rgba[o + 1] = rgba[o + 2] = line[x * step];
                        rgba[o + 3] = Sample(line, x * step, step) == key ? (byte)0 : (byte)255;
                    }
                    return;
                }
                case 2:
                {
                    var keyed = transparency != null && transparency.Length >= 6;
                    int kr = keyed ? BinaryPrimitives.ReadUInt16BigEndian(transparency) : -1;
                    int kg = keyed ? BinaryPrimitives.ReadUInt16BigEndian(transparency.AsSpan(2)) : -1;
                    int kb = keyed ? BinaryPrimitives.ReadUInt16BigEndian(transparency.AsSpan(4)) : -1;
                    for (var x = 0; x < width; x++)
                    {
                        int o = x * 4, i = x * 3 * step;
                        rgba[o] = line[i];
                        rgba[o + 1] = line[i + step];
                        rgba[o + 2] = line[i + 2 * step];
                        rgba[o + 3] = Sample(line, i, step) == kr && Sample(line, i + step, step) == kg && Sample(line, i + 2 * step, step) == kb ? (byte)0 : (byte)255;
                    }
                    return;
                }
                case 3:
                    for (var x = 0; x < width; x++)
                    {
                        var o = x * 4;
                        var index = line[x];
                        if (index * 3 + 2 < palette!.Length)
                        {
                            rgba[o] = palette[index * 3];
                            rgba[o + 1] = palette[index * 3 + 1];
                            rgba[o + 2] = palette[index * 3 + 2];
                        }
                        else rgba[o] = rgba[o + 1] = rgba[o + 2] = 0;
                        rgba[o + 3] = transparency != null && index < transparency.Length ? transparency[index] : (byte)255;
                    }
                    return;
                case 4:
                    for (var x = 0; x < width; x++)
                    {
                        int o = x * 4, i = x * 2 * step;
                        rgba[o] = rgba[o + 1] = rgba[o + 2] = line[i];
                        rgba[o + 3] = line[i + step];
                    }
                    return;
                default:
                    for (var x = 0; x < width; x++)
                    {
                        int o = x * 4, i = x * 4 * step;
                        rgba[o] = line[i];
                        rgba[o + 1] = line[i + step];
                        rgba[o + 2] = line[i + 2 * step];
                        rgba[o + 3] = line[i + 3 * step];
                    }
                    return;
            }
        }

        /// <summary>A sample's full value (8 or 16 bits), as tRNS compares it.</summary>
        private static int Sample(byte[] line, int i, int bytesPerSample) => bytesPerSample == 1 ? line[i] : (line[i] << 8) | line[i + 1];
    }
}

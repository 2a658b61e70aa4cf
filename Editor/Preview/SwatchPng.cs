using System;
using System.Buffers;
using System.IO;
using System.IO.Compression;

namespace MaterialConverter.Preview
{
    /// <summary>
    /// Swatch -> PNG bytes (8-bit RGB, zlib-compressed, no ancillary chunks), so the HTML report can inline swatches as
    /// data: URIs and tests can write them to disk, without an image library in Core. Same swatch, same bytes.
    /// </summary>
    public static class SwatchPng
    {
        private static readonly uint[] s_Crc = BuildCrcTable();

        public static byte[] Encode(Swatch swatch)
        {
            var stride = swatch.Width * 3 + 1;
            var length = stride * swatch.Height;
            // Thousands of swatches a run: the scanlines come from a pool, and the compressed data goes straight into the file.
            var raw = ArrayPool<byte>.Shared.Rent(length);
            try
            {
                Scanlines(swatch, raw);
                using (var png = new MemoryStream(length / 2 + 64))
                {
                    png.Write(new byte[] { 137, 80, 78, 71, 13, 10, 26, 10 }, 0, 8);
                    var header = new byte[13];
                    WriteBigEndian(header, 0, (uint)swatch.Width);
                    WriteBigEndian(header, 4, (uint)swatch.Height);
                    header[8] = 8; // bit depth
                    header[9] = 2; // colour type: RGB
                    Chunk(png, "IHDR", header, 0, header.Length);
                    var start = BeginChunk(png, "IDAT");
                    Compress(raw, length, png);
                    EndChunk(png, start);
                    Chunk(png, "IEND", header, 0, 0);
                    return png.ToArray();
                }
            }
            finally
            {
                ArrayPool<byte>.Shared.Return(raw);
            }
        }

        /// <summary>Each row prefixed with filter type 1 (Sub), which suits smooth gradients.</summary>
        private static void Scanlines(Swatch swatch, byte[] raw)
        {
            var stride = swatch.Width * 3 + 1;
            for (var y = 0; y < swatch.Height; y++)
            {
                var row = y * stride;
                raw[row] = 1;
                for (var x = 0; x < swatch.Width; x++)
                for (var c = 0; c < 3; c++)
                {
                    var value = swatch.Rgba[(y * swatch.Width + x) * 4 + c];
                    var left = x > 0 ? swatch.Rgba[(y * swatch.Width + x - 1) * 4 + c] : (byte)0;
                    raw[row + 1 + x * 3 + c] = (byte)(value - left);
                }
            }
        }

        /// <summary>zlib framing (RFC 1950) around raw deflate, since netstandard2.1 has DeflateStream but not ZLibStream.</summary>
        private static void Compress(byte[] data, int length, Stream output)
        {
            output.WriteByte(0x78);
            output.WriteByte(0x9C);
            using (var deflate = new DeflateStream(output, CompressionLevel.Optimal, true)) deflate.Write(data, 0, length);
            // Adler-32 with the modulo taken once per 5,552 bytes, the most that cannot overflow 32 bits (RFC 1950's NMAX).
            uint a = 1, b = 0;
            for (var block = 0; block < length; block += 5552)
            {
                var end = Math.Min(length, block + 5552);
                for (var i = block; i < end; i++)
                {
                    a += data[i];
                    b += a;
                }
                a %= 65521;
                b %= 65521;
            }
            var adler = new byte[4];
            WriteBigEndian(adler, 0, (b << 16) | a);
            output.Write(adler, 0, 4);
        }

        private static void Chunk(MemoryStream png, string type, byte[] data, int offset, int count)
        {
            var start = BeginChunk(png, type);
            png.Write(data, offset, count);
            EndChunk(png, start);
        }

        /// <summary>Writes a chunk's length (filled in by <see cref="EndChunk"/>) and type; returns where the chunk starts.</summary>
        private static long BeginChunk(MemoryStream png, string type)
        {
            var start = png.Position;
            png.Write(new byte[4], 0, 4);
            png.Write(new[] { (byte)type[0], (byte)type[1], (byte)type[2], (byte)type[3] }, 0, 4);
            return start;
        }

        /// <summary>Fills in the length of the chunk begun at <paramref name="start"/> and appends its CRC over type and data.</summary>
        private static void EndChunk(MemoryStream png, long start)
        {
            var end = png.Position;
            var buffer = png.GetBuffer();
            WriteBigEndian(buffer, (int)start, (uint)(end - start - 8));
            var crc = 0xFFFFFFFFu;
            for (var i = (int)start + 4; i < end; i++) crc = s_Crc[(crc ^ buffer[i]) & 0xFF] ^ (crc >> 8);
            var crcBytes = new byte[4];
            WriteBigEndian(crcBytes, 0, crc ^ 0xFFFFFFFFu);
            png.Write(crcBytes, 0, 4);
        }

        private static void WriteBigEndian(byte[] buffer, int offset, uint value)
        {
            buffer[offset] = (byte)(value >> 24);
            buffer[offset + 1] = (byte)(value >> 16);
            buffer[offset + 2] = (byte)(value >> 8);
            buffer[offset + 3] = (byte)value;
        }

        private static uint[] BuildCrcTable()
        {
            var table = new uint[256];
            for (uint n = 0; n < 256; n++)
            {
                var c = n;
                for (var k = 0; k < 8; k++) c = (c & 1) != 0 ? 0xEDB88320u ^ (c >> 1) : c >> 1;
                table[n] = c;
            }
            return table;
        }
    }
}

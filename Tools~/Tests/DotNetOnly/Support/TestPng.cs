using System;
using System.IO;
using System.IO.Compression;
using System.Text;

namespace MaterialConverter.Tests
{
    /// <summary>PNG files made for tests: any 8-bit colour type, every row written with the scanline filter asked for.</summary>
    public static class TestPng
    {
        /// <summary>
        /// A PNG of <paramref name="samples"/> (width x height x channels bytes, channels from <paramref name="colourType"/>:
        /// 0 grey, 2 RGB, 4 grey + alpha, 6 RGBA); row y is filtered with <paramref name="filter"/>(y) (0 none .. 4 Paeth).
        /// </summary>
        public static byte[] Encode(int width, int height, int colourType, byte[] samples, Func<int, int>? filter = null)
        {
            var channels = colourType switch { 0 => 1, 2 => 3, 4 => 2, 6 => 4, _ => throw new ArgumentException("colour type") };
            var stride = width * channels;
            var raw = new byte[(stride + 1) * height];
            for (var y = 0; y < height; y++)
            {
                var type = filter?.Invoke(y) ?? 0;
                raw[y * (stride + 1)] = (byte)type;
                for (var i = 0; i < stride; i++)
                {
                    int x = samples[y * stride + i];
                    int a = i >= channels ? samples[y * stride + i - channels] : 0;
                    int b = y > 0 ? samples[(y - 1) * stride + i] : 0;
                    int c = i >= channels && y > 0 ? samples[(y - 1) * stride + i - channels] : 0;
                    var predicted = type switch { 1 => a, 2 => b, 3 => (a + b) >> 1, 4 => Paeth(a, b, c), _ => 0 };
                    raw[y * (stride + 1) + 1 + i] = (byte)(x - predicted);
                }
            }
            using var png = new MemoryStream();
            png.Write(new byte[] { 137, 80, 78, 71, 13, 10, 26, 10 });
            var header = new byte[13];
            BigEndian(header, 0, (uint)width);
            BigEndian(header, 4, (uint)height);
            header[8] = 8;
            header[9] = (byte)colourType;
            Chunk(png, "IHDR", header);
            using (var compressed = new MemoryStream())
            {
                using (var zlib = new ZLibStream(compressed, CompressionLevel.Optimal, true)) zlib.Write(raw);
                Chunk(png, "IDAT", compressed.ToArray());
            }
            Chunk(png, "IEND", Array.Empty<byte>());
            return png.ToArray();
        }

        /// <summary>An RGB image whose every pixel differs from its neighbours, seeded so two seeds give different images.</summary>
        public static byte[] Noise(int width, int height, int seed)
        {
            var samples = new byte[width * height * 3];
            var state = (uint)(seed * 2654435761u + 1);
            for (var i = 0; i < samples.Length; i++)
            {
                state = state * 1664525u + 1013904223u;
                samples[i] = (byte)(state >> 24);
            }
            return Encode(width, height, 2, samples, y => y % 5);
        }

        private static int Paeth(int a, int b, int c)
        {
            int p = a + b - c, pa = Math.Abs(p - a), pb = Math.Abs(p - b), pc = Math.Abs(p - c);
            return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
        }

        private static void Chunk(Stream png, string type, byte[] data)
        {
            var length = new byte[4];
            BigEndian(length, 0, (uint)data.Length);
            png.Write(length);
            var typed = new byte[4 + data.Length];
            Encoding.ASCII.GetBytes(type).CopyTo(typed, 0);
            data.CopyTo(typed, 4);
            png.Write(typed);
            var crc = 0xFFFFFFFFu;
            foreach (var t in typed)
            {
                crc ^= t;
                for (var k = 0; k < 8; k++) crc = (crc & 1) != 0 ? 0xEDB88320u ^ (crc >> 1) : crc >> 1;
            }
            var end = new byte[4];
            BigEndian(end, 0, crc ^ 0xFFFFFFFFu);
            png.Write(end);
        }

        private static void BigEndian(byte[] buffer, int offset, uint value)
        {
            buffer[offset] = (byte)(value >> 24);
            buffer[offset + 1] = (byte)(value >> 16);
            buffer[offset + 2] = (byte)(value >> 8);
            buffer[offset + 3] = (byte)value;
        }
    }
}

using System;
using System.Buffers;
using System.IO;
using MaterialConverter.Preview;
using StbImageSharp;

namespace MaterialConverter.Cli
{
    /// <summary>
    /// The preview's images from disk: PNG through <see cref="PngDecoder"/> (native inflate, reduced row by row as it
    /// decodes), the rest and the PNGs it leaves by StbImageSharp: JPEG, TGA, BMP, PSD, GIF (first frame) and Radiance HDR.
    /// StbImageSharp has no reduced-scale decoding (its JPEG decoder always runs the full inverse DCT), so its images are
    /// reduced to what the swatch needs the moment they are decoded, and the full-size pixels are dropped with the decoder's
    /// buffer. EXR, TIFF and DDS are recognised by their signature and refused with a reason, as are files too large to be
    /// a sensible texture; nothing here throws on a bad file. Thread-safe.
    /// </summary>
    public sealed class StbTextureSource : ITextureSource
    {
        private readonly int m_TexelsNeeded;

        /// <param name="texelsNeeded">The texels each side of an image keeps (<see cref="SwatchOptions.TexelsNeeded"/>); 0 keeps up to <see cref="TextureImage.MaxSize"/>.</param>
        public StbTextureSource(int texelsNeeded = 0)
        {
            m_TexelsNeeded = texelsNeeded;
        }

        /// <summary>Larger files are not read for a 128-pixel swatch.</summary>
        public const long MaxFileBytes = 256L * 1024 * 1024;
        /// <summary>Larger images (declared in the header) are not decoded: 16384 x 16384 RGBA is already 1 GiB.</summary>
        public const long MaxPixels = 16384L * 16384L;

        public TextureImage? Load(string path, out string? problem)
        {
            problem = null;
            try
            {
                var info = new FileInfo(path);
                if (!info.Exists)
                {
                    problem = "the file was not found";
                    return null;
                }
                if (info.Length > MaxFileBytes)
                {
                    problem = "the file is larger than " + (MaxFileBytes >> 20) + " MB";
                    return null;
                }
                // Read into a pooled buffer: a run reads a thousand maps, and each fresh array would be zeroed and then dropped.
                var bytes = ArrayPool<byte>.Shared.Rent((int)info.Length);
                try
                {
                    var length = ReadAll(path, bytes);
                    return Decode(path, bytes, length, out problem);
                }
                finally
                {
                    ArrayPool<byte>.Shared.Return(bytes);
                }
            }
            catch (Exception e) when (e is IOException || e is UnauthorizedAccessException || e is InvalidOperationException
                || e is ArgumentException || e is IndexOutOfRangeException || e is NotSupportedException || e is OverflowException)
            {
                problem = "it could not be decoded (" + e.Message.TrimEnd('.') + ")";
                return null;
            }
        }

        /// <summary>The first <paramref name="length"/> bytes of <paramref name="bytes"/>, the file at <paramref name="path"/>, as an image.</summary>
        private TextureImage? Decode(string path, byte[] bytes, int length, out string? problem)
        {
            problem = null;
            var file = bytes.AsSpan(0, length);
            var unsupported = UnsupportedFormat(file, path);
            if (unsupported != null)
            {
                problem = unsupported + " is not a format the preview decodes";
                return null;
            }
            if (PngDecoder.IsPng(file))
            {
                var outcome = PngDecoder.Decode(bytes, length, m_TexelsNeeded, MaxPixels, out var png, out var why);
                if (outcome == PngDecoder.Outcome.Decoded) return png;
                if (outcome == PngDecoder.Outcome.Failed)
                {
                    problem = "it could not be decoded (" + why + ")";
                    return null;
                }
            }
            using (var stream = new MemoryStream(bytes, 0, length, false))
            {
                var header = ImageInfo.FromStream(stream);
                if (header == null)
                {
                    problem = "it is not an image format the preview decodes";
                    return null;
                }
                if ((long)header.Value.Width * header.Value.Height > MaxPixels)
                {
                    problem = "its " + header.Value.Width + " x " + header.Value.Height + " pixels exceed the preview's limit";
                    return null;
                }
            }
            if (IsRadiance(file))
            {
                var hdr = ImageResultFloat.FromStream(new MemoryStream(bytes, 0, length, false), ColorComponents.RedGreenBlueAlpha);
                return TextureImage.FromRgbaFloat(hdr.Width, hdr.Height, hdr.Data, true, m_TexelsNeeded);
            }
            var image = ImageResult.FromStream(new MemoryStream(bytes, 0, length, false), ColorComponents.RedGreenBlueAlpha);
            return TextureImage.FromRgba8(image.Width, image.Height, image.Data, m_TexelsNeeded);
        }

        /// <summary>Reads the whole file into <paramref name="buffer"/>; returns its length (a file that grew since is read as far as the buffer holds).</summary>
        private static int ReadAll(string path, byte[] buffer)
        {
            using var handle = File.OpenHandle(path, FileMode.Open, FileAccess.Read, FileShare.Read, FileOptions.SequentialScan);
            var total = 0;
            int read;
            while (total < buffer.Length && (read = RandomAccess.Read(handle, buffer.AsSpan(total), total)) > 0) total += read;
            return total;
        }

        /// <summary>The name of a known format StbImageSharp cannot read, by signature first and extension second.</summary>
        private static string? UnsupportedFormat(ReadOnlySpan<byte> b, string path)
        {
            if (b.Length >= 4 && b[0] == 0x76 && b[1] == 0x2F && b[2] == 0x31 && b[3] == 0x01) return "OpenEXR";
            if (b.Length >= 4 && ((b[0] == 'I' && b[1] == 'I' && b[2] == 42 && b[3] == 0) || (b[0] == 'M' && b[1] == 'M' && b[2] == 0 && b[3] == 42))) return "TIFF";
            if (b.Length >= 4 && b[0] == 'D' && b[1] == 'D' && b[2] == 'S' && b[3] == ' ') return "DDS";
            switch (Path.GetExtension(path).ToLowerInvariant())
            {
                case ".exr": return "OpenEXR";
                case ".tif":
                case ".tiff": return "TIFF";
                case ".dds": return "DDS";
                case ".ktx":
                case ".ktx2": return "KTX";
                case ".webp": return "WebP";
                default: return null;
            }
        }

        private static bool IsRadiance(ReadOnlySpan<byte> b)
            => b.Length >= 2 && b[0] == '#' && b[1] == '?';
    }
}

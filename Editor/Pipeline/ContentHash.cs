using System.Security.Cryptography;
using System.Text;

namespace MaterialConverter.Pipeline
{
    /// <summary>
    /// SHA-256 of a file's bytes as lowercase hex: what the conversion manifest records to tell an untouched output from one
    /// a user edited. (<c>SHA256.HashData</c> is not in .NET Standard 2.1, so the instance API is used.)
    /// </summary>
    public static class ContentHash
    {
        public static string Of(byte[] bytes)
        {
            using (var sha = SHA256.Create()) return Hex(sha.ComputeHash(bytes));
        }

        /// <summary>The hash of what <paramref name="stream"/> reads from where it is to its end, read in pieces (a texture, a large report).</summary>
        public static string Of(System.IO.Stream stream)
        {
            using (var sha = SHA256.Create()) return Hex(sha.ComputeHash(stream));
        }

        private static string Hex(byte[] hash)
        {
            var text = new StringBuilder(hash.Length * 2);
            foreach (var b in hash) text.Append(b.ToString("x2", System.Globalization.CultureInfo.InvariantCulture));
            return text.ToString();
        }
    }
}

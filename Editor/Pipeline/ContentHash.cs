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
            using (var sha = SHA256.Create())
            {
                var hash = sha.ComputeHash(bytes);
                var text = new StringBuilder(hash.Length * 2);
                foreach (var b in hash) text.Append(b.ToString("x2", System.Globalization.CultureInfo.InvariantCulture));
                return text.ToString();
            }
        }
    }
}

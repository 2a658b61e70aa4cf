using System;
using System.Globalization;
using System.IO;
using System.Text;
using MaterialConverter.Tests;

namespace MaterialConverter.Benchmarks
{
    /// <summary>
    /// An asset library on disk, as issue 15 measured it: OBJ/MTL files in their own folders (each <c>lib_NNN/model.obj</c>
    /// with its <c>model.mtl</c>, so only the folder tells them apart), every material with five different 512 x 512 PNG
    /// maps (diffuse, specular, exponent, bump, alpha) taken from a pool of textures shared by the whole library. With as
    /// many textures as maps no two materials share one. Deterministic: the same arguments give the same bytes.
    /// </summary>
    public static class SyntheticLibrary
    {
        public const int TextureSize = 512;
        private static readonly string[] s_Maps = { "map_Kd", "map_Ks", "map_Ns", "bump", "map_d" };

        /// <summary>Writes the library into <paramref name="root"/> (created; left as it is when it already holds this library).</summary>
        public static void Write(string root, int materials, int textures, int files)
        {
            if (materials < 1 || textures < s_Maps.Length || files < 1) throw new ArgumentException("need at least 1 material, 5 textures and 1 file");
            var stamp = Path.Combine(root, "library.txt");
            var description = materials + " materials, " + textures + " textures, " + files + " files\n";
            if (File.Exists(stamp) && File.ReadAllText(stamp) == description) return;
            var pool = Path.Combine(root, "textures");
            Directory.CreateDirectory(pool);
            for (var t = 0; t < textures; t++) File.WriteAllBytes(Path.Combine(pool, TextureName(t)), Png(t));
            var perFile = (materials + files - 1) / files;
            for (var f = 0; f < files; f++)
            {
                var first = f * perFile;
                var count = Math.Min(perFile, materials - first);
                if (count <= 0) break;
                var folder = Path.Combine(root, "lib_" + f.ToString("000", CultureInfo.InvariantCulture));
                Directory.CreateDirectory(folder);
                File.WriteAllText(Path.Combine(folder, "model.mtl"), Mtl(first, count, textures));
                File.WriteAllText(Path.Combine(folder, "model.obj"), Obj(first, count));
            }
            File.WriteAllText(stamp, description);
        }

        private static string TextureName(int t) => "tex_" + t.ToString("0000", CultureInfo.InvariantCulture) + ".png";

        private static string Mtl(int first, int count, int textures)
        {
            var text = new StringBuilder("# Synthetic asset library (Tools~/Benchmarks/SyntheticLibrary.cs)\n");
            for (var i = first; i < first + count; i++)
            {
                var f = (i % 89) / 89.0;
                text.Append("\nnewmtl material_").Append(i.ToString(CultureInfo.InvariantCulture)).Append('\n')
                    .Append("Ka 0 0 0\nKd ").Append(N(0.4 + 0.6 * f)).Append(' ').Append(N(0.8)).Append(' ').Append(N(1 - f)).Append('\n')
                    .Append("Ks 0.5 0.5 0.5\nNs ").Append(10 + i % 500).Append("\nNi 1.45\nd 1\nillum 2\n");
                for (var k = 0; k < s_Maps.Length; k++)
                {
                    // Five different maps per material: consecutive pool entries, so a pool of 5 x materials is all distinct.
                    var texture = (i * s_Maps.Length + k) % textures;
                    text.Append(s_Maps[k]).Append(k == 3 ? " -bm 0.5" : "").Append(" ../textures/").Append(TextureName(texture)).Append('\n');
                }
            }
            return text.ToString();
        }

        private static string Obj(int first, int count)
        {
            var text = new StringBuilder("# Synthetic asset library\nmtllib model.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n");
            for (var i = first; i < first + count; i++)
                text.Append("usemtl material_").Append(i.ToString(CultureInfo.InvariantCulture)).Append("\nf 1/1 2/2 3/3\n");
            return text.ToString();
        }

        private static string N(double v) => v.ToString("0.###", CultureInfo.InvariantCulture);

        /// <summary>
        /// A 512 x 512 RGB image, different for every index: tiles, rings, a gradient and a fine grain, stored as an image
        /// editor stores a painted map (every row Paeth-filtered, zlib at its default level), about 0.4 MB.
        /// </summary>
        private static byte[] Png(int index)
        {
            const int stride = TextureSize * 3;
            var pixels = new byte[stride * TextureSize];
            var tile = 8 + index % 56;
            for (var y = 0; y < TextureSize; y++)
            for (var x = 0; x < TextureSize; x++)
            {
                var hash = (uint)(x * 73856093 ^ y * 19349663 ^ index * 83492791);
                hash ^= hash >> 13;
                hash *= 0x5bd1e995;
                var grain = (int)(hash >> 29);
                var checker = ((x / tile + y / tile) & 1) * 90;
                var dx = x - 256;
                var dy = y - 256;
                var ring = (int)(Math.Sqrt(dx * dx + dy * dy) * (1 + index % 7)) & 63;
                var o = y * stride + x * 3;
                pixels[o] = (byte)(40 + checker + grain + (index * 37) % 60);
                pixels[o + 1] = (byte)(60 + ring * 2 + grain);
                pixels[o + 2] = (byte)(30 + (x + index * 11) % 128 + grain);
            }
            return TestPng.Encode(TextureSize, TextureSize, 2, pixels, _ => 4);
        }
    }
}

using System;
using System.Collections.Generic;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Surface;

namespace MaterialConverter.Interpretation
{
    /// <summary>
    /// What a texture's file name says about a normal map, the one home of both rules for every format. Only the file
    /// name counts, never a folder (<c>C:\Textures\Normals\albedo.png</c> is not a normal map), with <c>\</c> and <c>/</c>
    /// both separators. The name is cut into words at anything but letters and digits and where the case turns
    /// (<c>WallNormal</c>, <c>NRMBrick</c>, <c>NormalDX</c>), digits at a word's ends dropped (<c>NRM2</c>, <c>n01</c>).
    /// <list type="bullet">
    /// <item>A normal map (for textures in bump slots; Blender import_fbx.py: "applications abuse bump") has one of the words
    /// exporters and texture tools use: normal(s), normalmap, nrm, nor (Poly Haven's <c>_nor_gl</c>), norm, nmap, or a lone n
    /// (<c>rock_n_01</c>, Unreal's <c>T_Rock_N</c>). Whole words only, so <c>snormal</c> and <c>abnormal</c> are not.</item>
    /// <item>A DirectX (Y-) normal map, the only hint a format that does not state the convention gives (Substance's and
    /// Quixel's <c>_DX</c> exports, <c>normal_directx</c>): a word dx or directx, or a normal-map word ending in dx
    /// (<c>normaldx</c>). A guess, so every use is reported; a source that states its convention (glTF, 3ds Max's
    /// flip-green setting, Unity's importer) is never overridden.</item>
    /// </list>
    /// </summary>
    internal static class NormalMapNames
    {
        private static readonly HashSet<string> s_Words = new HashSet<string>(StringComparer.OrdinalIgnoreCase)
        {
            "normal", "normals", "normalmap", "normalmaps", "nrm", "nor", "norm", "nmap", "n",
        };

        /// <summary>The word of the file name that marks a normal map, as written (<c>NRM2</c>), or null when none does.</summary>
        public static string? MarkerWord(string path)
        {
            foreach (var word in Words(path))
                if (s_Words.Contains(TrimDigits(word))) return word;
            return null;
        }

        public static bool LooksLikeNormalMap(string path) => MarkerWord(path) != null;

        /// <summary>Why a texture is taken for a normal map, in the words the diagnostics of every format use.</summary>
        public static string Reason(string markerWord) => "its file name has the word '" + markerWord + "', which names normal maps";

        /// <summary>True when a word of the file name marks DirectX: "dx", "directx", or a normal-map word ending in "dx" ("normaldx", "nrmdx").</summary>
        public static bool SaysDirectX(string path)
        {
            foreach (var raw in Words(path))
            {
                // Digits stay: "dx11" is a DirectX version in a name that may well say "ogl" too, not a convention.
                var word = raw.ToLowerInvariant();
                if (word == "dx" || word == "directx") return true;
                if (word.Length > 2 && word.EndsWith("dx", StringComparison.Ordinal) && s_Words.Contains(word.Substring(0, word.Length - 2))) return true;
            }
            return false;
        }

        /// <summary>
        /// Marks <see cref="SurfaceDescription.Normal"/> and <see cref="SurfaceDescription.CoatNormal"/> DirectX when their source
        /// did not state a convention and the file name says DirectX, reporting each under <paramref name="code"/>.
        /// </summary>
        public static void Apply(SurfaceDescription s, string code)
        {
            s.Normal = Guess(s.Normal, s.Diagnostics, code);
            s.CoatNormal = Guess(s.CoatNormal, s.Diagnostics, code);
        }

        private static NormalMapInput? Guess(NormalMapInput? normal, DiagnosticBag diagnostics, string code)
        {
            if (normal == null || normal.ConventionStated || normal.Convention == NormalConvention.DirectX) return normal;
            var path = normal.Texture.PathAsWritten ?? normal.Texture.Path;
            if (!SaysDirectX(path)) return normal;
            diagnostics.Add(Severity.Approximated, code, normal.Origin.Location,
                "The normal map '" + path + "' is named like a DirectX (Y-) map, and the source does not say which convention it uses.",
                "guessed DirectX from the name and flipped its green channel; rename the file if it is an OpenGL (Y+) map");
            return normal.WithConvention(NormalConvention.DirectX);
        }

        /// <summary>The words of the file name (without its extension), as written.</summary>
        private static IEnumerable<string> Words(string path)
        {
            var name = FileNameWithoutExtension(path);
            var start = 0;
            for (var i = 1; i <= name.Length; i++)
            {
                if (i < name.Length && !IsBoundary(name, i)) continue;
                var word = Word(name, start, i);
                start = i;
                if (word != null) yield return word;
            }
        }

        private static string TrimDigits(string word) => word.Trim('0', '1', '2', '3', '4', '5', '6', '7', '8', '9');

        private static string FileNameWithoutExtension(string path)
        {
            var slash = path.LastIndexOfAny(new[] { '/', '\\' });
            var name = slash >= 0 ? path.Substring(slash + 1) : path;
            var dot = name.LastIndexOf('.');
            return dot > 0 ? name.Substring(0, dot) : name;
        }

        /// <summary>A word ends before <paramref name="i"/>: at a separator, or where the case turns (aB, ABc).</summary>
        private static bool IsBoundary(string name, int i)
        {
            char previous = name[i - 1], current = name[i];
            if (!char.IsLetterOrDigit(previous) || !char.IsLetterOrDigit(current)) return true;
            if (char.IsLower(previous) && char.IsUpper(current)) return true;
            return char.IsUpper(previous) && char.IsUpper(current) && i + 1 < name.Length && char.IsLower(name[i + 1]);
        }

        /// <summary>The letters and digits of [start, end), or null when there are none.</summary>
        private static string? Word(string name, int start, int end)
        {
            while (start < end && !char.IsLetterOrDigit(name[start])) start++;
            while (end > start && !char.IsLetterOrDigit(name[end - 1])) end--;
            return end > start ? name.Substring(start, end - start) : null;
        }
    }
}

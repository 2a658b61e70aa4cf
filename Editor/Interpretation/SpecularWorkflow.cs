using System;
using MaterialConverter.Model;

namespace MaterialConverter.Interpretation
{
    /// <summary>
    /// Specular-workflow colours (diffuse + F0 specular colour: glTF specular-glossiness, Unity's Standard (Specular setup), URP
    /// Lit specular workflow, HDRP's Specular Color material) -> metalness and base colour, by Khronos's reference conversion
    /// (KhronosGroup/glTF extensions/2.0/Archived/KHR_materials_pbrSpecularGlossiness/examples/convert-between-workflows,
    /// three.pbrUtilities.js ConvertToMetallicRoughness): metalness solves a quadratic in the perceived brightness of diffuse
    /// and specular, and the base colour blends the diffuse and specular estimates by metalness squared.
    /// </summary>
    internal static class SpecularWorkflow
    {
        /// <summary>F0 of a dielectric at IOR 1.5, the threshold below which a specular colour means "not metal".</summary>
        public const float DielectricSpecular = 0.04f;
        private const float k_Epsilon = 1e-6f;

        /// <summary>Metalness in [0, 1] for a diffuse and a specular (F0) colour, both linear RGB (3 or more components).</summary>
        public static float SolveMetallic(float[] diffuse, float[] specular)
        {
            var d = PerceivedBrightness(diffuse);
            var sp = PerceivedBrightness(specular);
            if (sp < DielectricSpecular) return 0;
            var oneMinusSpecularStrength = 1 - Max(specular);
            const float a = DielectricSpecular;
            var b = d * oneMinusSpecularStrength / (1 - DielectricSpecular) + sp - 2 * DielectricSpecular;
            var c = DielectricSpecular - sp;
            var discriminant = Math.Max(b * b - 4 * a * c, 0);
            return ValueMath.Clamp01((float)((-b + Math.Sqrt(discriminant)) / (2 * a)));
        }

        /// <summary>The metallic-roughness base colour (linear RGB, clamped to [0, 1]) for <paramref name="metallic"/> from <see cref="SolveMetallic"/>.</summary>
        public static float[] BaseColor(float[] diffuse, float[] specular, float metallic)
        {
            var oneMinusSpecularStrength = 1 - Max(specular);
            var result = new float[3];
            for (var i = 0; i < 3; i++)
            {
                var fromDiffuse = diffuse[i] * oneMinusSpecularStrength / (1 - DielectricSpecular) / Math.Max(1 - metallic, k_Epsilon);
                var fromSpecular = (specular[i] - DielectricSpecular * (1 - metallic)) / Math.Max(metallic, k_Epsilon);
                var t = metallic * metallic;
                result[i] = ValueMath.Clamp01(fromDiffuse + (fromSpecular - fromDiffuse) * t);
            }
            return result;
        }

        /// <summary>sqrt(0.299 r^2 + 0.587 g^2 + 0.114 b^2), as babylon.colorExtensions.js getPerceivedBrightness.</summary>
        public static float PerceivedBrightness(float[] c) => (float)Math.Sqrt(0.299 * c[0] * c[0] + 0.587 * c[1] * c[1] + 0.114 * c[2] * c[2]);

        private static float Max(float[] c) => Math.Max(c[0], Math.Max(c[1], c[2]));

    }
}

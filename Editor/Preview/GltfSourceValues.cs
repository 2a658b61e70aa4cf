using System;
using MaterialConverter.Model.Source;
using MaterialConverter.Model.Surface;

namespace MaterialConverter.Preview
{
    /// <summary>
    /// glTF factors and textureInfos read for the source swatch, the way a conforming viewer reads them: a value that is
    /// missing, not a number or not finite is the specification's default; a value outside the schema's range is clamped
    /// into it (glTF 2.0 §5.19-5.22 and each extension's schema). Factors multiply their textures.
    /// </summary>
    internal static class GltfSourceValues
    {
        private static readonly ValueOrigin s_Origin = ValueOrigin.Default;

        /// <summary>A number property, <paramref name="fallback"/> when it is absent or unusable, clamped into [min, max].</summary>
        public static float Number(SourceMaterial m, string name, float fallback, float min, float max)
        {
            var numbers = m.Find(name)?.Value.Numbers;
            if (numbers == null || numbers.Length == 0 || !IsFinite(numbers[0])) return fallback;
            return Clamp((float)numbers[0], min, max);
        }

        /// <summary>A vector property of fallback's length; each unusable component is the default, each other one clamped into [min, max].</summary>
        public static float[] Vector(SourceMaterial m, string name, float[] fallback, float min, float max)
        {
            var result = (float[])fallback.Clone();
            var numbers = m.Find(name)?.Value.Numbers;
            if (numbers == null || numbers.Length < fallback.Length) return result;
            for (var i = 0; i < result.Length; i++)
                if (IsFinite(numbers[i])) result[i] = Clamp((float)numbers[i], min, max);
            return result;
        }

        /// <summary>
        /// The texture of <paramref name="slot"/> read through <paramref name="channel"/>, with KHR_texture_transform applied in the
        /// swatch's V-up UVs; null when the slot has none.
        /// </summary>
        public static TextureReference? Texture(SourceMaterial m, string slot, ColorSpace space, TextureChannel channel = TextureChannel.Default)
        {
            var texture = m.FindTexture(slot);
            if (texture == null) return null;
            var reference = SourceTextures.Reference(texture, space, channel);
            reference.Transform = Placement(At(texture.UvOffset, 0, 0), At(texture.UvOffset, 1, 0), IsFinite(texture.UvRotation) ? texture.UvRotation : 0,
                At(texture.UvScale, 0, 1), At(texture.UvScale, 1, 1));
            return reference;
        }

        /// <summary>
        /// KHR_texture_transform in the swatch's V-up UVs. The reader keeps the extension's offset, rotation and scale as written,
        /// in glTF's V-down UVs (§3.8.2.3), where the README applies uv' = T R S uv with R = [cos r, sin r; -sin r, cos r]. With
        /// v = 1 - v' on both sides that map becomes: the same scale, the same angle counter-clockwise, and the offset
        /// (ox + sy sin r, 1 - oy - sy cos r); without rotation, glTFast's and UniVRM's offset.y = 1 - offset.y - scale.y.
        /// </summary>
        internal static UvTransform Placement(double offsetU, double offsetV, double rotation, double scaleU, double scaleV)
        {
            var sin = Math.Sin(rotation);
            var cos = Math.Cos(rotation);
            return new UvTransform((float)scaleU, (float)scaleV, (float)(offsetU + scaleV * sin), (float)(1 - offsetV - scaleV * cos), (float)(rotation * 180 / Math.PI));
        }

        /// <summary>A normal textureInfo's scale (§5.21, default 1), 1 when it is not finite.</summary>
        public static float Strength(SourceMaterial m, string slot)
        {
            var scale = m.FindTexture(slot)?.Strength ?? 1;
            return IsFinite(scale) ? (float)scale : 1;
        }

        /// <summary>factor x texture, or the factor alone.</summary>
        public static SurfaceInput Scalar(float factor, TextureReference? texture)
            => texture == null ? SurfaceInput.Scalar(factor, s_Origin) : SurfaceInput.Product(new[] { factor }, texture, s_Origin);

        /// <summary>factor.rgb x texture.rgb, or the factor alone.</summary>
        public static SurfaceInput Color(float[] factor, TextureReference? texture)
        {
            var rgb = new[] { factor[0], factor[1], factor[2] };
            return texture == null ? SurfaceInput.Color(rgb[0], rgb[1], rgb[2], s_Origin) : SurfaceInput.Product(rgb, texture, s_Origin);
        }

        public static bool IsBlack(float[] c) => c[0] <= 0 && c[1] <= 0 && c[2] <= 0;

        public static float Peak(float[] c) => Math.Max(c[0], Math.Max(c[1], c[2]));

        private static double At(double[] values, int index, double fallback)
            => values != null && values.Length > index && IsFinite(values[index]) ? values[index] : fallback;

        private static bool IsFinite(double v) => !double.IsNaN(v) && !double.IsInfinity(v);

        private static float Clamp(float v, float min, float max) => v < min ? min : v > max ? max : v;
    }
}

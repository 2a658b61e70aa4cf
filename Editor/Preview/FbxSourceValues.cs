using System;
using MaterialConverter.Model.Source;
using MaterialConverter.Model.Surface;

namespace MaterialConverter.Preview
{
    /// <summary>
    /// One FBX material's values under a flavour's property prefix ("Maya|", "3dsMax|Parameters|", none for classic), read
    /// for the source swatch: only finite numbers count (NaN, infinities and text read as absent, so the caller's application
    /// default applies), and textures carry the FBX texture placement. Independent of the interpreter's own view on purpose.
    /// </summary>
    internal sealed class FbxSourceValues
    {
        public FbxSourceValues(SourceMaterial material, string prefix)
        {
            Material = material;
            Prefix = prefix;
        }

        public SourceMaterial Material { get; }
        public string Prefix { get; }

        public SourceProperty? Prop(string name) => Material.Find(Prefix + name);

        public float? Scalar(string name)
        {
            var n = Prop(name)?.Value.Numbers;
            return n != null && n.Length > 0 && IsFinite(n[0]) ? (float)n[0] : (float?)null;
        }

        public float ScalarOr(string name, float fallback) => Scalar(name) ?? fallback;

        /// <summary>The first three components (a single number widened to grey; a fourth, alpha, ignored), or null.</summary>
        public float[]? Color(string name)
        {
            var n = Prop(name)?.Value.Numbers;
            if (n == null || n.Length == 0) return null;
            var c = n.Length < 3 ? new[] { n[0], n[0], n[0] } : new[] { n[0], n[1], n[2] };
            foreach (var x in c)
                if (!IsFinite(x)) return null;
            return new[] { (float)c[0], (float)c[1], (float)c[2] };
        }

        public float[] ColorOr(string name, float[] fallback) => Color(name) ?? fallback;

        public bool? Flag(string name)
        {
            var v = Scalar(name);
            return v == null ? (bool?)null : v.Value != 0;
        }

        public SourceTexture? Map(string slot) => Material.FindTexture(Prefix + slot);

        /// <summary>The map on <paramref name="slot"/> unless its switch (3ds Max name_map_on, Stingray use_name_map) is off.</summary>
        public SourceTexture? MapIfOn(string slot, string switchName)
        {
            var map = Map(slot);
            return map != null && Flag(switchName) != false ? map : null;
        }

        /// <summary>
        /// The texture as a channel samples it, placed as FBX places textures: texcoord = S^-1 R^-1 (uv - T) from the Texture's
        /// Scaling, Rotation and Translation (pivots are not applied; exact when the scale is uniform or there is no rotation).
        /// </summary>
        public static TextureReference Texture(SourceTexture t, ColorSpace colorSpace, TextureChannel? channel = null)
        {
            var reference = SourceTextures.Reference(t, colorSpace, channel ?? t.Channel);
            var tx = At(t.UvOffset, 0, 0);
            var ty = At(t.UvOffset, 1, 0);
            var sx = At(t.UvScale, 0, 1);
            var sy = At(t.UvScale, 1, 1);
            if (sx == 0) sx = 1;
            if (sy == 0) sy = 1;
            var angle = IsFinite(t.UvRotation) ? t.UvRotation : 0;
            var cos = Math.Cos(angle);
            var sin = Math.Sin(angle);
            var ox = -(cos * tx + sin * ty) / sx;
            var oy = -(-sin * tx + cos * ty) / sy;
            reference.Transform = new UvTransform((float)(1 / sx), (float)(1 / sy), (float)ox, (float)oy, (float)(-angle * 180 / Math.PI));
            return reference;
        }

        /// <summary>A scalar or colour constant as a channel input.</summary>
        public static SurfaceInput Constant(float[] c)
            => c.Length >= 3 ? SurfaceInput.Color(c[0], c[1], c[2], ValueOrigin.Default) : SurfaceInput.Scalar(c[0], ValueOrigin.Default);

        public static SurfaceInput Constant(float value) => SurfaceInput.Scalar(value, ValueOrigin.Default);

        /// <summary>The map alone when there is one (Maya, 3ds Max and Stingray let a connected map replace the value), else the value.</summary>
        public static SurfaceInput Replaced(float[] value, SourceTexture? map, ColorSpace colorSpace, TextureChannel? channel = null)
            => map != null ? MapTimes(null, map, colorSpace, channel) : Constant(value);

        /// <summary>
        /// <paramref name="scale"/> x a map that replaces its value (the map alone when null). A missing file is the map alone
        /// whatever the scale, so the preview leaves it out to the shader's default, as it does for the converter's replaced
        /// maps: a missing file, already reported, must not pose as a difference of interpretation.
        /// </summary>
        public static SurfaceInput MapTimes(float[]? scale, SourceTexture map, ColorSpace colorSpace, TextureChannel? channel = null)
        {
            var texture = Texture(map, colorSpace, channel);
            return scale == null || texture.IsMissing ? SurfaceInput.FromTexture(texture, ValueOrigin.Default) : SurfaceInput.Product(scale, texture, ValueOrigin.Default);
        }

        /// <summary>Value x map (glTF factors, FBX SDK factors over a colour map), the value alone without a map.</summary>
        public static SurfaceInput Multiplied(float[] value, SourceTexture? map, ColorSpace colorSpace, TextureChannel? channel = null)
            => map != null ? SurfaceInput.Product(value, Texture(map, colorSpace, channel), ValueOrigin.Default) : Constant(value);

        public static float Max(float[] c) => Math.Max(c[0], Math.Max(c[1], c[2]));

        public static float Mean(float[] c) => (c[0] + c[1] + c[2]) / 3f;

        public static float[] Scaled(float[] c, float k) => new[] { c[0] * k, c[1] * k, c[2] * k };

        public static float[] Grey(float v) => new[] { v, v, v };

        private static bool IsFinite(double v) => !double.IsNaN(v) && !double.IsInfinity(v);

        private static double At(double[] values, int index, double fallback)
            => values != null && values.Length > index && IsFinite(values[index]) ? values[index] : fallback;
    }
}

using System;
using System.Globalization;

namespace MaterialConverter.Model.Surface
{
    /// <summary>
    /// One channel of a <see cref="SurfaceDescription"/>: a constant (1 component for scalars, 3 for colours), a texture,
    /// the product of both, or an affine map of a texture (offset + constant x texture: Unity's smoothness scales and remaps);
    /// with where it came from and an optional note for the user. Colour constants are linear.
    /// </summary>
    public sealed class SurfaceInput
    {
        private SurfaceInput(float[]? constant, TextureReference? texture, ValueOrigin origin, string? note, TextureReference? decalMask = null, float offset = 0)
        {
            Constant = constant;
            Texture = texture;
            Origin = origin;
            Note = note;
            DecalMask = decalMask;
            Offset = offset;
        }

        /// <summary>The constant factor, or null when only a texture drives the channel.</summary>
        public float[]? Constant { get; }
        public TextureReference? Texture { get; }
        public ValueOrigin Origin { get; }
        public string? Note { get; }
        /// <summary>
        /// When set, the texture is laid over the constant where this mask is 1 (MTL <c>decal</c>) instead of multiplying it.
        /// </summary>
        public TextureReference? DecalMask { get; }
        /// <summary>Added to constant x texture (0 for every input but <see cref="Affine"/>).</summary>
        public float Offset { get; }

        public static SurfaceInput Scalar(float value, ValueOrigin origin, string? note = null)
            => new SurfaceInput(new[] { value }, null, origin, note);

        public static SurfaceInput Color(float r, float g, float b, ValueOrigin origin, string? note = null)
            => new SurfaceInput(new[] { r, g, b }, null, origin, note);

        public static SurfaceInput FromTexture(TextureReference texture, ValueOrigin origin, string? note = null)
            => new SurfaceInput(null, texture, origin, note);

        /// <summary>Constant x texture (MTL <c>Kd</c> with <c>map_Kd</c>, glTF factor with texture).</summary>
        public static SurfaceInput Product(float[] constant, TextureReference texture, ValueOrigin origin, string? note = null)
            => new SurfaceInput(constant, texture, origin, note);

        /// <summary>The texture where <paramref name="mask"/> is 1, the constant elsewhere (MTL <c>decal</c> over <c>map_Kd</c>).</summary>
        public static SurfaceInput Decal(float[] constant, TextureReference texture, TextureReference mask, ValueOrigin origin, string? note = null)
            => new SurfaceInput(constant, texture, origin, note, mask);

        /// <summary>
        /// offset + scale x texture, exactly (Unity: roughness = 1 - smoothnessScale x map.a is offset 1, scale -smoothnessScale;
        /// HDRP's remap lerp(min, max, map) is offset min, scale max - min).
        /// </summary>
        public static SurfaceInput Affine(float offset, float scale, TextureReference texture, ValueOrigin origin, string? note = null)
            => new SurfaceInput(new[] { scale }, texture, origin, note, null, offset);

        public bool IsTextured => Texture != null;

        /// <summary>True for offset + scale x texture with an offset other than 0.</summary>
        public bool IsAffine => Offset != 0 && Texture != null;

        /// <summary>The scalar constant (a colour's mean), or <paramref name="fallback"/> when there is none.</summary>
        public float ScalarOr(float fallback)
        {
            if (Constant == null || Constant.Length == 0) return fallback;
            if (Constant.Length == 1) return Constant[0];
            return (Constant[0] + Constant[1] + Constant[2]) / 3f;
        }

        public SurfaceInput WithNote(string note) => new SurfaceInput(Constant, Texture, Origin, Note == null ? note : Note + " " + note, DecalMask, Offset);

        public override string ToString()
        {
            var constant = Constant == null ? null : string.Join(" ", Array.ConvertAll(Constant, c => c.ToString("0.###", CultureInfo.InvariantCulture)));
            if (Texture == null) return constant ?? "";
            var product = constant == null ? Texture.ToString() : constant + " x " + Texture;
            return Offset == 0 ? product : Offset.ToString("0.###", CultureInfo.InvariantCulture) + " + " + product;
        }
    }
}

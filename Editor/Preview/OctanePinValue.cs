using MaterialConverter.Model.Surface;

namespace MaterialConverter.Preview
{
    /// <summary>
    /// What one texture pin of a built Octane graph evaluates to, in the terms the swatch shader draws: a constant, an image,
    /// constant x image, or an image laid over a constant through a mask (Mix texture). Anything else has no such form, and
    /// <see cref="OctanePinReader"/> reports it instead of building one.
    /// </summary>
    internal sealed class OctanePinValue
    {
        public OctanePinValue(float[]? constant, TextureReference? texture, TextureReference? mask = null)
        {
            Constant = constant;
            Texture = texture;
            Mask = mask;
        }

        /// <summary>The constant factor (1 component for grey, 3 for colour), or null when the image stands alone.</summary>
        public float[]? Constant { get; }
        public TextureReference? Texture { get; }
        /// <summary>Where this mask is 1 the image shows, elsewhere the constant (Mix texture, amount linked).</summary>
        public TextureReference? Mask { get; }

        public static OctanePinValue Of(params float[] constant) => new OctanePinValue(constant, null);

        /// <summary>The constant's mean, or <paramref name="fallback"/> when there is none or an image is involved.</summary>
        public float ConstantOr(float fallback)
        {
            if (Texture != null || Constant == null || Constant.Length == 0) return fallback;
            return Constant.Length == 1 ? Constant[0] : (Constant[0] + Constant[1] + Constant[2]) / 3f;
        }

        /// <summary>The constant factor's mean, 1 without one: how much the value scales its image.</summary>
        public float Factor => Constant == null || Constant.Length == 0 ? 1 : Constant.Length == 1 ? Constant[0] : (Constant[0] + Constant[1] + Constant[2]) / 3f;

        /// <summary>True when the value is a constant whose every component is <paramref name="value"/>.</summary>
        public bool Is(float value)
        {
            if (Texture != null || Constant == null) return false;
            foreach (var c in Constant)
                if (c != value) return false;
            return true;
        }

        /// <summary>a x b, or null when both hold an image or either is masked: the shader draws one image per channel.</summary>
        public static OctanePinValue? Product(OctanePinValue a, OctanePinValue b)
        {
            if ((a.Texture != null && b.Texture != null) || a.Mask != null || b.Mask != null) return null;
            if (a.Texture != null) return b.Constant == null ? a : a.Times(b.Constant);
            return b.Times(a.Constant!);
        }

        /// <summary>This value times a constant (component-wise, a grey factor scaling every component); not for a masked value.</summary>
        private OctanePinValue Times(float[] factor)
        {
            if (Constant == null) return new OctanePinValue(factor, Texture);
            var length = System.Math.Max(Constant.Length, factor.Length);
            var product = new float[length];
            for (var i = 0; i < length; i++) product[i] = Constant[System.Math.Min(i, Constant.Length - 1)] * factor[System.Math.Min(i, factor.Length - 1)];
            return new OctanePinValue(product, Texture);
        }

        /// <summary>The value as a shader channel; the origin says it came from the graph.</summary>
        public SurfaceInput ToInput(ValueOrigin origin)
        {
            if (Texture == null) return Constant!.Length >= 3 ? SurfaceInput.Color(Constant[0], Constant[1], Constant[2], origin) : SurfaceInput.Scalar(Constant[0], origin);
            if (Mask != null) return SurfaceInput.Decal(Constant!, Texture, Mask, origin);
            return Constant == null ? SurfaceInput.FromTexture(Texture, origin) : SurfaceInput.Product(Constant, Texture, origin);
        }
    }
}

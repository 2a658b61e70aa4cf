using System;
using System.Numerics;
using System.Runtime.CompilerServices;
using MaterialConverter.Model.Source;
using MaterialConverter.Model.Surface;

namespace MaterialConverter.Preview
{
    /// <summary>
    /// Samples one <see cref="TextureReference"/> as a channel uses it: UV transform (scale, rotation, offset), wrap or
    /// clamp, bilinear filtering of decoded values (sRGB maps are decoded before filtering) from the mip level that suits
    /// the swatch size, channel pick and invert.
    /// UV has V up (OBJ, FBX); image rows are stored top first, so row = (1 - v) x height.
    /// </summary>
    internal sealed class TextureSampler
    {
        private readonly TextureImage m_Image;
        private readonly TexelLevel m_Level;
        private Vector2[]? m_Slopes;
        private readonly TextureChannel m_Channel;
        private readonly bool m_Invert;
        private readonly bool m_Clamp;
        private readonly int m_Width, m_Height;
        private readonly float m_InvWidth, m_InvHeight;
        // The UV transform and the level's size folded into one affine map from (u, v) to texel coordinates.
        private readonly float m_XU, m_XV, m_X0, m_YU, m_YV, m_Y0;

        public TextureSampler(TextureReference reference, PreviewContext context)
        {
            m_Image = context.Load(reference.Path);
            m_Channel = reference.Channel;
            m_Invert = reference.Invert;
            m_Clamp = reference.Clamp;
            var t = reference.Transform;
            var radians = t.RotationDegrees * MathF.PI / 180f;
            float cos = MathF.Cos(radians), sin = MathF.Sin(radians);
            var level = m_Image.Level(reference.ColorSpace == ColorSpace.Srgb);
            // A coarser level is built only when it will be read: its size alone says whether it still has a texel per pixel.
            while (level.HasNext && TexelsPerUvUnit(level.NextWidth, level.NextHeight, t, cos, sin) >= context.PixelsPerUvUnit) level = level.Next!;
            m_Level = level;
            m_Width = level.Width;
            m_Height = level.Height;
            m_InvWidth = 1f / m_Width;
            m_InvHeight = 1f / m_Height;
            // Scale, then rotate, then offset (UvTransform's order); then x = tu w - 0.5 and y = (1 - tv) h - 0.5 (texel centres).
            m_XU = m_Width * t.ScaleU * cos;
            m_XV = -m_Width * t.ScaleV * sin;
            m_X0 = m_Width * t.OffsetU - 0.5f;
            m_YU = -m_Height * t.ScaleU * sin;
            m_YV = -m_Height * t.ScaleV * cos;
            m_Y0 = m_Height * (1 - t.OffsetV) - 0.5f;
            if (reference.UvSet != 0) context.Note("UV set " + reference.UvSet + " drawn with the sphere's only UV set");
        }

        /// <summary>How many texels of a level of this size one unit of u or of v crosses, whichever is fewer.</summary>
        private static float TexelsPerUvUnit(int width, int height, UvTransform t, float cos, float sin)
        {
            var alongU = Math.Abs(t.ScaleU) * Length(width * cos, height * sin);
            var alongV = Math.Abs(t.ScaleV) * Length(width * sin, height * cos);
            return Math.Min(alongU, alongV);
        }

        private static float Length(float x, float y) => MathF.Sqrt(x * x + y * y);

        public bool IsPlaceholder => m_Image.IsPlaceholder;

        /// <summary>The image's colour after channel pick and invert (a scalar channel is repeated in RGB).</summary>
        public Vector3 Color(float u, float v)
        {
            var c = Sample(u, v);
            Vector3 rgb;
            switch (m_Channel)
            {
                case TextureChannel.Default:
                    rgb = new Vector3(c.X, c.Y, c.Z);
                    break;
                default:
                    rgb = new Vector3(ScalarOf(c, m_Channel));
                    break;
            }
            return m_Invert ? Vector3.One - rgb : rgb;
        }

        /// <summary>The image as a scalar: the chosen channel, else the mean of RGB (what a greyscale image node reads).</summary>
        public float Scalar(float u, float v)
        {
            var s = ScalarOf(Sample(u, v), m_Channel);
            return m_Invert ? 1 - s : s;
        }

        /// <summary>
        /// The gradient (d/du, d/dv) of <see cref="Scalar"/>, for bump mapping: one bilinear fetch from the level's slope
        /// map (see <see cref="TexelLevel.Slopes"/>) carried through the UV transform by the chain rule.
        /// </summary>
        public Vector2 Slope(float u, float v)
        {
            var slopes = m_Slopes ?? (m_Slopes = m_Level.Slopes(m_Channel, m_Clamp));
            Locate(u, v, out var xa, out var xb, out var ya, out var yb, out var fx, out var fy);
            var w = m_Width;
            var s = Vector2.Lerp(Vector2.Lerp(slopes[ya * w + xa], slopes[ya * w + xb], fx), Vector2.Lerp(slopes[yb * w + xa], slopes[yb * w + xb], fx), fy);
            var gradient = new Vector2(s.X * m_XU + s.Y * m_YU, s.X * m_XV + s.Y * m_YV);
            return m_Invert ? -gradient : gradient;
        }

        /// <summary>A texel as a scalar: the chosen channel, else the mean of RGB (what a greyscale image node reads).</summary>
        internal static float ScalarOf(Vector4 c, TextureChannel channel)
        {
            switch (channel)
            {
                case TextureChannel.Default: return (c.X + c.Y + c.Z) * (1f / 3f);
                case TextureChannel.Red: return c.X;
                case TextureChannel.Green: return c.Y;
                case TextureChannel.Blue: return c.Z;
                case TextureChannel.Alpha:
                case TextureChannel.Matte: return c.W;
                case TextureChannel.Luminance: return 0.2126f * c.X + 0.7152f * c.Y + 0.0722f * c.Z;
                default: return c.X;
            }
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        private Vector4 Sample(float u, float v)
        {
            Locate(u, v, out var xa, out var xb, out var ya, out var yb, out var fx, out var fy);
            var w = m_Width;
            return Blend(m_Level.Texel(ya * w + xa), m_Level.Texel(ya * w + xb), m_Level.Texel(yb * w + xa), m_Level.Texel(yb * w + xb), fx, fy);
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        private static Vector4 Blend(Vector4 topLeft, Vector4 topRight, Vector4 bottomLeft, Vector4 bottomRight, float fx, float fy)
            => Vector4.Lerp(Vector4.Lerp(topLeft, topRight, fx), Vector4.Lerp(bottomLeft, bottomRight, fx), fy);

        /// <summary>The four texels around (u, v) (columns a, b; rows a, b) and the fractions between them.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        private void Locate(float u, float v, out int xa, out int xb, out int ya, out int yb, out float fx, out float fy)
        {
            var x = u * m_XU + v * m_XV + m_X0;
            var y = u * m_YU + v * m_YV + m_Y0;
            int w = m_Width, h = m_Height;
            if (m_Clamp)
            {
                var fx0 = MathF.Floor(x);
                var fy0 = MathF.Floor(y);
                fx = x - fx0;
                fy = y - fy0;
                xa = Clamp(fx0, w);
                xb = Clamp(fx0 + 1, w);
                ya = Clamp(fy0, h);
                yb = Clamp(fy0 + 1, h);
            }
            else
            {
                // Wrap in floating point (no integer division: this is the renderer's innermost loop).
                xa = Wrap(x, w, m_InvWidth, out fx);
                ya = Wrap(y, h, m_InvHeight, out fy);
                xb = xa + 1 == w ? 0 : xa + 1;
                yb = ya + 1 == h ? 0 : ya + 1;
            }
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        private static int Clamp(float i, int n) => i >= 0 ? (i < n ? (int)i : n - 1) : 0;

        /// <summary>The texel at or left of <paramref name="x"/> once wrapped into [0, n), and the fraction beyond it.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        private static int Wrap(float x, int n, float inverse, out float fraction)
        {
            var turns = x * inverse;
            var wrapped = (turns - MathF.Floor(turns)) * n;
            var i = (int)wrapped;
            // Rounding can give n; a NaN or infinite coordinate gives anything (its colour is discarded as not finite).
            if ((uint)i >= (uint)n) i = i < 0 ? 0 : n - 1;
            fraction = wrapped - i;
            return i;
        }
    }
}

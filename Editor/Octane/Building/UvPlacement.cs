using System;
using MaterialConverter.Model.Surface;

namespace MaterialConverter.Octane.Building
{
    /// <summary>
    /// A <see cref="UvTransform"/> as the scale, rotation and translation of Octane's UV transform pin (a Transform value node).
    /// </summary>
    /// <remarks>
    /// Octane's transform places the texture: its scale is the texture's size in UV space, its translation where the texture's
    /// origin goes, so a surface point p samples the image at M⁻¹ p with M = T R S (Documentation~/octane.md, "UV transform":
    /// Octane's manual calls transforms "texture map placement"; the 2024.1 sample metallic paint makes small flakes with
    /// scale 0.01; the UV tiling and offset node (465, 2024.1) exists to turn a tiling into such a placement). A source
    /// transform is a lookup, uv' = O + R(θ) S uv, so the placement is its inverse: M = S⁻¹ R(−θ) T(−O). That is a
    /// translate-rotate-scale placement exactly when the columns of S⁻¹ R(−θ) are orthogonal: equal scales, or a rotation by
    /// a multiple of 90° (or a mirrored tiling whose scales differ only in sign). Otherwise (a rotated, unevenly scaled tiling)
    /// the rotation and scale are kept in the other order, which shears slightly, and <see cref="IsExact"/> is false.
    /// </remarks>
    public readonly struct UvPlacement
    {
        /// <summary>A scale of 0 samples one texel everywhere; its placement is this large instead of infinite.</summary>
        private const double k_SmallestScale = 1e-6;
        private const double k_Tolerance = 1e-9;

        private UvPlacement(double scaleU, double scaleV, double rotationDegrees, double translateU, double translateV, bool isExact)
        {
            ScaleU = scaleU;
            ScaleV = scaleV;
            RotationDegrees = rotationDegrees;
            TranslateU = translateU;
            TranslateV = translateV;
            IsExact = isExact;
        }

        public double ScaleU { get; }
        public double ScaleV { get; }
        /// <summary>Counter-clockwise about the UV origin (the Z axis of Octane's transform).</summary>
        public double RotationDegrees { get; }
        public double TranslateU { get; }
        public double TranslateV { get; }
        /// <summary>False when the source's rotate-after-scale cannot be placed exactly (see the remarks).</summary>
        public bool IsExact { get; }

        public static UvPlacement From(UvTransform lookup)
        {
            var iu = 1 / NonZero(lookup.ScaleU);
            var iv = 1 / NonZero(lookup.ScaleV);
            var theta = lookup.RotationDegrees * Math.PI / 180;
            double cos = Math.Cos(theta), sin = Math.Sin(theta);
            // A = S⁻¹ R(−θ), by columns: (cos/su, −sin/sv) and (sin/su, cos/sv).
            double ax = cos * iu, ay = -sin * iv, bx = sin * iu, by = cos * iv;
            // Translation: M(0) = L⁻¹(0) = −A O.
            var tu = -(ax * lookup.OffsetU + bx * lookup.OffsetV);
            var tv = -(ay * lookup.OffsetU + by * lookup.OffsetV);
            var size = Math.Abs(iu) + Math.Abs(iv);
            // R(θ) A is diagonal (equal scales, or a multiple of 90°): the source's own angle, its scales projected on the axes.
            if (Math.Abs(sin * cos * (iu - iv)) <= k_Tolerance * size)
                return new UvPlacement(cos * cos * iu + sin * sin * iv, sin * sin * iu + cos * cos * iv, -lookup.RotationDegrees, tu, tv, true);
            // Orthogonal columns of equal length (a mirrored, rotated tiling): a reflection, R(φ) diag(d, −d) for its own φ.
            if (Math.Abs(ax * bx + ay * by) <= k_Tolerance * size * size)
            {
                var phi = Math.Atan2(ay, ax);
                return new UvPlacement(Math.Sqrt(ax * ax + ay * ay), -Math.Sin(phi) * bx + Math.Cos(phi) * by, phi * 180 / Math.PI, tu, tv, true);
            }
            return new UvPlacement(iu, iv, -lookup.RotationDegrees, tu, tv, false);
        }

        /// <summary>
        /// The lookup a placement T(t) R(φ) S(s) samples with, its inverse: uv' = S⁻¹ R(−φ) (uv − t), the preview's way back
        /// from a graph. That is a scale-after-rotation, which a rotate-after-scale <see cref="UvTransform"/> matches exactly
        /// (<paramref name="isExact"/>) when the scales are equal or φ is a multiple of 90°; otherwise the scales stay on
        /// their own axes, without the shear.
        /// </summary>
        public static UvTransform LookupOf(float scaleU, float scaleV, float rotationDegrees, float translateU, float translateV, out bool isExact)
        {
            var iu = 1 / NonZero(scaleU);
            var iv = 1 / NonZero(scaleV);
            var phi = rotationDegrees * Math.PI / 180;
            double cos = Math.Cos(phi), sin = Math.Sin(phi);
            // S⁻¹ R(−φ) by rows: (cos/su, sin/su) and (−sin/sv, cos/sv); the offset is the lookup of the origin, −S⁻¹ R(−φ) t.
            var offsetU = -(cos * iu * translateU + sin * iu * translateV);
            var offsetV = -(-sin * iv * translateU + cos * iv * translateV);
            isExact = Math.Abs(sin * cos * (iu - iv)) <= k_Tolerance * (Math.Abs(iu) + Math.Abs(iv));
            var lookupU = isExact ? cos * cos * iu + sin * sin * iv : iu;
            var lookupV = isExact ? sin * sin * iu + cos * cos * iv : iv;
            return new UvTransform((float)lookupU, (float)lookupV, (float)offsetU, (float)offsetV, -rotationDegrees);
        }

        private static double NonZero(float scale)
            => Math.Abs(scale) >= k_SmallestScale ? scale : scale < 0 ? -k_SmallestScale : k_SmallestScale;
    }
}

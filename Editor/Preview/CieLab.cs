using System;
using MaterialConverter.Model;

namespace MaterialConverter.Preview
{
    /// <summary>A CIE 1976 L*a*b* colour (D65 white), the space CIEDE2000 measures differences in.</summary>
    internal struct CieLab
    {
        public CieLab(double l, double a, double b)
        {
            L = l;
            A = a;
            B = b;
        }

        public double L { get; }
        public double A { get; }
        public double B { get; }

        /// <summary>Linear sRGB (clamped to 0..1, as displayed) -> XYZ (IEC 61966-2-1 matrix) -> L*a*b* (CIE 15:2004).</summary>
        public static CieLab FromLinearRgb(double r, double g, double b)
        {
            r = ValueMath.Clamp01(r);
            g = ValueMath.Clamp01(g);
            b = ValueMath.Clamp01(b);
            var x = (0.4124564 * r + 0.3575761 * g + 0.1804375 * b) / 0.95047;
            var y = 0.2126729 * r + 0.7151522 * g + 0.0721750 * b;
            var z = (0.0193339 * r + 0.1191920 * g + 0.9503041 * b) / 1.08883;
            double fx = F(x), fy = F(y), fz = F(z);
            return new CieLab(116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz));
        }

        public override string ToString() => "L*a*b* " + L.ToString("0.###", System.Globalization.CultureInfo.InvariantCulture) + " "
            + A.ToString("0.###", System.Globalization.CultureInfo.InvariantCulture) + " " + B.ToString("0.###", System.Globalization.CultureInfo.InvariantCulture);

        private static double F(double t) => t > 216.0 / 24389.0 ? Math.Cbrt(t) : (24389.0 / 27.0 * t + 16) / 116;
    }
}

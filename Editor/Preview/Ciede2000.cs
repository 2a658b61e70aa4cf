using System;

namespace MaterialConverter.Preview
{
    /// <summary>
    /// The CIEDE2000 colour difference (CIE 142-2001), implemented as in Sharma, Wu and Dalal 2005, "The CIEDE2000
    /// Color-Difference Formula: Implementation Notes", with kL = kC = kH = 1. About 1 is a just-noticeable difference.
    /// </summary>
    internal static class Ciede2000
    {
        public static double Difference(CieLab lab1, CieLab lab2)
        {
            double l1 = lab1.L, a1 = lab1.A, b1 = lab1.B, l2 = lab2.L, a2 = lab2.A, b2 = lab2.B;
            var c1 = Math.Sqrt(a1 * a1 + b1 * b1);
            var c2 = Math.Sqrt(a2 * a2 + b2 * b2);
            var cMean = (c1 + c2) / 2;
            var c7 = Pow7(cMean);
            var g = 0.5 * (1 - Math.Sqrt(c7 / (c7 + 6103515625.0))); // 25^7
            var ap1 = (1 + g) * a1;
            var ap2 = (1 + g) * a2;
            var cp1 = Math.Sqrt(ap1 * ap1 + b1 * b1);
            var cp2 = Math.Sqrt(ap2 * ap2 + b2 * b2);
            var hp1 = Hue(b1, ap1);
            var hp2 = Hue(b2, ap2);

            var dl = l2 - l1;
            var dc = cp2 - cp1;
            double dhp;
            if (cp1 * cp2 == 0) dhp = 0;
            else if (Math.Abs(hp2 - hp1) <= 180) dhp = hp2 - hp1;
            else if (hp2 - hp1 > 180) dhp = hp2 - hp1 - 360;
            else dhp = hp2 - hp1 + 360;
            var dh = 2 * Math.Sqrt(cp1 * cp2) * Math.Sin(Radians(dhp / 2));

            var lMean = (l1 + l2) / 2;
            var cpMean = (cp1 + cp2) / 2;
            double hMean;
            if (cp1 * cp2 == 0) hMean = hp1 + hp2;
            else if (Math.Abs(hp1 - hp2) <= 180) hMean = (hp1 + hp2) / 2;
            else if (hp1 + hp2 < 360) hMean = (hp1 + hp2 + 360) / 2;
            else hMean = (hp1 + hp2 - 360) / 2;

            // cos(k h + phase) from one sine and cosine of h by the multiple-angle identities (exact, and 3 fewer trig calls per pixel).
            var h = Radians(hMean);
            double cos1 = Math.Cos(h), sin1 = Math.Sin(h);
            double cos2 = 2 * cos1 * cos1 - 1, sin2 = 2 * sin1 * cos1;
            double cos3 = cos2 * cos1 - sin2 * sin1, sin3 = sin2 * cos1 + cos2 * sin1;
            double cos4 = 2 * cos2 * cos2 - 1, sin4 = 2 * sin2 * cos2;
            var t = 1 - 0.17 * (cos1 * s_Cos30 + sin1 * s_Sin30) + 0.24 * cos2
                + 0.32 * (cos3 * s_Cos6 - sin3 * s_Sin6) - 0.20 * (cos4 * s_Cos63 + sin4 * s_Sin63);
            var hueOffset = (hMean - 275) / 25;
            var dTheta = 30 * Math.Exp(-hueOffset * hueOffset);
            var cp7 = Pow7(cpMean);
            var rc = 2 * Math.Sqrt(cp7 / (cp7 + 6103515625.0));
            var l50 = (lMean - 50) * (lMean - 50);
            var sl = 1 + 0.015 * l50 / Math.Sqrt(20 + l50);
            var sc = 1 + 0.045 * cpMean;
            var sh = 1 + 0.015 * cpMean * t;
            var rt = -Math.Sin(Radians(2 * dTheta)) * rc;

            var tl = dl / sl;
            var tc = dc / sc;
            var th = dh / sh;
            return Math.Sqrt(tl * tl + tc * tc + th * th + rt * tc * th);
        }

        private static double Hue(double b, double ap)
        {
            if (b == 0 && ap == 0) return 0;
            var h = Math.Atan2(b, ap) * 180 / Math.PI;
            return h < 0 ? h + 360 : h;
        }

        private static double Radians(double degrees) => degrees * Math.PI / 180;

        private static double Pow7(double x)
        {
            var x2 = x * x;
            return x2 * x2 * x2 * x;
        }

        private static readonly double s_Cos30 = Math.Cos(Radians(30)), s_Sin30 = Math.Sin(Radians(30));
        private static readonly double s_Cos6 = Math.Cos(Radians(6)), s_Sin6 = Math.Sin(Radians(6));
        private static readonly double s_Cos63 = Math.Cos(Radians(63)), s_Sin63 = Math.Sin(Radians(63));
    }
}

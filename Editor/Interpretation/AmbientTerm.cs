using System;

namespace MaterialConverter.Interpretation
{
    /// <summary>
    /// Whether a Phong ambient colour (MTL <c>Ka</c>, FBX <c>AmbientColor</c>) is what exporters write when nobody chose one,
    /// or a colour its author chose. The first is information: ambient light is the rasterizer's stand-in for the indirect
    /// light a path tracer computes itself. The second is lost: under the source's ambient light the surface showed it.
    /// Exporters write grey (0.2, the MTL format's default; 1 from Blender; 0.588 = 150/255 from 3ds Max; 0.5 in Maya's and
    /// ZBrush's FBX files), or the diffuse colour again (3ds Max's ambient lock). Black adds nothing and is not reported.
    /// </summary>
    public static class AmbientTerm
    {
        private const float k_Tolerance = 1e-3f;

        public static bool IsDefault(float[] ambient, float[]? diffuse)
            => IsGrey(ambient) || (diffuse != null && Same(ambient, diffuse));

        private static bool IsGrey(float[] c) => Math.Abs(c[0] - c[1]) <= k_Tolerance && Math.Abs(c[1] - c[2]) <= k_Tolerance;

        private static bool Same(float[] a, float[] b)
            => Math.Abs(a[0] - b[0]) <= k_Tolerance && Math.Abs(a[1] - b[1]) <= k_Tolerance && Math.Abs(a[2] - b[2]) <= k_Tolerance;
    }
}

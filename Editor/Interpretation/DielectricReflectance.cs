using System;
using MaterialConverter.Model;
using MaterialConverter.Model.Surface;

namespace MaterialConverter.Interpretation
{
    /// <summary>
    /// A dielectric's normal-incidence reflectance F0 as Octane's specular weight and IOR. Universal's <c>specular</c> scales
    /// the Fresnel reflectance of the IOR ("its brightness is adjusted so it matches the Fresnel equations",
    /// universal_material.py): weight 1 is the IOR's own F0, 4 % at 1.5. An F0 above the IOR's cannot come from a weight in
    /// Octane's 0..1, so the IOR rises to the one whose F0 it is instead, up to Octane's highest (8, F0 0.6).
    /// </summary>
    internal static class DielectricReflectance
    {
        /// <summary>The IOR pins' hard maximum (index4, coatingIndex, Standard surface ior).</summary>
        public const float MaxOctaneIor = 8f;
        private const float k_DefaultIor = 1.5f;

        /// <summary>
        /// Sets <see cref="SurfaceDescription.SpecularWeight"/> (and, above the default IOR's F0, <see cref="SurfaceDescription.SpecularIor"/>)
        /// for reflectance <paramref name="f0"/>; returns false when even the highest IOR reflects less.
        /// </summary>
        public static bool Apply(SurfaceDescription s, float f0, ValueOrigin origin)
        {
            var physical = Fresnel.F0FromIor(k_DefaultIor);
            if (!(f0 > physical))
            {
                s.SpecularWeight = SurfaceInput.Scalar(Math.Max(f0, 0) / physical, origin);
                return true;
            }
            s.SpecularWeight = SurfaceInput.Scalar(1, origin);
            var ior = Math.Min(Fresnel.IorFromF0(f0), MaxOctaneIor);
            s.SpecularIor = SurfaceInput.Scalar(ior, new ValueOrigin("IOR whose F0 is " + f0.ToString("0.###", System.Globalization.CultureInfo.InvariantCulture) + " (" + origin.Source + ")", origin.Location));
            return ior < MaxOctaneIor || Fresnel.F0FromIor(MaxOctaneIor) >= f0;
        }
    }
}

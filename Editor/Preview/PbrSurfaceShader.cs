using System;
using System.Numerics;
using MaterialConverter.Model;
using MaterialConverter.Model.Surface;

namespace MaterialConverter.Preview
{
    /// <summary>
    /// A <see cref="SurfaceDescription"/> shaded as a layered PBR surface: an optional coat over a metal / dielectric
    /// mix (GGX specular with Schlick Fresnel, Lambert or Oren-Nayar diffuse, specular transmission), sheen on top,
    /// emission added, opacity blended over the backdrop. Direct light from the studio lights plus the environment by
    /// the split-sum approximation. What it cannot draw (anisotropy, thin film, displacement, subsurface) is noted.
    /// </summary>
    internal sealed class PbrSurfaceShader : ISwatchShader
    {
        private readonly PbrShadingModel m_Model;
        private readonly ChannelSampler m_Base, m_BaseWeight, m_Metal, m_SpecWeight, m_SpecColor, m_Rough, m_Ior;
        private readonly ChannelSampler m_TransWeight, m_TransColor;
        private readonly ChannelSampler m_CoatWeight, m_CoatColor, m_CoatRough, m_CoatIor;
        private readonly ChannelSampler m_SheenWeight, m_SheenColor, m_SheenRough;
        private readonly ChannelSampler m_Emission, m_EmissionStrength, m_Opacity, m_DiffuseRough;
        private readonly bool m_OrenNayar;
        private readonly bool m_HasTransmission, m_ThinWalled, m_HasCoat, m_HasSheen, m_HasEmission, m_HasOpacity;
        private readonly float? m_Cutoff;
        private readonly NormalPerturbation m_Normals;

        /// <param name="diffuseRoughness">The Oren-Nayar roughness when the model draws the diffuse so; absent or 0 is Lambert.</param>
        public PbrSurfaceShader(SurfaceDescription s, PbrShadingModel model, PreviewContext context, SurfaceInput? diffuseRoughness = null)
        {
            m_Model = model;
            m_Base = ChannelSampler.For(s.BaseColor, model.DefaultBase, context);
            m_BaseWeight = ChannelSampler.For(s.BaseWeight, 1f, context);
            m_Metal = ChannelSampler.For(s.Metalness, 0f, context);
            m_SpecWeight = ChannelSampler.For(s.SpecularWeight, 1f, context);
            m_SpecColor = model.KeepsSpecularColor ? ChannelSampler.For(s.SpecularColor, 1f, context) : ChannelSampler.Constant(Vector3.One);
            m_Rough = ChannelSampler.For(s.SpecularRoughness, model.DefaultRoughness, context);
            m_Ior = ChannelSampler.For(s.SpecularIor, 1.5f, context);
            m_HasTransmission = s.TransmissionWeight != null;
            m_TransWeight = ChannelSampler.For(s.TransmissionWeight, 0f, context);
            m_TransColor = ChannelSampler.For(s.TransmissionColor, 1f, context);
            m_ThinWalled = s.ThinWalled;
            m_HasCoat = s.CoatWeight != null;
            m_CoatWeight = ChannelSampler.For(s.CoatWeight, 0f, context);
            m_CoatColor = ChannelSampler.For(s.CoatColor, 1f, context);
            // Fallbacks for a model that leaves an input out are glTF's extension defaults (smooth coat and sheen, IOR 1.5);
            // each reader gives its own application's values, the converted side the catalogue's.
            m_CoatRough = ChannelSampler.For(s.CoatRoughness, 0f, context);
            m_CoatIor = ChannelSampler.For(s.CoatIor, 1.5f, context);
            m_HasSheen = s.SheenWeight != null || s.SheenColor != null;
            m_SheenWeight = ChannelSampler.For(s.SheenWeight, 1f, context);
            m_SheenColor = ChannelSampler.For(s.SheenColor, 1f, context);
            m_SheenRough = ChannelSampler.For(s.SheenRoughness, 0f, context);
            m_HasEmission = s.EmissionColor != null;
            m_Emission = ChannelSampler.For(s.EmissionColor, 0f, context);
            m_EmissionStrength = ChannelSampler.For(s.EmissionStrength, 1f, context);
            m_HasOpacity = s.Opacity != null;
            m_Opacity = ChannelSampler.For(s.Opacity, 1f, context);
            m_Cutoff = model.HonoursOpacityCutoff ? s.OpacityCutoff : null;
            m_Normals = new NormalPerturbation(s.Normal, s.Bump, context);
            m_OrenNayar = model.Diffuse == DiffuseModel.OrenNayar && diffuseRoughness != null && (diffuseRoughness.Texture != null || diffuseRoughness.ScalarOr(0) > 0);
            m_DiffuseRough = ChannelSampler.For(diffuseRoughness, 0f, context);

            if (s.SpecularAnisotropy != null && s.SpecularAnisotropy.ScalarOr(0) != 0) context.Note("anisotropy drawn as isotropic");
            if (s.ThinFilmThickness != null) context.Note("thin film not drawn");
            if (s.Displacement != null) context.Note("displacement not drawn");
            if (s.CoatNormal != null) context.Note("coat normal map not drawn");
            if (s.SubsurfaceWeight != null && s.SubsurfaceWeight.ScalarOr(0) > 0) context.Note("subsurface drawn as diffuse");
            if (s.TransmissionWeight != null && !s.ThinWalled && (s.SpecularRoughness?.ScalarOr(0) ?? 0) > 0.2f) context.Note("transmission drawn sharp (no rough refraction)");
        }

        public string Model => m_Model.Name;

        public Vector3 Shade(in SurfacePoint p)
        {
            var n = m_Normals.Normal(in p);
            float u = p.U, v = p.V;
            var view = p.View;
            var nv = Math.Max(Vector3.Dot(n, view), 1e-4f);

            var metal = ValueMath.Clamp01(m_Metal.Scalar(u, v));
            var rough = ValueMath.Clamp01(m_Rough.Scalar(u, v));
            var alpha = Math.Max(rough * rough, 1e-4f);
            var specWeight = Math.Max(0, m_SpecWeight.Scalar(u, v));
            var specTint = m_SpecColor.Color(u, v);
            var ior = m_Ior.Scalar(u, v);
            var baseColor = Vector3.Max(m_Base.Color(u, v) * m_BaseWeight.Scalar(u, v), Vector3.Zero);
            var transWeight = m_HasTransmission ? ValueMath.Clamp01(m_TransWeight.Scalar(u, v)) : 0;

            // Dielectric reflectance: Fresnel from the IOR, scaled (and tinted) by the specular inputs; metals reflect their base colour.
            var f0Dielectric = Fresnel.F0FromIor(ior) * specWeight * specTint;
            var f90Dielectric = specWeight * specTint;
            var f0 = Vector3.Lerp(f0Dielectric, baseColor, metal);
            var f90 = Vector3.Lerp(f90Dielectric, Vector3.One, metal);
            var env = GgxReflectance.Lookup(rough, nv);
            var compensation = m_Model.EnergyPreserving ? Vector3.One + f0 * (1 / Math.Max(env.X + env.Y, 0.05f) - 1) : Vector3.One;
            var dielectricAlbedo = Average(f0Dielectric) * env.X + Average(f90Dielectric) * env.Y;
            var under = (1 - metal) * Math.Max(0, 1 - dielectricAlbedo);
            var diffuse = baseColor * (under * (m_Model.SeparateTransmission ? 1 : 1 - transWeight));
            var sigma = m_OrenNayar ? ValueMath.Clamp01(m_DiffuseRough.Scalar(u, v)) : 0;

            var coat = Vector3.Zero;
            var coatF0 = 0f;
            float coatAlpha = 0, coatRough = 0;
            if (m_HasCoat)
            {
                coat = Vector3.Max(m_CoatColor.Color(u, v) * ValueMath.Clamp01(m_CoatWeight.Scalar(u, v)), Vector3.Zero);
                coatF0 = Fresnel.F0FromIor(m_CoatIor.Scalar(u, v));
                coatRough = ValueMath.Clamp01(m_CoatRough.Scalar(u, v));
                coatAlpha = Math.Max(coatRough * coatRough, 1e-4f);
            }
            var sheen = m_HasSheen ? m_SheenColor.Color(u, v) * ValueMath.Clamp01(m_SheenWeight.Scalar(u, v)) : Vector3.Zero;
            var sheenRough = m_HasSheen ? ValueMath.Clamp01(m_SheenRough.Scalar(u, v)) : 0;

            var layer = Vector3.Zero;
            var top = Vector3.Zero;
            var lobe = new GgxLobe(Math.Max(alpha, SwatchScene.LightAlpha), nv);
            var coatLobe = m_HasCoat ? new GgxLobe(Math.Max(coatAlpha, SwatchScene.LightAlpha), nv) : default;
            var specular = f90 - f0;
            for (var i = 0; i < SwatchScene.LightDirections.Length; i++)
            {
                var l = SwatchScene.LightDirections[i];
                var nl = Vector3.Dot(n, l);
                if (nl <= 0) continue;
                var e = SwatchScene.LightIrradiance[i] * nl;
                var h = Vector3.Normalize(l + view);
                var nh = Math.Max(Vector3.Dot(n, h), 0);
                var schlick = Brdf.SchlickWeight(Math.Max(Vector3.Dot(view, h), 0));
                var fresnel = f0 + specular * schlick;
                var diffuseTerm = m_OrenNayar ? Brdf.OrenNayar(n, l, view, nl, nv, sigma) : 1f;
                layer += e * (diffuse * diffuseTerm + fresnel * compensation * lobe.Evaluate(nh, nl));
                if (m_HasCoat)
                {
                    var coatFresnel = coatF0 + (1 - coatF0) * schlick;
                    top += e * coat * (coatFresnel * coatLobe.Evaluate(nh, nl));
                }
                if (m_HasSheen) top += e * sheen * (MathF.PI * Brdf.Sheen(nh, nl, nv, sheenRough));
            }

            var reflected = Vector3.Reflect(-view, n);
            layer += diffuse * SwatchScene.Irradiance(n);
            layer += SwatchScene.Reflection(reflected, rough) * (f0 * env.X + f90 * env.Y) * compensation;
            if (m_HasTransmission && transWeight > 0)
            {
                var behind = m_ThinWalled ? p.Behind : SwatchScene.ThroughSolid(p.Position, p.GeometricNormal, p.Ray, ior);
                layer += behind * m_TransColor.Color(u, v) * (transWeight * under);
            }
            if (m_HasCoat)
            {
                var coatEnv = GgxReflectance.Lookup(coatRough, nv);
                var coatAlbedo = coatF0 * coatEnv.X + coatEnv.Y;
                layer *= Vector3.One - coat * coatAlbedo;
                top += SwatchScene.Reflection(reflected, coatRough) * coat * coatAlbedo;
            }
            if (m_HasSheen)
            {
                // The sheen lobe's environment response: strongest at grazing angles.
                var grazing = (1 - nv) * (1 - nv);
                top += sheen * SwatchScene.Irradiance(n) * (0.25f * grazing * (1 - 0.5f * sheenRough));
            }
            var color = layer + top;
            if (m_HasEmission) color += Vector3.Max(m_Emission.Color(u, v), Vector3.Zero) * Math.Max(0, m_EmissionStrength.Scalar(u, v));

            if (m_HasOpacity)
            {
                var opacity = ValueMath.Clamp01(m_Opacity.Scalar(u, v));
                if (m_Cutoff.HasValue) opacity = opacity >= m_Cutoff.Value ? 1 : 0;
                if (opacity < 1) color = Vector3.Lerp(p.Behind, color, opacity);
            }
            return color;
        }

        private static float Average(Vector3 c) => (c.X + c.Y + c.Z) * (1f / 3f);
    }
}

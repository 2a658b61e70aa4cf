using System;
using MaterialConverter.Model;
using MaterialConverter.Model.Source;
using MaterialConverter.Model.Surface;
using static MaterialConverter.Preview.GltfSourceValues;

namespace MaterialConverter.Preview
{
    /// <summary>
    /// glTF materials (.gltf and .glb) as the glTF 2.0 specification's BRDF shades them (Appendix B), read straight from the
    /// properties the glTF reader keeps, never through the converter's interpreter, so a wrong interpretation shows up as a
    /// difference. Core: baseColorFactor x baseColorTexture (sRGB); metallicFactor x B and roughnessFactor x G of
    /// metallicRoughnessTexture (linear), both defaulting to 1; normalTexture x scale (+Y up); emissiveFactor x emissiveTexture
    /// x KHR_materials_emissive_strength; alphaMode OPAQUE ignores alpha, MASK cuts at alphaCutoff (default 0.5), BLEND fades by
    /// baseColorFactor.a x baseColorTexture.a (§3.9). Extensions: ior, specular, transmission with volume, clearcoat, sheen,
    /// texture transform, unlit and the archived specular-glossiness model. Not drawn: occlusionTexture (it darkens ambient
    /// light only, and the studio has no ambient term to darken), doubleSided (the swatch shows front faces only),
    /// KHR_materials_diffuse_transmission and KHR_materials_dispersion (the swatch shader has neither lobe); anisotropy and
    /// iridescence are described so the swatch notes that it draws them isotropic and without the film.
    /// </summary>
    internal sealed class GltfSourceAppearance : ISourceAppearanceReader
    {
        /// <summary>
        /// KHR_materials_pbrSpecularGlossiness (archived README): diffuse, specular F0 colour, roughness = 1 - glossiness. It keeps
        /// the specular colour, which carries F0; glossiness defaults to 1, so roughness to 0.
        /// </summary>
        public static readonly PbrShadingModel SpecularGlossiness = new PbrShadingModel(
            "glTF specular-glossiness BRDF (KHR_materials_pbrSpecularGlossiness: GGX, Lambert)", DiffuseModel.Lambert, false, true, 1f, 0f, true);

        /// <summary>KHR_materials_unlit: the base colour is the final colour, lit by nothing; drawn as emission over a black, non-reflective surface.</summary>
        public static readonly PbrShadingModel Unlit = new PbrShadingModel(
            "glTF unlit (KHR_materials_unlit: base colour shown as is, no lighting)", DiffuseModel.Lambert, false, true, 1f, 1f, true);

        /// <summary>Appendix B: the dielectric has IOR 1.5 (F0 0.04) unless KHR_materials_ior gives another.</summary>
        private const float k_DefaultIor = 1.5f;
        /// <summary>KHR_materials_clearcoat: "The clearcoat layer's index of refraction is fixed to 1.5".</summary>
        private const float k_CoatIor = 1.5f;
        /// <summary>The largest F0 expressed through an IOR: F0 = 1 needs an infinite one (IOR about 40000 here).</summary>
        private const float k_MaxF0 = 0.9999f;

        private const string k_BaseColorTexture = "pbrMetallicRoughness.baseColorTexture";
        private const string k_SpecGloss = "KHR_materials_pbrSpecularGlossiness.";

        public SourceAppearance? Read(SourceMaterial source)
        {
            if (!string.Equals(source.Format, "gltf", StringComparison.OrdinalIgnoreCase)) return null;
            // Each extension's Exclusions: unlit and specular-glossiness replace the metal-rough model and its extensions.
            if (source.Find("KHR_materials_unlit") != null) return SourceAppearance.FromPbr(UnlitSurface(source), Unlit);
            if (source.Find("KHR_materials_pbrSpecularGlossiness") != null) return SourceAppearance.FromPbr(SpecularGlossinessSurface(source), SpecularGlossiness);
            return SourceAppearance.FromPbr(MetallicRoughness(source), PbrShadingModel.Gltf);
        }

        private static SurfaceDescription NewSurface(SourceMaterial m) => new SurfaceDescription(m.Name) { Flavour = m.Flavour, Interpretation = "glTF 2.0 specification" };

        private static SurfaceDescription MetallicRoughness(SourceMaterial m)
        {
            var s = NewSurface(m);
            var baseFactor = Vector(m, "pbrMetallicRoughness.baseColorFactor", new[] { 1f, 1f, 1f, 1f }, 0, 1);
            var baseMap = Texture(m, k_BaseColorTexture, ColorSpace.Srgb);
            s.BaseColor = Color(baseFactor, baseMap);
            // §3.9.2: one linear image, metalness in B, roughness in G; both factors default to 1, so the default material is a rough metal.
            const string packed = "pbrMetallicRoughness.metallicRoughnessTexture";
            s.Metalness = Scalar(Number(m, "pbrMetallicRoughness.metallicFactor", 1, 0, 1), Texture(m, packed, ColorSpace.Linear, TextureChannel.Blue));
            s.SpecularRoughness = Scalar(Number(m, "pbrMetallicRoughness.roughnessFactor", 1, 0, 1), Texture(m, packed, ColorSpace.Linear, TextureChannel.Green));
            Normal(m, s);
            Emission(m, s);
            var solid = Transmission(m, s, baseFactor, baseMap);
            Specular(m, s, solid);
            Clearcoat(m, s);
            Sheen(m, s);
            Undrawn(m, s);
            Alpha(m, s, baseFactor[3], k_BaseColorTexture);
            return s;
        }

        /// <summary>KHR_materials_unlit: base colour x texture as it is, nothing reflected or lit; alpha modes still apply.</summary>
        private static SurfaceDescription UnlitSurface(SourceMaterial m)
        {
            var s = NewSurface(m);
            var baseFactor = Vector(m, "pbrMetallicRoughness.baseColorFactor", new[] { 1f, 1f, 1f, 1f }, 0, 1);
            s.BaseColor = SurfaceInput.Color(0, 0, 0, ValueOrigin.Default);
            s.Metalness = SurfaceInput.Scalar(0, ValueOrigin.Default);
            s.SpecularWeight = SurfaceInput.Scalar(0, ValueOrigin.Default);
            s.EmissionColor = Color(baseFactor, Texture(m, k_BaseColorTexture, ColorSpace.Srgb));
            s.EmissionStrength = SurfaceInput.Scalar(1, ValueOrigin.Default);
            Alpha(m, s, baseFactor[3], k_BaseColorTexture);
            return s;
        }

        /// <summary>
        /// KHR_materials_pbrSpecularGlossiness: diffuseFactor x diffuseTexture (sRGB, alpha in A); F0 = specularFactor x
        /// specularGlossinessTexture.rgb (sRGB), F90 = 1; roughness = 1 - glossinessFactor x specularGlossinessTexture.a.
        /// The swatch shader makes a dielectric's F0 from IOR x specular colour, so the factor's peak becomes the IOR and the
        /// colour (normalised to that peak) the tint: F0 is exact; F90 follows the tint where the map is darker than white.
        /// With a map the roughness is 1 - alpha: 1 - factor x alpha is no product the shader can take, so a glossinessFactor
        /// below 1 is left out there.
        /// </summary>
        private static SurfaceDescription SpecularGlossinessSurface(SourceMaterial m)
        {
            var s = NewSurface(m);
            var diffuse = Vector(m, k_SpecGloss + "diffuseFactor", new[] { 1f, 1f, 1f, 1f }, 0, 1);
            s.BaseColor = Color(diffuse, Texture(m, k_SpecGloss + "diffuseTexture", ColorSpace.Srgb));
            s.Metalness = SurfaceInput.Scalar(0, ValueOrigin.Default);
            var specular = Vector(m, k_SpecGloss + "specularFactor", new[] { 1f, 1f, 1f }, 0, 1);
            var peak = Peak(specular);
            s.SpecularIor = SurfaceInput.Scalar(Fresnel.IorFromF0(Math.Min(peak, k_MaxF0)), ValueOrigin.Default);
            var tint = peak > 0 ? new[] { specular[0] / peak, specular[1] / peak, specular[2] / peak } : new[] { 1f, 1f, 1f };
            s.SpecularColor = Color(tint, Texture(m, k_SpecGloss + "specularGlossinessTexture", ColorSpace.Srgb));
            var glossMap = Texture(m, k_SpecGloss + "specularGlossinessTexture", ColorSpace.Linear, TextureChannel.Alpha);
            if (glossMap != null)
            {
                glossMap.Invert = true;
                s.SpecularRoughness = SurfaceInput.FromTexture(glossMap, ValueOrigin.Default);
            }
            else
            {
                s.SpecularRoughness = SurfaceInput.Scalar(1 - Number(m, k_SpecGloss + "glossinessFactor", 1, 0, 1), ValueOrigin.Default);
            }
            Normal(m, s);
            Emission(m, s);
            Alpha(m, s, diffuse[3], k_SpecGloss + "diffuseTexture");
            return s;
        }

        /// <summary>§3.9.3: tangent space, +Y up (OpenGL); scale multiplies X and Y.</summary>
        private static void Normal(SourceMaterial m, SurfaceDescription s)
        {
            var map = Texture(m, "normalTexture", ColorSpace.Linear);
            if (map == null) return;
            s.Normal = new NormalMapInput(map, Strength(m, "normalTexture"), NormalConvention.OpenGl, ValueOrigin.Default);
        }

        /// <summary>§3.9.3 emissiveFactor (default black) x emissiveTexture (sRGB), x KHR_materials_emissive_strength (default 1).</summary>
        private static void Emission(SourceMaterial m, SurfaceDescription s)
        {
            var factor = Vector(m, "emissiveFactor", new[] { 0f, 0f, 0f }, 0, 1);
            var strength = Number(m, "KHR_materials_emissive_strength.emissiveStrength", 1, 0, float.MaxValue);
            if (IsBlack(factor) || strength == 0) return;
            s.EmissionColor = Color(factor, Texture(m, "emissiveTexture", ColorSpace.Srgb));
            s.EmissionStrength = SurfaceInput.Scalar(strength, ValueOrigin.Default);
        }

        /// <summary>
        /// KHR_materials_transmission: transmissionFactor x transmissionTexture.r of the dielectric's light passes, tinted by the
        /// base colour. KHR_materials_volume: thicknessFactor 0 (the default) is thin-walled, more refracts as a solid, and the
        /// light is attenuated to attenuationColor^(thickness / attenuationDistance), the path length a rasterizer assumes
        /// (thicknessTexture.g, a per-texel thickness, is left out). Returns whether the surface is a refracting solid.
        /// </summary>
        private static bool Transmission(SourceMaterial m, SurfaceDescription s, float[] baseFactor, TextureReference? baseMap)
        {
            const string ext = "KHR_materials_transmission.";
            const string volume = "KHR_materials_volume.";
            var factor = Number(m, ext + "transmissionFactor", 0, 0, 1);
            if (factor == 0) return false;
            s.TransmissionWeight = Scalar(factor, Texture(m, ext + "transmissionTexture", ColorSpace.Linear, TextureChannel.Red));
            var thickness = Number(m, volume + "thicknessFactor", 0, 0, float.MaxValue);
            s.ThinWalled = thickness == 0;
            var tint = new[] { baseFactor[0], baseFactor[1], baseFactor[2] };
            var distance = Number(m, volume + "attenuationDistance", float.PositiveInfinity, 0, float.PositiveInfinity);
            if (!s.ThinWalled && distance > 0 && !float.IsPositiveInfinity(distance))
            {
                var attenuation = Vector(m, volume + "attenuationColor", new[] { 1f, 1f, 1f }, 0, 1);
                for (var i = 0; i < 3; i++) tint[i] *= (float)Math.Pow(attenuation[i], thickness / distance);
            }
            s.TransmissionColor = Color(tint, baseMap);
            return !s.ThinWalled;
        }

        /// <summary>
        /// KHR_materials_ior and KHR_materials_specular: dielectric F0 = min(((ior - 1) / (ior + 1))^2 x specularColorFactor x
        /// specularColorTexture.rgb, 1), F90 = 1, both weighted by specularFactor x specularTexture.a. The shader weights F0 and
        /// F90 by the specular colour alike, so the colour's peak is folded into the IOR and only its hue stays a tint: F0 is
        /// exact, and F90 too for a grey colour factor; ior 0 (F0 = 1) and ior below 1 come out as the formula says. A refracting
        /// solid keeps its IOR for the refraction and takes the colour as the tint as it is.
        /// </summary>
        private static void Specular(SourceMaterial m, SurfaceDescription s, bool solid)
        {
            const string ext = "KHR_materials_specular.";
            var ior = Number(m, "KHR_materials_ior.ior", k_DefaultIor, 0, float.MaxValue);
            var color = Vector(m, ext + "specularColorFactor", new[] { 1f, 1f, 1f }, 0, float.MaxValue);
            var colorMap = Texture(m, ext + "specularColorTexture", ColorSpace.Srgb);
            float[] tint;
            if (solid && ior >= 1)
            {
                s.SpecularIor = SurfaceInput.Scalar(ior, ValueOrigin.Default);
                tint = color;
            }
            else
            {
                var peak = Peak(color);
                var r = (ior - 1) / (ior + 1);
                s.SpecularIor = SurfaceInput.Scalar(Fresnel.IorFromF0(Math.Min(r * r * peak, k_MaxF0)), ValueOrigin.Default);
                tint = peak > 0 ? new[] { color[0] / peak, color[1] / peak, color[2] / peak } : new[] { 1f, 1f, 1f };
            }
            if (colorMap != null || tint[0] != 1 || tint[1] != 1 || tint[2] != 1) s.SpecularColor = Color(tint, colorMap);
            var weightMap = Texture(m, ext + "specularTexture", ColorSpace.Linear, TextureChannel.Alpha);
            var weight = Number(m, ext + "specularFactor", 1, 0, 1);
            if (weightMap != null || weight != 1) s.SpecularWeight = Scalar(weight, weightMap);
        }

        /// <summary>KHR_materials_clearcoat: clearcoatFactor x texture.r, clearcoatRoughnessFactor x texture.g (both default 0), IOR 1.5, its own normal map.</summary>
        private static void Clearcoat(SourceMaterial m, SurfaceDescription s)
        {
            const string ext = "KHR_materials_clearcoat.";
            var factor = Number(m, ext + "clearcoatFactor", 0, 0, 1);
            if (factor == 0) return;
            s.CoatWeight = Scalar(factor, Texture(m, ext + "clearcoatTexture", ColorSpace.Linear, TextureChannel.Red));
            s.CoatRoughness = Scalar(Number(m, ext + "clearcoatRoughnessFactor", 0, 0, 1), Texture(m, ext + "clearcoatRoughnessTexture", ColorSpace.Linear, TextureChannel.Green));
            s.CoatIor = SurfaceInput.Scalar(k_CoatIor, ValueOrigin.Default);
            var normal = Texture(m, ext + "clearcoatNormalTexture", ColorSpace.Linear);
            if (normal != null) s.CoatNormal = new NormalMapInput(normal, Strength(m, ext + "clearcoatNormalTexture"), NormalConvention.OpenGl, ValueOrigin.Default);
        }

        /// <summary>KHR_materials_sheen: sheenColorFactor x texture.rgb (sRGB; default black, no sheen), sheenRoughnessFactor x texture.a (default 0).</summary>
        private static void Sheen(SourceMaterial m, SurfaceDescription s)
        {
            const string ext = "KHR_materials_sheen.";
            var color = Vector(m, ext + "sheenColorFactor", new[] { 0f, 0f, 0f }, 0, 1);
            if (IsBlack(color)) return;
            s.SheenWeight = SurfaceInput.Scalar(1, ValueOrigin.Default);
            s.SheenColor = Color(color, Texture(m, ext + "sheenColorTexture", ColorSpace.Srgb));
            s.SheenRoughness = Scalar(Number(m, ext + "sheenRoughnessFactor", 0, 0, 1), Texture(m, ext + "sheenRoughnessTexture", ColorSpace.Linear, TextureChannel.Alpha));
        }

        /// <summary>
        /// KHR_materials_anisotropy (strength, default 0) and KHR_materials_iridescence (factor default 0, film up to
        /// iridescenceThicknessMaximum nm, default 400, IOR 1.3): the shader draws neither, and says so when they are set.
        /// </summary>
        private static void Undrawn(SourceMaterial m, SurfaceDescription s)
        {
            var anisotropy = Number(m, "KHR_materials_anisotropy.anisotropyStrength", 0, 0, 1);
            if (anisotropy > 0) s.SpecularAnisotropy = SurfaceInput.Scalar(anisotropy, ValueOrigin.Default);
            const string film = "KHR_materials_iridescence.";
            if (Number(m, film + "iridescenceFactor", 0, 0, 1) == 0) return;
            s.ThinFilmThickness = SurfaceInput.Scalar(Number(m, film + "iridescenceThicknessMaximum", 400, 0, float.MaxValue), ValueOrigin.Default);
            s.ThinFilmIor = SurfaceInput.Scalar(Number(m, film + "iridescenceIor", 1.3f, 1, float.MaxValue), ValueOrigin.Default);
        }

        /// <summary>§3.9.4: OPAQUE (the default, and any unknown mode) ignores alpha; MASK cuts at alphaCutoff (default 0.5); BLEND fades.</summary>
        private static void Alpha(SourceMaterial m, SurfaceDescription s, float factor, string mapSlot)
        {
            var mode = m.Find("alphaMode")?.Value.Text;
            if (mode != "MASK" && mode != "BLEND") return;
            s.Opacity = Scalar(factor, Texture(m, mapSlot, ColorSpace.Linear, TextureChannel.Alpha));
            if (mode == "MASK") s.OpacityCutoff = Number(m, "alphaCutoff", 0.5f, 0, float.MaxValue);
        }
    }
}

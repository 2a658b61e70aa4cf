using System;
using MaterialConverter.Model;

namespace MaterialConverter.Preview
{
    /// <summary>
    /// Built-in Standard / Standard (Specular setup) and URP Lit / Complex Lit as their shaders read the properties: built-in
    /// UnityStandardInput.cginc (Albedo, Alpha, MetallicGloss, SpecularGloss, Emission) and URP LitInput.hlsl
    /// (SampleMetallicSpecGloss, InitializeStandardLitSurfaceData); defaults from Standard.shader, StandardSpecular.shader and
    /// URP Lit.shader / ComplexLit.shader property blocks.
    /// </summary>
    internal static class UnityStandardAppearance
    {
        /// <summary>Standard and URP's dielectric reflectance, unity_ColorSpaceDielectricSpec / kDielectricSpec: F0 0.04, i.e. IOR 1.5.</summary>
        private const float k_DielectricIor = 1.5f;
        /// <summary>An IOR whose Fresnel F0 is 1 to float precision, for specular maps that are F0 themselves.</summary>
        private const float k_MirrorIor = 1e4f;

        public static SurfaceDescription Describe(SourceMaterial m, bool urp, bool specularShader, bool complexLit)
        {
            var main = urp ? "_BaseMap" : "_MainTex";
            var colorName = urp ? "_BaseColor" : "_Color";
            // URP declares _EmissionColor [HDR] (stored linear); built-in Standard declares it a plain Color (stored gamma).
            var p = urp ? new UnitySourceProperties(m, main, "_EmissionColor") : new UnitySourceProperties(m, main);
            var s = new SurfaceDescription(m.Name) { Flavour = m.Flavour, Interpretation = "Unity " + (urp ? "URP Lit" : "Standard") };
            var albedoMap = p.Texture(main);
            var color = p.Color(colorName, new[] { 1f, 1f, 1f, 1f });
            var smoothnessInAlbedo = p.Feature("_SMOOTHNESS_TEXTURE_ALBEDO_CHANNEL_A", p.Float("_SmoothnessTextureChannel", 0) == 1);
            var specular = specularShader || (urp && p.Feature("_SPECULAR_SETUP", p.Float("_WorkflowMode", 1) == 0));

            s.BaseColor = Tinted(p, color, albedoMap, colorName);
            s.SpecularIor = SurfaceInput.Scalar(k_DielectricIor, p.Origin("dielectric F0 0.04"));
            if (specular) Specular(p, s, urp, color, albedoMap, smoothnessInAlbedo);
            else Metallic(p, s, urp, albedoMap, smoothnessInAlbedo);

            var normal = p.Texture("_BumpMap");
            if (normal != null && p.Feature("_NORMALMAP", true))
                s.Normal = new NormalMapInput(p.Map(normal, ColorSpace.Linear, TextureChannel.Default), p.Float("_BumpScale", 1), NormalConvention.OpenGl, p.Origin("_BumpMap x _BumpScale"));

            var emissionColor = p.Color("_EmissionColor", new[] { 0f, 0f, 0f, 1f });
            var emissionMap = p.Texture("_EmissionMap");
            if (p.Feature("_EMISSION", emissionColor[0] > 0 || emissionColor[1] > 0 || emissionColor[2] > 0))
                s.EmissionColor = Tinted(p, emissionColor, emissionMap, "_EmissionColor") ?? SurfaceInput.Color(emissionColor[0], emissionColor[1], emissionColor[2], p.Origin("_EmissionColor"));

            Alpha(p, s, urp, color[3], smoothnessInAlbedo ? null : albedoMap);
            if (complexLit) ClearCoat(p, s);
            if (urp) s.DoubleSided = p.Float("_Cull", 2) == 0;
            return s;
        }

        /// <summary>
        /// Metallic setup. Metallic: _MetallicGlossMap.r with the map's keyword, else _Metallic (Standard declares it [Gamma], so a
        /// Linear project shades with its linearised value). Smoothness: the map's (or the albedo's) alpha x _GlossMapScale
        /// (Standard) / _Smoothness (URP); without a map _Glossiness / _Smoothness, or albedo alpha x the scale.
        /// </summary>
        private static void Metallic(UnitySourceProperties p, SurfaceDescription s, bool urp, SourceTexture? albedoMap, bool smoothnessInAlbedo)
        {
            var map = p.Texture("_MetallicGlossMap");
            var mapOn = map != null && p.Feature(urp ? "_METALLICSPECGLOSSMAP" : "_METALLICGLOSSMAP", true);
            if (mapOn)
                s.Metalness = SurfaceInput.FromTexture(p.Map(map!, ColorSpace.Linear, TextureChannel.Red), p.Origin("_MetallicGlossMap.r"));
            else
            {
                var metallic = UnitySourceProperties.Clamp01(p.Float("_Metallic", 0));
                s.Metalness = SurfaceInput.Scalar(urp ? metallic : UnitySourceProperties.GammaToLinear(metallic), p.Origin(urp ? "_Metallic" : "_Metallic ([Gamma], linearised)"));
            }
            s.SpecularRoughness = Roughness(p, urp, mapOn ? map : null, albedoMap, smoothnessInAlbedo);
        }

        /// <summary>
        /// Specular setup: F0 is _SpecColor (or _SpecGlossMap.rgb) directly, F90 is 1, and the diffuse is albedo x (1 - max(F0))
        /// (UnityStandardUtils.cginc EnergyConservationBetweenDiffuseAndSpecular; URP's BRDFData does the same). The surface
        /// model's F0 is F0(IOR) x weight x colour, so a constant F0 of peak P becomes IOR (1 + sqrt P) / (1 - sqrt P), weight 1 and
        /// colour F0 / P: F0 exact, F90 equal to that colour (1 in its strongest channel, lower in the others for a tinted F0).
        /// The swatch's diffuse is already reduced by the specular albedo (about 1 - mean(F0)), so the base colour is scaled by
        /// (1 - max F0) / (1 - mean F0) to match Unity's diffuse at normal incidence. A specular map's per-texel F0 is given with
        /// an IOR whose F0 is 1 and the map as colour: F0 exact, F90 = F0 (Unity's rise towards 1 at grazing angles is lost).
        /// </summary>
        private static void Specular(UnitySourceProperties p, SurfaceDescription s, bool urp, float[] albedo, SourceTexture? albedoMap, bool smoothnessInAlbedo)
        {
            var map = p.Texture("_SpecGlossMap");
            var mapOn = map != null && p.Feature(urp ? "_METALLICSPECGLOSSMAP" : "_SPECGLOSSMAP", true);
            s.Metalness = SurfaceInput.Scalar(0, p.Origin("specular setup"));
            if (mapOn)
            {
                s.SpecularIor = SurfaceInput.Scalar(k_MirrorIor, p.Origin("_SpecGlossMap is F0 (IOR of F0 1)"));
                s.SpecularColor = SurfaceInput.FromTexture(p.Map(map!, ColorSpace.Srgb, TextureChannel.Default), p.Origin("_SpecGlossMap.rgb"));
            }
            else
            {
                var f0 = p.Color("_SpecColor", new[] { 0.2f, 0.2f, 0.2f, 1f });
                for (var i = 0; i < 3; i++) f0[i] = UnitySourceProperties.Clamp01(f0[i]);
                var peak = Math.Min(Math.Max(f0[0], Math.Max(f0[1], f0[2])), 0.999f);
                if (peak <= 0)
                    s.SpecularWeight = SurfaceInput.Scalar(0, p.Origin("_SpecColor black"));
                else
                {
                    var root = (float)Math.Sqrt(peak);
                    s.SpecularIor = SurfaceInput.Scalar((1 + root) / (1 - root), p.Origin("_SpecColor peak as F0"));
                    s.SpecularColor = SurfaceInput.Color(Math.Min(1, f0[0] / peak), Math.Min(1, f0[1] / peak), Math.Min(1, f0[2] / peak), p.Origin("_SpecColor / its peak"));
                    var mean = (f0[0] + f0[1] + f0[2]) / 3;
                    var scale = (1 - peak) / (1 - mean);
                    s.BaseColor = Tinted(p, new[] { albedo[0] * scale, albedo[1] * scale, albedo[2] * scale, albedo[3] }, albedoMap, "albedo x (1 - max F0)");
                }
            }
            s.SpecularRoughness = Roughness(p, urp, mapOn ? map : null, albedoMap, smoothnessInAlbedo);
        }

        /// <summary>Perceptual roughness 1 - smoothness (Unity's PerceptualSmoothnessToPerceptualRoughness), smoothness as <see cref="Metallic"/> reads it.</summary>
        private static SurfaceInput Roughness(UnitySourceProperties p, bool urp, SourceTexture? glossMap, SourceTexture? albedoMap, bool smoothnessInAlbedo)
        {
            if (!smoothnessInAlbedo && glossMap == null)
            {
                var name = urp ? "_Smoothness" : "_Glossiness";
                return SurfaceInput.Scalar(UnitySourceProperties.Clamp01(1 - p.Float(name, 0.5f)), p.Origin("1 - " + name));
            }
            var scaleName = urp ? "_Smoothness" : "_GlossMapScale";
            var scale = UnitySourceProperties.Clamp01(p.Float(scaleName, urp ? 0.5f : 1f));
            var source = smoothnessInAlbedo ? albedoMap : glossMap;
            // An unbound albedo is Unity's default white texture: alpha 1.
            if (source == null) return SurfaceInput.Scalar(1 - scale, p.Origin("1 - " + scaleName));
            return p.Affine(source, ColorSpace.Linear, TextureChannel.Alpha, 1, 1 - scale, "1 - " + source.Slot + ".a x " + scaleName);
        }

        /// <summary>
        /// Standard: _ALPHATEST_ON Cutout (_Cutoff), _ALPHABLEND_ON Fade (everything faded), _ALPHAPREMULTIPLY_ON Transparent
        /// (highlights kept), from _Mode 1/2/3 when the material lists no keywords. URP: _ALPHATEST_ON (_AlphaClip), transparent
        /// surface (_Surface 1) with _ALPHAPREMULTIPLY_ON when the blend is premultiplied or Alpha with Preserve Specular (_Blend,
        /// _BlendModePreserveSpecular); additive and multiply draw as a fade. Alpha is the colour's alpha x the albedo's (the
        /// colour's alone when the albedo alpha holds smoothness).
        /// </summary>
        private static void Alpha(UnitySourceProperties p, SurfaceDescription s, bool urp, float alpha, SourceTexture? alphaMap)
        {
            bool cutout, blended, keepsSpecular;
            if (urp)
            {
                var transparent = p.Float("_Surface", 0) == 1;
                var blend = p.Float("_Blend", 0);
                cutout = p.Feature("_ALPHATEST_ON", p.Float("_AlphaClip", 0) == 1);
                blended = p.Feature("_SURFACE_TYPE_TRANSPARENT", transparent);
                keepsSpecular = p.Feature("_ALPHAPREMULTIPLY_ON", blend == 1 || (blend == 0 && p.Float("_BlendModePreserveSpecular", 0) == 1));
            }
            else
            {
                var mode = p.Float("_Mode", 0);
                cutout = p.Feature("_ALPHATEST_ON", mode == 1);
                keepsSpecular = p.Feature("_ALPHAPREMULTIPLY_ON", mode == 3);
                blended = p.Feature("_ALPHABLEND_ON", mode == 2) || keepsSpecular;
            }
            p.Alpha(s, alpha, alphaMap, blended, keepsSpecular, cutout ? UnitySourceProperties.Clamp01(p.Float("_Cutoff", 0.5f)) : (float?)null);
        }

        /// <summary>URP Complex Lit clear coat (_CLEARCOAT / _CLEARCOATMAP): _ClearCoatMask x map.r, smoothness _ClearCoatSmoothness x map.g, a fixed F0 0.04 layer.</summary>
        private static void ClearCoat(UnitySourceProperties p, SurfaceDescription s)
        {
            var map = p.Texture("_ClearCoatMap");
            var mapOn = map != null && p.Feature("_CLEARCOATMAP", true);
            if (!mapOn && !p.Feature("_CLEARCOAT", p.Float("_ClearCoat", 0) == 1)) return;
            var mask = UnitySourceProperties.Clamp01(p.Float("_ClearCoatMask", 0));
            var smoothness = UnitySourceProperties.Clamp01(p.Float("_ClearCoatSmoothness", 0));
            s.CoatWeight = mapOn ? SurfaceInput.Product(new[] { mask }, p.Map(map!, ColorSpace.Linear, TextureChannel.Red), p.Origin("_ClearCoatMask x _ClearCoatMap.r"))
                : SurfaceInput.Scalar(mask, p.Origin("_ClearCoatMask"));
            s.CoatRoughness = mapOn ? p.Affine(map!, ColorSpace.Linear, TextureChannel.Green, 1, 1 - smoothness, "1 - _ClearCoatMap.g x _ClearCoatSmoothness")
                : SurfaceInput.Scalar(1 - smoothness, p.Origin("1 - _ClearCoatSmoothness"));
            s.CoatIor = SurfaceInput.Scalar(k_DielectricIor, p.Origin("URP clear coat F0 0.04"));
        }

        /// <summary>colour x map (an sRGB colour map unless its importer says otherwise); null for no map and the colour white.</summary>
        private static SurfaceInput? Tinted(UnitySourceProperties p, float[] color, SourceTexture? map, string name)
        {
            var white = color[0] == 1 && color[1] == 1 && color[2] == 1;
            if (map == null) return white ? null : SurfaceInput.Color(color[0], color[1], color[2], p.Origin(name));
            var texture = p.Map(map, ColorSpace.Srgb, TextureChannel.Default);
            return white ? SurfaceInput.FromTexture(texture, p.Origin(map.Slot)) : SurfaceInput.Product(new[] { color[0], color[1], color[2] }, texture, p.Origin(name + " x " + map.Slot));
        }
    }
}

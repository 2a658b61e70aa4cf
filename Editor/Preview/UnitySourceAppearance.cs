using System;
using MaterialConverter.Model;
using MaterialConverter.Model.Source;
using MaterialConverter.Model.Surface;

namespace MaterialConverter.Preview
{
    /// <summary>
    /// Unity materials as their shaders draw them, read straight from the material's own properties, keywords and textures
    /// (never through the converter's interpreters, so a wrong interpretation shows as a difference). The shader is known by the
    /// name the Unity reader gives it (<see cref="SourceMaterial.Flavour"/>): Standard and Standard (Specular setup), URP Lit and
    /// Complex Lit, HDRP Lit, and the unlit shaders, drawn as emission only. Any other shader (custom, Shader Graph, Simple Lit)
    /// has no model here: null, so the preview says it drew the converted side only (PRV002) instead of guessing.
    /// </summary>
    internal sealed class UnitySourceAppearance : ISourceAppearanceReader
    {
        /// <summary>
        /// Built-in Standard (UnityStandardBRDF.cginc BRDF1_Unity_PBS): GGX on perceptual roughness 1 - smoothness, single
        /// scattering, F0 0.04 for dielectrics and the albedo for metals. Its Disney (Burley) diffuse is drawn as Lambert, which
        /// differs only towards grazing angles on rough surfaces. Defaults: _Color white, _Glossiness 0.5.
        /// </summary>
        public static readonly PbrShadingModel Standard = new PbrShadingModel(
            "Unity Standard (GGX single-scatter, Lambert)", DiffuseModel.Lambert, false, true, 1f, 0.5f, true);

        /// <summary>URP Lit (BRDF.hlsl, Lighting.hlsl): the same GGX, single scattering, Lambert diffuse. Defaults: _BaseColor white, _Smoothness 0.5.</summary>
        public static readonly PbrShadingModel UrpLit = new PbrShadingModel(
            "Unity URP Lit (GGX single-scatter, Lambert)", DiffuseModel.Lambert, false, true, 1f, 0.5f, true);

        /// <summary>
        /// HDRP Lit (Lit.hlsl): GGX with LIT_USE_GGX_ENERGY_COMPENSATION on, i.e. energy preserving; its default Disney diffuse
        /// (USE_DIFFUSE_LAMBERT_BRDF is off) drawn as Lambert. Defaults: _BaseColor white, _Smoothness 0.5.
        /// </summary>
        public static readonly PbrShadingModel HdrpLit = new PbrShadingModel(
            "Unity HDRP Lit (GGX energy compensated, Lambert)", DiffuseModel.Lambert, true, true, 1f, 0.5f, true);

        /// <summary>URP Unlit, HDRP Unlit and built-in Unlit/*: the colour is the final colour, so nothing reflects and it all emits.</summary>
        public static readonly PbrShadingModel Unlit = new PbrShadingModel(
            "Unity Unlit (colour only)", DiffuseModel.Lambert, false, false, 0f, 1f, true);

        public SourceAppearance? Read(SourceMaterial source)
        {
            if (!string.Equals(source.Format, "unity", StringComparison.OrdinalIgnoreCase)) return null;
            switch (source.Flavour)
            {
                case "Standard":
                    return SourceAppearance.FromPbr(UnityStandardAppearance.Describe(source, false, false, false), Standard);
                case "Standard (Specular setup)":
                    return SourceAppearance.FromPbr(UnityStandardAppearance.Describe(source, false, true, false), Standard);
                case "Universal Render Pipeline/Lit":
                    return SourceAppearance.FromPbr(UnityStandardAppearance.Describe(source, true, false, false), UrpLit);
                case "Universal Render Pipeline/Complex Lit":
                    return SourceAppearance.FromPbr(UnityStandardAppearance.Describe(source, true, false, true), UrpLit);
                case "HDRP/Lit":
                case "HDRP/LitTessellation":
                    return SourceAppearance.FromPbr(UnityHdrpAppearance.Describe(source), HdrpLit);
                case "Universal Render Pipeline/Unlit":
                    return Unlitted(source, "_BaseColor", "_BaseMap", false);
                case "HDRP/Unlit":
                    return Unlitted(source, "_UnlitColor", "_UnlitColorMap", true);
                case "Unlit/Color":
                    return Unlitted(source, "_Color", null, false);
                case "Unlit/Texture":
                case "Unlit/Transparent":
                case "Unlit/Transparent Cutout":
                    return Unlitted(source, null, "_MainTex", false);
            }
            return null;
        }

        /// <summary>
        /// An unlit shader's output, colour x map, as emission over a black surface that reflects nothing. URP and HDRP Unlit blend
        /// and cut out like their lit shaders (_Surface / _SurfaceType, _ALPHATEST_ON with _Cutoff / _AlphaCutoff); HDRP Unlit adds
        /// _EmissiveColor; Unlit/Transparent blends and Unlit/Transparent Cutout cuts at _Cutoff.
        /// </summary>
        private static SourceAppearance Unlitted(SourceMaterial m, string? colorName, string? mapName, bool hdrp)
        {
            var p = new UnitySourceProperties(m, mapName ?? "", "_EmissiveColor");
            var s = new SurfaceDescription(m.Name) { Flavour = m.Flavour, Interpretation = "Unity unlit" };
            var color = colorName != null ? p.Color(colorName, new[] { 1f, 1f, 1f, 1f }) : new[] { 1f, 1f, 1f, 1f };
            var map = mapName != null ? p.Texture(mapName) : null;
            if (hdrp && map == null)
            {
                // HDRP Unlit adds _EmissiveColor to colour x map; one input can add it only without a map.
                var e = p.Color("_EmissiveColor", new[] { 0f, 0f, 0f, 1f });
                for (var i = 0; i < 3; i++) color[i] += Math.Max(0, e[i]);
            }
            s.EmissionColor = map == null ? SurfaceInput.Color(color[0], color[1], color[2], p.Origin(colorName ?? "white"))
                : SurfaceInput.Product(new[] { color[0], color[1], color[2] }, p.Map(map, ColorSpace.Srgb, TextureChannel.Default), p.Origin((colorName ?? "white") + " x " + mapName));
            s.BaseColor = SurfaceInput.Color(0, 0, 0, p.Origin("unlit"));
            s.SpecularWeight = SurfaceInput.Scalar(0, p.Origin("unlit"));

            bool blended, cutout;
            if (m.Flavour.StartsWith("Unlit/", StringComparison.Ordinal))
            {
                blended = m.Flavour == "Unlit/Transparent";
                cutout = m.Flavour == "Unlit/Transparent Cutout";
            }
            else
            {
                blended = p.Feature("_SURFACE_TYPE_TRANSPARENT", p.Float(hdrp ? "_SurfaceType" : "_Surface", 0) == 1);
                cutout = p.Feature("_ALPHATEST_ON", p.Float(hdrp ? "_AlphaCutoffEnable" : "_AlphaClip", 0) == 1);
            }
            var cutoff = cutout ? ValueMath.Clamp01(p.Float(hdrp ? "_AlphaCutoff" : "_Cutoff", 0.5f)) : (float?)null;
            p.Alpha(s, color[3], map, blended, false, cutoff);
            return SourceAppearance.FromPbr(s, Unlit);
        }
    }
}

using System;
using MaterialConverter.Model;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Source;
using MaterialConverter.Model.Surface;
using MaterialConverter.Readers.UnityMaterial;

namespace MaterialConverter.Interpretation.Unity
{
    /// <summary>
    /// The built-in Standard shaders (metallic and specular setup) and URP Lit / Complex Lit, which share one design: an albedo
    /// map whose tiling every main map uses, a metallic (or specular) map with smoothness in its alpha or in the albedo's
    /// alpha, keyword-gated normal, parallax, occlusion, emission and detail maps. Property meanings are those of the shaders'
    /// own sources: Unity's built-in Standard.shader / UnityStandardInput.cginc (MetallicGloss, SpecularGloss) and
    /// Unity-Technologies/Graphics URP Lit.shader / LitInput.hlsl (SampleMetallicSpecGloss).
    /// </summary>
    internal static class StandardLikeInterpreter
    {
        public static void Interpret(UnityMaterialSnapshot m, SurfaceDescription s, UnityShaderFamily family)
        {
            var urp = family == UnityShaderFamily.UrpLit || family == UnityShaderFamily.UrpComplexLit;
            var main = urp ? "_BaseMap" : "_MainTex";
            var colorName = urp ? "_BaseColor" : "_Color";
            // URP declares _EmissionColor [HDR] (Graphics PR #930); built-in Standard does not, so Unity linearises it.
            var i = urp ? new UnityInputs(m, s, main, "_EmissionColor") : new UnityInputs(m, s, main);
            var mainMap = i.Bound(main);
            var color = i.Linear(colorName) ?? new[] { 1f, 1f, 1f, 1f };
            var albedoAlpha = i.Keyword("_SMOOTHNESS_TEXTURE_ALBEDO_CHANNEL_A");
            var specular = family == UnityShaderFamily.StandardSpecular || (urp && (i.Keyword("_SPECULAR_SETUP") || (m.Keywords.Count == 0 && i.Float("_WorkflowMode", 1) == 0)));

            s.BaseColor = i.ColorTimesMap(colorName, color, mainMap, main);
            if (specular) Specular(i, urp, color, mainMap, albedoAlpha);
            else Metallic(i, urp, family, mainMap, albedoAlpha);
            s.SpecularIor = SurfaceInput.Scalar(1.5f, new ValueOrigin(i.ShaderLabel + " dielectric F0 0.04 (IOR 1.5)", m.Location));

            s.Normal = i.Normal(i.Bound("_BumpMap", "_NORMALMAP"), "_BumpScale", main);
            Parallax(i, main);
            i.OcclusionLost(urp ? i.Bound("_OcclusionMap", "_OCCLUSIONMAP") : i.Bound("_OcclusionMap"), "_OcclusionStrength", "green channel");
            if (i.Keyword("_EMISSION")) i.Emission("_EmissionColor", i.Bound("_EmissionMap"), main);
            else EmissionOff(i);
            Alpha(i, urp, color[3], mainMap, main);
            Detail(i, urp);
            if (urp) s.DoubleSided = i.FloatProperty("_Cull") != null && i.Float("_Cull", 2) == 0;
            ReflectionSwitches(i, urp);
            if (family == UnityShaderFamily.UrpComplexLit) ClearCoat(i, main);
            else if (i.Float("_ClearCoatMask", 0) > 0)
                s.Diagnostics.Add(Severity.Info, UnityInterpretationCodes.KeywordOff, i.FloatProperty("_ClearCoatMask")!.Location,
                    "_ClearCoatMask is " + UnityInputs.F(i.Float("_ClearCoatMask", 0)) + ", but " + i.ShaderLabel + " keeps it only for SRP batching; Complex Lit renders clear coat.", "not used");
        }

        /// <summary>
        /// Metallic setup. With the metallic map (keyword): metalness = map.r, smoothness = map.a (or albedo.a) x _GlossMapScale
        /// (Standard) / _Smoothness (URP). Without: _Metallic, and _Glossiness / _Smoothness (or albedo.a x the scale).
        /// </summary>
        private static void Metallic(UnityInputs i, bool urp, UnityShaderFamily family, UnityTextureProperty? mainMap, bool albedoAlpha)
        {
            var s = i.Surface;
            var map = i.Bound("_MetallicGlossMap", urp ? "_METALLICSPECGLOSSMAP" : "_METALLICGLOSSMAP");
            var main = i.MainTexture;
            var scaleName = urp ? "_Smoothness" : map != null || albedoAlpha ? "_GlossMapScale" : "_Glossiness";
            if (map != null)
            {
                // The map replaces _Metallic; a missing file is Unity's "white" default texture, so metallic 1.
                s.Metalness = SurfaceInput.Product(new[] { 1f }, i.Texture(map, ColorSpace.Linear, TextureChannel.Red, main), new ValueOrigin(map.Name + ".r", map.Location));
            }
            else
            {
                var metallic = i.FloatProperty("_Metallic");
                var value = ValueMath.Clamp01(i.Float("_Metallic", 0));
                s.Metalness = SurfaceInput.Scalar(value, new ValueOrigin("_Metallic", metallic?.Location ?? i.Material.Location));
                if (family == UnityShaderFamily.Standard && value > 0 && value < 1)
                {
                    // Standard.shader declares [Gamma] _Metallic: a Linear project shades with its linear value.
                    var linear = UnityInputs.GammaToLinear(value);
                    s.Metalness = SurfaceInput.Scalar(linear, new ValueOrigin("_Metallic ([Gamma], linearised)", metallic!.Location));
                    s.Diagnostics.Add(Severity.Info, UnityInterpretationCodes.GammaMetallic, metallic.Location,
                        "Standard declares _Metallic [Gamma]: in a Linear colour-space project Unity shades with " + UnityInputs.F(linear) + ", not " + UnityInputs.F(value) + ".",
                        "assumed a Linear project (the default, and HDRP's and URP's usual); a Gamma project renders " + UnityInputs.F(value));
                }
            }
            var smoothnessMap = albedoAlpha ? mainMap : map;
            var scale = map != null || albedoAlpha ? i.Float(scaleName, 1) : 0;
            s.SpecularRoughness = smoothnessMap != null
                ? i.Roughness(smoothnessMap, TextureChannel.Alpha, 0, scale, scaleName, 0, scaleName, main)
                : i.Roughness(null, TextureChannel.Alpha, 0, 0, scaleName, map != null || albedoAlpha ? scale : i.Float(scaleName, 0.5f), scaleName, main);
        }

        /// <summary>
        /// Specular setup: _SpecColor (x _SpecGlossMap.rgb) is F0 and the albedo is the diffuse colour before energy conservation
        /// (UnityStandardUtils.cginc EnergyConservationBetweenDiffuseAndSpecular), which is exactly the specular-glossiness model:
        /// converted by <see cref="SpecularWorkflow"/>.
        /// </summary>
        private static void Specular(UnityInputs i, bool urp, float[] albedo, UnityTextureProperty? mainMap, bool albedoAlpha)
        {
            var s = i.Surface;
            var main = i.MainTexture;
            var map = i.Bound("_SpecGlossMap", urp ? "_METALLICSPECGLOSSMAP" : "_SPECGLOSSMAP");
            var spec = i.Linear("_SpecColor") ?? new[] { 0.2f, 0.2f, 0.2f, 1f };
            var specProperty = i.ColorProperty("_SpecColor");
            var at = specProperty?.Location ?? i.Material.Location;
            var scaleName = urp ? "_Smoothness" : map != null || albedoAlpha ? "_GlossMapScale" : "_Glossiness";
            float metallic;
            if (map != null)
            {
                metallic = 0;
                s.Diagnostics.Add(Severity.Approximated, UnityInterpretationCodes.SpecularWorkflowApproximated, map.Location,
                    map.Name + " '" + UnityInputs.Describe(map) + "' gives F0 per pixel; metalness cannot be solved without reading the image.",
                    "kept the surface dielectric and used the map's alpha for smoothness only");
            }
            else
            {
                metallic = SpecularWorkflow.SolveMetallic(albedo, spec);
                var baseColor = SpecularWorkflow.BaseColor(albedo, spec, metallic);
                var origin = new ValueOrigin("_SpecColor + " + (mainMap != null ? "_Color" : i.ColorProperty("_BaseColor") != null ? "_BaseColor" : "_Color") + " (Khronos specular-glossiness conversion)", at);
                if (mainMap == null) s.BaseColor = SurfaceInput.Color(baseColor[0], baseColor[1], baseColor[2], origin);
                else
                    // The solution scales linearly with the albedo for a dielectric, so the constant part carries it over the map.
                    s.BaseColor = SurfaceInput.Product(baseColor, i.Texture(mainMap, ColorSpace.Srgb, TextureChannel.Default, main), new ValueOrigin(origin.Source + " x " + mainMap.Name, mainMap.Location));
                s.Diagnostics.Add(metallic > 0 && mainMap != null ? Severity.Approximated : Severity.Info, metallic > 0 && mainMap != null ? UnityInterpretationCodes.SpecularWorkflowApproximated : UnityInterpretationCodes.SpecularWorkflow, at,
                    "The specular setup (F0 " + UnityInputs.F(spec[0]) + " " + UnityInputs.F(spec[1]) + " " + UnityInputs.F(spec[2]) + ") was converted to metallic-roughness"
                    + (metallic > 0 && mainMap != null ? "; the albedo map is scaled by the constant-colour solution, exact only for dielectrics." : "."),
                    "metalness " + UnityInputs.F(metallic));
            }
            s.Metalness = SurfaceInput.Scalar(metallic, new ValueOrigin(map != null ? map.Name + " (dielectric assumed)" : "_SpecColor (solved metalness)", map?.Location ?? at));
            var smoothnessMap = albedoAlpha ? mainMap : map;
            var scale = map != null || albedoAlpha ? i.Float(scaleName, 1) : 0;
            s.SpecularRoughness = smoothnessMap != null
                ? i.Roughness(smoothnessMap, TextureChannel.Alpha, 0, scale, scaleName, 0, scaleName, main)
                : i.Roughness(null, TextureChannel.Alpha, 0, 0, scaleName, map != null || albedoAlpha ? scale : i.Float(scaleName, 0.5f), scaleName, main);
        }

        /// <summary>_ParallaxMap.g with _Parallax: Unity shifts UVs with the view (parallax offset); a path tracer can use it as a bump only.</summary>
        private static void Parallax(UnityInputs i, string main)
        {
            var map = i.Bound("_ParallaxMap", "_PARALLAXMAP");
            if (map == null) return;
            var height = i.Float("_Parallax", 0.02f);
            if (i.Surface.Normal != null || i.Surface.Bump != null)
            {
                i.Diagnostics.Add(Severity.Lost, UnityInterpretationCodes.ParallaxUnused, map.Location,
                    map.Name + " '" + UnityInputs.Describe(map) + "' only feeds Unity's parallax offset (a view-dependent UV shift), and the normal map already shapes the surface.",
                    "not used; for real relief, connect it as displacement");
                return;
            }
            i.Surface.Bump = new BumpInput(i.Texture(map, ColorSpace.Linear, TextureChannel.Green, main), height, new ValueOrigin(map.Name + ".g x _Parallax", map.Location));
            i.Diagnostics.Add(Severity.Approximated, UnityInterpretationCodes.Parallax, map.Location,
                map.Name + " '" + UnityInputs.Describe(map) + "' drives Unity's parallax offset (a view-dependent UV shift).", "used it as a bump map of height _Parallax " + UnityInputs.F(height));
        }

        private static void EmissionOff(UnityInputs i)
        {
            var color = i.Linear("_EmissionColor");
            if (color == null || (color[0] <= 0 && color[1] <= 0 && color[2] <= 0) || i.Bound("_EmissionMap") == null && i.ColorProperty("_EmissionColor") == null) return;
            i.Diagnostics.Add(Severity.Info, UnityInterpretationCodes.KeywordOff, i.ColorProperty("_EmissionColor")!.Location,
                "_EmissionColor is set but the keyword _EMISSION is off, so " + i.ShaderLabel + " does not emit.", "no emission");
        }

        /// <summary>
        /// Standard: keywords _ALPHATEST_ON (Cutout, _Cutoff), _ALPHABLEND_ON (Fade), _ALPHAPREMULTIPLY_ON (Transparent). URP:
        /// _ALPHATEST_ON (_AlphaClip, _Cutoff), _SURFACE_TYPE_TRANSPARENT with _Blend 0 alpha, 1 premultiply, 2 additive, 3 multiply.
        /// Alpha is the base colour's alpha x the base map's alpha.
        /// </summary>
        private static void Alpha(UnityInputs i, bool urp, float alpha, UnityTextureProperty? mainMap, string main)
        {
            var s = i.Surface;
            var cutout = i.Keyword("_ALPHATEST_ON");
            bool fade;
            string? blend = null;
            if (urp)
            {
                fade = i.Keyword("_SURFACE_TYPE_TRANSPARENT");
                var mode = (int)i.Float("_Blend", 0);
                if (fade && mode != 0) blend = mode == 1 ? "premultiplied" : mode == 2 ? "additive" : "multiply";
            }
            else
            {
                fade = i.Keyword("_ALPHABLEND_ON") || i.Keyword("_ALPHAPREMULTIPLY_ON");
                if (i.Keyword("_ALPHAPREMULTIPLY_ON")) blend = "Transparent (premultiplied, reflections kept)";
                var mode = i.FloatProperty("_Mode");
                if (!cutout && !fade && mode != null && mode.Value != 0)
                    s.Diagnostics.Add(Severity.Info, UnityInterpretationCodes.KeywordOff, mode.Location,
                        "_Mode is " + mode.Value + " but no alpha keyword is on, so Standard renders the material opaque.", "opaque");
            }
            if (!cutout && !fade) return;
            var colorName = urp ? "_BaseColor" : "_Color";
            if (mainMap != null)
            {
                var texture = i.Texture(mainMap, ColorSpace.Linear, TextureChannel.Alpha, main);
                s.Opacity = alpha == 1 ? SurfaceInput.FromTexture(texture, new ValueOrigin(mainMap.Name + ".a", mainMap.Location))
                    : SurfaceInput.Product(new[] { alpha }, texture, new ValueOrigin(colorName + ".a x " + mainMap.Name + ".a", mainMap.Location));
            }
            else
            {
                s.Opacity = SurfaceInput.Scalar(alpha, new ValueOrigin(colorName + ".a", i.ColorProperty(colorName)?.Location ?? i.Material.Location));
            }
            if (cutout) s.OpacityCutoff = i.Float("_Cutoff", 0.5f);
            if (blend != null)
                s.Diagnostics.Add(Severity.Approximated, UnityInterpretationCodes.BlendMode, i.FloatProperty(urp ? "_Blend" : "_Mode")?.Location ?? i.Material.Location,
                    "The material blends as " + blend + "; Octane's opacity fades the whole surface.", "plain opacity");
        }

        private static void Detail(UnityInputs i, bool urp)
        {
            var on = i.Keyword("_DETAIL_MULX2") || (urp && i.Keyword("_DETAIL_SCALED"));
            foreach (var name in new[] { "_DetailAlbedoMap", "_DetailNormalMap" })
            {
                var map = i.Bound(name);
                if (map == null) continue;
                i.Diagnostics.Add(on ? Severity.Lost : Severity.Info, on ? UnityInterpretationCodes.DetailLost : UnityInterpretationCodes.KeywordOff, map.Location,
                    name + " '" + UnityInputs.Describe(map) + "' " + (on
                        ? "blends a second, separately tiled map over the base; neither Octane target has a detail layer (a Mix or Composite texture could rebuild it by hand)."
                        : "is set but no detail keyword is on, so " + i.ShaderLabel + " does not use it."),
                    "not used");
            }
        }

        /// <summary>
        /// URP Complex Lit: coat = _ClearCoatMask x _ClearCoatMap.r, coat smoothness _ClearCoatSmoothness x _ClearCoatMap.g; URP's
        /// coat is a fixed dielectric (F0 0.04: IOR 1.5).
        /// </summary>
        private static void ClearCoat(UnityInputs i, string main)
        {
            if (!i.Keyword("_CLEARCOAT") && !i.Keyword("_CLEARCOATMAP")) return;
            var s = i.Surface;
            var map = i.Bound("_ClearCoatMap", "_CLEARCOATMAP");
            var mask = i.Float("_ClearCoatMask", 0);
            var maskProperty = i.FloatProperty("_ClearCoatMask");
            var origin = new ValueOrigin("_ClearCoatMask", maskProperty?.Location ?? i.Material.Location);
            s.CoatWeight = map == null ? SurfaceInput.Scalar(mask, origin)
                : SurfaceInput.Product(new[] { mask }, i.Texture(map, ColorSpace.Linear, TextureChannel.Red, main), new ValueOrigin("_ClearCoatMask x _ClearCoatMap.r", map.Location));
            s.CoatRoughness = i.Roughness(map, TextureChannel.Green, 0, i.Float("_ClearCoatSmoothness", 1), "_ClearCoatSmoothness", i.Float("_ClearCoatSmoothness", 1), "_ClearCoatSmoothness", main);
            s.CoatIor = SurfaceInput.Scalar(1.5f, new ValueOrigin("URP clear coat (F0 0.04)", origin.Location));
            s.Diagnostics.Add(Severity.Info, UnityInterpretationCodes.CoatFixed, origin.Location, "URP's clear coat is a fixed dielectric layer.", "coat IOR 1.5");
        }

        /// <summary>
        /// The switches that turn parts of the specular off, as Unity renders them: the keyword decides (the shader variant), the
        /// float is the inspector's toggle that sets it (Standard.shader: [ToggleOff] _SpecularHighlights / _GlossyReflections with
        /// _SPECULARHIGHLIGHTS_OFF / _GLOSSYREFLECTIONS_OFF; URP Lit.shader: _SpecularHighlights / _EnvironmentReflections with
        /// _SPECULARHIGHLIGHTS_OFF / _ENVIRONMENTREFLECTIONS_OFF). A path tracer has one specular lobe for both light sources, so
        /// one switch alone cannot be followed (reported); with both off nothing reflects in Unity, so nothing does in Octane:
        /// specular weight 0 and no metal, whose colour Unity then shows only through its dimmed diffuse, albedo x (1 - metallic).
        /// </summary>
        private static void ReflectionSwitches(UnityInputs i, bool urp)
        {
            var s = i.Surface;
            var reflections = urp ? "_ENVIRONMENTREFLECTIONS_OFF" : "_GLOSSYREFLECTIONS_OFF";
            var reflectionsFloat = urp ? "_EnvironmentReflections" : "_GlossyReflections";
            var highlightsOff = Switch(i, "_SPECULARHIGHLIGHTS_OFF", "_SpecularHighlights", "specular highlights");
            var reflectionsOff = Switch(i, reflections, reflectionsFloat, urp ? "environment reflections" : "glossy reflections");
            var at = i.FloatProperty(highlightsOff ? "_SpecularHighlights" : reflectionsFloat)?.Location ?? i.Material.Location;
            if (highlightsOff && reflectionsOff)
            {
                var metal = s.Metalness;
                var origin = new ValueOrigin("_SPECULARHIGHLIGHTS_OFF and " + reflections, at);
                s.SpecularWeight = SurfaceInput.Scalar(0, origin);
                if (metal != null && (metal.Texture != null || metal.ScalarOr(0) > 0))
                {
                    if (metal.Texture == null && s.BaseColor != null)
                        s.BaseColor = UnityInputs.Scaled(s.BaseColor, 1 - metal.ScalarOr(0));
                    else
                        s.Diagnostics.Add(Severity.Approximated, UnityInterpretationCodes.ReflectionSwitch, metal.Origin.Location,
                            "With highlights and reflections off, Unity shows a metal only through its diffuse, albedo x (1 - metallic), but the metalness is mapped.",
                            "no metal; the albedo is not dimmed where the map is metallic");
                    s.Metalness = SurfaceInput.Scalar(0, origin);
                }
                s.Diagnostics.Add(Severity.Info, UnityInterpretationCodes.ReflectionsOff, at,
                    "_SPECULARHIGHLIGHTS_OFF and " + reflections + " are on: " + i.ShaderLabel + " renders neither highlights nor reflections.",
                    "specular weight 0 and no metal (its albedo dimmed by 1 - metallic, as Unity's diffuse is): the material does not reflect");
                return;
            }
            if (highlightsOff || reflectionsOff)
                s.Diagnostics.Add(Severity.Approximated, UnityInterpretationCodes.ReflectionSwitch, at,
                    (highlightsOff ? "_SPECULARHIGHLIGHTS_OFF" : reflections) + " is on: " + i.ShaderLabel + " renders " + (highlightsOff ? "reflections but no highlights of lights" : "highlights of lights but no reflections of the surroundings") + ".",
                    "kept the specular: a path tracer's one specular lobe gives both, so the material shows " + (highlightsOff ? "highlights" : "reflections") + " Unity does not");
        }

        /// <summary>Whether the keyword turns the feature off; a float that says otherwise is reported (the keyword is what Unity renders).</summary>
        private static bool Switch(UnityInputs i, string keyword, string floatName, string what)
        {
            var off = i.Keyword(keyword);
            var toggle = i.FloatProperty(floatName);
            if (toggle != null && (toggle.Value == 0) != off)
                i.Diagnostics.Add(Severity.Info, UnityInterpretationCodes.KeywordOff, toggle.Location,
                    floatName + " is " + UnityInputs.F(toggle.Value) + " but " + keyword + " is " + (off ? "on" : "off") + "; Unity renders by the keyword.",
                    what + (off ? " off" : " on"));
            return off;
        }
    }
}

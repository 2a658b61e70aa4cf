using System;
using MaterialConverter.Model;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Source;
using MaterialConverter.Model.Surface;
using MaterialConverter.Readers.UnityMaterial;

namespace MaterialConverter.Interpretation.Unity
{
    /// <summary>
    /// HDRP/Lit. Property meanings follow Unity-Technologies/Graphics com.unity.render-pipelines.high-definition
    /// Runtime/Material/Lit/Lit.shader (property block), LitDataIndividualLayer.hlsl (mask map: R metallic, G occlusion, B detail
    /// mask, A smoothness, each remapped by its _*RemapMin/Max) and Lit.hlsl / BSDF.hlsl (clear coat, iridescence, refraction).
    /// </summary>
    internal static class HdrpLitInterpreter
    {
        private const string k_Main = "_BaseColorMap";
        /// <summary>HDRP's fixed clear coat: CLEAR_COAT_IOR 1.5, CLEAR_COAT_ROUGHNESS 0.001 (HDRP 10+; 0.03 before) as alpha roughness.</summary>
        private const float k_CoatRoughness = 0.0316f;

        public static void Interpret(UnityMaterialSnapshot m, SurfaceDescription s)
        {
            // _EmissiveColor is the only [HDR] colour of HDRP/Lit: stored linear, already multiplied by the intensity.
            var i = new UnityInputs(m, s, k_Main, "_EmissiveColor");
            var mainMap = i.Bound(k_Main);
            var color = i.Linear("_BaseColor") ?? new[] { 1f, 1f, 1f, 1f };
            s.BaseColor = i.ColorTimesMap("_BaseColor", color, mainMap, k_Main);
            s.SpecularIor = SurfaceInput.Scalar(1.5f, new ValueOrigin("HDRP dielectric F0 0.04 (IOR 1.5)", m.Location));
            UvMapping(i);
            MaskMap(i);
            Normal(i);
            Height(i);
            Emission(i, color, mainMap);
            Surface(i, color[3], mainMap);
            MaterialType(i, color);
            Coat(i);
            s.DoubleSided = i.Flag("_DoubleSidedEnable") || i.Keyword("_DOUBLESIDED_ON");
            var detail = i.Bound("_DetailMap");
            if (detail != null)
                s.Diagnostics.Add(i.Keyword("_DETAIL_MAP") ? Severity.Lost : Severity.Info, i.Keyword("_DETAIL_MAP") ? UnityInterpretationCodes.DetailLost : UnityInterpretationCodes.KeywordOff, detail.Location,
                    "_DetailMap '" + UnityInputs.Describe(detail) + "' " + (i.Keyword("_DETAIL_MAP") ? "layers a second tiled albedo, normal and smoothness; neither Octane target has a detail layer." : "is set but _DETAIL_MAP is off."), "not used");
        }

        /// <summary>
        /// _MaskMap (keyword _MASKMAP): metallic = lerp(_MetallicRemapMin, _MetallicRemapMax, R), smoothness = lerp(_SmoothnessRemapMin,
        /// _SmoothnessRemapMax, A), occlusion in G. Without it: _Metallic and _Smoothness.
        /// </summary>
        private static void MaskMap(UnityInputs i)
        {
            var s = i.Surface;
            var mask = i.Bound("_MaskMap", "_MASKMAP");
            if (mask == null)
            {
                s.Metalness = SurfaceInput.Scalar(ValueMath.Clamp01(i.Float("_Metallic", 0)), new ValueOrigin("_Metallic", i.FloatProperty("_Metallic")?.Location ?? i.Material.Location));
                s.SpecularRoughness = i.Roughness(null, TextureChannel.Alpha, 0, 0, "_Smoothness", i.Float("_Smoothness", 0.5f), "_Smoothness", k_Main);
                return;
            }
            var metalMin = i.Float("_MetallicRemapMin", 0);
            var metalMax = i.Float("_MetallicRemapMax", 1);
            if (metalMin == metalMax)
                s.Metalness = SurfaceInput.Scalar(ValueMath.Clamp01(metalMin), new ValueOrigin("_MetallicRemapMin = _MetallicRemapMax (the map cannot change it)", i.FloatProperty("_MetallicRemapMax")?.Location ?? mask.Location));
            else
                s.Metalness = i.Remapped(mask, TextureChannel.Red, metalMin, metalMax, "_MetallicRemapMin", "_MetallicRemapMax", k_Main);
            s.SpecularRoughness = i.Roughness(mask, TextureChannel.Alpha, i.Float("_SmoothnessRemapMin", 0), i.Float("_SmoothnessRemapMax", 1), "_SmoothnessRemapMax", 0, "_Smoothness", k_Main);
            i.OcclusionLost(mask, "_AORemapMax", "_MaskMap green channel");
            var leftover = i.Bound("_OcclusionMap");
            if (leftover != null)
                s.Diagnostics.Add(Severity.Info, UnityInterpretationCodes.StaleSlot, leftover.Location,
                    "_OcclusionMap '" + UnityInputs.Describe(leftover) + "' is a leftover of another shader; HDRP/Lit reads occlusion from _MaskMap.", "not used");
        }

        private static void Normal(UnityInputs i)
        {
            if (i.Float("_NormalMapSpace", 0) == 1)
            {
                var os = i.Bound("_NormalMapOS");
                if (os != null)
                    i.Diagnostics.Add(Severity.Lost, UnityInterpretationCodes.ObjectSpaceNormal, os.Location,
                        "_NormalMapOS '" + UnityInputs.Describe(os) + "' is an object-space normal map; Octane's normal input is tangent space.", "not used");
                return;
            }
            i.Surface.Normal = i.Normal(i.Bound("_NormalMap", "_NORMALMAP"), "_NormalScale", k_Main);
        }

        /// <summary>
        /// _HeightMap (keyword _HEIGHTMAP) by _DisplacementMode: 1 vertex and 3 tessellation displace by _HeightAmplitude metres about
        /// _HeightCenter (exactly Octane's texture displacement); 2 pixel displacement is a parallax effect; 0 leaves the map unused.
        /// </summary>
        private static void Height(UnityInputs i)
        {
            var map = i.Bound("_HeightMap", "_HEIGHTMAP");
            if (map == null) return;
            var s = i.Surface;
            var mode = (int)i.Float("_DisplacementMode", 0);
            var amplitude = i.Float("_HeightAmplitude", 0.02f);
            var center = i.Float("_HeightCenter", 0.5f);
            var texture = i.Texture(map, ColorSpace.Linear, TextureChannel.Default, k_Main);
            if (mode == 1 || mode == 3)
            {
                s.Displacement = new DisplacementInput(texture, amplitude, center, new ValueOrigin("_HeightMap x _HeightAmplitude about _HeightCenter", map.Location));
                return;
            }
            if (mode == 2 && s.Normal == null && s.Bump == null)
            {
                s.Bump = new BumpInput(texture, amplitude, new ValueOrigin("_HeightMap x _HeightAmplitude", map.Location));
                s.Diagnostics.Add(Severity.Approximated, UnityInterpretationCodes.Parallax, map.Location,
                    "_HeightMap drives HDRP's pixel displacement (parallax occlusion mapping).", "used it as a bump map of height " + UnityInputs.F(amplitude) + " m");
                return;
            }
            s.Diagnostics.Add(mode == 2 ? Severity.Lost : Severity.Info, mode == 2 ? UnityInterpretationCodes.ParallaxUnused : UnityInterpretationCodes.KeywordOff, map.Location,
                "_HeightMap '" + UnityInputs.Describe(map) + "' " + (mode == 2 ? "drives pixel displacement (parallax), and the normal map already shapes the surface." : "is not used: _DisplacementMode is " + mode + " (none)."),
                "not used");
        }

        /// <summary>
        /// _EmissiveColor (x _EmissiveColorMap with _EMISSIVE_COLOR_MAP), times the base colour when _AlbedoAffectEmissive. HDRP
        /// stores it linear and in nits (HDRP emission documentation), which only HDRP's exposure turns into a brightness.
        /// </summary>
        private static void Emission(UnityInputs i, float[] baseColor, UnityTextureProperty? mainMap)
        {
            var albedo = i.Flag("_AlbedoAffectEmissive");
            if (albedo && mainMap != null)
                i.Diagnostics.Add(Severity.Approximated, UnityInterpretationCodes.EmissionUnits, i.FloatProperty("_AlbedoAffectEmissive")!.Location,
                    "_AlbedoAffectEmissive multiplies the emission by the base colour map, which cannot multiply a second map.", "multiplied by _BaseColor only");
            i.Emission("_EmissiveColor", i.Bound("_EmissiveColorMap", "_EMISSIVE_COLOR_MAP"), k_Main, albedo ? baseColor : null, albedo ? "_BaseColor" : null);
            var strength = i.Surface.EmissionStrength?.ScalarOr(1) ?? 1;
            if (i.Surface.EmissionColor != null && strength > 1)
                i.Diagnostics.Add(Severity.Approximated, UnityInterpretationCodes.EmissionUnits, i.ColorProperty("_EmissiveColor")!.Location,
                    "HDRP emission is in physical units (nits), here " + UnityInputs.F(strength) + ", relative to HDRP's exposure; Octane's surface brightness follows its own.",
                    "passed the value on as the emission power; adjust it to the Octane camera's exposure");
        }

        /// <summary>
        /// _SurfaceType 1 (transparent) fades by alpha; with a refraction model (_REFRACTION_PLANE/SPHERE/THIN) the transparent part
        /// refracts instead: HDRP's transmittanceMask is 1 - alpha, tinted by _TransmittanceColor at _ATDistance, with _Ior.
        /// _AlphaCutoffEnable cuts out at _AlphaCutoff.
        /// </summary>
        private static void Surface(UnityInputs i, float alpha, UnityTextureProperty? mainMap)
        {
            var s = i.Surface;
            var transparent = i.Keyword("_SURFACE_TYPE_TRANSPARENT") || (i.Material.Keywords.Count == 0 && i.Float("_SurfaceType", 0) == 1);
            var cutout = i.Keyword("_ALPHATEST_ON") || (i.Material.Keywords.Count == 0 && i.Flag("_AlphaCutoffEnable"));
            var refraction = transparent && (i.Keyword("_REFRACTION_PLANE") || i.Keyword("_REFRACTION_SPHERE") || i.Keyword("_REFRACTION_THIN"));
            if (refraction)
            {
                var at = i.FloatProperty("_RefractionModel")?.Location ?? i.Material.Location;
                s.TransmissionWeight = SurfaceInput.Scalar(1 - alpha, new ValueOrigin("1 - _BaseColor.a (HDRP refraction)", i.ColorProperty("_BaseColor")?.Location ?? at));
                var tint = i.Linear("_TransmittanceColor") ?? new[] { 1f, 1f, 1f, 1f };
                s.TransmissionColor = i.ColorTimesMap("_TransmittanceColor", tint, i.Bound("_TransmittanceColorMap"), k_Main);
                if (tint[0] != 1 || tint[1] != 1 || tint[2] != 1)
                    s.TransmissionDepth = SurfaceInput.Scalar(i.Float("_ATDistance", 1), new ValueOrigin("_ATDistance", i.FloatProperty("_ATDistance")?.Location ?? at));
                s.SpecularIor = SurfaceInput.Scalar(i.Float("_Ior", 1.5f), new ValueOrigin("_Ior", i.FloatProperty("_Ior")?.Location ?? at));
                s.ThinWalled = i.Keyword("_REFRACTION_THIN");
                s.Diagnostics.Add(Severity.Info, UnityInterpretationCodes.Refraction, at,
                    "Transparent with refraction (" + (s.ThinWalled ? "thin" : i.Keyword("_REFRACTION_SPHERE") ? "sphere" : "planar/box") + " model): HDRP refracts 1 - alpha of the light.",
                    "transmission " + UnityInputs.F(1 - alpha) + ", IOR " + UnityInputs.F(s.SpecularIor.ScalarOr(1.5f)) + (s.ThinWalled ? ", thin-walled" : "") + "; Octane refracts through the real mesh");
                if (mainMap != null && !cutout) return;
            }
            if (!transparent && !cutout) return;
            if (!refraction)
            {
                if (mainMap != null)
                {
                    var texture = i.Texture(mainMap, ColorSpace.Linear, TextureChannel.Alpha, k_Main);
                    s.Opacity = alpha == 1 ? SurfaceInput.FromTexture(texture, new ValueOrigin("_BaseColorMap.a", mainMap.Location))
                        : SurfaceInput.Product(new[] { alpha }, texture, new ValueOrigin("_BaseColor.a x _BaseColorMap.a", mainMap.Location));
                }
                else
                {
                    s.Opacity = SurfaceInput.Scalar(alpha, new ValueOrigin("_BaseColor.a", i.ColorProperty("_BaseColor")?.Location ?? i.Material.Location));
                }
                var blend = (int)i.Float("_BlendMode", 0);
                if (transparent && blend != 0)
                    s.Diagnostics.Add(Severity.Approximated, UnityInterpretationCodes.BlendMode, i.FloatProperty("_BlendMode")!.Location,
                        "The material blends as " + (blend == 1 ? "additive" : blend == 4 ? "premultiplied" : "mode " + blend) + "; Octane's opacity fades the whole surface.", "plain opacity");
            }
            if (cutout) s.OpacityCutoff = i.Float("_AlphaCutoff", 0.5f);
        }

        /// <summary>
        /// _MaterialID: 0 subsurface scattering, 1 standard, 2 anisotropy, 3 iridescence, 4 specular colour, 5 translucent (the
        /// enum of Lit.shader). Diffusion profiles live in separate assets, so scattering radii and translucency are approximations.
        /// </summary>
        private static void MaterialType(UnityInputs i, float[] baseColor)
        {
            var s = i.Surface;
            var id = i.FloatProperty("_MaterialID");
            var type = id == null ? 1 : (int)id.Value;
            var at = id?.Location ?? i.Material.Location;
            switch (type)
            {
                case 0:
                    s.SubsurfaceWeight = ScalarTimesMap(i, "_SubsurfaceMask", 1, "_SubsurfaceMaskMap", TextureChannel.Red);
                    s.SubsurfaceColor = s.BaseColor ?? SurfaceInput.Color(1, 1, 1, new ValueOrigin("_BaseColor", at));
                    s.Diagnostics.Add(Severity.Approximated, UnityInterpretationCodes.MaterialType, at,
                        "Subsurface scattering: the radius and tint live in the diffusion profile asset, which a material does not hold"
                        + (i.Keyword("_MATERIAL_FEATURE_TRANSMISSION") || i.Flag("_TransmissionEnable") ? "; its transmission (thin translucency) is part of the profile too." : "."),
                        "subsurface " + UnityInputs.F(s.SubsurfaceWeight.ScalarOr(1)) + " with the base colour and the target's default radius");
                    break;
                case 2:
                    s.SpecularAnisotropy = ScalarTimesMap(i, "_Anisotropy", 0, "_AnisotropyMap", TextureChannel.Red);
                    var tangent = i.Bound("_TangentMap");
                    if (tangent != null)
                        s.Diagnostics.Add(Severity.Lost, UnityInterpretationCodes.MaterialTypeMapLost, tangent.Location,
                            "_TangentMap '" + UnityInputs.Describe(tangent) + "' bends the anisotropy direction per texel; Octane's rotation input is one angle.", "not used");
                    break;
                case 3:
                    Iridescence(i, at);
                    break;
                case 4:
                    SpecularColor(i, baseColor, at);
                    break;
                case 5:
                    s.SubsurfaceWeight = SurfaceInput.Scalar(0.5f, new ValueOrigin("_MaterialID 5 (translucent)", at));
                    s.SubsurfaceColor = s.BaseColor ?? SurfaceInput.Color(1, 1, 1, new ValueOrigin("_BaseColor", at));
                    s.ThinWalled = true;
                    s.Diagnostics.Add(Severity.Approximated, UnityInterpretationCodes.MaterialType, at,
                        "Translucent: how much light passes is set by the diffusion profile asset and _Thickness, which the material does not fully hold.",
                        "thin-walled diffuse transmission of half the light, tinted by the base colour");
                    break;
            }
        }

        /// <summary>
        /// HDRP iridescence (BSDF.hlsl EvalIridescence): for thickness t in 0..1 the film's optical path is 3 t micrometres and its
        /// IOR lerp(2, 1, t), so its physical thickness is 3 t / (2 (2 - t)) micrometres. _IridescenceMask fades the effect, which
        /// Octane's film cannot.
        /// </summary>
        private static void Iridescence(UnityInputs i, SourceLocation at)
        {
            var s = i.Surface;
            var t = ValueMath.Clamp01(i.Float("_IridescenceThickness", 1));
            var thicknessMap = i.Bound("_IridescenceThicknessMap");
            var nanometres = 1500f * t / (2 - t);
            var origin = new ValueOrigin("_IridescenceThickness (3t / (2(2 - t)) um)", i.FloatProperty("_IridescenceThickness")?.Location ?? at);
            s.ThinFilmThickness = SurfaceInput.Scalar(nanometres, origin);
            s.ThinFilmIor = SurfaceInput.Scalar(2 - t, new ValueOrigin("lerp(2, 1, _IridescenceThickness)", origin.Location));
            var mask = i.Float("_IridescenceMask", 1);
            if (mask < 1 || thicknessMap != null || i.Bound("_IridescenceMaskMap") != null)
                s.Diagnostics.Add(Severity.Approximated, UnityInterpretationCodes.MaterialType, at,
                    "Iridescence became a thin film of " + UnityInputs.F(nanometres) + " nm, but " + (thicknessMap != null ? "its thickness map and " : "") + "its mask (" + UnityInputs.F(mask) + ") cannot be kept: Octane's film has no weight and one thickness.",
                    "film applied fully at the constant thickness");
        }

        /// <summary>_MaterialID 4: _SpecularColor (x _SpecularColorMap) is F0; with _EnergyConservingSpecularColor the diffuse is reduced as in the specular-glossiness model.</summary>
        private static void SpecularColor(UnityInputs i, float[] baseColor, SourceLocation at)
        {
            var s = i.Surface;
            var spec = i.Linear("_SpecularColor") ?? new[] { 1f, 1f, 1f, 1f };
            var map = i.Bound("_SpecularColorMap");
            var conserving = i.Float("_EnergyConservingSpecularColor", 1) != 0;
            var peak = Math.Max(spec[0], Math.Max(spec[1], spec[2]));
            var diffuse = conserving || peak >= 1 ? baseColor : new[] { baseColor[0] / (1 - peak), baseColor[1] / (1 - peak), baseColor[2] / (1 - peak) };
            var metallic = map != null ? 0 : SpecularWorkflow.SolveMetallic(diffuse, spec);
            var solved = SpecularWorkflow.BaseColor(diffuse, spec, metallic);
            var origin = new ValueOrigin("_SpecularColor + _BaseColor (Khronos specular-glossiness conversion)", i.ColorProperty("_SpecularColor")?.Location ?? at);
            s.Metalness = SurfaceInput.Scalar(metallic, origin);
            var mainMap = i.Bound(k_Main);
            s.BaseColor = mainMap == null ? SurfaceInput.Color(solved[0], solved[1], solved[2], origin)
                : SurfaceInput.Product(solved, i.Texture(mainMap, ColorSpace.Srgb, TextureChannel.Default, k_Main), new ValueOrigin(origin.Source + " x _BaseColorMap", mainMap.Location));
            var approximated = map != null || (metallic > 0 && mainMap != null);
            s.Diagnostics.Add(approximated ? Severity.Approximated : Severity.Info, approximated ? UnityInterpretationCodes.SpecularWorkflowApproximated : UnityInterpretationCodes.SpecularWorkflow, origin.Location,
                "The Specular Color material type was converted to metallic-roughness" + (map != null ? "; _SpecularColorMap's per-pixel F0 is dropped (kept dielectric)." : "."),
                "metalness " + UnityInputs.F(metallic));
        }

        /// <summary>_MATERIAL_FEATURE_CLEAR_COAT: coat = _CoatMask x _CoatMaskMap.r over HDRP's fixed coat (IOR 1.5, near-mirror smooth).</summary>
        private static void Coat(UnityInputs i)
        {
            if (!i.Keyword("_MATERIAL_FEATURE_CLEAR_COAT")) return;
            var s = i.Surface;
            s.CoatWeight = ScalarTimesMap(i, "_CoatMask", 0, "_CoatMaskMap", TextureChannel.Red);
            var at = s.CoatWeight.Origin.Location;
            s.CoatRoughness = SurfaceInput.Scalar(k_CoatRoughness, new ValueOrigin("HDRP fixed coat roughness", at));
            s.CoatIor = SurfaceInput.Scalar(1.5f, new ValueOrigin("HDRP fixed coat IOR", at));
            s.Diagnostics.Add(Severity.Info, UnityInterpretationCodes.CoatFixed, at, "HDRP's clear coat has a fixed IOR (1.5) and roughness (CLEAR_COAT_ROUGHNESS).", "coat IOR 1.5, roughness " + UnityInputs.F(k_CoatRoughness));
        }

        /// <summary>_UVBase: UV0..UV2 are Octane UV sets 1..3; UV3, planar and triplanar mappings are not Mesh UV projections.</summary>
        private static void UvMapping(UnityInputs i)
        {
            var uv = i.FloatProperty("_UVBase");
            if (uv == null || uv.Value == 0) return;
            i.Diagnostics.Add(Severity.Lost, UnityInterpretationCodes.UvMapping, uv.Location,
                "_UVBase is " + (uv.Value == 4 ? "planar" : uv.Value == 5 ? "triplanar" : "UV" + uv.Value) + " mapping.", "used UV set 1");
        }

        private static SurfaceInput ScalarTimesMap(UnityInputs i, string name, float fallback, string mapName, TextureChannel channel)
        {
            var p = i.FloatProperty(name);
            var value = i.Float(name, fallback);
            var map = i.Bound(mapName);
            var at = p?.Location ?? i.Material.Location;
            if (map == null) return SurfaceInput.Scalar(value, new ValueOrigin(name, at));
            var texture = i.Texture(map, ColorSpace.Linear, channel, k_Main);
            return SurfaceInput.Product(new[] { value }, texture, new ValueOrigin(name + " x " + mapName + "." + channel.ToString().Substring(0, 1).ToLowerInvariant(), map.Location));
        }
    }
}

using System;
using System.Collections.Generic;
using System.Globalization;
using MaterialConverter.Model;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Options;
using MaterialConverter.Model.Source;
using MaterialConverter.Model.Surface;
using MaterialConverter.Readers.Gltf;

namespace MaterialConverter.Interpretation.Gltf
{
    /// <summary>
    /// A glTF material (metallic-roughness with the KHR material extensions, specular-glossiness, or unlit) -> SurfaceDescription.
    /// glTF is already physically based, so every channel maps exactly unless a diagnostic says otherwise: factors multiply
    /// their textures, packed maps are read channel by channel as the specification defines them, and glTF's defaults are
    /// written explicitly where they differ from Octane's. Formulas cite the glTF 2.0 specification (§ numbers) or the
    /// extension README in KhronosGroup/glTF extensions/2.0/Khronos.
    /// </summary>
    public static class GltfInterpreter
    {
        /// <summary>glTF 2.0 Appendix B: the dielectric BRDF uses IOR 1.5 (F0 0.04) unless KHR_materials_ior says otherwise.</summary>
        private const float k_DefaultIor = 1.5f;
        /// <summary>KHR_materials_clearcoat: "The clearcoat layer's index of refraction is fixed to 1.5".</summary>
        private const float k_CoatIor = 1.5f;
        /// <summary>Octane's highest IOR pin value (catalogue index4: 1..8).</summary>
        private const float k_MaxOctaneIor = DielectricReflectance.MaxOctaneIor;

        public static SurfaceDescription Interpret(SourceMaterial source, EffectiveOptions options)
        {
            var s = new SurfaceDescription(source.Name) { Flavour = source.Flavour, Interpretation = "PBR" };
            var unlit = source.Find("KHR_materials_unlit") != null;
            var specGloss = !unlit && source.Find("KHR_materials_pbrSpecularGlossiness") != null;
            Excluded(source, s, unlit, specGloss);
            if (unlit)
            {
                Unlit(source, s);
            }
            else
            {
                if (specGloss) SpecularGlossiness(source, s);
                else MetallicRoughness(source, s);
                Normal(source, s);
                Occlusion(source, s, options);
                Emission(source, s);
                if (!specGloss)
                {
                    var specularPeak = Specular(source, s);
                    Ior(source, s);
                    Transmission(source, s);
                    SpecularPeak(source, s, specularPeak);
                    Volume(source, s);
                    DiffuseTransmission(source, s);
                    Dispersion(source, s);
                    Clearcoat(source, s);
                    Sheen(source, s);
                    Anisotropy(source, s);
                    Iridescence(source, s);
                }
            }
            Alpha(source, s, unlit, specGloss);
            var doubleSided = source.Find("doubleSided");
            s.DoubleSided = doubleSided != null && doubleSided.Value.Scalar() != 0;
            Variants(source, s);
            return s;
        }

        /// <summary>
        /// KHR_materials_unlit README: the base colour is the final colour, with no lighting. Octane has no unlit surface, so the
        /// colour becomes emission over a black, non-reflective base.
        /// </summary>
        private static void Unlit(SourceMaterial m, SurfaceDescription s)
        {
            var at = m.Find("KHR_materials_unlit")!.Location;
            var color = BaseColorInput(m, s);
            s.BaseColor = SurfaceInput.Color(0, 0, 0, new ValueOrigin("KHR_materials_unlit", at));
            s.SpecularWeight = SurfaceInput.Scalar(0, new ValueOrigin("KHR_materials_unlit", at));
            s.EmissionColor = color;
            s.EmissionStrength = SurfaceInput.Scalar(1, new ValueOrigin("KHR_materials_unlit", at));
            s.Diagnostics.Add(Severity.Approximated, GltfInterpretationCodes.UnlitAsEmission, at,
                "'" + m.Name + "' is unlit (KHR_materials_unlit); Octane has no unlit surface.",
                "made it an emission-only material: black, non-reflective base with the base colour as emission (it also lights its surroundings slightly)");
        }

        private static void MetallicRoughness(SourceMaterial m, SurfaceDescription s)
        {
            s.BaseColor = BaseColorInput(m, s);
            var packed = m.FindTexture("pbrMetallicRoughness.metallicRoughnessTexture");
            // §3.9.2: metalness in B, roughness in G of the same (linear) image; both factors default to 1.
            s.Metalness = ScalarInput(m, s, "pbrMetallicRoughness.metallicFactor", 1, packed, TextureChannel.Blue);
            s.SpecularRoughness = ScalarInput(m, s, "pbrMetallicRoughness.roughnessFactor", 1, packed, TextureChannel.Green);
            s.SpecularIor = SurfaceInput.Scalar(k_DefaultIor, new ValueOrigin("glTF dielectric IOR 1.5 (Appendix B)", m.Location));
        }

        /// <summary>
        /// baseColorFactor.rgb x baseColorTexture.rgb (sRGB), §3.9.2, always explicit: glTF's default is white and Octane's
        /// albedo default 0.7. With a texture the factor stays as the constant (white adds no node), so an image that is
        /// missing falls back to the factor, not to Octane's default.
        /// </summary>
        private static SurfaceInput BaseColorInput(SourceMaterial m, SurfaceDescription s)
        {
            const string name = "pbrMetallicRoughness.baseColorFactor";
            var texture = m.FindTexture("pbrMetallicRoughness.baseColorTexture");
            var factor = Vector(m, s, name, new[] { 1f, 1f, 1f, 1f }, 0, 1);
            var property = m.Find(name);
            if (texture == null)
                return SurfaceInput.Color(factor[0], factor[1], factor[2], property != null ? Origin(property) : new ValueOrigin(name + " (default white)", m.Location));
            return SurfaceInput.Product(new[] { factor[0], factor[1], factor[2] }, TextureOf(texture, ColorSpace.Srgb, TextureChannel.Default, s),
                new ValueOrigin(property == null ? texture.Slot : name + " x " + texture.Slot, texture.Location));
        }

        /// <summary>
        /// KHR_materials_pbrSpecularGlossiness, converted as Khronos's own sample converter does
        /// (extensions/2.0/Archived/KHR_materials_pbrSpecularGlossiness/examples/convert-between-workflows): metalness solved from the
        /// perceived brightness of diffuse and specular, base colour blended from both, roughness = 1 - glossiness. Per-pixel
        /// specular colour cannot be solved for without reading the image, so a specular map only reports what it loses.
        /// </summary>
        private static void SpecularGlossiness(SourceMaterial m, SurfaceDescription s)
        {
            const string ext = "KHR_materials_pbrSpecularGlossiness.";
            var at = m.Find("KHR_materials_pbrSpecularGlossiness")!.Location;
            var diffuse = Vector(m, s, ext + "diffuseFactor", new[] { 1f, 1f, 1f, 1f }, 0, 1);
            var specular = Vector(m, s, ext + "specularFactor", new[] { 1f, 1f, 1f }, 0, 1);
            var glossiness = Factor(m, s, ext + "glossinessFactor", 1, 0, 1);
            var diffuseMap = m.FindTexture(ext + "diffuseTexture");
            var specularMap = m.FindTexture(ext + "specularGlossinessTexture");

            // With a specular map the factors alone say nothing about the metal: its texels would be needed, so the surface stays dielectric.
            var metallic = specularMap != null ? 0 : SpecularWorkflow.SolveMetallic(diffuse, specular);
            var baseColor = SpecularWorkflow.BaseColor(diffuse, specular, metallic);
            var origin = new ValueOrigin("diffuseFactor + specularFactor (Khronos spec-gloss conversion)", at);
            s.BaseColor = diffuseMap != null
                ? SurfaceInput.Product(new[] { diffuse[0], diffuse[1], diffuse[2] }, TextureOf(diffuseMap, ColorSpace.Srgb, TextureChannel.Default, s), new ValueOrigin(ext + "diffuseFactor x diffuseTexture", diffuseMap.Location))
                : SurfaceInput.Color(baseColor[0], baseColor[1], baseColor[2], origin);
            s.Metalness = SurfaceInput.Scalar(metallic, origin);
            s.SpecularIor = SurfaceInput.Scalar(k_DefaultIor, origin);
            if (specularMap != null)
            {
                // glossiness = glossinessFactor x texture.a, so roughness = 1 - factor x a, exactly (offset 1, scale -factor).
                var rough = TextureOf(specularMap, ColorSpace.Linear, TextureChannel.Alpha, s);
                s.SpecularRoughness = SurfaceInput.Affine(1, -glossiness, rough,
                    new ValueOrigin("1 - " + (glossiness != 1 ? ext + "glossinessFactor x " : "") + ext + "specularGlossinessTexture.a", specularMap.Location), "exact: texture math nodes");
            }
            else
            {
                s.SpecularRoughness = SurfaceInput.Scalar(1 - glossiness, new ValueOrigin("1 - " + ext + "glossinessFactor", at));
            }
            var lost = new List<string>();
            if (diffuseMap != null) lost.Add("the diffuse map is used as base colour as it is (the conversion's darkening by specular is not applied per pixel)");
            if (specularMap != null) lost.Add("the specular map's colour is dropped (the surface is kept dielectric) and only its glossiness (alpha) is used");
            s.Diagnostics.Add(lost.Count > 0 ? Severity.Approximated : Severity.Info, lost.Count > 0 ? GltfInterpretationCodes.SpecularGlossinessMaps : GltfInterpretationCodes.SpecularGlossiness, at,
                "'" + m.Name + "' uses the archived specular-glossiness model, converted to metallic-roughness" + (lost.Count > 0 ? ": " + string.Join("; ", lost) + "." : "."),
                "metalness " + F(metallic) + ", base colour " + (diffuseMap != null ? "from the diffuse map" : Describe(baseColor)));
        }

        private static void Normal(SourceMaterial m, SurfaceDescription s)
        {
            var normal = m.FindTexture("normalTexture");
            // §3.9.3: tangent-space, +Y up (OpenGL), scale multiplies X and Y.
            if (normal != null)
                s.Normal = new NormalMapInput(TextureOf(normal, ColorSpace.Linear, TextureChannel.Default, s), (float)normal.Strength, NormalConvention.OpenGl, Origin(normal), true);
        }

        /// <summary>§3.9.3 occlusion (R channel): ambient light only, which a path tracer computes; neither target has an input for it.</summary>
        private static void Occlusion(SourceMaterial m, SurfaceDescription s, EffectiveOptions options)
        {
            var occlusion = m.FindTexture("occlusionTexture");
            if (occlusion == null) return;
            var target = options.Target == OctaneTarget.StandardSurface ? "Standard surface" : "Universal material";
            s.Diagnostics.Add(Severity.Info, GltfInterpretationCodes.OcclusionLost, occlusion.Location,
                "occlusionTexture '" + occlusion.PathAsWritten + "' (strength " + F(occlusion.Strength) + ") darkens ambient light only. Neither Octane target (Universal, Standard surface) "
                + "has an ambient-occlusion input, and Octane traces occlusion itself; multiplying the map into the albedo would darken it twice.",
                "not used by the " + target);
        }

        /// <summary>§3.9.3 emissiveFactor (default black) x emissiveTexture (sRGB) x KHR_materials_emissive_strength.</summary>
        private static void Emission(SourceMaterial m, SurfaceDescription s)
        {
            var texture = m.FindTexture("emissiveTexture");
            var factor = Vector(m, s, "emissiveFactor", new[] { 0f, 0f, 0f }, 0, 1);
            var strength = Factor(m, s, "KHR_materials_emissive_strength.emissiveStrength", 1, 0, float.MaxValue);
            if (factor[0] == 0 && factor[1] == 0 && factor[2] == 0)
            {
                if (texture != null)
                    s.Diagnostics.Add(Severity.Info, GltfInterpretationCodes.NoEffect, texture.Location,
                        "emissiveTexture '" + texture.PathAsWritten + "' is multiplied by emissiveFactor, which is black (its default).", "no emission");
                return;
            }
            s.EmissionColor = ColorInput(m, s, "emissiveFactor", factor, texture, ColorSpace.Srgb, false);
            var strengthProperty = m.Find("KHR_materials_emissive_strength.emissiveStrength");
            s.EmissionStrength = SurfaceInput.Scalar(strength, strengthProperty != null ? Origin(strengthProperty) : s.EmissionColor!.Origin);
        }

        /// <summary>
        /// KHR_materials_specular: specularFactor x specularTexture.a weights the dielectric F0, specularColorFactor x
        /// specularColorTexture.rgb (sRGB) tints it, as OpenPBR's specular_weight and specular_color do. A colour above 1
        /// (HDR) raises F0 itself: the weight stays within Octane's 0..1 and the colour's peak is left for
        /// <see cref="SpecularPeak"/> to fold into the IOR once the IOR and transmission are known.
        /// </summary>
        private static float Specular(SourceMaterial m, SurfaceDescription s)
        {
            const string ext = "KHR_materials_specular.";
            if (m.Find("KHR_materials_specular") == null) return 1;
            var weightMap = m.FindTexture(ext + "specularTexture");
            var colorMap = m.FindTexture(ext + "specularColorTexture");
            var color = Vector(m, s, ext + "specularColorFactor", new[] { 1f, 1f, 1f }, 0, float.MaxValue);
            var max = Math.Max(color[0], Math.Max(color[1], color[2]));
            var scale = max > 1 ? max : 1;
            var weight = Factor(m, s, ext + "specularFactor", 1, 0, 1);
            s.SpecularWeight = ScalarInputFrom(weight, weightMap, TextureChannel.Alpha, m.Find(ext + "specularFactor"), ext + "specularFactor", m, s);
            if (colorMap != null || color[0] != scale || color[1] != scale || color[2] != scale)
                s.SpecularColor = ColorInput(m, s, ext + "specularColorFactor", new[] { color[0] / scale, color[1] / scale, color[2] / scale }, colorMap, ColorSpace.Srgb, false);
            return scale;
        }

        /// <summary>
        /// An HDR specularColorFactor multiplies F0 (KHR_materials_specular: F0 = min(F0(ior) x colour, 1)). Octane's specular
        /// weight is a 0..1 amount, so the peak goes into the IOR instead: the IOR whose Fresnel is the raised F0, up to
        /// Octane's highest (8, F0 0.6). A refracting surface keeps its IOR, which also bends its light, and drops the boost.
        /// </summary>
        private static void SpecularPeak(SourceMaterial m, SurfaceDescription s, float peak)
        {
            if (!(peak > 1)) return;
            var at = m.Find("KHR_materials_specular.specularColorFactor")?.Location ?? m.Location;
            if ((s.TransmissionWeight?.ScalarOr(0) ?? 0) > 0 || s.TransmissionWeight?.Texture != null)
            {
                s.Diagnostics.Add(Severity.Approximated, GltfInterpretationCodes.SpecularAboveOne, at,
                    "specularColorFactor peaks at " + F(peak) + " (F0 above the IOR's) on a transmissive surface, whose IOR also refracts.",
                    "kept the IOR; the specular colour's brightness above 1 is not used");
                return;
            }
            var ior = s.SpecularIor?.ScalarOr(k_DefaultIor) ?? k_DefaultIor;
            var f0 = Math.Min(Fresnel.F0FromIor(ior) * peak, 1f);
            var raised = Fresnel.IorFromF0(f0);
            var origin = new ValueOrigin("IOR whose F0 is " + F(f0) + " = F0(ior) x peak " + F(peak) + " of KHR_materials_specular.specularColorFactor", at);
            if (raised > k_MaxOctaneIor)
            {
                s.Diagnostics.Add(Severity.Approximated, GltfInterpretationCodes.SpecularAboveOne, at,
                    "specularColorFactor peaks at " + F(peak) + ", asking for F0 " + F(f0) + "; Octane's highest IOR, " + F(k_MaxOctaneIor) + ", reflects 0.6.",
                    "used IOR " + F(k_MaxOctaneIor));
                raised = k_MaxOctaneIor;
            }
            s.SpecularIor = SurfaceInput.Scalar(raised, origin);
        }

        private static void Ior(SourceMaterial m, SurfaceDescription s)
        {
            var p = m.Find("KHR_materials_ior.ior");
            if (p == null) return;
            var ior = (float)p.Value.Scalar(k_DefaultIor);
            if (ior == 0)
            {
                s.SpecularIor = SurfaceInput.Scalar(k_MaxOctaneIor, Origin(p));
                s.Diagnostics.Add(Severity.Approximated, GltfInterpretationCodes.IorZero, p.Location,
                    "ior 0 asks for a Fresnel term of 1 at every angle (KHR_materials_ior specular-glossiness compatibility mode).",
                    "used Octane's highest IOR, " + F(k_MaxOctaneIor));
                return;
            }
            if (ior < 1)
            {
                s.Diagnostics.Add(Severity.Approximated, GltfInterpretationCodes.OutOfRange, p.Location,
                    "ior " + F(ior) + " is below 1, which KHR_materials_ior does not allow (only 0 or at least 1).", "used 1");
                ior = 1;
            }
            s.SpecularIor = SurfaceInput.Scalar(ior, Origin(p));
        }

        /// <summary>
        /// KHR_materials_transmission: transmissionFactor x transmissionTexture.r of the light is transmitted, tinted by the base
        /// colour; without KHR_materials_volume the surface is thin-walled (KHR_materials_volume README, "thicknessFactor 0").
        /// </summary>
        private static void Transmission(SourceMaterial m, SurfaceDescription s)
        {
            const string ext = "KHR_materials_transmission.";
            if (m.Find("KHR_materials_transmission") == null) return;
            var map = m.FindTexture(ext + "transmissionTexture");
            var factor = Factor(m, s, ext + "transmissionFactor", 0, 0, 1);
            if (factor == 0) { Unused(m, s, ext + "transmissionFactor", map); return; }
            s.TransmissionWeight = ScalarInputFrom(factor, map, TextureChannel.Red, m.Find(ext + "transmissionFactor"), ext + "transmissionFactor", m, s);
            s.ThinWalled = true;
            var tint = s.BaseColor;
            if (tint == null || UniversalWhite(tint)) return;
            if (tint.Texture != null && map != null)
                s.Diagnostics.Add(Severity.Approximated, GltfInterpretationCodes.TransmissionTint, map.Location,
                    "Transmission is tinted by the textured base colour and also has its own map; the tint cannot take both.",
                    "tinted by the base colour, weighted by transmissionFactor " + F(factor) + " only");
            s.TransmissionColor = tint;
        }

        /// <summary>
        /// KHR_materials_volume: attenuationColor is the colour white light turns into after attenuationDistance (metres) inside,
        /// which is exactly Standard Surface's transmission_color at transmission_depth (Beer's law; Universal gets an Absorption
        /// medium from it). Thickness = thicknessFactor x thicknessTexture.g only tells rasterizers how thick the mesh is, and a
        /// thickness of 0 (the default factor, whatever the texture) makes the material thin-walled (the extension's README).
        /// attenuationDistance absent is infinite: no absorption.
        /// </summary>
        private static void Volume(SourceMaterial m, SurfaceDescription s)
        {
            const string ext = "KHR_materials_volume.";
            var volume = m.Find("KHR_materials_volume");
            if (volume == null) return;
            var thicknessMap = m.FindTexture(ext + "thicknessTexture");
            var thickness = Factor(m, s, ext + "thicknessFactor", 0, 0, float.MaxValue);
            var transmissive = s.TransmissionWeight != null || m.Find("KHR_materials_diffuse_transmission") != null;
            if (!transmissive)
            {
                s.Diagnostics.Add(Severity.Info, GltfInterpretationCodes.NoEffect, volume.Location,
                    "KHR_materials_volume has no effect without transmission or diffuse transmission.", "ignored it");
                return;
            }
            if (thickness == 0)
            {
                if (thicknessMap != null) Unused(m, s, ext + "thicknessFactor", thicknessMap);
                var attenuation = m.Find(ext + "attenuationDistance") ?? m.Find(ext + "attenuationColor");
                if (attenuation != null)
                    s.Diagnostics.Add(Severity.Info, GltfInterpretationCodes.NoEffect, attenuation.Location,
                        "The volume's attenuation acts inside a volume, but thicknessFactor " + F(thickness) + " makes the material thin-walled.", "no absorption");
                return;
            }
            s.ThinWalled = false;
            s.Diagnostics.Add(Severity.Info, GltfInterpretationCodes.VolumeThickness, volume.Location,
                ext + "thicknessFactor " + F(thickness) + (thicknessMap != null ? " and " + thicknessMap.Slot : "") + " describe the mesh's thickness for rasterizers.",
                "Octane refracts through the real geometry: used only to make the surface a solid volume (not thin-walled)");
            var distanceProperty = m.Find(ext + "attenuationDistance");
            var color = Vector(m, s, ext + "attenuationColor", new[] { 1f, 1f, 1f }, 0, 1);
            if (distanceProperty == null || (color[0] == 1 && color[1] == 1 && color[2] == 1)) return;
            var distance = (float)distanceProperty.Value.Scalar();
            if (distance <= 0)
            {
                s.Diagnostics.Add(Severity.Approximated, GltfInterpretationCodes.OutOfRange, distanceProperty.Location,
                    "attenuationDistance " + F(distance) + " must be above 0.", "ignored the attenuation");
                return;
            }
            if (s.TransmissionColor != null && !UniversalWhite(s.TransmissionColor))
                s.Diagnostics.Add(Severity.Approximated, GltfInterpretationCodes.TransmissionTint, distanceProperty.Location,
                    "The volume's attenuation colour replaces the base-colour tint of transmitted light.", "transmission colour = attenuationColor at attenuationDistance");
            var colorProperty = m.Find(ext + "attenuationColor")!;
            s.TransmissionColor = SurfaceInput.Color(color[0], color[1], color[2], Origin(colorProperty));
            s.TransmissionDepth = SurfaceInput.Scalar(distance, Origin(distanceProperty));
        }

        /// <summary>
        /// KHR_materials_diffuse_transmission: diffuseTransmissionFactor x map.a of the diffuse light passes through, tinted by
        /// diffuseTransmissionColorFactor x map.rgb (sRGB): OpenPBR's thin-walled subsurface. Inside a volume it is subsurface scattering.
        /// </summary>
        private static void DiffuseTransmission(SourceMaterial m, SurfaceDescription s)
        {
            const string ext = "KHR_materials_diffuse_transmission.";
            var present = m.Find("KHR_materials_diffuse_transmission");
            if (present == null) return;
            var factor = Factor(m, s, ext + "diffuseTransmissionFactor", 0, 0, 1);
            if (factor == 0) { Unused(m, s, ext + "diffuseTransmissionFactor", m.FindTexture(ext + "diffuseTransmissionTexture"), m.FindTexture(ext + "diffuseTransmissionColorTexture")); return; }
            s.SubsurfaceWeight = ScalarInputFrom(factor, m.FindTexture(ext + "diffuseTransmissionTexture"), TextureChannel.Alpha, m.Find(ext + "diffuseTransmissionFactor"), ext + "diffuseTransmissionFactor", m, s);
            var color = Vector(m, s, ext + "diffuseTransmissionColorFactor", new[] { 1f, 1f, 1f }, 0, 1);
            s.SubsurfaceColor = ColorInput(m, s, ext + "diffuseTransmissionColorFactor", color, m.FindTexture(ext + "diffuseTransmissionColorTexture"), ColorSpace.Srgb, true)
                ?? SurfaceInput.Color(1, 1, 1, Origin(present));
            var volume = m.Find("KHR_materials_volume") != null && Factor(m, s, "KHR_materials_volume.thicknessFactor", 0, 0, float.MaxValue) > 0;
            if (!volume)
            {
                if (s.TransmissionWeight == null) s.ThinWalled = true;
                return;
            }
            s.Diagnostics.Add(Severity.Approximated, GltfInterpretationCodes.DiffuseTransmission, present.Location,
                "Diffuse transmission inside a volume scatters light under the surface; glTF gives no scattering radius.", "subsurface with the target's default radius");
        }

        /// <summary>KHR_materials_dispersion stores 20 / Abbe number (V_d); Octane's "Abbe number" dispersion mode takes V_d itself.</summary>
        private static void Dispersion(SourceMaterial m, SurfaceDescription s)
        {
            var p = m.Find("KHR_materials_dispersion.dispersion");
            if (p == null) return;
            var dispersion = Factor(m, s, "KHR_materials_dispersion.dispersion", 0, 0, float.MaxValue);
            if (dispersion == 0) return;
            if (s.TransmissionWeight == null)
            {
                s.Diagnostics.Add(Severity.Info, GltfInterpretationCodes.Dispersion, p.Location,
                    "dispersion " + F(dispersion) + " only affects transmitted light, and the material does not transmit.", "ignored it");
                return;
            }
            var abbe = 20f / dispersion;
            s.TransmissionDispersionAbbe = SurfaceInput.Scalar(abbe, new ValueOrigin("20 / KHR_materials_dispersion.dispersion", p.Location));
            s.Diagnostics.Add(Severity.Info, GltfInterpretationCodes.Dispersion, p.Location,
                "dispersion " + F(dispersion) + " is Abbe number " + F(abbe) + ".", "Octane dispersion in Abbe-number mode");
        }

        /// <summary>
        /// KHR_materials_clearcoat: clearcoatFactor x texture.r, clearcoatRoughnessFactor x texture.g (both default 0), its own
        /// normal map (the geometry normal when absent), IOR fixed at 1.5.
        /// </summary>
        private static void Clearcoat(SourceMaterial m, SurfaceDescription s)
        {
            const string ext = "KHR_materials_clearcoat.";
            var present = m.Find("KHR_materials_clearcoat");
            if (present == null) return;
            var factor = Factor(m, s, ext + "clearcoatFactor", 0, 0, 1);
            if (factor == 0)
            {
                Unused(m, s, ext + "clearcoatFactor", m.FindTexture(ext + "clearcoatTexture"), m.FindTexture(ext + "clearcoatRoughnessTexture"), m.FindTexture(ext + "clearcoatNormalTexture"));
                return;
            }
            s.CoatWeight = ScalarInputFrom(factor, m.FindTexture(ext + "clearcoatTexture"), TextureChannel.Red, m.Find(ext + "clearcoatFactor"), ext + "clearcoatFactor", m, s);
            s.CoatRoughness = ScalarInput(m, s, ext + "clearcoatRoughnessFactor", 0, m.FindTexture(ext + "clearcoatRoughnessTexture"), TextureChannel.Green);
            s.CoatIor = SurfaceInput.Scalar(k_CoatIor, new ValueOrigin("KHR_materials_clearcoat (IOR fixed at 1.5)", present.Location));
            var normal = m.FindTexture(ext + "clearcoatNormalTexture");
            if (normal != null)
                s.CoatNormal = new NormalMapInput(TextureOf(normal, ColorSpace.Linear, TextureChannel.Default, s), (float)normal.Strength, NormalConvention.OpenGl, Origin(normal), true);
        }

        /// <summary>KHR_materials_sheen: sheenColorFactor x texture.rgb (sRGB; default black = no sheen), sheenRoughnessFactor x texture.a.</summary>
        private static void Sheen(SourceMaterial m, SurfaceDescription s)
        {
            const string ext = "KHR_materials_sheen.";
            var present = m.Find("KHR_materials_sheen");
            if (present == null) return;
            var map = m.FindTexture(ext + "sheenColorTexture");
            var color = Vector(m, s, ext + "sheenColorFactor", new[] { 0f, 0f, 0f }, 0, 1);
            if (color[0] == 0 && color[1] == 0 && color[2] == 0) { Unused(m, s, ext + "sheenColorFactor", map, m.FindTexture(ext + "sheenRoughnessTexture")); return; }
            s.SheenWeight = SurfaceInput.Scalar(1, Origin(present));
            s.SheenColor = ColorInput(m, s, ext + "sheenColorFactor", color, map, ColorSpace.Srgb, false);
            s.SheenRoughness = ScalarInput(m, s, ext + "sheenRoughnessFactor", 0, m.FindTexture(ext + "sheenRoughnessTexture"), TextureChannel.Alpha);
        }

        /// <summary>
        /// KHR_materials_anisotropy: strength (x texture.b) and rotation in radians counter-clockwise from the tangent, here as a
        /// fraction of a full turn (SurfaceDescription.SpecularRotation). The texture's red/green direction vectors have no Octane input.
        /// </summary>
        private static void Anisotropy(SourceMaterial m, SurfaceDescription s)
        {
            const string ext = "KHR_materials_anisotropy.";
            var present = m.Find("KHR_materials_anisotropy");
            if (present == null) return;
            var map = m.FindTexture(ext + "anisotropyTexture");
            var strength = Factor(m, s, ext + "anisotropyStrength", 0, 0, 1);
            if (strength == 0) { Unused(m, s, ext + "anisotropyStrength", map); return; }
            // The constant stays explicit even when it is 1: Universal's anisotropy pin takes a constant only and keeps that part.
            var strengthProperty = m.Find(ext + "anisotropyStrength");
            s.SpecularAnisotropy = map != null
                ? SurfaceInput.Product(new[] { strength }, TextureOf(map, ColorSpace.Linear, TextureChannel.Blue, s), new ValueOrigin(ext + "anisotropyStrength x " + map.Slot + ".b", map.Location))
                : SurfaceInput.Scalar(strength, strengthProperty != null ? Origin(strengthProperty) : new ValueOrigin(ext + "anisotropyStrength", present.Location));
            var rotation = m.Find(ext + "anisotropyRotation");
            if (rotation != null)
                s.SpecularRotation = SurfaceInput.Scalar((float)(rotation.Value.Scalar() / (2 * Math.PI)), new ValueOrigin(ext + "anisotropyRotation / 2 pi", rotation.Location));
            if (map != null)
                s.Diagnostics.Add(Severity.Lost, GltfInterpretationCodes.AnisotropyDirection, map.Location,
                    "The anisotropy map's red and green channels hold per-texel direction vectors; Octane's rotation input is one angle.",
                    "used its blue channel as strength only; the direction is anisotropyRotation everywhere");
        }

        /// <summary>
        /// KHR_materials_iridescence -> thin film: thickness = mix(min, max, texture.g) nanometres, or max without a texture; film IOR
        /// iridescenceIor (default 1.3). Octane's film has no weight, so a factor below 1 (or a factor map) is applied fully.
        /// </summary>
        private static void Iridescence(SourceMaterial m, SurfaceDescription s)
        {
            const string ext = "KHR_materials_iridescence.";
            var present = m.Find("KHR_materials_iridescence");
            if (present == null) return;
            var factorMap = m.FindTexture(ext + "iridescenceTexture");
            var factor = Factor(m, s, ext + "iridescenceFactor", 0, 0, 1);
            if (factor == 0) { Unused(m, s, ext + "iridescenceFactor", factorMap, m.FindTexture(ext + "iridescenceThicknessTexture")); return; }
            var min = Factor(m, s, ext + "iridescenceThicknessMinimum", 100, 0, float.MaxValue);
            var max = Factor(m, s, ext + "iridescenceThicknessMaximum", 400, 0, float.MaxValue);
            var thicknessMap = m.FindTexture(ext + "iridescenceThicknessTexture");
            var origin = new ValueOrigin(ext + "iridescenceThicknessMaximum", present.Location);
            s.ThinFilmThickness = thicknessMap != null
                ? SurfaceInput.Product(new[] { max }, TextureOf(thicknessMap, ColorSpace.Linear, TextureChannel.Green, s), new ValueOrigin(ext + "iridescenceThicknessMaximum x " + thicknessMap.Slot + ".g", thicknessMap.Location))
                : SurfaceInput.Scalar(max, origin);
            s.ThinFilmIor = SurfaceInput.Scalar(Factor(m, s, ext + "iridescenceIor", 1.3f, 1, float.MaxValue), new ValueOrigin(ext + "iridescenceIor", present.Location));
            var lost = new List<string>();
            if (factor < 1 || factorMap != null) lost.Add("the film is applied fully (Octane's film has no weight; iridescenceFactor " + F(factor) + (factorMap != null ? " x map" : "") + ")");
            if (thicknessMap != null && min > 0) lost.Add("the thickness map spans 0.." + F(max) + " nm instead of " + F(min) + ".." + F(max) + " nm");
            if (lost.Count > 0)
                s.Diagnostics.Add(Severity.Approximated, GltfInterpretationCodes.Iridescence, present.Location,
                    "Iridescence became a thin film, but " + string.Join(" and ", lost) + ".", "thin film " + F(max) + " nm, IOR " + F(s.ThinFilmIor.ScalarOr(1.3f)));
        }

        /// <summary>
        /// §3.9.4 alpha: OPAQUE ignores alpha; MASK cuts at alphaCutoff (default 0.5); BLEND fades. Alpha is baseColorFactor.a x
        /// baseColorTexture.a (the diffuse factor and map for specular-glossiness).
        /// </summary>
        private static void Alpha(SourceMaterial m, SurfaceDescription s, bool unlit, bool specGloss)
        {
            var modeProperty = m.Find("alphaMode");
            var mode = modeProperty?.Value.Text ?? "OPAQUE";
            var factorName = specGloss ? "KHR_materials_pbrSpecularGlossiness.diffuseFactor" : "pbrMetallicRoughness.baseColorFactor";
            var map = m.FindTexture(specGloss ? "KHR_materials_pbrSpecularGlossiness.diffuseTexture" : "pbrMetallicRoughness.baseColorTexture");
            var alpha = Vector(m, s, factorName, new[] { 1f, 1f, 1f, 1f }, 0, 1)[3];
            if (mode != "OPAQUE" && mode != "MASK" && mode != "BLEND")
            {
                s.Diagnostics.Add(Severity.Approximated, GltfInterpretationCodes.AlphaModeUnknown, modeProperty!.Location,
                    "alphaMode '" + mode + "' is not OPAQUE, MASK or BLEND.", "treated as OPAQUE");
                mode = "OPAQUE";
            }
            if (mode == "OPAQUE")
            {
                if (alpha < 1)
                    s.Diagnostics.Add(Severity.Info, GltfInterpretationCodes.AlphaIgnored, m.Find(factorName)!.Location,
                        "The base colour's alpha is " + F(alpha) + ", but alphaMode OPAQUE ignores alpha (§3.9.4).", "opaque");
                return;
            }
            var factor = m.Find(factorName);
            if (map != null)
                s.Opacity = SurfaceInput.Product(new[] { alpha }, TextureOf(map, ColorSpace.Linear, TextureChannel.Alpha, s),
                    new ValueOrigin((alpha == 1 ? "" : factorName + ".a x ") + map.Slot + ".a", map.Location));
            else if (alpha < 1)
                s.Opacity = SurfaceInput.Scalar(alpha, new ValueOrigin(factorName + ".a", factor!.Location));
            if (mode != "MASK") return;
            s.OpacityCutoff = Factor(m, s, "alphaCutoff", 0.5f, 0, float.MaxValue);
            s.Opacity ??= SurfaceInput.Scalar(1, new ValueOrigin("alphaMode MASK", modeProperty!.Location));
        }

        private static void Variants(SourceMaterial m, SurfaceDescription s)
        {
            var variants = m.Find("KHR_materials_variants");
            if (variants == null) return;
            s.Diagnostics.Add(Severity.Info, GltfInterpretationCodes.Variant, variants.Location,
                "'" + m.Name + "' is the material of variant" + (variants.Value.Text!.Contains(",") ? "s " : " ") + variants.Value.Text + " (KHR_materials_variants).",
                "converted like every other material; the variant mapping itself belongs to the meshes");
        }

        /// <summary>Extensions the specification forbids beside unlit or specular-glossiness are ignored, as a conforming viewer does.</summary>
        private static void Excluded(SourceMaterial m, SurfaceDescription s, bool unlit, bool specGloss)
        {
            if (!unlit && !specGloss) return;
            var owner = unlit ? "KHR_materials_unlit" : "KHR_materials_pbrSpecularGlossiness";
            var ignored = new List<string>();
            foreach (var p in m.Properties)
                if (p.Name.StartsWith("KHR_materials_", StringComparison.Ordinal) && p.Name.IndexOf('.') < 0 && p.Name != owner && p.Name != "KHR_materials_variants"
                    && !(specGloss && p.Name == "KHR_materials_emissive_strength") && !(unlit && p.Name == "KHR_materials_pbrSpecularGlossiness"))
                    ignored.Add(p.Name);
            if (ignored.Count == 0) return;
            s.Diagnostics.Add(Severity.Approximated, GltfInterpretationCodes.ExtensionExcluded, m.Find(owner)!.Location,
                string.Join(", ", ignored) + " must not be used with " + owner + " (the extensions' Exclusions sections).", "ignored " + (ignored.Count > 1 ? "them" : "it"));
        }

        /// <summary>Maps multiplied by a factor that is 0 (the extensions' defaults) change nothing; saying so keeps the report complete.</summary>
        private static void Unused(SourceMaterial m, SurfaceDescription s, string factorName, params SourceTexture?[] maps)
        {
            foreach (var map in maps)
                if (map != null)
                    s.Diagnostics.Add(Severity.Info, GltfInterpretationCodes.NoEffect, map.Location,
                        map.Slot + " '" + map.PathAsWritten + "' is multiplied by " + factorName + ", which is 0" + (m.Find(factorName) == null ? " (its default)." : "."), "not used");
        }

        // ---- values, textures and their origins ----

        /// <summary>
        /// factor [x texture.channel] for a scalar channel; <paramref name="fallback"/> is glTF's default factor. The factor stays
        /// beside the texture even when it is 1 (which adds no node), so a texture that cannot be found leaves the factor it
        /// multiplies, not Octane's default: every glTF texture scales its factor (§3.9.2: "the factor ... multiplied by the texture").
        /// </summary>
        private static SurfaceInput ScalarInput(SourceMaterial m, SurfaceDescription s, string factorName, float fallback, SourceTexture? map, TextureChannel channel)
            => ScalarInputFrom(Factor(m, s, factorName, fallback, 0, 1), map, channel, m.Find(factorName), factorName, m, s);

        private static SurfaceInput ScalarInputFrom(float factor, SourceTexture? map, TextureChannel channel, SourceProperty? property, string factorName, SourceMaterial m, SurfaceDescription s)
        {
            var origin = property != null ? Origin(property) : new ValueOrigin(factorName + " (default " + F(factor) + ")", m.Location);
            if (map == null) return SurfaceInput.Scalar(factor, origin);
            var texture = TextureOf(map, ColorSpace.Linear, channel, s);
            var name = map.Slot + "." + channel.ToString().Substring(0, 1).ToLowerInvariant();
            var mapOrigin = new ValueOrigin(property != null ? factorName + " x " + name : name, map.Location);
            return SurfaceInput.Product(new[] { factor }, texture, mapOrigin);
        }

        /// <summary>factor.rgb [x texture.rgb]; null when the factor is white and there is no map and <paramref name="nullWhenDefault"/>.</summary>
        private static SurfaceInput? ColorInput(SourceMaterial m, SurfaceDescription s, string factorName, float[] factor, SourceTexture? map, ColorSpace space, bool nullWhenDefault)
        {
            var property = m.Find(factorName);
            var white = factor[0] == 1 && factor[1] == 1 && factor[2] == 1;
            if (map == null)
            {
                if (white && nullWhenDefault) return null;
                return SurfaceInput.Color(factor[0], factor[1], factor[2], property != null ? Origin(property) : new ValueOrigin(factorName + " (default)", m.Location));
            }
            return SurfaceInput.Product(new[] { factor[0], factor[1], factor[2] }, TextureOf(map, space, TextureChannel.Default, s),
                new ValueOrigin(property == null ? map.Slot : factorName + " x " + map.Slot, map.Location));
        }


        /// <summary>
        /// SourceTexture -> TextureReference: the file, the channel the specification assigns, texCoord (UV set), KHR_texture_transform
        /// converted to V-up UVs, and the sampler's wrap modes per axis.
        /// </summary>
        private static TextureReference TextureOf(SourceTexture t, ColorSpace space, TextureChannel channel, SurfaceDescription s)
        {
            var reference = new TextureReference(t.ResolvedPath ?? t.PathAsWritten, space, channel)
            {
                PathAsWritten = t.PathAsWritten,
                IsMissing = t.ResolvedPath == null,
                UvSet = t.UvSet,
                WrapU = Wrap(OptionOf(t, "wrapS")),
                WrapV = Wrap(OptionOf(t, "wrapT")),
            };
            if (OptionOf(t, "KHR_texture_transform") != null)
                reference.Transform = GltfTextureTransform.ToUvTransform(At(t.UvOffset, 0, 0), At(t.UvOffset, 1, 0), t.UvRotation, At(t.UvScale, 0, 1), At(t.UvScale, 1, 1));
            if (t.UvSet > 2)
            {
                s.Diagnostics.Add(Severity.Approximated, GltfInterpretationCodes.UvSetLimited, t.Location,
                    t.Slot + " uses texCoord " + t.UvSet + "; Octane meshes carry UV sets 1 to 3 (texCoord 0 to 2).", "used UV set 1 (texCoord 0)");
                reference.UvSet = 0;
            }
            return reference;
        }

        /// <summary>glTF 2.0 §5.26 sampler wrapS/wrapT; REPEAT when absent.</summary>
        private static TextureWrap Wrap(string? value)
        {
            if (value == null || !int.TryParse(value, NumberStyles.Integer, CultureInfo.InvariantCulture, out var mode)) return TextureWrap.Repeat;
            return mode == GltfWrap.ClampToEdge ? TextureWrap.Clamp : mode == GltfWrap.MirroredRepeat ? TextureWrap.Mirror : TextureWrap.Repeat;
        }

        private static string? OptionOf(SourceTexture t, string name)
        {
            foreach (var option in t.Options)
                if (option.Key == name) return option.Value;
            return null;
        }

        /// <summary>A scalar factor, glTF's default when absent, clamped into the specification's range with a diagnostic.</summary>
        private static float Factor(SourceMaterial m, SurfaceDescription s, string name, float fallback, float min, float max)
        {
            var p = m.Find(name);
            if (p == null || !p.Value.IsNumeric) return fallback;
            var value = (float)p.Value.Scalar(fallback);
            if (value >= min && value <= max) return value;
            var clamped = value < min ? min : max;
            s.Diagnostics.Add(Severity.Approximated, GltfInterpretationCodes.OutOfRange, p.Location,
                name + " " + F(value) + " is outside " + F(min) + ".." + (max == float.MaxValue ? "inf" : F(max)) + ".", "used " + F(clamped));
            return clamped;
        }

        /// <summary>A 3- or 4-component factor, glTF's default when absent, each component clamped into range with one diagnostic.</summary>
        private static float[] Vector(SourceMaterial m, SurfaceDescription s, string name, float[] fallback, float min, float max)
        {
            var p = m.Find(name);
            var numbers = p?.Value.Numbers;
            if (p == null || numbers == null || numbers.Length != fallback.Length) return (float[])fallback.Clone();
            var result = new float[numbers.Length];
            var clamped = false;
            for (var i = 0; i < result.Length; i++)
            {
                var v = (float)numbers[i];
                result[i] = v < min ? min : v > max ? max : v;
                clamped |= result[i] != v;
            }
            if (clamped && !Reported(s, GltfInterpretationCodes.OutOfRange, p.Location))
                s.Diagnostics.Add(Severity.Approximated, GltfInterpretationCodes.OutOfRange, p.Location,
                    name + " " + p.Value + " has components outside " + F(min) + ".." + (max == float.MaxValue ? "inf" : F(max)) + ".", "clamped to " + Describe(result));
            return result;
        }

        /// <summary>A factor read twice (base colour for colour and for alpha) is reported once.</summary>
        private static bool Reported(SurfaceDescription s, string code, SourceLocation location)
        {
            foreach (var d in s.Diagnostics)
                if (d.Code == code && d.Location == location) return true;
            return false;
        }

        /// <summary>True for a constant white colour (no tint).</summary>
        private static bool UniversalWhite(SurfaceInput input)
        {
            if (input.Texture != null || input.Constant == null) return false;
            foreach (var c in input.Constant)
                if (c != 1) return false;
            return true;
        }

        private static double At(double[] values, int index, double fallback)
            => values != null && values.Length > index && !double.IsNaN(values[index]) ? values[index] : fallback;

        private static ValueOrigin Origin(SourceProperty p) => new ValueOrigin(p.Name, p.Location);
        private static ValueOrigin Origin(SourceTexture t) => new ValueOrigin(t.Slot, t.Location);
        private static string F(double v) => v.ToString("0.####", CultureInfo.InvariantCulture);
        private static string Describe(float[] c) => F(c[0]) + " " + F(c[1]) + " " + F(c[2]);
    }
}

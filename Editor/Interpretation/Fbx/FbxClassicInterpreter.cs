using System;
using MaterialConverter.Model;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Options;
using MaterialConverter.Model.Source;
using MaterialConverter.Model.Surface;

namespace MaterialConverter.Interpretation.Fbx
{
    /// <summary>
    /// FBX SDK Lambert and Phong (and Blender's Principled BSDF written as Phong) -> SurfaceDescription. The formulas
    /// are Unity's FBX preprocessors' and Blender's importer's (anchors-mission.md §1.4, §2.1), the inverse of Blender's
    /// exporter where Blender wrote the file (export_fbx_bin.py). Texture slots are the connection property names,
    /// with Blender's 3ds Max aliases (import_fbx.py: texmap_diffuse, texmap_bump, texmap_reflection).
    /// </summary>
    internal static class FbxClassicInterpreter
    {
        /// <summary>The FBX SDK's and Blender's template value for an absent Shininess (DiffuseColor: <see cref="FbxInterpreter.DefaultDiffuse"/>).</summary>
        private const double k_DefaultShininess = 20;

        public static void Interpret(FbxMaterialView v, FbxFlavour flavour, EffectiveOptions options)
        {
            var lambert = flavour == FbxFlavour.Lambert;
            BaseColor(v);
            if (lambert)
            {
                v.Surface.SpecularWeight = SurfaceInput.Scalar(0, new ValueOrigin("ShadingModel lambert (no highlight)", v.Material.Location));
                v.Surface.Interpretation = "Empirical";
            }
            else
            {
                Specular(v);
                Roughness(v, options);
            }
            Metalness(v, options, lambert);
            Opacity(v);
            Emission(v);
            NormalAndBump(v);
            Displacement(v);
            Ambient(v);
        }

        /// <summary>DiffuseColor (or its map, which replaces it) x DiffuseFactor: Unity's HDRP and built-in rule; the factor map is a base weight.</summary>
        private static void BaseColor(FbxMaterialView v)
        {
            var s = v.Surface;
            var colorProp = v.Prop("DiffuseColor") ?? v.Prop("Diffuse");
            var color = colorProp != null ? v.Color(colorProp.Name) : null;
            var factorProp = v.Prop("DiffuseFactor");
            var factor = v.Scalar("DiffuseFactor") ?? 1f;
            var map = v.Map("DiffuseColor") ?? v.Map("3dsMax|maps|texmap_diffuse") ?? v.Map("Diffuse");
            if (map != null)
            {
                var texture = v.Reference(map, ColorSpace.Srgb);
                s.BaseColor = factor == 1
                    ? SurfaceInput.FromTexture(texture, FbxMaterialView.Origin(map))
                    : SurfaceInput.Product(new[] { factor, factor, factor }, texture, new ValueOrigin(map.Slot + " x DiffuseFactor", map.Location));
            }
            else if (color != null)
            {
                s.BaseColor = SurfaceInput.Color(color[0] * factor, color[1] * factor, color[2] * factor,
                    new ValueOrigin(colorProp!.Name + (factor != 1 ? " x DiffuseFactor " + FbxMaterialView.Format(factor) : "") + (colorProp.IsDefault ? " (template default)" : ""), colorProp.Location));
            }
            else
            {
                s.BaseColor = SurfaceInput.Color(FbxInterpreter.DefaultDiffuse * factor, FbxInterpreter.DefaultDiffuse * factor, FbxInterpreter.DefaultDiffuse * factor, new ValueOrigin("default (no DiffuseColor)", v.Material.Location));
            }
            var factorMap = v.Map("DiffuseFactor");
            if (factorMap != null)
                s.BaseWeight = SurfaceInput.FromTexture(v.Reference(factorMap, ColorSpace.Linear), FbxMaterialView.Origin(factorMap));
            else if (factorProp != null && map == null && color == null)
                s.BaseWeight = SurfaceInput.Scalar(FbxMaterialView.Clamp(factor, 0, 1), v.Origin(factorProp));
        }

        /// <summary>
        /// Blender (Principled): specular weight = 4 x SpecularFactor (its exporter writes specular / 2; Octane specular 1 is
        /// Principled 0.5), SpecularColor is the base colour and not a tint. Others: SpecularColor x SpecularFactor is a Phong
        /// specular; as for MTL Ks, a mean of 0.5 and above is the full dielectric reflection and the hue is a tint.
        /// </summary>
        private static void Specular(FbxMaterialView v)
        {
            var s = v.Surface;
            var factorProp = v.Prop("SpecularFactor");
            var factor = v.Scalar("SpecularFactor") ?? 1f;
            var colorMap = v.Map("SpecularColor");
            var factorMap = v.Map("SpecularFactor");
            if (v.Exporter.IsBlenderPrincipled)
            {
                // Octane specular = 2 x Principled specular (OTOY's converter, bsdf_principled.py); Blender writes specular / 2.
                var origin = new ValueOrigin("SpecularFactor x 4 (Blender writes Principled specular / 2)", factorProp?.Location ?? v.Material.Location);
                var map = factorMap ?? colorMap;
                if (map != null)
                    s.SpecularWeight = SurfaceInput.Product(new[] { FbxMaterialView.Clamp(4 * factor, 0, 1) }, v.Reference(map, ColorSpace.Linear), new ValueOrigin(map.Slot + " x 4 SpecularFactor", map.Location));
                else
                    DielectricReflectance.Apply(s, 4 * factor * Fresnel.F0FromIor(1.5f), origin);
                return;
            }

            var colorProp = v.Prop("SpecularColor") ?? v.Prop("Specular");
            var color = colorProp != null ? v.Color(colorProp.Name) : null;
            if (colorProp != null && color == null)
                v.Diagnostics.Add(Severity.Lost, FbxInterpretationCodes.ParameterLost, colorProp.Location,
                    colorProp.Name + " is not a colour (" + colorProp.Value + ").", "used the FBX default specular colour 0.2");
            if (color == null)
            {
                color = new[] { 0.2f, 0.2f, 0.2f };
                colorProp = null;
            }
            var intensity = v.Exporter.IsBlenderInternal ? 2 * factor : factor;
            var mean = FbxMaterialView.Mean(color) * intensity;
            var w = FbxMaterialView.Clamp(2 * mean, 0, 1);
            var how = (colorProp?.Name ?? "default SpecularColor 0.2") + " x SpecularFactor" + (v.Exporter.IsBlenderInternal ? " x 2 (Blender Internal intensity)" : "");
            var specOrigin = new ValueOrigin(how, colorProp?.Location ?? factorProp?.Location ?? v.Material.Location);
            var texture = colorMap ?? factorMap;
            if (colorMap != null && factorMap != null)
                v.Diagnostics.Add(Severity.Lost, FbxInterpretationCodes.TextureUnused, factorMap.Location,
                    "Both SpecularColor and SpecularFactor have maps; one image drives the specular weight.", "used SpecularColor's; " + factorMap.Slot + " '" + factorMap.PathAsWritten + "' is not converted");
            if (texture != null)
            {
                s.SpecularWeight = SurfaceInput.Product(new[] { colorMap != null ? FbxMaterialView.Clamp(2 * intensity, 0, 1) : w }, v.Reference(texture, ColorSpace.Linear),
                    new ValueOrigin(texture.Slot + " as specular weight", texture.Location));
                v.Diagnostics.Add(Severity.Approximated, FbxInterpretationCodes.MapApproximated, texture.Location,
                    texture.Slot + " '" + texture.PathAsWritten + "' is a Phong specular " + (colorMap != null ? "colour" : "level") + " map.", "used it as the specular weight");
            }
            else
            {
                s.SpecularWeight = SurfaceInput.Scalar(w, specOrigin);
            }
            var max = Math.Max(color[0], Math.Max(color[1], color[2]));
            if (max > 0 && w > 0 && (color[0] != color[1] || color[1] != color[2]))
            {
                s.SpecularColor = SurfaceInput.Color(color[0] / max, color[1] / max, color[2] / max, specOrigin);
                v.Diagnostics.Add(Severity.Info, FbxInterpretationCodes.SpecularTint, colorProp!.Location,
                    colorProp.Name + " " + FbxMaterialView.Format(color) + " is tinted.", "specular colour " + FbxMaterialView.Format(s.SpecularColor.Constant!) + " (kept by the Standard surface target only)");
            }
        }

        /// <summary>
        /// The Phong exponent (ShininessExponent when stated, else Shininess) through the empirical-vs-PBR rule: Blender's
        /// Principled exporter wrote (10 (1 - r))^2 and is inverted exactly; Blender Internal wrote (hardness - 1) / 5.1, a true
        /// Blinn-Phong hardness; any other exporter's exponent goes through the options' curve.
        /// </summary>
        private static void Roughness(FbxMaterialView v, EffectiveOptions options)
        {
            var s = v.Surface;
            var exponent = v.Stated("ShininessExponent") ?? v.Stated("Shininess") ?? v.Prop("ShininessExponent") ?? v.Prop("Shininess");
            var decision = RoughnessDecision.Decide(options, v.Exporter.Encoding, v.Exporter.Name, out var fallback);
            s.Interpretation = decision.Interpretation;
            s.RoughnessCurve = decision.CurveName;
            var location = exponent?.Location ?? v.Material.Location;
            if (fallback != null) v.Diagnostics.Add(Severity.Approximated, FbxInterpretationCodes.InterpretationAssumed, location, fallback, null);
            else v.Diagnostics.Add(Severity.Info, FbxInterpretationCodes.InterpretationChosen, location,
                (exponent?.Name ?? "The Phong exponent") + " read as " + decision.Interpretation.ToLowerInvariant() + " data: " + decision.Reason + ".", "roughness by " + decision.CurveName);
            if (options.RoughnessCurve == RoughnessCurveKind.Custom && RoughnessCurves.CheckCustom(options.CustomCurve) is string problem)
                v.Diagnostics.Add(Severity.Error, FbxInterpretationCodes.CustomCurveUnusable, location, "The custom roughness curve cannot be used: " + problem + ".", "used the Physical curve");

            var value = exponent != null && exponent.Value.IsNumeric ? exponent.Value.Scalar() : double.NaN;
            if (exponent == null)
            {
                value = k_DefaultShininess;
            }
            else if (double.IsNaN(value) || double.IsInfinity(value) || value < 0)
            {
                v.Diagnostics.Add(Severity.Approximated, FbxInterpretationCodes.ExponentInvalid, location, exponent.Name + " is " + exponent.Value + ".", "used 0 (fully rough)");
                value = 0;
            }
            var hardness = v.Exporter.IsBlenderInternal && !decision.IsPbr;
            var used = hardness ? value * 5.1 + 1 : value;
            var roughness = FbxMaterialView.Clamp((float)decision.ToRoughness(used), 0, 1);
            var how = (exponent?.Name ?? "default exponent 20") + (hardness ? " " + FbxMaterialView.Format(value) + " = hardness " + FbxMaterialView.Format(used) : "") + " via " + decision.CurveName;
            s.SpecularRoughness = SurfaceInput.Scalar(roughness, new ValueOrigin(how, location));

            var map = v.Map("ShininessExponent") ?? v.Map("Shininess");
            if (map == null) return;
            var texture = v.Reference(map, ColorSpace.Linear);
            if (v.Exporter.IsBlenderPrincipled)
            {
                // Blender's exporter puts its roughness texture on ShininessExponent, and its importer reads it back as roughness.
                s.SpecularRoughness = SurfaceInput.FromTexture(texture, FbxMaterialView.Origin(map));
                return;
            }
            texture.Invert = !texture.Invert;
            s.SpecularRoughness = SurfaceInput.Product(new[] { 1f }, texture, new ValueOrigin(map.Slot + " (inverted)", map.Location));
            v.Diagnostics.Add(Severity.Approximated, FbxInterpretationCodes.MapApproximated, map.Location,
                map.Slot + " '" + map.PathAsWritten + "' scales the Phong exponent, and no node can apply the roughness curve per pixel.", "used the inverted map as roughness");
        }

        /// <summary>
        /// ReflectionFactor is never trusted alone: Blender writes it as metallic (and its template has 1 with a black colour),
        /// other tools as a mirror amount. Elsewhere metalness needs strong evidence, as in the MTL interpreter: a bright,
        /// coloured specular over a near-black diffuse.
        /// </summary>
        private static void Metalness(FbxMaterialView v, EffectiveOptions options, bool lambert)
        {
            var s = v.Surface;
            var factor = v.Prop("ReflectionFactor");
            var map = v.Map("ReflectionFactor") ?? v.Map("ReflectionColor") ?? v.Map("3dsMax|maps|texmap_reflection") ?? v.Map("Reflection");
            if (v.Exporter.IsBlenderPrincipled)
            {
                if (map != null)
                    s.Metalness = SurfaceInput.FromTexture(v.Reference(map, ColorSpace.Linear), FbxMaterialView.Origin(map));
                else if (factor != null)
                    s.Metalness = SurfaceInput.Scalar(FbxMaterialView.Clamp((float)factor.Value.Scalar(), 0, 1), v.Origin(factor));
                if (s.Metalness != null)
                    v.Diagnostics.Add(Severity.Info, FbxInterpretationCodes.MetallicInferred, map?.Location ?? factor!.Location,
                        "Blender's exporter writes metallic as ReflectionFactor.", "metalness " + (map != null ? "from the map" : FbxMaterialView.Format(s.Metalness.ScalarOr(0))));
                return;
            }

            var color = v.Color("ReflectionColor") ?? v.Color("Reflection");
            var amount = (float)(factor?.Value.Scalar() ?? 0);
            if (map != null)
                v.Diagnostics.Add(Severity.Info, FbxInterpretationCodes.ReflectionLost, map.Location,
                    map.Slot + " '" + map.PathAsWritten + "' is a reflection map; Octane traces reflections.", "not used");
            else if (color != null && amount > 0 && !FbxMaterialView.IsZero(color))
                v.Diagnostics.Add(Severity.Info, FbxInterpretationCodes.ReflectionNotMetalness, factor!.Location,
                    "ReflectionColor " + FbxMaterialView.Format(color) + " x ReflectionFactor " + FbxMaterialView.Format(amount) + " is a mirror term, not metalness.", "not used; Octane traces reflections");

            if (!options.InferMetallic || lambert || v.Map("DiffuseColor") != null) return;
            var spec = v.Color("SpecularColor");
            var specFactor = v.Scalar("SpecularFactor") ?? 1f;
            var diffuse = v.Color("DiffuseColor") ?? new[] { FbxInterpreter.DefaultDiffuse, FbxInterpreter.DefaultDiffuse, FbxInterpreter.DefaultDiffuse };
            if (spec == null) return;
            var scaled = new[] { spec[0] * specFactor, spec[1] * specFactor, spec[2] * specFactor };
            var max = Math.Max(scaled[0], Math.Max(scaled[1], scaled[2]));
            var min = Math.Min(scaled[0], Math.Min(scaled[1], scaled[2]));
            var saturation = max > 0 ? (max - min) / max : 0;
            if (max < 0.5f || saturation < 0.2f || Math.Max(diffuse[0], Math.Max(diffuse[1], diffuse[2])) > 0.1f) return;
            var location = v.LocationOf("SpecularColor");
            s.Metalness = SurfaceInput.Scalar(1, new ValueOrigin("coloured SpecularColor over black DiffuseColor", location));
            s.BaseColor = SurfaceInput.Color(Math.Min(1, scaled[0]), Math.Min(1, scaled[1]), Math.Min(1, scaled[2]), new ValueOrigin("SpecularColor x SpecularFactor", location), "metal colour from the specular colour");
            v.Diagnostics.Add(Severity.Approximated, FbxInterpretationCodes.MetallicGuessed, location,
                "SpecularColor " + FbxMaterialView.Format(scaled) + " is bright and coloured over a near-black DiffuseColor: a Phong-era metal.",
                "metalness 1 with base colour from the specular colour (turn metallic inference off to keep it dielectric)");
        }

        /// <summary>
        /// Unity's rule (anchors-mission.md §1.4): Opacity when the material states it; else 1 - TransparencyFactor, where a
        /// factor of exactly 1 means opaque; then 1 - TransparentColor.x. Maya writes the transparency as a colour with factor 1,
        /// 3ds Max a white colour with the amount in the factor, Blender 1 - alpha; a disagreement is reported, and a value that
        /// would make the surface invisible is taken as the other convention.
        /// </summary>
        private static void Opacity(FbxMaterialView v)
        {
            var s = v.Surface;
            var colorMap = v.Map("TransparentColor") ?? v.Map("Transparent");
            var factorMap = v.Map("TransparencyFactor");
            var map = factorMap ?? colorMap;
            if (map != null)
            {
                // Blender writes its alpha texture on TransparencyFactor and reads both slots back as alpha; Maya's transparency
                // colour is white where clear; 3ds Max exports its Opacity map (white = opaque) to TransparentColor.
                var invert = v.Exporter.IsMaya && !v.Exporter.IsBlender;
                var texture = v.Reference(map, ColorSpace.Linear, TextureChannel.Luminance);
                if (invert) texture.Invert = !texture.Invert;
                s.Opacity = SurfaceInput.FromTexture(texture, new ValueOrigin(map.Slot + (invert ? " (inverted)" : ""), map.Location));
                v.Diagnostics.Add(Severity.Info, FbxInterpretationCodes.TransparencyConvention, map.Location,
                    map.Slot + " '" + map.PathAsWritten + "' drives transparency; " + (invert
                        ? "Maya writes transparency (white = clear)."
                        : v.Exporter.IsBlender ? "Blender writes its alpha texture there." : "3ds Max and most exporters write an opacity map (white = opaque) there."),
                    invert ? "used the inverted map as opacity" : "used the map as opacity");
                if (colorMap != null && factorMap != null && colorMap.PathAsWritten != factorMap.PathAsWritten)
                    v.Diagnostics.Add(Severity.Lost, FbxInterpretationCodes.TextureUnused, colorMap.Location,
                        "Both TransparentColor and TransparencyFactor have maps.", "used TransparencyFactor's");
                return;
            }

            var stated = v.Stated("Opacity");
            var factor = v.Prop("TransparencyFactor");
            var color = v.Prop("TransparentColor") ?? v.Prop("Transparent");
            var unity = UnityOpacity(factor, color, out var unityOrigin);
            float opacity;
            ValueOrigin origin;
            if (stated != null && stated.Value.IsNumeric)
            {
                opacity = FbxMaterialView.Clamp((float)stated.Value.Scalar(), 0, 1);
                origin = v.Origin(stated);
                if (Math.Abs(unity - opacity) > 0.01)
                    v.Diagnostics.Add(Severity.Info, FbxInterpretationCodes.TransparencyConvention, stated.Location,
                        "Opacity " + FbxMaterialView.Format(opacity) + " disagrees with " + unityOrigin + " (" + FbxMaterialView.Format(unity) + ") read by Unity's rule; "
                        + (v.Exporter.IsMaya ? "Maya writes the transparency colour with TransparencyFactor 1" : "the exporter's convention differs") + ".",
                        "used the stated Opacity");
            }
            else
            {
                opacity = unity;
                origin = new ValueOrigin(unityOrigin, (factor ?? color)?.Location ?? v.Material.Location);
            }
            if (opacity <= 0)
            {
                v.Diagnostics.Add(Severity.Approximated, FbxInterpretationCodes.InvisibleKeptOpaque, origin.Location,
                    origin.Source + " would make '" + v.Material.Name + "' invisible; the exporter likely means the inverse.", "kept the material opaque");
                return;
            }
            if (opacity < 1) s.Opacity = SurfaceInput.Scalar(opacity, origin);
        }

        private static float UnityOpacity(SourceProperty? factor, SourceProperty? color, out string origin)
        {
            origin = "no transparency values";
            var opacity = 1f;
            if (factor != null && factor.Value.IsNumeric)
            {
                var f = factor.Value.Scalar();
                opacity = f == 1 ? 1f : FbxMaterialView.Clamp((float)(1 - f), 0, 1);
                origin = "1 - TransparencyFactor" + (f == 1 ? " (exactly 1 reads as opaque)" : "");
            }
            if (opacity == 1 && color != null && color.Value.IsNumeric)
            {
                var x = color.Value.Scalar();
                opacity = x == 1 ? 1f : FbxMaterialView.Clamp((float)(1 - x), 0, 1);
                origin = "1 - TransparentColor.x" + (x == 1 ? " (exactly 1 reads as opaque)" : "");
            }
            return opacity;
        }

        /// <summary>EmissiveColor (or its map) x EmissiveFactor; a factor of 0 switches emission off (Unity, Blender).</summary>
        private static void Emission(FbxMaterialView v)
        {
            var s = v.Surface;
            var colorProp = v.Prop("EmissiveColor") ?? v.Prop("Emissive");
            var color = colorProp != null ? v.Color(colorProp.Name) : null;
            var factorProp = v.Prop("EmissiveFactor");
            var factor = v.Scalar("EmissiveFactor") ?? 1f;
            var map = v.Map("EmissiveColor") ?? v.Map("Emissive");
            var factorMap = v.Map("EmissiveFactor");
            if (factor <= 0 && factorMap == null)
            {
                if (map != null)
                    v.Diagnostics.Add(Severity.Info, FbxInterpretationCodes.MapSwitchedOff, map.Location,
                        map.Slot + " '" + map.PathAsWritten + "' is connected but EmissiveFactor is 0.", "no emission, as in Unity and Blender");
                return;
            }
            var strengthOrigin = factorProp != null ? v.Origin(factorProp) : new ValueOrigin("default EmissiveFactor 1", v.Material.Location);
            if (map != null)
            {
                s.EmissionColor = SurfaceInput.FromTexture(v.Reference(map, ColorSpace.Srgb), FbxMaterialView.Origin(map));
            }
            else if (factorMap != null)
            {
                var tint = color != null && !FbxMaterialView.IsZero(color) ? color : new[] { 1f, 1f, 1f };
                s.EmissionColor = SurfaceInput.Product(tint, v.Reference(factorMap, ColorSpace.Linear), new ValueOrigin((colorProp?.Name ?? "white") + " x " + factorMap.Slot, factorMap.Location));
                v.Diagnostics.Add(Severity.Approximated, FbxInterpretationCodes.MapApproximated, factorMap.Location,
                    "EmissiveFactor is driven by '" + factorMap.PathAsWritten + "'.", "multiplied the emission colour by the map");
            }
            else if (color != null && !FbxMaterialView.IsZero(color))
            {
                s.EmissionColor = SurfaceInput.Color(color[0], color[1], color[2], v.Origin(colorProp!));
            }
            if (s.EmissionColor != null) s.EmissionStrength = SurfaceInput.Scalar(factorMap != null && factor <= 0 ? 1 : factor, strengthOrigin);
        }

        /// <summary>
        /// NormalMap is a tangent-space normal map with BumpFactor as strength (Unity, Blender); Bump is a height map for bump,
        /// unless its file is named like a normal map. Both kept apart, unlike Unity which puts either in one normal slot.
        /// </summary>
        private static void NormalAndBump(FbxMaterialView v)
        {
            var s = v.Surface;
            var factor = v.Scalar("BumpFactor") ?? 1f;
            var normal = v.Map("NormalMap");
            if (normal != null)
                s.Normal = new NormalMapInput(v.Reference(normal, ColorSpace.Linear), factor, NormalConvention.OpenGl, FbxMaterialView.Origin(normal));
            var bump = v.Map("Bump") ?? v.Map("3dsMax|maps|texmap_bump");
            if (bump != null) v.BumpOrNormal(bump, factor, HeightScales.Bump * factor, "BumpFactor " + FbxMaterialView.Format(factor));
        }

        private static void Displacement(FbxMaterialView v)
        {
            var map = v.Map("DisplacementColor") ?? v.Map("Displacement");
            if (map != null)
            {
                var factor = v.Scalar("DisplacementFactor") ?? 1f;
                var amount = HeightScales.Displacement * factor;
                v.Surface.Displacement = new DisplacementInput(v.Reference(map, ColorSpace.Linear), amount, 0, new ValueOrigin(map.Slot + " x DisplacementFactor", map.Location));
                v.Diagnostics.Add(Severity.Approximated, FbxInterpretationCodes.DisplacementScaleAssumed, map.Location,
                    "DisplacementFactor " + FbxMaterialView.Format(factor) + " has no unit in FBX.", "used " + FbxMaterialView.Format(amount) + " m (Octane's default amount x the factor), mid level 0");
            }
            var vector = v.Map("VectorDisplacementColor");
            if (vector != null)
                v.Diagnostics.Add(Severity.Lost, FbxInterpretationCodes.ParameterLost, vector.Location,
                    "VectorDisplacementColor '" + vector.PathAsWritten + "' is a vector displacement map.", "not converted; Universal displaces along the normal only");
        }

        private static void Ambient(FbxMaterialView v)
        {
            var color = v.Color("AmbientColor") ?? v.Color("Ambient");
            var factor = v.Scalar("AmbientFactor") ?? 1f;
            var prop = v.Stated("AmbientColor") ?? v.Stated("Ambient");
            var chosen = color != null && !AmbientTerm.IsDefault(color, v.Color("DiffuseColor") ?? v.Color("Diffuse"));
            if (prop != null && color != null && factor > 0 && !FbxMaterialView.IsZero(color))
                v.Diagnostics.Add(chosen ? Severity.Lost : Severity.Info, chosen ? FbxInterpretationCodes.AmbientLost : FbxInterpretationCodes.AmbientComputed, prop.Location,
                    prop.Name + " " + FbxMaterialView.Format(color) + " x AmbientFactor " + FbxMaterialView.Format(factor) + " is an ambient term; a physically based renderer computes ambient light itself.", "not used");
            foreach (var slot in new[] { "AmbientColor", "AmbientFactor", "Ambient" })
            {
                var map = v.Map(slot);
                if (map != null)
                    v.Diagnostics.Add(Severity.Info, FbxInterpretationCodes.AmbientComputed, map.Location,
                        map.Slot + " '" + map.PathAsWritten + "' is an ambient (often baked occlusion) map; Universal has no ambient input.", "not used");
            }
        }
    }
}

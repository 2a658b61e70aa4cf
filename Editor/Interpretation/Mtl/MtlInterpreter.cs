using System;
using System.IO;
using MaterialConverter.Model;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Options;
using MaterialConverter.Model.Source;
using MaterialConverter.Model.Surface;

namespace MaterialConverter.Interpretation.Mtl
{
    /// <summary>
    /// An MTL material (classic statements and the PBR extension) -> SurfaceDescription. Values mean what
    /// <see cref="MtlStatements"/> says (the reader keeps them as written); the illum model decides which statements mean
    /// anything (MTL spec, "Illumination models"); exporter quirks come from <see cref="MtlExporter"/>. Every value records
    /// the statement it came from; every drop or approximation is a diagnostic.
    /// </summary>
    public static class MtlInterpreter
    {
        /// <summary>The base colour of a material without Kd: Blender's importers use 0.8 (wavefront_obj importer defaults).</summary>
        public const float DefaultDiffuse = 0.8f;
        private const float k_DefaultGlassIor = 1.5f;

        /// <summary>The texture slots some rule here reads; any other slot is reported as unused.</summary>
        private static readonly System.Collections.Generic.HashSet<string> s_UsedSlots = new System.Collections.Generic.HashSet<string>(StringComparer.OrdinalIgnoreCase)
        {
            "map_Kd", "decal", "map_Ks", "map_Ns", "map_Pr", "map_Pm", "map_Ps", "map_Pc", "map_Pcr", "map_d", "map_Tr", "map_Tf",
            "map_Ke", "norm", "bump", "disp", "map_Ka",
        };

        public static SurfaceDescription Interpret(SourceMaterial source, EffectiveOptions options)
        {
            var s = new SurfaceDescription(source.Name);
            var d = s.Diagnostics;
            var m = MtlStatements.Read(source, d);
            var exporter = MtlExporter.Of(m);
            var illum = Illum(m);
            // The reader already classified the statements (MtlReader.ClassicFlavour / PbrFlavour).
            s.Flavour = source.Flavour;

            BaseColor(m, s, exporter);
            var glass = Glass(m, s, illum);
            Specular(m, s, illum, exporter, options);
            Metalness(m, s, illum, exporter, options);
            if (!glass) Opacity(m, s, illum);
            Emission(m, s);
            Pbr(m, s);
            // The PBR extension keeps Ni as the dielectric IOR whether or not the material has Phong highlights (Blender and
            // tinyobjloader read it for every material).
            if (source.Flavour == MaterialConverter.Readers.Mtl.MtlReader.PbrFlavour && s.SpecularIor == null && s.TransmissionWeight == null && !IorReported(s)) Ior(m, s, false);
            BumpAndNormal(m, s, exporter);
            Displacement(m, s);
            Lost(m, s, illum, exporter);
            MapOptions(m, d);
            NormalMapNames.Apply(s, MtlInterpretationCodes.NormalConventionGuessed);
            return s;
        }

        private static int? Illum(MtlStatements m)
        {
            var p = m.Find("illum");
            if (p == null || !p.Value.IsNumeric) return null;
            return (int)Math.Round(p.Value.Scalar());
        }

        private static void BaseColor(MtlStatements m, SurfaceDescription s, MtlExporter exporter)
        {
            var kd = m.Find("Kd");
            var map = m.FindTexture("map_Kd");
            var decal = m.FindTexture("decal");
            var color = kd != null ? Color(kd) : null;
            if (map == null)
            {
                if (decal != null)
                    s.Diagnostics.Add(Severity.Lost, MtlInterpretationCodes.DecalWithoutMap, decal.Location,
                        "decal '" + decal.PathAsWritten + "' masks map_Kd over Kd, but there is no map_Kd.", "ignored the decal");
                if (color != null)
                {
                    s.BaseColor = SurfaceInput.Color(color[0], color[1], color[2], Origin(kd!));
                    return;
                }
                s.BaseColor = SurfaceInput.Color(DefaultDiffuse, DefaultDiffuse, DefaultDiffuse, new ValueOrigin("default (no Kd)", m.Location));
                s.Diagnostics.Add(Severity.Info, MtlInterpretationCodes.DefaultBaseColor, m.Location,
                    "'" + m.Name + "' has no Kd.", "used a base colour of 0.8, as Blender's importer does");
                return;
            }

            var texture = TextureReferences.From(map, ColorSpace.Srgb, TextureChannel.Default);
            if (decal != null && color != null)
            {
                s.BaseColor = SurfaceInput.Decal(color, texture, TextureReferences.From(decal, ColorSpace.Linear), Origin("Kd + map_Kd + decal", map));
                return;
            }
            if (color == null || ValueMath.IsOne(color))
            {
                // A white Kd is the spec's neutral factor; if the map is missing it is still the colour the file asks for.
                s.BaseColor = Replacing(map, ColorSpace.Srgb, color != null ? SurfaceInput.Color(1, 1, 1, Origin(kd!)) : null, s);
                return;
            }
            if (exporter.IsBlender)
            {
                s.BaseColor = Replacing(map, ColorSpace.Srgb, SurfaceInput.Color(color[0], color[1], color[2], Origin(kd!)), s);
                s.Diagnostics.Add(Severity.Info, MtlInterpretationCodes.DiffuseMapReplacesColor, kd!.Location,
                    "Blender writes its untextured base colour as Kd beside map_Kd.", "used map_Kd alone, as Blender's importer does");
                return;
            }
            // MTL spec: "map_Kd ... is multiplied by the Kd value".
            s.BaseColor = SurfaceInput.Product(color, texture, Origin("Kd x map_Kd", map));
        }

        /// <summary>illum 4, 6, 7 and 9 are the spec's glass / refraction models; they become transmission with IOR from Ni.</summary>
        private static bool Glass(MtlStatements m, SurfaceDescription s, int? illum)
        {
            if (illum != 4 && illum != 6 && illum != 7 && illum != 9) return false;
            var dissolve = Dissolve(m, s.Diagnostics, out var dissolveOrigin);
            var tf = m.Find("Tf");
            var filter = tf != null ? Color(tf) : null;
            var weight = dissolve < 1 ? 1 - dissolve : 1f;
            var origin = new ValueOrigin("illum " + illum + (dissolve < 1 ? ", d " + TextureReferences.Format(dissolve) : ""), m.Find("illum")!.Location);
            s.TransmissionWeight = SurfaceInput.Scalar(weight, origin);
            var mapTf = m.FindTexture("map_Tf");
            if (mapTf != null)
                s.TransmissionColor = SurfaceInput.Product(filter ?? new[] { 1f, 1f, 1f }, TextureReferences.From(mapTf, ColorSpace.Srgb), Origin(filter != null ? "Tf x map_Tf" : "map_Tf", mapTf));
            else if (filter != null) s.TransmissionColor = SurfaceInput.Color(filter[0], filter[1], filter[2], Origin(tf!));
            var ior = Ior(m, s, true);
            s.SpecularIor = ior ?? SurfaceInput.Scalar(k_DefaultGlassIor, new ValueOrigin("default glass IOR", origin.Location));
            s.Diagnostics.Add(Severity.Info, MtlInterpretationCodes.GlassFromIllum, origin.Location,
                "illum " + illum + " is a glass model" + (dissolveOrigin != null ? "; " + dissolveOrigin + " sets how much light passes" : "") + ".",
                "transmission " + TextureReferences.Format(weight) + (filter != null ? " tinted by Tf" : "") + ", IOR " + TextureReferences.Format(s.SpecularIor.ScalarOr(0))
                + "; the albedo is darkened by the transmitted part");
            return true;
        }

        private static void Specular(MtlStatements m, SurfaceDescription s, int? illum, MtlExporter exporter, EffectiveOptions options)
        {
            var ks = m.Find("Ks");
            var mapKs = m.FindTexture("map_Ks");
            var highlights = illum == null ? ks != null || mapKs != null : illum.Value >= 2;
            if (!highlights)
            {
                if (ks != null && !IsZero(Color(ks)))
                    s.Diagnostics.Add(Severity.Info, MtlInterpretationCodes.HighlightsOff, ks.Location,
                        "illum " + illum + " turns highlights off, so Ks is not used.", "specular weight 0");
                s.SpecularWeight = SurfaceInput.Scalar(0, new ValueOrigin("illum " + (illum?.ToString() ?? "missing"), m.Location));
                if (illum == 0)
                    s.Diagnostics.Add(Severity.Approximated, MtlInterpretationCodes.IllumApproximated, m.Find("illum")!.Location,
                        "illum 0 is a flat, unlit colour; Octane has no unlit surface material.", "shaded it as a plain diffuse surface");
            }
            else
            {
                var color = ks != null ? Color(ks) : new[] { 1f, 1f, 1f };
                var mean = (color[0] + color[1] + color[2]) / 3f;
                // Blender (its importers and OTOY's converter): Octane specular 1 = Principled specular 0.5 = F0 4%. For Phong data,
                // Ks 0.5 and above gives the full dielectric reflection; the rest of a Phong Ks has no physical counterpart.
                var weight = Math.Min(1f, 2f * mean);
                var origin = ks != null ? Origin(ks) : new ValueOrigin("illum " + illum, m.Location);
                s.SpecularWeight = mapKs != null
                    ? SurfaceInput.Product(new[] { weight }, TextureReferences.From(mapKs, ColorSpace.Srgb), Origin("Ks x map_Ks", mapKs))
                    : SurfaceInput.Scalar(weight, origin);
                var max = Math.Max(color[0], Math.Max(color[1], color[2]));
                if (max > 0 && (color[0] != color[1] || color[1] != color[2]))
                {
                    s.SpecularColor = SurfaceInput.Color(color[0] / max, color[1] / max, color[2] / max, origin);
                    s.Diagnostics.Add(Severity.Info, MtlInterpretationCodes.SpecularTint, origin.Location,
                        "Ks " + Describe(color) + " is tinted.", "specular colour " + Describe(s.SpecularColor.Constant!) + " (kept by the Standard surface target only)");
                }
                if (s.TransmissionWeight == null) Ior(m, s, false);
            }
            Roughness(m, s, exporter, options);
        }

        private static void Roughness(MtlStatements m, SurfaceDescription s, MtlExporter exporter, EffectiveOptions options)
        {
            var pr = m.Find("Pr");
            var mapPr = m.FindTexture("map_Pr");
            if (mapPr != null)
            {
                s.SpecularRoughness = Replacing(mapPr, ColorSpace.Linear, ScalarOf(pr), s);
                s.Interpretation = "PBR";
                return;
            }
            if (pr != null)
            {
                s.SpecularRoughness = SurfaceInput.Scalar((float)ValueMath.Clamp01(pr.Value.Scalar()), Origin(pr));
                s.Interpretation = "PBR";
                return;
            }

            var ns = m.Find("Ns");
            var decision = RoughnessDecision.Decide(options, exporter.Encoding, exporter.Name, out var fallback);
            s.Interpretation = decision.Interpretation;
            s.RoughnessCurve = decision.CurveName;
            var location = ns?.Location ?? m.Location;
            if (fallback != null) s.Diagnostics.Add(Severity.Approximated, MtlInterpretationCodes.InterpretationAssumed, location, fallback, null);
            else s.Diagnostics.Add(Severity.Info, MtlInterpretationCodes.InterpretationChosen, location,
                "Ns read as " + decision.Interpretation.ToLowerInvariant() + " data: " + decision.Reason + ".", "roughness by " + decision.CurveName);
            if (options.RoughnessCurve == RoughnessCurveKind.Custom && RoughnessCurves.CheckCustom(options.CustomCurve) is string problem)
                s.Diagnostics.Add(Severity.Error, MtlInterpretationCodes.CustomCurveUnusable, location,
                    "The custom roughness curve cannot be used: " + problem + ".", "used the Physical curve");

            var exponent = ns != null && ns.Value.IsNumeric ? ns.Value.Scalar() : double.NaN;
            if (double.IsNaN(exponent) || double.IsInfinity(exponent) || exponent < 0)
            {
                // MTL spec default: Ns 0 is "no highlight focus"; a missing or broken Ns is read as a matte surface's exponent.
                var shown = ns == null ? "missing" : ns.Value.ToString();
                if (ns != null || (s.SpecularWeight?.ScalarOr(0) ?? 0) > 0)
                    s.Diagnostics.Add(Severity.Approximated, MtlInterpretationCodes.ExponentInvalid, location,
                        "Ns is " + shown + ".", "used Ns 0 (fully rough)");
                exponent = 0;
            }
            var used = exporter.HardnessExponent && !decision.IsPbr ? exponent * 510.0 / 1000.0 + 1.0 : exponent;
            var roughness = (float)ValueMath.Clamp01(decision.ToRoughness(used));
            var how = exporter.HardnessExponent && !decision.IsPbr ? "Ns " + TextureReferences.Format(exponent) + " = hardness " + TextureReferences.Format(used) + " via " : "Ns via ";
            s.SpecularRoughness = SurfaceInput.Scalar(roughness, new ValueOrigin(how + decision.CurveName, location));

            var mapNs = m.FindTexture("map_Ns");
            if (mapNs == null) return;
            var map = TextureReferences.From(mapNs, ColorSpace.Linear);
            if (exporter.IsPrincipledBlender)
            {
                // Blender 2.8+ exports its roughness texture as map_Ns and reads it back into Roughness unchanged (obj_export_mtl.cc socket table).
                s.SpecularRoughness = Replacing(mapNs, ColorSpace.Linear, s.SpecularRoughness, s);
                return;
            }
            map.Invert = !map.Invert;
            s.SpecularRoughness = SurfaceInput.Product(new[] { 1f }, map, Origin("map_Ns (inverted)", mapNs));
            s.Diagnostics.Add(Severity.Approximated, MtlInterpretationCodes.ExponentMapApproximated, mapNs.Location,
                "map_Ns scales the exponent, and no node can apply the roughness curve per pixel.", "used the inverted map as roughness");
        }

        /// <summary>
        /// Blender 2.8+ writes metalness as Ka with illum 3 and its importers read it back only for the reflective illum
        /// models 3-8; elsewhere metalness needs strong evidence: a coloured, bright Ks over a near-black Kd (a Phong-era metal).
        /// </summary>
        private static void Metalness(MtlStatements m, SurfaceDescription s, int? illum, MtlExporter exporter, EffectiveOptions options)
        {
            var pm = m.Find("Pm");
            var mapPm = m.FindTexture("map_Pm");
            if (mapPm != null)
            {
                s.Metalness = Replacing(mapPm, ColorSpace.Linear, ScalarOf(pm), s);
                return;
            }
            if (pm != null)
            {
                s.Metalness = SurfaceInput.Scalar((float)ValueMath.Clamp01(pm.Value.Scalar()), Origin(pm));
                return;
            }
            if (!options.InferMetallic) return;
            var reflective = illum >= 3 && illum <= 8 && illum != 4 && illum != 6 && illum != 7;
            var ka = m.Find("Ka");
            if (exporter.IsPrincipledBlender && reflective && ka != null)
            {
                var metal = (float)ValueMath.Clamp01(Mean(Color(ka)));
                s.Metalness = SurfaceInput.Scalar(metal, new ValueOrigin("Ka with illum " + illum + " (Blender)", ka.Location));
                s.Diagnostics.Add(Severity.Info, MtlInterpretationCodes.MetallicInferred, ka.Location,
                    "Blender writes metalness as Ka when illum is " + illum + ".", "metalness " + TextureReferences.Format(metal));
                return;
            }
            var ks = m.Find("Ks");
            var kd = m.Find("Kd");
            if (ks == null || m.FindTexture("map_Kd") != null) return;
            var spec = Color(ks);
            var diffuse = kd != null ? Color(kd) : new[] { DefaultDiffuse, DefaultDiffuse, DefaultDiffuse };
            var max = Math.Max(spec[0], Math.Max(spec[1], spec[2]));
            var min = Math.Min(spec[0], Math.Min(spec[1], spec[2]));
            var saturation = max > 0 ? (max - min) / max : 0;
            if (!(reflective || illum == 2) || max < 0.5f || saturation < 0.2f || Math.Max(diffuse[0], Math.Max(diffuse[1], diffuse[2])) > 0.1f) return;
            s.Metalness = SurfaceInput.Scalar(1, new ValueOrigin("coloured Ks over black Kd", ks.Location));
            s.BaseColor = SurfaceInput.Color(spec[0], spec[1], spec[2], Origin(ks), "metal colour from Ks");
            s.Diagnostics.Add(Severity.Approximated, MtlInterpretationCodes.MetallicGuessed, ks.Location,
                "Ks " + Describe(spec) + " is bright and coloured over a near-black Kd: a Phong-era metal.",
                "metalness 1 with base colour from Ks (turn metallic inference off to keep it dielectric)");
        }

        private static void Opacity(MtlStatements m, SurfaceDescription s, int? illum)
        {
            var tf = m.Find("Tf");
            if (tf != null && !ValueMath.IsOne(Color(tf)))
                s.Diagnostics.Add(Severity.Info, MtlInterpretationCodes.FilterWithoutGlass, tf.Location,
                    "Tf " + Describe(Color(tf)) + " filters transmitted light, but illum " + (illum?.ToString() ?? "(missing)") + " is not a glass model.",
                    "not used; set illum 4, 6, 7 or 9 for glass");
            var mapTf = m.FindTexture("map_Tf");
            if (mapTf != null)
                s.Diagnostics.Add(Severity.Info, MtlInterpretationCodes.FilterWithoutGlass, mapTf.Location,
                    "map_Tf '" + mapTf.PathAsWritten + "' filters transmitted light, but illum " + (illum?.ToString() ?? "(missing)") + " is not a glass model.", "not used");

            var value = Dissolve(m, s.Diagnostics, out var origin);
            var map = m.FindTexture("map_d");
            var inverted = false;
            if (map == null)
            {
                // map_Tr is a transparency map: the opacity is its inverse, as Tr is 1 - d.
                map = m.FindTexture("map_Tr");
                inverted = map != null;
            }
            if (map != null)
            {
                var channel = map.Channel != TextureChannel.Default ? map.Channel : GuessAlphaChannel(map);
                var texture = TextureReferences.From(map, ColorSpace.Linear, channel);
                if (inverted) texture.Invert = !texture.Invert;
                var source = inverted ? "map_Tr (inverted)" : "map_d";
                s.Opacity = value < 1 ? SurfaceInput.Product(new[] { value }, texture, Origin(origin + " x " + source, map)) : SurfaceInput.FromTexture(texture, Origin(source, map));
                return;
            }
            if (value < 1) s.Opacity = SurfaceInput.Scalar(value, new ValueOrigin(origin ?? "d", (m.Find("d") ?? m.Find("Tr"))!.Location));
        }

        /// <summary>
        /// d (dissolve, 1 = opaque), else Tr = 1 - d. A value that would hide the surface completely is taken as the other
        /// convention (some exporters write Tr meaning opacity, or d 0 meaning opaque), with a warning.
        /// </summary>
        private static float Dissolve(MtlStatements m, DiagnosticBag diagnostics, out string? origin)
        {
            var d = m.Find("d");
            var tr = m.Find("Tr");
            origin = null;
            if (d != null && d.Value.IsNumeric)
            {
                var value = (float)d.Value.Scalar();
                origin = "d";
                if (tr != null && tr.Value.IsNumeric && Math.Abs((1 - tr.Value.Scalar()) - value) > 0.01)
                    diagnostics.Add(Severity.Approximated, MtlInterpretationCodes.DissolveConflict, tr.Location,
                        "Tr " + tr.Value + " disagrees with d " + d.Value + " (Tr should be 1 - d).", "used d");
                if (m.Find("d_halo") != null)
                    diagnostics.Add(Severity.Approximated, MtlInterpretationCodes.HaloIgnored, d.Location,
                        "d -halo makes the dissolve depend on the viewing angle.", "used d as plain opacity");
                if (value <= 0 && m.FindTexture("map_d") == null)
                {
                    diagnostics.Add(Severity.Approximated, MtlInterpretationCodes.InvertedTransparency, d.Location,
                        "d 0 would make '" + m.Name + "' invisible; some exporters write d 0 meaning opaque.", "kept the material opaque");
                    return 1;
                }
                return (float)ValueMath.Clamp01(value);
            }
            if (tr != null && tr.Value.IsNumeric)
            {
                origin = "Tr (1 - d)";
                var value = (float)(1 - tr.Value.Scalar());
                if (value <= 0 && m.FindTexture("map_d") == null)
                {
                    diagnostics.Add(Severity.Approximated, MtlInterpretationCodes.InvertedTransparency, tr.Location,
                        "Tr " + tr.Value + " would make '" + m.Name + "' invisible; this exporter likely writes Tr as opacity.", "kept the material opaque");
                    return 1;
                }
                return (float)ValueMath.Clamp01(value);
            }
            return 1;
        }

        /// <summary>An alpha cut-out map in a format with an alpha channel reads alpha (Blender uses the image's Alpha output); JPEG and BMP have none.</summary>
        private static TextureChannel GuessAlphaChannel(SourceTexture map)
        {
            var ext = Path.GetExtension(map.PathAsWritten).ToLowerInvariant();
            return ext == ".jpg" || ext == ".jpeg" || ext == ".bmp" ? TextureChannel.Luminance : TextureChannel.Alpha;
        }

        private static bool IorReported(SurfaceDescription s)
        {
            foreach (var d in s.Diagnostics)
                if (d.Code == MtlInterpretationCodes.IorIgnored) return true;
            return false;
        }

        private static SurfaceInput? Ior(MtlStatements m, SurfaceDescription s, bool glass)
        {
            var ni = m.Find("Ni");
            if (ni == null || !ni.Value.IsNumeric) return null;
            var value = ni.Value.Scalar();
            // Blender's newest importer ignores Ni <= 0 ("some files have Ni 0"); Ni 1 on an opaque surface would remove all reflection.
            if (value < 1 || (!glass && value == 1))
            {
                s.Diagnostics.Add(Severity.Info, MtlInterpretationCodes.IorIgnored, ni.Location,
                    "Ni " + ni.Value + (value < 1 ? " is not a usable IOR." : " would remove every reflection from an opaque surface."),
                    glass ? "used IOR 1.5" : "kept Octane's IOR 1.5");
                return null;
            }
            s.SpecularIor = SurfaceInput.Scalar((float)value, Origin(ni));
            return s.SpecularIor;
        }

        private static void Emission(MtlStatements m, SurfaceDescription s)
        {
            var ke = m.Find("Ke");
            var map = m.FindTexture("map_Ke");
            var color = ke != null ? Color(ke) : null;
            if (map != null)
            {
                var texture = TextureReferences.From(map, ColorSpace.Srgb);
                s.EmissionColor = color == null || ValueMath.IsOne(color) ? SurfaceInput.FromTexture(texture, Origin(map)) : SurfaceInput.Product(color, texture, Origin("Ke x map_Ke", map));
            }
            else if (color != null && !IsZero(color))
            {
                s.EmissionColor = SurfaceInput.Color(color[0], color[1], color[2], Origin(ke!));
            }
            if (s.EmissionColor != null) s.EmissionStrength = SurfaceInput.Scalar(1, s.EmissionColor.Origin);
        }

        /// <summary>The PBR extension (exocortex, as tinyobjloader and Blender read it); maps replace their constants, as in Blender.</summary>
        private static void Pbr(MtlStatements m, SurfaceDescription s)
        {
            // Ps is a weight (Ps 0.5) or a colour (Ps r g b, as Blender writes sheen tint): a colour is the sheen colour at weight 1.
            var ps = m.Find("Ps");
            var mapPs = m.FindTexture("map_Ps");
            var psColor = ps?.Value.Numbers != null && ps.Value.Numbers.Length >= 3 ? Color(ps) : null;
            if (psColor != null)
            {
                var tint = new[] { ValueMath.Clamp01(psColor[0]), ValueMath.Clamp01(psColor[1]), ValueMath.Clamp01(psColor[2]) };
                var color = SurfaceInput.Color(tint[0], tint[1], tint[2], Origin(ps!));
                s.SheenColor = mapPs != null ? Replacing(mapPs, ColorSpace.Srgb, color, s) : IsZero(tint) ? null : color;
                if (s.SheenColor != null) s.SheenWeight = SurfaceInput.Scalar(1, Origin(ps!));
            }
            else
            {
                if (mapPs != null) s.SheenWeight = Replacing(mapPs, ColorSpace.Linear, ScalarOf(ps), s);
                else if (ps != null && ps.Value.Scalar() > 0) s.SheenWeight = SurfaceInput.Scalar((float)ValueMath.Clamp01(ps.Value.Scalar()), Origin(ps));
                if (s.SheenWeight != null) s.SheenColor = SurfaceInput.Color(1, 1, 1, s.SheenWeight.Origin);
            }

            var pc = m.Find("Pc");
            var mapPc = m.FindTexture("map_Pc");
            if (mapPc != null) s.CoatWeight = Replacing(mapPc, ColorSpace.Linear, ScalarOf(pc), s);
            else if (pc != null && pc.Value.Scalar() > 0) s.CoatWeight = SurfaceInput.Scalar((float)ValueMath.Clamp01(pc.Value.Scalar()), Origin(pc));
            if (s.CoatWeight != null)
            {
                var pcr = m.Find("Pcr");
                var mapPcr = m.FindTexture("map_Pcr");
                if (mapPcr != null) s.CoatRoughness = Replacing(mapPcr, ColorSpace.Linear, ScalarOf(pcr), s);
                else if (pcr != null) s.CoatRoughness = SurfaceInput.Scalar((float)ValueMath.Clamp01(pcr.Value.Scalar()), Origin(pcr));
            }
            var aniso = m.Find("aniso");
            if (aniso != null && aniso.Value.Scalar() != 0)
            {
                s.SpecularAnisotropy = SurfaceInput.Scalar((float)Math.Max(-1, Math.Min(1, aniso.Value.Scalar())), Origin(aniso));
                var rot = m.Find("anisor");
                if (rot != null) s.SpecularRotation = SurfaceInput.Scalar((float)rot.Value.Scalar(), Origin(rot));
            }
        }

        private static void BumpAndNormal(MtlStatements m, SurfaceDescription s, MtlExporter exporter)
        {
            var norm = m.FindTexture("norm");
            if (norm != null)
                s.Normal = new NormalMapInput(TextureReferences.From(norm, ColorSpace.Linear), (float)norm.Strength, NormalConvention.OpenGl, Origin(norm));

            var bump = m.FindTexture("bump");
            if (bump == null) return;
            var marker = NormalMapNames.MarkerWord(bump.PathAsWritten);
            var reason = exporter.IsPrincipledBlender ? "Blender 2.8+ writes its Normal Map node's image as map_Bump and reads it back as a normal map"
                : marker != null ? NormalMapNames.Reason(marker) : null;
            if (reason != null && norm != null)
            {
                NormalMapInBumpSlot.NotUsed(s.Diagnostics, MtlInterpretationCodes.NormalMapInBumpSlotUnused, bump, reason, "norm '" + norm.PathAsWritten + "'");
                return;
            }
            if (reason != null)
            {
                s.Normal = new NormalMapInput(TextureReferences.From(bump, ColorSpace.Linear), (float)bump.Strength, NormalConvention.OpenGl, Origin(bump));
                NormalMapInBumpSlot.Connected(s.Diagnostics, MtlInterpretationCodes.NormalMapInBumpSlot, bump, reason, bump.Strength);
                return;
            }
            var height = (float)(HeightScales.Bump * bump.Strength);
            s.Bump = new BumpInput(TextureReferences.From(bump, ColorSpace.Linear), height, new ValueOrigin(bump.Strength != 1 ? "bump -bm " + TextureReferences.Format(bump.Strength) : "bump", bump.Location));
        }

        private static void Displacement(MtlStatements m, SurfaceDescription s)
        {
            var disp = m.FindTexture("disp");
            if (disp == null) return;
            s.Displacement = new DisplacementInput(TextureReferences.From(disp, ColorSpace.Linear), (float)(HeightScales.Displacement * disp.Strength), 0, Origin(disp));
            s.Diagnostics.Add(Severity.Approximated, MtlInterpretationCodes.DisplacementScaleAssumed, disp.Location,
                "MTL gives disp no scale.", "used Octane's default amount " + TextureReferences.Format(HeightScales.Displacement) + " m, mid level 0");
        }

        private static void Lost(MtlStatements m, SurfaceDescription s, int? illum, MtlExporter exporter)
        {
            var ka = m.Find("Ka");
            var reflective = illum >= 3 && illum <= 8;
            var kd = m.Find("Kd");
            var chosen = ka != null && !AmbientTerm.IsDefault(Color(ka), kd != null ? Color(kd) : null);
            if (ka != null && !IsZero(Color(ka)) && !(exporter.IsPrincipledBlender && reflective))
                s.Diagnostics.Add(chosen ? Severity.Lost : Severity.Info, chosen ? MtlInterpretationCodes.AmbientLost : MtlInterpretationCodes.AmbientComputed, ka.Location,
                    "Ka " + Describe(Color(ka)) + " is an ambient term; a physically based renderer computes ambient light itself.", "not used");
            var mapKa = m.FindTexture("map_Ka");
            if (mapKa != null)
                s.Diagnostics.Add(Severity.Info, MtlInterpretationCodes.AmbientComputed, mapKa.Location,
                    "map_Ka '" + mapKa.PathAsWritten + "' is an ambient (often baked occlusion) map; Universal has no ambient input.", "not used");
            foreach (var texture in m.Textures)
            {
                if (!texture.Slot.StartsWith("refl", StringComparison.OrdinalIgnoreCase)) continue;
                s.Diagnostics.Add(Severity.Info, MtlInterpretationCodes.ReflectionMapLost, texture.Location,
                    "The reflection map '" + texture.PathAsWritten + "' fakes mirror reflections; Octane traces them.", "not used");
            }
            foreach (var texture in m.Textures)
            {
                if (s_UsedSlots.Contains(texture.Slot) || texture.Slot.StartsWith("refl", StringComparison.OrdinalIgnoreCase)) continue;
                s.Diagnostics.Add(Severity.Lost, MtlInterpretationCodes.UnusedMap, texture.Location,
                    texture.Slot + " '" + texture.PathAsWritten + "' has no Octane input this converter can drive"
                    + (texture.Slot == "map_Ni" ? " (Octane's IOR is a constant here)" : texture.Slot.StartsWith("map_aniso", StringComparison.OrdinalIgnoreCase) ? " (Octane's anisotropy is a constant)" : "") + ".",
                    "not used");
            }
            var sharpness = m.Find("sharpness");
            if (sharpness != null)
                s.Diagnostics.Add(Severity.Info, MtlInterpretationCodes.ReflectionMapLost, sharpness.Location,
                    "sharpness sets the blur of reflection maps, which Octane does not use.", "not used");
            if (illum == 10)
                s.Diagnostics.Add(Severity.Approximated, MtlInterpretationCodes.IllumApproximated, m.Find("illum")!.Location,
                    "illum 10 casts shadows onto invisible surfaces (a shadow matte).", "converted as an ordinary material; use Octane's Shadow catcher material for a matte");
        }

        /// <summary>Texture options Octane cannot express are named once per map.</summary>
        private static void MapOptions(MtlStatements m, DiagnosticBag diagnostics)
        {
            foreach (var texture in m.Textures)
            {
                foreach (var option in texture.Options)
                {
                    var name = option.Key.ToLowerInvariant();
                    var ignored = name == "-cc" || name == "-boost" || name == "-t" || name == "-texres"
                        || (name == "-mm" && texture.Slot != "disp")
                        || ((name == "-blendu" || name == "-blendv") && option.Value.Trim().Equals("off", StringComparison.OrdinalIgnoreCase));
                    if (!ignored) continue;
                    var changesTexels = name == "-mm" || name == "-t";
                    diagnostics.Add(changesTexels ? Severity.Approximated : Severity.Info, changesTexels ? MtlInterpretationCodes.MapOptionApproximated : MtlInterpretationCodes.MapOptionIgnored, texture.Location,
                        texture.Slot + " option " + option.Key + " " + option.Value + " has no Octane equivalent.", changesTexels ? "used the map as is" : "ignored");
                }
            }
        }

        /// <summary>
        /// A map that replaces its constant (the PBR extension's maps, Blender's map_Kd and map_Ns): the texture when it was
        /// found, else the constant, so a missing file degrades to the value the exporter wrote rather than to Octane's default.
        /// </summary>
        private static SurfaceInput Replacing(SourceTexture map, ColorSpace colorSpace, SurfaceInput? constant, SurfaceDescription s)
        {
            if (map.ResolvedPath != null || constant == null) return SurfaceInput.FromTexture(TextureReferences.From(map, colorSpace), Origin(map));
            s.Diagnostics.Add(Severity.Lost, MtlInterpretationCodes.MissingMapUsedConstant, map.Location,
                map.Slot + " '" + map.PathAsWritten + "' was not found.", "used " + constant.Origin.Source + " " + constant + " instead");
            return constant;
        }

        private static SurfaceInput? ScalarOf(SourceProperty? p)
            => p == null ? null : SurfaceInput.Scalar((float)ValueMath.Clamp01(p.Value.Scalar()), Origin(p));

        private static float[] Color(SourceProperty p)
        {
            var n = p.Value.Numbers;
            if (n == null || n.Length == 0) return new[] { 0f, 0f, 0f };
            if (n.Length < 3) return new[] { (float)n[0], (float)n[0], (float)n[0] };
            return new[] { (float)n[0], (float)n[1], (float)n[2] };
        }

        private static ValueOrigin Origin(SourceProperty p) => new ValueOrigin(p.Name, p.Location);
        private static ValueOrigin Origin(SourceTexture t) => new ValueOrigin(t.Slot, t.Location);
        private static ValueOrigin Origin(string source, SourceTexture t) => new ValueOrigin(source, t.Location);

        private static bool IsZero(float[] c) => c[0] == 0 && c[1] == 0 && c[2] == 0;
        private static double Mean(float[] c) => (c[0] + c[1] + c[2]) / 3.0;
        private static string Describe(float[] c) => TextureReferences.Format(c[0]) + " " + TextureReferences.Format(c[1]) + " " + TextureReferences.Format(c[2]);
    }
}

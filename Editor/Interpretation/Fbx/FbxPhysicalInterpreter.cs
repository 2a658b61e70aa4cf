using System;
using MaterialConverter.Model;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Source;
using MaterialConverter.Model.Surface;

namespace MaterialConverter.Interpretation.Fbx
{
    /// <summary>
    /// 3ds Max Physical Material (3dsMax|Parameters|*) -> SurfaceDescription. Names and meanings after Unity's Physical
    /// Material preprocessors (anchors-mission.md §1.7) and ufbx ufbxi_3ds_max_physical_material_pbr_mapping: each value
    /// has a <c>name_map</c> that replaces it while <c>name_map_on</c> is set; the *_inv toggles make a roughness a
    /// glossiness; trans_ior is the IOR of reflection as well as refraction.
    /// </summary>
    internal static class FbxPhysicalInterpreter
    {
        private const float k_DefaultLuminance = 1500;
        private const float k_DefaultKelvin = 6500;

        public static void Interpret(FbxMaterialView v)
        {
            var s = v.Surface;
            // The exporter also writes the maps as mapM0..mapMn (the material's map array) and as classic Phong slots; the named slots say the same.
            v.Skip(slot => System.Text.RegularExpressions.Regex.IsMatch(slot, @"^3dsMax\|Parameters\|mapM\d+$") || slot.IndexOf('|') < 0, "repeat the Physical Material's named maps (the mapM# array and the classic Phong fallback)");

            s.BaseWeight = Channel(v, "base_weight");
            s.BaseColor = ColorChannel(v, "base_color");
            s.Metalness = Channel(v, "metalness");
            s.SpecularWeight = Channel(v, "reflectivity");
            s.SpecularColor = ColorChannel(v, "refl_color");
            s.SpecularRoughness = Roughness(v, "roughness", "roughness_map", "roughness_inv");
            s.SpecularIor = v.ScalarChannel("trans_ior", "trans_ior_map", "trans_ior_map_on", false, 1, 10);
            var anisotropy = v.Scalar("anisotropy") ?? 0;
            if (anisotropy != 0 || v.Map("anisotropy_map") != null)
            {
                s.SpecularAnisotropy = v.ScalarChannel("anisotropy", "anisotropy_map", "anisotropy_map_on", false, -1, 1);
                s.SpecularRotation = v.ScalarChannel(v.Prop("aniso_angle") != null ? "aniso_angle" : "anisoangle", "aniso_angle_map", "aniso_angle_map_on", false);
            }
            if (v.Flag("brdf_mode") == false)
                v.Diagnostics.Add(Severity.Approximated, FbxInterpretationCodes.ParameterApproximated, v.LocationOf("brdf_mode"),
                    "brdf_mode is off: reflectivity follows a custom curve (brdf_low " + FbxMaterialView.Format(v.Scalar("brdf_low") ?? 0) + ", brdf_high " + FbxMaterialView.Format(v.Scalar("brdf_high") ?? 1) + ").",
                    "used the IOR's Fresnel instead");

            var transparency = v.Scalar("transparency") ?? 0;
            if (transparency > 0 || v.Map("transparency_map") != null)
            {
                s.TransmissionWeight = Channel(v, "transparency");
                s.TransmissionColor = ColorChannel(v, "trans_color");
                var depth = v.Scalar("trans_depth") ?? 0;
                if (depth > 0)
                {
                    s.TransmissionDepth = v.ScalarInput("trans_depth", 0, float.MaxValue);
                    v.Diagnostics.Add(Severity.Approximated, FbxInterpretationCodes.UnitsAssumed, v.LocationOf("trans_depth"),
                        "trans_depth is in scene units.", "used as metres");
                }
                if (v.Flag("trans_roughness_lock") == false)
                    v.Lost("trans_roughness", s.SpecularRoughness?.ScalarOr(0) ?? 0, "a transmission roughness separate from the reflection roughness has no pin");
            }
            else
            {
                v.Inactive("transparency is 0", "trans_color_map", "trans_rough_map");
            }
            s.ThinWalled = v.Flag("thin_walled") == true;

            var scattering = v.Scalar("scattering") ?? 0;
            if (scattering > 0 || v.Map("scattering_map") != null)
            {
                s.SubsurfaceWeight = Channel(v, "scattering");
                s.SubsurfaceColor = ColorChannel(v, "sss_color");
                var depth = v.Scalar("sss_depth") ?? 1f;
                var scale = v.Scalar("sss_scale") ?? 1f;
                var tint = v.Color("sss_scatter_color") ?? new[] { 1f, 1f, 1f };
                var max = Math.Max(tint[0], Math.Max(tint[1], tint[2]));
                if (max <= 0) max = 1;
                s.SubsurfaceRadius = SurfaceInput.Color(depth * scale * tint[0] / max, depth * scale * tint[1] / max, depth * scale * tint[2] / max,
                    new ValueOrigin("sss_depth x sss_scale x sss_scatter_color (normalised)", v.LocationOf("sss_depth", "scattering")));
                v.Diagnostics.Add(Severity.Approximated, FbxInterpretationCodes.UnitsAssumed, v.Prop("scattering")?.Location ?? v.Material.Location,
                    "sss_depth is a scatter distance in scene units, tinted by sss_scatter_color.", "radius " + FbxMaterialView.Format(s.SubsurfaceRadius.Constant!) + " as metres");
            }
            else
            {
                v.Inactive("scattering is 0", "sss_color_map", "sss_scale_map");
            }

            var emission = v.Scalar("emission") ?? 0;
            if (emission > 0 || v.Map("emission_map") != null)
            {
                s.EmissionColor = v.EmissionWithWeightMap(ColorChannel(v, "emit_color"), v.MapIfOn("emission_map", "emission_map_on"));
                if (s.EmissionColor != null) s.EmissionStrength = v.ScalarInput("emission", 0, float.MaxValue) ?? SurfaceInput.Scalar(1, s.EmissionColor.Origin);
                var luminance = v.Scalar("emit_luminance") ?? k_DefaultLuminance;
                var kelvin = v.Scalar("emit_kelvin") ?? k_DefaultKelvin;
                if (s.EmissionColor != null && (luminance != k_DefaultLuminance || kelvin != k_DefaultKelvin))
                    v.Diagnostics.Add(Severity.Approximated, FbxInterpretationCodes.UnitsAssumed, v.LocationOf("emit_luminance", "emission"),
                        "emit_luminance " + FbxMaterialView.Format(luminance) + " cd/m2 and emit_kelvin " + FbxMaterialView.Format(kelvin) + " K set a physical brightness and temperature.",
                        "used emission x emit_color as Octane's emission power; adjust the power to match the scene's exposure");
            }

            var coat = v.Scalar("coating") ?? v.Scalar("coat") ?? 0;
            if (coat > 0 || v.Map("coat_map") != null)
            {
                s.CoatWeight = v.ScalarChannel(v.Prop("coating") != null ? "coating" : "coat", "coat_map", "coat_map_on", false);
                s.CoatColor = ColorChannel(v, "coat_color");
                s.CoatRoughness = Roughness(v, "coat_roughness", "coat_rough_map", "coat_roughness_inv");
                s.CoatIor = v.ScalarInput("coat_ior", 1, 10);
                var coatBump = v.MapIfOn("coat_bump_map", "coat_bump_map_on");
                if (coatBump != null)
                    s.CoatNormal = new NormalMapInput(v.Reference(coatBump, ColorSpace.Linear), v.Scalar("clearcoat_bump_map_amt") ?? 1, NormalConvention.OpenGl, FbxMaterialView.Origin(coatBump));
                v.Lost("coat_affect_color", 0, "the coat's darkening of the base colour is not modelled");
                v.Lost("coat_affect_roughness", 0, "the coat's roughening of the base is not modelled");
                v.Lost("coat_anisotropy", 0, "the coat's anisotropy has no pin");
            }
            else
            {
                v.Inactive("coating is 0", "coat_color_map", "coat_rough_map", "coat_bump_map", "coat_aniso_map", "coat_aniso_angle_map");
            }

            var sheen = v.Scalar("sheen") ?? 0;
            if (sheen > 0 || v.Map("sheen_map") != null)
            {
                s.SheenWeight = Channel(v, "sheen");
                s.SheenColor = ColorChannel(v, "sheen_color");
                s.SheenRoughness = v.ScalarChannel("sheen_roughness", "sheen_rough_map", "sheen_rough_map_on", false);
            }
            else
            {
                v.Inactive("sheen is 0", "sheen_color_map", "sheen_rough_map");
            }

            var film = v.Scalar("thin_film") ?? 0;
            if (film > 0 || v.Map("thin_film_map") != null)
            {
                // Physical's thin_film_thickness is in nanometres.
                s.ThinFilmThickness = v.ScalarInput("thin_film_thickness", 0, 2000);
                s.ThinFilmIor = v.ScalarChannel("thin_film_ior", "thin_film_ior_map", "thin_film_ior_map_on", false, 1, 10);
                if (film < 1)
                    v.Diagnostics.Add(Severity.Approximated, FbxInterpretationCodes.ParameterApproximated, v.LocationOf("thin_film"),
                        "thin_film " + FbxMaterialView.Format(film) + " blends the film in partially.", "used the full film");
            }

            var cutout = v.MapIfOn("cutout_map", "cutout_map_on");
            if (cutout != null) s.Opacity = SurfaceInput.FromTexture(v.Reference(cutout, ColorSpace.Linear, TextureChannel.Luminance), FbxMaterialView.Origin(cutout));

            var bump = v.MapIfOn("bump_map", "bump_map_on") ?? v.Map("normalCamera");
            if (bump != null)
            {
                var amount = v.Scalar("bump_map_amt") ?? 1f;
                v.BumpOrNormal(bump, amount, HeightScales.Bump * amount, "bump_map_amt " + FbxMaterialView.Format(amount));
            }
            v.Map("normalCamera");
            v.Displacement("displacement_map", "displacement_map_on", "displacement_map_amt");

            v.Lost(v.Prop("diff_roughness") != null ? "diff_roughness" : "diff_rough", 0, "Oren-Nayar diffuse roughness has no pin");
            v.Lost("dispersion", 0, "dispersion has no pin in the surface description");
            v.Lost("trans_scatter_aniso", 0, "the medium's scattering anisotropy is not converted");
            if (v.Flag("material_mode") == false)
                v.Diagnostics.Add(Severity.Info, FbxInterpretationCodes.ParameterNotNeeded, v.LocationOf("material_mode"),
                    "The material is in Simple mode; its advanced values are written anyway and were read.", "read every parameter");
        }

        private static SurfaceInput? Channel(FbxMaterialView v, string name) => v.ScalarChannel(name, name + "_map", name + "_map_on", false);

        private static SurfaceInput? ColorChannel(FbxMaterialView v, string name) => v.ColorChannel(name, name + "_map", name + "_map_on", false);

        /// <summary>A roughness that the *_inv toggle turns into glossiness (ufbx UFBX_MATERIAL_FEATURE_*ROUGHNESS_AS_GLOSSINESS): 1 - value, map inverted.</summary>
        private static SurfaceInput? Roughness(FbxMaterialView v, string name, string map, string inverted)
        {
            var input = v.ScalarChannel(name, map, map + "_on", false);
            if (input == null || v.Flag(inverted) != true) return input;
            v.Diagnostics.Add(Severity.Info, FbxInterpretationCodes.GlossinessInverted, v.LocationOf(inverted),
                v.Prefix + inverted + " is on: " + v.Prefix + name + " is a glossiness.", "roughness = 1 - glossiness");
            if (input.Texture != null)
            {
                var texture = input.Texture;
                texture.Invert = !texture.Invert;
                return SurfaceInput.FromTexture(texture, new ValueOrigin(input.Origin.Source + " (inverted glossiness)", input.Origin.Location));
            }
            return SurfaceInput.Scalar(1 - input.ScalarOr(0), new ValueOrigin("1 - " + input.Origin.Source, input.Origin.Location));
        }
    }
}

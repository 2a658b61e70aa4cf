
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Source;
using MaterialConverter.Model.Surface;

namespace MaterialConverter.Interpretation.Fbx
{
    /// <summary>
    /// 3ds Max OpenPBR Material (3dsMax|Parameters|*, maps "name_map" switched by "name_map_on"; ufbx
    /// ufbxi_openpbr_material_pbr_mapping) -> SurfaceDescription, whose channels are OpenPBR's: nearly every parameter
    /// maps by name. OpenPBR measures thin-film thickness in micrometres and emission in nits.
    /// </summary>
    internal static class FbxOpenPbrInterpreter
    {
        public static void Interpret(FbxMaterialView v)
        {
            var s = v.Surface;
            v.Skip(slot => slot.IndexOf('|') < 0, "repeat the OpenPBR Material's maps on the classic Phong fallback slots");
            s.BaseWeight = Scalar(v, "base_weight");
            s.BaseColor = Color(v, "base_color");
            s.Metalness = Scalar(v, "base_metalness");
            s.SpecularWeight = Scalar(v, "specular_weight");
            s.SpecularColor = Color(v, "specular_color");
            s.SpecularRoughness = Scalar(v, "specular_roughness");
            s.SpecularAnisotropy = Scalar(v, "specular_roughness_anisotropy");
            s.SpecularIor = v.ScalarChannel("specular_ior", "specular_ior_map", "specular_ior_map_on", false, 1, 10);

            if ((v.Scalar("transmission_weight") ?? 0) > 0 || v.Map("transmission_weight_map") != null)
            {
                s.TransmissionWeight = Scalar(v, "transmission_weight");
                s.TransmissionColor = Color(v, "transmission_color");
                if ((v.Scalar("transmission_depth") ?? 0) > 0)
                {
                    s.TransmissionDepth = v.ScalarInput("transmission_depth", 0, float.MaxValue);
                    v.Diagnostics.Add(Severity.Approximated, FbxInterpretationCodes.UnitsAssumed, v.LocationOf("transmission_depth"), "transmission_depth is in scene units.", "used as metres");
                }
                v.Lost("transmission_scatter", 0, "transmission scattering (a participating medium) is not converted");
                v.Lost("transmission_scatter_anisotropy", 0, "the medium's scattering anisotropy is not converted");
                v.Lost("transmission_dispersion_scale", 0, "dispersion has no pin in the surface description");
            }
            s.ThinWalled = v.Flag("geometry_thin_walled") == true;

            if ((v.Scalar("subsurface_weight") ?? 0) > 0 || v.Map("subsurface_weight_map") != null)
            {
                s.SubsurfaceWeight = Scalar(v, "subsurface_weight");
                s.SubsurfaceColor = Color(v, "subsurface_color");
                var radius = v.Scalar("subsurface_radius") ?? 1f;
                var scale = v.Color("subsurface_radius_scale") ?? new[] { 1f, 1f, 1f };
                s.SubsurfaceRadius = SurfaceInput.Color(radius * scale[0], radius * scale[1], radius * scale[2],
                    new ValueOrigin("subsurface_radius x subsurface_radius_scale", v.LocationOf("subsurface_radius", "subsurface_weight")));
                v.Lost("subsurface_scatter_anisotropy", 0, "the subsurface scattering anisotropy has no pin");
            }

            if ((v.Scalar("coat_weight") ?? 0) > 0 || v.Map("coat_weight_map") != null)
            {
                s.CoatWeight = Scalar(v, "coat_weight");
                s.CoatColor = Color(v, "coat_color");
                s.CoatRoughness = Scalar(v, "coat_roughness");
                s.CoatIor = v.ScalarInput("coat_ior", 1, 10);
                var coatBump = v.MapIfOn("coat_bump_map", "coat_bump_map_on");
                if (coatBump != null)
                    s.CoatNormal = new NormalMapInput(v.Reference(coatBump, ColorSpace.Linear), v.Scalar("coat_bump_map_amt") ?? 1, NormalConvention.OpenGl, FbxMaterialView.Origin(coatBump));
                v.Lost("coat_roughness_anisotropy", 0, "the coat's anisotropy has no pin");
                v.Lost("coat_darkening", 0, "the coat's darkening of the base is not modelled");
            }

            if ((v.Scalar("fuzz_weight") ?? 0) > 0 || v.Map("fuzz_weight_map") != null)
            {
                // OpenPBR fuzz is the sheen layer of Standard Surface.
                s.SheenWeight = Scalar(v, "fuzz_weight");
                s.SheenColor = Color(v, "fuzz_color");
                s.SheenRoughness = Scalar(v, "fuzz_roughness");
            }

            if ((v.Scalar("thin_film_weight") ?? 0) > 0 || v.Map("thin_film_weight_map") != null)
            {
                var thickness = v.Scalar("thin_film_thickness") ?? 0.5f;
                s.ThinFilmThickness = SurfaceInput.Scalar(FbxMaterialView.Clamp(thickness * 1000, 0, 2000),
                    new ValueOrigin("thin_film_thickness " + FbxMaterialView.Format(thickness) + " um as nm", v.LocationOf("thin_film_thickness", "thin_film_weight")));
                s.ThinFilmIor = v.ScalarInput("thin_film_ior", 1, 10);
                if ((v.Scalar("thin_film_weight") ?? 1) < 1)
                    v.Diagnostics.Add(Severity.Approximated, FbxInterpretationCodes.ParameterApproximated, v.LocationOf("thin_film_weight"),
                        "thin_film_weight " + FbxMaterialView.Format(v.Scalar("thin_film_weight") ?? 0) + " blends the film in partially.", "used the full film");
            }

            if ((v.Scalar("emission_weight") ?? 0) > 0 || v.Map("emission_color_map") != null || v.Map("emission_weight_map") != null)
            {
                s.EmissionColor = v.EmissionWithWeightMap(Color(v, "emission_color"), v.MapIfOn("emission_weight_map", "emission_weight_map_on"));
                if (s.EmissionColor != null) s.EmissionStrength = v.ScalarInput("emission_weight", 0, float.MaxValue) ?? SurfaceInput.Scalar(1, s.EmissionColor.Origin);
                var luminance = v.Prop("emission_luminance");
                var luminanceMap = v.MapIfOn("emission_luminance_map", "emission_luminance_map_on");
                if (luminance != null || luminanceMap != null)
                    v.Diagnostics.Add(Severity.Approximated, FbxInterpretationCodes.UnitsAssumed, (luminance?.Location ?? v.LocationOf("emission_weight")),
                        "emission_luminance " + (luminance?.Value.ToString() ?? "") + " nits" + (luminanceMap != null ? " with the map '" + luminanceMap.PathAsWritten + "'" : "") + " sets a physical brightness.",
                        "used emission_weight x emission_color as Octane's emission power; adjust the power to match the scene's exposure");
            }

            var opacityMap = v.MapIfOn("geometry_opacity_map", "geometry_opacity_map_on");
            var opacity = v.Scalar("geometry_opacity");
            if (opacityMap != null || opacity < 1) s.Opacity = v.WithMap(v.ScalarInput("geometry_opacity"), opacityMap, ColorSpace.Linear, false, TextureChannel.Luminance);

            var bump = v.MapIfOn("bump_map", "bump_map_on");
            if (bump != null)
            {
                var amount = v.Scalar("bump_map_amt") ?? 1f;
                v.BumpOrNormal(bump, amount, HeightScales.Bump * amount, "bump_map_amt " + FbxMaterialView.Format(amount));
            }
            v.Displacement("displacement_map", "displacement_map_on", "displacement_map_amt");
            v.Lost("base_diffuse_roughness", 0, "Oren-Nayar diffuse roughness has no pin");
        }

        private static SurfaceInput? Scalar(FbxMaterialView v, string name) => v.ScalarChannel(name, name + "_map", name + "_map_on", false);

        private static SurfaceInput? Color(FbxMaterialView v, string name) => v.ColorChannel(name, name + "_map", name + "_map_on", false);
    }
}

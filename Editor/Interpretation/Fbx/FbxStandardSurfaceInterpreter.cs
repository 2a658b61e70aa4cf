
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Source;
using MaterialConverter.Model.Surface;

namespace MaterialConverter.Interpretation.Fbx
{
    /// <summary>
    /// Autodesk Standard Surface in its three FBX spellings: Arnold aiStandardSurface from Maya (Maya|baseColor ...), Arnold
    /// from 3ds Max (snake_case, base_color ...) and Maya's standardSurface. The parameters are OpenPBR's ancestors, so most
    /// map one to one (ufbx ufbxi_arnold_shader_pbr_mapping / ufbxi_osl_standard_shader_pbr_mapping; Unity's Arnold
    /// preprocessors); a connected map replaces the value, as in Maya and 3ds Max.
    /// </summary>
    internal static class FbxStandardSurfaceInterpreter
    {
        public static void Interpret(FbxMaterialView v, bool snakeCase)
        {
            string N(string camel, string snake) => snakeCase ? snake : camel;
            var s = v.Surface;

            s.BaseWeight = Scalar(v, "base");
            s.BaseColor = Color(v, N("baseColor", "base_color"));
            s.Metalness = Scalar(v, "metalness");
            s.SpecularWeight = Scalar(v, "specular");
            s.SpecularColor = Color(v, N("specularColor", "specular_color"));
            s.SpecularRoughness = Scalar(v, N("specularRoughness", "specular_roughness"));
            s.SpecularIor = Scalar(v, N("specularIOR", "specular_IOR"), 1, 10);
            s.SpecularAnisotropy = Scalar(v, N("specularAnisotropy", "specular_anisotropy"));
            s.SpecularRotation = Scalar(v, N("specularRotation", "specular_rotation"));

            var transmission = v.Scalar("transmission") ?? 0;
            if (transmission > 0 || Texture(v, "transmission") != null)
            {
                s.TransmissionWeight = Scalar(v, "transmission");
                s.TransmissionColor = Color(v, N("transmissionColor", "transmission_color"));
                s.TransmissionDepth = Scalar(v, N("transmissionDepth", "transmission_depth"), 0, float.MaxValue);
                if ((v.Scalar(N("transmissionDepth", "transmission_depth")) ?? 0) > 0)
                    v.Diagnostics.Add(Severity.Approximated, FbxInterpretationCodes.UnitsAssumed, v.LocationOf(N("transmissionDepth", "transmission_depth")),
                        "transmission depth is in scene units.", "used as metres");
            }
            else
            {
                v.Inactive("transmission is 0", N("transmissionColor", "transmission_color"), N("transmissionColor", "transmission_color") + ".shader");
            }
            s.ThinWalled = v.Flag(N("thinWalled", "thin_walled")) == true;

            var subsurface = v.Scalar("subsurface") ?? 0;
            if (subsurface > 0 || Texture(v, "subsurface") != null)
            {
                s.SubsurfaceWeight = Scalar(v, "subsurface");
                s.SubsurfaceColor = Color(v, N("subsurfaceColor", "subsurface_color"));
                var radius = v.Color(N("subsurfaceRadius", "subsurface_radius"));
                var scale = v.Scalar(N("subsurfaceScale", "subsurface_scale")) ?? 1f;
                if (radius != null)
                    s.SubsurfaceRadius = SurfaceInput.Color(radius[0] * scale, radius[1] * scale, radius[2] * scale,
                        new ValueOrigin(v.Prefix + N("subsurfaceRadius x subsurfaceScale", "subsurface_radius x subsurface_scale"), v.LocationOf(N("subsurfaceRadius", "subsurface_radius"))));
            }
            else
            {
                v.Inactive("subsurface is 0", N("subsurfaceColor", "subsurface_color"), N("subsurfaceColor", "subsurface_color") + ".shader");
            }

            var coat = v.Scalar("coat") ?? 0;
            if (coat > 0 || Texture(v, "coat") != null)
            {
                s.CoatWeight = Scalar(v, "coat");
                s.CoatColor = Color(v, N("coatColor", "coat_color"));
                s.CoatRoughness = Scalar(v, N("coatRoughness", "coat_roughness"));
                s.CoatIor = Scalar(v, N("coatIOR", "coat_IOR"), 1, 10);
                var coatNormal = Texture(v, N("coatNormal", "coat_normal"));
                if (coatNormal != null) s.CoatNormal = new NormalMapInput(v.Reference(coatNormal, ColorSpace.Linear), 1, NormalConvention.OpenGl, FbxMaterialView.Origin(coatNormal));
                v.Lost(N("coatAnisotropy", "coat_anisotropy"), 0, "the coat's anisotropy has no pin");
                v.Lost(N("coatRotation", "coat_rotation"), 0, "the coat's anisotropy rotation has no pin");
                v.Lost(N("coatAffectColor", "coat_affect_color"), 0, "the coat's darkening of the base colour is not modelled");
                v.Lost(N("coatAffectRoughness", "coat_affect_roughness"), 0, "the coat's roughening of the base is not modelled");
            }
            else
            {
                v.Inactive("coat is 0", N("coatColor", "coat_color"), N("coatRoughness", "coat_roughness"), N("coatNormal", "coat_normal"));
            }

            var sheen = v.Scalar("sheen") ?? 0;
            if (sheen > 0 || Texture(v, "sheen") != null)
            {
                s.SheenWeight = Scalar(v, "sheen");
                s.SheenColor = Color(v, N("sheenColor", "sheen_color"));
                s.SheenRoughness = Scalar(v, N("sheenRoughness", "sheen_roughness"));
            }
            else
            {
                v.Inactive("sheen is 0", N("sheenColor", "sheen_color"), N("sheenRoughness", "sheen_roughness"));
            }

            var film = v.Scalar(N("thinFilmThickness", "thin_film_thickness")) ?? 0;
            if (film > 0)
            {
                // Standard Surface thin_film_thickness is in nanometres, as SurfaceDescription.ThinFilmThickness.
                s.ThinFilmThickness = Scalar(v, N("thinFilmThickness", "thin_film_thickness"), 0, 2000);
                s.ThinFilmIor = Scalar(v, N("thinFilmIOR", "thin_film_IOR"), 1, 10);
            }

            // Unity URP: emission colour x emission, used only when emission > 0.
            var emission = v.Scalar("emission") ?? 0;
            if (emission > 0)
            {
                s.EmissionColor = Color(v, N("emissionColor", "emission_color"));
                s.EmissionStrength = Scalar(v, "emission", 0, float.MaxValue);
            }
            else
            {
                v.Inactive("emission is 0", N("emissionColor", "emission_color"), N("emissionColor", "emission_color") + ".shader");
            }

            Opacity(v);
            var normal = Texture(v, N("normalCamera", "normal_camera"));
            if (normal != null) v.BumpOrNormal(normal, 1, HeightScales.Bump, "1");

            v.Lost(N("diffuseRoughness", "diffuse_roughness"), 0, "Oren-Nayar diffuse roughness has no pin");
            v.Lost(N("transmissionScatter", "transmission_scatter"), 0, "transmission scattering (a participating medium) is not converted");
            v.Lost(N("transmissionScatterAnisotropy", "transmission_scatter_anisotropy"), 0, "the medium's scattering anisotropy is not converted");
            v.Lost(N("transmissionDispersion", "transmission_dispersion"), 0, "dispersion has no pin in the surface description");
            v.Lost(N("transmissionExtraRoughness", "transmission_extra_roughness"), 0, "the extra transmission roughness has no pin");
            v.Lost(N("subsurfaceAnisotropy", "subsurface_anisotropy"), 0, "the subsurface scattering anisotropy has no pin");
            v.Lost(N("indirectDiffuse", "indirect_diffuse"), 1, "Arnold's indirect-light scale is a render trick without a physical counterpart");
            v.Lost(N("indirectSpecular", "indirect_specular"), 1, "Arnold's indirect-light scale is a render trick without a physical counterpart");
            v.Lost("aiEnableMatte", 0, "Arnold's matte mode holds out the object; use an Octane shadow catcher or matte material");
        }

        /// <summary>Opacity is a colour in Standard Surface; Unity URP uses its smallest channel (a coverage value).</summary>
        private static void Opacity(FbxMaterialView v)
        {
            var map = Texture(v, "opacity");
            var color = v.Color("opacity");
            if (map != null)
            {
                v.Surface.Opacity = SurfaceInput.FromTexture(v.Reference(map, ColorSpace.Linear, TextureChannel.Luminance), FbxMaterialView.Origin(map));
                return;
            }
            if (color == null) return;
            var min = System.Math.Min(color[0], System.Math.Min(color[1], color[2]));
            if (min < 1) v.Surface.Opacity = SurfaceInput.Scalar(FbxMaterialView.Clamp(min, 0, 1), new ValueOrigin(v.Prefix + "opacity (smallest channel)", v.LocationOf("opacity")));
            if (min < 1 && (color[0] != color[1] || color[1] != color[2]))
                v.Diagnostics.Add(Severity.Approximated, FbxInterpretationCodes.ParameterApproximated, v.LocationOf("opacity"),
                    v.Prefix + "opacity " + FbxMaterialView.Format(color) + " is coloured; Octane's opacity is a single value.", "used the smallest channel, as Unity does");
        }

        /// <summary>3ds Max exposes a map on a Standard Surface parameter as "name.shader" (Unity's Arnold preprocessor); Maya connects to the name.</summary>
        private static SourceTexture? Texture(FbxMaterialView v, string name) => v.Map(name) ?? v.Map(name + ".shader");

        private static SurfaceInput? Scalar(FbxMaterialView v, string name, float min = 0, float max = 1)
            => v.WithMap(v.ScalarInput(name, min, max), Texture(v, name), ColorSpace.Linear, false);

        private static SurfaceInput? Color(FbxMaterialView v, string name)
            => v.WithMap(v.ColorInput(name), Texture(v, name), ColorSpace.Srgb, false);
    }
}

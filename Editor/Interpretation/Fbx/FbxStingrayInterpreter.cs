using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Source;
using MaterialConverter.Model.Surface;

namespace MaterialConverter.Interpretation.Fbx
{
    /// <summary>
    /// Autodesk Interactive / Stingray PBS (Maya ShaderFX) -> SurfaceDescription, after Unity's built-in and URP
    /// preprocessors (anchors-mission.md §1.5): base_color, metallic, roughness, emissive x emissive_intensity, opacity and
    /// mask_threshold, each TEX_*_map used only when its use_*_map flag is on, and uv_offset (y negated) / uv_scale applied
    /// to every map.
    /// </summary>
    internal static class FbxStingrayInterpreter
    {
        public static void Interpret(FbxMaterialView v)
        {
            var s = v.Surface;
            s.BaseColor = v.WithMap(v.ColorInput("base_color"), Map(v, "color"), ColorSpace.Srgb, false);
            s.Metalness = v.WithMap(v.ScalarInput("metallic"), Map(v, "metallic"), ColorSpace.Linear, false);
            s.SpecularRoughness = v.WithMap(v.ScalarInput("roughness"), Map(v, "roughness"), ColorSpace.Linear, false);

            var emissive = Map(v, "emissive");
            var color = v.Color("emissive");
            var intensity = v.Scalar("emissive_intensity") ?? 1f;
            if (emissive != null || (color != null && !FbxMaterialView.IsZero(color) && intensity > 0))
            {
                s.EmissionColor = v.WithMap(v.ColorInput("emissive"), emissive, ColorSpace.Srgb, false);
                s.EmissionStrength = v.ScalarInput("emissive_intensity", 0, float.MaxValue) ?? SurfaceInput.Scalar(1, new ValueOrigin("default emissive_intensity 1", v.Material.Location));
            }

            var normal = Map(v, "normal");
            if (normal != null) s.Normal = new NormalMapInput(v.Reference(normal, ColorSpace.Linear), 1, NormalConvention.OpenGl, FbxMaterialView.Origin(normal));

            var opacityMap = Map(v, "opacity");
            var opacity = v.Scalar("opacity");
            if (opacityMap != null) s.Opacity = v.WithMap(v.ScalarInput("opacity"), opacityMap, ColorSpace.Linear, true, TextureChannel.Luminance);
            else if (opacity < 1) s.Opacity = v.ScalarInput("opacity");
            var threshold = v.Scalar("mask_threshold");
            if (threshold > 0) s.OpacityCutoff = threshold;

            var ao = Map(v, "ao");
            if (ao != null)
                v.Diagnostics.Add(Severity.Info, FbxInterpretationCodes.OcclusionLost, ao.Location,
                    ao.Slot + " '" + ao.PathAsWritten + "' is an ambient-occlusion map; Octane computes occlusion itself and Universal has no pin for it.", "not used");
            foreach (var slot in new[] { "TEX_global_diffuse_cube", "TEX_global_specular_cube", "TEX_brdf_lut" })
            {
                var lighting = v.Map(slot);
                if (lighting != null)
                    v.Diagnostics.Add(Severity.Info, FbxInterpretationCodes.LightingInputLost, lighting.Location,
                        lighting.Slot + " '" + lighting.PathAsWritten + "' is an image-based-lighting input of the real-time shader.", "not used; Octane lights the scene itself");
            }
        }

        /// <summary>TEX_name_map, gated by use_name_map (ufbx ufbxi_shaderfx_graph_pbr_mapping prefixes), with the material's uv_offset / uv_scale.</summary>
        private static SourceTexture? Map(FbxMaterialView v, string name)
        {
            var map = v.MapIfOn("TEX_" + name + "_map", "use_" + name + "_map");
            if (map == null) return null;
            var offset = v.Prop("uv_offset")?.Value.Numbers;
            var scale = v.Prop("uv_scale")?.Value.Numbers;
            var hasOffset = offset != null && offset.Length >= 2 && (offset[0] != 0 || offset[1] != 0);
            var hasScale = scale != null && scale.Length >= 2 && (scale[0] != 1 || scale[1] != 1);
            if (!hasOffset && !hasScale) return map;
            // The shader's own tiling: texcoord = uv * uv_scale + uv_offset, with V pointing down (Unity negates y).
            var copy = new SourceTexture(map.Slot, map.PathAsWritten, map.Location)
            {
                ResolvedPath = map.ResolvedPath,
                ResolvedHow = map.ResolvedHow,
                Channel = map.Channel,
                Clamp = map.Clamp,
                UvScale = new[] { hasScale ? 1 / scale![0] : 1, hasScale ? 1 / scale![1] : 1, 1 },
                UvOffset = new[] { hasOffset ? -offset![0] / (hasScale ? scale![0] : 1) : 0, hasOffset ? offset![1] / (hasScale ? scale![1] : 1) : 0, 0 },
            };
            copy.Options.AddRange(map.Options);
            return copy;
        }
    }
}



using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Source;
using MaterialConverter.Model.Surface;

namespace MaterialConverter.Interpretation.Fbx
{
    /// <summary>
    /// 3ds Max PBR Material (3dsMax|main|*), both workflows (ufbx ufbxi_3ds_max_pbr_metal_rough_pbr_mapping and
    /// _spec_gloss_pbr_mapping; maps are "name_map", except Roughness_Map). useGlossiness 1 means the roughness value and
    /// map hold glossiness (ufbx: roughness-as-glossiness when useGlossiness is near 1), 2 means roughness. The spec/gloss
    /// workflow has no metalness: its specular colour becomes a specular tint over a dielectric.
    /// </summary>
    internal static class FbxMaxPbrInterpreter
    {
        public static void Interpret(FbxMaterialView v, bool specGloss)
        {
            var s = v.Surface;
            v.Skip(slot => slot.IndexOf('|') < 0, "repeat the PBR Material's maps on the classic Phong fallback slots");
            var baseName = v.Prop("baseColor") != null ? "baseColor" : "base_color";
            s.BaseColor = v.WithMap(v.ColorInput(baseName), v.Map("base_color_map"), ColorSpace.Srgb, false);

            if (specGloss)
            {
                var specularName = v.Prop("Specular") != null ? "Specular" : "specular";
                var specular = v.WithMap(v.ColorInput(specularName), v.Map("specular_map") ?? v.Map("Specular_Map"), ColorSpace.Srgb, false);
                if (specular != null)
                {
                    var color = specular.Constant;
                    var max = color != null ? System.Math.Max(color[0], System.Math.Max(color[1], color[2])) : 1f;
                    s.SpecularColor = color != null && max > 0 && specular.Texture == null ? SurfaceInput.Color(color[0] / max, color[1] / max, color[2] / max, specular.Origin) : specular;
                    // The specular colour is F0: weight 1 is the IOR's 0.04, and a brighter colour raises the IOR.
                    if (!DielectricReflectance.Apply(s, max, specular.Origin))
                        v.Diagnostics.Add(Severity.Approximated, FbxInterpretationCodes.ValueClamped, specular.Origin.Location,
                            specularName + " peaks at " + FbxMaterialView.Format(max) + ", an F0 no dielectric IOR up to Octane's 8 reaches.", "used IOR 8 (F0 0.6)");
                }
                s.Metalness = SurfaceInput.Scalar(0, new ValueOrigin("spec/gloss workflow (no metalness)", v.Material.Location));
                s.SpecularRoughness = Glossiness(v, "glossiness", v.Map("glossiness_map") ?? v.Map("Glossiness_Map"), true);
                v.Diagnostics.Add(Severity.Approximated, FbxInterpretationCodes.SpecGlossApproximated, v.Material.Location,
                    "'" + v.Material.Name + "' uses the specular/glossiness workflow.",
                    "diffuse as base colour over a dielectric, the specular colour as tint and weight (F0 0.04 = weight 1), roughness = 1 - glossiness; metals will look dielectric");
            }
            else
            {
                s.Metalness = v.WithMap(v.ScalarInput("metalness"), v.Map("metalness_map"), ColorSpace.Linear, false);
                var mode = v.Scalar("useGlossiness");
                var glossiness = mode != null && mode >= 0.5f && mode <= 1.5f;
                s.SpecularRoughness = Glossiness(v, "roughness", v.Map("Roughness_Map") ?? v.Map("roughness_map"), glossiness);
            }

            var emitMap = v.Map("emit_color_map");
            var emit = v.Color("emit_color");
            if (emitMap != null || (emit != null && !FbxMaterialView.IsZero(emit)))
            {
                s.EmissionColor = v.WithMap(v.ColorInput("emit_color"), emitMap, ColorSpace.Srgb, false);
                s.EmissionStrength = SurfaceInput.Scalar(1, s.EmissionColor!.Origin);
            }

            var normal = v.Map("norm_map");
            if (normal != null)
            {
                var flipSetting = v.Material.Find("3dsMax|settings|normal_flip_green");
                var flip = flipSetting?.Value.Scalar() == 1;
                if (v.Material.Find("3dsMax|settings|normal_flip_red")?.Value.Scalar() == 1)
                    v.Diagnostics.Add(Severity.Lost, FbxInterpretationCodes.ParameterLost, (v.Material.Find("3dsMax|settings|normal_flip_red")?.Location ?? v.Material.Location),
                        "normal_flip_red is on: the normal map's red channel is flipped.", "not applied; only a flipped green channel can be converted");
                s.Normal = new NormalMapInput(v.Reference(normal, ColorSpace.Linear), v.Scalar("bump_map_amt") ?? 1, flip ? NormalConvention.DirectX : NormalConvention.OpenGl,
                    FbxMaterialView.Origin(normal), flipSetting != null);
            }

            var opacity = v.Map("opacity_map");
            if (opacity != null) s.Opacity = SurfaceInput.FromTexture(v.Reference(opacity, ColorSpace.Linear, TextureChannel.Luminance), FbxMaterialView.Origin(opacity));

            var displacement = v.Map("displacement_map");
            if (displacement != null)
            {
                var amount = v.Scalar("displacement_amt") ?? 1f;
                s.Displacement = new DisplacementInput(v.Reference(displacement, ColorSpace.Linear), HeightScales.Displacement * amount, 0, new ValueOrigin(displacement.Slot + " x displacement_amt", displacement.Location));
                v.Diagnostics.Add(Severity.Approximated, FbxInterpretationCodes.DisplacementScaleAssumed, displacement.Location,
                    "displacement_amt " + FbxMaterialView.Format(amount) + " is in scene units.", "used " + FbxMaterialView.Format(HeightScales.Displacement * amount) + " m (Octane's default amount x the value), mid level 0");
            }

            var ao = v.Map("ao_map");
            if (ao != null)
                v.Diagnostics.Add(Severity.Info, FbxInterpretationCodes.OcclusionLost, ao.Location,
                    ao.Slot + " '" + ao.PathAsWritten + "' is an ambient-occlusion map; Octane computes occlusion itself and Universal has no pin for it.", "not used");
        }

        private static SurfaceInput? Glossiness(FbxMaterialView v, string name, SourceTexture? map, bool isGlossiness)
        {
            var input = v.WithMap(v.ScalarInput(name), map, ColorSpace.Linear, false);
            if (input == null || !isGlossiness) return input;
            v.Diagnostics.Add(Severity.Info, FbxInterpretationCodes.GlossinessInverted, v.Prop(name)?.Location ?? map!.Location,
                v.Prefix + name + (map != null ? " and its map hold" : " holds") + " glossiness" + (v.Prop("useGlossiness") != null ? " (useGlossiness " + FbxMaterialView.Format(v.Scalar("useGlossiness") ?? 0) + ")" : "") + ".",
                "roughness = 1 - glossiness");
            if (input.Texture != null)
            {
                input.Texture.Invert = !input.Texture.Invert;
                return SurfaceInput.FromTexture(input.Texture, new ValueOrigin(input.Origin.Source + " (inverted glossiness)", input.Origin.Location));
            }
            return SurfaceInput.Scalar(1 - input.ScalarOr(0), new ValueOrigin("1 - " + input.Origin.Source, input.Origin.Location));
        }
    }
}

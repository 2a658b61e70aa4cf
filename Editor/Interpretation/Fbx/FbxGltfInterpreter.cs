
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Source;
using MaterialConverter.Model.Surface;

namespace MaterialConverter.Interpretation.Fbx
{
    /// <summary>
    /// 3ds Max glTF Material (3dsMax|main|* and 3dsMax|extension|*, maps "nameMap"; ufbx ufbxi_gltf_material_pbr_mapping)
    /// -> SurfaceDescription with glTF's own semantics: a factor multiplies its texture (glTF 2.0 §3.9), the extensions
    /// count only while their enable* switch is on, and a clearcoat map reads R, a clearcoat roughness map G
    /// (KHR_materials_clearcoat).
    /// </summary>
    internal static class FbxGltfInterpreter
    {
        public static void Interpret(FbxMaterialView v)
        {
            var s = v.Surface;
            v.Skip(slot => slot.IndexOf('|') < 0, "repeat the glTF Material's maps on the classic Phong fallback slots");
            s.BaseColor = v.ColorChannel("main|baseColor", "main|baseColorMap", null, true);
            s.Metalness = v.ScalarChannel("main|metalness", "main|metalnessMap", null, true);
            s.SpecularRoughness = v.ScalarChannel("main|roughness", "main|roughnessMap", null, true);

            var normal = v.Map("main|normalMap");
            if (normal != null) s.Normal = new NormalMapInput(v.Reference(normal, ColorSpace.Linear), v.Scalar("main|normal") ?? 1, NormalConvention.OpenGl, FbxMaterialView.Origin(normal), true);

            var emissionMap = v.Map("main|emissionMap");
            var emission = v.Color("main|emissionColor") ?? v.Color("main|emission");
            if (emissionMap != null || (emission != null && !FbxMaterialView.IsZero(emission)))
            {
                s.EmissionColor = v.WithMap(v.ColorInput(v.Prop("main|emissionColor") != null ? "main|emissionColor" : "main|emission"), emissionMap, ColorSpace.Srgb, true);
                s.EmissionStrength = SurfaceInput.Scalar(1, s.EmissionColor!.Origin);
            }

            Alpha(v);
            if (v.Flag("main|DoubleSided") == true) s.DoubleSided = true;

            var ao = v.Map("main|ambientOcclusionMap");
            if (ao != null)
                v.Diagnostics.Add(Severity.Info, FbxInterpretationCodes.OcclusionLost, ao.Location,
                    ao.Slot + " '" + ao.PathAsWritten + "' is an ambient-occlusion map; Octane computes occlusion itself and Universal has no pin for it.", "not used");

            if (v.Flag("extension|unlit") == true)
                v.Diagnostics.Add(Severity.Approximated, FbxInterpretationCodes.UnlitApproximated, v.LocationOf("extension|unlit"),
                    "The material is unlit (KHR_materials_unlit).", "shaded it as an ordinary surface; use an Octane diffuse material with emission for a flat look");

            Extension(v, "extension|enableClearCoat", () =>
            {
                s.CoatWeight = v.ScalarChannel("extension|clearcoat", "extension|clearcoatMap", null, true, 0, 1, TextureChannel.Red);
                s.CoatRoughness = v.ScalarChannel("extension|clearcoatRoughness", "extension|clearcoatRoughnessMap", null, true, 0, 1, TextureChannel.Green);
                var coatNormal = v.Map("extension|clearcoatNormalMap");
                if (coatNormal != null)
                    s.CoatNormal = new NormalMapInput(v.Reference(coatNormal, ColorSpace.Linear), v.Scalar("extension|clearcoatNormal") ?? 1, NormalConvention.OpenGl, FbxMaterialView.Origin(coatNormal), true);
            });
            Extension(v, "extension|enableSheen", () =>
            {
                // KHR_materials_sheen has no weight: the sheen colour is its strength.
                s.SheenColor = v.ColorChannel("extension|sheenColor", "extension|sheenColorMap", null, true);
                s.SheenWeight = SurfaceInput.Scalar(1, new ValueOrigin("extension|enableSheen", v.LocationOf("extension|enableSheen")));
                s.SheenRoughness = v.ScalarChannel("extension|sheenRoughness", "extension|sheenRoughnessMap", null, true);
            });
            Extension(v, "extension|enableSpecular", () =>
            {
                s.SpecularWeight = v.ScalarChannel(v.Prop("extension|Specular") != null ? "extension|Specular" : "extension|specular", "extension|specularMap", null, true);
                s.SpecularColor = v.ColorChannel(v.Prop("extension|specularColor") != null ? "extension|specularColor" : "extension|specularcolor", "extension|specularColorMap", null, true);
            });
            Extension(v, "extension|enableTransmission", () =>
                s.TransmissionWeight = v.ScalarChannel("extension|transmission", "extension|transmissionMap", null, true));
            Extension(v, "extension|enableIndexOfRefraction", () =>
                s.SpecularIor = v.ScalarInput("extension|indexOfRefraction", 1, 10));
            Extension(v, "extension|enableVolume", () =>
            {
                // KHR_materials_volume: light is tinted to attenuationColor after attenuationDistance, OpenPBR's transmission colour and depth.
                var distance = v.Scalar("extension|volumeDistance") ?? 0;
                if (distance > 0)
                {
                    s.TransmissionColor = v.ColorInput("extension|volumeColor");
                    s.TransmissionDepth = v.ScalarInput("extension|volumeDistance", 0, float.MaxValue);
                }
                var thickness = v.Map("extension|volumeThicknessMap");
                v.Diagnostics.Add(Severity.Info, FbxInterpretationCodes.ParameterNotNeeded, v.LocationOf("extension|volumeThickness", "extension|enableVolume"),
                    "The volume thickness " + FbxMaterialView.Format(v.Scalar("extension|volumeThickness") ?? 0) + (thickness != null ? " and its map " + thickness.Slot + " '" + thickness.PathAsWritten + "'" : "")
                    + " describe the mesh for rasterisers; a path tracer measures the real thickness.", "not used");
            });
        }

        private static void Extension(FbxMaterialView v, string enable, System.Action apply)
        {
            if (v.Flag(enable) == true) apply();
        }

        /// <summary>The base colour's alpha and the alpha map give opacity; the alpha mode itself is not interpreted.</summary>
        private static void Alpha(FbxMaterialView v)
        {
            var s = v.Surface;
            var map = v.Map("main|AlphaMap") ?? v.Map("main|alphaMap");
            var baseColor = v.Prop("main|baseColor")?.Value.Numbers;
            var alpha = baseColor != null && baseColor.Length >= 4 ? (float)baseColor[3] : 1f;
            var mode = v.Prop("main|alphaMode");
            if (map != null)
                s.Opacity = alpha < 1
                    ? SurfaceInput.Product(new[] { alpha }, v.Reference(map, ColorSpace.Linear, TextureChannel.Luminance), new ValueOrigin("main|baseColor alpha x " + map.Slot, map.Location))
                    : SurfaceInput.FromTexture(v.Reference(map, ColorSpace.Linear, TextureChannel.Luminance), FbxMaterialView.Origin(map));
            else if (alpha < 1)
                s.Opacity = SurfaceInput.Scalar(FbxMaterialView.Clamp(alpha, 0, 1), new ValueOrigin("main|baseColor alpha", v.LocationOf("main|baseColor")));
            if (s.Opacity != null && mode != null)
                v.Diagnostics.Add(Severity.Approximated, FbxInterpretationCodes.ParameterApproximated, mode.Location,
                    "main|alphaMode " + mode.Value + " with alphaCutoff " + FbxMaterialView.Format(v.Scalar("main|alphaCutoff") ?? 0.5f) + " chooses blending or a cut-out in the glTF material.",
                    "used the alpha as soft opacity");
        }
    }
}

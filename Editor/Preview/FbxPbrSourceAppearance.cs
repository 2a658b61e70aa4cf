using System;
using MaterialConverter.Model;
using MaterialConverter.Model.Source;
using MaterialConverter.Model.Surface;

namespace MaterialConverter.Preview
{
    /// <summary>
    /// The physically based FBX shaders as their applications define them, for the source swatch: parameter names from
    /// Unity's preprocessors and ufbx's shader mappings (anchors-mission.md §1.5-1.7), defaults from each shader's own
    /// definition, used when a value is absent or not a finite number. Maya, 3ds Max and Stingray let a connected map replace
    /// its value; glTF multiplies its factors into its maps.
    /// </summary>
    internal static class FbxPbrSourceAppearance
    {
        private static readonly float[] s_White = { 1, 1, 1 };

        /// <summary>Arnold / Maya standardSurface, 3ds Max Physical, PBR Material and OpenPBR: all drawn with Standard Surface's model.</summary>
        public static SurfaceDescription StandardSurfaceFamily(SourceMaterial m, FbxSourceModel model)
        {
            switch (model)
            {
                case FbxSourceModel.StandardSurfaceMax:
                    return StandardSurface(new FbxSourceValues(m, ArnoldMaxPrefix(m)), true);
                case FbxSourceModel.StandardSurfaceMaya:
                    return StandardSurface(new FbxSourceValues(m, "Maya|"), false);
                case FbxSourceModel.MaxPhysical:
                    return Physical(new FbxSourceValues(m, "3dsMax|Parameters|"));
                case FbxSourceModel.MaxOpenPbr:
                    return OpenPbr(new FbxSourceValues(m, "3dsMax|Parameters|"));
                default:
                    return MaxPbr(new FbxSourceValues(m, "3dsMax|main|"), model == FbxSourceModel.MaxPbrSpecGloss);
            }
        }

        /// <summary>
        /// Autodesk Standard Surface (spec v1.0 defaults: base 0.8, base colour 1, specular 1, roughness 0.2, IOR 1.5, coat
        /// roughness 0.1, sheen roughness 0.3); opacity is a colour, drawn as its mean. Maya names are camelCase, 3ds Max's
        /// snake_case with a map on "name.shader".
        /// </summary>
        private static SurfaceDescription StandardSurface(FbxSourceValues v, bool snakeCase)
        {
            string N(string camel, string snake) => snakeCase ? snake : camel;
            SourceTexture? MapOf(string name) => v.Map(name) ?? v.Map(name + ".shader");
            SurfaceInput Scalar(string name, float fallback) => FbxSourceValues.Replaced(new[] { v.ScalarOr(name, fallback) }, MapOf(name), ColorSpace.Linear);
            SurfaceInput Color(string name, float[] fallback) => FbxSourceValues.Replaced(v.ColorOr(name, fallback), MapOf(name), ColorSpace.Srgb);
            bool On(string weight) => v.ScalarOr(weight, 0) > 0 || MapOf(weight) != null;

            var s = New(v, "Autodesk Standard Surface");
            s.BaseWeight = Scalar("base", 0.8f);
            s.BaseColor = Color(N("baseColor", "base_color"), s_White);
            s.Metalness = Scalar("metalness", 0);
            s.SpecularWeight = Scalar("specular", 1);
            s.SpecularColor = Color(N("specularColor", "specular_color"), s_White);
            s.SpecularRoughness = Scalar(N("specularRoughness", "specular_roughness"), 0.2f);
            s.SpecularIor = FbxSourceValues.Constant(Ior(v.Scalar(N("specularIOR", "specular_IOR")), 1.5f));
            s.SpecularAnisotropy = Scalar(N("specularAnisotropy", "specular_anisotropy"), 0);
            if (On("transmission"))
            {
                s.TransmissionWeight = Scalar("transmission", 0);
                s.TransmissionColor = Color(N("transmissionColor", "transmission_color"), s_White);
            }
            s.ThinWalled = v.Flag(N("thinWalled", "thin_walled")) == true;
            if (On("subsurface")) s.SubsurfaceWeight = Scalar("subsurface", 0);
            if (On("coat"))
            {
                s.CoatWeight = Scalar("coat", 0);
                s.CoatColor = Color(N("coatColor", "coat_color"), s_White);
                s.CoatRoughness = Scalar(N("coatRoughness", "coat_roughness"), 0.1f);
                s.CoatIor = FbxSourceValues.Constant(Ior(v.Scalar(N("coatIOR", "coat_IOR")), 1.5f));
            }
            if (On("sheen"))
            {
                s.SheenWeight = Scalar("sheen", 0);
                s.SheenColor = Color(N("sheenColor", "sheen_color"), s_White);
                s.SheenRoughness = Scalar(N("sheenRoughness", "sheen_roughness"), 0.3f);
            }
            if (v.ScalarOr(N("thinFilmThickness", "thin_film_thickness"), 0) > 0) s.ThinFilmThickness = FbxSourceValues.Constant(v.ScalarOr(N("thinFilmThickness", "thin_film_thickness"), 0));
            if (On("emission"))
            {
                s.EmissionColor = Color(N("emissionColor", "emission_color"), s_White);
                s.EmissionStrength = Scalar("emission", 0);
            }
            var opacityMap = MapOf("opacity");
            var opacity = FbxSourceValues.Mean(v.ColorOr("opacity", s_White));
            if (opacityMap != null) s.Opacity = SurfaceInput.FromTexture(FbxSourceValues.Texture(opacityMap, ColorSpace.Linear, TextureChannel.Luminance), ValueOrigin.Default);
            else if (opacity < 1) s.Opacity = FbxSourceValues.Constant(ValueMath.Clamp01(opacity));
            s.Normal = Normal(MapOf(N("normalCamera", "normal_camera")), 1, false);
            return s;
        }

        /// <summary>
        /// 3ds Max Physical Material (defaults from its UI: base weight 1, base colour 0.5, reflectivity 1, roughness 0, IOR
        /// 1.52, coat IOR 1.52); each name_map replaces its value while name_map_on is set, *_inv makes a roughness a glossiness.
        /// Emission is emit_color x emission (emit_luminance and emit_kelvin are photometric and not drawn).
        /// </summary>
        private static SurfaceDescription Physical(FbxSourceValues v)
        {
            SurfaceInput Scalar(string name, float fallback) => FbxSourceValues.Replaced(new[] { v.ScalarOr(name, fallback) }, v.MapIfOn(name + "_map", name + "_map_on"), ColorSpace.Linear);
            SurfaceInput Color(string name, float[] fallback) => FbxSourceValues.Replaced(v.ColorOr(name, fallback), v.MapIfOn(name + "_map", name + "_map_on"), ColorSpace.Srgb);
            bool On(string weight) => v.ScalarOr(weight, 0) > 0 || v.MapIfOn(weight + "_map", weight + "_map_on") != null;

            var s = New(v, "3ds Max Physical Material");
            s.BaseWeight = Scalar("base_weight", 1);
            s.BaseColor = Color("base_color", FbxSourceValues.Grey(0.5f));
            s.Metalness = Scalar("metalness", 0);
            s.SpecularWeight = Scalar("reflectivity", 1);
            s.SpecularColor = Color("refl_color", s_White);
            s.SpecularRoughness = Glossy(v, "roughness", "roughness_map", "roughness_map_on", v.Flag("roughness_inv") == true, 0);
            s.SpecularIor = FbxSourceValues.Constant(Ior(v.Scalar("trans_ior"), 1.52f));
            s.SpecularAnisotropy = Scalar("anisotropy", 0);
            if (On("transparency"))
            {
                s.TransmissionWeight = Scalar("transparency", 0);
                s.TransmissionColor = Color("trans_color", s_White);
            }
            s.ThinWalled = v.Flag("thin_walled") == true;
            if (On("scattering")) s.SubsurfaceWeight = Scalar("scattering", 0);
            var coating = v.Prop("coating") != null ? "coating" : "coat";
            if (v.ScalarOr(coating, 0) > 0 || v.MapIfOn("coat_map", "coat_map_on") != null)
            {
                s.CoatWeight = FbxSourceValues.Replaced(new[] { v.ScalarOr(coating, 0) }, v.MapIfOn("coat_map", "coat_map_on"), ColorSpace.Linear);
                s.CoatColor = Color("coat_color", s_White);
                s.CoatRoughness = Glossy(v, "coat_roughness", "coat_rough_map", "coat_rough_map_on", v.Flag("coat_roughness_inv") == true, 0);
                s.CoatIor = FbxSourceValues.Constant(Ior(v.Scalar("coat_ior"), 1.52f));
            }
            if (On("sheen"))
            {
                s.SheenWeight = Scalar("sheen", 0);
                s.SheenColor = Color("sheen_color", s_White);
                s.SheenRoughness = FbxSourceValues.Replaced(new[] { v.ScalarOr("sheen_roughness", 0.3f) }, v.MapIfOn("sheen_rough_map", "sheen_rough_map_on"), ColorSpace.Linear);
            }
            if (On("thin_film")) s.ThinFilmThickness = FbxSourceValues.Constant(v.ScalarOr("thin_film_thickness", 0));
            if (v.ScalarOr("emission", 0) > 0 || v.MapIfOn("emit_color_map", "emit_color_map_on") != null)
            {
                s.EmissionColor = Color("emit_color", s_White);
                s.EmissionStrength = FbxSourceValues.Constant(Math.Max(0, v.ScalarOr("emission", 1)));
            }
            var cutout = v.MapIfOn("cutout_map", "cutout_map_on");
            if (cutout != null) s.Opacity = SurfaceInput.FromTexture(FbxSourceValues.Texture(cutout, ColorSpace.Linear, TextureChannel.Luminance), ValueOrigin.Default);
            var bump = v.MapIfOn("bump_map", "bump_map_on");
            if (bump != null) s.Bump = new BumpInput(FbxSourceValues.Texture(bump, ColorSpace.Linear), FbxSourceAppearance.BumpHeight * v.ScalarOr("bump_map_amt", 0.3f), ValueOrigin.Default);
            return s;
        }

        /// <summary>
        /// 3ds Max OpenPBR Material (OpenPBR 1.0 defaults: base 0.8, specular roughness 0.3, IOR 1.5, coat IOR 1.6, fuzz
        /// roughness 0.5); each name_map replaces its value while name_map_on is set. Emission is emission_color x
        /// emission_weight; emission_luminance (nits) is photometric and not drawn.
        /// </summary>
        private static SurfaceDescription OpenPbr(FbxSourceValues v)
        {
            SourceTexture? MapOf(string name) => v.MapIfOn(name + "_map", name + "_map_on");
            SurfaceInput Scalar(string name, float fallback) => FbxSourceValues.Replaced(new[] { v.ScalarOr(name, fallback) }, MapOf(name), ColorSpace.Linear);
            SurfaceInput Color(string name, float[] fallback) => FbxSourceValues.Replaced(v.ColorOr(name, fallback), MapOf(name), ColorSpace.Srgb);
            bool On(string weight) => v.ScalarOr(weight, 0) > 0 || MapOf(weight) != null;

            var s = New(v, "OpenPBR Surface");
            s.BaseWeight = Scalar("base_weight", 1);
            s.BaseColor = Color("base_color", FbxSourceValues.Grey(0.8f));
            s.Metalness = Scalar("base_metalness", 0);
            s.SpecularWeight = Scalar("specular_weight", 1);
            s.SpecularColor = Color("specular_color", s_White);
            s.SpecularRoughness = Scalar("specular_roughness", 0.3f);
            s.SpecularIor = FbxSourceValues.Constant(Ior(v.Scalar("specular_ior"), 1.5f));
            s.SpecularAnisotropy = Scalar("specular_roughness_anisotropy", 0);
            if (On("transmission_weight"))
            {
                s.TransmissionWeight = Scalar("transmission_weight", 0);
                s.TransmissionColor = Color("transmission_color", s_White);
            }
            s.ThinWalled = v.Flag("geometry_thin_walled") == true;
            if (On("subsurface_weight")) s.SubsurfaceWeight = Scalar("subsurface_weight", 0);
            if (On("coat_weight"))
            {
                s.CoatWeight = Scalar("coat_weight", 0);
                s.CoatColor = Color("coat_color", s_White);
                s.CoatRoughness = Scalar("coat_roughness", 0);
                s.CoatIor = FbxSourceValues.Constant(Ior(v.Scalar("coat_ior"), 1.6f));
            }
            if (On("fuzz_weight"))
            {
                s.SheenWeight = Scalar("fuzz_weight", 0);
                s.SheenColor = Color("fuzz_color", s_White);
                s.SheenRoughness = Scalar("fuzz_roughness", 0.5f);
            }
            if (On("thin_film_weight")) s.ThinFilmThickness = FbxSourceValues.Constant(v.ScalarOr("thin_film_thickness", 0.5f) * 1000);
            if (On("emission_weight") || MapOf("emission_color") != null)
            {
                s.EmissionColor = Color("emission_color", s_White);
                s.EmissionStrength = Scalar("emission_weight", 1);
            }
            var opacityMap = MapOf("geometry_opacity");
            var opacity = v.ScalarOr("geometry_opacity", 1);
            if (opacityMap != null) s.Opacity = SurfaceInput.FromTexture(FbxSourceValues.Texture(opacityMap, ColorSpace.Linear, TextureChannel.Luminance), ValueOrigin.Default);
            else if (opacity < 1) s.Opacity = FbxSourceValues.Constant(ValueMath.Clamp01(opacity));
            var bump = MapOf("bump");
            if (bump != null) s.Bump = new BumpInput(FbxSourceValues.Texture(bump, ColorSpace.Linear), FbxSourceAppearance.BumpHeight * v.ScalarOr("bump_map_amt", 1), ValueOrigin.Default);
            return s;
        }

        /// <summary>
        /// 3ds Max PBR Material, a scripted wrapper over the Physical Material. Metal/rough: metalness, roughness (useGlossiness
        /// 1 = the value and Roughness_Map hold glossiness). Spec/gloss: the specular colour is the F0 itself, drawn as the IOR
        /// whose Fresnel gives its brightest channel with the colour as tint, over a dielectric; glossiness is 1 - roughness.
        /// </summary>
        private static SurfaceDescription MaxPbr(FbxSourceValues v, bool specGloss)
        {
            var s = New(v, specGloss ? "3ds Max PBR Material (Spec/Gloss)" : "3ds Max PBR Material (Metal/Rough)");
            s.BaseColor = FbxSourceValues.Replaced(v.Color("base_color") ?? v.ColorOr("baseColor", FbxSourceValues.Grey(0.5f)), v.Map("base_color_map"), ColorSpace.Srgb);
            if (specGloss)
            {
                var specular = v.Color("Specular") ?? v.ColorOr("specular", FbxSourceValues.Grey(0.04f));
                var f0 = Math.Min(0.99f, Math.Max(0, FbxSourceValues.Max(specular)));
                var tint = f0 > 0 ? FbxSourceValues.Scaled(specular, 1 / f0) : s_White;
                s.SpecularColor = FbxSourceValues.Replaced(tint, v.Map("specular_map") ?? v.Map("Specular_Map"), ColorSpace.Srgb);
                s.SpecularIor = FbxSourceValues.Constant(Fresnel.IorFromF0(f0));
                s.Metalness = FbxSourceValues.Constant(0);
                s.SpecularRoughness = Glossy(v, "glossiness", v.Map("glossiness_map") != null ? "glossiness_map" : "Glossiness_Map", null, true, 0.5f);
            }
            else
            {
                s.Metalness = FbxSourceValues.Replaced(new[] { v.ScalarOr("metalness", 0) }, v.Map("metalness_map"), ColorSpace.Linear);
                var mode = v.ScalarOr("useGlossiness", 2);
                s.SpecularRoughness = Glossy(v, "roughness", v.Map("Roughness_Map") != null ? "Roughness_Map" : "roughness_map", null, mode >= 0.5f && mode <= 1.5f, 0.5f);
            }
            var emitMap = v.Map("emit_color_map");
            var emit = v.ColorOr("emit_color", FbxSourceValues.Grey(0));
            if (emitMap != null || FbxSourceValues.Max(emit) > 0) s.EmissionColor = FbxSourceValues.Replaced(emit, emitMap, ColorSpace.Srgb);
            var flipGreen = v.Material.Find("3dsMax|settings|normal_flip_green")?.Value.Scalar() == 1;
            s.Normal = Normal(v.Map("norm_map"), v.ScalarOr("bump_map_amt", 1), flipGreen);
            var opacity = v.Map("opacity_map");
            if (opacity != null) s.Opacity = SurfaceInput.FromTexture(FbxSourceValues.Texture(opacity, ColorSpace.Linear, TextureChannel.Luminance), ValueOrigin.Default);
            return s;
        }

        /// <summary>
        /// 3ds Max glTF Material with glTF 2.0's semantics: factors (defaults 1) multiply their maps, base colour alpha x
        /// AlphaMap is the opacity, and an extension counts only while its enable* switch is on (KHR_materials_clearcoat reads
        /// R / G, sheen has no weight, specular and IOR as KHR_materials_specular / _ior).
        /// </summary>
        public static SurfaceDescription Gltf(SourceMaterial m)
        {
            var v = new FbxSourceValues(m, "3dsMax|");
            var s = New(v, "3ds Max glTF Material");
            s.BaseColor = FbxSourceValues.Multiplied(v.ColorOr("main|baseColor", s_White), v.Map("main|baseColorMap"), ColorSpace.Srgb);
            s.Metalness = FbxSourceValues.Multiplied(new[] { v.ScalarOr("main|metalness", 1) }, v.Map("main|metalnessMap"), ColorSpace.Linear);
            s.SpecularRoughness = FbxSourceValues.Multiplied(new[] { v.ScalarOr("main|roughness", 1) }, v.Map("main|roughnessMap"), ColorSpace.Linear);
            var normal = v.Map("main|normalMap");
            if (normal != null) s.Normal = new NormalMapInput(FbxSourceValues.Texture(normal, ColorSpace.Linear), v.ScalarOr("main|normal", 1), NormalConvention.OpenGl, ValueOrigin.Default);
            var emissionName = v.Prop("main|emissionColor") != null ? "main|emissionColor" : "main|emission";
            var emissionMap = v.Map("main|emissionMap");
            var emission = v.ColorOr(emissionName, FbxSourceValues.Grey(0));
            if (emissionMap != null || FbxSourceValues.Max(emission) > 0) s.EmissionColor = FbxSourceValues.Multiplied(emission, emissionMap, ColorSpace.Srgb);

            var rgba = v.Prop("main|baseColor")?.Value.Numbers;
            var alpha = rgba != null && rgba.Length >= 4 && !double.IsNaN(rgba[3]) ? ValueMath.Clamp01((float)rgba[3]) : 1f;
            var alphaMap = v.Map("main|AlphaMap") ?? v.Map("main|alphaMap");
            if (alphaMap != null) s.Opacity = FbxSourceValues.Multiplied(new[] { alpha }, alphaMap, ColorSpace.Linear, TextureChannel.Luminance);
            else if (alpha < 1) s.Opacity = FbxSourceValues.Constant(alpha);

            if (v.Flag("extension|enableClearCoat") == true)
            {
                s.CoatWeight = FbxSourceValues.Multiplied(new[] { v.ScalarOr("extension|clearcoat", 0) }, v.Map("extension|clearcoatMap"), ColorSpace.Linear, TextureChannel.Red);
                s.CoatRoughness = FbxSourceValues.Multiplied(new[] { v.ScalarOr("extension|clearcoatRoughness", 0) }, v.Map("extension|clearcoatRoughnessMap"), ColorSpace.Linear, TextureChannel.Green);
            }
            if (v.Flag("extension|enableSheen") == true)
            {
                s.SheenWeight = FbxSourceValues.Constant(1);
                s.SheenColor = FbxSourceValues.Multiplied(v.ColorOr("extension|sheenColor", FbxSourceValues.Grey(0)), v.Map("extension|sheenColorMap"), ColorSpace.Srgb);
                s.SheenRoughness = FbxSourceValues.Multiplied(new[] { v.ScalarOr("extension|sheenRoughness", 0) }, v.Map("extension|sheenRoughnessMap"), ColorSpace.Linear);
            }
            if (v.Flag("extension|enableSpecular") == true)
            {
                var weight = v.Prop("extension|Specular") != null ? "extension|Specular" : "extension|specular";
                var color = v.Prop("extension|specularColor") != null ? "extension|specularColor" : "extension|specularcolor";
                s.SpecularWeight = FbxSourceValues.Multiplied(new[] { v.ScalarOr(weight, 1) }, v.Map("extension|specularMap"), ColorSpace.Linear);
                s.SpecularColor = FbxSourceValues.Multiplied(v.ColorOr(color, s_White), v.Map("extension|specularColorMap"), ColorSpace.Srgb);
            }
            if (v.Flag("extension|enableTransmission") == true)
                s.TransmissionWeight = FbxSourceValues.Multiplied(new[] { v.ScalarOr("extension|transmission", 0) }, v.Map("extension|transmissionMap"), ColorSpace.Linear);
            if (v.Flag("extension|enableIndexOfRefraction") == true)
                s.SpecularIor = FbxSourceValues.Constant(Ior(v.Scalar("extension|indexOfRefraction"), 1.5f));
            return s;
        }

        /// <summary>
        /// Stingray PBS (Maya ShaderFX, Autodesk Interactive): each use_name_map switch picks TEX_name_map over the value, the
        /// maps tiled by the material's own uv_scale / uv_offset (texcoord = uv x scale + offset, V down); emissive x
        /// emissive_intensity; the masked shader cuts opacity at mask_threshold. Defaults: base colour 1, roughness 0.5.
        /// </summary>
        public static SurfaceDescription Stingray(SourceMaterial m)
        {
            var v = new FbxSourceValues(m, "Maya|");
            var scale = v.Prop("uv_scale")?.Value.Numbers;
            var offset = v.Prop("uv_offset")?.Value.Numbers;
            var tiling = new UvTransform(Component(scale, 0, 1), Component(scale, 1, 1), Component(offset, 0, 0), -Component(offset, 1, 0), 0);
            SurfaceInput Channel(float[] value, string name, ColorSpace space, TextureChannel? channel = null)
            {
                var map = v.MapIfOn("TEX_" + name + "_map", "use_" + name + "_map");
                if (map == null) return FbxSourceValues.Constant(value);
                var input = FbxSourceValues.MapTimes(null, map, space, channel);
                if (!tiling.IsIdentity) input.Texture!.Transform = tiling;
                return input;
            }

            var s = New(v, "Stingray PBS");
            s.BaseColor = Channel(v.ColorOr("base_color", s_White), "color", ColorSpace.Srgb);
            s.Metalness = Channel(new[] { v.ScalarOr("metallic", 0) }, "metallic", ColorSpace.Linear);
            s.SpecularRoughness = Channel(new[] { v.ScalarOr("roughness", 0.5f) }, "roughness", ColorSpace.Linear);
            var emissive = v.ColorOr("emissive", FbxSourceValues.Grey(0));
            if (FbxSourceValues.Max(emissive) > 0 || v.MapIfOn("TEX_emissive_map", "use_emissive_map") != null)
            {
                s.EmissionColor = Channel(emissive, "emissive", ColorSpace.Srgb);
                s.EmissionStrength = FbxSourceValues.Constant(Math.Max(0, v.ScalarOr("emissive_intensity", 1)));
            }
            var normal = v.MapIfOn("TEX_normal_map", "use_normal_map");
            if (normal != null)
            {
                var texture = FbxSourceValues.Texture(normal, ColorSpace.Linear);
                if (!tiling.IsIdentity) texture.Transform = tiling;
                s.Normal = new NormalMapInput(texture, 1, NormalConvention.OpenGl, ValueOrigin.Default);
            }
            var opacity = v.ScalarOr("opacity", 1);
            if (opacity < 1 || v.MapIfOn("TEX_opacity_map", "use_opacity_map") != null)
                s.Opacity = Channel(new[] { ValueMath.Clamp01(opacity) }, "opacity", ColorSpace.Linear, TextureChannel.Luminance);
            var threshold = v.Scalar("mask_threshold");
            if (threshold > 0) s.OpacityCutoff = threshold;
            return s;
        }

        private static SurfaceDescription New(FbxSourceValues v, string flavour)
            => new SurfaceDescription(v.Material.Name) { Flavour = flavour, Interpretation = "PBR" };

        /// <summary>A roughness (default <paramref name="fallback"/>) with its map, read as a glossiness (1 - value, map inverted) when the shader says so.</summary>
        private static SurfaceInput Glossy(FbxSourceValues v, string name, string map, string? mapSwitch, bool isGlossiness, float fallback)
        {
            var texture = mapSwitch != null ? v.MapIfOn(map, mapSwitch) : v.Map(map);
            var value = v.ScalarOr(name, isGlossiness ? 1 - fallback : fallback);
            var roughness = new[] { ValueMath.Clamp01(isGlossiness ? 1 - value : value) };
            if (texture == null) return FbxSourceValues.Constant(roughness);
            var input = FbxSourceValues.MapTimes(null, texture, ColorSpace.Linear);
            if (isGlossiness) input.Texture!.Invert = !input.Texture.Invert;
            return input;
        }

        private static NormalMapInput? Normal(SourceTexture? map, float strength, bool flipGreen)
            => map == null ? null : new NormalMapInput(FbxSourceValues.Texture(map, ColorSpace.Linear), strength, flipGreen ? NormalConvention.DirectX : NormalConvention.OpenGl, ValueOrigin.Default);

        /// <summary>
        /// An IOR as the renderers evaluate it: Fresnel at normal incidence is the same for n and 1/n, so an IOR below 1 is read
        /// as its reciprocal; absent or not positive, the shader's default.
        /// </summary>
        private static float Ior(float? value, float fallback)
        {
            if (value == null || !(value > 0)) return fallback;
            return value.Value < 1 ? 1 / value.Value : value.Value;
        }

        /// <summary>The 3ds Max Arnold parameter group is whichever holds base_color; the interpreter's lookup, since the group name is a fact of the file.</summary>
        private static string ArnoldMaxPrefix(SourceMaterial m)
        {
            foreach (var p in m.Properties)
                if (p.Name.StartsWith("3dsMax|", StringComparison.Ordinal) && p.Name.EndsWith("|base_color", StringComparison.Ordinal))
                    return p.Name.Substring(0, p.Name.Length - "base_color".Length);
            return "3dsMax|Parameters|";
        }

        private static float Component(double[]? values, int index, float fallback)
            => values != null && values.Length > index && !double.IsNaN(values[index]) && !double.IsInfinity(values[index]) ? (float)values[index] : fallback;
    }
}

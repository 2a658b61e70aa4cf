using System.Linq;
using MaterialConverter.Interpretation.Fbx;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Options;
using MaterialConverter.Model.Source;
using MaterialConverter.Model.Surface;
using NUnit.Framework;

namespace MaterialConverter.Tests.Fbx
{
    /// <summary>
    /// One test per corpus file per flavour: the flavour rule that matches, and the values each interpreter maps. The ufbx
    /// test files set every parameter to a distinct value (0.01, 0.02 ...), so a swapped or dropped parameter shows.
    /// </summary>
    [TestFixture]
    public class FbxInterpreterTests
    {
        private const float k_Tolerance = 1e-4f;

        private static SurfaceDescription Surface(string file, string? material = null, EffectiveOptions? options = null)
        {
            var result = FbxCorpus.Read(file.Contains("/") ? file : FbxCorpus.Ufbx + file);
            var source = material == null ? result.Materials.Single() : FbxCorpus.Material(result, material);
            return FbxInterpreter.Interpret(source, options ?? EffectiveOptions.Defaults);
        }

        private static void Flavour(SurfaceDescription s, FbxFlavourRule rule)
        {
            Assert.That(s.Flavour, Is.EqualTo(rule.Name));
            Assert.That(s.Diagnostics.Count(d => d.Code == FbxInterpretationCodes.FlavourDetected), Is.EqualTo(1));
        }

        private static void Value(SurfaceInput? input, params float[] expected)
        {
            Assert.That(input, Is.Not.Null);
            Assert.That(input!.Constant, Is.EqualTo(expected).Within(k_Tolerance), input.Origin.ToString());
        }

        private static void Texture(SurfaceInput? input, string file)
        {
            Assert.That(input?.Texture, Is.Not.Null, input?.ToString());
            Assert.That(input!.Texture!.PathAsWritten, Does.EndWith(file));
        }

        private static bool Has(SurfaceDescription s, string code) => s.Diagnostics.Any(d => d.Code == code);

        [Test]
        public void GivenMayaPhongWithDistinctValues_ThenClassicPropertiesMapByUnitysRules()
        {
            var s = Surface("maya_phong_properties_7700_ascii.fbx");

            Flavour(s, FbxFlavourRules.Phong);
            Value(s.BaseColor, 0.01f * 0.13f, 0.02f * 0.13f, 0.03f * 0.13f);
            Value(s.SpecularWeight, 2 * (0.18f + 0.19f + 0.2f) / 3);
            Value(s.Opacity, 0.95f);
            Value(s.EmissionColor, 0.1f, 0.11f, 0.12f);
            Value(s.EmissionStrength, 1);
            Assert.That(s.Interpretation, Is.EqualTo("Empirical"));
            // Physical curve at n = 17: alpha = sqrt(2/19), roughness = sqrt(alpha).
            Value(s.SpecularRoughness, (float)System.Math.Sqrt(System.Math.Sqrt(2.0 / 19)));
            Assert.That(s.Metalness, Is.Null);
            Assert.That(Has(s, FbxInterpretationCodes.ReflectionNotMetalness), Is.True);
            Assert.That(Has(s, FbxInterpretationCodes.AmbientLost), Is.True);
        }

        [Test]
        public void GivenMaya2017Phong_ThenStatedOpacityWinsAndTheTintIsKept()
        {
            var s = Surface("assimp+assimp/test/models/FBX/phong_cube.fbx");

            Value(s.BaseColor, 0.5f, 0.25f, 0.25f);
            Value(s.Opacity, 0.5f);
            Value(s.EmissionStrength, 0.5f);
            Value(s.SpecularColor, 0.5f, 0.5f, 1f);
            Assert.That(Has(s, FbxInterpretationCodes.TransparencyConvention), Is.True, "Opacity 0.5 against Unity's 1 - TransparentColor.x = 0.25");
        }

        [Test]
        public void Given3dsMax2009Ascii61_ThenTheTextureAndExponentAreRead()
        {
            var s = Surface("max2009_cube_texture_6100_ascii.fbx");

            Flavour(s, FbxFlavourRules.Phong);
            Texture(s.BaseColor, "tiny_clouds.png");
            Value(s.SpecularWeight, 0);
            Assert.That(s.Opacity, Is.Null, "TransparencyFactor 0 with a white TransparentColor is opaque (3ds Max convention)");
        }

        [Test]
        public void GivenMayaTexturedPhong_ThenEveryClassicSlotIsUsedOrNamed()
        {
            var s = Surface("maya_textured_cube_7500_binary.fbx");

            Texture(s.BaseColor, "checkerboard_diffuse.png");
            Texture(s.SpecularWeight, "checkerboard_specular.png");
            Texture(s.EmissionColor, "checkerboard_emissive.png");
            Texture(s.Opacity, "checkerboard_transparency.png");
            Assert.That(s.Opacity!.Texture!.Invert, Is.True, "Maya's transparency colour is white where clear");
            Assert.That(s.Diagnostics.Single(d => d.Code == FbxInterpretationCodes.ReflectionLost).Severity, Is.EqualTo(Severity.Info), "Octane traces reflections");
            Assert.That(s.Diagnostics.Count(d => d.Code == FbxInterpretationCodes.AmbientComputed && d.Severity == Severity.Info), Is.EqualTo(2), "Maya's grey AmbientColor 0.5 and its ambient map");
            Assert.That(Has(s, FbxInterpretationCodes.AmbientLost), Is.False);
            Assert.That(Has(s, FbxInterpretationCodes.TextureUnused), Is.False);
        }

        [Test]
        public void GivenMayaLambertChart_ThenDiffuseFactorMultipliesAndThereIsNoHighlight()
        {
            var factor = Surface("maya_material_chart_7700_binary.fbx", "FBX_DiffuseFactorMaterial");
            Flavour(factor, FbxFlavourRules.Lambert);
            Value(factor.BaseColor, 0.125f, 0.25f, 0.5f);
            Value(factor.SpecularWeight, 0);

            var textured = Surface("maya_material_chart_7700_binary.fbx", "FBX_DiffuseTextureFactorMaterial");
            Texture(textured.BaseColor, "chart_bright_blue_srgb.png");
            Assert.That(textured.BaseColor!.Constant, Is.EqualTo(new[] { 0.5f, 0.5f, 0.5f }));
        }

        [Test]
        public void GivenLayeredDiffuse_ThenTheFirstLayerIsUsedAndTheBlendModesNamed()
        {
            var s = Surface("maya_texture_layers_7500_binary.fbx");

            Texture(s.BaseColor, "checkerboard_weight.png");
            var d = s.Diagnostics.Single(x => x.Code == FbxInterpretationCodes.LayeredTextureFirstLayer);
            Assert.That(d.Severity, Is.EqualTo(Severity.Lost));
            Assert.That(d.Message, Does.Contain("Modulate, Over, Additive"));
            // The emissive texture is placed at Translation (1, 2): texture coordinates are uv - (1, 2) (ufbx test_material.h).
            var emission = s.EmissionColor!.Texture!.Transform;
            Assert.That(new[] { emission.OffsetU, emission.OffsetV }, Is.EqualTo(new[] { -1f, -2f }).Within(k_Tolerance));
            // The transparency texture is rotated 45 degrees about the centre: uv (0.5, 0.5) stays put.
            var t = s.Opacity!.Texture!.Transform;
            var angle = t.RotationDegrees * System.Math.PI / 180;
            var u = System.Math.Cos(angle) * 0.5 * t.ScaleU - System.Math.Sin(angle) * 0.5 * t.ScaleV + t.OffsetU;
            var v = System.Math.Sin(angle) * 0.5 * t.ScaleU + System.Math.Cos(angle) * 0.5 * t.ScaleV + t.OffsetV;
            Assert.That(new[] { u, v }, Is.EqualTo(new[] { 0.5, 0.5 }).Within(1e-4));
            Assert.That(t.RotationDegrees, Is.EqualTo(-45).Within(k_Tolerance));
        }

        [Test]
        public void GivenBlenderPrincipledChart_ThenTheExportersFormulasAreInverted()
        {
            var s = Surface("blender_402_material_chart_7400_binary.fbx", "EmissiveFactor");

            Flavour(s, FbxFlavourRules.BlenderPrincipled);
            Assert.That(s.Interpretation, Is.EqualTo("PBR"));
            Assert.That(s.RoughnessCurve, Does.StartWith("Blender FBX exporter inverse"));
            Value(s.SpecularWeight, 1);
            Value(s.Metalness, 0);
            Value(s.EmissionColor, 0.5f, 0.25f, 1f);
            Value(s.EmissionStrength, 0.5f);
            Assert.That(s.SpecularColor, Is.Null, "Blender writes its base colour as SpecularColor, not a tint");
        }

        [Test]
        public void GivenBlenderPrincipledTextures_ThenRoughnessMetallicAndAlphaMapsAreRead()
        {
            var s = Surface("blender_293_embedded_textures_7400_binary.fbx");

            Texture(s.BaseColor, "checkerboard_diffuse.png");
            Texture(s.SpecularRoughness, "checkerboard_roughness.png");
            Assert.That(s.SpecularRoughness!.Texture!.Invert, Is.False, "Blender writes roughness, not an exponent, on ShininessExponent");
            Texture(s.Metalness, "checkerboard_metallic.png");
            Texture(s.Opacity, "checkerboard_weight.png");
            Assert.That(s.Opacity!.Texture!.Invert, Is.False);
            Texture(s.EmissionColor, "checkerboard_emissive.png");
        }

        [Test]
        public void GivenBlenderInternal_ThenShininessIsAHardnessThroughTheCurve()
        {
            var s = Surface("blender_279_internal_textures_7400_binary.fbx");

            Flavour(s, FbxFlavourRules.Phong);
            Assert.That(s.SpecularRoughness!.Origin.Source, Does.Contain("hardness"));
            Texture(s.BaseColor, "checkerboard_diffuse.png");
            Texture(s.EmissionColor, "checkerboard_emissive.png");
            Assert.That(Has(s, FbxInterpretationCodes.AmbientComputed), Is.True, "the ambient map");
            Assert.That(s.Diagnostics.Single(d => d.Code == FbxInterpretationCodes.TextureUnused).Action, Does.Contain("SpecularFactor"));
        }

        [Test]
        public void GivenBlenderInternalSpider_WithPbrRequested_ThenTheFallbackIsReported()
        {
            var options = new ConversionOptions { Interpretation = SourceInterpretation.Pbr }.For("spider.fbx", "Skin");
            var s = Surface("assimp+assimp/test/models/FBX/spider.fbx", "Skin", options);

            Assert.That(s.Diagnostics.Single(d => d.Code == FbxInterpretationCodes.InterpretationAssumed).Severity, Is.EqualTo(Severity.Approximated));
            Assert.That(Has(s, FbxInterpretationCodes.InterpretationChosen), Is.False);
            Texture(s.BaseColor, "wal67ar_small.jpg");
        }

        [Test]
        public void GivenStingrayPbs_ThenUseFlagsGateTheMaps()
        {
            var s = Surface("maya_shaderfx_pbs_material_7700_binary.fbx");

            Flavour(s, FbxFlavourRules.StingrayPbs);
            Texture(s.BaseColor, "checkerboard_diffuse.png");
            Texture(s.Metalness, "checkerboard_metallic.png");
            Value(s.SpecularRoughness, 0.05f);
            Texture(s.EmissionColor, "checkerboard_emissive.png");
            Value(s.EmissionStrength, 0.09f);
            Assert.That(s.Normal, Is.Null, "use_normal_map is off");
            Assert.That(s.Diagnostics.Count(d => d.Code == FbxInterpretationCodes.MapSwitchedOff), Is.EqualTo(3));
            Assert.That(s.Diagnostics.Count(d => d.Code == FbxInterpretationCodes.LightingInputLost), Is.EqualTo(3));
        }

        [Test]
        public void GivenArnoldMaya_ThenStandardSurfaceParametersMapOneToOne()
        {
            var s = Surface("maya_arnold_textures_7500_binary.fbx");

            Flavour(s, FbxFlavourRules.ArnoldMaya);
            Value(s.BaseWeight, 0.8f);
            Texture(s.BaseColor, "checkerboard_diffuse.png");
            Texture(s.Metalness, "checkerboard_metallic.png");
            Texture(s.SpecularColor, "checkerboard_specular.png");
            Texture(s.SpecularRoughness, "checkerboard_roughness.png");
            Value(s.SpecularIor, 1.52f);
            Value(s.CoatWeight, 1);
            Value(s.CoatIor, 1.5f);
            Assert.That(s.Diagnostics.Any(d => d.Code == FbxInterpretationCodes.ParameterLost && d.Message.Contains("diffuseRoughness")), Is.True);
        }

        [Test]
        public void GivenMayaStandardSurfaceWithDistinctValues_ThenEveryLobeIsMapped()
        {
            var s = Surface("maya_osl_properties_7500_ascii.fbx");

            Flavour(s, FbxFlavourRules.StandardSurfaceMaya);
            Value(s.BaseWeight, 0.01f);
            Value(s.BaseColor, 0.02f, 0.03f, 0.04f);
            Value(s.Metalness, 0.06f);
            Value(s.SpecularWeight, 0.07f);
            Value(s.SpecularColor, 0.08f, 0.09f, 0.1f);
            Value(s.SpecularRoughness, 0.11f);
            Value(s.SpecularIor, 1);
            Assert.That(Has(s, FbxInterpretationCodes.ValueClamped), Is.True, "specularIOR 0.12 is below 1");
            Value(s.SpecularAnisotropy, 0.13f);
            Value(s.SpecularRotation, 0.14f);
            Value(s.TransmissionWeight, 0.15f);
            Value(s.TransmissionColor, 0.16f, 0.17f, 0.18f);
            Value(s.TransmissionDepth, 0.19f);
            Value(s.SubsurfaceWeight, 0.26f);
            Value(s.SubsurfaceColor, 0.27f, 0.28f, 0.29f);
            Value(s.SubsurfaceRadius, 0.3f * 0.33f, 0.31f * 0.33f, 0.32f * 0.33f);
            Value(s.CoatWeight, 0.35f);
            Value(s.CoatColor, 0.36f, 0.37f, 0.38f);
            Value(s.CoatRoughness, 0.39f);
            Value(s.SheenWeight, 0.46f);
            Value(s.SheenColor, 0.47f, 0.48f, 0.49f);
            Value(s.SheenRoughness, 0.5f);
            Value(s.ThinFilmThickness, 0.55f);
            Value(s.EmissionStrength, 0.51f);
            Value(s.EmissionColor, 0.52f, 0.5299f, 0.54f);
            Value(s.Opacity, 0.57f);
            Assert.That(s.ThinWalled, Is.True);
        }

        [Test]
        public void GivenMayaStandardSurfaceIn7100_ThenItIsDetectedByTypeId()
        {
            var s = Surface("maya_anim_extrapolation_7100_binary.fbx");

            Flavour(s, FbxFlavourRules.StandardSurfaceMaya);
            Value(s.BaseColor, 0.4f, 0.4f, 0.4f);
            Value(s.SpecularRoughness, 0.5f);
        }

        [Test]
        public void GivenPhysicalMaterialWithDistinctValues_ThenEveryParameterMapsAsUfbxReadsIt()
        {
            var s = Surface("max_physical_material_properties_7500_ascii.fbx");

            Flavour(s, FbxFlavourRules.MaxPhysical);
            Value(s.BaseWeight, 0.01f);
            Value(s.BaseColor, 0.02f, 0.03f, 0.04f);
            Value(s.SpecularRoughness, 0.06f);
            Value(s.Metalness, 0.07f);
            Value(s.TransmissionWeight, 0.09f);
            Value(s.TransmissionColor, 0.1f, 0.11f, 0.12f);
            Value(s.SubsurfaceWeight, 0.16f);
            Value(s.SubsurfaceColor, 0.17f, 0.18f, 0.19f);
            Value(s.EmissionStrength, 0.27f);
            Value(s.EmissionColor, 0.28f, 0.29f, 0.3f);
            Value(s.SpecularAnisotropy, 0.32f);
            Value(s.SpecularRotation, 0.33f);
            Value(s.CoatWeight, 0.38f);
            Value(s.CoatColor, 0.39f, 0.4f, 0.41f);
            Value(s.CoatRoughness, 0.43f);
            Value(s.SpecularIor, 1);
            Assert.That(s.Diagnostics.Count(d => d.Code == FbxInterpretationCodes.ValueClamped), Is.EqualTo(2), "trans_ior 0.8 and coat_ior 0.44");
            Assert.That(s.Diagnostics.Any(d => d.Code == FbxInterpretationCodes.ParameterLost && d.Message.Contains("coat_affect_color")), Is.True);
        }

        [Test]
        public void GivenPhysicalMaterialWithInvertedToggles_ThenRoughnessIsOneMinusGlossiness()
        {
            var s = Surface("max_physical_material_inverted_7500_ascii.fbx");

            Value(s.SpecularRoughness, 0.9f);
            Assert.That(Has(s, FbxInterpretationCodes.GlossinessInverted), Is.True);
        }

        [Test]
        public void GivenPhysicalMaterialWithEveryMap_ThenEachNamedSlotIsUsedAndTheMapArrayIsSkipped()
        {
            var s = Surface("max_physical_material_textures_7500_binary.fbx");

            Texture(s.BaseWeight, "checkerboard_weight.png");
            Texture(s.BaseColor, "checkerboard_diffuse.png");
            Texture(s.SpecularWeight, "checkerboard_reflection.png");
            Texture(s.SpecularRoughness, "checkerboard_roughness.png");
            Texture(s.Metalness, "checkerboard_metallic.png");
            Texture(s.TransmissionWeight, "checkerboard_transparency.png");
            Texture(s.CoatWeight, "checkerboard_specular.png");
            Texture(s.Opacity, "checkerboard_transparency.png");
            Assert.That(s.Bump!.Texture.PathAsWritten, Does.EndWith("checkerboard_bump.png"));
            Assert.That(s.Displacement!.Texture.PathAsWritten, Does.EndWith("checkerboard_displacement.png"));
            Assert.That(s.Diagnostics.Where(d => d.Code == FbxInterpretationCodes.TextureUnused).Select(d => d.Message), NUnit.Framework.Has.None.Contains("mapM"));
        }

        [Test]
        public void GivenPhysicalMaterialsFromShaderGraphs_ThenClassIdsWinOverTheOslImplementation([Values("max_shadergraph_7700_ascii.fbx", "max_texture_mapping_7700_binary.fbx")] string file)
        {
            var s = Surface(file);

            Flavour(s, FbxFlavourRules.MaxPhysical);
            Assert.That(s.BaseColor!.Texture, Is.Not.Null);
            Assert.That(s.SpecularRoughness!.Texture, Is.Not.Null);
        }

        [Test]
        public void GivenMaxPbrMetalRough_ThenMapsAndAmountsAreRead([Values("ufbx+ufbx/data/max_pbr_metal_rough_material_7700_ascii.fbx", "assimp+assimp/test/models/FBX/maxPbrMaterial_metalRough.fbx")] string file)
        {
            var s = Surface(file);

            Flavour(s, FbxFlavourRules.MaxPbrMetalRough);
            Assert.That(s.BaseColor!.Texture, Is.Not.Null);
            Assert.That(s.Metalness!.Texture, Is.Not.Null);
            Assert.That(s.SpecularRoughness!.Texture, Is.Not.Null);
            Assert.That(s.SpecularRoughness.Texture!.Invert, Is.False, "useGlossiness 2: the map holds roughness");
            Assert.That(s.Normal, Is.Not.Null);
            Assert.That(s.Opacity!.Texture, Is.Not.Null);
            Assert.That(Has(s, FbxInterpretationCodes.OcclusionLost), Is.True);
        }

        [Test]
        public void GivenMaxPbrWithGlossiness_ThenTheRoughnessMapIsInverted()
        {
            var s = Surface("max_pbr_metal_gloss_material_7700_ascii.fbx");

            Flavour(s, FbxFlavourRules.MaxPbrMetalRough);
            Assert.That(s.SpecularRoughness!.Texture!.Invert, Is.True);
            Assert.That(Has(s, FbxInterpretationCodes.GlossinessInverted), Is.True);
            Assert.That(s.Normal!.Strength, Is.EqualTo(0.07f).Within(k_Tolerance));
            Assert.That(s.Displacement!.Amount, Is.EqualTo(0.001f * 0.12f).Within(1e-6));
        }

        [Test]
        public void GivenMaxGltfMaterial_ThenFactorsMultiplyTheirMapsAndExtensionsFollowTheirSwitches()
        {
            var s = Surface("max_gltf_material_7700_binary.fbx");

            Flavour(s, FbxFlavourRules.MaxGltf);
            Value(s.BaseColor, 0.01f, 0.02f, 0.03f);
            Texture(s.BaseColor, "checkerboard_diffuse.png");
            Value(s.Metalness, 0.05f);
            Value(s.SpecularRoughness, 0.06f);
            Assert.That(s.Normal!.Strength, Is.EqualTo(0.07f).Within(k_Tolerance));
            Value(s.EmissionColor, 0.09f, 0.1f, 0.11f);
            Value(s.CoatWeight, 0.13f);
            Assert.That(s.CoatWeight!.Texture!.Channel, Is.EqualTo(TextureChannel.Red));
            Value(s.CoatRoughness, 0.14f);
            Assert.That(s.CoatRoughness!.Texture!.Channel, Is.EqualTo(TextureChannel.Green));
            Value(s.SheenColor, 0.16f, 0.17f, 0.18f);
            Value(s.SheenRoughness, 0.2f);
            Value(s.SpecularWeight, 0.21f);
            Value(s.SpecularColor, 0.22f, 0.23f, 0.24f);
            Value(s.TransmissionWeight, 0.26f);
            Value(s.TransmissionDepth, 0.28f);
            Value(s.SpecularIor, 1.33f);
            Value(s.Opacity, 0.04f);
            Assert.That(s.DoubleSided, Is.True);
            Assert.That(Has(s, FbxInterpretationCodes.OcclusionLost), Is.True);
        }

        [Test]
        public void GivenMaxOpenPbrMaterialWithDistinctValues_ThenOpenPbrParametersMapByName()
        {
            var s = Surface("max_openpbr_material_7700_ascii.fbx");

            Flavour(s, FbxFlavourRules.MaxOpenPbr);
            Value(s.BaseWeight, 0.01f);
            Texture(s.BaseColor, "checkerboard_diffuse.png");
            Texture(s.Metalness, "checkerboard_metallic.png");
            Value(s.SpecularWeight, 0.08f);
            Texture(s.SpecularRoughness, "checkerboard_roughness.png");
            Value(s.SpecularAnisotropy, 0.15f);
            Value(s.SpecularIor, 1.3f);
            Value(s.TransmissionWeight, 0.16f);
            Value(s.TransmissionDepth, 0.21f);
            Value(s.SubsurfaceWeight, 0.29f);
            Value(s.SubsurfaceRadius, 0.39f * 0.35f, 0.39f * 0.36f, 0.39f * 0.37f);
            Value(s.CoatWeight, 0.4f);
            Value(s.CoatRoughness, 0.46f);
            Value(s.CoatIor, 4.5f);
            Value(s.SheenWeight, 0.49f);
            Value(s.SheenColor, 0.5f, 0.51f, 0.52f);
            Value(s.SheenRoughness, 0.54f);
            Value(s.ThinFilmThickness, 620);
            Value(s.ThinFilmIor, 6.3f);
            Assert.That(s.ThinWalled, Is.True);
            Assert.That(s.Normal!.Strength, Is.EqualTo(0.64f).Within(k_Tolerance));
            Assert.That(Has(s, FbxInterpretationCodes.UnitsAssumed), Is.True, "emission_luminance");
        }

        [Test]
        public void GivenArnoldFrom3dsMax_ThenSnakeCaseNamesAndShaderMapsAreRead()
        {
            // No corpus file has a 3ds Max Arnold material; the names are Unity's Arnold preprocessor's (base_color.shader ...).
            var m = Synthetic("3dsMax|ClassIDa", 2121471519, "3dsMax|ClassIDb", 1660373836, "3dsMax|Parameters|base", 0.9, "3dsMax|Parameters|metalness", 0.25,
                "3dsMax|Parameters|specular_roughness", 0.3, "3dsMax|Parameters|specular_IOR", 1.45, "3dsMax|Parameters|emission", 2.0);
            m.Properties.Add(new SourceProperty("3dsMax|Parameters|emission_color", SourceValue.Of(1.0, 0.5, 0.25), SourceLocation.None));
            m.Textures.Add(new SourceTexture("3dsMax|Parameters|base_color.shader", "albedo.png", SourceLocation.None));

            var s = FbxInterpreter.Interpret(m, EffectiveOptions.Defaults);

            Flavour(s, FbxFlavourRules.ArnoldMax);
            Value(s.BaseWeight, 0.9f);
            Texture(s.BaseColor, "albedo.png");
            Value(s.Metalness, 0.25f);
            Value(s.SpecularRoughness, 0.3f);
            Value(s.SpecularIor, 1.45f);
            Value(s.EmissionColor, 1f, 0.5f, 0.25f);
            Value(s.EmissionStrength, 2f);
        }

        [Test]
        public void GivenMaxPbrSpecGloss_ThenItIsApproximatedAsADielectricWithASpecularTint()
        {
            // No corpus file has the spec/gloss workflow; the parameter names are ufbx's (ufbxi_3ds_max_pbr_spec_gloss_pbr_mapping).
            var m = Synthetic("3dsMax|main|glossiness", 0.8);
            m.Properties.Add(new SourceProperty("3dsMax|main|baseColor", SourceValue.Of(0.5, 0.4, 0.3, 1), SourceLocation.None));
            m.Properties.Add(new SourceProperty("3dsMax|main|Specular", SourceValue.Of(0.04, 0.02, 0.02, 1), SourceLocation.None));

            var s = FbxInterpreter.Interpret(m, EffectiveOptions.Defaults);

            Flavour(s, FbxFlavourRules.MaxPbrSpecGloss);
            Value(s.BaseColor, 0.5f, 0.4f, 0.3f);
            Value(s.SpecularRoughness, 0.2f);
            Value(s.SpecularWeight, 1);
            Value(s.SpecularColor, 1f, 0.5f, 0.5f);
            Value(s.Metalness, 0);
            Assert.That(Has(s, FbxInterpretationCodes.SpecGlossApproximated), Is.True);
        }

        [Test]
        public void GivenUnknownShadingModel_ThenTheClassicPropertiesAreReadAndThatIsSaid()
        {
            var m = Synthetic();
            m.Properties.Add(new SourceProperty("ShadingModel", SourceValue.Of("toon"), SourceLocation.None));
            m.Properties.Add(new SourceProperty("DiffuseColor", SourceValue.Of(0.2, 0.3, 0.4), SourceLocation.None));

            var s = FbxInterpreter.Interpret(m, EffectiveOptions.Defaults);

            Flavour(s, FbxFlavourRules.Phong);
            Assert.That(Has(s, FbxInterpretationCodes.UnknownShadingModel), Is.True);
            Value(s.BaseColor, 0.2f, 0.3f, 0.4f);
        }

        [Test]
        public void GivenTransparencyThatWouldHideTheSurface_ThenItStaysOpaque()
        {
            var m = Synthetic();
            m.Properties.Add(new SourceProperty("ShadingModel", SourceValue.Of("phong"), SourceLocation.None));
            m.Properties.Add(new SourceProperty("TransparencyFactor", SourceValue.Of(0.0), SourceLocation.None));
            m.Properties.Add(new SourceProperty("TransparentColor", SourceValue.Of(0.0, 0.0, 0.0), SourceLocation.None));
            m.Properties.Add(new SourceProperty("Opacity", SourceValue.Of(0.0), SourceLocation.None));

            var s = FbxInterpreter.Interpret(m, EffectiveOptions.Defaults);

            Assert.That(s.Opacity, Is.Null);
            Assert.That(s.Diagnostics.Single(d => d.Code == FbxInterpretationCodes.InvisibleKeptOpaque).Message, Does.Contain("invisible"));
        }

        [Test]
        public void GivenUnityTransparencyRule_ThenFactorOneIsOpaqueAndTheColoursRedChannelIsRead()
        {
            var m = Synthetic();
            m.Properties.Add(new SourceProperty("ShadingModel", SourceValue.Of("lambert"), SourceLocation.None));
            m.Properties.Add(new SourceProperty("TransparencyFactor", SourceValue.Of(1.0), SourceLocation.None));
            m.Properties.Add(new SourceProperty("TransparentColor", SourceValue.Of(0.25, 0.5, 0.5), SourceLocation.None));

            Value(FbxInterpreter.Interpret(m, EffectiveOptions.Defaults).Opacity, 0.75f);
        }

        private static SourceMaterial Synthetic(params object[] pairs)
        {
            var m = new SourceMaterial("synthetic", "fbx", SourceLocation.None) { Exporter = "Autodesk 3ds Max 2024" };
            for (var i = 0; i < pairs.Length; i += 2)
                m.Properties.Add(new SourceProperty((string)pairs[i], SourceValue.Of(System.Convert.ToDouble(pairs[i + 1], System.Globalization.CultureInfo.InvariantCulture)), SourceLocation.None));
            return m;
        }
    }
}

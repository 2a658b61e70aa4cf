using System;
using System.Linq;
using MaterialConverter.Interpretation.Gltf;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Options;
using MaterialConverter.Model.Source;
using MaterialConverter.Model.Surface;
using MaterialConverter.Octane.Building;
using MaterialConverter.Octane.Catalogue;
using NUnit.Framework;

namespace MaterialConverter.Tests.Gltf
{
    /// <summary>
    /// One test per glTF core property and per KHR material extension, each asserting the value it becomes. Textures t0..t3
    /// are GltfTestSupport's: t2 uses the clamp/mirror sampler.
    /// </summary>
    [TestFixture]
    public class GltfInterpreterTests
    {
        private static SurfaceDescription Interpret(string material) => GltfTestSupport.Interpret(material);

        [Test]
        public void GivenBaseColorFactorAndTexture_WhenInterpreted_ThenTheyMultiplyAndTheMapIsSrgb()
        {
            var s = Interpret("{\"pbrMetallicRoughness\":{\"baseColorFactor\":[0.5,0.25,1,1],\"baseColorTexture\":{\"index\":0}}}");

            GltfTestSupport.AreClose(s.BaseColor!.Constant, 0.5f, 0.25f, 1f);
            Assert.That(GltfTestSupport.FileOf(s.BaseColor), Is.EqualTo("t0.png"));
            Assert.That(s.BaseColor.Texture!.ColorSpace, Is.EqualTo(ColorSpace.Srgb));
            Assert.That(s.BaseColor.Texture.IsMissing, Is.False);
            Assert.That(s.BaseColor.Texture.PathAsWritten, Is.EqualTo("t0.png"));
            Assert.That(s.BaseColor.Origin.Source, Is.EqualTo("pbrMetallicRoughness.baseColorFactor x pbrMetallicRoughness.baseColorTexture"));
        }

        [Test]
        public void GivenNoMetallicRoughness_WhenInterpreted_ThenGltfDefaultsAreWrittenExplicitly()
        {
            var s = Interpret("{}");

            Assert.That(s.Metalness!.Constant, Is.EqualTo(new[] { 1f }), "glTF's metallicFactor defaults to 1");
            Assert.That(s.SpecularRoughness!.Constant, Is.EqualTo(new[] { 1f }), "glTF's roughnessFactor defaults to 1");
            Assert.That(s.SpecularIor!.Constant, Is.EqualTo(new[] { 1.5f }));
            Assert.That(s.BaseColor!.Constant, Is.EqualTo(new[] { 1f, 1f, 1f }), "glTF's baseColorFactor defaults to white; Octane's albedo default is 0.7");
        }

        [Test]
        public void GivenAPackedMetallicRoughnessMap_WhenInterpreted_ThenBlueIsMetalAndGreenIsRoughnessOfOneLinearImage()
        {
            var s = Interpret("{\"pbrMetallicRoughness\":{\"metallicFactor\":0.5,\"roughnessFactor\":1,\"metallicRoughnessTexture\":{\"index\":1}}}");

            Assert.That(s.Metalness!.Texture!.Channel, Is.EqualTo(TextureChannel.Blue));
            Assert.That(s.Metalness.Constant, Is.EqualTo(new[] { 0.5f }));
            Assert.That(s.SpecularRoughness!.Texture!.Channel, Is.EqualTo(TextureChannel.Green));
            Assert.That(s.SpecularRoughness.Constant, Is.EqualTo(new[] { 1f }), "factor 1 stays beside the map (it adds no node), so a missing map leaves it");
            Assert.That(s.Metalness.Texture.ColorSpace, Is.EqualTo(ColorSpace.Linear));

            var material = OctaneGraphBuilder.Build(s, OctaneTarget.Universal).Material;
            var metallic = material.FindPin("metallic")!.Target!;
            Assert.That(metallic.Type, Is.EqualTo(OctaneNodeTypes.Multiply));
            var picker = metallic.FindPin("texture1")!.Target!;
            Assert.That(picker.Type, Is.EqualTo(OctaneNodeTypes.ChannelPicker));
            Assert.That(picker.FindPin("colorChannel")!.Inline!.Attributes[0].Text, Is.EqualTo("2"));
            var rough = material.FindPin("roughness")!.Target!;
            Assert.That(rough.Type, Is.EqualTo(OctaneNodeTypes.ChannelPicker));
            Assert.That(rough.FindPin("colorChannel")!.Inline!.Attributes[0].Text, Is.EqualTo("1"));
            Assert.That(rough.FindPin("texture")!.Target, Is.SameAs(picker.FindPin("texture")!.Target), "one image node feeds both pickers");
        }

        [Test]
        public void GivenANormalMapWithScale_WhenInterpreted_ThenItIsAnOpenGlNormalWithThatStrength()
        {
            var s = Interpret("{\"normalTexture\":{\"index\":3,\"scale\":0.75}}");

            Assert.That(s.Normal!.Strength, Is.EqualTo(0.75f));
            Assert.That(s.Normal.Convention, Is.EqualTo(NormalConvention.OpenGl));
            Assert.That(s.Normal.Texture.ColorSpace, Is.EqualTo(ColorSpace.Linear));
        }

        [Test]
        public void GivenAnOcclusionMap_WhenInterpreted_ThenItIsInformationWithItsReasonAndTarget()
        {
            var s = GltfTestSupport.Interpret("{\"occlusionTexture\":{\"index\":0,\"strength\":0.25}}",
                new EffectiveOptions(SourceInterpretation.Auto, RoughnessCurveKind.Physical, Array.Empty<CurvePoint>(), OctaneTarget.StandardSurface, true));

            var lost = GltfTestSupport.Single(s.Diagnostics, GltfInterpretationCodes.OcclusionLost);
            Assert.That(lost.Severity, Is.EqualTo(Severity.Info), "Octane computes occlusion: nothing the render shows is dropped");
            StringAssert.Contains("strength 0.25", lost.Message);
            StringAssert.Contains("traces occlusion itself", lost.Message);
            StringAssert.Contains("Standard surface", lost.Action);
        }

        [Test]
        public void GivenEmissionWithStrength_WhenInterpreted_ThenColourTimesMapAndStrengthArePassedOn()
        {
            var s = Interpret("{\"emissiveFactor\":[1,0.5,0],\"emissiveTexture\":{\"index\":0},\"extensions\":{\"KHR_materials_emissive_strength\":{\"emissiveStrength\":4}}}");

            GltfTestSupport.AreClose(s.EmissionColor!.Constant, 1f, 0.5f, 0f);
            Assert.That(s.EmissionColor.Texture!.ColorSpace, Is.EqualTo(ColorSpace.Srgb));
            Assert.That(s.EmissionStrength!.Constant, Is.EqualTo(new[] { 4f }));
            Assert.That(s.EmissionStrength.Origin.Source, Is.EqualTo("KHR_materials_emissive_strength.emissiveStrength"));
        }

        [Test]
        public void GivenAnEmissiveMapWithTheDefaultBlackFactor_WhenInterpreted_ThenThereIsNoEmission()
        {
            var s = Interpret("{\"emissiveTexture\":{\"index\":0}}");

            Assert.That(s.EmissionColor, Is.Null);
            GltfTestSupport.Single(s.Diagnostics, GltfInterpretationCodes.NoEffect);
        }

        [TestCase("OPAQUE", null, null)]
        [TestCase("BLEND", 0.4f, null)]
        [TestCase("MASK", 0.4f, 0.3f)]
        public void GivenAnAlphaMode_WhenInterpreted_ThenOpacityAndCutoffFollowIt(string mode, float? opacity, float? cutoff)
        {
            var s = Interpret("{\"alphaMode\":\"" + mode + "\",\"alphaCutoff\":0.3,\"pbrMetallicRoughness\":{\"baseColorFactor\":[1,1,1,0.4]}}");

            Assert.That(s.Opacity?.Constant?[0], Is.EqualTo(opacity));
            Assert.That(s.OpacityCutoff, Is.EqualTo(cutoff));
            if (mode == "OPAQUE") Assert.That(GltfTestSupport.Single(s.Diagnostics, GltfInterpretationCodes.AlphaIgnored).Severity, Is.EqualTo(Severity.Info));
        }

        [Test]
        public void GivenAnAlphaModeOutsideTheThreeValues_WhenInterpreted_ThenItIsReadAsOpaqueAndAsksForReview()
        {
            var s = Interpret("{\"alphaMode\":\"CUTOUT\",\"pbrMetallicRoughness\":{\"baseColorFactor\":[1,1,1,0.4]}}");

            Assert.That(s.Opacity, Is.Null);
            Assert.That(GltfTestSupport.Single(s.Diagnostics, GltfInterpretationCodes.AlphaModeUnknown).Severity, Is.EqualTo(Severity.Approximated));
            Assert.That(DiagnosticTable.AsksForReview(GltfInterpretationCodes.AlphaModeUnknown), Is.True);
        }

        [Test]
        public void GivenMaskWithATexture_WhenInterpreted_ThenOpacityIsTheMapsAlphaAndTheCutoffDefaultsToHalf()
        {
            var s = Interpret("{\"alphaMode\":\"MASK\",\"pbrMetallicRoughness\":{\"baseColorTexture\":{\"index\":0}}}");

            Assert.That(s.Opacity!.Texture!.Channel, Is.EqualTo(TextureChannel.Alpha));
            Assert.That(s.Opacity.Constant, Is.EqualTo(new[] { 1f }), "the alpha factor stays beside the map, so a missing map leaves it");
            Assert.That(s.OpacityCutoff, Is.EqualTo(0.5f));
        }

        [Test]
        public void GivenDoubleSided_WhenInterpreted_ThenTheSurfaceSaysSo()
        {
            Assert.That(Interpret("{\"doubleSided\":true}").DoubleSided, Is.True);
            Assert.That(Interpret("{}").DoubleSided, Is.False);
        }

        [Test]
        public void GivenTexCoordSets_WhenInterpreted_ThenTheUvSetFollowsAndBeyondThreeFallsBack()
        {
            var s = Interpret("{\"pbrMetallicRoughness\":{\"baseColorTexture\":{\"index\":0,\"texCoord\":1}},\"emissiveFactor\":[1,1,1],\"emissiveTexture\":{\"index\":1,\"texCoord\":4}}");

            Assert.That(s.BaseColor!.Texture!.UvSet, Is.EqualTo(1));
            Assert.That(s.EmissionColor!.Texture!.UvSet, Is.EqualTo(0));
            GltfTestSupport.Single(s.Diagnostics, GltfInterpretationCodes.UvSetLimited);
        }

        [Test]
        public void GivenASamplerWithClampAndMirror_WhenInterpreted_ThenEachAxisGetsItsBorderMode()
        {
            var s = Interpret("{\"pbrMetallicRoughness\":{\"baseColorTexture\":{\"index\":2}}}");

            Assert.That(s.BaseColor!.Texture!.WrapU, Is.EqualTo(TextureWrap.Clamp));
            Assert.That(s.BaseColor.Texture.WrapV, Is.EqualTo(TextureWrap.Mirror));
            var image = OctaneGraphBuilder.Build(s, OctaneTarget.Universal).Material.FindPin("albedo")!.Target!;
            Assert.That(image.FindPin("borderModeU")!.Inline!.Attributes[0].Text, Is.EqualTo("3"));
            Assert.That(image.FindPin("borderModeV")!.Inline!.Attributes[0].Text, Is.EqualTo("4"));
        }

        [Test]
        public void GivenKhrTextureTransform_WhenInterpreted_ThenTheOffsetIsFlippedIntoVUpSpace()
        {
            var s = Interpret("{\"pbrMetallicRoughness\":{\"baseColorTexture\":{\"index\":0,\"extensions\":{\"KHR_texture_transform\":{\"offset\":[0.25,0.1],\"scale\":[2,3]}}}}}");

            var uv = s.BaseColor!.Texture!.Transform;
            Assert.That(uv.ScaleU, Is.EqualTo(2f));
            Assert.That(uv.ScaleV, Is.EqualTo(3f));
            Assert.That(uv.OffsetU, Is.EqualTo(0.25f).Within(1e-6f));
            Assert.That(uv.OffsetV, Is.EqualTo(1 - 0.1f - 3).Within(1e-6f), "glTFast/UniVRM: offset.y = 1 - offset.y - scale.y");
            Assert.That(uv.RotationDegrees, Is.EqualTo(0));
        }

        /// <summary>
        /// The V-direction check: for any point, looking the texture up through the converted transform in V-up UVs must hit the
        /// same texel as glTF's own transform in its V-down UVs. Texel (s, t) in glTF is (s, 1 - t) in V-up space.
        /// </summary>
        [TestCase(0.0, 0.0, 0.0, 1.0, 1.0)]
        [TestCase(0.25, 0.1, 0.0, 2.0, 3.0)]
        [TestCase(0.5, -0.25, 0.7853981633974483, 1.0, 1.0)]
        [TestCase(-0.3, 0.6, 1.2, 0.5, 4.0)]
        [TestCase(1.5, 2.0, -2.5, -1.0, 2.0)]
        public void GivenAnyTextureTransform_WhenConvertedToVUp_ThenEveryPointSamplesTheSameTexelAsGltf(double ox, double oy, double r, double sx, double sy)
        {
            var uv = GltfTextureTransform.ToUvTransform(ox, oy, r, sx, sy);
            foreach (var (u, vUp) in new[] { (0.0, 0.0), (1.0, 0.0), (0.0, 1.0), (0.3, 0.8), (2.5, -1.25) })
            {
                // glTF: the mesh stores v' = 1 - vUp; KHR_texture_transform: p' = T R S p with R = [cos sin; -sin cos].
                var gx = sx * u;
                var gy = sy * (1 - vUp);
                var gltfU = Math.Cos(r) * gx + Math.Sin(r) * gy + ox;
                var gltfV = -Math.Sin(r) * gx + Math.Cos(r) * gy + oy;
                // UvTransform: scale, then counter-clockwise rotation, then offset, in V-up space.
                var a = uv.RotationDegrees * Math.PI / 180;
                var px = uv.ScaleU * u;
                var py = uv.ScaleV * vUp;
                var upU = Math.Cos(a) * px - Math.Sin(a) * py + uv.OffsetU;
                var upV = Math.Sin(a) * px + Math.Cos(a) * py + uv.OffsetV;
                Assert.That(upU, Is.EqualTo(gltfU).Within(1e-5), "u at " + u + "," + vUp);
                Assert.That(upV, Is.EqualTo(1 - gltfV).Within(1e-5), "v at " + u + "," + vUp);
            }
        }

        [Test]
        public void GivenKhrTextureTransformOnTheCorpusTestFile_WhenInterpreted_ThenRotationIsKeptInDegrees()
        {
            var document = MaterialConverter.Readers.Gltf.GltfReader.ReadFile(GltfTestSupport.CorpusPath("assimp+assimp/test/models/glTF2/textureTransform/TextureTransformTest.gltf"));
            var rotation = document.Materials.Find(m => m.Name == "Rotation")!;

            var uv = GltfInterpreter.Interpret(rotation, EffectiveOptions.Defaults).BaseColor!.Texture!.Transform;

            Assert.That(uv.RotationDegrees, Is.EqualTo(22.5f).Within(1e-4f), "rotation 0.39269908 rad");
        }

        [Test]
        public void GivenKhrMaterialsUnlit_WhenInterpreted_ThenItIsEmissionOnlyWithANote()
        {
            var s = Interpret("{\"pbrMetallicRoughness\":{\"baseColorFactor\":[1,0.5,0.2,1]},\"extensions\":{\"KHR_materials_unlit\":{},\"KHR_materials_clearcoat\":{\"clearcoatFactor\":1}}}");

            GltfTestSupport.AreClose(s.EmissionColor!.Constant, 1f, 0.5f, 0.2f);
            Assert.That(s.EmissionStrength!.Constant, Is.EqualTo(new[] { 1f }));
            GltfTestSupport.AreClose(s.BaseColor!.Constant, 0f, 0f, 0f);
            Assert.That(s.SpecularWeight!.Constant, Is.EqualTo(new[] { 0f }));
            Assert.That(s.CoatWeight, Is.Null, "the exclusion rule drops clearcoat beside unlit");
            Assert.That(GltfTestSupport.Single(s.Diagnostics, GltfInterpretationCodes.UnlitAsEmission).Severity, Is.EqualTo(Severity.Approximated));
            StringAssert.Contains("KHR_materials_clearcoat", GltfTestSupport.Single(s.Diagnostics, GltfInterpretationCodes.ExtensionExcluded).Message);
        }

        [Test]
        public void GivenKhrMaterialsIor_WhenInterpreted_ThenItIsTheSpecularIorAndZeroIsApproximated()
        {
            Assert.That(Interpret("{\"extensions\":{\"KHR_materials_ior\":{\"ior\":1.33}}}").SpecularIor!.Constant, Is.EqualTo(new[] { 1.33f }));
            var zero = Interpret("{\"extensions\":{\"KHR_materials_ior\":{\"ior\":0}}}");
            Assert.That(zero.SpecularIor!.Constant, Is.EqualTo(new[] { 8f }));
            GltfTestSupport.Single(zero.Diagnostics, GltfInterpretationCodes.IorZero);
        }

        [Test]
        public void GivenKhrMaterialsTransmission_WhenInterpreted_ThenWeightTimesRedChannelIsThinWalledAndTintedByBaseColour()
        {
            var s = Interpret("{\"pbrMetallicRoughness\":{\"baseColorFactor\":[0.2,0.4,0.6,1]},\"extensions\":{\"KHR_materials_transmission\":{\"transmissionFactor\":0.8,\"transmissionTexture\":{\"index\":1}}}}");

            Assert.That(s.TransmissionWeight!.Constant, Is.EqualTo(new[] { 0.8f }));
            Assert.That(s.TransmissionWeight.Texture!.Channel, Is.EqualTo(TextureChannel.Red));
            Assert.That(s.ThinWalled, Is.True, "no KHR_materials_volume: thin-walled");
            GltfTestSupport.AreClose(s.TransmissionColor!.Constant, 0.2f, 0.4f, 0.6f);

            var transmission = OctaneGraphBuilder.Build(s, OctaneTarget.Universal).Material.FindPin("transmission")!.Target!;
            Assert.That(transmission.Type, Is.EqualTo(OctaneNodeTypes.Multiply), "constant tint x weight map");
            Assert.That(transmission.FindPin("texture1")!.Target!.Type, Is.EqualTo(OctaneNodeTypes.ChannelPicker), "the weight map's red channel");
        }

        [Test]
        public void GivenKhrMaterialsVolume_WhenInterpreted_ThenAttenuationIsTransmissionColourAtDepthAndTheSurfaceIsSolid()
        {
            var s = Interpret("{\"extensions\":{\"KHR_materials_transmission\":{\"transmissionFactor\":1},"
                              + "\"KHR_materials_volume\":{\"thicknessFactor\":0.5,\"attenuationColor\":[0.9,0.5,0.1],\"attenuationDistance\":0.02}}}");

            Assert.That(s.ThinWalled, Is.False);
            GltfTestSupport.AreClose(s.TransmissionColor!.Constant, 0.9f, 0.5f, 0.1f);
            Assert.That(s.TransmissionDepth!.Constant, Is.EqualTo(new[] { 0.02f }));
            GltfTestSupport.Single(s.Diagnostics, GltfInterpretationCodes.VolumeThickness);
            var standard = OctaneGraphBuilder.Build(s, OctaneTarget.StandardSurface).Material;
            Assert.That(standard.FindPin("transmissionDepth")!.Inline!.Attributes[0].Text, Is.EqualTo("0.02"));
        }

        [Test]
        public void GivenKhrMaterialsSpecular_WhenInterpreted_ThenWeightFromAlphaColourFromRgbAndAnHdrPeakRaisesTheIor()
        {
            var s = Interpret("{\"extensions\":{\"KHR_materials_specular\":{\"specularFactor\":0.5,\"specularTexture\":{\"index\":1},\"specularColorFactor\":[2,1,0.5]}}}");

            Assert.That(s.SpecularWeight!.Constant, Is.EqualTo(new[] { 0.5f }), "the weight stays within Octane's 0..1");
            Assert.That(s.SpecularWeight.Texture!.Channel, Is.EqualTo(TextureChannel.Alpha));
            GltfTestSupport.AreClose(s.SpecularColor!.Constant, 1f, 0.5f, 0.25f);
            // F0 = 0.04 x 2 = 0.08: the IOR (1 + sqrt 0.08) / (1 - sqrt 0.08).
            Assert.That(s.SpecularIor!.Constant![0], Is.EqualTo(1.7888f).Within(1e-3f));
        }

        [Test]
        public void GivenAnHdrSpecularColourBeyondOctanesIorRange_WhenInterpreted_ThenTheHighestIorIsUsedAndSaid()
        {
            var s = Interpret("{\"extensions\":{\"KHR_materials_specular\":{\"specularColorFactor\":[25,25,25]}}}");

            Assert.That(s.SpecularWeight!.Constant, Is.EqualTo(new[] { 1f }));
            Assert.That(s.SpecularIor!.Constant, Is.EqualTo(new[] { 8f }));
            Assert.That(s.Diagnostics.Any(d => d.Code == GltfInterpretationCodes.SpecularAboveOne && d.Severity == Severity.Approximated), Is.True);
        }

        [Test]
        public void GivenKhrMaterialsClearcoat_WhenInterpreted_ThenCoatWeightRoughnessNormalAndFixedIor()
        {
            var s = Interpret("{\"extensions\":{\"KHR_materials_clearcoat\":{\"clearcoatFactor\":0.7,\"clearcoatTexture\":{\"index\":1},"
                              + "\"clearcoatRoughnessFactor\":0.2,\"clearcoatRoughnessTexture\":{\"index\":1},\"clearcoatNormalTexture\":{\"index\":3,\"scale\":1}}}}");

            Assert.That(s.CoatWeight!.Constant, Is.EqualTo(new[] { 0.7f }));
            Assert.That(s.CoatWeight.Texture!.Channel, Is.EqualTo(TextureChannel.Red));
            Assert.That(s.CoatRoughness!.Constant, Is.EqualTo(new[] { 0.2f }));
            Assert.That(s.CoatRoughness.Texture!.Channel, Is.EqualTo(TextureChannel.Green));
            Assert.That(s.CoatIor!.Constant, Is.EqualTo(new[] { 1.5f }));
            Assert.That(GltfTestSupport.FileOf(SurfaceInput.FromTexture(s.CoatNormal!.Texture, s.CoatNormal.Origin)), Is.EqualTo("t3.png"));

            var coating = OctaneGraphBuilder.Build(s, OctaneTarget.Universal).Material.FindPin("coating")!.Target!;
            Assert.That(coating.Type, Is.EqualTo(OctaneNodeTypes.Multiply));
            Assert.That(coating.FindPin("texture1")!.Target!.Type, Is.EqualTo(OctaneNodeTypes.ChannelPicker), "the red weight, not the whole RGB image");
        }

        [Test]
        public void GivenKhrMaterialsSheen_WhenInterpreted_ThenSheenColourAndRoughnessFromAlpha()
        {
            var s = Interpret("{\"extensions\":{\"KHR_materials_sheen\":{\"sheenColorFactor\":[0.1,0.2,0.3],\"sheenRoughnessFactor\":0.5,\"sheenRoughnessTexture\":{\"index\":1}}}}");

            Assert.That(s.SheenWeight!.Constant, Is.EqualTo(new[] { 1f }));
            GltfTestSupport.AreClose(s.SheenColor!.Constant, 0.1f, 0.2f, 0.3f);
            Assert.That(s.SheenRoughness!.Constant, Is.EqualTo(new[] { 0.5f }));
            Assert.That(s.SheenRoughness.Texture!.Channel, Is.EqualTo(TextureChannel.Alpha));
            Assert.That(Interpret("{\"extensions\":{\"KHR_materials_sheen\":{}}}").SheenColor, Is.Null, "black sheen (the default) is none");
        }

        [Test]
        public void GivenKhrMaterialsAnisotropy_WhenInterpreted_ThenStrengthAndRotationAsAFractionOfATurn()
        {
            var s = Interpret("{\"extensions\":{\"KHR_materials_anisotropy\":{\"anisotropyStrength\":0.6,\"anisotropyRotation\":1.5707963267948966}}}");

            Assert.That(s.SpecularAnisotropy!.Constant, Is.EqualTo(new[] { 0.6f }));
            Assert.That(s.SpecularRotation!.Constant![0], Is.EqualTo(0.25f).Within(1e-6f));
            var mapped = Interpret("{\"extensions\":{\"KHR_materials_anisotropy\":{\"anisotropyStrength\":1,\"anisotropyTexture\":{\"index\":1}}}}");
            Assert.That(mapped.SpecularAnisotropy!.Texture!.Channel, Is.EqualTo(TextureChannel.Blue));
            Assert.That(mapped.SpecularAnisotropy.Constant, Is.EqualTo(new[] { 1f }), "kept for Universal's constant-only pin");
            GltfTestSupport.Single(mapped.Diagnostics, GltfInterpretationCodes.AnisotropyDirection);
        }

        [Test]
        public void GivenKhrMaterialsIridescence_WhenInterpreted_ThenAThinFilmOfTheMaximumThicknessAndItsIor()
        {
            var s = Interpret("{\"extensions\":{\"KHR_materials_iridescence\":{\"iridescenceFactor\":1,\"iridescenceIor\":1.8,\"iridescenceThicknessMaximum\":500}}}");

            Assert.That(s.ThinFilmThickness!.Constant, Is.EqualTo(new[] { 500f }));
            Assert.That(s.ThinFilmIor!.Constant, Is.EqualTo(new[] { 1.8f }));
            GltfTestSupport.None(s.Diagnostics, GltfInterpretationCodes.Iridescence);
            var film = OctaneGraphBuilder.Build(s, OctaneTarget.Universal).Material.FindPin("filmwidth")!.Inline!;
            Assert.That(film.Attributes[0].Text, Is.EqualTo("0.5"), "Universal's film width is in micrometres");
            var weighted = Interpret("{\"extensions\":{\"KHR_materials_iridescence\":{\"iridescenceFactor\":0.5,\"iridescenceThicknessTexture\":{\"index\":1}}}}");
            Assert.That(weighted.ThinFilmThickness!.Texture!.Channel, Is.EqualTo(TextureChannel.Green));
            Assert.That(weighted.ThinFilmIor!.Constant, Is.EqualTo(new[] { 1.3f }));
            Assert.That(GltfTestSupport.Single(weighted.Diagnostics, GltfInterpretationCodes.Iridescence).Severity, Is.EqualTo(Severity.Approximated));
        }

        [Test]
        public void GivenKhrMaterialsDispersion_WhenInterpreted_ThenTheAbbeNumberIsTwentyOverDispersion()
        {
            var s = Interpret("{\"extensions\":{\"KHR_materials_transmission\":{\"transmissionFactor\":1},\"KHR_materials_volume\":{\"thicknessFactor\":1},\"KHR_materials_dispersion\":{\"dispersion\":0.4}}}");

            Assert.That(s.TransmissionDispersionAbbe!.Constant![0], Is.EqualTo(50f).Within(1e-4f));
            var material = OctaneGraphBuilder.Build(s, OctaneTarget.Universal).Material;
            Assert.That(material.FindPin("dispersionMode")!.Inline!.Attributes[0].Text, Is.EqualTo("1"));
            Assert.That(material.FindPin("dispersion_coefficient_B")!.Inline!.Attributes[0].Text, Is.EqualTo("50 0 0"));
            var opaque = Interpret("{\"extensions\":{\"KHR_materials_dispersion\":{\"dispersion\":0.4}}}");
            Assert.That(opaque.TransmissionDispersionAbbe, Is.Null);
        }

        [Test]
        public void GivenKhrMaterialsDiffuseTransmission_WhenInterpreted_ThenThinWalledSubsurfaceBecomesDiffuseThinWallTransmission()
        {
            var s = Interpret("{\"pbrMetallicRoughness\":{\"baseColorFactor\":[0.5,0.5,0.5,1],\"metallicFactor\":0},\"extensions\":{\"KHR_materials_diffuse_transmission\":"
                              + "{\"diffuseTransmissionFactor\":0.25,\"diffuseTransmissionColorFactor\":[0.2,0.9,0.2]}}}");

            Assert.That(s.SubsurfaceWeight!.Constant, Is.EqualTo(new[] { 0.25f }));
            GltfTestSupport.AreClose(s.SubsurfaceColor!.Constant, 0.2f, 0.9f, 0.2f);
            Assert.That(s.ThinWalled, Is.True);
            var material = OctaneGraphBuilder.Build(s, OctaneTarget.Universal).Material;
            Assert.That(material.FindPin("transmissionType")!.Inline!.Attributes[0].Text, Is.EqualTo("3"), "Thin wall (diffuse)");
            Assert.That(material.FindPin("albedo")!.Inline!.Attributes[0].Text, Is.EqualTo("0.375 0.375 0.375"), "the transmitted quarter leaves the albedo");
        }

        [Test]
        public void GivenSpecularGlossinessFactors_WhenInterpreted_ThenKhronosConversionGivesMetalnessAndBaseColour()
        {
            var s = Interpret("{\"extensions\":{\"KHR_materials_pbrSpecularGlossiness\":{\"diffuseFactor\":[0.5,0.5,0.5,1],\"specularFactor\":[0.04,0.04,0.04],\"glossinessFactor\":0.75}}}");

            Assert.That(s.Metalness!.Constant![0], Is.EqualTo(0f).Within(1e-6f), "F0 0.04 is a dielectric");
            GltfTestSupport.AreClose(s.BaseColor!.Constant, 0.5f, 0.5f, 0.5f);
            Assert.That(s.SpecularRoughness!.Constant![0], Is.EqualTo(0.25f).Within(1e-6f));
            var gold = Interpret("{\"extensions\":{\"KHR_materials_pbrSpecularGlossiness\":{\"diffuseFactor\":[0,0,0,1],\"specularFactor\":[1,0.766,0.336]}}}");
            Assert.That(gold.Metalness!.Constant![0], Is.EqualTo(1f).Within(1e-4f), "a black diffuse with a bright coloured F0 is a metal");
            GltfTestSupport.AreClose(gold.BaseColor!.Constant, 1f, 0.766f, 0.336f);
        }

        [Test]
        public void GivenSpecularGlossinessMaps_WhenInterpreted_ThenRoughnessIsTheInvertedGlossAlphaAndTheLossIsReported()
        {
            var s = Interpret("{\"extensions\":{\"KHR_materials_pbrSpecularGlossiness\":{\"diffuseTexture\":{\"index\":0},\"specularGlossinessTexture\":{\"index\":1}}}}");

            Assert.That(GltfTestSupport.FileOf(s.BaseColor), Is.EqualTo("t0.png"));
            Assert.That(s.SpecularRoughness!.Texture!.Channel, Is.EqualTo(TextureChannel.Alpha));
            Assert.That(s.SpecularRoughness.Offset, Is.EqualTo(1f), "roughness = 1 - glossinessFactor x a");
            Assert.That(s.SpecularRoughness.Constant, Is.EqualTo(new[] { -1f }));
            Assert.That(s.Metalness!.Constant, Is.EqualTo(new[] { 0f }));
            Assert.That(GltfTestSupport.Single(s.Diagnostics, GltfInterpretationCodes.SpecularGlossinessMaps).Severity, Is.EqualTo(Severity.Approximated));
            Assert.That(s.Diagnostics.Any(d => d.Code == GltfInterpretationCodes.SpecularGlossiness), Is.False, "the exact conversion of factors is another code");
            var roughness = OctaneGraphBuilder.Build(s, OctaneTarget.Universal).Material.FindPin("roughness")!.Target!;
            Assert.That(roughness.Type, Is.EqualTo(OctaneNodeTypes.AlphaImage), "1 - a is the image's own invert");
            Assert.That(roughness.FindPin("invert")!.Inline!.Attributes[0].Text, Is.EqualTo("1"));
        }

        [Test]
        public void GivenAGlossinessFactorWithItsMap_WhenBuilt_ThenRoughnessIsOneMinusFactorTimesAlphaExactly()
        {
            var s = Interpret("{\"extensions\":{\"KHR_materials_pbrSpecularGlossiness\":{\"glossinessFactor\":0.5,\"specularGlossinessTexture\":{\"index\":1}}}}");

            Assert.That(s.SpecularRoughness!.Offset, Is.EqualTo(1f));
            Assert.That(s.SpecularRoughness.Constant, Is.EqualTo(new[] { -0.5f }));
            StringAssert.DoesNotContain("glossinessFactor 0.5 is not applied", GltfTestSupport.Single(s.Diagnostics, GltfInterpretationCodes.SpecularGlossinessMaps).Message);
            var range = OctaneGraphBuilder.Build(s, OctaneTarget.Universal).Material.FindPin("roughness")!.Target!;
            Assert.That(range.Type, Is.EqualTo(OctaneNodeTypes.Range));
            Assert.That(range.FindPin("outputMin")!.Inline!.Attributes[0].Text, Is.EqualTo("1"), "a = 0: roughness 1");
            Assert.That(range.FindPin("outputMax")!.Inline!.Attributes[0].Text, Is.EqualTo("0.5"), "a = 1: roughness 1 - 0.5");
            Assert.That(range.FindPin("input")!.Target!.Type, Is.EqualTo(OctaneNodeTypes.AlphaImage));
        }

        [Test]
        public void GivenAMaterialOfAVariant_WhenInterpreted_ThenAnInfoNamesTheVariant()
        {
            var document = MaterialConverter.Readers.Gltf.GltfReader.ReadFile(GltfTestSupport.CorpusPath("KhronosGroup+glTF-Blender-IO/tests/roundtrip/18_variants/18_variants.gltf"));

            var s = GltfInterpreter.Interpret(document.Materials.Find(m => m.Name == "Red")!, EffectiveOptions.Defaults);

            StringAssert.Contains("Variant_Red", GltfTestSupport.Single(s.Diagnostics, GltfInterpretationCodes.Variant).Message);
        }

        [Test]
        public void GivenFactorsOutsideTheirRange_WhenInterpreted_ThenTheyAreClampedWithADiagnostic()
        {
            var s = Interpret("{\"pbrMetallicRoughness\":{\"metallicFactor\":1.5,\"baseColorFactor\":[2,0,0,1]}}");

            Assert.That(s.Metalness!.Constant, Is.EqualTo(new[] { 1f }));
            GltfTestSupport.AreClose(s.BaseColor!.Constant, 1f, 0f, 0f);
            Assert.That(s.Diagnostics, Has.Exactly(2).Matches<Diagnostic>(d => d.Code == GltfInterpretationCodes.OutOfRange));
        }
    }
}

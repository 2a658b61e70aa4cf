using System;
using System.Collections.Generic;
using System.Globalization;
using System.Linq;
using MaterialConverter.Interpretation.Gltf;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Options;
using MaterialConverter.Model.Source;
using MaterialConverter.Model.Surface;
using MaterialConverter.Octane.Building;
using MaterialConverter.Octane.Catalogue;
using MaterialConverter.Octane.Graph;
using NUnit.Framework;

namespace MaterialConverter.Tests.Gltf
{
    /// <summary>
    /// Families of glTF inputs that used to lose something: every combination of KHR_materials_volume's factors and textures,
    /// with and without transmission; factors whose texture is missing; sheen roughness; clearcoat textures under
    /// KHR_texture_transform. Made files here, the corpus in <see cref="GltfCorpusConversionTests"/> and below.
    /// </summary>
    public class GltfFidelityTests
    {
        private static float[] Values(OctaneNode inline) => inline.FindAttribute("value")!.Text.Split(' ').Select(v => float.Parse(v, CultureInfo.InvariantCulture)).ToArray();

        public static IEnumerable<TestCaseData> VolumeCases()
        {
            foreach (var transmission in new[] { true, false })
            foreach (var factor in new float?[] { null, 0, 0.5f })
            foreach (var texture in new[] { false, true })
            foreach (var distance in new float?[] { null, 2 })
            foreach (var color in new[] { false, true })
                yield return new TestCaseData(transmission, factor, texture, distance, color).SetName(
                    "GivenVolume(transmission " + transmission + ", thicknessFactor " + (factor?.ToString(CultureInfo.InvariantCulture) ?? "absent") + ", thicknessTexture " + texture
                    + ", attenuationDistance " + (distance?.ToString(CultureInfo.InvariantCulture) ?? "absent") + ", attenuationColor " + color + ")_WhenConverted_ThenBeersLawHoldsOrTheWallIsThin");
        }

        [TestCaseSource(nameof(VolumeCases))]
        public void GivenEveryCombinationOfTheVolumeExtension_WhenConverted_ThenTheMediumFollowsBeersLawExactlyWhenTheMaterialIsSolid(
            bool transmission, float? factor, bool texture, float? distance, bool color)
        {
            var volume = new List<string>();
            if (factor.HasValue) volume.Add("\"thicknessFactor\":" + factor.Value.ToString(CultureInfo.InvariantCulture));
            if (texture) volume.Add("\"thicknessTexture\":{\"index\":1}");
            if (distance.HasValue) volume.Add("\"attenuationDistance\":" + distance.Value.ToString(CultureInfo.InvariantCulture));
            if (color) volume.Add("\"attenuationColor\":[0.5,0.25,1]");
            var json = "{\"extensions\":{" + (transmission ? "\"KHR_materials_transmission\":{\"transmissionFactor\":1}," : "")
                       + "\"KHR_materials_volume\":{" + string.Join(",", volume) + "}}}";

            var s = GltfTestSupport.Interpret(json);
            var universal = OctaneGraphBuilder.Build(s, OctaneTarget.Universal);
            var standard = OctaneGraphBuilder.Build(s, OctaneTarget.StandardSurface);
            var medium = universal.Material.FindPin("medium")?.Target;

            var solid = transmission && factor > 0;
            var absorbs = solid && distance.HasValue && color;
            if (!transmission)
            {
                Assert.That(universal.Material.FindPin("transmission"), Is.Null);
                Assert.That(s.Diagnostics.Any(d => d.Code == GltfInterpretationCodes.NoEffect && d.Message.Contains("KHR_materials_volume has no effect")), Is.True);
            }
            else
            {
                Assert.That(s.ThinWalled, Is.EqualTo(!solid), "thickness 0 (the default factor, whatever the texture) is thin-walled");
                Assert.That(universal.Material.FindPin("transmissionType")!.Inline!.FindAttribute("value")!.Text, Is.EqualTo(solid ? "0" : "2"), "specular transmission through a solid, thin wall otherwise");
            }
            Assert.That(medium != null, Is.EqualTo(absorbs));
            Assert.That(standard.Material.FindPin("transmissionDepth") != null, Is.EqualTo(absorbs));
            Assert.That(universal.Diagnostics.Concat(s.Diagnostics).Where(d => d.Severity == Severity.Lost), Is.Empty, "nothing of the volume is dropped");
            if (!absorbs) return;
            // Beer's law: after attenuationDistance metres white light has become attenuationColor.
            var absorption = Values(medium!.FindPin("absorption")!.Inline!);
            var density = Values(medium.FindPin("scale")!.Inline!)[0];
            var kept = absorption.Select(a => Math.Exp(-a * density * distance!.Value)).ToArray();
            Assert.That(kept, Is.EqualTo(new[] { 0.5, 0.25, 1.0 }).Within(1e-5));
            Assert.That(Values(standard.Material.FindPin("transmissionColor")!.Inline!), Is.EqualTo(new[] { 0.5f, 0.25f, 1f }));
            Assert.That(Values(standard.Material.FindPin("transmissionDepth")!.Inline!)[0], Is.EqualTo(distance));
        }

        /// <summary>Every glTF texture that scales a factor, with the pin the factor reaches (Universal) and its value.</summary>
        private static readonly (string json, string pin, float[] expected)[] s_FactorsWithMissingMaps =
        {
            ("{\"pbrMetallicRoughness\":{\"metallicRoughnessTexture\":{\"index\":1}}}", "metallic", new[] { 1f }),
            ("{\"pbrMetallicRoughness\":{\"metallicRoughnessTexture\":{\"index\":1}}}", "roughness", new[] { 1f }),
            ("{\"pbrMetallicRoughness\":{\"metallicFactor\":0.3,\"roughnessFactor\":0.6,\"metallicRoughnessTexture\":{\"index\":1}}}", "roughness", new[] { 0.6f }),
            ("{\"pbrMetallicRoughness\":{\"baseColorFactor\":[0.5,0.4,0.3,1],\"baseColorTexture\":{\"index\":0}}}", "albedo", new[] { 0.5f, 0.4f, 0.3f }),
            ("{\"pbrMetallicRoughness\":{\"baseColorTexture\":{\"index\":0}}}", "albedo", new[] { 1f, 1f, 1f }),
            ("{\"alphaMode\":\"BLEND\",\"pbrMetallicRoughness\":{\"baseColorFactor\":[1,1,1,0.4],\"baseColorTexture\":{\"index\":0}}}", "opacity", new[] { 0.4f }),
            ("{\"extensions\":{\"KHR_materials_specular\":{\"specularTexture\":{\"index\":1}}}}", "specular", new[] { 1f }),
            ("{\"extensions\":{\"KHR_materials_transmission\":{\"transmissionFactor\":0.7,\"transmissionTexture\":{\"index\":1}}}}", "transmission", new[] { 0.7f, 0.7f, 0.7f }),
            ("{\"extensions\":{\"KHR_materials_clearcoat\":{\"clearcoatFactor\":1,\"clearcoatTexture\":{\"index\":1}}}}", "coating", new[] { 1f, 1f, 1f }),
            ("{\"extensions\":{\"KHR_materials_clearcoat\":{\"clearcoatFactor\":1,\"clearcoatRoughnessFactor\":0.4,\"clearcoatRoughnessTexture\":{\"index\":1}}}}", "coatingRoughness", new[] { 0.4f }),
            ("{\"extensions\":{\"KHR_materials_sheen\":{\"sheenColorFactor\":[0.2,0.3,0.4],\"sheenColorTexture\":{\"index\":0}}}}", "sheen", new[] { 0.2f, 0.3f, 0.4f }),
            ("{\"extensions\":{\"KHR_materials_sheen\":{\"sheenColorFactor\":[1,1,1],\"sheenRoughnessFactor\":0.8,\"sheenRoughnessTexture\":{\"index\":1}}}}", "sheenRoughness", new[] { 0.8f }),
            ("{\"extensions\":{\"KHR_materials_iridescence\":{\"iridescenceFactor\":1,\"iridescenceThicknessMaximum\":500,\"iridescenceThicknessTexture\":{\"index\":1}}}}", "filmwidth", new[] { 0.5f }),
        };

        public static IEnumerable<TestCaseData> MissingMapCases()
            => s_FactorsWithMissingMaps.Select((c, i) => new TestCaseData(i).SetName("GivenAMissingMapFor_" + c.pin + "_" + i + "_WhenBuilt_ThenTheFactorItMultipliesIsWritten"));

        [TestCaseSource(nameof(MissingMapCases))]
        public void GivenAMapThatCannotBeFound_WhenBuilt_ThenThePinHoldsTheFactorTheMapWouldHaveScaled(int index)
        {
            var (json, pin, expected) = s_FactorsWithMissingMaps[index];
            // The virtual folder holds no image: every texture is missing.
            var material = GltfTestSupport.Read(GltfTestSupport.Document(json)).Materials.Single();
            var s = GltfInterpreter.Interpret(material, EffectiveOptions.Defaults);
            var result = OctaneGraphBuilder.Build(s, OctaneTarget.Universal);

            var written = result.Material.FindPin(pin);
            Assert.That(written?.Inline, Is.Not.Null, pin + " keeps its factor instead of Octane's default:\n" + GltfTestSupport.Describe(result.Diagnostics));
            Assert.That(Values(written!.Inline!).Take(expected.Length), Is.EqualTo(expected).Within(1e-6f));
            Assert.That(result.Diagnostics.Where(d => d.Code == OctaneBuildCodes.MissingTexture), Is.Not.Empty, "the missing map is still reported");
        }

        [Test]
        public void GivenARoughMetalWhoseMapIsMissing_WhenBuilt_ThenItStaysARoughMetal()
        {
            var material = GltfTestSupport.Read(GltfTestSupport.Document("{\"pbrMetallicRoughness\":{\"metallicRoughnessTexture\":{\"index\":1}}}")).Materials.Single();
            var built = OctaneGraphBuilder.Build(GltfInterpreter.Interpret(material, EffectiveOptions.Defaults), OctaneTarget.StandardSurface).Material;

            Assert.That(Values(built.FindPin("metallic")!.Inline!)[0], Is.EqualTo(1f), "glTF's metallicFactor default, not Octane's 0");
            Assert.That(Values(built.FindPin("roughness")!.Inline!)[0], Is.EqualTo(1f), "glTF's roughnessFactor default, not Octane's glossy default");
        }

        [TestCase("{\"sheenColorFactor\":[1,1,1],\"sheenColorTexture\":{\"index\":0},\"sheenRoughnessFactor\":0.7}", 0.7f, false)]
        [TestCase("{\"sheenColorFactor\":[1,1,1],\"sheenRoughnessTexture\":{\"index\":1}}", 0f, true)]
        [TestCase("{\"sheenColorFactor\":[1,1,1],\"sheenRoughnessFactor\":0.35,\"sheenRoughnessTexture\":{\"index\":1}}", 0.35f, true)]
        [TestCase("{\"sheenColorFactor\":[0.5,0.5,0.5],\"sheenColorTexture\":{\"index\":0},\"sheenRoughnessFactor\":1,\"sheenRoughnessTexture\":{\"index\":1}}", 1f, true)]
        public void GivenSheenRoughnessAsFactorOrTexture_WhenBuilt_ThenOctanesSheenRoughnessIsFactorTimesAlpha(string sheen, float factor, bool textured)
        {
            var s = GltfTestSupport.Interpret("{\"extensions\":{\"KHR_materials_sheen\":" + sheen + "}}");

            foreach (var target in new[] { OctaneTarget.Universal, OctaneTarget.StandardSurface })
            {
                var pin = OctaneGraphBuilder.Build(s, target).Material.FindPin("sheenRoughness");
                Assert.That(pin, Is.Not.Null, "Octane's default sheen roughness (0.2) must not stand in for glTF's");
                if (!textured)
                {
                    Assert.That(Values(pin!.Inline!)[0], Is.EqualTo(factor));
                    continue;
                }
                var source = pin!.Target!;
                if (factor != 1)
                {
                    Assert.That(source.Type, Is.EqualTo(OctaneNodeTypes.Multiply));
                    Assert.That(Values(source.FindPin("texture2")!.Inline!)[0], Is.EqualTo(factor));
                    source = source.FindPin("texture1")!.Target!;
                }
                Assert.That(source.Type, Is.EqualTo(OctaneNodeTypes.AlphaImage), "sheenRoughnessTexture's alpha");
            }
        }

        [TestCase("2024.1")]
        [TestCase("2020.1")]
        public void GivenClearcoatTexturesWithTextureTransforms_WhenBuilt_ThenTheCoatIsThereWithEachTexturesOwnPlacement(string version)
        {
            var s = GltfTestSupport.Interpret("{\"extensions\":{\"KHR_materials_clearcoat\":{\"clearcoatFactor\":0.9,"
                + "\"clearcoatTexture\":{\"index\":0,\"extensions\":{\"KHR_texture_transform\":{\"scale\":[2,2]}}},"
                + "\"clearcoatRoughnessFactor\":0.5,\"clearcoatRoughnessTexture\":{\"index\":1,\"extensions\":{\"KHR_texture_transform\":{\"offset\":[0.5,0],\"texCoord\":1}}},"
                + "\"clearcoatNormalTexture\":{\"index\":3,\"scale\":0.5,\"extensions\":{\"KHR_texture_transform\":{\"rotation\":1.5707963}}}}}}");

            Assert.That(s.CoatWeight!.Texture!.Transform.ScaleU, Is.EqualTo(2f));
            Assert.That(s.CoatRoughness!.Texture!.UvSet, Is.EqualTo(1), "the transform's texCoord overrides");
            Assert.That(s.CoatNormal!.Texture.Transform.RotationDegrees, Is.Not.EqualTo(0f));
            foreach (var target in new[] { OctaneTarget.Universal, OctaneTarget.StandardSurface })
            {
                var result = OctaneGraphBuilder.Build(s, target, OctaneVersion.Parse(version));
                var material = result.Material;
                Assert.That(material.FindPin("coating"), Is.Not.Null, "the coating is produced");
                Assert.That(Image(material.FindPin("coating")!).FindPin("transform")!.Inline!.FindAttribute("scale")!.Text, Is.EqualTo("0.5 0.5 1"), "tiling 2 is placement scale 0.5");
                var rough = Image(material.FindPin("coatingRoughness")!);
                Assert.That(rough.FindPin("transform"), Is.Not.Null);
                Assert.That(rough.FindPin("projection"), Is.Not.Null, "UV set 2");
                var normal = material.FindPin("coatingNormal")!.Target!;
                Assert.That(normal.FindPin("transform")!.Inline!.FindAttribute("rotation")!.Text, Is.Not.EqualTo("0 0 0"));
                Assert.That(Values(normal.FindPin("power")!.Inline!)[0], Is.EqualTo(0.5f));
                Assert.That(result.Diagnostics.Where(d => d.Severity == Severity.Lost), Is.Empty, GltfTestSupport.Describe(result.Diagnostics));
            }
        }

        /// <summary>The image under a pin, past Multiply (a factor) and Channel picker (a packed channel).</summary>
        private static OctaneNode Image(OctanePin pin)
        {
            var node = pin.Target!;
            while (node.Type == OctaneNodeTypes.Multiply || node.Type == OctaneNodeTypes.ChannelPicker)
                node = (node.FindPin("texture1") ?? node.FindPin("texture"))!.Target!;
            return node;
        }

        [Test]
        public void GivenTheCorpusVolume_WhenConverted_ThenTheAbsorptionMediumReproducesItsAttenuation()
        {
            var document = GltfTestSupport.Read(System.IO.File.ReadAllText(GltfTestSupport.CorpusPath("KhronosGroup+glTF-Blender-IO/tests/roundtrip/22_factors/22_factors.gltf")),
                path: GltfTestSupport.CorpusPath("KhronosGroup+glTF-Blender-IO/tests/roundtrip/22_factors/22_factors.gltf"));
            var s = GltfInterpreter.Interpret(document.Materials.Single(), EffectiveOptions.Defaults);
            var result = OctaneGraphBuilder.Build(s, OctaneTarget.Universal);

            var medium = result.Material.FindPin("medium")!.Target!;
            var absorption = Values(medium.FindPin("absorption")!.Inline!);
            var density = Values(medium.FindPin("scale")!.Inline!)[0];
            Assert.That(absorption.Select(a => Math.Exp(-a * density * 1)), Is.EqualTo(new[] { 0.8, 0.8, 0.8 }).Within(1e-5), "attenuationColor 0.8 at attenuationDistance 1 m");
            Assert.That(result.Diagnostics.Where(d => d.Code == OctaneBuildCodes.NoPinForChannel && d.Message.Contains("transmission depth")), Is.Empty);
            Assert.That(result.Material.FindPin("coating"), Is.Not.Null);
            Assert.That(result.Material.FindPin("sheenRoughness")!.Target, Is.Not.Null);
        }
    }
}

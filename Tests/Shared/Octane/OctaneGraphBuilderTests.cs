using System.Linq;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Options;
using MaterialConverter.Model.Source;
using MaterialConverter.Model.Surface;
using MaterialConverter.Octane.Building;
using MaterialConverter.Octane.Catalogue;
using MaterialConverter.Octane.Graph;
using MaterialConverter.Octane.Validation;
using NUnit.Framework;

namespace MaterialConverter.Tests.Octane
{
    public class OctaneGraphBuilderTests
    {
        private static readonly ValueOrigin s_Origin = new ValueOrigin("test", SourceLocation.None);

        private static TextureReference Texture(string path, ColorSpace space, TextureChannel channel = TextureChannel.Default)
            => new TextureReference(path, space, channel);

        private static float[] Value(OctaneNode node) { Assert.That(node.Attributes[0].TryGetFloats(out var v), Is.True); return v; }

        [Test]
        public void GivenConstants_WhenBuiltAsUniversal_ThenValuesAreInlineWithExplicitBrdfAndMaterialOut()
        {
            var s = new SurfaceDescription("Red plastic")
            {
                BaseColor = SurfaceInput.Color(0.8f, 0.1f, 0.1f, s_Origin),
                SpecularRoughness = SurfaceInput.Scalar(0.4f, s_Origin),
                SpecularIor = SurfaceInput.Scalar(1.45f, s_Origin),
            };
            var result = OctaneGraphBuilder.Build(s, OctaneTarget.Universal);

            var material = result.Material;
            Assert.That(material.Type, Is.EqualTo(OctaneNodeTypes.Universal));
            Assert.That(material.FindAttribute("compatibilityVersion")!.Text, Is.EqualTo("14000011"));
            Assert.That(material.FindPin("albedo")!.Inline!.Type, Is.EqualTo(OctaneNodeTypes.RgbColor));
            Assert.That(Value(material.FindPin("albedo")!.Inline!), Is.EqualTo(new[] { 0.8f, 0.1f, 0.1f }));
            Assert.That(material.FindPin("roughness")!.Inline!.Type, Is.EqualTo(OctaneNodeTypes.GrayscaleColor));
            Assert.That(material.FindPin("index4")!.Inline!.Type, Is.EqualTo(OctaneNodeTypes.FloatValue), "PT_FLOAT pins take a Float value node");
            Assert.That(material.FindPin("index4")!.Inline!.Attributes[0].Text, Is.EqualTo("1.45 0 0"));
            Assert.That(material.FindPin("brdf")!.Inline!.Attributes[0].Text, Is.EqualTo("6"), "GGX energy preserving, always explicit");
            var output = result.Graph.Nodes.Single(n => n.Type == OctaneNodeTypes.MaterialOut);
            Assert.That(output.FindPin("input")!.Target, Is.SameAs(material));
        }

        [Test]
        public void GivenColourAndDataMaps_WhenBuilt_ThenGammaIsTwoPointTwoForColourAndOneForData()
        {
            var s = new SurfaceDescription("m")
            {
                BaseColor = SurfaceInput.FromTexture(Texture("/t/albedo.png", ColorSpace.Srgb), s_Origin),
                SpecularRoughness = SurfaceInput.FromTexture(Texture("/t/rough.png", ColorSpace.Linear), s_Origin),
                Normal = new NormalMapInput(Texture("/t/normal.png", ColorSpace.Linear), 1, NormalConvention.OpenGl, s_Origin),
            };
            var material = OctaneGraphBuilder.Build(s, OctaneTarget.Universal).Material;

            var albedo = material.FindPin("albedo")!.Target!;
            var rough = material.FindPin("roughness")!.Target!;
            var normal = material.FindPin("normal")!.Target!;
            Assert.That(albedo.Type, Is.EqualTo(OctaneNodeTypes.RgbImage));
            Assert.That(albedo.FindPin("gamma")!.Inline!.Attributes[0].Text, Is.EqualTo("2.2 0 0"));
            Assert.That(rough.Type, Is.EqualTo(OctaneNodeTypes.GrayscaleImage));
            Assert.That(rough.FindPin("gamma")!.Inline!.Attributes[0].Text, Is.EqualTo("1 0 0"));
            Assert.That(normal.Type, Is.EqualTo(OctaneNodeTypes.RgbImage));
            Assert.That(normal.FindPin("gamma")!.Inline!.Attributes[0].Text, Is.EqualTo("1 0 0"));
            Assert.That(albedo.FindAttribute("filename")!.Text, Is.EqualTo("/t/albedo.png"));
            Assert.That(albedo.FindAttribute("initialColorSpaceSelected")!.Text, Is.EqualTo("1"));
        }

        [Test]
        public void GivenConstantTimesTexture_WhenBuilt_ThenAMultiplyNodeCombinesThem()
        {
            var s = new SurfaceDescription("m") { BaseColor = SurfaceInput.Product(new[] { 0.5f, 0.5f, 1f }, Texture("/t/a.png", ColorSpace.Srgb), s_Origin) };
            var material = OctaneGraphBuilder.Build(s, OctaneTarget.Universal).Material;
            var multiply = material.FindPin("albedo")!.Target!;
            Assert.That(multiply.Type, Is.EqualTo(OctaneNodeTypes.Multiply));
            Assert.That(multiply.FindPin("texture1")!.Target!.Type, Is.EqualTo(OctaneNodeTypes.RgbImage));
            Assert.That(Value(multiply.FindPin("texture2")!.Inline!), Is.EqualTo(new[] { 0.5f, 0.5f, 1f }));
        }

        [Test]
        public void GivenPackedChannelsOfOneImage_WhenBuilt_ThenChannelPickersShareOneImageNode()
        {
            var orm = "/t/orm.png";
            var s = new SurfaceDescription("m")
            {
                SpecularRoughness = SurfaceInput.FromTexture(Texture(orm, ColorSpace.Linear, TextureChannel.Green), s_Origin),
                Metalness = SurfaceInput.FromTexture(Texture(orm, ColorSpace.Linear, TextureChannel.Blue), s_Origin),
            };
            var result = OctaneGraphBuilder.Build(s, OctaneTarget.Universal);
            var rough = result.Material.FindPin("roughness")!.Target!;
            var metal = result.Material.FindPin("metallic")!.Target!;
            Assert.That(rough.Type, Is.EqualTo(OctaneNodeTypes.ChannelPicker));
            Assert.That(rough.FindPin("colorChannel")!.Inline!.Attributes[0].Text, Is.EqualTo("1"));
            Assert.That(metal.FindPin("colorChannel")!.Inline!.Attributes[0].Text, Is.EqualTo("2"));
            Assert.That(rough.FindPin("texture")!.Target, Is.SameAs(metal.FindPin("texture")!.Target));
            Assert.That(result.Graph.Nodes.Count(n => n.Type == OctaneNodeTypes.RgbImage), Is.EqualTo(1));
        }

        [Test]
        public void GivenAlphaOpacityAndMissingTexture_WhenBuilt_ThenAlphaImageIsUsedAndTheMissingOneIsReportedNotInvented()
        {
            var missing = Texture("C:/gone/spec.png", ColorSpace.Linear);
            missing.IsMissing = true;
            var s = new SurfaceDescription("m")
            {
                Opacity = SurfaceInput.FromTexture(Texture("/t/cutout.png", ColorSpace.Linear, TextureChannel.Alpha), s_Origin),
                SpecularRoughness = SurfaceInput.Product(new[] { 0.3f }, missing, s_Origin),
            };
            var result = OctaneGraphBuilder.Build(s, OctaneTarget.Universal);
            Assert.That(result.Material.FindPin("opacity")!.Target!.Type, Is.EqualTo(OctaneNodeTypes.AlphaImage));
            Assert.That(result.Material.FindPin("roughness")!.Inline!.Attributes[0].Text, Is.EqualTo("0.3"), "the constant part stays");
            Assert.That(result.Graph.Nodes.Any(n => n.FindAttribute("filename")?.Text == "C:/gone/spec.png"), Is.False);
            Assert.That(result.Diagnostics.Any(d => d.Code == OctaneBuildCodes.MissingTexture && d.Severity == Severity.Lost), Is.True);
        }

        [Test]
        public void GivenAnAlphaCutout_WhenBuilt_ThenOpacityGoesThroughAComparisonAtTheCutoff()
        {
            var s = new SurfaceDescription("leaf")
            {
                Opacity = SurfaceInput.FromTexture(Texture("/t/leaf.png", ColorSpace.Linear, TextureChannel.Alpha), s_Origin),
                OpacityCutoff = 0.4f,
            };
            var result = OctaneGraphBuilder.Build(s, OctaneTarget.Universal);
            var compare = result.Material.FindPin("opacity")!.Target!;
            Assert.That(compare.Type, Is.EqualTo(OctaneNodeTypes.Comparison));
            Assert.That(compare.FindPin("texture1")!.Target!.Type, Is.EqualTo(OctaneNodeTypes.AlphaImage));
            Assert.That(Value(compare.FindPin("texture2")!.Inline!)[0], Is.EqualTo(0.4f).Within(1e-6));
            Assert.That(compare.FindPin("operationType")!.Inline!.Attributes[0].Text, Is.EqualTo("5"), "A >= B: glTF MASK and Unity keep alpha at the cutoff");
            Assert.That(OctaneGraphValidator.Validate(result.Document).Where(d => d.Severity == Severity.Error), Is.Empty);

            var constant = new SurfaceDescription("c") { Opacity = SurfaceInput.Scalar(0.3f, s_Origin), OpacityCutoff = 0.5f };
            Assert.That(Value(OctaneGraphBuilder.Build(constant, OctaneTarget.Universal).Material.FindPin("opacity")!.Inline!)[0], Is.EqualTo(0f), "a constant is cut at build time");
        }

        [Test]
        public void GivenGlass_WhenBuiltAsUniversal_ThenTransmissionIsSetAndAlbedoDarkened()
        {
            var s = new SurfaceDescription("glass")
            {
                BaseColor = SurfaceInput.Color(0.8f, 0.8f, 0.8f, s_Origin),
                TransmissionWeight = SurfaceInput.Scalar(0.75f, s_Origin),
                TransmissionColor = SurfaceInput.Color(0.9f, 1f, 0.9f, s_Origin),
            };
            var material = OctaneGraphBuilder.Build(s, OctaneTarget.Universal).Material;
            Assert.That(Value(material.FindPin("albedo")!.Inline!)[0], Is.EqualTo(0.2f).Within(1e-6));
            Assert.That(Value(material.FindPin("transmission")!.Inline!), Is.EqualTo(new[] { 0.675f, 0.75f, 0.675f }).Within(1e-6));
            Assert.That(material.FindPin("transmissionType")!.Inline!.Attributes[0].Text, Is.EqualTo("0"));
            Assert.That(material.FindPin("opacity"), Is.Null, "glass is not a cut-out");
        }

        [Test]
        public void GivenAnEmissionMapThatIsMissingWithNoFactor_WhenBuilt_ThenNothingEmitsAndTheMapIsReported()
        {
            var s = new SurfaceDescription("glow") { EmissionColor = SurfaceInput.FromTexture(new TextureReference("/t/glow.png", ColorSpace.Srgb) { IsMissing = true }, s_Origin) };

            var build = OctaneGraphBuilder.Build(s, OctaneTarget.Universal);

            Assert.That(build.Material.FindPin("emission"), Is.Null, "no Texture emission node left to emit Octane's default");
            Assert.That(build.Diagnostics.Select(d => d.Code), Has.Member(OctaneBuildCodes.MissingTexture));
        }

        [Test]
        public void GivenAMappedBaseWeight_WhenBuiltAsUniversal_ThenTheAlbedoIsMultipliedByItsMap()
        {
            var s = new SurfaceDescription("weighted")
            {
                BaseColor = SurfaceInput.Color(0.5f, 0.25f, 1f, s_Origin),
                BaseWeight = SurfaceInput.Product(new[] { 0.5f }, new TextureReference("/t/weight.png", ColorSpace.Linear), s_Origin),
            };
            var build = OctaneGraphBuilder.Build(s, OctaneTarget.Universal);

            var multiply = build.Material.FindPin("albedo")!.Target!;
            Assert.That(multiply.Type, Is.EqualTo(OctaneNodeTypes.Multiply));
            Assert.That(Value(multiply.FindPin("texture1")!.Inline!), Is.EqualTo(new[] { 0.25f, 0.125f, 0.5f }).Within(1e-6), "colour x the weight's constant part");
            Assert.That(multiply.FindPin("texture2")!.Target!.Attributes.Single(a => a.Name == "filename").Text, Does.EndWith("weight.png"));
        }

        [Test]
        public void GivenOnlyAMappedBaseWeight_WhenBuiltAsUniversal_ThenTheDefaultBaseColourIsMultipliedByIt()
        {
            var s = new SurfaceDescription("weighted") { BaseWeight = SurfaceInput.FromTexture(new TextureReference("/t/weight.png", ColorSpace.Linear), s_Origin) };

            var multiply = OctaneGraphBuilder.Build(s, OctaneTarget.Universal).Material.FindPin("albedo")!.Target!;

            Assert.That(multiply.Type, Is.EqualTo(OctaneNodeTypes.Multiply));
            Assert.That(Value(multiply.FindPin("texture1")!.Inline!), Is.EqualTo(new[] { 0.8f, 0.8f, 0.8f }).Within(1e-6), "the base colour's default 0.8");
        }

        [TestCase(1f, 0.8f)]
        [TestCase(0.5f, 0.5f)]
        [TestCase(0f, 0.2f)]
        public void GivenTransmissionOnAMetal_WhenBuiltAsUniversal_ThenOnlyTheDielectricPartDarkensTheAlbedo(float metallic, float albedo)
        {
            var s = new SurfaceDescription("metal glass")
            {
                BaseColor = SurfaceInput.Color(0.8f, 0.8f, 0.8f, s_Origin),
                Metalness = SurfaceInput.Scalar(metallic, s_Origin),
                TransmissionWeight = SurfaceInput.Scalar(0.75f, s_Origin),
            };
            var material = OctaneGraphBuilder.Build(s, OctaneTarget.Universal).Material;
            Assert.That(Value(material.FindPin("albedo")!.Inline!)[0], Is.EqualTo(albedo).Within(1e-6), "0.8 x (1 - 0.75 x (1 - metallic)): a metal's albedo is its reflection");
        }

        [Test]
        public void GivenEmissionBumpDisplacement_WhenBuilt_ThenDedicatedNodesAreLinked()
        {
            var s = new SurfaceDescription("m")
            {
                EmissionColor = SurfaceInput.Color(1, 0.5f, 0, s_Origin),
                EmissionStrength = SurfaceInput.Scalar(3, s_Origin),
                Bump = new BumpInput(Texture("/t/h.png", ColorSpace.Linear), 0.002f, s_Origin),
                Displacement = new DisplacementInput(Texture("/t/d.png", ColorSpace.Linear), 0.05f, 0.5f, s_Origin),
            };
            var material = OctaneGraphBuilder.Build(s, OctaneTarget.Universal).Material;
            var emission = material.FindPin("emission")!.Target!;
            Assert.That(emission.Type, Is.EqualTo(OctaneNodeTypes.TextureEmission));
            Assert.That(emission.FindPin("power")!.Inline!.Attributes[0].Text, Is.EqualTo("3 0 0"));
            Assert.That(emission.FindPin("surfaceBrightness")!.Inline!.Attributes[0].Text, Is.EqualTo("1"));
            Assert.That(material.FindPin("bump")!.Target!.Type, Is.EqualTo(OctaneNodeTypes.GrayscaleImage));
            Assert.That(material.FindPin("bumpHeight")!.Inline!.Attributes[0].Text, Is.EqualTo("0.002 0 0"));
            var displacement = material.FindPin("displacement")!.Target!;
            Assert.That(displacement.Type, Is.EqualTo(OctaneNodeTypes.TextureDisplacement));
            Assert.That(displacement.FindPin("amount")!.Inline!.Attributes[0].Text, Is.EqualTo("0.05 0 0"));
            Assert.That(displacement.FindPin("black_level")!.Inline!.Attributes[0].Text, Is.EqualTo("0.5 0 0"));
        }

        [Test]
        public void GivenSpecularTint_WhenBuiltForEachTarget_ThenUniversalReportsItAndStandardSurfaceKeepsIt()
        {
            var s = new SurfaceDescription("m") { SpecularColor = SurfaceInput.Color(1, 0.8f, 0.5f, s_Origin), BaseColor = SurfaceInput.Color(0.5f, 0.5f, 0.5f, s_Origin) };
            var universal = OctaneGraphBuilder.Build(s, OctaneTarget.Universal);
            var standard = OctaneGraphBuilder.Build(s, OctaneTarget.StandardSurface);
            Assert.That(universal.Diagnostics.Any(d => d.Code == OctaneBuildCodes.NoPinForChannel), Is.True);
            Assert.That(standard.Material.Type, Is.EqualTo(OctaneNodeTypes.StandardSurface));
            Assert.That(Value(standard.Material.FindPin("specularColor")!.Inline!), Is.EqualTo(new[] { 1f, 0.8f, 0.5f }));
            Assert.That(standard.Material.FindPin("base")!.Inline!.Attributes[0].Text, Is.EqualTo("1"), "Octane's base default is 0.8: always written");
        }

        [Test]
        public void GivenDirectXNormalMapAndUvTransform_WhenBuilt_ThenGreenIsFlippedAndTransformIsInline()
        {
            var texture = Texture("/t/n.png", ColorSpace.Linear);
            texture.Transform = new UvTransform(2, 3, 0.25f, 0.5f, 0);
            texture.UvSet = 1;
            var s = new SurfaceDescription("m") { Normal = new NormalMapInput(texture, 1, NormalConvention.DirectX, s_Origin) };
            var material = OctaneGraphBuilder.Build(s, OctaneTarget.Universal).Material;
            var inverter = material.FindPin("normal")!.Target!;
            Assert.That(inverter.Type, Is.EqualTo(OctaneNodeTypes.ChannelInverter));
            Assert.That(inverter.FindPin("invert1")!.Inline!.Attributes[0].Text, Is.EqualTo("1"));
            var image = inverter.FindPin("texture")!.Target!;
            var transform = image.FindPin("transform")!.Inline!;
            Assert.That(transform.Type, Is.EqualTo(OctaneNodeTypes.TransformValue));
            // Octane places the texture: the inverse of the tiling (OctaneConventionTests checks it point by point).
            Assert.That(transform.FindAttribute("scale")!.Text, Is.EqualTo("0.5 0.33333334 1"));
            Assert.That(transform.FindAttribute("translation")!.Text, Is.EqualTo("-0.125 -0.16666667 0"));
            Assert.That(image.FindPin("projection")!.Inline!.FindPin("uvSet")!.Inline!.Attributes[0].Text, Is.EqualTo("2 0 0"), "UV set 1 (0-based) is Octane's set 2");
        }

        [Test]
        public void GivenOutOfRangeConstants_WhenBuilt_ThenTheyAreClampedAndReported()
        {
            var s = new SurfaceDescription("m") { SpecularRoughness = SurfaceInput.Scalar(1.7f, s_Origin), SpecularIor = SurfaceInput.Scalar(12f, s_Origin) };
            var result = OctaneGraphBuilder.Build(s, OctaneTarget.Universal);
            Assert.That(result.Material.FindPin("roughness")!.Inline!.Attributes[0].Text, Is.EqualTo("1"));
            Assert.That(result.Material.FindPin("index4")!.Inline!.Attributes[0].Text, Is.EqualTo("8 0 0"));
            Assert.That(result.Diagnostics.Count(d => d.Code == OctaneBuildCodes.ValueClamped), Is.EqualTo(2));
        }
    }
}

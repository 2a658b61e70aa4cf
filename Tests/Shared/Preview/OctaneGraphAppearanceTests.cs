using System.Globalization;
using System.Linq;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Options;
using MaterialConverter.Model.Source;
using MaterialConverter.Model.Surface;
using MaterialConverter.Octane.Building;
using MaterialConverter.Octane.Catalogue;
using MaterialConverter.Octane.Graph;
using MaterialConverter.Preview;
using NUnit.Framework;

namespace MaterialConverter.Tests.Preview
{
    /// <summary>
    /// The converted side read back from an Octane graph: what each node and pin means comes from the catalogue (defaults,
    /// ranges, enum labels), what it cannot draw is noted, and a graph edited after building is drawn as edited.
    /// </summary>
    [TestFixture]
    public class OctaneGraphAppearanceTests
    {
        private static readonly ValueOrigin s_Origin = new ValueOrigin("test", SourceLocation.None);

        private static (OctaneGraph Graph, OctaneNode Material) Graph(int type = OctaneNodeTypes.Universal)
        {
            var graph = new OctaneGraph("m");
            var material = graph.Add(new OctaneNode(type, "m"));
            var output = graph.Add(new OctaneNode(OctaneNodeTypes.MaterialOut, "m"));
            output.Connect("input", material);
            return (graph, material);
        }

        private static OctaneNode Image(OctaneGraph graph, string file, float gamma, int type = OctaneNodeTypes.RgbImage)
        {
            var image = graph.Add(new OctaneNode(type, file));
            image.Attributes.Add(OctaneAttribute.FileName("filename", file));
            image.SetPin("gamma", OctaneValueNodes.Float(gamma));
            return image;
        }

        private static float[] CatalogueDefault(int type, string pin)
        {
            Assert.That(OctaneText.TryParseFloats(OctaneNodeCatalogue.FindPin(type, pin)!.DefaultText!, out var values), Is.True);
            return values;
        }

        [Test]
        public void GivenAnEmptyUniversalNode_ThenEveryChannelIsTheCataloguesDefault_AndTheLegacyBsdfIsNoted()
        {
            var (graph, _) = Graph();
            var read = OctaneGraphAppearance.Read(graph);
            var s = read.Surface;
            Assert.That(s.BaseColor!.Constant, Is.EqualTo(CatalogueDefault(OctaneNodeTypes.Universal, "albedo")));
            Assert.That(s.SpecularRoughness!.Constant, Is.EqualTo(CatalogueDefault(OctaneNodeTypes.Universal, "roughness")));
            Assert.That(s.SpecularIor!.Constant![0], Is.EqualTo(CatalogueDefault(OctaneNodeTypes.Universal, "index4")[0]));
            Assert.That(s.SpecularWeight!.Constant, Is.EqualTo(CatalogueDefault(OctaneNodeTypes.Universal, "specular")));
            Assert.That(s.Opacity, Is.Null, "opacity 1 is opaque");
            Assert.That(s.CoatWeight ?? s.SheenColor ?? s.TransmissionWeight ?? s.EmissionColor, Is.Null, "black coating, sheen and no links draw nothing");
            // brdf defaults to the legacy "Octane" model (catalogue), which the builder never leaves in place.
            Assert.That(read.Model.EnergyPreserving, Is.False);
            Assert.That(read.Notes, Has.Some.Contains("'brdf' 'Octane' drawn as GGX"));
        }

        [Test]
        public void GivenTheUniversalModel_ThenItsDefaultsAreTheCataloguesPinDefaults()
        {
            Assert.That(PbrShadingModel.Universal.DefaultBase, Is.EqualTo(CatalogueDefault(OctaneNodeTypes.Universal, "albedo").Average()).Within(1e-6));
            Assert.That(PbrShadingModel.Universal.DefaultRoughness, Is.EqualTo(CatalogueDefault(OctaneNodeTypes.Universal, "roughness")[0]));
        }

        [Test]
        public void GivenABuiltGraphEditedAfterBuilding_ThenTheEditIsWhatIsRead()
        {
            var s = new SurfaceDescription("m")
            {
                BaseColor = SurfaceInput.Color(0.8f, 0.1f, 0.1f, s_Origin),
                SpecularRoughness = SurfaceInput.Scalar(0.4f, s_Origin),
                Metalness = SurfaceInput.Scalar(0.25f, s_Origin),
            };
            var build = OctaneGraphBuilder.Build(s, OctaneTarget.Universal);
            build.Material.SetPin("roughness", OctaneValueNodes.Grayscale(0.9f));

            var read = OctaneGraphAppearance.Read(build.Graph);
            Assert.That(read.Surface.BaseColor!.Constant, Is.EqualTo(new[] { 0.8f, 0.1f, 0.1f }));
            Assert.That(read.Surface.Metalness!.Constant, Is.EqualTo(new[] { 0.25f }));
            Assert.That(read.Surface.SpecularRoughness!.Constant, Is.EqualTo(new[] { 0.9f }), "the graph, not the SurfaceDescription");
            Assert.That(read.Model, Is.SameAs(PbrShadingModel.Universal), "brdf 6 is 'GGX (energy preserving)' by its catalogue label");
            Assert.That(read.Notes, Is.Empty);
        }

        [Test]
        public void GivenAnImageNode_ThenGammaInvertPowerTransformUvSetAndBorderModesAreRead()
        {
            var (graph, material) = Graph();
            var image = Image(graph, "/t/albedo.png", 2.2f);
            image.SetPin("invert", OctaneValueNodes.Bool(true));
            image.SetPin("power", OctaneValueNodes.Grayscale(0.5f));
            image.SetPin("transform", OctaneValueNodes.Transform(0.5f, 0.25f, 90, 0.1f, 0.2f));
            image.SetPin("projection", OctaneValueNodes.MeshUvProjection(2, OctaneDocument.DefaultVersion));
            image.SetPin("borderModeU", OctaneValueNodes.Enum(3));
            image.SetPin("borderModeV", OctaneValueNodes.Enum(4));
            material.Connect("albedo", image);

            var albedo = OctaneGraphAppearance.Read(graph).Surface.BaseColor!;
            var t = albedo.Texture!;
            Assert.That(t.Path, Is.EqualTo("/t/albedo.png"));
            Assert.That(t.ColorSpace, Is.EqualTo(ColorSpace.Srgb), "gamma 2.2");
            Assert.That(t.Invert, Is.True);
            Assert.That(albedo.Constant, Is.EqualTo(new[] { 0.5f }), "power scales the image");
            Assert.That(new[] { t.Transform.ScaleU, t.Transform.ScaleV, t.Transform.RotationDegrees, t.Transform.OffsetU, t.Transform.OffsetV },
                Is.EqualTo(new[] { 4f, 2f, -90f, -0.4f, 0.4f }).Within(1e-5f), "the lookup is the placement's inverse: uv' = S⁻¹ R(−90°) (uv − t)");
            Assert.That(t.UvSet, Is.EqualTo(1), "Octane's UV set 2 is the second set");
            Assert.That(t.WrapU, Is.EqualTo(TextureWrap.Clamp), "'Clamp value'");
            Assert.That(t.WrapV, Is.EqualTo(TextureWrap.Mirror), "'Mirror'");
        }

        [TestCase(1f, ColorSpace.Linear, false)]
        [TestCase(2.2f, ColorSpace.Srgb, false)]
        [TestCase(1.8f, ColorSpace.Srgb, true)]
        [TestCase(1.3f, ColorSpace.Linear, true)]
        public void GivenAnImageGamma_ThenItIsDecodedByTheNearerColourSpace_AndAnyOtherGammaIsNoted(float gamma, ColorSpace expected, bool noted)
        {
            var (graph, material) = Graph();
            material.Connect("albedo", Image(graph, "/t/a.png", gamma));
            var read = OctaneGraphAppearance.Read(graph);
            Assert.That(read.Surface.BaseColor!.Texture!.ColorSpace, Is.EqualTo(expected));
            Assert.That(read.Notes.Any(n => n.Contains("gamma " + gamma.ToString(CultureInfo.InvariantCulture))), Is.EqualTo(noted));
        }

        [Test]
        public void GivenAnImageWithoutGamma_ThenTheCataloguesDefaultOfOneReadsItLinearly()
        {
            var (graph, material) = Graph();
            var image = graph.Add(new OctaneNode(OctaneNodeTypes.RgbImage, "a"));
            image.Attributes.Add(OctaneAttribute.FileName("filename", "/t/a.png"));
            material.Connect("albedo", image);
            Assert.That(OctaneGraphAppearance.Read(graph).Surface.BaseColor!.Texture!.ColorSpace, Is.EqualTo(ColorSpace.Linear));
        }

        [Test]
        public void GivenAChannelPickerAndAnAlphaImage_ThenTheirChannelsAreRead()
        {
            var (graph, material) = Graph();
            var picker = graph.Add(new OctaneNode(OctaneNodeTypes.ChannelPicker, "pick"));
            picker.Connect("texture", Image(graph, "/t/orm.png", 1));
            picker.SetPin("colorChannel", OctaneValueNodes.Enum(2));
            material.Connect("metallic", picker);
            material.Connect("opacity", Image(graph, "/t/cut.png", 1, OctaneNodeTypes.AlphaImage));

            var s = OctaneGraphAppearance.Read(graph).Surface;
            Assert.That(s.Metalness!.Texture!.Channel, Is.EqualTo(TextureChannel.Blue), "label '3'");
            Assert.That(s.Opacity!.Texture!.Channel, Is.EqualTo(TextureChannel.Alpha));
        }

        [Test]
        public void GivenMultiplyAndMixNodes_ThenConstantTimesImageAndADecalAreRead_AndImageTimesImageIsNoted()
        {
            var (graph, material) = Graph();
            var multiply = graph.Add(new OctaneNode(OctaneNodeTypes.Multiply, "x"));
            multiply.Connect("texture1", Image(graph, "/t/rough.png", 1, OctaneNodeTypes.GrayscaleImage));
            multiply.SetPin("texture2", OctaneValueNodes.Grayscale(0.5f));
            material.Connect("roughness", multiply);
            var mix = graph.Add(new OctaneNode(OctaneNodeTypes.MixTexture, "decal"));
            mix.Connect("amount", Image(graph, "/t/mask.png", 1, OctaneNodeTypes.GrayscaleImage));
            mix.Connect("texture1", Image(graph, "/t/decal.png", 2.2f));
            mix.SetPin("texture2", OctaneValueNodes.Rgb(0.2f, 0.3f, 0.4f));
            material.Connect("albedo", mix);
            var both = graph.Add(new OctaneNode(OctaneNodeTypes.Multiply, "xx"));
            both.Connect("texture1", Image(graph, "/t/s1.png", 1, OctaneNodeTypes.GrayscaleImage));
            both.Connect("texture2", Image(graph, "/t/s2.png", 1, OctaneNodeTypes.GrayscaleImage));
            material.Connect("specular", both);

            var read = OctaneGraphAppearance.Read(graph);
            Assert.That(read.Surface.SpecularRoughness!.Constant, Is.EqualTo(new[] { 0.5f }));
            Assert.That(read.Surface.SpecularRoughness.Texture!.Path, Is.EqualTo("/t/rough.png"));
            var albedo = read.Surface.BaseColor!;
            Assert.That(albedo.Texture!.Path, Is.EqualTo("/t/decal.png"));
            Assert.That(albedo.DecalMask!.Path, Is.EqualTo("/t/mask.png"));
            Assert.That(albedo.Constant, Is.EqualTo(new[] { 0.2f, 0.3f, 0.4f }));
            Assert.That(read.Surface.SpecularWeight!.Constant, Is.EqualTo(CatalogueDefault(OctaneNodeTypes.Universal, "specular")), "drawn at the pin's default");
            Assert.That(read.Notes, Has.Some.Contains("Multiply of two images"));
        }

        [Test]
        public void GivenANormalMapBehindAGreenInverterWithPower_ThenItIsDirectXAtThatStrength()
        {
            var (graph, material) = Graph();
            var image = Image(graph, "/t/n.png", 1);
            image.SetPin("power", OctaneValueNodes.Grayscale(0.4f));
            var inverter = graph.Add(new OctaneNode(OctaneNodeTypes.ChannelInverter, "flip"));
            inverter.Connect("texture", image);
            inverter.SetPin("invert1", OctaneValueNodes.Bool(true));
            material.Connect("normal", inverter);

            var normal = OctaneGraphAppearance.Read(graph).Surface.Normal!;
            Assert.That(normal.Convention, Is.EqualTo(NormalConvention.DirectX));
            Assert.That(normal.Strength, Is.EqualTo(0.4f), "the image's power is the strength (octane-conventions.md)");
            Assert.That(normal.Texture.ColorSpace, Is.EqualTo(ColorSpace.Linear));
        }

        [Test]
        public void GivenABumpMapThroughAMultiply_ThenItsHeightIsBumpHeightTimesTheFactor()
        {
            var (graph, material) = Graph();
            var multiply = graph.Add(new OctaneNode(OctaneNodeTypes.Multiply, "x"));
            multiply.Connect("texture1", Image(graph, "/t/h.png", 1, OctaneNodeTypes.GrayscaleImage));
            multiply.SetPin("texture2", OctaneValueNodes.Grayscale(0.5f));
            material.Connect("bump", multiply);
            material.SetPin("bumpHeight", OctaneValueNodes.Float(0.004f));
            Assert.That(OctaneGraphAppearance.Read(graph).Surface.Bump!.Height, Is.EqualTo(0.002f).Within(1e-9));

            material.Pins.RemoveAll(p => p.Name == "bumpHeight");
            Assert.That(OctaneGraphAppearance.Read(graph).Surface.Bump!.Height, Is.EqualTo(CatalogueDefault(OctaneNodeTypes.Universal, "bumpHeight")[0] * 0.5f).Within(1e-9));
        }

        [TestCase(5, true)]
        [TestCase(1, true)]
        [TestCase(0, false)]
        [TestCase(2, false)]
        public void GivenAComparisonInOpacity_ThenAGreaterThanCutIsACutout_AndAnyOtherIsNotedAndDrawnOpaque(int operation, bool cutout)
        {
            var (graph, material) = Graph();
            var compare = graph.Add(new OctaneNode(OctaneNodeTypes.Comparison, "cut"));
            compare.Connect("texture1", Image(graph, "/t/a.png", 1, OctaneNodeTypes.AlphaImage));
            compare.SetPin("texture2", OctaneValueNodes.Grayscale(0.4f));
            compare.SetPin("operationType", OctaneValueNodes.Enum(operation));
            material.Connect("opacity", compare);

            var read = OctaneGraphAppearance.Read(graph);
            Assert.That(read.Surface.OpacityCutoff, cutout ? Is.EqualTo(0.4f) : Is.Null);
            Assert.That(read.Surface.Opacity == null, Is.EqualTo(!cutout));
            Assert.That(read.Notes.Any(n => n.Contains("not an alpha cut-out")), Is.EqualTo(!cutout));
        }

        [Test]
        public void GivenANodeTheReaderDoesNotKnow_ThenItIsNotedAndThePinsDefaultIsDrawn()
        {
            var (graph, material) = Graph();
            var correction = graph.Add(new OctaneNode(OctaneNodeTypes.ColorCorrection, "cc"));
            correction.Connect("texture", Image(graph, "/t/a.png", 2.2f));
            material.Connect("albedo", correction);
            material.Connect("roughness", graph.Add(new OctaneNode(4242, "future node")));
            material.Connect("medium", graph.Add(new OctaneNode(58, "absorption medium")));

            var read = OctaneGraphAppearance.Read(graph);
            Assert.That(read.Surface.BaseColor!.Constant, Is.EqualTo(CatalogueDefault(OctaneNodeTypes.Universal, "albedo")));
            Assert.That(read.Notes, Has.Some.Contains("'albedo': the Color correction node is not drawn"));
            Assert.That(read.Notes, Has.Some.Contains("'roughness': the node type 4242 node is not drawn"));
            Assert.That(read.Notes, Has.Some.Contains("'medium': the Absorption node is not drawn"), "a medium changes the look");
        }

        [Test]
        public void GivenAnOtherMaterialTypeOrNone_ThenItIsNotedAndDrawnAsAUniversalMaterialAtItsDefaults()
        {
            var (glossy, _) = Graph(OctaneNodeTypes.Glossy);
            var read = OctaneGraphAppearance.Read(glossy);
            Assert.That(read.Notes, Has.Some.Contains("Glossy material is not drawn"));
            Assert.That(read.Surface.BaseColor!.Constant, Is.EqualTo(CatalogueDefault(OctaneNodeTypes.Universal, "albedo")));
            Assert.That(OctaneGraphAppearance.Read(new OctaneGraph("empty")).Notes, Has.Some.Contains("no material node"));
        }

        [Test]
        public void GivenALinkCycle_ThenTheReadingEndsWithANote()
        {
            var (graph, material) = Graph();
            var loop = graph.Add(new OctaneNode(OctaneNodeTypes.Multiply, "loop"));
            loop.Connect("texture1", loop);
            material.Connect("albedo", loop);
            var read = OctaneGraphAppearance.Read(graph);
            Assert.That(read.Notes, Has.Some.Contains("deeper than"));
            Assert.That(read.Surface.BaseColor!.Constant, Is.EqualTo(CatalogueDefault(OctaneNodeTypes.Universal, "albedo")));
        }

        [Test]
        public void GivenUniversalTransmission_ThenTheAlbedoAndTheTransmissionStaySeparate()
        {
            var (graph, material) = Graph();
            material.SetPin("albedo", OctaneValueNodes.Rgb(0, 0, 0));
            material.SetPin("transmission", OctaneValueNodes.Rgb(0.2f, 1, 0.2f));
            material.SetPin("transmissionType", OctaneValueNodes.Enum(2));
            var read = OctaneGraphAppearance.Read(graph);
            Assert.That(read.Surface.ThinWalled, Is.True, "'Thin wall'");
            Assert.That(read.Surface.TransmissionColor!.Constant, Is.EqualTo(new[] { 0.2f, 1, 0.2f }));
            Assert.That(read.Model.SeparateTransmission, Is.True);
            var c = PreviewTestSupport.At(SwatchRenderer.Render(graph, new MemoryTextureSource()), 0.55, 0.6);
            Assert.That(c[1], Is.GreaterThan(2 * c[0]), "green glass over the backdrop");
        }

        [Test]
        public void GivenAStandardSurfaceEmissionNode_ThenOnlyTheEmissionWeightLetsItGlow()
        {
            var (graph, material) = Graph(OctaneNodeTypes.StandardSurface);
            var emission = graph.Add(new OctaneNode(OctaneNodeTypes.TextureEmission, "glow"));
            emission.SetPin("efficiency or texture", OctaneValueNodes.Rgb(1, 0.5f, 0));
            emission.SetPin("power", OctaneValueNodes.Float(2));
            emission.SetPin("surfaceBrightness", OctaneValueNodes.Bool(true));
            material.Connect("emission", emission);
            Assert.That(OctaneGraphAppearance.Read(graph).Surface.EmissionColor, Is.Null, "emissionWeight defaults to 0 (catalogue)");

            material.SetPin("emissionWeight", OctaneValueNodes.Grayscale(1));
            material.SetPin("emissionColor", OctaneValueNodes.Rgb(1, 1, 0.5f));
            var s = OctaneGraphAppearance.Read(graph).Surface;
            Assert.That(s.EmissionColor!.Constant, Is.EqualTo(new[] { 1, 0.5f, 0 }));
            Assert.That(s.EmissionStrength!.Constant, Is.EqualTo(new[] { 2f }));
        }

        [TestCase(6, true, "GGX energy preserving")]
        [TestCase(2, false, "(GGX,")]
        [TestCase(1, false, "(GGX,")]
        public void GivenAUniversalBrdf_ThenItsCatalogueLabelDecidesTheEnergyCompensation(int brdf, bool preserving, string name)
        {
            var (graph, material) = Graph();
            material.SetPin("brdf", OctaneValueNodes.Enum(brdf));
            var read = OctaneGraphAppearance.Read(graph);
            Assert.That(read.Model.EnergyPreserving, Is.EqualTo(preserving));
            Assert.That(read.Model.Name, Does.Contain(name));
            Assert.That(read.Notes.Any(n => n.Contains("'Beckmann' drawn as GGX")), Is.EqualTo(brdf == 1));
        }

        [TestCase(2f, 2f, 30f, 0.1f, 0.2f)]
        [TestCase(4f, 0.5f, 90f, 0.25f, -0.5f)]
        [TestCase(-1f, 3f, 0f, 1f, 0f)]
        [TestCase(3f, 1.5f, 0f, 0.5f, 0.75f)]
        public void GivenASourceTiling_WhenBuiltAsOctanesPlacementAndReadBack_ThenTheSwatchSamplesWithTheSameLookup(float scaleU, float scaleV, float rotation, float offsetU, float offsetV)
        {
            var map = new TextureReference("/t/base.png", ColorSpace.Srgb) { Transform = new UvTransform(scaleU, scaleV, offsetU, offsetV, rotation) };
            var s = new SurfaceDescription("tiled") { BaseColor = SurfaceInput.FromTexture(map, s_Origin) };

            var read = OctaneGraphAppearance.Read(OctaneGraphBuilder.Build(s, OctaneTarget.Universal).Graph);

            var t = read.Surface.BaseColor!.Texture!.Transform;
            Assert.That(new[] { t.ScaleU, t.ScaleV, t.RotationDegrees, t.OffsetU, t.OffsetV },
                Is.EqualTo(new[] { scaleU, scaleV, rotation, offsetU, offsetV }).Within(1e-4f));
            Assert.That(read.Notes, Is.Empty);
        }

        [Test]
        public void GivenARotatedPlacementWithUnequalScales_WhenRead_ThenTheShearIsNoted()
        {
            var (graph, material) = Graph();
            var image = Image(graph, "/t/albedo.png", 2.2f);
            image.SetPin("transform", OctaneValueNodes.Transform(2, 3, 30, 0, 0));
            material.Connect("albedo", image);

            var read = OctaneGraphAppearance.Read(graph);

            Assert.That(read.Notes, Has.Some.Contains("shears in Octane"));
            Assert.That(read.Surface.BaseColor!.Texture!.Transform.RotationDegrees, Is.EqualTo(-30f));
        }

        /// <summary>Every feature the builder writes, for both targets: every pin the reader asks for is in the catalogue, and each feature is read back.</summary>
        [TestCase(OctaneTarget.Universal)]
        [TestCase(OctaneTarget.StandardSurface)]
        public void GivenEveryFeatureTheBuilderWrites_ThenEveryPinReadIsInTheCatalogue_AndEachFeatureIsReadBack(OctaneTarget target)
        {
            TextureReference Map(string file, ColorSpace space, TextureChannel channel = TextureChannel.Default) => new TextureReference("/t/" + file, space, channel);
            var s = new SurfaceDescription("all")
            {
                BaseColor = SurfaceInput.FromTexture(Map("base.png", ColorSpace.Srgb), s_Origin),
                Metalness = SurfaceInput.FromTexture(Map("orm.png", ColorSpace.Linear, TextureChannel.Blue), s_Origin),
                SpecularRoughness = SurfaceInput.FromTexture(Map("orm.png", ColorSpace.Linear, TextureChannel.Green), s_Origin),
                TransmissionWeight = SurfaceInput.Scalar(0.5f, s_Origin),
                CoatWeight = SurfaceInput.Scalar(0.5f, s_Origin),
                CoatRoughness = SurfaceInput.Scalar(0.2f, s_Origin),
                SheenWeight = SurfaceInput.Scalar(0.5f, s_Origin),
                ThinFilmThickness = SurfaceInput.Scalar(400, s_Origin),
                EmissionColor = SurfaceInput.FromTexture(Map("glow.png", ColorSpace.Srgb), s_Origin),
                Opacity = SurfaceInput.FromTexture(Map("cut.png", ColorSpace.Linear, TextureChannel.Alpha), s_Origin),
                OpacityCutoff = 0.5f,
                Normal = new NormalMapInput(Map("n.png", ColorSpace.Linear), 1, NormalConvention.DirectX, s_Origin),
                Bump = new BumpInput(Map("h.png", ColorSpace.Linear), 0.002f, s_Origin),
                Displacement = new DisplacementInput(Map("d.png", ColorSpace.Linear), 0.01f, 0.5f, s_Origin),
            };
            var read = OctaneGraphAppearance.Read(OctaneGraphBuilder.Build(s, target).Graph);
            Assert.That(read.Notes.Where(n => n.Contains("in the node definitions")), Is.Empty);
            var r = read.Surface;
            Assert.That(r.BaseColor!.Texture!.Path, Is.EqualTo("/t/base.png"));
            Assert.That(r.Metalness!.Texture!.Channel, Is.EqualTo(TextureChannel.Blue));
            Assert.That(r.SpecularRoughness!.Texture!.Channel, Is.EqualTo(TextureChannel.Green));
            Assert.That(new object?[] { r.TransmissionWeight, r.CoatWeight, r.SheenColor, r.ThinFilmThickness, r.Normal, r.Bump, r.Displacement }, Has.None.Null);
            Assert.That(r.OpacityCutoff, Is.EqualTo(0.5f));
            Assert.That(r.Normal!.Convention, Is.EqualTo(NormalConvention.DirectX));
            if (target == OctaneTarget.Universal) Assert.That(r.EmissionColor!.Texture!.Path, Is.EqualTo("/t/glow.png"));
        }
    }
}

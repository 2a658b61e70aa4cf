using System.IO;
using System.Linq;
using MaterialConverter.Interpretation.Gltf;
using MaterialConverter.Model.Options;
using MaterialConverter.Octane.Building;
using MaterialConverter.Octane.Catalogue;
using MaterialConverter.Octane.Graph;
using MaterialConverter.Pipeline;
using MaterialConverter.Preview;
using MaterialConverter.Tests.Gltf;
using NUnit.Framework;

namespace MaterialConverter.Tests.Preview
{
    /// <summary>
    /// The preview can see the graph builder: a glTF material drawn by its own BRDF and converted faithfully looks the same on
    /// both sides, and a bug planted in the built graph (a pin the builder might write wrong) moves the converted swatch well
    /// past the review threshold. Before the converted side was read from the graph, each of these differed by 0.
    /// </summary>
    [TestFixture]
    public class PlantedGraphBugTests
    {
        /// <summary>A textured brushed copper: baseColorTexture t0 (a mid sRGB copper), metallic 1, roughness 0.9 (rough enough that a mirror would look nothing like it).</summary>
        private const string k_Material = "{\"pbrMetallicRoughness\":{\"baseColorTexture\":{\"index\":0},\"metallicFactor\":1,\"roughnessFactor\":0.9}}";

        /// <summary>Half as much again as the default review threshold: a planted bug must not come near the line.</summary>
        private static readonly double s_WellAbove = 1.5 * ConversionOptions.DefaultReviewThreshold;

        private static (MaterialResult Result, MemoryTextureSource Textures) Convert()
        {
            var result = MaterialConversion.Convert(GltfTestSupport.Material(k_Material), EffectiveOptions.Defaults, GltfInterpreter.Interpret);
            var textures = new MemoryTextureSource().Add(Path.Combine(GltfTestSupport.ImageFolder, "t0.png"), MemoryTextureSource.Solid(4, 4, 170, 60, 50));
            return (result, textures);
        }

        private static double Difference(MaterialResult result, MemoryTextureSource textures)
            => MaterialPreviewer.Preview(result.Source, result.Build.Graph, textures, new PreviewSettings()).Difference!.Mean;

        [Test]
        public void GivenTheBuiltGraph_ThenTheDifferenceStaysUnderTheThreshold()
        {
            var (result, textures) = Convert();
            Assert.That(result.Build.Material.FindPin("albedo")!.Target!.Type, Is.EqualTo(OctaneNodeTypes.RgbImage), "the map is linked, not left out");
            Assert.That(Difference(result, textures), Is.LessThan(1));
        }

        [Test]
        public void GivenRoughnessPlantedOnTheWrongPin_ThenTheDifferenceRisess_WellAboveTheThreshold()
        {
            var (result, textures) = Convert();
            var material = result.Build.Material;
            var roughness = material.FindPin("roughness")!.Inline!;
            material.Pins.RemoveAll(p => p.Name == "roughness");
            material.SetPin("coatingRoughness", roughness);

            var difference = Difference(result, textures);
            TestContext.WriteLine("roughness on coatingRoughness: mean dE " + difference.ToString("0.00"));
            Assert.That(difference, Is.GreaterThan(s_WellAbove), "roughness falls back to the catalogue's 0.0632: a polished metal mirroring the studio");
        }

        [Test]
        public void GivenAColourMapPlantedAtGammaOne_ThenTheDifferenceRisess_WellAboveTheThreshold()
        {
            var (result, textures) = Convert();
            var image = result.Build.Graph.Nodes.Single(n => n.Type == OctaneNodeTypes.RgbImage);
            Assert.That(image.FindPin("gamma")!.Inline!.Attributes[0].Text, Is.EqualTo("2.2 0 0"));
            image.SetPin("gamma", OctaneValueNodes.Float(1));

            var difference = Difference(result, textures);
            TestContext.WriteLine("albedo map at gamma 1: mean dE " + difference.ToString("0.00"));
            Assert.That(difference, Is.GreaterThan(s_WellAbove), "an sRGB map read as linear is far too light");
        }

        [Test]
        public void GivenTheMaterialOutPlantedOnAnotherMaterial_ThenThePreviewDrawsThatOne()
        {
            var (result, textures) = Convert();
            var stray = result.Build.Graph.Add(new OctaneNode(OctaneNodeTypes.Universal, "stray"));
            stray.SetPin("albedo", OctaneValueNodes.Rgb(0.05f, 0.3f, 0.05f));
            result.Build.Graph.Nodes.Single(n => n.Type == OctaneNodeTypes.MaterialOut).Connect("input", stray);

            Assert.That(Difference(result, textures), Is.GreaterThan(s_WellAbove), "the swatch is the material the graph outputs");
        }
    }
}

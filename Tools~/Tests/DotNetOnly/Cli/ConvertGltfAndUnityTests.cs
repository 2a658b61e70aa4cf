using System.IO;
using System.Linq;
using MaterialConverter.Cli;
using NUnit.Framework;
using Newtonsoft.Json.Linq;

namespace MaterialConverter.Tests.Cli
{
    /// <summary><c>matconv convert</c> on .glb, .gltf and Unity .mat inputs through the real command line.</summary>
    [TestFixture]
    public class ConvertGltfAndUnityTests
    {
        private static int Run(out string output, params string[] args)
        {
            var o = new StringWriter();
            var e = new StringWriter();
            var exit = Program.Run(args, o, e);
            output = o + "\n" + e;
            return exit;
        }

        private static JToken Material(string outDir, string name)
            => JObject.Parse(File.ReadAllText(Path.Combine(outDir, ConvertCommand.ReportFileName)))["files"]!.SelectMany(f => f["materials"]!).First(m => (string?)m["name"] == name);

        [Test]
        public void GivenAGlb_WhenConverted_ThenItsEmbeddedImagesAreExtractedBesideTheGraphs()
        {
            var outDir = Path.Combine(TestPaths.NewTempFolder(), "out");
            var glb = Path.Combine(SharedData.Corpus, "mikedh+trimesh", "models", "AlphaBlendModeTest.glb");

            var exit = Run(out var output, "convert", glb, "--out", outDir);

            Assert.That(exit, Is.EqualTo(ConvertCommand.Converted), output);
            Assert.That(Directory.GetFiles(Path.Combine(outDir, "AlphaBlendModeTest"), "*.ocs"), Has.Length.EqualTo(6));
            Assert.That(Directory.GetFiles(Path.Combine(outDir, "textures", "AlphaBlendModeTest")), Has.Length.EqualTo(9));
            var bed = Material(outDir, "MatBed");
            Assert.That((string?)bed["surface"]!["channels"]!["baseColor"]!["texture"]!["path"], Does.Contain(Path.Combine("textures", "AlphaBlendModeTest")));
            Assert.That(bed["diagnostics"]!.Any(d => (string?)d["code"] == "GLTF101"), Is.True, "the occlusion map is named (Octane computes occlusion)");
        }

        [Test]
        public void GivenAGltfFolder_WhenConverted_ThenEachMaterialIsWrittenAndTheVariantsAreNamed()
        {
            var outDir = Path.Combine(TestPaths.NewTempFolder(), "out");
            var folder = Path.Combine(SharedData.Corpus, "KhronosGroup+glTF-Blender-IO", "tests", "roundtrip", "18_variants");

            var exit = Run(out var output, "convert", folder, "--out", outDir);

            Assert.That(exit, Is.EqualTo(ConvertCommand.Converted), output);
            Assert.That(Directory.GetFiles(Path.Combine(outDir, "18_variants"), "*.ocs"), Has.Length.EqualTo(5));
            Assert.That(Material(outDir, "Red")["diagnostics"]!.Any(d => (string?)d["code"] == "GLTF115"), Is.True);
        }

        [Test]
        public void GivenAMatWithItsProject_WhenConverted_ThenTheTextureGuidsResolveThroughTheMetaFiles()
        {
            var outDir = Path.Combine(TestPaths.NewTempFolder(), "out");
            var project = Path.Combine(SharedData.Corpus, "Unity-Technologies+usd-unity-sdk");
            var mat = Path.Combine(project, "package", "com.unity.formats.usd", "Tests", "Editor", "Data", "002-TextureValueScale", "ColorScaleColored.mat");

            var exit = Run(out var output, "convert", mat, "--project", project, "--out", outDir);

            Assert.That(exit, Is.EqualTo(ConvertCommand.Converted), output);
            var material = Material(outDir, "ColorScaleColored");
            Assert.That((string?)material["source"]!["flavour"], Is.EqualTo("Standard"));
            Assert.That((string?)material["surface"]!["channels"]!["baseColor"]!["texture"]!["path"], Does.EndWith("002-cat.jpg"));
            Assert.That((string?)material["output"], Is.EqualTo("ColorScaleColored/ColorScaleColored.ocs"));
        }

        [Test]
        public void GivenAMatInAnAssetsFolder_WhenConvertedWithoutProject_ThenTheProjectIsInferred()
        {
            var outDir = Path.Combine(TestPaths.NewTempFolder(), "out");
            var mat = Path.Combine(SharedData.Corpus, "Unity-Technologies+com.unity.perception", "PerceptionHDRP", "Assets", "DefaultAssets", "Materials", "DryWall_Mat.mat");

            Assert.That(Run(out var output, "convert", mat, "--out", outDir), Is.EqualTo(ConvertCommand.Converted), output);
            var file = JObject.Parse(File.ReadAllText(Path.Combine(outDir, ConvertCommand.ReportFileName)))["files"]![0]!;
            Assert.That(file["diagnostics"]!.Any(d => (string?)d["code"] == "UMAT006" && ((string?)d["message"])!.Contains("Assets folder")), Is.True);
            Assert.That((string?)Material(outDir, "DryWall_Mat")["source"]!["flavour"], Is.EqualTo("HDRP/Lit"));
        }
    }
}

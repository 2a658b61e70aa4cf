using System.IO;
using System.Linq;
using MaterialConverter.Cli;
using MaterialConverter.Octane.Io;
using MaterialConverter.Octane.Validation;
using MaterialConverter.Model.Options;
using MaterialConverter.Pipeline;
using NUnit.Framework;
using Newtonsoft.Json.Linq;

namespace MaterialConverter.Tests.Cli
{
    /// <summary><c>matconv convert</c> run in-process through the real command line: outputs, report, exit codes and output safety.</summary>
    [TestFixture]
    public class ConvertCommandTests
    {
        private string m_Folder = "";

        [SetUp]
        public void SetUp() => m_Folder = TestPaths.NewTempFolder();

        private static int Run(out string output, out string error, params string[] args)
        {
            var o = new StringWriter();
            var e = new StringWriter();
            var exit = Program.Run(args, o, e);
            output = o.ToString();
            error = e.ToString();
            return exit;
        }

        private string Samples => Path.Combine(TestPaths.PackageRoot, "Samples~");

        [Test]
        public void GivenTheShippedSamples_WhenConverted_ThenEveryMaterialIsWrittenValidAndReported()
        {
            var outDir = Path.Combine(m_Folder, "out");
            var exit = Run(out var output, out var error, "convert", Samples, "--out", outDir);

            Assert.That(exit, Is.EqualTo(ConvertCommand.Converted), output + error);
            var graphs = Directory.GetFiles(outDir, "*.ocs", SearchOption.AllDirectories);
            Assert.That(graphs.Length, Is.EqualTo(13), "5 spider materials, 1 + 3 + 1 box materials, 2 FBX materials, 1 glTF material");
            foreach (var graph in graphs)
            {
                var read = OcsReader.ReadFile(graph);
                Assert.That(read.Diagnostics.HasErrors || OctaneGraphValidator.Validate(read.Document).HasErrors, Is.False, graph);
            }
            var report = JObject.Parse(File.ReadAllText(Path.Combine(outDir, ConvertCommand.ReportFileName)));
            Assert.That((int)report["summary"]!["materials"]!, Is.EqualTo(13));
            var skin = report["files"]!.SelectMany(f => f["materials"]!).First(m => (string?)m["name"] == "Skin");
            Assert.That((string?)skin["output"], Is.EqualTo("spider/Skin.ocs"));
            Assert.That((string?)skin["surface"]!["channels"]!["baseColor"]!["origin"], Does.StartWith("Kd x map_Kd @ "));
            Assert.That(skin["diagnostics"]!.Any(d => (string?)d["code"] == "MTL134" && (string?)d["severity"] == "info"), Is.True, "the unused Ka 0.2, the format's default, is named as information");
            Assert.That(output, Does.Contain("13 material(s) from 7 file(s): 13 written"));
            var formats = report["files"]!.Select(f => (string?)f["format"]).Distinct().OrderBy(f => f).ToArray();
            Assert.That(formats, Is.EqualTo(new[] { "fbx", "gltf", "obj" }), "the samples cover FBX and glTF as well as OBJ/MTL");
        }

        [Test]
        public void GivenConvertHelp_WhenPrinted_ThenItNamesEveryFormatTheRunnerReads()
        {
            Assert.That(Run(out var output, out var error, "convert", "--help"), Is.EqualTo(0), error);
            foreach (var extension in new ConversionRunner(new ConversionOptions()).SupportedExtensions) Assert.That(output, Does.Contain(extension), "convert --help");
            foreach (var format in new[] { "OBJ", "MTL", "FBX", "glTF", "Unity" }) Assert.That(output, Does.Contain(format));
        }

        [Test]
        public void GivenRootHelp_WhenPrinted_ThenItNamesEveryInputFormat()
        {
            Assert.That(Run(out var output, out var error, "--help"), Is.EqualTo(0), error);
            foreach (var format in new[] { "OBJ", "MTL", "FBX", "glTF", "GLB", ".mat" }) Assert.That(output, Does.Contain(format));
        }

        [Test]
        public void GivenItsOwnEarlierOutput_WhenRunAgain_ThenFilesAreReplacedWithoutForce()
        {
            var outDir = Path.Combine(m_Folder, "out");
            Assert.That(Run(out _, out _, "convert", Samples, "--out", outDir), Is.EqualTo(ConvertCommand.Converted));
            var first = File.ReadAllBytes(Path.Combine(outDir, "spider", "Skin.ocs"));
            Assert.That(Run(out var output, out var error, "convert", Samples, "--out", outDir), Is.EqualTo(ConvertCommand.Converted), output + error);
            Assert.That(File.ReadAllBytes(Path.Combine(outDir, "spider", "Skin.ocs")), Is.EqualTo(first), "deterministic output");
        }

        [Test]
        public void GivenAConversion_WhenItsManifestIsRead_ThenItIsTheEditorsManifestFormatWithEveryFileMatconvWrote()
        {
            var outDir = Path.Combine(m_Folder, "out");
            Assert.That(Run(out _, out _, "convert", Samples, "--out", outDir), Is.EqualTo(ConvertCommand.Converted));

            var manifest = ConversionManifest.FromJson(File.ReadAllText(Path.Combine(outDir, OutputManifest.FileName)));

            Assert.That(manifest.ReadProblem, Is.Null);
            var skin = manifest.Find("spider/Skin.ocs")!;
            Assert.That(skin.Kind, Is.EqualTo(OutputKind.Ocs));
            Assert.That(skin.Material, Is.EqualTo("Skin"));
            Assert.That(skin.Hash, Is.EqualTo(ContentHash.Of(File.ReadAllBytes(Path.Combine(outDir, "spider", "Skin.ocs")))));
            Assert.That(manifest.Find(ConvertCommand.ReportFileName)!.Kind, Is.EqualTo(OutputKind.Report));
            Assert.That(manifest.Find("SPIDER/skin.ocs"), Is.SameAs(skin), "one case rule for both hosts: paths compare without case");
        }

        [Test]
        public void GivenAManifestInMatconvsEarlierFormat_WhenRunAgain_ThenItsFilesAreStillMatconvsToReplace()
        {
            var outDir = Path.Combine(m_Folder, "out");
            Assert.That(Run(out _, out _, "convert", Samples, "--out", outDir), Is.EqualTo(ConvertCommand.Converted));
            var skin = Path.Combine(outDir, "spider", "Skin.ocs");
            File.WriteAllText(skin, "stale graph");
            var legacy = new JObject();
            foreach (var entry in ConversionManifest.FromJson(File.ReadAllText(Path.Combine(outDir, OutputManifest.FileName))).Entries)
                legacy[entry.Path] = entry.Path == "spider/Skin.ocs" ? ContentHash.Of(File.ReadAllBytes(skin)) : entry.Hash;
            File.WriteAllText(Path.Combine(outDir, OutputManifest.FileName), legacy.ToString());

            Assert.That(Run(out var output, out var error, "convert", Samples, "--out", outDir), Is.EqualTo(ConvertCommand.Converted), output + error);
            Assert.That(File.ReadAllText(skin), Does.StartWith("<?xml"), "recorded by the old manifest, unchanged since: replaced");
        }

        [Test]
        public void GivenAFileMatconvDidNotWrite_WhenConverting_ThenItIsLeftAloneUnlessForced()
        {
            var outDir = Path.Combine(m_Folder, "out");
            Directory.CreateDirectory(Path.Combine(outDir, "spider"));
            var mine = Path.Combine(outDir, "spider", "Skin.ocs");
            File.WriteAllText(mine, "my own work");

            var exit = Run(out var output, out _, "convert", Samples, "--out", outDir);
            Assert.That(exit, Is.EqualTo(ConvertCommand.HasErrors));
            Assert.That(File.ReadAllText(mine), Is.EqualTo("my own work"));
            Assert.That(output, Does.Contain("RUN003"));

            Assert.That(Run(out _, out _, "convert", Samples, "--out", outDir, "--force"), Is.EqualTo(ConvertCommand.Converted));
            Assert.That(File.ReadAllText(mine), Does.StartWith("<?xml"));
        }

        [Test]
        public void GivenAnOutputEditedSinceMatconvWroteIt_WhenConverting_ThenTheEditIsKept()
        {
            var outDir = Path.Combine(m_Folder, "out");
            Assert.That(Run(out _, out _, "convert", Samples, "--out", outDir), Is.EqualTo(ConvertCommand.Converted));
            var edited = Path.Combine(outDir, "spider", "Skin.ocs");
            File.AppendAllText(edited, "<!-- tuned by hand -->");

            Assert.That(Run(out var output, out _, "convert", Samples, "--out", outDir), Is.EqualTo(ConvertCommand.HasErrors));
            Assert.That(File.ReadAllText(edited), Does.EndWith("<!-- tuned by hand -->"));
            Assert.That(output, Does.Contain("edited since matconv wrote it"));
        }

        [Test]
        public void GivenHostileMaterialNames_WhenConverted_ThenOutputsStayInsideTheOutputFolder()
        {
            var mtl = Path.Combine(m_Folder, "evil.mtl");
            File.WriteAllText(mtl, "newmtl ../../escape\nKd 1 0 0\nnewmtl C:\\Windows\\win\nKd 0 1 0\nnewmtl CON\nKd 0 0 1\nnewmtl a/b\\c:d*e?\nKd 1 1 1\n");
            var outDir = Path.Combine(m_Folder, "out");

            var exit = Run(out var output, out var error, "convert", mtl, "--out", outDir);

            Assert.That(exit, Is.EqualTo(ConvertCommand.Converted), output + error);
            var written = Directory.GetFiles(outDir, "*.ocs", SearchOption.AllDirectories).Select(p => Path.GetRelativePath(outDir, p).Replace('\\', '/')).OrderBy(p => p, System.StringComparer.Ordinal).ToList();
            Assert.That(written, Is.EqualTo(new[] { "evil/.._.._escape.ocs", "evil/C__Windows_win.ocs", "evil/_CON.ocs", "evil/a_b_c_d_e_.ocs" }));
            Assert.That(Directory.GetFiles(m_Folder, "*.ocs", SearchOption.TopDirectoryOnly), Is.Empty);
        }

        [Test]
        public void GivenMissingInputOrBadOptions_WhenConverting_ThenExitCodeIsTwo()
        {
            var outDir = Path.Combine(m_Folder, "out");
            Assert.That(Run(out _, out var error, "convert", Path.Combine(m_Folder, "nope.mtl"), "--out", outDir), Is.EqualTo(ConvertCommand.UsageOrIoError));
            Assert.That(error, Does.Contain("RUN001"));

            var options = Path.Combine(m_Folder, "options.json");
            File.WriteAllText(options, "{ \"RoughnessCurve\": \"Wobbly\" }");
            Assert.That(Run(out _, out error, "convert", Samples, "--out", outDir, "--options", options), Is.EqualTo(ConvertCommand.UsageOrIoError));
            Assert.That(error, Does.Contain("options file"));

            Assert.That(Run(out _, out _, "convert", Samples), Is.EqualTo(ConvertCommand.UsageOrIoError), "--out is required");
        }

        [Test]
        public void GivenAnOptionsFile_WhenConverting_ThenGlobalAndPerMaterialChoicesApply()
        {
            var options = Path.Combine(m_Folder, "options.json");
            File.WriteAllText(options, "{ \"Target\": \"StandardSurface\", \"Materials\": { \"spider.mtl#Skin\": { \"Target\": \"Universal\", \"RoughnessCurve\": \"Legacy\" } } }");
            var outDir = Path.Combine(m_Folder, "out");

            Assert.That(Run(out var output, out var error, "convert", Path.Combine(Samples, "Spider"), "--out", outDir, "--options", options), Is.EqualTo(ConvertCommand.Converted), output + error);

            Assert.That(File.ReadAllText(Path.Combine(outDir, "spider", "Skin.ocs")), Does.Contain("type='130'"));
            Assert.That(File.ReadAllText(Path.Combine(outDir, "spider", "BeinTex.ocs")), Does.Contain("type='277'"));
            Assert.That(output, Does.Contain("Skin [MTL classic, Empirical, Legacy"));
        }
    }
}

using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Linq;
using System.Text;
using AngleSharp.Html.Parser;
using MaterialConverter.Cli;
using MaterialConverter.Report;
using NUnit.Framework;
using Newtonsoft.Json.Linq;

namespace MaterialConverter.Tests.Cli
{
    /// <summary>
    /// <c>matconv convert</c> over a small asset library of several OBJ/MTL files with shared, missing and undecodable
    /// textures: the same output on one thread and on many, the preview cache's hits and misses, and the report's swatch
    /// files, section pages and relative paths.
    /// </summary>
    [TestFixture]
    public class ScaleTests
    {
        private const int Files = 3;
        private const int MaterialsPerFile = 7;
        private string m_Folder = "";
        private string m_Library = "";

        [SetUp]
        public void SetUp()
        {
            m_Folder = TestPaths.NewTempFolder();
            m_Library = Path.Combine(m_Folder, "library");
            var textures = Path.Combine(m_Library, "textures");
            Directory.CreateDirectory(textures);
            for (var t = 0; t < 6; t++) File.WriteAllBytes(Path.Combine(textures, "t" + t + ".png"), TestPng.Noise(64, 64, t));
            File.WriteAllText(Path.Combine(textures, "broken.png"), "not a PNG at all");
            for (var f = 0; f < Files; f++) WriteModel("lib_" + f, f, MaterialsPerFile);
        }

        /// <summary>A folder with model.obj and model.mtl: materials mixing shared maps, a missing one and an undecodable one.</summary>
        private void WriteModel(string folderName, int seed, int materials)
        {
            var folder = Path.Combine(m_Library, folderName);
            Directory.CreateDirectory(folder);
            var mtl = new StringBuilder();
            var obj = new StringBuilder("mtllib model.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\n");
            for (var m = 0; m < materials; m++)
            {
                var i = seed * materials + m;
                mtl.Append("newmtl mat_").Append(i).Append("\nKd 0.").Append(i % 9 + 1).Append(" 0.5 0.3\nKs 0.4 0.4 0.4\nNs ").Append(20 + i * 7).Append('\n');
                mtl.Append("map_Kd ../textures/t").Append(i % 6).Append(".png\n");
                mtl.Append("map_Ks ../textures/t").Append((i + 1) % 6).Append(".png\n");
                if (i % 3 == 0) mtl.Append("bump -bm 0.4 ../textures/t").Append((i + 2) % 6).Append(".png\n");
                if (i % 4 == 1) mtl.Append("map_d ../textures/missing_").Append(i).Append(".png\n");
                if (i % 5 == 2) mtl.Append("map_Ns ../textures/broken.png\n");
                mtl.Append('\n');
                obj.Append("usemtl mat_").Append(i).Append("\nf 1 2 3\n");
            }
            File.WriteAllText(Path.Combine(folder, "model.mtl"), mtl.ToString());
            File.WriteAllText(Path.Combine(folder, "model.obj"), obj.ToString());
        }

        private static string Run(int expectedExit, params string[] args)
        {
            var o = new StringWriter();
            var e = new StringWriter();
            var exit = Program.Run(args, o, e);
            Assert.That(exit, Is.EqualTo(expectedExit), o + "\n" + e);
            return o.ToString();
        }

        private string Convert(string outName, params string[] extra)
            => Run(ConvertCommand.Converted, new[] { "convert", m_Library, "--out", Path.Combine(m_Folder, outName), "--report", "report.html" }.Concat(extra).ToArray());

        /// <summary>Every file of an output folder but the cache, by relative path; report.json and the manifest without timings.</summary>
        private Dictionary<string, byte[]> Tree(string outName)
        {
            var root = Path.Combine(m_Folder, outName);
            var files = new Dictionary<string, byte[]>(StringComparer.Ordinal);
            foreach (var path in Directory.GetFiles(root, "*", SearchOption.AllDirectories))
            {
                var relative = Path.GetRelativePath(root, path).Replace('\\', '/');
                if (relative.StartsWith(".matconv-cache/", StringComparison.Ordinal) || relative == OutputManifest.FileName) continue;
                var bytes = File.ReadAllBytes(path);
                if (relative == ConvertCommand.ReportFileName) bytes = Encoding.UTF8.GetBytes(WithoutTimings(JObject.Parse(Encoding.UTF8.GetString(bytes))).ToString());
                files[relative] = bytes;
            }
            return files;
        }

        private static JToken WithoutTimings(JToken token)
        {
            foreach (var property in token.SelectTokens("$..*").OfType<JValue>().Select(v => v.Parent).OfType<JProperty>().ToList())
                if (property.Name.EndsWith("Ms", StringComparison.Ordinal) || property.Name == "ms") property.Value = 0;
            return token;
        }

        private static void AssertSame(Dictionary<string, byte[]> expected, Dictionary<string, byte[]> actual)
        {
            Assert.That(actual.Keys.OrderBy(k => k, StringComparer.Ordinal), Is.EqualTo(expected.Keys.OrderBy(k => k, StringComparer.Ordinal)));
            foreach (var pair in expected) Assert.That(actual[pair.Key], Is.EqualTo(pair.Value), pair.Key + " differs");
        }

        [Test]
        public void GivenAMultiFileLibrary_WhenConvertedOnOneThreadAndOnMany_ThenEveryOutputIsByteIdentical()
        {
            Convert("one", "--jobs", "1", "--no-cache");
            Convert("many", "--jobs", "4", "--no-cache");
            var one = Tree("one");
            Assert.That(one.Keys.Count(k => k.EndsWith(".ocs", StringComparison.Ordinal)), Is.EqualTo(Files * MaterialsPerFile));
            var json = Encoding.UTF8.GetString(one[ConvertCommand.ReportFileName]);
            Assert.That(json, Does.Contain("PRV001"), "the undecodable texture is reported");
            Assert.That(json, Does.Contain("missing_1.png"), "so is the missing one");
            AssertSame(one, Tree("many"));
        }

        [Test]
        public void GivenAnUnchangedLibrary_WhenConvertedAgain_ThenEveryPreviewComesFromTheCacheWithTheSameOutput()
        {
            var first = Convert("out");
            Assert.That(first, Does.Contain("Previews: " + Files * MaterialsPerFile + " drawn, 0 from the cache"));
            var before = Tree("out");
            var second = Convert("out");
            Assert.That(second, Does.Contain("Previews: 0 drawn, " + Files * MaterialsPerFile + " from the cache"));
            AssertSame(before, Tree("out"));
        }

        [Test]
        public void GivenACachedRun_WhenOneTextureChanges_ThenOnlyTheMaterialsThatLoadItAreDrawnAgain()
        {
            Convert("out");
            var before = Tree("out");
            // t3 is map_Kd of materials 3, 9, 15 and map_Ks of 2, 8, 14, 20.
            File.WriteAllBytes(Path.Combine(m_Library, "textures", "t3.png"), TestPng.Noise(64, 64, 99));
            var output = Convert("out");
            Assert.That(output, Does.Contain("Previews: 7 drawn, " + (Files * MaterialsPerFile - 7) + " from the cache"));
            var after = Tree("out");
            Convert("fresh", "--no-cache");
            AssertSame(Tree("fresh"), after);
            Assert.That(after[ConvertCommand.ReportFileName], Is.Not.EqualTo(before[ConvertCommand.ReportFileName]), "the new texture shows in the differences");
        }

        [Test]
        public void GivenACachedRun_WhenAMissingTextureAppears_ThenItsMaterialIsDrawnAgain()
        {
            Convert("out");
            File.WriteAllBytes(Path.Combine(m_Library, "textures", "missing_1.png"), TestPng.Noise(64, 64, 5));
            var output = Convert("out");
            Assert.That(output, Does.Contain("Previews: 1 drawn, " + (Files * MaterialsPerFile - 1) + " from the cache"));
        }

        [Test]
        public void GivenACachedRun_WhenAnOptionChanges_ThenNothingComesFromTheCache()
        {
            Convert("out");
            var options = Path.Combine(m_Folder, "options.json");
            File.WriteAllText(options, "{ \"ReviewThreshold\": 2.5 }");
            var output = Convert("out", "--options", options);
            Assert.That(output, Does.Contain("Previews: " + Files * MaterialsPerFile + " drawn, 0 from the cache"));
            output = Convert("out", "--options", options, "--octane-version", "2021.1");
            Assert.That(output, Does.Contain("Previews: " + Files * MaterialsPerFile + " drawn, 0 from the cache"));
        }

        [Test]
        public void GivenTheCacheMovedOrOff_ThenItIsKeptThereOrNowhere()
        {
            var elsewhere = Path.Combine(m_Folder, "elsewhere");
            Convert("out", "--cache", elsewhere);
            Assert.That(Directory.Exists(Path.Combine(elsewhere, "previews")), Is.True);
            Assert.That(Directory.Exists(Path.Combine(m_Folder, "out", PreviewCache.DefaultFolder)), Is.False);
            Assert.That(Convert("out", "--cache", elsewhere), Does.Contain("0 drawn"));
            var output = Convert("off", "--no-cache");
            Assert.That(output, Does.Not.Contain("Previews:"));
            Assert.That(Directory.Exists(Path.Combine(m_Folder, "off", PreviewCache.DefaultFolder)), Is.False);
        }

        [Test]
        public void GivenAReport_ThenItsRowsNameTheFileBelowTheInputAndItsSwatchesAreFilesBesideIt()
        {
            Convert("out");
            var root = Path.Combine(m_Folder, "out");
            var doc = new HtmlParser().ParseDocument(File.ReadAllText(Path.Combine(root, "report.html")));
            var rows = doc.QuerySelectorAll("table.summary tbody tr");
            Assert.That(rows.Length, Is.EqualTo(Files * MaterialsPerFile));
            Assert.That(rows.Select(r => r.QuerySelectorAll("td")[1].TextContent).Distinct(), Is.EqualTo(new[] { "lib_0/model.obj", "lib_1/model.obj", "lib_2/model.obj" }));
            var images = doc.QuerySelectorAll("figure.swatch img");
            Assert.That(images.Length, Is.EqualTo(2 * Files * MaterialsPerFile));
            foreach (var img in images)
            {
                var src = img.GetAttribute("src")!;
                Assert.That(src, Does.StartWith("report_files/swatches/"));
                Assert.That(img.GetAttribute("loading"), Is.EqualTo("lazy"));
                var png = File.ReadAllBytes(Path.Combine(root, src));
                Assert.That(SwatchFiles.NameOf(png), Is.EqualTo(src.Substring("report_files/".Length)), "named by content");
            }
            Assert.That(File.ReadAllText(Path.Combine(root, "report.html")), Does.Not.Contain("data:image/png"));
        }

        [Test]
        public void GivenMoreMaterialsThanAPageHolds_ThenTheSectionsArePagesBesideTheSummaryAndEveryLinkResolves()
        {
            var count = HtmlReport.MaterialsPerPage + 20;
            WriteModel("big", 10, count - Files * MaterialsPerFile);
            Convert("out", "--jobs", "2");
            var root = Path.Combine(m_Folder, "out");
            var summary = new HtmlParser().ParseDocument(File.ReadAllText(Path.Combine(root, "report.html")));
            Assert.That(summary.QuerySelectorAll("section.material[data-material]"), Is.Empty, "the summary page holds no sections");
            var links = summary.QuerySelectorAll("table.summary tbody tr a").Select(a => a.GetAttribute("href")!).ToList();
            Assert.That(links, Has.Count.EqualTo(count));
            var pages = new Dictionary<string, AngleSharp.Html.Dom.IHtmlDocument>();
            foreach (var link in links)
            {
                var page = link.Substring(0, link.IndexOf('#'));
                if (!pages.TryGetValue(page, out var doc))
                    pages[page] = doc = new HtmlParser().ParseDocument(File.ReadAllText(Path.Combine(root, page)));
                Assert.That(doc.QuerySelector(link.Substring(link.IndexOf('#'))), Is.Not.Null, link);
                foreach (var img in doc.QuerySelectorAll("figure.swatch img"))
                    Assert.That(File.Exists(Path.Combine(root, "report_files", img.GetAttribute("src")!)), Is.True, page + ": " + img.GetAttribute("src"));
            }
            Assert.That(pages.Keys, Is.EqualTo(new[] { "report_files/part-0001.html", "report_files/part-0002.html" }));
            // Fewer materials next time: the second page, no longer written, is removed with the run's other stale files.
            Directory.Delete(Path.Combine(m_Library, "big"), true);
            Convert("out");
            Assert.That(File.Exists(Path.Combine(root, "report_files", "part-0002.html")), Is.False);
            Assert.That(File.Exists(Path.Combine(root, "report_files", "part-0001.html")), Is.False, "the sections are back on the one page");
        }
    }
}

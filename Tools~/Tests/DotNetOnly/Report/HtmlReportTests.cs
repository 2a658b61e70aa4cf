using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using AngleSharp.Dom;
using AngleSharp.Html.Parser;
using MaterialConverter.Cli;
using MaterialConverter.Interpretation.Mtl;
using MaterialConverter.Model.Options;
using MaterialConverter.Pipeline;
using MaterialConverter.Preview;
using MaterialConverter.Readers.Mtl;
using MaterialConverter.Report;
using NUnit.Framework;
using Newtonsoft.Json.Linq;

namespace MaterialConverter.Tests.Report
{
    /// <summary>report.html checked as a document (AngleSharp): nothing fetched but its own swatch files, every material with both swatches, graph and diagnostics.</summary>
    [TestFixture]
    public class HtmlReportTests
    {
        private static IDocument? s_Samples;
        private static string? s_OutDir;
        private static JObject? s_Json;

        private static string Samples => Path.Combine(TestPaths.PackageRoot, "Samples~");

        /// <summary>The shipped samples converted once through the real command line, with --report.</summary>
        private static IDocument SamplesReport(out JObject json)
        {
            if (s_Samples == null || s_Json == null)
            {
                var outDir = s_OutDir = Path.Combine(TestPaths.NewTempFolder(), "out");
                var o = new StringWriter();
                var e = new StringWriter();
                var exit = Program.Run(new[] { "convert", Samples, "--out", outDir, "--report", "report.html", "--quiet" }, o, e);
                Assert.That(exit, Is.EqualTo(ConvertCommand.Converted), o + "\n" + e);
                s_Samples = new HtmlParser().ParseDocument(File.ReadAllText(Path.Combine(outDir, "report.html")));
                s_Json = JObject.Parse(File.ReadAllText(Path.Combine(outDir, ConvertCommand.ReportFileName)));
            }
            json = s_Json;
            return s_Samples;
        }

        [Test]
        public void GivenTheSamples_ThenTheSummaryHasOneLinkedRowPerMaterial()
        {
            var doc = SamplesReport(out var json);
            var rows = doc.QuerySelectorAll("table.summary tbody tr");
            Assert.That(rows.Length, Is.EqualTo((int)json["summary"]!["materials"]!));
            Assert.That(rows.Length, Is.EqualTo(13));
            foreach (var row in rows)
            {
                var link = row.QuerySelector("a")!.GetAttribute("href")!;
                Assert.That(doc.QuerySelector(link), Is.Not.Null, "the summary links to " + link);
                Assert.That(row.QuerySelector(".status"), Is.Not.Null);
                Assert.That(row.QuerySelectorAll("td.num").Length, Is.EqualTo(4), "mean, p95, approximated, lost");
            }
        }

        [Test]
        public void GivenTheSamples_ThenEveryMaterialSectionHasBothSwatchesAsPngFilesBesideThePage()
        {
            var doc = SamplesReport(out _);
            var sections = doc.QuerySelectorAll("section.material[data-material]");
            Assert.That(sections.Length, Is.EqualTo(13));
            foreach (var section in sections)
            {
                var images = section.QuerySelectorAll("figure.swatch img");
                Assert.That(images.Select(i => i.ParentElement!.ClassList.Contains("source") ? "source" : "converted"), Is.EquivalentTo(new[] { "source", "converted" }));
                foreach (var img in images)
                {
                    var src = img.GetAttribute("src")!;
                    Assert.That(src, Does.StartWith("report_files/swatches/"));
                    var png = File.ReadAllBytes(Path.Combine(s_OutDir!, src));
                    Assert.That(png.Take(4), Is.EqualTo(new byte[] { 137, 80, 78, 71 }));
                    Assert.That(img.GetAttribute("alt"), Does.Contain("approximate"));
                }
                Assert.That(section.QuerySelector(".approx")!.TextContent, Does.Contain("Approximate preview"));
                Assert.That(section.QuerySelector(".difference")!.TextContent, Does.Contain("\u0394E00 mean"));
            }
        }

        [Test]
        public void GivenTheSamples_ThenEveryGraphIsAnSvgWithANodePerTopLevelNodePinLabelsAndLinks()
        {
            var doc = SamplesReport(out _);
            foreach (var section in doc.QuerySelectorAll("section.material[data-material]"))
            {
                var svg = section.QuerySelector("svg.graph");
                Assert.That(svg, Is.Not.Null);
                var nodes = svg!.QuerySelectorAll("g.node");
                Assert.That(nodes.Length, Is.GreaterThanOrEqualTo(2), "material and output at least");
                Assert.That(svg.QuerySelectorAll("g.node.material").Length, Is.EqualTo(1));
                Assert.That(svg.QuerySelectorAll("g.node.output").Length, Is.EqualTo(1));
                var links = svg.QuerySelectorAll("path.link");
                var sockets = svg.QuerySelectorAll("circle.socket.in");
                Assert.That(links.Length, Is.EqualTo(sockets.Length), "one link per connected pin");
                Assert.That(links.Length, Is.GreaterThanOrEqualTo(nodes.Length - 1), "every node feeds something");
                var labels = svg.QuerySelectorAll("text.pin-label").Select(t => t.TextContent).ToList();
                Assert.That(labels, Does.Contain("albedo").And.Contain("brdf").And.Contain("input"));
            }
        }

        [Test]
        public void GivenTheSamples_ThenSourcePropertiesSurfaceAndDiagnosticsAreListed()
        {
            var doc = SamplesReport(out _);
            var skin = doc.QuerySelectorAll("section.material").First(s => s.GetAttribute("data-material") == "Skin");
            var properties = skin.QuerySelectorAll("table.source-properties tbody tr").Select(r => r.Children[0].TextContent).ToList();
            Assert.That(properties, Does.Contain("Kd").And.Contain("map_Kd"));
            var channels = skin.QuerySelectorAll("table.surface tbody tr").Select(r => r.Children[0].TextContent).ToList();
            Assert.That(channels, Does.Contain("base colour").And.Contain("specular roughness"));
            var codes = skin.QuerySelectorAll("table.diagnostics tbody tr").Select(r => r.Children[1].TextContent).ToList();
            Assert.That(codes, Does.Contain("MTL134"), "the spider's Ka 0.2 0.2 0.2, the format's default ambient, is named");
        }

        [Test]
        public void GivenTheSamples_ThenEachMapStatementIsListedOnceAndLocationsAreRelativeToTheMaterialFolder()
        {
            var doc = SamplesReport(out _);
            var skin = doc.QuerySelectorAll("section.material").First(s => s.GetAttribute("data-material") == "Skin");
            var rows = skin.QuerySelectorAll("table.source-properties tbody tr").ToList();
            Assert.That(rows.Count(r => r.Children[0].TextContent == "map_Kd"), Is.EqualTo(1));
            foreach (var row in rows)
            {
                var where = row.Children[2];
                Assert.That(where.TextContent, Does.Not.Contain("/"), "shown relative to the material's folder");
                Assert.That(where.GetAttribute("title"), Does.EndWith(where.TextContent), "the full path stays in the tooltip");
            }
        }

        [Test]
        public void GivenTheSamples_ThenThePageFetchesNothingButItsOwnSwatchFiles()
        {
            var doc = SamplesReport(out _);
            Assert.That(doc.QuerySelectorAll("script, link, iframe, object, embed"), Is.Empty);
            foreach (var element in doc.QuerySelectorAll("[src], [href]"))
            {
                var reference = element.GetAttribute("src") ?? element.GetAttribute("href")!;
                if (reference.StartsWith("#", StringComparison.Ordinal)) continue;
                Assert.That(reference, Does.StartWith("report_files/swatches/"));
                Assert.That(File.Exists(Path.Combine(s_OutDir!, reference)), Is.True, reference);
            }
            Assert.That(doc.QuerySelectorAll("style").Length, Is.EqualTo(1));
            Assert.That(doc.QuerySelector("style")!.TextContent, Does.Not.Contain("url("));
        }

        [Test]
        public void GivenTheSamples_ThenReportJsonCarriesTheSameDifferenceAsThePage()
        {
            var doc = SamplesReport(out var json);
            var materials = json["files"]!.SelectMany(f => f["materials"]!).ToList();
            var rows = doc.QuerySelectorAll("table.summary tbody tr").ToList();
            for (var i = 0; i < rows.Count; i++)
            {
                var preview = materials[i]["preview"]!;
                Assert.That((string?)preview["approximation"], Is.EqualTo(Swatch.Caption));
                Assert.That(rows[i].QuerySelectorAll("td.num")[0].TextContent, Is.EqualTo(((double)preview["meanDeltaE"]!).ToString("0.0", System.Globalization.CultureInfo.InvariantCulture)));
                var flagged = rows[i].QuerySelector(".flag.review") != null;
                Assert.That(flagged, Is.EqualTo((bool)materials[i]["reviewSuggested"]!));
                Assert.That(flagged, Is.EqualTo(((JArray)materials[i]["reviewReasons"]!).Count > 0));
                if ((bool)preview["reviewSuggested"]!) Assert.That(flagged, Is.True, "a difference above the threshold asks for review");
            }
            Assert.That((int)json["summary"]!["reviewSuggested"]!, Is.EqualTo(rows.Count(r => r.QuerySelector(".flag.review") != null)));
        }

        [Test]
        public void GivenAHostileMaterialName_ThenItIsEscapedAndAddsNoMarkup()
        {
            var library = MtlReader.Read("newmtl <script>alert(1)</script>&\"x'\nKd 0.5 0.5 0.5\n", "evil.mtl");
            var file = new FileResult("evil.mtl", "mtl");
            foreach (var m in library.Materials)
            {
                var result = MaterialConversion.Convert(m, EffectiveOptions.Defaults, MtlInterpreter.Interpret);
                result.AddPreview(new StbTextureSource(), new PreviewSettings());
                file.Materials.Add(result);
            }
            var doc = new HtmlParser().ParseDocument(HtmlReport.Write(new[] { file }, new Dictionary<MaterialResult, string>()));
            Assert.That(doc.QuerySelectorAll("script"), Is.Empty);
            Assert.That(doc.QuerySelector("section.material h2")!.TextContent, Does.StartWith("<script>alert(1)</script>&\"x'"));
            Assert.That(doc.QuerySelector("table.summary .flag")!.TextContent, Is.EqualTo("not written"));
        }

        [Test]
        public void GivenAReportPathOutsideTheOutputFolder_ThenItIsRefusedWithExitCodeOne()
        {
            var outDir = Path.Combine(TestPaths.NewTempFolder(), "out");
            var o = new StringWriter();
            var e = new StringWriter();
            var exit = Program.Run(new[] { "convert", Samples, "--out", outDir, "--report", "../elsewhere.html", "--quiet" }, o, e);
            Assert.That(exit, Is.EqualTo(ConvertCommand.HasErrors));
            Assert.That(e.ToString(), Does.Contain("inside the output folder"));
            Assert.That(File.Exists(Path.Combine(outDir, "..", "elsewhere.html")), Is.False);
        }

        [Test]
        public void GivenAUserFileWhereTheReportGoes_ThenItIsNotOverwritten()
        {
            var outDir = Path.Combine(TestPaths.NewTempFolder(), "out");
            Directory.CreateDirectory(outDir);
            File.WriteAllText(Path.Combine(outDir, "report.html"), "mine");
            var exit = Program.Run(new[] { "convert", Samples, "--out", outDir, "--report", "report.html", "--quiet" }, new StringWriter(), new StringWriter());
            Assert.That(exit, Is.EqualTo(ConvertCommand.HasErrors));
            Assert.That(File.ReadAllText(Path.Combine(outDir, "report.html")), Is.EqualTo("mine"));
        }

        [Test]
        public void GivenNoPreview_ThenReportJsonHasNoPreviewData()
        {
            var outDir = Path.Combine(TestPaths.NewTempFolder(), "out");
            Assert.That(Program.Run(new[] { "convert", Samples, "--out", outDir, "--no-preview", "--quiet" }, new StringWriter(), new StringWriter()), Is.EqualTo(ConvertCommand.Converted));
            var json = JObject.Parse(File.ReadAllText(Path.Combine(outDir, ConvertCommand.ReportFileName)));
            Assert.That(json["files"]!.SelectMany(f => f["materials"]!).All(m => m["preview"]!.Type == JTokenType.Null), Is.True);
        }
    }
}

using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text;
using MaterialConverter.Cli;
using MaterialConverter.Model.Diagnostics;
using NUnit.Framework;
using Newtonsoft.Json.Linq;

namespace MaterialConverter.Tests.Cli
{
    /// <summary>
    /// <c>matconv convert</c> over the whole shared corpus, as a user runs it: every diagnostic in report.json carries its
    /// code's severity from the <see cref="DiagnosticTable"/> (codes passed through variables included), and the report's
    /// counts per format are what the manual's "Severities a person can trust" table shows.
    /// </summary>
    [TestFixture]
    public class CorpusSeverityTests
    {
        private static readonly Dictionary<string, string> s_Family = new Dictionary<string, string>
        {
            ["obj"] = "MTL", ["mtl"] = "MTL", ["fbx"] = "FBX", ["gltf"] = "glTF", ["glb"] = "glTF", ["unity"] = "Unity",
        };

        private static JObject Convert(params string[] options)
        {
            var outDir = Path.Combine(TestPaths.NewTempFolder(), "out");
            var args = new List<string> { "convert", SharedData.Corpus, "--out", outDir, "--quiet" };
            args.AddRange(options);
            var output = new StringWriter();
            var exit = Program.Run(args.ToArray(), output, new StringWriter());
            Assert.That(exit, Is.EqualTo(ConvertCommand.HasErrors), "two corpus files cannot be read (FBX002, FBX004)\n" + output);
            return JObject.Parse(File.ReadAllText(Path.Combine(outDir, ConvertCommand.ReportFileName)));
        }

        private static IEnumerable<(string family, JToken diagnostic)> Diagnostics(JObject report)
        {
            foreach (var file in report["files"]!)
            {
                var family = s_Family[(string)file["format"]!];
                foreach (var d in file["diagnostics"]!) yield return (family, d);
                foreach (var material in file["materials"]!)
                foreach (var d in material["diagnostics"]!) yield return (family, d);
            }
        }

        private static List<string> Mismatches(JObject report)
        {
            var wrong = new List<string>();
            foreach (var (_, d) in Diagnostics(report))
            {
                var code = (string)d["code"]!;
                var severity = (string)d["severity"]!;
                if (!DiagnosticTable.TryGet(code, out var row)) wrong.Add(code + " has no row: " + d);
                else if (!string.Equals(row.Severity.ToString(), severity, StringComparison.OrdinalIgnoreCase)) wrong.Add(code + " raised as " + severity + ", the table says " + row.Severity + ": " + d["at"]);
            }
            return wrong;
        }

        [Test]
        public void GivenTheCorpus_WhenConvertedWithPreviews_ThenEveryDiagnosticHasItsCodesSeverityAndTheCountsArePrinted()
        {
            var report = Convert();

            Assert.That((int)report["summary"]!["materials"]!, Is.GreaterThan(350));
            Assert.That(Diagnostics(report).Count(), Is.GreaterThan(1000));
            Assert.That(Mismatches(report), Is.Empty);
            TestContext.WriteLine(CountTable(report));
        }

        [Test]
        public void GivenTheCorpus_WhenConvertedForOctane2020_ThenTheVersionSubstitutesHaveTheirCodesSeverity()
        {
            var report = Convert("--octane-version", "2020.1", "--no-preview");

            var codes = Diagnostics(report).Select(d => (string)d.diagnostic["code"]!).ToList();
            Assert.That(codes, Does.Contain("OCB010").And.Contain("OCB020"), "both the approximate and the exact substitutes are raised");
            Assert.That(Mismatches(report), Is.Empty);
        }

        /// <summary>Per format: materials by status, then diagnostics by severity (a folded diagnostic counts as many times as it occurred).</summary>
        private static string CountTable(JObject report)
        {
            var text = new StringBuilder("| format | materials | status lost | approximated | info or ok | lost diagnostics | approximated | info |\n|---|---|---|---|---|---|---|---|\n");
            foreach (var family in new[] { "MTL", "FBX", "glTF", "Unity" })
            {
                var files = report["files"]!.Where(f => s_Family[(string)f["format"]!] == family).ToList();
                var statuses = files.SelectMany(f => f["materials"]!).Select(m => (string)m["status"]!).ToList();
                var counts = Diagnostics(report).Where(d => d.family == family)
                    .GroupBy(d => (string)d.diagnostic["severity"]!).ToDictionary(g => g.Key, g => g.Sum(d => (int?)d.diagnostic["count"] ?? 1));
                int Of(string severity) => counts.TryGetValue(severity, out var n) ? n : 0;
                text.Append("| ").Append(family).Append(" | ").Append(statuses.Count)
                    .Append(" | ").Append(statuses.Count(s => s == "lost")).Append(" | ").Append(statuses.Count(s => s == "approximated"))
                    .Append(" | ").Append(statuses.Count(s => s == "info" || s == "ok"))
                    .Append(" | ").Append(Of("lost")).Append(" | ").Append(Of("approximated")).Append(" | ").Append(Of("info")).Append(" |\n");
            }
            return text.ToString();
        }
    }
}

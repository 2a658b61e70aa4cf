using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text;
using MaterialConverter.Interpretation.Fbx;
using MaterialConverter.Interpretation.Mtl;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Options;
using MaterialConverter.Model.Source;
using MaterialConverter.Pipeline;
using MaterialConverter.Readers.Mtl;
using MaterialConverter.Tests.Robustness;
using MaterialConverter.Tests.Unity;
using NUnit.Framework;

namespace MaterialConverter.Tests.Model
{
    /// <summary>
    /// The diagnostic table against everything that names a code: the <c>*Codes</c> constants, the manual's rows, every call
    /// site that writes a severity, and what conversions raise at run time (the corpus run is in the dotnet-only
    /// CorpusSeverityTests, which needs the command-line tool).
    /// </summary>
    public class DiagnosticTableTests
    {
        private static readonly string[] s_SeverityWords = { "info", "approximated", "lost", "error" };

        [Test]
        public void GivenEveryCodesClass_ThenEveryConstantHasARowAndEveryRowAConstant()
        {
            var constants = DiagnosticSources.Constants();
            Assert.That(constants.Select(c => c.File).Distinct().Count(), Is.EqualTo(16), "the Codes classes of every stage, the FBX SDK reader's included");
            Assert.That(constants.Any(c => c.ClassName == "FbxSdkCodes"), Is.True);
            var rows = DiagnosticTable.Rows.Select(r => r.Code).ToList();

            Assert.That(constants.Select(c => c.Code).Where(c => !rows.Contains(c)), Is.Empty, "constants without a row");
            Assert.That(rows.Where(r => constants.All(c => c.Code != r)), Is.Empty, "rows without a constant");
            Assert.That(rows.Count, Is.EqualTo(constants.Count));
        }

        [Test]
        public void GivenEveryCode_ThenItIsOneConstantOfOneClassAndOneRow()
        {
            var constants = DiagnosticSources.Constants();
            Assert.That(constants.GroupBy(c => c.Code).Where(g => g.Count() > 1).Select(g => g.Key + ": " + string.Join(", ", g)), Is.Empty);
            Assert.That(DiagnosticTable.Rows.GroupBy(r => r.Code).Where(g => g.Count() > 1).Select(g => g.Key), Is.Empty);
        }

        [Test]
        public void GivenEveryRow_ThenItsManualPageHasTheCodesRowWithTheSameSingleSeverity()
        {
            var manual = DiagnosticSources.ManualRows();
            var problems = new List<string>();
            foreach (var row in DiagnosticTable.Rows)
            {
                var documented = manual.Where(m => m.Code == row.Code).ToList();
                if (documented.Count != 1)
                {
                    problems.Add(row.Code + ": " + documented.Count + " manual rows (" + string.Join(", ", documented) + "), want one in " + row.Page);
                    continue;
                }
                var at = documented[0];
                if (at.Page != row.Page) problems.Add(at + ": the table says its page is " + row.Page);
                if (!string.Equals(at.Severity, row.Severity.ToString(), StringComparison.OrdinalIgnoreCase))
                    problems.Add(at + ": the manual's severity is '" + at.Severity + "', the table's " + row.Severity);
            }
            Assert.That(problems, Is.Empty);
        }

        [Test]
        public void GivenTheManual_ThenEveryCodeRowIsAnActiveCodeOfTheTableOrARetiredNumber()
        {
            var problems = new List<string>();
            foreach (var row in DiagnosticSources.ManualRows())
            {
                var active = DiagnosticTable.TryGet(row.Code, out _);
                if (row.IsRetired && active) problems.Add(row + ": documented as retired, but the table has it");
                else if (!row.IsRetired && !active) problems.Add(row + ": documented, but no code of the product has this number");
                else if (!row.IsRetired && !s_SeverityWords.Contains(row.Severity.ToLowerInvariant())) problems.Add(row + ": the severity cell must be one word");
            }
            Assert.That(problems, Is.Empty);
            Assert.That(DiagnosticSources.ManualRows().Count(r => r.IsRetired), Is.EqualTo(3), "MTL029, OCB009 and UMAT104");
        }

        [Test]
        public void GivenEveryCode_ThenSomeSourceOutsideItsCodesClassUsesIt()
        {
            var texts = DiagnosticSources.Files().ToDictionary(f => f, DiagnosticSources.Code);
            var unused = new List<string>();
            foreach (var constant in DiagnosticSources.Constants())
            {
                var pattern = new System.Text.RegularExpressions.Regex(@"\b" + constant.ClassName + @"\." + constant.Name + @"\b");
                if (!texts.Any(t => t.Key != constant.File && pattern.IsMatch(t.Value))) unused.Add(constant.ToString());
            }
            Assert.That(unused, Is.Empty, "documented codes that nothing raises");
        }

        [Test]
        public void GivenEveryCallSite_ThenTheSeverityItWritesIsTheTables()
        {
            var sites = DiagnosticSources.Sites(out var helpers);
            Assert.That(sites.Count, Is.GreaterThan(400), "the scan sees the call sites");
            Assert.That(helpers.Keys, Is.SupersetOf(new[] { "Error", "Lost", "Connected", "NotUsed", "Apply", "Replace" }), "helpers that raise the code they are given");
            Assert.That(sites.Select(s => s.Code).Distinct().Count(), Is.GreaterThan(280), "nearly every code has a site the scan can read");

            var wrong = sites.Where(s => DiagnosticTable.SeverityOf(s.Code) != s.Severity)
                .Select(s => s + " (the table says " + DiagnosticTable.SeverityOf(s.Code) + ")").ToList();
            Assert.That(wrong, Is.Empty);
        }

        [Test]
        public void GivenTheCodesThatAskForReview_ThenEachIsAJudgementCallNotALossOrAnError()
        {
            var review = DiagnosticTable.Rows.Where(r => r.AsksForReview).ToList();
            Assert.That(review.Select(r => r.Code), Is.SupersetOf(new[]
            {
                MtlInterpretationCodes.InterpretationAssumed, FbxInterpretationCodes.InterpretationAssumed,
                MtlInterpretationCodes.MetallicGuessed, FbxInterpretationCodes.MetallicGuessed,
                MtlInterpretationCodes.NormalMapInBumpSlot, FbxInterpretationCodes.NormalMapInBumpSlot,
                MtlInterpretationCodes.NormalConventionGuessed, FbxInterpretationCodes.NormalConventionGuessed,
                MaterialConverter.Interpretation.Unity.UnityInterpretationCodes.NormalConventionGuessed,
            }), "the same judgement call asks for review in every format");
            Assert.That(review.Where(r => r.Severity == Severity.Lost || r.Severity == Severity.Error), Is.Empty, "the status shows losses and errors");
        }

        [Test]
        public void GivenAnUnknownCode_ThenSeverityOfRefusesItAndItAsksForNoReview()
        {
            Assert.Throws<ArgumentException>(() => DiagnosticTable.SeverityOf("XYZ999"));
            Assert.That(DiagnosticTable.AsksForReview("XYZ999"), Is.False);
            Assert.That(DiagnosticTable.SeverityOf(MtlCodes.FileTooLarge), Is.EqualTo(Severity.Error));
        }

        [Test]
        public void GivenTheMalformedCorpus_WhenRead_ThenEveryDiagnosticHasItsCodesSeverity()
        {
            var folder = Path.Combine(TestPaths.Fixtures, "Malformed");
            var files = Directory.GetFiles(folder, "*", SearchOption.AllDirectories).Where(f => !f.EndsWith(".tsv", StringComparison.Ordinal) && !f.EndsWith(".md", StringComparison.Ordinal)).ToList();
            Assert.That(files, Has.Count.GreaterThan(20));
            var mismatches = new List<string>();
            foreach (var file in files)
            {
                var name = file.Substring(folder.Length + 1).Replace('\\', '/');
                mismatches.AddRange(DiagnosticTableAssert.Mismatches(MalformedInputTests.Read(name, File.ReadAllBytes(file)), name));
            }
            Assert.That(mismatches, Is.Empty);
        }

        /// <summary>The codes a shared helper raises through a variable (unknown statements, normal maps in bump slots, DirectX guesses, version substitutes).</summary>
        [Test]
        public void GivenInputsForTheCodesHelpersRaise_WhenConverted_ThenEveryDiagnosticHasItsCodesSeverity()
        {
            const string mtl = "newmtl a\nKm 1\nKd 1\u0001 0 0\nmap_aniso x.png\nmap_Kd -clamp on wall.png\nbump wall_normal.png\n"
                + "newmtl b\nnorm rock_normal_dx.png\nbump rock_nrm.png\n";
            var library = MtlReader.Read(Encoding.UTF8.GetBytes(mtl), "made.mtl");
            var diagnostics = new List<Diagnostic>(library.AllDiagnostics());
            foreach (var material in library.Materials)
            {
                foreach (var texture in material.Textures) texture.ResolvedPath = "/textures/" + texture.PathAsWritten;
                foreach (var version in new[] { OctaneVersion.V2020_1, OctaneVersion.V2021_1 })
                    diagnostics.AddRange(MaterialConversion.Convert(material, new ConversionOptions { OctaneVersion = version }.For("made.mtl", material.Name), MtlInterpreter.Interpret).Diagnostics);
            }
            var fbx = new SourceMaterial("bumps", "fbx", SourceLocation.None) { Exporter = "Autodesk Maya 2022" };
            fbx.Properties.Add(new SourceProperty("ShadingModel", SourceValue.Of("phong"), SourceLocation.None));
            fbx.Textures.Add(new SourceTexture("NormalMap", "n.png", SourceLocation.None) { ResolvedPath = "/t/n.png" });
            fbx.Textures.Add(new SourceTexture("Bump", "brick_normal_dx.png", SourceLocation.None) { ResolvedPath = "/t/brick_normal_dx.png" });
            diagnostics.AddRange(MaterialConversion.Convert(fbx, EffectiveOptions.Defaults, FbxInterpreter.Interpret).Diagnostics);
            fbx.Textures.RemoveAt(0);
            diagnostics.AddRange(MaterialConversion.Convert(fbx, EffectiveOptions.Defaults, FbxInterpreter.Interpret).Diagnostics);
            diagnostics.AddRange(new SnapshotBuilder("Standard").T("_BumpMap", "brick_normal_dx.png").K("_NORMALMAP").Interpret().Diagnostics);

            var codes = diagnostics.Select(d => d.Code).ToList();
            Assert.That(codes, Is.SupersetOf(new[]
            {
                MtlCodes.UnknownStatement, MtlCodes.UnknownMapStatement, MtlCodes.ControlCharacter,
                MtlInterpretationCodes.NormalMapInBumpSlot, MtlInterpretationCodes.NormalMapInBumpSlotUnused, MtlInterpretationCodes.NormalConventionGuessed,
                FbxInterpretationCodes.NormalMapInBumpSlot, FbxInterpretationCodes.NormalMapInBumpSlotUnused, FbxInterpretationCodes.NormalConventionGuessed,
                MaterialConverter.Interpretation.Unity.UnityInterpretationCodes.NormalConventionGuessed,
                MaterialConverter.Octane.Building.OctaneBuildCodes.NotInTargetVersion, MaterialConverter.Octane.Building.OctaneBuildCodes.ExactInTargetVersion,
            }), string.Join("\n", diagnostics));
            DiagnosticTableAssert.Conform(diagnostics, "made inputs");
        }
    }
}

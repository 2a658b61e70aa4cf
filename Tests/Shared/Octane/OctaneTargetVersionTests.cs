using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Options;
using MaterialConverter.Model.Source;
using MaterialConverter.Model.Surface;
using MaterialConverter.Octane.Building;
using MaterialConverter.Octane.Catalogue;
using MaterialConverter.Octane.Graph;
using MaterialConverter.Octane.Io;
using MaterialConverter.Octane.Validation;
using MaterialConverter.Pipeline;
using NUnit.Framework;
using Newtonsoft.Json;
using Newtonsoft.Json.Linq;

namespace MaterialConverter.Tests.Octane
{
    /// <summary>
    /// Graphs for the Octane the user has: the option, the minimum versions the builder consults, what it writes instead of
    /// what a version lacks, the version it writes, and the validator that checks a graph against a version.
    /// </summary>
    public class OctaneTargetVersionTests
    {
        private static readonly ValueOrigin s_Origin = new ValueOrigin("test", SourceLocation.None);

        /// <summary>One material that uses every feature that differs between the generations.</summary>
        private static SurfaceDescription Rich(string name = "rich")
        {
            var packed = new TextureReference("/t/orm.png", ColorSpace.Linear, TextureChannel.Green);
            var clampMirror = new TextureReference("/t/albedo.png", ColorSpace.Srgb) { WrapU = TextureWrap.Clamp, WrapV = TextureWrap.Mirror };
            var normal = new TextureReference("/t/n.png", ColorSpace.Linear) { UvSet = 1 };
            return new SurfaceDescription(name)
            {
                BaseColor = SurfaceInput.FromTexture(clampMirror, s_Origin),
                SpecularRoughness = SurfaceInput.FromTexture(packed, s_Origin),
                // An HDRP-style remap read backwards (0.8 at black, 0.2 at white): Range from 2021.1, Invert, Multiply and Add before.
                Metalness = SurfaceInput.Affine(0.8f, -0.6f, new TextureReference("/t/mask.png", ColorSpace.Linear), s_Origin),
                SpecularIor = SurfaceInput.Scalar(1.5f, s_Origin),
                TransmissionDispersionAbbe = SurfaceInput.Scalar(64, s_Origin),
                Opacity = SurfaceInput.FromTexture(new TextureReference("/t/alpha.png", ColorSpace.Linear, TextureChannel.Alpha), s_Origin),
                OpacityCutoff = 0.5f,
                Normal = new NormalMapInput(normal, 0.8f, NormalConvention.DirectX, s_Origin),
                Bump = new BumpInput(new TextureReference("/t/h.png", ColorSpace.Linear), 0.002f, s_Origin),
                ThinWalled = true,
                SubsurfaceWeight = SurfaceInput.Scalar(0.5f, s_Origin),
                EmissionColor = SurfaceInput.Color(1, 1, 1, s_Origin),
            };
        }

        private static IEnumerable<OctaneNode> AllNodes(OctaneDocument document)
        {
            var stack = new Stack<OctaneNode>();
            var graphs = new Stack<OctaneGraph>(document.Graphs);
            while (graphs.Count > 0)
            {
                var graph = graphs.Pop();
                foreach (var node in graph.Nodes) stack.Push(node);
                foreach (var nested in graph.Graphs) graphs.Push(nested);
            }
            while (stack.Count > 0)
            {
                var node = stack.Pop();
                yield return node;
                foreach (var pin in node.Pins)
                    if (pin.Inline != null) stack.Push(pin.Inline);
            }
        }

        private static IEnumerable<Diagnostic> Codes(IEnumerable<Diagnostic> diagnostics, string code) => diagnostics.Where(d => d.Code == code);

        /// <summary>What the builder wrote instead of a feature the version lacks: exact (OCB020) or changing the look (OCB010).</summary>
        private static IEnumerable<Diagnostic> Substitutions(IEnumerable<Diagnostic> diagnostics)
            => diagnostics.Where(d => d.Code == OctaneBuildCodes.NotInTargetVersion || d.Code == OctaneBuildCodes.ExactInTargetVersion);

        private static string EnumValue(OctaneNode node, string pin)
            => (node.FindPin(pin) ?? throw new AssertionException("no pin '" + pin + "' on " + node)).Inline!.FindAttribute("value")!.Text;

        // ---- The option ----

        [Test]
        public void TheTargetsAreTheFiveGenerationsWithTheirVersionIntegers()
        {
            Assert.That(OctaneVersion.All.Select(v => v.Name), Is.EqualTo(new[] { "2020.1", "2021.1", "2022.1", "2023.1", "2024.1" }));
            Assert.That(OctaneVersion.All.Select(v => v.Number), Is.Ordered.Ascending);
            foreach (var version in OctaneVersion.All)
            {
                var year = int.Parse(version.Name.Substring(0, 4), System.Globalization.CultureInfo.InvariantCulture);
                Assert.That(version.Number / 1000000, Is.EqualTo(year - 2010), version.Name + ": generation digits MM of MMmmppbb");
                Assert.That(version.Number / 10000 % 100, Is.Zero, version.Name + ": the .1 release");
                Assert.That(version.Number / 100 % 100, Is.Zero, version.Name + ": no patch release");
            }
            Assert.That(OctaneVersion.Latest.Number, Is.EqualTo(14000011), "what Octane 2024.1 writes in its own files");
            Assert.That(OctaneDocument.DefaultVersion, Is.EqualTo(OctaneVersion.Latest.Number), "a document read without a version gets the latest");
            Assert.That(OctaneVersion.V2020_1.Number, Is.InRange(10000000, 10019999), "a 2020.1 number (2020.2 features are 10020xxx)");
        }

        [TestCase("2024.1", "2024.1")]
        [TestCase(" 2020.1 ", "2020.1")]
        public void GivenAGenerationName_WhenParsed_ThenItIsThatGeneration(string text, string expected)
        {
            Assert.That(OctaneVersion.Parse(text).Name, Is.EqualTo(expected));
        }

        [TestCase("2024")]
        [TestCase("2020.2")]
        [TestCase("14000011")]
        [TestCase("")]
        public void GivenAnythingButAGenerationName_WhenParsed_ThenItIsRefusedNamingTheValues(string text)
        {
            Assert.That(OctaneVersion.TryParse(text, out _), Is.False);
            Assert.That(() => OctaneVersion.Parse(text), Throws.TypeOf<FormatException>().With.Message.Contains("2020.1, 2021.1, 2022.1, 2023.1, 2024.1"));
        }

        [TestCase("2022.1.2", "2022.1")]
        [TestCase("2020.2.5", "2020.1")]
        [TestCase("2021.1", "2021.1")]
        [TestCase("2025.1", "2024.1")]
        [TestCase("12000200", "2022.1")]
        [TestCase("14000011", "2024.1")]
        [TestCase("14020000", "2024.1")]
        [TestCase("10020900", "2020.1")]
        public void GivenAnOctaneRelease_WhenMapped_ThenItGetsTheNewestGenerationItLoads(string release, string expected)
        {
            Assert.That(OctaneVersion.ForRelease(release)?.Name, Is.EqualTo(expected));
        }

        [TestCase("2019.1.4")]
        [TestCase("6000500")]
        [TestCase("not a version")]
        [TestCase(null)]
        public void GivenAReleaseOlderThan2020OrNoVersion_WhenMapped_ThenThereIsNone(string? release)
        {
            Assert.That(OctaneVersion.ForRelease(release), Is.Null);
        }

        [Test]
        public void GivenOptionsJson_WhenReadAndWritten_ThenOctaneVersionIsItsNameAndGlobal()
        {
            var options = ConversionOptions.FromJson("{\"OctaneVersion\":\"2021.1\",\"Materials\":{\"a\":{\"Target\":\"StandardSurface\"}}}");

            Assert.That(options.OctaneVersion, Is.SameAs(OctaneVersion.V2021_1));
            Assert.That(options.For("f.mtl", "a").OctaneVersion, Is.SameAs(OctaneVersion.V2021_1), "overrides keep the global version");
            Assert.That(JObject.Parse(options.ToJson())["OctaneVersion"]!.ToString(), Is.EqualTo("2021.1"));
            Assert.That(new ConversionOptions().OctaneVersion, Is.SameAs(OctaneVersion.Latest));
            Assert.That(EffectiveOptions.Defaults.OctaneVersion, Is.SameAs(OctaneVersion.Latest));
        }

        [TestCase("{\"OctaneVersion\":\"2020.2\"}")]
        [TestCase("{\"OctaneVersion\":2024.1}")]
        [TestCase("{\"OctaneVersion\":{}}")]
        public void GivenAnUnknownOctaneVersionInOptions_WhenRead_ThenTheErrorNamesTheAllowedValues(string json)
        {
            Assert.That(() => ConversionOptions.FromJson(json), Throws.InstanceOf<JsonException>().With.Message.Contains("2020.1, 2021.1"));
        }

        // ---- What the builder writes per version ----

        [Test]
        public void GivenNoVersion_WhenBuilt_ThenTheGraphIsThe2024Graph()
        {
            var implicitLatest = OcsWriter.Write(OctaneGraphBuilder.Build(Rich(), OctaneTarget.Universal).Document).Xml;
            var explicitLatest = OcsWriter.Write(OctaneGraphBuilder.Build(Rich(), OctaneTarget.Universal, OctaneVersion.V2024_1).Document).Xml;

            Assert.That(implicitLatest, Is.Not.Null.And.EqualTo(explicitLatest));
        }

        [Test]
        public void GivenEachVersion_WhenARichMaterialIsBuilt_ThenTheGraphValidatesForThatVersionAndCarriesItsNumber(
            [ValueSource(typeof(OctaneVersion), nameof(OctaneVersion.All))] OctaneVersion version,
            [Values(OctaneTarget.Universal, OctaneTarget.StandardSurface)] OctaneTarget target)
        {
            var result = OctaneGraphBuilder.Build(Rich(), target, version);

            var problems = OctaneGraphValidator.Validate(result.Document, OctaneIdRule.Ignore, version);
            Assert.That(problems.Where(d => d.Severity == Severity.Error), Is.Empty, string.Join("\n", problems));
            Assert.That(result.Document.Version, Is.EqualTo(version.Number));
            var compatibility = result.Material.FindAttribute("compatibilityVersion");
            if (version.Number >= 13000000) Assert.That(compatibility!.Text, Is.EqualTo(version.Number.ToString(System.Globalization.CultureInfo.InvariantCulture)));
            else Assert.That(compatibility, Is.Null, "the attribute came with 2023.1");
            var text = OcsWriter.Write(result.Document).Xml!;
            Assert.That(text, Does.Contain("<OCS2 version='" + version.Number + "'>"));
        }

        [Test]
        public void GivenOctane2020_WhenARichMaterialIsBuilt_ThenEveryMissingFeatureGetsItsEquivalentAndADiagnostic()
        {
            var result = OctaneGraphBuilder.Build(Rich(), OctaneTarget.StandardSurface, OctaneVersion.V2020_1);
            var material = result.Material;
            var nodes = AllNodes(result.Document).ToList();
            var substitutions = Substitutions(result.Diagnostics).ToList();

            Assert.That(material.Type, Is.EqualTo(OctaneNodeTypes.Universal), "Standard surface came with 2022.1");
            Assert.That(EnumValue(material, "brdf"), Is.EqualTo("2"), "GGX, not GGX (energy preserving)");
            Assert.That(nodes.Select(n => n.Type), Has.No.Member(OctaneNodeTypes.ChannelPicker).And.No.Member(OctaneNodeTypes.ChannelInverter));
            var roughness = material.FindPin("roughness")!.Target!;
            Assert.That(roughness.Type, Is.EqualTo(OctaneNodeTypes.GrayscaleImage), "the grey value stands in for the green channel");
            // DirectX green: (r, g, b) + (0, 1, 0) - 2 (0, g, 0).
            var flipped = material.FindPin("normal")!.Target!;
            Assert.That(flipped.Type, Is.EqualTo(OctaneNodeTypes.Subtract));
            var once = flipped.FindPin("texture1")!.Target!;
            var green = flipped.FindPin("texture2")!.Target!;
            Assert.That(once.Type, Is.EqualTo(OctaneNodeTypes.Subtract));
            Assert.That(once.FindPin("texture2")!.Target, Is.SameAs(green));
            Assert.That(green.Type, Is.EqualTo(OctaneNodeTypes.Multiply));
            Assert.That(green.FindPin("texture2")!.Inline!.FindAttribute("value")!.Text, Is.EqualTo("0 1 0"));
            var raised = once.FindPin("texture1")!.Target!;
            Assert.That(raised.Type, Is.EqualTo(OctaneNodeTypes.Add));
            var image = raised.FindPin("texture1")!.Target!;
            Assert.That(green.FindPin("texture1")!.Target, Is.SameAs(image));
            Assert.That(image.FindPin("power")!.Inline!.FindAttribute("value")!.Text, Is.EqualTo("0.8"));
            Assert.That(image.FindPin("projection")!.Inline!.FindAttribute("compatibilityVersion"), Is.Null, "only Octane 2024.1 writes it on projections");
            // Cut-out: texture3 (A < B) is 0, texture4 (A >= B) is 1.
            var compare = material.FindPin("opacity")!.Target!;
            Assert.That(compare.FindPin("operationType"), Is.Null);
            Assert.That(compare.FindPin("texture3")!.Inline!.FindAttribute("value")!.Text, Is.EqualTo("0"));
            Assert.That(compare.FindPin("texture4")!.Inline!.FindAttribute("value")!.Text, Is.EqualTo("1"));
            var albedo = material.FindPin("albedo")!.Target!;
            if (albedo.Type == OctaneNodeTypes.Multiply) albedo = albedo.FindPin("texture1")!.Target!; // darkened by the diffuse transmission
            Assert.That(albedo.FindPin("borderModeU"), Is.Null);
            Assert.That(EnumValue(albedo, "borderMode"), Is.EqualTo("4"), "the stricter of clamp and mirror: the non-repeating axis wins");
            Assert.That(albedo.FindAttribute("initialColorSpaceSelected"), Is.Null, "no automatic colour space to stop before 2021.1");
            Assert.That(material.FindPin("bumpHeight"), Is.Null);
            Assert.That(material.FindPin("dispersionMode"), Is.Null);
            var cauchy = float.Parse(material.FindPin("dispersion_coefficient_B")!.Inline!.FindAttribute("value")!.Text.Split(' ')[0], System.Globalization.CultureInfo.InvariantCulture);
            Assert.That(cauchy, Is.EqualTo(0.5 / (64 * (1 / (0.4861327 * 0.4861327) - 1 / (0.6562725 * 0.6562725)))).Within(1e-6), "B = (n - 1) / (V (1/λF² - 1/λC²))");
            Assert.That(cauchy, Is.EqualTo(0.0042f).Within(0.0003f), "BK7's B (Abbe 64) is 0.0042 µm²");
            Assert.That(EnumValue(material, "transmissionType"), Is.EqualTo("1"), "Diffuse for Thin wall (diffuse)");
            Assert.That(material.FindAttribute("compatibilityVersion"), Is.Null);

            var remap = material.FindPin("metallic")!.Target!;
            Assert.That(remap.Type, Is.EqualTo(OctaneNodeTypes.Add), "no Range before 2021.1");
            Assert.That(float.Parse(remap.FindPin("texture2")!.Inline!.FindAttribute("value")!.Text, System.Globalization.CultureInfo.InvariantCulture), Is.EqualTo(0.2f).Within(1e-6f));
            var scaled = remap.FindPin("texture1")!.Target!;
            Assert.That(scaled.Type, Is.EqualTo(OctaneNodeTypes.Multiply));
            Assert.That(float.Parse(scaled.FindPin("texture2")!.Inline!.FindAttribute("value")!.Text, System.Globalization.CultureInfo.InvariantCulture), Is.EqualTo(0.6f).Within(1e-6f));
            Assert.That(scaled.FindPin("texture1")!.Target!.Type, Is.EqualTo(OctaneNodeTypes.Invert), "0.8 - 0.6 t = 0.2 + 0.6 (1 - t)");

            foreach (var missing in new[] { "Standard surface", "GGX (energy preserving)", "Channel picker", "Comparison operation", "border mode per axis", "bump height", "Abbe-number dispersion", "'Thin wall (diffuse)'", "Range texture" })
                Assert.That(substitutions.Count(d => d.Message.Contains(missing)), Is.EqualTo(1), missing + " should be reported once:\n" + string.Join("\n", substitutions));
            Assert.That(Codes(result.Diagnostics, OctaneBuildCodes.NormalGreenFlipped).Single().Action, Does.Contain("no Channel inverter"));
            var comparison = substitutions.Single(d => d.Message.Contains("Comparison"));
            Assert.That(comparison.Code + " " + comparison.Severity, Is.EqualTo(OctaneBuildCodes.ExactInTargetVersion + " Info"), "an exact equivalent");
            var ggx = substitutions.Single(d => d.Message.Contains("GGX"));
            Assert.That(ggx.Code + " " + ggx.Severity, Is.EqualTo(OctaneBuildCodes.NotInTargetVersion + " Approximated"));
            Assert.That(substitutions.Single(d => d.Message.Contains("Range texture")).Severity, Is.EqualTo(Severity.Info), "an exact equivalent");
        }

        [Test]
        public void GivenOctane2022_WhenARichMaterialIsBuilt_ThenStandardSurfaceStaysAndOnly2023FeaturesAreReplaced()
        {
            var result = OctaneGraphBuilder.Build(Rich(), OctaneTarget.StandardSurface, OctaneVersion.V2022_1);
            var material = result.Material;

            Assert.That(material.Type, Is.EqualTo(OctaneNodeTypes.StandardSurface));
            Assert.That(material.FindAttribute("compatibilityVersion"), Is.Null);
            Assert.That(material.FindPin("bumpHeight"), Is.Null);
            Assert.That(material.FindPin("dispersionMode"), Is.Null);
            Assert.That(material.FindPin("roughness")!.Target!.Type, Is.EqualTo(OctaneNodeTypes.ChannelPicker));
            Assert.That(material.FindPin("baseColor")!.Target!.FindPin("borderModeU"), Is.Not.Null);
            Assert.That(material.FindPin("opacity")!.Target!.FindPin("operationType"), Is.Not.Null);
            var missing = Codes(result.Diagnostics, OctaneBuildCodes.NotInTargetVersion).Select(d => d.Message).ToList();
            Assert.That(missing, Has.Count.EqualTo(2), string.Join("\n", missing));
            Assert.That(missing, Has.Some.Contains("bump height").And.Some.Contains("Abbe-number dispersion"));
        }

        [Test]
        public void GivenOctane2023_WhenARichMaterialIsBuilt_ThenNothingIsReplaced()
        {
            var result = OctaneGraphBuilder.Build(Rich(), OctaneTarget.Universal, OctaneVersion.V2023_1);

            Assert.That(Substitutions(result.Diagnostics), Is.Empty);
            Assert.That(result.Material.FindAttribute("compatibilityVersion")!.Text, Is.EqualTo("13000009"));
            Assert.That(EnumValue(result.Material, "brdf"), Is.EqualTo("6"));
        }

        [Test]
        public void GivenOctane2021_WhenThinWallDiffuseTransmissionIsBuilt_ThenDiffuseTransmissionStandsInForIt()
        {
            var result = OctaneGraphBuilder.Build(Rich(), OctaneTarget.Universal, OctaneVersion.V2021_1);

            Assert.That(EnumValue(result.Material, "transmissionType"), Is.EqualTo("1"), "value 3 came with a 2021.1 update (OctaneBlender 25.3)");
            Assert.That(EnumValue(result.Material, "brdf"), Is.EqualTo("6"));
            Assert.That(result.Material.FindPin("roughness")!.Target!.Type, Is.EqualTo(OctaneNodeTypes.ChannelPicker));
        }

        [Test]
        public void GivenEqualBorderModesOnBothAxes_WhenBuiltFor2021_ThenOneBorderModeIsAnExactEquivalent()
        {
            var texture = new TextureReference("/t/a.png", ColorSpace.Srgb) { Clamp = true };
            var s = new SurfaceDescription("m") { BaseColor = SurfaceInput.FromTexture(texture, s_Origin) };

            var result = OctaneGraphBuilder.Build(s, OctaneTarget.Universal, OctaneVersion.V2021_1);

            Assert.That(EnumValue(result.Material.FindPin("albedo")!.Target!, "borderMode"), Is.EqualTo("3"));
            Assert.That(Substitutions(result.Diagnostics).Single().Code, Is.EqualTo(OctaneBuildCodes.ExactInTargetVersion));
        }

        // ---- The validator for a version ----

        [Test]
        public void GivenA2024Graph_WhenValidatedFor2020_ThenEveryNewerNodePinAttributeAndValueIsAnError()
        {
            var document = OctaneGraphBuilder.Build(Rich(), OctaneTarget.Universal).Document;

            var problems = OctaneGraphValidator.Validate(document, OctaneIdRule.Ignore, OctaneVersion.V2020_1);

            var newer = Codes(problems, OcsCodes.NotInTargetVersion).Select(d => d.Message).ToList();
            Assert.That(newer, Has.Some.Contains("Channel picker (171) first appears in Octane 10020000"));
            Assert.That(newer, Has.Some.Contains("Channel inverter (174)"));
            Assert.That(newer, Has.Some.Contains("enum value 6 (GGX (energy preserving)) first appears in Octane 11000000"));
            Assert.That(newer, Has.Some.Contains("the pin 'bumpHeight' first appears in Octane 13000000"));
            Assert.That(newer, Has.Some.Contains("the pin 'borderModeU' first appears in Octane 12000001"));
            Assert.That(newer, Has.Some.Contains("the attribute 'initialColorSpaceSelected'"));
            Assert.That(newer, Has.Some.Contains("the attribute 'compatibilityVersion'"));
            var claims = Codes(problems, OcsCodes.NewerThanTarget).Select(d => d.Message).ToList();
            Assert.That(claims, Has.Some.Contains("written by Octane 14000011"));
            Assert.That(claims, Has.Some.Contains("compatibilityVersion 14000011"));
            Assert.That(OctaneGraphValidator.Validate(document, OctaneIdRule.Ignore).Where(d => d.Severity == Severity.Error), Is.Empty,
                "without a version nothing of this is checked");
        }

        [Test]
        public void GivenAPinRemovedBeforeTheTarget_WhenValidated_ThenItIsAnError()
        {
            var document = OctaneGraphBuilder.Build(Rich(), OctaneTarget.Universal, OctaneVersion.V2020_1).Document;

            var problems = OctaneGraphValidator.Validate(document, OctaneIdRule.Ignore, OctaneVersion.V2024_1);

            Assert.That(Codes(problems, OcsCodes.NotInTargetVersion).Select(d => d.Message), Has.Some.Contains("the pin 'borderMode' was removed in Octane 12000001"));
        }

        /// <summary>"Checked against the samples": every node, pin, attribute and enum value Octane 2024.1 wrote exists in 2024.1 by the catalogue.</summary>
        [Test]
        public void GivenOctanesOwnSamples_WhenValidatedForTheVersionThatWroteThem_ThenNothingIsNewerThanIt()
        {
            var files = Directory.GetFiles(SharedData.OctaneSamples, "*.ocs").OrderBy(f => f, StringComparer.Ordinal).ToList();
            Assert.That(files, Has.Count.EqualTo(7));
            var checkedNodes = 0;
            foreach (var file in files)
            {
                var read = OcsReader.ReadFile(file);
                var version = OctaneVersion.ForRelease(read.Document.Version.ToString(System.Globalization.CultureInfo.InvariantCulture));
                Assert.That(version, Is.SameAs(OctaneVersion.V2024_1), file);
                var problems = OctaneGraphValidator.Validate(read.Document, OctaneIdRule.Unique, version);
                Assert.That(problems.Where(d => d.Code == OcsCodes.NotInTargetVersion || d.Code == OcsCodes.NewerThanTarget), Is.Empty, file + ":\n" + string.Join("\n", problems));
                checkedNodes += AllNodes(read.Document).Count(n => OctaneNodeCatalogue.Contains(n.Type));
            }
            Assert.That(checkedNodes, Is.GreaterThan(1000), "catalogued nodes checked in the samples");
        }

        // ---- The corpus for the oldest target ----

        private static List<FileResult>? s_Corpus2020;

        private static List<FileResult> Corpus2020()
        {
            if (s_Corpus2020 != null) return s_Corpus2020;
            var runner = new ConversionRunner(new ConversionOptions { OctaneVersion = OctaneVersion.V2020_1 }) { ImageFolder = TestPaths.NewTempFolder() };
            var plan = runner.Plan(new[] { SharedData.Corpus }, new DiagnosticBag())
                .Where(p => !p.EndsWith(".mat", StringComparison.OrdinalIgnoreCase)).ToList();
            return s_Corpus2020 = plan.Select(runner.Convert).ToList();
        }

        [Test]
        public void GivenTheCorpus_WhenConvertedForOctane2020_ThenNoGraphHoldsAnythingNewerAndEachCarriesA2020Number()
        {
            var materials = 0;
            foreach (var file in Corpus2020())
            foreach (var material in file.Materials)
            {
                materials++;
                var where = file.Path + " / " + material.Source.Name;
                Assert.That(material.Diagnostics.Where(d => d.Severity == Severity.Error), Is.Empty, where + ":\n" + string.Join("\n", material.Diagnostics));
                var written = OcsWriter.Write(material.Build.Document);
                Assert.That(written.Succeeded, Is.True, where);
                var read = OcsReader.ReadText(written.Xml!, where);
                Assert.That(read.Document.Version, Is.InRange(10000000, 10019999), where + ": a 2020.1 number");
                var problems = OctaneGraphValidator.Validate(read.Document, OctaneIdRule.Unique, OctaneVersion.V2020_1);
                Assert.That(problems.Where(d => d.Severity == Severity.Error), Is.Empty, where + ":\n" + string.Join("\n", problems));
            }
            Assert.That(materials, Is.GreaterThan(300));
        }

        /// <summary>Each downgrade is a diagnostic: a material whose 2024.1 graph holds something 2020.1 lacks says so in its 2020.1 build.</summary>
        [Test]
        public void GivenTheCorpus_WhenA2024GraphHoldsWhat2020Lacks_ThenThe2020BuildReportsTheSubstitution()
        {
            var downgraded = 0;
            foreach (var file in Corpus2020())
            foreach (var material in file.Materials)
            {
                var latest = OctaneGraphBuilder.Build(material.Surface, material.Build.Material.Type == OctaneNodeTypes.StandardSurface ? OctaneTarget.StandardSurface : OctaneTarget.Universal);
                var lacking = OctaneGraphValidator.Validate(latest.Document, OctaneIdRule.Ignore, OctaneVersion.V2020_1)
                    .Where(d => d.Code == OcsCodes.NotInTargetVersion
                        // The behaviour switch and the colour-space flag have nothing to stand in for them in 2020.1, and need none.
                        && !d.Message.Contains("'compatibilityVersion'") && !d.Message.Contains("'initialColorSpaceSelected'"))
                    .ToList();
                if (lacking.Count == 0) continue;
                downgraded++;
                var reported = Substitutions(material.Diagnostics).Concat(Codes(material.Diagnostics, OctaneBuildCodes.NormalGreenFlipped)).ToList();
                Assert.That(reported, Is.Not.Empty, file.Path + " / " + material.Source.Name + " lacks in 2020.1:\n" + string.Join("\n", lacking));
            }
            Assert.That(downgraded, Is.GreaterThan(100), "nearly every material uses GGX (energy preserving)");
        }

        // ---- Every item the builder emits has its version from OctaneBlender's history ----

        [Test]
        public void GivenEveryGraphTheBuilderMakes_WhenItsItemsAreListed_ThenEachHasAMinimumVersionFromTheHistory()
        {
            var versions = JObject.Parse(File.ReadAllText(Path.Combine(TestPaths.PackageRoot, "Tools~", "octane-versions.json")));
            var documents = new List<OctaneDocument>();
            foreach (var version in OctaneVersion.All)
            foreach (var target in new[] { OctaneTarget.Universal, OctaneTarget.StandardSurface })
            {
                documents.Add(OctaneGraphBuilder.Build(Rich(), target, version).Document);
                documents.Add(OctaneGraphBuilder.Build(AbsorptionMediumTests.Glass(), target, version).Document);
            }
            documents.AddRange(Corpus2020().SelectMany(f => f.Materials).Select(m => m.Build.Document));

            var unchecked_ = new SortedSet<string>(StringComparer.Ordinal);
            foreach (var node in documents.SelectMany(AllNodes))
            {
                var definition = OctaneNodeCatalogue.Find(node.Type);
                if (definition == null) { unchecked_.Add("node " + node.Type + " is not in the catalogue"); continue; }
                if (versions["nodes"]?[node.Type.ToString(System.Globalization.CultureInfo.InvariantCulture)] == null) unchecked_.Add("node " + node.Type);
                foreach (var pin in node.Pins)
                {
                    var pinDefinition = definition.FindPin(pin.Name);
                    if (pinDefinition == null) continue;
                    // A pin as old as its node in the oldest target was checked against the 2020.1 definitions by hand.
                    if (definition.MinVersion <= OctaneVersion.V2020_1.Number && pinDefinition.MinVersion <= OctaneVersion.V2020_1.Number
                        && !(((JArray?)versions["pinsChecked"]?[node.Type.ToString(System.Globalization.CultureInfo.InvariantCulture)]?["pins"])?.Any(p => (string?)p == pin.Name) ?? false))
                        unchecked_.Add("pin " + node.Type + "." + pin.Name);
                    if (pinDefinition.ValueKind == OctaneValueKind.Enum && pin.Inline?.FindAttribute("value") is OctaneAttribute value
                        && versions["enumValues"]?[node.Type + "." + pin.Name + "." + value.Text] == null
                        && definition.MinVersion <= OctaneVersion.V2020_1.Number)
                        unchecked_.Add("enum value " + node.Type + "." + pin.Name + "." + value.Text);
                }
            }
            Assert.That(unchecked_, Is.Empty, "items emitted without a version checked in Tools~/octane-versions.json");
        }
    }
}

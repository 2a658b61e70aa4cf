using System.Collections.Generic;
using System.Linq;
using MaterialConverter.Interpretation.Mtl;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Options;
using MaterialConverter.Model.Source;
using MaterialConverter.Model.Surface;
using MaterialConverter.Readers.Mtl;
using NUnit.Framework;

namespace MaterialConverter.Tests.Conversion
{
    public class MtlInterpreterTests
    {
        private const string k_Blender3 = "# Blender 3.3.1 MTL File: 'None'\n# www.blender.org\n";
        private const string k_BlenderPython = "# Blender MTL File: 'None'\n# Material Count: 1\n";

        /// <summary>
        /// Reads (with the OBJ's header as the exporter hint, as the pipeline does) and interprets the first material; every
        /// texture counts as found unless <paramref name="texturesFound"/> is false.
        /// </summary>
        private static SurfaceDescription Interpret(string mtl, EffectiveOptions? options = null, string? objHeader = null, bool texturesFound = true)
        {
            var library = MtlReader.Read(mtl, "test.mtl", new MtlReaderOptions { ExporterHint = objHeader != null ? WavefrontExporter.Detect(objHeader) : null });
            Assert.That(library.Materials, Is.Not.Empty);
            if (texturesFound)
                foreach (var texture in library.Materials[0].Textures) texture.ResolvedPath = "/textures/" + texture.PathAsWritten;
            return MtlInterpreter.Interpret(library.Materials[0], options ?? EffectiveOptions.Defaults);
        }

        private static EffectiveOptions With(SourceInterpretation interpretation, RoughnessCurveKind curve = RoughnessCurveKind.Physical, bool inferMetallic = true, List<CurvePoint>? custom = null)
            => new EffectiveOptions(interpretation, curve, custom ?? new List<CurvePoint>(), OctaneTarget.Universal, inferMetallic);

        private static bool Has(SurfaceDescription s, string code, Severity? severity = null)
            => s.Diagnostics.Any(d => d.Code == code && (severity == null || d.Severity == severity));

        [Test]
        public void GivenClassicPhong_WhenInterpreted_ThenKdKsNsMapToBaseSpecularRoughnessWithOrigins()
        {
            var s = Interpret("newmtl a\nKd 0.8 0.2 0.1\nKs 0.5 0.5 0.5\nNs 30\nillum 2\n");
            Assert.That(s.BaseColor!.Constant, Is.EqualTo(new[] { 0.8f, 0.2f, 0.1f }));
            Assert.That(s.BaseColor.Origin.Source, Is.EqualTo("Kd"));
            Assert.That(s.BaseColor.Origin.Location.Line, Is.EqualTo(2));
            Assert.That(s.SpecularWeight!.ScalarOr(-1), Is.EqualTo(1f));
            Assert.That(s.SpecularRoughness!.ScalarOr(-1), Is.EqualTo(0.5f).Within(1e-5), "Physical curve: n = 30 gives 0.5");
            Assert.That(s.Interpretation, Is.EqualTo("Empirical"));
            Assert.That(s.RoughnessCurve, Does.StartWith("Physical"));
        }

        [Test]
        public void GivenBlender3Exporter_WhenAuto_ThenItsOwnFormulaIsInvertedExactly()
        {
            var s = Interpret(k_Blender3 + "newmtl a\nNs 250.000000\nKs 0.5 0.5 0.5\nillum 2\n");
            Assert.That(s.Interpretation, Is.EqualTo("PBR"));
            Assert.That(s.SpecularRoughness!.ScalarOr(-1), Is.EqualTo(0.5f).Within(1e-6), "Ns = 1000 (1 - r)^2");
        }

        [Test]
        public void GivenBlender3Exporter_WhenForcedEmpirical_ThenTheChosenCurveApplies()
        {
            var s = Interpret(k_Blender3 + "newmtl a\nNs 250\nillum 2\n", With(SourceInterpretation.Empirical, RoughnessCurveKind.Legacy));
            Assert.That(s.Interpretation, Is.EqualTo("Empirical"));
            Assert.That(s.SpecularRoughness!.ScalarOr(-1), Is.EqualTo(1 - System.Math.Sqrt(250) / 30).Within(1e-5));
        }

        [Test]
        public void GivenUnknownExporter_WhenForcedPbr_ThenTheCurveIsUsedAndTheFallbackIsReported()
        {
            var s = Interpret("newmtl a\nNs 30\nillum 2\n", With(SourceInterpretation.Pbr));
            Assert.That(Has(s, MtlInterpretationCodes.InterpretationAssumed, Severity.Approximated), Is.True);
            Assert.That(Has(s, MtlInterpretationCodes.InterpretationChosen), Is.False, "the assumption replaces the usual statement");
            Assert.That(s.SpecularRoughness!.ScalarOr(-1), Is.EqualTo(0.5f).Within(1e-5));
        }

        [Test]
        public void GivenBlender28PythonExporter_WhenTheObjNamesTheVersion_ThenNsIsInvertedWithThirtySquared()
        {
            var s = Interpret(k_BlenderPython + "newmtl a\nNs 323.999994\nillum 2\n", null, "# Blender v2.82 (sub 7) OBJ File: ''");
            Assert.That(s.Interpretation, Is.EqualTo("PBR"));
            Assert.That(s.SpecularRoughness!.ScalarOr(-1), Is.EqualTo(0.4f).Within(1e-5));
        }

        [Test]
        public void GivenBlender27Hardness_WhenInterpreted_ThenTheRemapIsUndoneBeforeThePhysicalCurve()
        {
            var s = Interpret(k_BlenderPython + "newmtl a\nNs 96.078431\nillum 2\n");
            Assert.That(s.Interpretation, Is.EqualTo("Empirical"));
            Assert.That(s.SpecularRoughness!.ScalarOr(-1), Is.EqualTo(System.Math.Pow(2.0 / 52, 0.25)).Within(1e-4), "hardness 50");
        }

        [TestCase("Tr 0.25", 0.75f)]
        [TestCase("d 0.4", 0.4f)]
        public void GivenDissolve_WhenInterpreted_ThenOpacityIsDOrOneMinusTr(string statement, float expected)
        {
            var s = Interpret("newmtl a\nKd 1 1 1\n" + statement + "\nillum 2\n");
            Assert.That(s.Opacity!.ScalarOr(-1), Is.EqualTo(expected).Within(1e-6));
        }

        [Test]
        public void GivenDAndTrThatDisagree_WhenInterpreted_ThenDWinsWithADiagnostic()
        {
            var s = Interpret("newmtl a\nd 0.3\nTr 0.3\nillum 2\n");
            Assert.That(s.Opacity!.ScalarOr(-1), Is.EqualTo(0.3f).Within(1e-6));
            Assert.That(Has(s, MtlInterpretationCodes.DissolveConflict), Is.True);
        }

        [TestCase("d 0")]
        [TestCase("Tr 1")]
        public void GivenTransparencyThatWouldHideTheMaterial_WhenInterpreted_ThenItStaysOpaqueWithAWarning(string statement)
        {
            var s = Interpret("newmtl a\nKd 1 0 0\n" + statement + "\nillum 2\n");
            Assert.That(s.Opacity, Is.Null);
            Assert.That(Has(s, MtlInterpretationCodes.InvertedTransparency, Severity.Approximated), Is.True);
        }

        [Test]
        public void GivenGlassIllum_WhenInterpreted_ThenTransmissionTintAndIorNotOpacity()
        {
            var s = Interpret("newmtl glass\nKd 0.1 0.1 0.1\nKs 1 1 1\nNs 900\nd 0.2\nTf 0.8 1 0.8\nNi 1.52\nillum 7\n");
            Assert.That(s.TransmissionWeight!.ScalarOr(-1), Is.EqualTo(0.8f).Within(1e-6));
            Assert.That(s.TransmissionColor!.Constant, Is.EqualTo(new[] { 0.8f, 1f, 0.8f }));
            Assert.That(s.SpecularIor!.ScalarOr(-1), Is.EqualTo(1.52f).Within(1e-6));
            Assert.That(s.Opacity, Is.Null);
            Assert.That(Has(s, MtlInterpretationCodes.GlassFromIllum), Is.True);
        }

        [Test]
        public void GivenIllumOneWithKs_WhenInterpreted_ThenHighlightsAreOffAndTheUnusedKsIsInformation()
        {
            var s = Interpret("newmtl a\nKd 1 1 1\nKs 0.8 0.8 0.8\nNs 100\nillum 1\n");
            Assert.That(s.SpecularWeight!.ScalarOr(-1), Is.EqualTo(0f));
            Assert.That(Has(s, MtlInterpretationCodes.HighlightsOff, Severity.Info), Is.True, "illum 1 shows no highlight in the source either");
            Assert.That(Has(s, MtlInterpretationCodes.IllumApproximated), Is.False);
        }

        [Test]
        [TestCase("Ka 0.2 0.2 0.2\nKd 0.8 0.1 0.1", TestName = "GivenTheFormatsDefaultGreyKa_WhenInterpreted_ThenItIsInformation")]
        [TestCase("Ka 1 1 1\nKd 0.8 0.1 0.1", TestName = "GivenBlendersWhiteKa_WhenInterpreted_ThenItIsInformation")]
        [TestCase("Ka 0.8 0.1 0.1\nKd 0.8 0.1 0.1", TestName = "GivenKaLockedToKd_WhenInterpreted_ThenItIsInformation")]
        [TestCase("Kd 0.8 0.1 0.1\nmap_Ka ao.png", TestName = "GivenAnAmbientMap_WhenInterpreted_ThenItIsInformation")]
        public void GivenAnAmbientTheRendererComputes_WhenInterpreted_ThenItIsInformationNotLost(string statements)
        {
            var s = Interpret("newmtl a\n" + statements + "\nillum 2\n");
            Assert.That(Has(s, MtlInterpretationCodes.AmbientComputed, Severity.Info), Is.True);
            Assert.That(Has(s, MtlInterpretationCodes.AmbientLost), Is.False);
        }

        [Test]
        public void GivenAmbient_WhenInterpreted_ThenAChosenColourIsReportedLostUnlessBlenderMetalness()
        {
            Assert.That(Has(Interpret("newmtl a\nKa 0.1 0 0\nKd 0.5 0.5 0.5\nillum 2\n"), MtlInterpretationCodes.AmbientLost, Severity.Lost), Is.True, "a red ambient under a grey diffuse was chosen");
            Assert.That(Has(Interpret("newmtl a\nKa 0 0 0\nillum 2\n"), MtlInterpretationCodes.AmbientLost), Is.False, "black ambient loses nothing");
            Assert.That(Has(Interpret("newmtl a\nKa 0 0 0\nillum 2\n"), MtlInterpretationCodes.AmbientComputed), Is.False);

            var blender = Interpret(k_BlenderPython + "newmtl a\nKa 0.7 0.7 0.7\nKd 0.5 0.5 0.5\nNs 225\nillum 3\n", null, "# Blender v2.90 (sub 0) OBJ File");
            Assert.That(blender.Metalness!.ScalarOr(-1), Is.EqualTo(0.7f).Within(1e-6));
            Assert.That(Has(blender, MtlInterpretationCodes.MetallicInferred, Severity.Info), Is.True);
            Assert.That(Has(blender, MtlInterpretationCodes.AmbientLost), Is.False);
        }

        [Test]
        public void GivenColouredKsOverBlackKd_WhenInferring_ThenItIsAMetalWithBaseColourFromKs()
        {
            const string mtl = "newmtl gold\nKd 0 0 0\nKs 0.9 0.6 0.2\nNs 200\nillum 3\n";
            var s = Interpret(mtl);
            Assert.That(s.Metalness!.ScalarOr(-1), Is.EqualTo(1f));
            Assert.That(s.BaseColor!.Constant, Is.EqualTo(new[] { 0.9f, 0.6f, 0.2f }));
            Assert.That(Has(s, MtlInterpretationCodes.MetallicGuessed, Severity.Approximated), Is.True);
            Assert.That(Has(s, MtlInterpretationCodes.MetallicInferred), Is.False, "Blender's encoding is another code");

            var off = Interpret(mtl, With(SourceInterpretation.Auto, inferMetallic: false));
            Assert.That(off.Metalness, Is.Null);
            Assert.That(Interpret("newmtl grey\nKd 0.5 0.5 0.5\nKs 0.9 0.9 0.9\nillum 3\n").Metalness, Is.Null, "bright white Ks over a grey Kd is no evidence");
        }

        [Test]
        public void GivenKdAndMapKd_WhenInterpreted_ThenTheyMultiplyExceptForBlender()
        {
            var spec = Interpret("newmtl a\nKd 0.5 0.5 0.5\nmap_Kd wood.png\n");
            Assert.That(spec.BaseColor!.Texture, Is.Not.Null);
            Assert.That(spec.BaseColor.Constant, Is.EqualTo(new[] { 0.5f, 0.5f, 0.5f }));
            Assert.That(spec.BaseColor.Texture!.ColorSpace, Is.EqualTo(ColorSpace.Srgb));

            var blender = Interpret(k_Blender3 + "newmtl a\nKd 0.8 0.8 0.8\nmap_Kd wood.png\n");
            Assert.That(blender.BaseColor!.Constant, Is.Null);
            Assert.That(Has(blender, MtlInterpretationCodes.DiffuseMapReplacesColor), Is.True);
        }

        [Test]
        public void GivenWhiteKdAndAMissingMapKd_WhenInterpreted_ThenTheWhiteStaysRatherThanOctanesDefault()
        {
            var s = Interpret("newmtl white\nKd 1 1 1\nmap_Kd gone.png\n", texturesFound: false);
            Assert.That(s.BaseColor!.Texture, Is.Null);
            Assert.That(s.BaseColor.Constant, Is.EqualTo(new[] { 1f, 1f, 1f }));
            Assert.That(Has(s, MtlInterpretationCodes.MissingMapUsedConstant, Severity.Lost), Is.True);
        }

        [Test]
        public void GivenBumpMaps_WhenInterpreted_ThenHeightsGoToBumpAndNormalMapsToNormal()
        {
            var bump = Interpret("newmtl a\nbump -bm 2 height.png\n");
            Assert.That(bump.Bump!.Height, Is.EqualTo(0.002f).Within(1e-7));
            Assert.That(bump.Normal, Is.Null);

            var named = Interpret("newmtl a\nmap_Bump brick_normal.png\n");
            Assert.That(named.Normal, Is.Not.Null);
            Assert.That(named.Bump, Is.Null);
            Assert.That(Has(named, MtlInterpretationCodes.NormalMapInBumpSlot), Is.True);

            var blender = Interpret(k_Blender3 + "newmtl a\nmap_Bump -bm 0.7 tiles.png\n");
            Assert.That(blender.Normal!.Strength, Is.EqualTo(0.7f).Within(1e-6));

            var norm = Interpret("newmtl a\nnorm -bm 0.5 n.png\n");
            Assert.That(norm.Normal!.Strength, Is.EqualTo(0.5f).Within(1e-6));
            Assert.That(norm.Normal.Texture.ColorSpace, Is.EqualTo(ColorSpace.Linear));
        }

        [TestCase("map_d mask.jpg", TextureChannel.Luminance)]
        [TestCase("map_d mask.png", TextureChannel.Alpha)]
        [TestCase("map_d -imfchan r mask.png", TextureChannel.Red)]
        public void GivenAnAlphaMap_WhenInterpreted_ThenTheChannelFollowsImfchanOrTheFormat(string statement, TextureChannel channel)
        {
            var s = Interpret("newmtl a\n" + statement + "\n");
            Assert.That(s.Opacity!.Texture!.Channel, Is.EqualTo(channel));
            Assert.That(s.Opacity.Texture.ColorSpace, Is.EqualTo(ColorSpace.Linear));
        }

        [Test]
        public void GivenPbrExtension_WhenInterpreted_ThenItOverridesClassicValues()
        {
            var s = Interpret("newmtl a\nKs 1 1 1\nNs 10\nPr 0.2\nPm 0.3\nPs 0.4\nPc 0.5\nPcr 0.6\naniso 0.7\nanisor 0.8\nillum 2\n");
            Assert.That(s.Flavour, Is.EqualTo("MTL PBR"));
            Assert.That(s.SpecularRoughness!.ScalarOr(-1), Is.EqualTo(0.2f).Within(1e-6));
            Assert.That(s.Metalness!.ScalarOr(-1), Is.EqualTo(0.3f).Within(1e-6));
            Assert.That(s.SheenWeight!.ScalarOr(-1), Is.EqualTo(0.4f).Within(1e-6));
            Assert.That(s.CoatWeight!.ScalarOr(-1), Is.EqualTo(0.5f).Within(1e-6));
            Assert.That(s.CoatRoughness!.ScalarOr(-1), Is.EqualTo(0.6f).Within(1e-6));
            Assert.That(s.SpecularAnisotropy!.ScalarOr(-1), Is.EqualTo(0.7f).Within(1e-6));
            Assert.That(s.SpecularRotation!.ScalarOr(-1), Is.EqualTo(0.8f).Within(1e-6));

            var mapped = Interpret("newmtl a\nmap_Pr rough.png\nmap_Pm metal.png\n");
            Assert.That(mapped.SpecularRoughness!.Texture!.ColorSpace, Is.EqualTo(ColorSpace.Linear));
            Assert.That(mapped.Metalness!.Texture, Is.Not.Null);

            // These maps replace their constants; when the file is missing, the constant the exporter wrote is the best value left.
            var missing = Interpret("newmtl a\nPr 0.2\nmap_Pr rough.png\n", texturesFound: false);
            Assert.That(missing.SpecularRoughness!.Texture, Is.Null);
            Assert.That(missing.SpecularRoughness.ScalarOr(-1), Is.EqualTo(0.2f).Within(1e-6));
            Assert.That(Has(missing, MtlInterpretationCodes.MissingMapUsedConstant, Severity.Lost), Is.True);
        }

        [Test]
        public void GivenDisplacementDecalEmissionAndReflection_WhenInterpreted_ThenEachIsMappedOrReported()
        {
            var s = Interpret("newmtl a\nKd 0.2 0.4 0.6\nKe 1 0.5 0\nmap_Kd logo.png\ndecal logo_mask.png\ndisp height.png\nrefl -type sphere env.png\n");
            Assert.That(s.Displacement, Is.Not.Null);
            Assert.That(Has(s, MtlInterpretationCodes.DisplacementScaleAssumed), Is.True);
            Assert.That(s.BaseColor!.DecalMask, Is.Not.Null);
            Assert.That(s.EmissionColor!.Constant, Is.EqualTo(new[] { 1f, 0.5f, 0f }));
            Assert.That(Has(s, MtlInterpretationCodes.ReflectionMapLost, Severity.Info), Is.True, "Octane traces reflections itself");

            Assert.That(Has(Interpret("newmtl a\ndecal mask.png\n"), MtlInterpretationCodes.DecalWithoutMap), Is.True);
            Assert.That(Interpret("newmtl a\nKe 0 0 0\n").EmissionColor, Is.Null);
        }

        [Test]
        public void GivenAnUnusableCustomCurve_WhenInterpreted_ThenAnErrorSaysWhyAndThePhysicalCurveIsUsed()
        {
            var custom = new List<CurvePoint> { new CurvePoint(0, 1), new CurvePoint(100, 0.1), new CurvePoint(50, 0.5) };
            var s = Interpret("newmtl a\nNs 30\nillum 2\n", With(SourceInterpretation.Empirical, RoughnessCurveKind.Custom, custom: custom));
            Assert.That(Has(s, MtlInterpretationCodes.CustomCurveUnusable, Severity.Error), Is.True);
            Assert.That(s.SpecularRoughness!.ScalarOr(-1), Is.EqualTo(0.5f).Within(1e-5));
        }

        [Test]
        public void GivenNiOfOneOnAnOpaqueSurface_WhenInterpreted_ThenItIsIgnoredSoReflectionsStay()
        {
            var s = Interpret("newmtl a\nKs 0.5 0.5 0.5\nNi 1.0\nillum 2\n");
            Assert.That(s.SpecularIor, Is.Null);
            Assert.That(Has(s, MtlInterpretationCodes.IorIgnored), Is.True);
        }

        [Test]
        public void GivenAMisspelledNewmtl_WhenConverted_ThenTwoMaterialsComeOutNotOneMerged()
        {
            var library = MtlReader.Read("newmtl red\nKd 1 0 0\nnewmt1 blue\nKd 0 0 1\n", "test.mtl");
            Assert.That(library.Materials.Select(m => m.Name), Is.EqualTo(new[] { "red", "blue" }));
            var red = MtlInterpreter.Interpret(library.Materials[0], EffectiveOptions.Defaults);
            var blue = MtlInterpreter.Interpret(library.Materials[1], EffectiveOptions.Defaults);
            Assert.That(red.BaseColor!.Constant, Is.EqualTo(new[] { 1f, 0f, 0f }));
            Assert.That(blue.BaseColor!.Constant, Is.EqualTo(new[] { 0f, 0f, 1f }));
        }

        [Test]
        public void GivenPsAsAColour_WhenInterpreted_ThenAllThreeComponentsAreTheSheenColourAtWeightOne()
        {
            var s = Interpret("newmtl a\nPr 0.4\nPs 0.2 0.4 0.6\n");

            Assert.That(s.SheenColor!.Constant, Is.EqualTo(new[] { 0.2f, 0.4f, 0.6f }));
            Assert.That(s.SheenWeight!.Constant, Is.EqualTo(new[] { 1f }));
            var sheen = MaterialConverter.Octane.Building.OctaneGraphBuilder.Build(s, OctaneTarget.Universal).Material.FindPin("sheen")!.Inline!;
            Assert.That(sheen.FindAttribute("value")!.Text, Is.EqualTo("0.2 0.4 0.6"), "Universal's sheen colour keeps every component");

            var black = Interpret("newmtl a\nPr 0.4\nPs 0 0 0\n");
            Assert.That(black.SheenWeight, Is.Null, "a black sheen colour is no sheen");
            var missing = Interpret("newmtl a\nPr 0.4\nPs 0.2 0.4 0.6\nmap_Ps sheen.png\n", texturesFound: false);
            Assert.That(missing.SheenColor!.Constant, Is.EqualTo(new[] { 0.2f, 0.4f, 0.6f }), "a missing map leaves the colour");
        }

        [TestCase("newmtl a\nPr 0.4\nPm 1\nNi 1.8\n")]
        [TestCase("newmtl a\nKs 0.5 0.5 0.5\nPr 0.4\nNi 1.8\nillum 2\n")]
        [TestCase("newmtl a\nPr 0.4\nNi 1.8\nillum 1\n")]
        public void GivenNiInAPbrExtensionMaterial_WhenInterpreted_ThenItIsTheIor(string mtl)
        {
            var s = Interpret(mtl);

            Assert.That(s.Flavour, Is.EqualTo("MTL PBR"));
            Assert.That(s.SpecularIor!.Constant, Is.EqualTo(new[] { 1.8f }));
            Assert.That(s.Diagnostics.Count(d => d.Code == MtlInterpretationCodes.IorIgnored), Is.EqualTo(0));
            Assert.That(Interpret("newmtl a\nPr 0.4\nNi 0\n").Diagnostics.Count(d => d.Code == MtlInterpretationCodes.IorIgnored), Is.EqualTo(1), "reported once");
        }

        [Test]
        public void GivenTheCorpusPbrExtension_WhenInterpreted_ThenAScalarPsStaysTheSheenWeightOverWhite()
        {
            var library = MtlReader.ReadFile(SharedData.CorpusFile("tinyobjloader+tinyobjloader/models/pbr-mat-ext.mtl"));
            var s = MtlInterpreter.Interpret(library.Materials[0], EffectiveOptions.Defaults);

            Assert.That(s.SheenWeight!.ScalarOr(-1), Is.EqualTo(0.4f).Within(1e-6), "Ps 0.4, the value left when map_Ps is missing");
            Assert.That(s.SheenColor!.Constant, Is.EqualTo(new[] { 1f, 1f, 1f }));
        }
    }
}

using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Options;
using MaterialConverter.Model.Surface;
using MaterialConverter.Octane.Io;
using MaterialConverter.Octane.Validation;
using MaterialConverter.Pipeline;
using MaterialConverter.UnityYaml;
using NUnit.Framework;

namespace MaterialConverter.Tests.UnityYaml
{
    /// <summary>
    /// Every corpus .mat through the whole pipeline; golden graphs for one material per pipeline; and the glTFast triplets: the
    /// same feature authored for Built-in Standard, URP Lit and HDRP Lit must give the same SurfaceDescription.
    /// </summary>
    [TestFixture]
    public class UnityCorpusConversionTests
    {
        private static FileResult Convert(string relative, ConversionOptions? options = null)
        {
            var runner = new ConversionRunner(options ?? new ConversionOptions()) { UnityMaterials = new UnityYamlMaterialReader(UnityCorpus.ProjectOf(relative)) };
            return runner.Convert(UnityCorpus.PathOf(relative));
        }

        [TestCaseSource(typeof(UnityCorpus), nameof(UnityCorpus.Cases))]
        public void GivenACorpusMat_WhenConverted_ThenItsGraphValidatesWritesAndReadsBack(string relative)
        {
            var file = Convert(relative);

            Assert.That(file.Diagnostics.HasErrors, Is.False, string.Join("\n", file.Diagnostics));
            var material = file.Materials.Single();
            Assert.That(material.Diagnostics.Where(d => d.Severity == Severity.Error), Is.Empty, string.Join("\n", material.Diagnostics));
            var written = OcsWriter.Write(material.Build.Document);
            Assert.That(written.Succeeded, Is.True, string.Join("; ", written.Diagnostics));
            var read = OcsReader.ReadText(written.Xml!, relative);
            Assert.That(read.Diagnostics.HasErrors, Is.False);
            Assert.That(OctaneGraphValidator.Validate(read.Document, OctaneIdRule.Unique).HasErrors, Is.False);
        }

        [Test]
        public void GivenTheCorpus_WhenEveryMatIsConverted_ThenOnlyTheKeywordsTurnReflectionsOffAndEveryGlossMapScaleIsExact()
        {
            var results = UnityCorpus.Files().Select(f => (file: f, material: Convert(f).Materials.Single())).ToList();

            // UnityGLTF's Invisible.mat is URP Lit with the Standard-only _GlossyReflections 0 and no _OFF keyword: URP reflects.
            var invisible = results.Single(r => r.file.EndsWith("Invisible.mat", StringComparison.Ordinal)).material;
            Assert.That(invisible.Diagnostics.Where(d => d.Code == MaterialConverter.Interpretation.Unity.UnityInterpretationCodes.ReflectionSwitch
                || d.Code == MaterialConverter.Interpretation.Unity.UnityInterpretationCodes.ReflectionsOff), Is.Empty);
            Assert.That(results.SelectMany(r => r.material.Diagnostics).Where(d => d.Code == "UMAT104"), Is.Empty, "no scale or remap is approximated any more");
            var affine = results.Where(r => r.material.Surface.SpecularRoughness?.Offset != 0 && r.material.Surface.SpecularRoughness?.Texture != null).ToList();
            TestContext.WriteLine(affine.Count + " corpus materials take roughness from a map as offset + scale x map");
            Assert.That(affine, Is.Not.Empty);
        }

        [Test]
        public void GivenTheCorpus_WhenEveryMatIsConverted_ThenEachShaderFamilyIsRecognisedAsTheManifestSays()
        {
            var flavours = UnityCorpus.Files().Select(f => Convert(f).Materials.Single().Surface.Flavour).GroupBy(f => f).ToDictionary(g => g.Key, g => g.Count());

            // The m_Shader references of the 51 files (MANIFEST.md rows 118-188): 17 Standard, 2 Standard (Specular setup), 9 URP Lit,
            // 19 HDRP Lit, 1 URP Unlit, 1 HDRP Unlit, glTFast's custom Universal/DoubleSided shader and perception's Shader Graph.
            TestContext.WriteLine(string.Join("\n", flavours.Select(p => p.Key + ": " + p.Value)));
            Assert.That(flavours["Standard"], Is.EqualTo(17));
            Assert.That(flavours["Standard (Specular setup)"], Is.EqualTo(2));
            Assert.That(flavours["Universal Render Pipeline/Lit"], Is.EqualTo(9));
            Assert.That(flavours["HDRP/Lit"], Is.EqualTo(19));
            Assert.That(flavours["Universal Render Pipeline/Unlit"], Is.EqualTo(1));
            Assert.That(flavours["HDRP/Unlit"], Is.EqualTo(1));
            Assert.That(flavours["custom shader b7839dad95683814aa64166edc107ae2"], Is.EqualTo(1));
            Assert.That(flavours["Shader Graph bbe1e5f715b2d5d47bcef602f91dee54"], Is.EqualTo(1));
            Assert.That(flavours.Values.Sum(), Is.EqualTo(UnityCorpus.MaterialFileCount));
        }

        /// <summary>
        /// One material per pipeline: Built-in Standard and HDRP Lit with real texture files; URP Lit without (the corpus has no URP
        /// material whose images are present, MANIFEST.md "Gaps"), so its golden shows the alpha-clip path instead.
        /// </summary>
        private static readonly string[] s_Golden =
        {
            "Unity-Technologies+usd-unity-sdk/package/com.unity.formats.usd/Tests/Editor/Data/002-TextureValueScale/ColorScaleColored.mat",
            "KhronosGroup+UnityGLTF/Runtime/Scripts/Plugins/Experimental/Invisible.mat",
            "Unity-Technologies+com.unity.perception/PerceptionHDRP/Assets/DefaultAssets/Materials/DryWall_Mat.mat",
        };

        [TestCaseSource(nameof(s_Golden))]
        public void GivenOneMaterialPerPipeline_WhenConverted_ThenTheGraphMatchesItsGoldenSnapshot(string relative)
        {
            CorpusGoldens.AssertFile("unity/" + relative.Split('/')[0], options => Convert(relative, options));
        }

        // ---- the glTFast triplets ----

        private static readonly string[] s_Pipelines = { "BuiltIn", "Universal", "HighDefinition" };

        /// <summary>Features glTFast authored for at least two pipelines with the same shader family (Universal/DoubleSided is a custom shader).</summary>
        private static readonly string[] s_Features =
        {
            "BaseColorTextureCutout", "BaseColorTextureTransform", "Dielectric 1", "EmissiveTextureFactor", "NormalTexture", "OcclusionTextureStrength", "BaseColorTextureTransparent",
        };

        [TestCaseSource(nameof(s_Features))]
        public void GivenTheSameFeatureInEachPipeline_WhenConverted_ThenTheSurfacesAgree(string feature)
        {
            var surfaces = new Dictionary<string, MaterialResult>();
            foreach (var pipeline in s_Pipelines)
            {
                var relative = UnityCorpus.GltfastMaterials + pipeline + "/" + feature + ".mat";
                if (File.Exists(UnityCorpus.PathOf(relative))) surfaces[pipeline] = Convert(relative).Materials.Single();
            }
            Assert.That(surfaces.Count, Is.GreaterThanOrEqualTo(2), feature);
            var reference = surfaces.First();
            foreach (var other in surfaces.Skip(1))
            {
                var differences = Compare(reference.Value.Surface, other.Value.Surface, reference.Key == "BuiltIn" || other.Key == "BuiltIn" ? reference.Key == "BuiltIn" ? 1 : 2 : 0);
                Assert.That(differences, Is.Empty, feature + ": " + reference.Key + " vs " + other.Key);
            }
        }

        /// <summary>
        /// Channel-by-channel differences beyond 1e-4. Textures compare by file, channel, colour space, inversion and tiling.
        /// Built-in Standard's _EmissionColor is not [HDR] (Unity linearises it) while URP's and HDRP's are stored linear, so the
        /// same stored numbers mean GammaToLinear(x) for Standard: <paramref name="standardSide"/> 1 or 2 says which argument is Standard.
        /// </summary>
        private static List<string> Compare(SurfaceDescription a, SurfaceDescription b, int standardSide)
        {
            var differences = new List<string>();
            void Input(string name, SurfaceInput? x, SurfaceInput? y)
            {
                if (x == null && y == null) return;
                if (x == null || y == null) { differences.Add(name + ": " + (x?.ToString() ?? "none") + " vs " + (y?.ToString() ?? "none")); return; }
                if (!SameNumbers(x.Constant, y.Constant)) differences.Add(name + " constant: " + x + " vs " + y);
                var t = Texture(x.Texture);
                var u = Texture(y.Texture);
                if (t != u) differences.Add(name + " texture: " + t + " vs " + u);
            }
            Input("baseColor", a.BaseColor, b.BaseColor);
            Input("metalness", a.Metalness, b.Metalness);
            Input("roughness", a.SpecularRoughness, b.SpecularRoughness);
            Input("ior", a.SpecularIor, b.SpecularIor);
            Input("opacity", a.Opacity, b.Opacity);
            Input("transmission", a.TransmissionWeight, b.TransmissionWeight);
            Input("coat", a.CoatWeight, b.CoatWeight);
            if (a.OpacityCutoff != b.OpacityCutoff) differences.Add("cutoff: " + a.OpacityCutoff + " vs " + b.OpacityCutoff);
            if (a.DoubleSided != b.DoubleSided) differences.Add("doubleSided");
            if (Texture(a.Normal?.Texture) != Texture(b.Normal?.Texture) || a.Normal?.Strength != b.Normal?.Strength) differences.Add("normal");
            var ea = Emission(a);
            var eb = Emission(b);
            if (standardSide == 1 && eb != null) eb = eb.Select(v => Linear(v)).ToArray();
            if (standardSide == 2 && ea != null) ea = ea.Select(v => Linear(v)).ToArray();
            if (!SameNumbers(ea, eb)) differences.Add("emission: " + string.Join(" ", ea ?? new float[0]) + " vs " + string.Join(" ", eb ?? new float[0]));
            if (Texture(a.EmissionColor?.Texture) != Texture(b.EmissionColor?.Texture)) differences.Add("emission texture");
            return differences;
        }

        private static float Linear(float v) => (float)(v <= 0.04045 ? v / 12.92 : v < 1 ? Math.Pow((v + 0.055) / 1.055, 2.4) : Math.Pow(v, 2.2));

        /// <summary>Emission colour x strength per channel, the light actually emitted.</summary>
        private static float[]? Emission(SurfaceDescription s)
        {
            if (s.EmissionColor?.Constant == null) return null;
            var strength = s.EmissionStrength?.ScalarOr(1) ?? 1;
            return s.EmissionColor.Constant.Select(c => c * strength).ToArray();
        }

        private static string Texture(TextureReference? t)
            => t == null ? "none" : Path.GetFileName(t.Path) + "[" + t.Channel + "," + t.ColorSpace + (t.Invert ? ",inverted" : "") + "] "
               + t.Transform.ScaleU + "x" + t.Transform.ScaleV + "+" + t.Transform.OffsetU + "," + t.Transform.OffsetV + " " + t.WrapU + "/" + t.WrapV;

        private static bool SameNumbers(float[]? x, float[]? y)
        {
            if (x == null || y == null) return x == null && y == null;
            if (x.Length != y.Length) return false;
            for (var i = 0; i < x.Length; i++)
                if (Math.Abs(x[i] - y[i]) > 1e-4f * Math.Max(1, Math.Abs(x[i]))) return false;
            return true;
        }
    }
}

using System;
using System.Collections.Generic;
using System.Linq;
using MaterialConverter.Interpretation.Fbx;
using MaterialConverter.Model;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.IO;
using MaterialConverter.Model.Options;
using MaterialConverter.Model.Source;
using MaterialConverter.Model.Surface;
using MaterialConverter.Readers.Fbx;
using MaterialConverter.Model.Textures;
using MaterialConverter.Octane.Graph;
using MaterialConverter.Pipeline;
using MaterialConverter.Preview;
using MaterialConverter.Tests.Fbx;
using NUnit.Framework;

namespace MaterialConverter.Tests.Preview
{
    /// <summary>What the FBX source side reads from each flavour's own properties, and how the corpus compares with its conversion.</summary>
    [TestFixture]
    public class FbxSourceAppearanceTests
    {
        private const string Maya = "Autodesk Maya 2023";
        private const string Max = "Autodesk 3ds Max 2020";

        private static readonly FbxSourceAppearance s_Reader = new FbxSourceAppearance();

        private static SourceMaterial Material(string? exporter, params (string Name, SourceValue Value)[] properties)
        {
            var m = new SourceMaterial("m", "fbx", SourceLocation.None) { Exporter = exporter };
            foreach (var (name, value) in properties) m.Properties.Add(new SourceProperty(name, value, SourceLocation.None));
            return m;
        }

        private static (string, SourceValue) P(string name, params double[] numbers) => (name, SourceValue.Of(numbers));

        private static (string, SourceValue) T(string name, string text) => (name, SourceValue.Of(text));

        private static SourceTexture Map(SourceMaterial m, string slot, string path)
        {
            var t = new SourceTexture(slot, path, SourceLocation.None) { ResolvedPath = "/tex/" + path };
            m.Textures.Add(t);
            return t;
        }

        private static Swatch Render(SourceMaterial m) => SourceSwatchRenderer.Default.Render(m, new MemoryTextureSource())!;

        private static double MaxLuminance(Swatch swatch)
        {
            var max = 0.0;
            for (var i = 0; i < swatch.Coverage.Length; i++)
                if (swatch.Coverage[i]) max = Math.Max(max, PreviewTestSupport.Luminance(new[] { swatch.Linear[i * 3], swatch.Linear[i * 3 + 1], swatch.Linear[i * 3 + 2] }));
            return max;
        }

        [Test]
        public void GivenAPhong_ThenTheSourceSwatchIsBlinnPhongWithAHighlight_AndALambertHasNone()
        {
            var phong = Material(Maya, T("ShadingModel", "phong"), P("DiffuseColor", 0.3, 0.3, 0.3), P("SpecularColor", 1, 1, 1), P("ShininessExponent", 60));
            var lambert = Material(Maya, T("ShadingModel", "lambert"), P("DiffuseColor", 0.3, 0.3, 0.3), P("SpecularColor", 1, 1, 1), P("ShininessExponent", 60));
            var a = s_Reader.Read(phong)!;
            var b = s_Reader.Read(lambert)!;
            Assert.That(a.Phong!.Illum, Is.EqualTo(2));
            Assert.That(a.Phong.Exponent!.ScalarOr(0), Is.EqualTo(60));
            Assert.That(b.Phong!.Illum, Is.EqualTo(1));
            Assert.That(b.Phong.Specular, Is.Null);
            var phongSwatch = Render(phong);
            Assert.That(phongSwatch.Model, Is.EqualTo("Blinn-Phong (FBX Phong)"));
            Assert.That(Render(lambert).Model, Is.EqualTo("Blinn-Phong (FBX Lambert)"));
            Assert.That(MaxLuminance(phongSwatch), Is.GreaterThan(MaxLuminance(Render(lambert)) + 0.3), "the Phong highlight");
        }

        [Test]
        public void GivenFactors_ThenTheyMultiplyTheirColours_AndAColourMapReplacesOnlyTheColour()
        {
            var m = Material(Maya, T("ShadingModel", "phong"), P("DiffuseColor", 0.5, 0.4, 0.2), P("DiffuseFactor", 0.5),
                P("SpecularColor", 0.2, 0.2, 0.2), P("SpecularFactor", 2), P("EmissiveColor", 1, 0.5, 0), P("EmissiveFactor", 0.5));
            var phong = s_Reader.Read(m)!.Phong!;
            Assert.That(phong.Diffuse!.Constant, Is.EqualTo(new[] { 0.25f, 0.2f, 0.1f }));
            Assert.That(phong.Specular!.Constant![0], Is.EqualTo(0.4f).Within(1e-6));
            Assert.That(phong.Emission!.Constant, Is.EqualTo(new[] { 0.5f, 0.25f, 0f }));
            Map(m, "DiffuseColor", "albedo.png");
            var mapped = s_Reader.Read(m)!.Phong!;
            Assert.That(mapped.Diffuse!.Texture, Is.Not.Null);
            Assert.That(mapped.Diffuse.Constant, Is.EqualTo(new[] { 0.5f, 0.5f, 0.5f }), "the map replaces DiffuseColor; DiffuseFactor still scales it");
            m.Textures[0].ResolvedPath = null;
            var missing = s_Reader.Read(m)!.Phong!;
            Assert.That(missing.Diffuse!.Constant, Is.Null, "a missing map is left to the shader's default, as the converter's replaced maps are");
        }

        [Test]
        public void GivenTransparency_ThenOpacityIsTheStatedOne_ElseOneMinusColourTimesFactor()
        {
            Assert.That(s_Reader.Read(Material(Maya, T("ShadingModel", "phong"), P("TransparentColor", 0.4, 0.4, 0.4), P("TransparencyFactor", 1)))!.Phong!.Dissolve!.ScalarOr(1),
                Is.EqualTo(0.6f).Within(1e-6), "Maya: the colour with factor 1");
            Assert.That(s_Reader.Read(Material(Max, T("ShadingModel", "phong"), P("TransparentColor", 1, 1, 1), P("TransparencyFactor", 0.3)))!.Phong!.Dissolve!.ScalarOr(1),
                Is.EqualTo(0.7f).Within(1e-6), "3ds Max: white with the amount in the factor");
            Assert.That(s_Reader.Read(Material(Maya, T("ShadingModel", "phong"), P("TransparentColor", 0, 0, 0), P("TransparencyFactor", 1)))!.Phong!.Dissolve,
                Is.Null, "Maya's default black transparency is opaque");
            Assert.That(s_Reader.Read(Material(Maya, T("ShadingModel", "phong"), P("TransparentColor", 0.4, 0.4, 0.4), P("TransparencyFactor", 1), P("Opacity", 0.25)))!.Phong!.Dissolve!.ScalarOr(1),
                Is.EqualTo(0.25f), "the exporter's own Opacity wins");

            var templated = Material(Maya, T("ShadingModel", "phong"), P("TransparentColor", 0.5, 0.5, 0.5), P("TransparencyFactor", 1));
            templated.Properties.Add(new SourceProperty("Opacity", SourceValue.Of(1.0), SourceLocation.None) { IsDefault = true });
            Assert.That(s_Reader.Read(templated)!.Phong!.Dissolve!.ScalarOr(1), Is.EqualTo(0.5f).Within(1e-6), "a template Opacity is not the material's");

            var mayaMap = Material(Maya, T("ShadingModel", "phong"));
            Map(mayaMap, "TransparentColor", "clear.png");
            Assert.That(s_Reader.Read(mayaMap)!.Phong!.Dissolve!.Texture!.Invert, Is.True, "Maya's transparency map is white = clear");
            var maxMap = Material(Max, T("ShadingModel", "phong"));
            Map(maxMap, "TransparentColor", "opacity.png");
            Assert.That(s_Reader.Read(maxMap)!.Phong!.Dissolve!.Texture!.Invert, Is.False, "3ds Max writes an opacity map there");
        }

        [Test]
        public void GivenBumpAndNormalMaps_ThenBumpIsAHeightMapAndNormalMapATangentNormal()
        {
            var m = Material(Maya, T("ShadingModel", "phong"), P("BumpFactor", 0.5));
            Map(m, "Bump", "height.png");
            Map(m, "NormalMap", "normal.png");
            var phong = s_Reader.Read(m)!.Phong!;
            Assert.That(phong.Bump!.Height, Is.EqualTo(0.0005f).Within(1e-9));
            Assert.That(phong.Normal!.Strength, Is.EqualTo(0.5f));
            Assert.That(phong.Normal.Convention, Is.EqualTo(NormalConvention.OpenGl));
        }

        [Test]
        public void GivenAStandardSurface_ThenItIsDrawnWithTheStandardSurfaceModel()
        {
            var m = Material(Maya, P("Maya|TypeId", 1398031443), P("Maya|base", 0.5), P("Maya|baseColor", 1, 0, 0), P("Maya|specularRoughness", 0.4),
                P("Maya|metalness", 0.25), P("Maya|specularIOR", 0.5), P("Maya|opacity", 0.5, 0.5, 0.5));
            var appearance = s_Reader.Read(m)!;
            Assert.That(appearance.PbrModel, Is.SameAs(FbxSourceAppearance.StandardSurface));
            var s = appearance.Pbr!;
            Assert.That(s.BaseWeight!.ScalarOr(0), Is.EqualTo(0.5f));
            Assert.That(s.BaseColor!.Constant, Is.EqualTo(new[] { 1f, 0f, 0f }));
            Assert.That(s.SpecularRoughness!.ScalarOr(0), Is.EqualTo(0.4f));
            Assert.That(s.Metalness!.ScalarOr(0), Is.EqualTo(0.25f));
            Assert.That(s.SpecularIor!.ScalarOr(0), Is.EqualTo(2f), "Fresnel of IOR 0.5 is that of 2");
            Assert.That(s.Opacity!.ScalarOr(1), Is.EqualTo(0.5f));
            Assert.That(s.CoatWeight, Is.Null, "coat 0 is no coat");
            Assert.That(Render(m).Model, Is.EqualTo(FbxSourceAppearance.StandardSurface.Name));
        }

        [Test]
        public void GivenAStandardSurfaceMap_ThenItReplacesTheValue()
        {
            var m = Material(Maya, P("Maya|TypeId", 1138001), P("Maya|baseColor", 1, 0, 0));
            Map(m, "Maya|baseColor", "albedo.png");
            var s = s_Reader.Read(m)!.Pbr!;
            Assert.That(s.BaseColor!.Constant, Is.Null);
            Assert.That(s.BaseColor.Texture!.ColorSpace, Is.EqualTo(ColorSpace.Srgb));
        }

        [Test]
        public void GivenAStingrayMaterial_ThenItUsesItsSwitchesAndItsOwnModel()
        {
            var m = Material(Maya, T("Implementation|RenderAPI", "SFX_PBS_SHADER"), P("Maya|base_color", 0.2, 0.4, 0.6), P("Maya|roughness", 0.7),
                P("Maya|use_color_map", 0), P("Maya|use_roughness_map", 1), P("Maya|uv_scale", 2, 2), P("Maya|mask_threshold", 0.5));
            Map(m, "Maya|TEX_color_map", "color.png");
            Map(m, "Maya|TEX_roughness_map", "rough.png");
            var appearance = s_Reader.Read(m)!;
            Assert.That(appearance.PbrModel, Is.SameAs(FbxSourceAppearance.Stingray));
            Assert.That(appearance.Pbr!.BaseColor!.Constant, Is.EqualTo(new[] { 0.2f, 0.4f, 0.6f }), "use_color_map is off");
            Assert.That(appearance.Pbr.SpecularRoughness!.Texture!.Transform.ScaleU, Is.EqualTo(2f), "Stingray's own tiling");
            Assert.That(appearance.Pbr.OpacityCutoff, Is.EqualTo(0.5f));
        }

        [Test]
        public void GivenAPhysicalMaterialWithInvertedRoughness_ThenItIsAGlossiness()
        {
            var m = Material(Max, P("3dsMax|ClassIDa", 1030429932), P("3dsMax|ClassIDb", -559038463),
                P("3dsMax|Parameters|roughness", 0.2), P("3dsMax|Parameters|roughness_inv", 1), P("3dsMax|Parameters|base_color", 0.1, 0.2, 0.3, 1));
            var appearance = s_Reader.Read(m)!;
            Assert.That(appearance.PbrModel, Is.SameAs(FbxSourceAppearance.StandardSurface));
            Assert.That(appearance.Pbr!.SpecularRoughness!.ScalarOr(0), Is.EqualTo(0.8f).Within(1e-6));
            Assert.That(appearance.Pbr.BaseColor!.Constant, Is.EqualTo(new[] { 0.1f, 0.2f, 0.3f }), "the alpha of a ColorAndAlpha is not a channel");
        }

        [Test]
        public void GivenAGltfMaterial_ThenFactorsMultiplyMaps_AndTheGltfModelDrawsIt()
        {
            var m = Material(Max, P("3dsMax|ClassIDa", 943849874), P("3dsMax|ClassIDb", 1174294043), P("3dsMax|main|baseColor", 0.5, 0.5, 0.5, 0.5));
            Map(m, "3dsMax|main|baseColorMap", "albedo.png");
            var appearance = s_Reader.Read(m)!;
            Assert.That(appearance.PbrModel, Is.SameAs(PbrShadingModel.Gltf));
            Assert.That(appearance.Pbr!.BaseColor!.Constant, Is.EqualTo(new[] { 0.5f, 0.5f, 0.5f }));
            Assert.That(appearance.Pbr.BaseColor.Texture, Is.Not.Null);
            Assert.That(appearance.Pbr.Opacity!.ScalarOr(1), Is.EqualTo(0.5f));
        }

        [Test]
        public void GivenASpecGlossPbrMaterial_ThenTheSpecularColourIsTheF0()
        {
            var m = Material(Max, P("3dsMax|main|Specular", 0.25, 0.25, 0.25), P("3dsMax|main|glossiness", 0.9), P("3dsMax|main|baseColor", 0.1, 0.1, 0.1));
            var s = s_Reader.Read(m)!.Pbr!;
            Assert.That(s.SpecularIor!.ScalarOr(0), Is.EqualTo(3f).Within(1e-5), "F0 0.25 is IOR 3");
            Assert.That(s.SpecularRoughness!.ScalarOr(0), Is.EqualTo(0.1f).Within(1e-6));
        }

        [Test]
        public void GivenABlenderPhong_ThenItIsBlendersPrincipledReading()
        {
            var m = Material("Blender (stable FBX IO) - 4.0.2 - 5.8.13", T("ShadingModel", "phong"), P("DiffuseColor", 0.8, 0.1, 0.1), P("DiffuseFactor", 0.5),
                P("Shininess", 25), P("SpecularFactor", 0.25), P("ReflectionFactor", 1), P("TransparencyFactor", 0.25));
            var appearance = s_Reader.Read(m)!;
            Assert.That(appearance.PbrModel, Is.SameAs(PbrShadingModel.Principled));
            var s = appearance.Pbr!;
            Assert.That(s.BaseColor!.Constant, Is.EqualTo(new[] { 0.8f, 0.1f, 0.1f }), "Blender's importer does not apply DiffuseFactor");
            Assert.That(s.SpecularRoughness!.ScalarOr(0), Is.EqualTo(0.5f).Within(1e-6), "1 - sqrt(25) / 10");
            Assert.That(s.SpecularWeight!.ScalarOr(0), Is.EqualTo(1f), "Principled specular 0.5");
            Assert.That(s.Metalness!.ScalarOr(0), Is.EqualTo(1f));
            Assert.That(s.Opacity!.ScalarOr(1), Is.EqualTo(0.75f));
        }

        [Test]
        public void GivenJunkValues_ThenEveryFlavourFallsBackToItsDefaultsAndDrawsFinitePixels()
        {
            var junk = new[] { SourceValue.Of(double.NaN), SourceValue.Of("text"), SourceValue.Of(double.PositiveInfinity, 1, 2), SourceValue.Of(new double[0]), SourceValue.Of(-1e30) };
            var identities = new[]
            {
                new[] { T("ShadingModel", "phong") }, new[] { T("ShadingModel", "lambert") }, new[] { T("ShadingModel", "weird") },
                new[] { P("Maya|TypeId", 1398031443) }, new[] { P("Maya|TypeId", 1166017) }, new[] { P("3dsMax|ClassIDa", 1030429932), P("3dsMax|ClassIDb", -559038463) },
                new[] { P("3dsMax|ClassIDa", -246079949), P("3dsMax|ClassIDb", 939201335) }, new[] { P("3dsMax|ClassIDa", 943849874), P("3dsMax|ClassIDb", 1174294043) },
                new[] { P("3dsMax|ClassIDa", -804315648), P("3dsMax|ClassIDb", -1099438848) },
            };
            var names = new[] { "DiffuseColor", "DiffuseFactor", "SpecularColor", "ShininessExponent", "Shininess", "Opacity", "TransparencyFactor", "TransparentColor", "EmissiveColor", "BumpFactor",
                "Maya|baseColor", "Maya|base", "Maya|specularIOR", "Maya|opacity", "Maya|base_color", "Maya|roughness", "Maya|uv_scale", "Maya|uv_offset",
                "3dsMax|Parameters|base_color", "3dsMax|Parameters|roughness", "3dsMax|Parameters|trans_ior", "3dsMax|Parameters|emission", "3dsMax|Parameters|geometry_opacity",
                "3dsMax|main|baseColor", "3dsMax|main|roughness", "3dsMax|main|metalness", "3dsMax|main|useGlossiness" };
            foreach (var exporter in new[] { null, Maya, "Blender (stable FBX IO) - 4.0.2 - 5.8.13" })
            foreach (var identity in identities)
            foreach (var value in junk)
            {
                var m = Material(exporter, identity);
                foreach (var name in names) m.Properties.Add(new SourceProperty(name, value, SourceLocation.None));
                var t = Map(m, "DiffuseColor", "a.png");
                t.UvScale = new[] { 0.0, double.NaN, 1 };
                t.UvRotation = double.NaN;
                var swatch = Render(m);
                Assert.That(swatch.Linear.All(float.IsFinite), Is.True, identity[0].Item1 + " with " + value + " from " + exporter);
            }
        }

        [Test]
        public void GivenAnotherFormat_ThenTheFbxReaderDeclines_AndTheDefaultRendererKnowsFbx()
        {
            Assert.That(s_Reader.Read(new SourceMaterial("m", "mtl", SourceLocation.None)), Is.Null);
            Assert.That(SourceSwatchRenderer.Default.Describe(new SourceMaterial("m", "fbx", SourceLocation.None)), Is.Not.Null);
        }

        private static List<(string File, MaterialResult Result)> PreviewCorpus(EffectiveOptions options, Func<string, bool>? file = null)
        {
            var results = new List<(string, MaterialResult)>();
            var textures = new CachingTextureSource(new MemoryTextureSource());
            var resolver = new TextureResolver(PhysicalFileSystem.Instance, TextureResolverOptions.NearbyOnly());
            foreach (var relative in FbxCorpus.All().Where(f => file == null || file(f)))
            {
                // As the conversion runner does: present files become undecodable placeholders here, alike on both sides.
                foreach (var material in FbxCorpus.Read(relative, new FbxReaderOptions { ResolveTexture = resolver.Resolve }).Materials)
                {
                    var result = MaterialConversion.Convert(material, options, FbxInterpreter.Interpret);
                    result.AddPreview(textures, new PreviewSettings());
                    results.Add((relative, result));
                }
            }
            return results;
        }

        [Test]
        public void GivenTheFbxCorpus_ThenEveryMaterialHasASourceSwatchAndAFiniteDifference()
        {
            var results = PreviewCorpus(EffectiveOptions.Defaults);
            Assert.That(results, Is.Not.Empty);
            TestContext.WriteLine("mean dE  p95 dE  review  source model -> converted model  material  (file)");
            foreach (var (file, result) in results.OrderByDescending(r => r.Result.Preview!.Difference?.Mean ?? double.MaxValue))
            {
                var preview = result.Preview!;
                Assert.That(preview.Source, Is.Not.Null, result.Source.Name + " in " + file);
                Assert.That(result.Diagnostics.Any(d => d.Code == PreviewCodes.SourceNotPreviewed), Is.False);
                var difference = preview.Difference!;
                Assert.That(double.IsFinite(difference.Mean) && double.IsFinite(difference.Max), Is.True, result.Source.Name + " in " + file);
                TestContext.WriteLine(difference.Mean.ToString("0.00").PadLeft(7) + " " + difference.P95.ToString("0.00").PadLeft(7) + "  " + (preview.ReviewSuggested ? "yes   " : "no    ")
                    + preview.Source!.Model + " -> " + preview.Converted.Model + "  '" + result.Source.Name + "'  (" + file + ")");
            }
        }

        private static bool EmitsWithoutWeight(OctaneNode material)
            => material.FindPin("emission")?.Source != null
            && !(material.FindPin("emissionWeight")?.Source?.FindAttribute("value") is OctaneAttribute weight && weight.TryGetFloats(out var w) && w[0] > 0);

        /// <summary>
        /// A Standard Surface converted to Octane's Standard surface is the same model on both sides, so what is left is the
        /// interpretation: only the lobes neither side draws alike (subsurface, thin film, transmission) should differ.
        /// </summary>
        [Test]
        public void GivenAStandardSurfaceConvertedToOctaneStandardSurface_ThenTheSwatchesNearlyAgree()
        {
            var options = EffectiveOptions.Defaults.With(new MaterialOverrides { Target = OctaneTarget.StandardSurface });
            var results = PreviewCorpus(options, f => f.EndsWith("maya_arnold_textures_7500_binary.fbx", StringComparison.Ordinal) || f.EndsWith("maya_material_chart_7700_binary.fbx", StringComparison.Ordinal));
            var standard = results.Where(r => r.Result.Preview!.Source!.Model == FbxSourceAppearance.StandardSurface.Name).ToList();
            Assert.That(standard, Is.Not.Empty);
            foreach (var (file, result) in standard)
            {
                var mean = result.Preview!.Difference!.Mean;
                TestContext.WriteLine(mean.ToString("0.00") + "  '" + result.Source.Name + "' (" + file + ") -> " + result.Preview.Converted.Model);
                // The converted swatch is what the graph says: Standard surface emits only with emissionWeight set
                // (octane-conventions.md), so a graph that links an emission node without it must show the lost glow.
                if (EmitsWithoutWeight(result.Build.Material))
                    Assert.That(mean, Is.GreaterThan(result.Preview.Threshold), result.Source.Name + " in " + file + ": no emissionWeight, no glow");
                else
                    Assert.That(mean, Is.LessThan(2), result.Source.Name + " in " + file);
            }
        }
    }
}

using System;
using System.Linq;
using MaterialConverter.Interpretation;
using MaterialConverter.Interpretation.Unity;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Options;
using MaterialConverter.Model.Source;
using MaterialConverter.Model.Surface;
using MaterialConverter.Octane.Building;
using MaterialConverter.Readers.UnityMaterial;
using NUnit.Framework;

namespace MaterialConverter.Tests.Unity
{
    /// <summary>
    /// One test per Unity shader property the converter reads (issue 5's list), each asserting the value it becomes. Colours are
    /// stored in gamma except [HDR] ones; the expected linear values use the sRGB curve (UnityCG.cginc GammaToLinearSpaceExact).
    /// </summary>
    [TestFixture]
    public class UnityInterpreterTests
    {
        private const string Standard = "Standard";
        private const string Specular = "Standard (Specular setup)";
        private const string Urp = "Universal Render Pipeline/Lit";
        private const string Hdrp = "HDRP/Lit";

        private static float Linear(double v) => (float)(v <= 0.04045 ? v / 12.92 : v < 1 ? Math.Pow((v + 0.055) / 1.055, 2.4) : Math.Pow(v, 2.2));

        private static void Close(float[]? actual, params float[] expected)
        {
            Assert.That(actual, Is.Not.Null);
            Assert.That(actual!.Length, Is.EqualTo(expected.Length));
            for (var i = 0; i < expected.Length; i++) Assert.That(actual[i], Is.EqualTo(expected[i]).Within(1e-4f), "component " + i);
        }

        private static Diagnostic One(SurfaceDescription s, string code)
        {
            var all = s.Diagnostics.Where(d => d.Code == code).ToList();
            Assert.That(all, Has.Count.EqualTo(1), string.Join("\n", s.Diagnostics));
            return all[0];
        }

        private static string File(SurfaceInput? input) => input?.Texture == null ? "" : File(input.Texture);

        private static string File(TextureReference texture) => System.IO.Path.GetFileName(texture.Path);

        // ---- Standard ----

        [Test]
        public void Standard_ColorTimesMainTex_IsTheLinearisedColourTimesAnSrgbMap()
        {
            var s = new SnapshotBuilder(Standard).C("_Color", 0.5, 1, 0.2).T("_MainTex", "albedo.png").Interpret();

            Close(s.BaseColor!.Constant, Linear(0.5), 1, Linear(0.2));
            Assert.That(File(s.BaseColor), Is.EqualTo("albedo.png"));
            Assert.That(s.BaseColor.Texture!.ColorSpace, Is.EqualTo(ColorSpace.Srgb));
            Assert.That(s.Flavour, Is.EqualTo("Standard"));
        }

        [TestCase(0.0, 0f)]
        [TestCase(1.0, 1f)]
        [TestCase(0.5, 0.21404f)]
        public void Standard_Metallic_IsLinearisedBecauseStandardDeclaresItGamma(double metallic, float expected)
        {
            var s = new SnapshotBuilder(Standard).F("_Metallic", metallic).Interpret();

            Assert.That(s.Metalness!.Constant![0], Is.EqualTo(expected).Within(1e-4f));
            Assert.That(s.Diagnostics.Any(d => d.Code == UnityInterpretationCodes.GammaMetallic), Is.EqualTo(metallic == 0.5));
        }

        [Test]
        public void Standard_WithoutAColourProperty_WritesTheShadersWhiteExplicitly_AlsoBesideAMap()
        {
            // Octane's albedo default is 0.7: leaving white implicit would darken the material, or a map whose file is missing.
            var plain = new SnapshotBuilder(Standard).Interpret();
            Assert.That(plain.BaseColor!.Constant, Is.EqualTo(new[] { 1f, 1f, 1f }));
            var mapped = new SnapshotBuilder(Standard).T("_MainTex", "albedo.png").Interpret();
            Assert.That(mapped.BaseColor!.Constant, Is.EqualTo(new[] { 1f, 1f, 1f }));
            Assert.That(File(mapped.BaseColor), Is.EqualTo("albedo.png"));
        }

        [Test]
        public void Standard_Glossiness_GivesRoughnessOneMinusIt()
        {
            var s = new SnapshotBuilder(Standard).F("_Glossiness", 0.7).Interpret();

            Assert.That(s.SpecularRoughness!.Constant![0], Is.EqualTo(0.3f).Within(1e-6f));
            Assert.That(s.SpecularRoughness.Origin.Source, Is.EqualTo("1 - _Glossiness"));
        }

        [Test]
        public void Standard_MetallicGlossMap_IsMetalInRedAndInvertedSmoothnessInAlpha()
        {
            var s = new SnapshotBuilder(Standard).F("_Metallic", 0.3).F("_GlossMapScale", 1).T("_MetallicGlossMap", "mg.png").K("_METALLICGLOSSMAP").Interpret();

            Assert.That(s.Metalness!.Texture!.Channel, Is.EqualTo(TextureChannel.Red));
            Assert.That(s.Metalness.Constant, Is.EqualTo(new[] { 1f }), "_Metallic is ignored once the map is used; a missing map is Unity's white default");
            Assert.That(s.SpecularRoughness!.Texture!.Channel, Is.EqualTo(TextureChannel.Alpha));
            Assert.That(s.SpecularRoughness.Offset, Is.EqualTo(1f), "roughness = 1 - a");
            Assert.That(s.SpecularRoughness.Constant, Is.EqualTo(new[] { -1f }));
            Assert.That(File(s.SpecularRoughness), Is.EqualTo("mg.png"));
        }

        [Test]
        public void Standard_GlossMapScale_BelowOneIsExactlyOneMinusScaleTimesAlphaAndZeroIsFullyRough()
        {
            var half = new SnapshotBuilder(Standard).F("_GlossMapScale", 0.5).T("_MetallicGlossMap", "mg.png").K("_METALLICGLOSSMAP").Interpret();
            var zero = new SnapshotBuilder(Standard).F("_GlossMapScale", 0).T("_MetallicGlossMap", "mg.png").K("_METALLICGLOSSMAP").Interpret();

            Assert.That(half.SpecularRoughness!.Offset, Is.EqualTo(1f));
            Assert.That(half.SpecularRoughness.Constant, Is.EqualTo(new[] { -0.5f }), "roughness = 1 - 0.5 a");
            Assert.That(half.SpecularRoughness.Note, Does.Contain("exact"), "the surface description says it is exact");
            Assert.That(half.Diagnostics.Where(d => d.Code == "UMAT104"), Is.Empty, "no longer approximated");
            var range = MaterialConverter.Octane.Building.OctaneGraphBuilder.Build(half, MaterialConverter.Model.Options.OctaneTarget.Universal).Material.FindPin("roughness")!.Target!;
            Assert.That(range.Type, Is.EqualTo(MaterialConverter.Octane.Catalogue.OctaneNodeTypes.Range));
            Assert.That(zero.SpecularRoughness!.Constant, Is.EqualTo(new[] { 1f }));
            Assert.That(zero.SpecularRoughness.Texture, Is.Null);
        }

        [Test]
        public void Standard_SmoothnessTextureChannelAlbedoAlpha_TakesSmoothnessFromTheMainTexAlpha()
        {
            var s = new SnapshotBuilder(Standard).F("_SmoothnessTextureChannel", 1).F("_GlossMapScale", 1).T("_MainTex", "albedo.png")
                .K("_SMOOTHNESS_TEXTURE_ALBEDO_CHANNEL_A").Interpret();

            Assert.That(File(s.SpecularRoughness), Is.EqualTo("albedo.png"));
            Assert.That(s.SpecularRoughness!.Texture!.Channel, Is.EqualTo(TextureChannel.Alpha));
            Assert.That(s.SpecularRoughness.Offset, Is.EqualTo(1f), "1 - a");
        }

        [Test]
        public void Standard_MetallicGlossMapWithoutItsKeyword_IsNotUsedAsUnityDoesNotSampleIt()
        {
            var s = new SnapshotBuilder(Standard).F("_Metallic", 1).T("_MetallicGlossMap", "mg.png").Interpret();

            Assert.That(s.Metalness!.Constant, Is.EqualTo(new[] { 1f }));
            StringAssert.Contains("_METALLICGLOSSMAP", One(s, UnityInterpretationCodes.KeywordOff).Message);
        }

        [Test]
        public void Standard_BumpMapAndBumpScale_AreATangentNormalWithThatStrength()
        {
            var s = new SnapshotBuilder(Standard).F("_BumpScale", 1.1).T("_BumpMap", "n.png").K("_NORMALMAP").Interpret();

            Assert.That(s.Normal!.Strength, Is.EqualTo(1.1f).Within(1e-6f));
            Assert.That(s.Normal.Convention, Is.EqualTo(NormalConvention.OpenGl));
            Assert.That(s.Normal.Texture.ColorSpace, Is.EqualTo(ColorSpace.Linear));
        }

        [Test]
        public void Standard_ParallaxMap_IsABumpOfParallaxHeightAloneAndLostBesideANormalMap()
        {
            var alone = new SnapshotBuilder(Standard).F("_Parallax", 0.03).T("_ParallaxMap", "h.png").K("_PARALLAXMAP").Interpret();
            var withNormal = new SnapshotBuilder(Standard).T("_ParallaxMap", "h.png").T("_BumpMap", "n.png").K("_PARALLAXMAP", "_NORMALMAP").Interpret();

            Assert.That(alone.Bump!.Height, Is.EqualTo(0.03f).Within(1e-6f));
            Assert.That(alone.Bump.Texture.Channel, Is.EqualTo(TextureChannel.Green));
            Assert.That(One(alone, UnityInterpretationCodes.Parallax).Severity, Is.EqualTo(Severity.Approximated));
            Assert.That(withNormal.Bump, Is.Null);
            Assert.That(One(withNormal, UnityInterpretationCodes.ParallaxUnused).Severity, Is.EqualTo(Severity.Lost));
        }

        [Test]
        public void Standard_OcclusionMap_IsInformationWithItsStrength()
        {
            var s = new SnapshotBuilder(Standard).F("_OcclusionStrength", 0.23).T("_OcclusionMap", "ao.png").Interpret();

            var occlusion = One(s, UnityInterpretationCodes.OcclusionLost);
            Assert.That(occlusion.Severity, Is.EqualTo(Severity.Info), "Octane computes occlusion");
            StringAssert.Contains("_OcclusionStrength 0.23", occlusion.Message);
        }

        [Test]
        public void Standard_EmissionColorAndMap_AreLinearisedAndSplitIntoColourAndStrength()
        {
            var s = new SnapshotBuilder(Standard).C("_EmissionColor", 2, 1, 0).T("_EmissionMap", "e.png").K("_EMISSION").Interpret();

            var peak = Linear(2);
            Close(s.EmissionColor!.Constant, 1, 1 / peak, 0);
            Assert.That(s.EmissionStrength!.Constant![0], Is.EqualTo(peak).Within(1e-3f), "Standard's _EmissionColor is not [HDR]: gamma-stored");
            Assert.That(File(s.EmissionColor), Is.EqualTo("e.png"));
        }

        [Test]
        public void Standard_EmissionWithoutItsKeyword_DoesNotEmit()
        {
            var s = new SnapshotBuilder(Standard).C("_EmissionColor", 1, 1, 1).Interpret();

            Assert.That(s.EmissionColor, Is.Null);
            One(s, UnityInterpretationCodes.KeywordOff);
        }

        [Test]
        public void Standard_DetailAlbedoAndNormalMaps_AreLostWithTheReason()
        {
            var s = new SnapshotBuilder(Standard).T("_DetailAlbedoMap", "d.png").T("_DetailNormalMap", "dn.png").K("_DETAIL_MULX2").Interpret();

            Assert.That(s.Diagnostics.Count(d => d.Code == UnityInterpretationCodes.DetailLost && d.Severity == Severity.Lost), Is.EqualTo(2));
        }

        [TestCase("_ALPHATEST_ON", 0.6f, false)]
        [TestCase("_ALPHABLEND_ON", null, false)]
        [TestCase("_ALPHAPREMULTIPLY_ON", null, true)]
        public void Standard_ModeAndCutoff_FollowTheAlphaKeyword(string keyword, float? cutoff, bool approximated)
        {
            var s = new SnapshotBuilder(Standard).C("_Color", 1, 1, 1, 0.4).F("_Cutoff", 0.6).F("_Mode", 1).T("_MainTex", "a.png").K(keyword).Interpret();

            Assert.That(s.Opacity!.Constant, Is.EqualTo(new[] { 0.4f }));
            Assert.That(s.Opacity.Texture!.Channel, Is.EqualTo(TextureChannel.Alpha));
            Assert.That(s.OpacityCutoff, Is.EqualTo(cutoff));
            Assert.That(s.Diagnostics.Any(d => d.Code == UnityInterpretationCodes.BlendMode), Is.EqualTo(approximated));
        }

        [Test]
        public void Standard_ModeWithoutAnAlphaKeyword_IsOpaqueAsUnityRendersIt()
        {
            var s = new SnapshotBuilder(Standard).F("_Mode", 1).Interpret();

            Assert.That(s.Opacity, Is.Null);
            One(s, UnityInterpretationCodes.KeywordOff);
        }

        [Test]
        public void Standard_EveryMainMapUsesMainTexTiling()
        {
            var s = new SnapshotBuilder(Standard).T("_MainTex", "a.png", 2, 3, 0.5, -0.5).T("_BumpMap", "n.png", 5, 5).K("_NORMALMAP").Interpret();

            var uv = s.Normal!.Texture.Transform;
            Assert.That(new[] { uv.ScaleU, uv.ScaleV, uv.OffsetU, uv.OffsetV }, Is.EqualTo(new[] { 2f, 3f, 0.5f, -0.5f }));
            One(s, UnityInterpretationCodes.TilingFromMainMap);
        }

        [Test]
        public void Standard_ImporterSettings_DecideColourSpaceAndWrap()
        {
            var s = new SnapshotBuilder(Standard).T("_MetallicGlossMap", "mg.png", srgb: true).T("_MainTex", "a.png", wrapU: UnityTextureWrap.Clamp, wrapV: UnityTextureWrap.MirrorOnce)
                .K("_METALLICGLOSSMAP").Interpret();

            Assert.That(s.Metalness!.Texture!.ColorSpace, Is.EqualTo(ColorSpace.Srgb), "Unity decodes an sRGB-imported map");
            Assert.That(s.SpecularRoughness!.Texture!.ColorSpace, Is.EqualTo(ColorSpace.Linear), "alpha is never sRGB-decoded");
            One(s, UnityInterpretationCodes.ImportColorSpace);
            Assert.That(s.BaseColor!.Texture!.WrapU, Is.EqualTo(TextureWrap.Clamp));
            Assert.That(s.BaseColor.Texture.WrapV, Is.EqualTo(TextureWrap.Mirror));
            One(s, UnityInterpretationCodes.WrapMirrorOnce);
        }

        // ---- Standard (Specular setup) ----

        [Test]
        public void Specular_SpecColor_IsConvertedToMetallicRoughness()
        {
            var dielectric = new SnapshotBuilder(Specular).C("_Color", 0.5, 0.5, 0.5).C("_SpecColor", 0.2, 0.2, 0.2).Interpret();
            var gold = new SnapshotBuilder(Specular).C("_Color", 0, 0, 0).C("_SpecColor", 1, 0.9, 0.6).Interpret();

            Assert.That(dielectric.Metalness!.Constant![0], Is.EqualTo(0f), "F0 0.033 (linear of 0.2) is a dielectric");
            var baseColor = Linear(0.5) * (1 - Linear(0.2)) / 0.96f;
            Close(dielectric.BaseColor!.Constant, baseColor, baseColor, baseColor);
            Assert.That(gold.Metalness!.Constant![0], Is.GreaterThan(0.99f));
            One(dielectric, UnityInterpretationCodes.SpecularWorkflow);
        }

        [Test]
        public void Specular_SpecGlossMap_KeepsTheSurfaceDielectricAndTakesSmoothnessFromItsAlpha()
        {
            var s = new SnapshotBuilder(Specular).F("_GlossMapScale", 1).T("_SpecGlossMap", "sg.png").K("_SPECGLOSSMAP").Interpret();

            Assert.That(s.Metalness!.Constant, Is.EqualTo(new[] { 0f }));
            Assert.That(File(s.SpecularRoughness), Is.EqualTo("sg.png"));
            Assert.That(s.SpecularRoughness!.Offset, Is.EqualTo(1f), "1 - a");
            Assert.That(One(s, UnityInterpretationCodes.SpecularWorkflowApproximated).Severity, Is.EqualTo(Severity.Approximated));
            Assert.That(s.Diagnostics.Any(d => d.Code == UnityInterpretationCodes.SpecularWorkflow), Is.False, "the exact conversion is another code");
        }

        [Test]
        public void GivenAHeightMapInTheNormalSlot_WhenInterpreted_ThenItIsABumpWhoseHeightFollowsBumpinessAndScale()
        {
            var builder = new SnapshotBuilder(Standard).F("_BumpScale", 2).T("_BumpMap", "height.png").K("_NORMALMAP");
            builder.Snapshot.Textures[0].IsNormalMap = true;
            builder.Snapshot.Textures[0].ConvertToNormalMap = true;
            builder.Snapshot.Textures[0].HeightmapScale = 0.125;

            var s = builder.Interpret();

            Assert.That(s.Normal, Is.Null, "the file holds heights, not normals");
            Assert.That(File(s.Bump!.Texture), Is.EqualTo("height.png"));
            Assert.That(s.Bump.Texture.ColorSpace, Is.EqualTo(ColorSpace.Linear));
            Assert.That(s.Bump.Height, Is.EqualTo(HeightScales.Bump * 0.125 / 0.25 * 2).Within(1e-9), "Octane's default height x Bumpiness / 0.25 x _BumpScale");
            var note = One(s, UnityInterpretationCodes.HeightInNormalSlot);
            Assert.That(note.Severity, Is.EqualTo(Severity.Approximated));
            StringAssert.Contains("Create from Grayscale, Bumpiness 0.125", note.Message);
            var graph = OctaneGraphBuilder.Build(s, OctaneTarget.Universal).Material;
            Assert.That(graph.FindPin("normal"), Is.Null);
            Assert.That(graph.FindPin("bump")!.Target, Is.Not.Null, "linked as Octane's bump");
        }

        [Test]
        public void GivenANormalMapImportedAsNormals_WhenInterpreted_ThenItStaysANormalMap()
        {
            var builder = new SnapshotBuilder(Standard).T("_BumpMap", "n.png").K("_NORMALMAP");
            builder.Snapshot.Textures[0].IsNormalMap = true;
            builder.Snapshot.Textures[0].ConvertToNormalMap = false;

            var s = builder.Interpret();

            Assert.That(File(s.Normal!.Texture), Is.EqualTo("n.png"));
            Assert.That(s.Bump, Is.Null);
            Assert.That(s.Diagnostics.Where(d => d.Code == UnityInterpretationCodes.HeightInNormalSlot), Is.Empty);
        }

        [Test]
        public void GivenAHeightMapInTheNormalSlotAndAParallaxMap_WhenInterpreted_ThenTheParallaxMapIsNotUsed()
        {
            var builder = new SnapshotBuilder(Standard).T("_BumpMap", "height.png").T("_ParallaxMap", "p.png").K("_NORMALMAP", "_PARALLAXMAP");
            builder.Snapshot.Textures[0].ConvertToNormalMap = true;

            var s = builder.Interpret();

            Assert.That(File(s.Bump!.Texture), Is.EqualTo("height.png"), "the normal slot's heights shape the surface");
            Assert.That(One(s, UnityInterpretationCodes.ParallaxUnused).Severity, Is.EqualTo(Severity.Lost));
        }

        // ---- URP Lit ----

        [Test]
        public void Urp_BaseColorAndBaseMap_AreTheBaseColour()
        {
            var s = new SnapshotBuilder(Urp).C("_BaseColor", 0.8, 0.8, 0.8).T("_BaseMap", "b.png").T("_MainTex", "legacy.png").Interpret();

            Close(s.BaseColor!.Constant, Linear(0.8), Linear(0.8), Linear(0.8));
            Assert.That(File(s.BaseColor), Is.EqualTo("b.png"));
        }

        [Test]
        public void Urp_WorkflowModeSpecular_UsesSpecColorAndSpecGlossMap()
        {
            var s = new SnapshotBuilder(Urp).F("_WorkflowMode", 0).C("_SpecColor", 1, 0.8, 0.5).C("_BaseColor", 0, 0, 0).K("_SPECULAR_SETUP").Interpret();

            Assert.That(s.Metalness!.Constant![0], Is.GreaterThan(0.9f));
            One(s, UnityInterpretationCodes.SpecularWorkflow);
            var mapped = new SnapshotBuilder(Urp).F("_Smoothness", 1).T("_SpecGlossMap", "s.png").K("_SPECULAR_SETUP", "_METALLICSPECGLOSSMAP").Interpret();
            Assert.That(File(mapped.SpecularRoughness), Is.EqualTo("s.png"));
        }

        [Test]
        public void Urp_SmoothnessAndMetallic_AreUsedAsTheyAre()
        {
            var s = new SnapshotBuilder(Urp).F("_Smoothness", 0.8).F("_Metallic", 0.5).Interpret();

            Assert.That(s.SpecularRoughness!.Constant![0], Is.EqualTo(0.2f).Within(1e-6f));
            Assert.That(s.Metalness!.Constant, Is.EqualTo(new[] { 0.5f }), "URP's _Metallic is not [Gamma]");
        }

        [Test]
        public void Urp_MetallicGlossMap_IsMetalRedAndSmoothnessAlphaTimesSmoothness()
        {
            var s = new SnapshotBuilder(Urp).F("_Smoothness", 0.5).T("_MetallicGlossMap", "m.png").K("_METALLICSPECGLOSSMAP").Interpret();

            Assert.That(s.Metalness!.Texture!.Channel, Is.EqualTo(TextureChannel.Red));
            Assert.That(File(s.SpecularRoughness), Is.EqualTo("m.png"));
            Assert.That(s.SpecularRoughness!.Offset, Is.EqualTo(1f));
            Assert.That(s.SpecularRoughness.Constant, Is.EqualTo(new[] { -0.5f }), "1 - _Smoothness x a, exactly");
        }

        [TestCase(0, false)]
        [TestCase(1, true)]
        [TestCase(2, true)]
        public void Urp_SurfaceTransparent_FadesByAlphaAndOtherBlendsAreApproximated(int blend, bool approximated)
        {
            var s = new SnapshotBuilder(Urp).F("_Surface", 1).F("_Blend", blend).C("_BaseColor", 1, 1, 1, 0.25).K("_SURFACE_TYPE_TRANSPARENT").Interpret();

            Assert.That(s.Opacity!.Constant, Is.EqualTo(new[] { 0.25f }));
            Assert.That(s.OpacityCutoff, Is.Null);
            Assert.That(s.Diagnostics.Any(d => d.Code == UnityInterpretationCodes.BlendMode), Is.EqualTo(approximated));
        }

        [Test]
        public void Urp_AlphaClipAndCutoff_AreACutOut()
        {
            var s = new SnapshotBuilder(Urp).F("_AlphaClip", 1).F("_Cutoff", 0.35).T("_BaseMap", "b.png").K("_ALPHATEST_ON").Interpret();

            Assert.That(s.OpacityCutoff, Is.EqualTo(0.35f).Within(1e-6f));
            Assert.That(s.Opacity!.Texture!.Channel, Is.EqualTo(TextureChannel.Alpha));
        }

        [Test]
        public void Urp_BumpMapBumpScaleParallaxAndOcclusion_FollowTheirKeywords()
        {
            var s = new SnapshotBuilder(Urp).F("_BumpScale", 0.5).T("_BumpMap", "n.png").T("_ParallaxMap", "h.png").T("_OcclusionMap", "ao.png")
                .K("_NORMALMAP", "_PARALLAXMAP", "_OCCLUSIONMAP").Interpret();

            Assert.That(s.Normal!.Strength, Is.EqualTo(0.5f));
            Assert.That(One(s, UnityInterpretationCodes.ParallaxUnused).Severity, Is.EqualTo(Severity.Lost));
            One(s, UnityInterpretationCodes.OcclusionLost);
            var noKeyword = new SnapshotBuilder(Urp).T("_OcclusionMap", "ao.png").Interpret();
            Assert.That(noKeyword.Diagnostics.Any(d => d.Code == UnityInterpretationCodes.OcclusionLost), Is.False, "URP samples occlusion only with _OCCLUSIONMAP");
        }

        [Test]
        public void Urp_EmissionColor_IsHdrAndLinear()
        {
            var s = new SnapshotBuilder(Urp).C("_EmissionColor", 2, 1, 0).T("_EmissionMap", "e.png").K("_EMISSION").Interpret();

            Close(s.EmissionColor!.Constant, 1, 0.5f, 0);
            Assert.That(s.EmissionStrength!.Constant, Is.EqualTo(new[] { 2f }));
        }

        [Test]
        public void Urp_CullOff_IsDoubleSided()
        {
            Assert.That(new SnapshotBuilder(Urp).F("_Cull", 0).Interpret().DoubleSided, Is.True);
            Assert.That(new SnapshotBuilder(Urp).F("_Cull", 2).Interpret().DoubleSided, Is.False);
        }

        [Test]
        public void UrpComplexLit_ClearCoat_IsCoatMaskAndSmoothnessOverAFixedDielectric()
        {
            var s = new SnapshotBuilder("Universal Render Pipeline/Complex Lit").F("_ClearCoatMask", 0.7).F("_ClearCoatSmoothness", 0.9).K("_CLEARCOAT").Interpret();

            Assert.That(s.CoatWeight!.Constant, Is.EqualTo(new[] { 0.7f }));
            Assert.That(s.CoatRoughness!.Constant![0], Is.EqualTo(0.1f).Within(1e-6f));
            Assert.That(s.CoatIor!.Constant, Is.EqualTo(new[] { 1.5f }));
            var mapped = new SnapshotBuilder("Universal Render Pipeline/Complex Lit").F("_ClearCoatMask", 1).F("_ClearCoatSmoothness", 1).T("_ClearCoatMap", "cc.png")
                .K("_CLEARCOAT", "_CLEARCOATMAP").Interpret();
            Assert.That(mapped.CoatWeight!.Texture!.Channel, Is.EqualTo(TextureChannel.Red));
            Assert.That(mapped.CoatRoughness!.Texture!.Channel, Is.EqualTo(TextureChannel.Green));
        }

        [Test]
        public void UrpLit_ClearCoatMask_IsNotRenderedByLit()
        {
            var s = new SnapshotBuilder(Urp).F("_ClearCoatMask", 1).Interpret();

            Assert.That(s.CoatWeight, Is.Null);
            One(s, UnityInterpretationCodes.KeywordOff);
        }

        // ---- HDRP Lit ----

        [Test]
        public void Hdrp_BaseColorMetallicAndSmoothness_WithoutAMaskMap()
        {
            var s = new SnapshotBuilder(Hdrp).C("_BaseColor", 0.5, 0.5, 0.5).T("_BaseColorMap", "b.png").F("_Metallic", 0.25).F("_Smoothness", 0.6).Interpret();

            Close(s.BaseColor!.Constant, Linear(0.5), Linear(0.5), Linear(0.5));
            Assert.That(s.Metalness!.Constant, Is.EqualTo(new[] { 0.25f }));
            Assert.That(s.SpecularRoughness!.Constant![0], Is.EqualTo(0.4f).Within(1e-6f));
        }

        [Test]
        public void Hdrp_MaskMap_IsMetalRedOcclusionGreenSmoothnessAlphaWithRemaps()
        {
            var s = new SnapshotBuilder(Hdrp).F("_MetallicRemapMax", 0.5).F("_SmoothnessRemapMin", 0).F("_SmoothnessRemapMax", 1).T("_MaskMap", "mask.png").K("_MASKMAP").Interpret();

            Assert.That(s.Metalness!.Texture!.Channel, Is.EqualTo(TextureChannel.Red));
            Assert.That(s.Metalness.Constant, Is.EqualTo(new[] { 0.5f }), "lerp(0, 0.5, R)");
            Assert.That(s.SpecularRoughness!.Texture!.Channel, Is.EqualTo(TextureChannel.Alpha));
            Assert.That(s.SpecularRoughness.Offset, Is.EqualTo(1f));
            Assert.That(s.SpecularRoughness.Constant, Is.EqualTo(new[] { -1f }));
            StringAssert.Contains("green", One(s, UnityInterpretationCodes.OcclusionLost).Message);
            var remapped = new SnapshotBuilder(Hdrp).F("_SmoothnessRemapMin", 0.2).F("_SmoothnessRemapMax", 0.8).F("_MetallicRemapMin", 0.1).F("_MetallicRemapMax", 0.6)
                .T("_MaskMap", "mask.png").K("_MASKMAP").Interpret();
            Assert.That(remapped.SpecularRoughness!.Offset, Is.EqualTo(0.8f).Within(1e-6f), "1 - lerp(0.2, 0.8, a) = 0.8 - 0.6 a");
            Assert.That(remapped.SpecularRoughness.Constant![0], Is.EqualTo(-0.6f).Within(1e-6f));
            Assert.That(remapped.Metalness!.Offset, Is.EqualTo(0.1f).Within(1e-6f), "lerp(0.1, 0.6, r) = 0.1 + 0.5 r");
            Assert.That(remapped.Metalness.Constant![0], Is.EqualTo(0.5f).Within(1e-6f));
            Assert.That(remapped.Diagnostics.Where(d => d.Code == "UMAT104"), Is.Empty, "written exactly");
        }

        [Test]
        public void Hdrp_NormalMapAndNormalScale_AreTheNormal()
        {
            var s = new SnapshotBuilder(Hdrp).F("_NormalScale", 2).T("_NormalMap", "n.png").K("_NORMALMAP", "_NORMALMAP_TANGENT_SPACE").Interpret();

            Assert.That(s.Normal!.Strength, Is.EqualTo(2f));
            var os = new SnapshotBuilder(Hdrp).F("_NormalMapSpace", 1).T("_NormalMapOS", "os.png").Interpret();
            One(os, UnityInterpretationCodes.ObjectSpaceNormal);
        }

        [TestCase(1, "displacement")]
        [TestCase(3, "displacement")]
        [TestCase(2, "bump")]
        [TestCase(0, "unused")]
        public void Hdrp_HeightMap_FollowsTheDisplacementMode(int mode, string expected)
        {
            var s = new SnapshotBuilder(Hdrp).F("_DisplacementMode", mode).F("_HeightAmplitude", 0.04).F("_HeightCenter", 0.5).T("_HeightMap", "h.png").K("_HEIGHTMAP").Interpret();

            Assert.That(s.Displacement != null, Is.EqualTo(expected == "displacement"));
            Assert.That(s.Bump != null, Is.EqualTo(expected == "bump"));
            if (s.Displacement != null)
            {
                Assert.That(s.Displacement.Amount, Is.EqualTo(0.04f).Within(1e-6f));
                Assert.That(s.Displacement.MidLevel, Is.EqualTo(0.5f));
            }
            if (expected == "unused") Assert.That(One(s, UnityInterpretationCodes.KeywordOff).Severity, Is.EqualTo(Severity.Info), "HDRP does not use the map either");
        }

        [Test]
        public void Hdrp_EmissiveColorAndMap_AreLinearWithTheIntensityAsStrength()
        {
            var s = new SnapshotBuilder(Hdrp).C("_EmissiveColor", 20, 10, 0).T("_EmissiveColorMap", "e.png").K("_EMISSIVE_COLOR_MAP").Interpret();

            Close(s.EmissionColor!.Constant, 1, 0.5f, 0);
            Assert.That(s.EmissionStrength!.Constant, Is.EqualTo(new[] { 20f }));
            Assert.That(File(s.EmissionColor), Is.EqualTo("e.png"));
            One(s, UnityInterpretationCodes.EmissionUnits);
        }

        [Test]
        public void Hdrp_AlbedoAffectEmissive_MultipliesByTheBaseColour()
        {
            var s = new SnapshotBuilder(Hdrp).C("_EmissiveColor", 1, 1, 1).C("_BaseColor", 1, 0.5, 0).F("_AlbedoAffectEmissive", 1).Interpret();

            Close(s.EmissionColor!.Constant, 1, Linear(0.5), 0);
        }

        [Test]
        public void Hdrp_SurfaceTypeAndAlphaCutoff_GiveOpacityAndCutout()
        {
            var fade = new SnapshotBuilder(Hdrp).F("_SurfaceType", 1).C("_BaseColor", 1, 1, 1, 0.5).K("_SURFACE_TYPE_TRANSPARENT").Interpret();
            var cut = new SnapshotBuilder(Hdrp).F("_AlphaCutoffEnable", 1).F("_AlphaCutoff", 0.7).T("_BaseColorMap", "b.png").K("_ALPHATEST_ON").Interpret();

            Assert.That(fade.Opacity!.Constant, Is.EqualTo(new[] { 0.5f }));
            Assert.That(fade.OpacityCutoff, Is.Null);
            Assert.That(cut.OpacityCutoff, Is.EqualTo(0.7f).Within(1e-6f));
            Assert.That(cut.Opacity!.Texture!.Channel, Is.EqualTo(TextureChannel.Alpha));
        }

        [Test]
        public void Hdrp_Refraction_IsTransmissionWithTransmittanceColourDistanceAndIor()
        {
            var s = new SnapshotBuilder(Hdrp).F("_SurfaceType", 1).F("_RefractionModel", 3).F("_Ior", 1.33).F("_ATDistance", 0.1)
                .C("_BaseColor", 1, 1, 1, 0.2).C("_TransmittanceColor", 0.5, 1, 1).K("_SURFACE_TYPE_TRANSPARENT", "_REFRACTION_THIN").Interpret();

            Assert.That(s.TransmissionWeight!.Constant![0], Is.EqualTo(0.8f).Within(1e-6f));
            Close(s.TransmissionColor!.Constant, Linear(0.5), 1, 1);
            Assert.That(s.TransmissionDepth!.Constant![0], Is.EqualTo(0.1f).Within(1e-6f));
            Assert.That(s.SpecularIor!.Constant![0], Is.EqualTo(1.33f).Within(1e-6f));
            Assert.That(s.ThinWalled, Is.True);
            Assert.That(s.Opacity, Is.Null);
        }

        [Test]
        public void Hdrp_MaterialIdSubsurfaceScattering_IsSubsurfaceFromTheMask()
        {
            var s = new SnapshotBuilder(Hdrp).F("_MaterialID", 0).F("_SubsurfaceMask", 0.6).C("_BaseColor", 1, 0.5, 0.5).Interpret();

            Assert.That(s.SubsurfaceWeight!.Constant, Is.EqualTo(new[] { 0.6f }));
            Assert.That(s.SubsurfaceColor, Is.SameAs(s.BaseColor));
            One(s, UnityInterpretationCodes.MaterialType);
        }

        [Test]
        public void Hdrp_MaterialIdAnisotropy_IsTheAnisotropyTimesItsMap()
        {
            var s = new SnapshotBuilder(Hdrp).F("_MaterialID", 2).F("_Anisotropy", -0.5).T("_AnisotropyMap", "an.png").Interpret();

            Assert.That(s.SpecularAnisotropy!.Constant, Is.EqualTo(new[] { -0.5f }));
            Assert.That(s.SpecularAnisotropy.Texture!.Channel, Is.EqualTo(TextureChannel.Red));
        }

        [Test]
        public void Hdrp_MaterialIdIridescence_IsAThinFilmOfHdrpsThicknessAndIor()
        {
            var s = new SnapshotBuilder(Hdrp).F("_MaterialID", 3).F("_IridescenceThickness", 0.5).F("_IridescenceMask", 1).Interpret();

            Assert.That(s.ThinFilmThickness!.Constant![0], Is.EqualTo(500f).Within(1e-3f), "BSDF.hlsl: 'Mean 0.5 is 500nm'");
            Assert.That(s.ThinFilmIor!.Constant![0], Is.EqualTo(1.5f).Within(1e-6f), "lerp(2, 1, 0.5)");
        }

        [Test]
        public void Hdrp_MaterialIdSpecularColor_IsConvertedLikeTheSpecularSetup()
        {
            var s = new SnapshotBuilder(Hdrp).F("_MaterialID", 4).C("_SpecularColor", 1, 0.85, 0.55).C("_BaseColor", 0, 0, 0).Interpret();

            Assert.That(s.Metalness!.Constant![0], Is.GreaterThan(0.9f));
            One(s, UnityInterpretationCodes.SpecularWorkflow);
        }

        [Test]
        public void Hdrp_MaterialIdTranslucent_IsThinWalledDiffuseTransmission()
        {
            var s = new SnapshotBuilder(Hdrp).F("_MaterialID", 5).C("_BaseColor", 0.2, 0.6, 0.1).Interpret();

            Assert.That(s.ThinWalled, Is.True);
            Assert.That(s.SubsurfaceWeight!.Constant, Is.EqualTo(new[] { 0.5f }));
            Assert.That(s.TransmissionWeight, Is.Null);
        }

        [Test]
        public void Hdrp_CoatMask_IsACoatOfHdrpsFixedIorAndRoughness()
        {
            var s = new SnapshotBuilder(Hdrp).F("_CoatMask", 0.8).K("_MATERIAL_FEATURE_CLEAR_COAT").Interpret();

            Assert.That(s.CoatWeight!.Constant, Is.EqualTo(new[] { 0.8f }));
            Assert.That(s.CoatIor!.Constant, Is.EqualTo(new[] { 1.5f }));
            Assert.That(s.CoatRoughness!.Constant![0], Is.LessThan(0.05f));
            Assert.That(new SnapshotBuilder(Hdrp).F("_CoatMask", 0.8).Interpret().CoatWeight, Is.Null, "without the clear-coat feature keyword");
        }

        [Test]
        public void Hdrp_DoubleSidedEnable_IsDoubleSided()
        {
            Assert.That(new SnapshotBuilder(Hdrp).F("_DoubleSidedEnable", 1).Interpret().DoubleSided, Is.True);
        }

        // ---- unlit, unknown, identification ----

        [Test]
        public void Unlit_UrpUnlit_IsEmissionOnly()
        {
            var s = new SnapshotBuilder("Universal Render Pipeline/Unlit").C("_BaseColor", 1, 0.5, 0).Interpret();

            Close(s.EmissionColor!.Constant, 1, Linear(0.5), 0);
            Close(s.BaseColor!.Constant, 0, 0, 0);
            One(s, UnityInterpretationCodes.Unlit);
        }

        [Test]
        public void UnknownShader_IsGuessedFromCommonNamesAndSaysSo()
        {
            var s = new SnapshotBuilder("Shader Graphs/Custom").C("_BaseColor", 1, 1, 1).T("_MainTex", "a.png").F("_Smoothness", 0.9).T("Texture2D_abc", "x.png").Interpret();

            Assert.That(File(s.BaseColor), Is.EqualTo("a.png"));
            Assert.That(s.SpecularRoughness!.Constant![0], Is.EqualTo(0.1f).Within(1e-6f));
            StringAssert.Contains("guess", One(s, UnityInterpretationCodes.UnknownShader).Message);
            StringAssert.Contains("Texture2D_abc", One(s, UnityInterpretationCodes.GuessUnused).Message);
        }

        [TestCase(UnityShaderNames.BuiltinGuid, 46, "Standard")]
        [TestCase(UnityShaderNames.BuiltinGuid, 45, "StandardSpecular")]
        [TestCase("933532a4fcc9baf4fa0491de14d08ed7", 4800000, "UrpLit")]
        [TestCase("6e4ae4064600d784cac1e41a9e6f2e59", 4800000, "HdrpLit")]
        [TestCase("650dd9526735d5b46b79224bc6e94025", 4800000, "Unlit")]
        [TestCase("c4edd00ff2db5b24391a4fcb1762e459", 4800000, "Unlit")]
        [TestCase("bbe1e5f715b2d5d47bcef602f91dee54", -6465566751694194690, "Unknown")]
        public void ShaderReferencedByGuid_IsRecognised(string guid, long fileId, string expected)
        {
            var snapshot = new UnityMaterialSnapshot("m", new SourceLocation("m.mat")) { ShaderGuid = guid, ShaderFileId = fileId };

            // The family is internal to the interpreters; NUnit's public test method names it as text.
            Assert.That(UnityShaders.Identify(snapshot, out _, out var how).ToString(), Is.EqualTo(expected));
            StringAssert.Contains("GUID", how);
        }
    }
}

using System;
using System.Linq;
using MaterialConverter.Interpretation.Gltf;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Options;
using MaterialConverter.Model.Source;
using MaterialConverter.Model.Surface;
using MaterialConverter.Pipeline;
using MaterialConverter.Preview;
using MaterialConverter.Tests.Gltf;
using NUnit.Framework;
using static MaterialConverter.Tests.Preview.PreviewTestSupport;

namespace MaterialConverter.Tests.Preview
{
    /// <summary>
    /// The glTF source swatch: each rule of the glTF 2.0 specification and its material extensions as the description it
    /// gives, the rules that only a drawing shows (alpha modes, texture transform, unlit), and the difference to the
    /// converted side when both describe the same material. Textures t0..t3 are GltfTestSupport's.
    /// </summary>
    [TestFixture]
    public class GltfSourceAppearanceTests
    {
        private static readonly GltfSourceAppearance s_Reader = new GltfSourceAppearance();
        private static readonly MemoryTextureSource s_NoImages = new MemoryTextureSource();

        private static SourceAppearance Read(string material) => s_Reader.Read(GltfTestSupport.Material(material))!;

        private static SurfaceDescription Surface(string material)
        {
            var appearance = Read(material);
            Assert.That(appearance.Pbr, Is.Not.Null);
            return appearance.Pbr!;
        }

        private static Swatch Draw(string material, ITextureSource? textures = null)
        {
            var appearance = Read(material);
            return SwatchRenderer.Render(appearance.Pbr!, appearance.PbrModel!, textures ?? s_NoImages);
        }

        private static MaterialPreview ConvertAndPreview(string material)
        {
            var result = MaterialConversion.Convert(GltfTestSupport.Material(material), EffectiveOptions.Defaults, GltfInterpreter.Interpret);
            return result.AddPreview(s_NoImages, new PreviewSettings());
        }

        private static string MetalRough(float r, float g, float b, float metallic, float roughness)
            => "{\"pbrMetallicRoughness\":{\"baseColorFactor\":[" + r + "," + g + "," + b + ",1],\"metallicFactor\":" + metallic + ",\"roughnessFactor\":" + roughness + "}}";

        /// <summary>The IOR whose normal-incidence reflectance is <paramref name="f0"/>.</summary>
        private static float IorOf(double f0) => (float)((1 + Math.Sqrt(f0)) / (1 - Math.Sqrt(f0)));

        private static float IorOf(SurfaceDescription s) => s.SpecularIor!.Constant![0];

        // ---- the same material on both sides ----

        [TestCase(0.6f, 0.2f, 0.1f, 0f, 0.5f)]
        [TestCase(0.1f, 0.3f, 0.7f, 0f, 0.2f)]
        [TestCase(0.8f, 0.8f, 0.75f, 0f, 0.9f)]
        [TestCase(0.95f, 0.64f, 0.54f, 1f, 0.05f)]
        public void GivenAMetalRoughMaterial_WhenConverted_ThenSourceAndConvertedDifferByUnderOneDeltaE(float r, float g, float b, float metallic, float roughness)
        {
            var preview = ConvertAndPreview(MetalRough(r, g, b, metallic, roughness));
            var difference = preview.Difference!;
            TestContext.WriteLine("mean dE " + difference.Mean.ToString("0.000") + ", p95 " + difference.P95.ToString("0.000"));
            Assert.That(preview.Source!.Model, Is.EqualTo(PbrShadingModel.Gltf.Name));
            Assert.That(difference.Mean, Is.LessThan(1), "p95 " + difference.P95);
            Assert.That(preview.ReviewSuggested, Is.False);
        }

        [Test]
        public void GivenRougherAndRougherMetals_ThenBothSidesCompensateTheirEnergyAlike()
        {
            // Viewers and Octane both add back the energy single-scattering GGX loses, so even a fully rough metal converts faithfully.
            foreach (var roughness in new[] { 0.1f, 0.25f, 0.5f, 1f })
            {
                var preview = ConvertAndPreview(MetalRough(0.9f, 0.7f, 0.3f, 1, roughness));
                TestContext.WriteLine("metal, roughness " + roughness + ": mean dE " + preview.Difference!.Mean.ToString("0.00") + ", p95 " + preview.Difference.P95.ToString("0.00"));
                Assert.That(preview.Difference.Mean, Is.LessThan(1), "roughness " + roughness);
            }
        }

        // ---- core metallic-roughness ----

        [Test]
        public void GivenNoValues_ThenTheSpecificationsDefaultsAreARoughWhiteMetal()
        {
            var appearance = Read("{}");
            Assert.That(appearance.PbrModel, Is.SameAs(PbrShadingModel.Gltf));
            var s = appearance.Pbr!;
            GltfTestSupport.AreClose(s.BaseColor!.Constant, 1, 1, 1);
            GltfTestSupport.AreClose(s.Metalness!.Constant, 1);
            GltfTestSupport.AreClose(s.SpecularRoughness!.Constant, 1);
            Assert.That(IorOf(s), Is.EqualTo(1.5f).Within(1e-4f));
            Assert.That(s.Opacity, Is.Null);
            Assert.That(s.EmissionColor, Is.Null);
        }

        [Test]
        public void GivenBaseColorFactorAndTexture_ThenTheyMultiplyAndTheMapIsSrgb()
        {
            var s = Surface("{\"pbrMetallicRoughness\":{\"baseColorFactor\":[0.5,0.25,1,1],\"baseColorTexture\":{\"index\":0}}}");
            GltfTestSupport.AreClose(s.BaseColor!.Constant, 0.5f, 0.25f, 1f);
            Assert.That(GltfTestSupport.FileOf(s.BaseColor), Is.EqualTo("t0.png"));
            Assert.That(s.BaseColor.Texture!.ColorSpace, Is.EqualTo(ColorSpace.Srgb));
            Assert.That(s.BaseColor.Texture.Channel, Is.EqualTo(TextureChannel.Default));
        }

        [Test]
        public void GivenAPackedMetallicRoughnessMap_ThenMetalIsBlueAndRoughnessGreen_EachTimesItsFactor()
        {
            var s = Surface("{\"pbrMetallicRoughness\":{\"metallicFactor\":0.5,\"roughnessFactor\":0.8,\"metallicRoughnessTexture\":{\"index\":1}}}");
            GltfTestSupport.AreClose(s.Metalness!.Constant, 0.5f);
            Assert.That(s.Metalness.Texture!.Channel, Is.EqualTo(TextureChannel.Blue));
            Assert.That(s.Metalness.Texture.ColorSpace, Is.EqualTo(ColorSpace.Linear));
            GltfTestSupport.AreClose(s.SpecularRoughness!.Constant, 0.8f);
            Assert.That(s.SpecularRoughness.Texture!.Channel, Is.EqualTo(TextureChannel.Green));
            Assert.That(GltfTestSupport.FileOf(s.SpecularRoughness), Is.EqualTo("t1.png"));
        }

        [Test]
        public void GivenAPackedMap_WhenDrawn_ThenTheBlueChannelMakesItMetalAndTheGreenOneRough()
        {
            // Blue 255 (metal), green 0 (smooth): a mirror; swapped, green 255 and blue 0: a rough dielectric.
            const string material = "{\"pbrMetallicRoughness\":{\"baseColorFactor\":[0.9,0.2,0.1,1],\"metallicRoughnessTexture\":{\"index\":1}}}";
            var path = Surface(material).Metalness!.Texture!.Path;
            var mirror = Draw(material, new MemoryTextureSource().Add(path, MemoryTextureSource.Solid(4, 4, 0, 0, 255)));
            var rough = Draw(material, new MemoryTextureSource().Add(path, MemoryTextureSource.Solid(4, 4, 0, 255, 0)));
            Assert.That(RowVariance(mirror, 0.5), Is.GreaterThan(4 * RowVariance(rough, 0.5)), "a smooth metal mirrors the studio");
            var centre = At(rough, 0.5, 0.5);
            Assert.That(centre[0], Is.GreaterThan(2 * centre[1]), "a rough dielectric shows its red base colour");
        }

        [Test]
        public void GivenANormalMap_ThenItIsOpenGlWithItsScale()
        {
            var s = Surface("{\"normalTexture\":{\"index\":2,\"scale\":0.4}}");
            Assert.That(s.Normal!.Convention, Is.EqualTo(NormalConvention.OpenGl));
            Assert.That(s.Normal.Strength, Is.EqualTo(0.4f));
            Assert.That(s.Normal.Texture.ColorSpace, Is.EqualTo(ColorSpace.Linear));
        }

        [Test]
        public void GivenEmission_ThenFactorTimesTextureTimesStrength_AndABlackFactorEmitsNothing()
        {
            var s = Surface("{\"emissiveFactor\":[1,0.5,0],\"emissiveTexture\":{\"index\":3},\"extensions\":{\"KHR_materials_emissive_strength\":{\"emissiveStrength\":4}}}");
            GltfTestSupport.AreClose(s.EmissionColor!.Constant, 1, 0.5f, 0);
            Assert.That(s.EmissionColor.Texture!.ColorSpace, Is.EqualTo(ColorSpace.Srgb));
            GltfTestSupport.AreClose(s.EmissionStrength!.Constant, 4);
            Assert.That(Surface("{\"emissiveTexture\":{\"index\":3}}").EmissionColor, Is.Null, "emissiveFactor defaults to black");
        }

        [Test]
        public void GivenAnOcclusionMap_ThenItIsNotDrawn()
        {
            var with = Draw("{\"occlusionTexture\":{\"index\":1,\"strength\":1}}");
            var without = Draw("{}");
            Assert.That(AppearanceDifference.Compare(with, without).Mean, Is.Zero, "the studio has no ambient term for occlusion to darken");
        }

        // ---- alpha ----

        [Test]
        public void GivenTheThreeAlphaModes_ThenOpaqueIgnoresAlpha_MaskCuts_AndBlendFades()
        {
            var opaque = Surface("{\"pbrMetallicRoughness\":{\"baseColorFactor\":[1,1,1,0.3],\"baseColorTexture\":{\"index\":0}}}");
            Assert.That(opaque.Opacity, Is.Null);
            var mask = Surface("{\"alphaMode\":\"MASK\",\"alphaCutoff\":0.25,\"pbrMetallicRoughness\":{\"baseColorFactor\":[1,1,1,0.3],\"baseColorTexture\":{\"index\":0}}}");
            GltfTestSupport.AreClose(mask.Opacity!.Constant, 0.3f);
            Assert.That(mask.Opacity.Texture!.Channel, Is.EqualTo(TextureChannel.Alpha));
            Assert.That(mask.Opacity.Texture.ColorSpace, Is.EqualTo(ColorSpace.Linear), "alpha is linear even in an sRGB image");
            Assert.That(mask.OpacityCutoff, Is.EqualTo(0.25f));
            Assert.That(Surface("{\"alphaMode\":\"MASK\"}").OpacityCutoff, Is.EqualTo(0.5f), "alphaCutoff defaults to 0.5");
            var blend = Surface("{\"alphaMode\":\"BLEND\",\"alphaCutoff\":0.25,\"pbrMetallicRoughness\":{\"baseColorFactor\":[1,1,1,0.3]}}");
            GltfTestSupport.AreClose(blend.Opacity!.Constant, 0.3f);
            Assert.That(blend.OpacityCutoff, Is.Null, "alphaCutoff belongs to MASK only");
            Assert.That(Surface("{\"alphaMode\":\"SOMETIMES\",\"pbrMetallicRoughness\":{\"baseColorFactor\":[1,1,1,0.3]}}").Opacity, Is.Null, "an unknown mode is OPAQUE");
        }

        [Test]
        public void GivenAlphaAboveTheCutoff_WhenDrawn_ThenMaskIsOpaqueAndBlendSeeThrough()
        {
            const string colour = "\"pbrMetallicRoughness\":{\"baseColorFactor\":[0.8,0.3,0.1,0.6],\"metallicFactor\":0,\"roughnessFactor\":0.5}";
            var opaque = Draw("{" + colour + "}");
            var mask = Draw("{\"alphaMode\":\"MASK\"," + colour + "}");
            var cut = Draw("{\"alphaMode\":\"MASK\",\"alphaCutoff\":0.7," + colour + "}");
            var blend = Draw("{\"alphaMode\":\"BLEND\"," + colour + "}");
            Assert.That(AppearanceDifference.Compare(mask, opaque).Mean, Is.Zero, "0.6 passes the 0.5 cut-off whole");
            Assert.That(RowVariance(cut, 0.5), Is.GreaterThan(RowVariance(blend, 0.5)), "below the cut-off only the checkered backdrop shows");
            Assert.That(AppearanceDifference.Compare(blend, opaque).Mean, Is.GreaterThan(3), "blend lets 40 % of the backdrop through");
        }

        // ---- KHR_texture_transform ----

        /// <summary>
        /// The swatch's V-up placement sends every point where the extension's own V-down map does: uv' = T R S uv with
        /// R = [cos r, sin r; -sin r, cos r] applied to (u, 1 - v), read back as v' = 1 - y'.
        /// </summary>
        [TestCase(0.25, 0.5, 0.6, 2.0, 0.5)]
        [TestCase(0, 0, 0, 1, 1)]
        [TestCase(-0.3, 1.2, -2.1, 0.7, 3)]
        public void GivenATextureTransform_ThenTheSwatchPlacementMatchesTheExtensionsMapInGltfUvs(double ox, double oy, double r, double sx, double sy)
        {
            var t = GltfSourceValues.Placement(ox, oy, r, sx, sy);
            var radians = t.RotationDegrees * Math.PI / 180;
            foreach (var (u, v) in new[] { (0.0, 0.0), (1.0, 0.0), (0.3, 0.8), (0.9, 0.45) })
            {
                double x = sx * u, y = sy * (1 - v);
                var gltfU = Math.Cos(r) * x + Math.Sin(r) * y + ox;
                var gltfV = -Math.Sin(r) * x + Math.Cos(r) * y + oy;
                // UvTransform: scale, then a counter-clockwise rotation, then the offset (TextureSampler's texel map).
                var swatchU = Math.Cos(radians) * t.ScaleU * u - Math.Sin(radians) * t.ScaleV * v + t.OffsetU;
                var swatchV = Math.Sin(radians) * t.ScaleU * u + Math.Cos(radians) * t.ScaleV * v + t.OffsetV;
                Assert.That(swatchU, Is.EqualTo(gltfU).Within(1e-5), "u at " + u + ", " + v);
                Assert.That(swatchV, Is.EqualTo(1 - gltfV).Within(1e-5), "v at " + u + ", " + v);
            }
        }

        /// <summary>An 8 x 8 image: red top half and blue bottom half, or red left half and blue right half.</summary>
        private static TextureImage Halves(bool leftRight)
        {
            var rgba = new byte[8 * 8 * 4];
            for (var y = 0; y < 8; y++)
            for (var x = 0; x < 8; x++)
            {
                var red = leftRight ? x < 4 : y < 4;
                var i = (y * 8 + x) * 4;
                rgba[i] = (byte)(red ? 255 : 0);
                rgba[i + 2] = (byte)(red ? 0 : 255);
                rgba[i + 3] = 255;
            }
            return TextureImage.FromRgba8(8, 8, rgba);
        }

        /// <summary>An unlit material showing t0 through <paramref name="transform"/>, drawn with <paramref name="image"/> as t0; is the top (and bottom) of the ball red?</summary>
        private static (bool top, bool bottom) RedAt(string transform, TextureImage image)
        {
            var material = "{\"pbrMetallicRoughness\":{\"baseColorTexture\":{\"index\":0" + (transform.Length > 0 ? ",\"extensions\":{\"KHR_texture_transform\":" + transform + "}" : "") + "}},"
                           + "\"extensions\":{\"KHR_materials_unlit\":{}}}";
            var path = Surface(material).EmissionColor!.Texture!.Path;
            var swatch = Draw(material, new MemoryTextureSource().Add(path, image));
            bool Red(double fy)
            {
                var c = At(swatch, 0.5, fy);
                return c[0] > 2 * c[2];
            }
            return (Red(0.3), Red(0.7));
        }

        [Test]
        public void GivenATextureTransform_WhenDrawn_ThenItSelectsTheImageRegionGltfsTopLeftOriginNames()
        {
            Assert.That(RedAt("", Halves(false)), Is.EqualTo((true, false)), "glTF's v = 0 is the image's top row");
            Assert.That(RedAt("{\"scale\":[1,0.5]}", Halves(false)), Is.EqualTo((true, true)), "v in 0..0.5 is the top half only");
            Assert.That(RedAt("{\"offset\":[0,0.5],\"scale\":[1,0.5]}", Halves(false)), Is.EqualTo((false, false)), "offset 0.5 moves to the bottom half");
            // rotation pi/2 maps glTF (u, v) to (v, -u) (KhronosGroup/glTF#1563, the sample model's green marker): image x = 1 - sphere v.
            Assert.That(RedAt("{\"rotation\":1.5707963}", Halves(true)), Is.EqualTo((true, false)), "the red left half lands on top");
        }

        // ---- extensions ----

        [Test]
        public void GivenKhrMaterialsIor_ThenTheDielectricsF0FollowsIt_AndIor0IsAFullMirror()
        {
            Assert.That(IorOf(Surface("{\"extensions\":{\"KHR_materials_ior\":{\"ior\":1.8}}}")), Is.EqualTo(1.8f).Within(1e-3f));
            Assert.That(IorOf(Surface("{\"extensions\":{\"KHR_materials_ior\":{\"ior\":0}}}")), Is.GreaterThan(1000), "ior 0 means F0 = 1");
        }

        [Test]
        public void GivenKhrMaterialsSpecular_ThenFactorTimesAlphaWeighs_AndTheColoursPeakMovesIntoF0()
        {
            var grey = Surface("{\"extensions\":{\"KHR_materials_specular\":{\"specularFactor\":0.5,\"specularTexture\":{\"index\":1},\"specularColorFactor\":[2,2,2]}}}");
            GltfTestSupport.AreClose(grey.SpecularWeight!.Constant, 0.5f);
            Assert.That(grey.SpecularWeight.Texture!.Channel, Is.EqualTo(TextureChannel.Alpha));
            Assert.That(IorOf(grey), Is.EqualTo(IorOf(0.08)).Within(1e-3f), "F0 = 0.04 x 2");
            Assert.That(grey.SpecularColor, Is.Null, "a grey colour is all F0, so F90 stays 1");

            var tinted = Surface("{\"extensions\":{\"KHR_materials_specular\":{\"specularColorFactor\":[1,0.5,0.25],\"specularColorTexture\":{\"index\":3}}}}");
            Assert.That(IorOf(tinted), Is.EqualTo(1.5f).Within(1e-3f));
            GltfTestSupport.AreClose(tinted.SpecularColor!.Constant, 1, 0.5f, 0.25f);
            Assert.That(tinted.SpecularColor.Texture!.ColorSpace, Is.EqualTo(ColorSpace.Srgb));
            Assert.That(tinted.SpecularWeight, Is.Null);
        }

        [Test]
        public void GivenTransmission_ThenItIsThinWalledUnlessTheVolumeHasThickness_AndTintedByTheBaseColour()
        {
            var thin = Surface("{\"pbrMetallicRoughness\":{\"baseColorFactor\":[0.5,1,0.5,1],\"metallicFactor\":0},\"extensions\":{\"KHR_materials_transmission\":{\"transmissionFactor\":0.9,\"transmissionTexture\":{\"index\":1}}}}");
            GltfTestSupport.AreClose(thin.TransmissionWeight!.Constant, 0.9f);
            Assert.That(thin.TransmissionWeight.Texture!.Channel, Is.EqualTo(TextureChannel.Red));
            Assert.That(thin.ThinWalled, Is.True);
            GltfTestSupport.AreClose(thin.TransmissionColor!.Constant, 0.5f, 1, 0.5f);

            var solid = Surface("{\"pbrMetallicRoughness\":{\"metallicFactor\":0},\"extensions\":{\"KHR_materials_transmission\":{\"transmissionFactor\":1},"
                                + "\"KHR_materials_ior\":{\"ior\":1.33},\"KHR_materials_specular\":{\"specularColorFactor\":[2,2,2]},"
                                + "\"KHR_materials_volume\":{\"thicknessFactor\":0.5,\"attenuationDistance\":1,\"attenuationColor\":[0.25,1,1]}}}");
            Assert.That(solid.ThinWalled, Is.False);
            GltfTestSupport.AreClose(solid.TransmissionColor!.Constant, 0.5f, 1, 1);
            Assert.That(IorOf(solid), Is.EqualTo(1.33f).Within(1e-4f), "a refracting solid keeps its IOR for the refraction");
            GltfTestSupport.AreClose(solid.SpecularColor!.Constant, 2, 2, 2);

            Assert.That(Surface("{\"extensions\":{\"KHR_materials_transmission\":{}}}").TransmissionWeight, Is.Null, "transmissionFactor defaults to 0");
        }

        [Test]
        public void GivenClearcoat_ThenFactorTimesRedAndRoughnessTimesGreen_WithIor15()
        {
            var s = Surface("{\"extensions\":{\"KHR_materials_clearcoat\":{\"clearcoatFactor\":0.7,\"clearcoatTexture\":{\"index\":1},"
                            + "\"clearcoatRoughnessFactor\":0.3,\"clearcoatRoughnessTexture\":{\"index\":1},\"clearcoatNormalTexture\":{\"index\":2,\"scale\":0.5}}}}");
            GltfTestSupport.AreClose(s.CoatWeight!.Constant, 0.7f);
            Assert.That(s.CoatWeight.Texture!.Channel, Is.EqualTo(TextureChannel.Red));
            GltfTestSupport.AreClose(s.CoatRoughness!.Constant, 0.3f);
            Assert.That(s.CoatRoughness.Texture!.Channel, Is.EqualTo(TextureChannel.Green));
            GltfTestSupport.AreClose(s.CoatIor!.Constant, 1.5f);
            Assert.That(s.CoatNormal!.Strength, Is.EqualTo(0.5f));
            Assert.That(Surface("{\"extensions\":{\"KHR_materials_clearcoat\":{\"clearcoatTexture\":{\"index\":1}}}}").CoatWeight, Is.Null, "clearcoatFactor defaults to 0");
        }

        [Test]
        public void GivenSheen_ThenColourTimesTextureAndRoughnessTimesAlpha()
        {
            var s = Surface("{\"extensions\":{\"KHR_materials_sheen\":{\"sheenColorFactor\":[1,0.5,0.5],\"sheenColorTexture\":{\"index\":3},\"sheenRoughnessFactor\":0.6,\"sheenRoughnessTexture\":{\"index\":1}}}}");
            GltfTestSupport.AreClose(s.SheenColor!.Constant, 1, 0.5f, 0.5f);
            Assert.That(s.SheenColor.Texture!.ColorSpace, Is.EqualTo(ColorSpace.Srgb));
            GltfTestSupport.AreClose(s.SheenRoughness!.Constant, 0.6f);
            Assert.That(s.SheenRoughness.Texture!.Channel, Is.EqualTo(TextureChannel.Alpha));
            Assert.That(Surface("{\"extensions\":{\"KHR_materials_sheen\":{\"sheenRoughnessFactor\":0.6}}}").SheenColor, Is.Null, "sheenColorFactor defaults to black");
            var rough = Surface("{\"extensions\":{\"KHR_materials_sheen\":{\"sheenColorFactor\":[1,1,1]}}}");
            GltfTestSupport.AreClose(rough.SheenRoughness!.Constant, 0);
        }

        [Test]
        public void GivenAnisotropyAndIridescence_ThenTheSwatchSaysItDrawsNeither()
        {
            var swatch = Draw("{\"extensions\":{\"KHR_materials_anisotropy\":{\"anisotropyStrength\":0.8},\"KHR_materials_iridescence\":{\"iridescenceFactor\":1}}}");
            Assert.That(swatch.Notes, Has.Some.Contains("anisotropy"));
            Assert.That(swatch.Notes, Has.Some.Contains("thin film"));
        }

        [Test]
        public void GivenUnlit_ThenTheBaseColourIsShownAsItIs_LitByNothing()
        {
            var appearance = Read("{\"pbrMetallicRoughness\":{\"baseColorFactor\":[0.2,0.6,0.4,1]},\"emissiveFactor\":[1,1,1],"
                                  + "\"extensions\":{\"KHR_materials_unlit\":{},\"KHR_materials_clearcoat\":{\"clearcoatFactor\":1}}}");
            Assert.That(appearance.PbrModel, Is.SameAs(GltfSourceAppearance.Unlit));
            var s = appearance.Pbr!;
            GltfTestSupport.AreClose(s.EmissionColor!.Constant, 0.2f, 0.6f, 0.4f);
            Assert.That(s.CoatWeight, Is.Null, "unlit excludes the other extensions");
            var swatch = SwatchRenderer.Render(s, appearance.PbrModel!, s_NoImages);
            var centre = At(swatch, 0.5, 0.5);
            var rim = At(swatch, 0.5, 0.2);
            for (var i = 0; i < 3; i++) Assert.That(rim[i], Is.EqualTo(centre[i]).Within(1e-4f), "no shading, no highlight");
            Assert.That(centre[1], Is.EqualTo(0.6f).Within(1e-3f), "the colour itself (factors are linear)");
        }

        [Test]
        public void GivenSpecularGlossiness_ThenDiffuseIsTheBase_SpecularIsF0_AndRoughnessIsOneMinusGlossiness()
        {
            var appearance = Read("{\"extensions\":{\"KHR_materials_pbrSpecularGlossiness\":{\"diffuseFactor\":[0.5,0.4,0.3,1],"
                                  + "\"specularFactor\":[0.2,0.1,0.1],\"glossinessFactor\":0.7},\"KHR_materials_sheen\":{\"sheenColorFactor\":[1,1,1]}}}");
            Assert.That(appearance.PbrModel, Is.SameAs(GltfSourceAppearance.SpecularGlossiness));
            var s = appearance.Pbr!;
            GltfTestSupport.AreClose(s.BaseColor!.Constant, 0.5f, 0.4f, 0.3f);
            GltfTestSupport.AreClose(s.Metalness!.Constant, 0);
            Assert.That(IorOf(s), Is.EqualTo(IorOf(0.2)).Within(1e-3f), "F0's peak");
            GltfTestSupport.AreClose(s.SpecularColor!.Constant, 1, 0.5f, 0.5f);
            GltfTestSupport.AreClose(s.SpecularRoughness!.Constant, 0.3f);
            Assert.That(s.SheenColor, Is.Null, "specular-glossiness excludes the metal-rough extensions");

            var mapped = Surface("{\"alphaMode\":\"BLEND\",\"extensions\":{\"KHR_materials_pbrSpecularGlossiness\":{\"diffuseTexture\":{\"index\":0},\"specularGlossinessTexture\":{\"index\":3}}}}");
            Assert.That(mapped.SpecularRoughness!.Texture!.Channel, Is.EqualTo(TextureChannel.Alpha));
            Assert.That(mapped.SpecularRoughness.Texture.Invert, Is.True, "roughness = 1 - glossiness");
            Assert.That(mapped.SpecularColor!.Texture!.ColorSpace, Is.EqualTo(ColorSpace.Srgb));
            Assert.That(GltfTestSupport.FileOf(mapped.Opacity), Is.EqualTo("t0.png"), "alpha is the diffuse map's");
        }

        [Test]
        public void GivenSpecularGlossinessWithBlackSpecular_ThenF0IsZeroButTheGrazingFresnelRemains()
        {
            var s = Surface("{\"extensions\":{\"KHR_materials_pbrSpecularGlossiness\":{\"specularFactor\":[0,0,0]}}}");
            Assert.That(IorOf(s), Is.EqualTo(1f).Within(1e-5f));
            GltfTestSupport.AreClose(s.SpecularColor!.Constant, 1, 1, 1);
        }

        // ---- formats and junk ----

        [Test]
        public void GivenAnotherFormat_ThenTheReaderDeclines()
        {
            Assert.That(s_Reader.Read(new SourceMaterial("m", "mtl", SourceLocation.None)), Is.Null);
            Assert.That(s_Reader.Read(new SourceMaterial("m", "GLTF", SourceLocation.None)), Is.Not.Null, "GLB files are read as format gltf too");
        }

        [Test]
        public void GivenJunkValues_ThenTheSpecificationsDefaultsStandIn_AndTheSwatchIsFinite()
        {
            var m = new SourceMaterial("junk", "gltf", SourceLocation.None);
            void Add(string name, SourceValue value) => m.Properties.Add(new SourceProperty(name, value, SourceLocation.None));
            Add("pbrMetallicRoughness.baseColorFactor", SourceValue.Of("red"));
            Add("pbrMetallicRoughness.metallicFactor", SourceValue.Of(double.NaN));
            Add("pbrMetallicRoughness.roughnessFactor", SourceValue.Of(double.PositiveInfinity));
            Add("emissiveFactor", SourceValue.Of(1.0));
            Add("alphaMode", SourceValue.Of(2.0));
            Add("alphaCutoff", SourceValue.Of(-1.0));
            Add("KHR_materials_ior.ior", SourceValue.Of(-3.0));
            Add("KHR_materials_specular.specularColorFactor", SourceValue.Of(double.NaN, 5, -1));
            Add("KHR_materials_transmission.transmissionFactor", SourceValue.Of(7.0));
            Add("KHR_materials_volume.thicknessFactor", SourceValue.Of(1.0));
            Add("KHR_materials_volume.attenuationDistance", SourceValue.Of(0.0));
            Add("KHR_materials_sheen.sheenColorFactor", SourceValue.Of(double.NaN, double.NaN, double.NaN));
            m.Textures.Add(new SourceTexture("normalTexture", "gone.png", SourceLocation.None) { Strength = double.NaN, UvScale = new[] { double.NaN } });
            m.Textures.Add(new SourceTexture("pbrMetallicRoughness.baseColorTexture", "also gone.png", SourceLocation.None) { UvRotation = double.NaN });

            var appearance = s_Reader.Read(m)!;
            var s = appearance.Pbr!;
            GltfTestSupport.AreClose(s.BaseColor!.Constant, 1, 1, 1);
            GltfTestSupport.AreClose(s.Metalness!.Constant, 1);
            GltfTestSupport.AreClose(s.SpecularRoughness!.Constant, 1);
            Assert.That(s.EmissionColor, Is.Null, "a one-component emissiveFactor is no colour");
            Assert.That(s.Opacity, Is.Null, "a numeric alphaMode is no mode: OPAQUE");
            Assert.That(s.Normal!.Strength, Is.EqualTo(1f));
            Assert.That(s.BaseColor.Texture!.Transform.IsIdentity, Is.True);
            Assert.That(s.TransmissionWeight!.Constant, Is.EqualTo(new[] { 1f }), "clamped into 0..1");
            Assert.That(s.SheenColor, Is.Null);
            var swatch = SwatchRenderer.Render(s, appearance.PbrModel!, s_NoImages);
            Assert.That(swatch.Linear.All(v => !float.IsNaN(v) && !float.IsInfinity(v)), Is.True);
            Assert.That(swatch.Notes, Has.Some.Contains("gone.png"), "missing files are drawn without, and said so");
        }
    }
}

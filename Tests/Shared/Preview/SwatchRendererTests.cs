using System.Linq;
using MaterialConverter.Model.Surface;
using MaterialConverter.Octane.Building;
using MaterialConverter.Octane.Catalogue;
using MaterialConverter.Octane.Graph;
using MaterialConverter.Preview;
using NUnit.Framework;
using static MaterialConverter.Tests.Preview.PreviewTestSupport;

namespace MaterialConverter.Tests.Preview
{
    /// <summary>The swatch renderer: determinism, the scene, and each shading feature changing the picture the way it should.</summary>
    [TestFixture]
    public class SwatchRendererTests
    {
        private static readonly MemoryTextureSource s_NoImages = new MemoryTextureSource();

        private static double Difference(Swatch a, Swatch b) => AppearanceDifference.Compare(a, b).Mean;

        [Test]
        public void GivenOneSurface_WhenRenderedTwice_ThenTheBytesAreIdentical()
        {
            var a = SwatchRenderer.Render(Plastic(), s_NoImages);
            var b = SwatchRenderer.Render(Plastic(), s_NoImages);
            Assert.That(a.Rgba, Is.EqualTo(b.Rgba));
            Assert.That(SwatchPng.Encode(a), Is.EqualTo(SwatchPng.Encode(b)));
        }

        [Test]
        public void GivenDefaultOptions_ThenTheSwatchIs128SquareWithTheSphereInTheMiddleAndBackdropInTheCorners()
        {
            var swatch = SwatchRenderer.Render(Plastic(), s_NoImages);
            Assert.That(swatch.Width, Is.EqualTo(128));
            Assert.That(swatch.Height, Is.EqualTo(128));
            Assert.That(swatch.Coverage[64 * 128 + 64], Is.True);
            Assert.That(swatch.Coverage[0], Is.False);
            var covered = swatch.Coverage.Count(c => c) / (double)swatch.Coverage.Length;
            Assert.That(covered, Is.InRange(0.35, 0.65), "the sphere fills most of the frame");
            Assert.That(swatch.Model, Does.Contain("Universal"));
        }

        [Test]
        public void GivenAnOtherSize_ThenTheSwatchHasThatSize()
        {
            var swatch = SwatchRenderer.Render(Plastic(), s_NoImages, new SwatchOptions { Width = 64, Height = 48 });
            Assert.That(swatch.Rgba.Length, Is.EqualTo(64 * 48 * 4));
        }

        [Test]
        public void GivenHalfOpacity_ThenTheCheckerShowsThroughTheSphere()
        {
            // A black, non-reflective sphere: whatever varies across it is the backdrop seen through it.
            var opaque = Plastic(0, 0, 0);
            opaque.SpecularWeight = SurfaceInput.Scalar(0, Origin);
            var faded = Plastic(0, 0, 0);
            faded.SpecularWeight = SurfaceInput.Scalar(0, Origin);
            faded.Opacity = SurfaceInput.Scalar(0.4f, Origin);
            Assert.That(RowVariance(SwatchRenderer.Render(faded, s_NoImages), 0.5), Is.GreaterThan(1e-3));
            Assert.That(RowVariance(SwatchRenderer.Render(opaque, s_NoImages), 0.5), Is.LessThan(1e-6));
        }

        [Test]
        public void GivenThinWalledTransmission_ThenTheBackdropShowsThroughTinted()
        {
            // Universal's albedo and transmission are separate layers: coloured glass has a black albedo (Octane's manual).
            var glass = Plastic(0, 0, 0, 0);
            glass.TransmissionWeight = SurfaceInput.Scalar(1, Origin);
            glass.TransmissionColor = SurfaceInput.Color(0.2f, 1, 0.2f, Origin);
            glass.ThinWalled = true;
            var swatch = SwatchRenderer.Render(glass, s_NoImages);
            Assert.That(RowVariance(swatch, 0.6), Is.GreaterThan(1e-4), "the checker is visible");
            var c = At(swatch, 0.55, 0.6);
            Assert.That(c[1], Is.GreaterThan(2 * c[0]), "tinted green");
        }

        [Test]
        public void GivenSolidTransmission_ThenItDiffersFromThinWall()
        {
            var solid = Plastic(1, 1, 1, 0);
            solid.TransmissionWeight = SurfaceInput.Scalar(1, Origin);
            var thin = Plastic(1, 1, 1, 0);
            thin.TransmissionWeight = SurfaceInput.Scalar(1, Origin);
            thin.ThinWalled = true;
            Assert.That(Difference(SwatchRenderer.Render(solid, s_NoImages), SwatchRenderer.Render(thin, s_NoImages)), Is.GreaterThan(2), "refraction bends the backdrop");
        }

        [Test]
        public void GivenEmission_ThenTheSphereIsBrighterInTheEmittedColour()
        {
            var glowing = Plastic(0.1f, 0.1f, 0.1f);
            glowing.EmissionColor = SurfaceInput.Color(1, 0.4f, 0, Origin);
            glowing.EmissionStrength = SurfaceInput.Scalar(1, Origin);
            var c = At(SwatchRenderer.Render(glowing, s_NoImages), 0.5, 0.8);
            var dark = At(SwatchRenderer.Render(Plastic(0.1f, 0.1f, 0.1f), s_NoImages), 0.5, 0.8);
            Assert.That(c[0], Is.GreaterThan(dark[0] + 0.8));
            Assert.That(c[0], Is.GreaterThan(c[2] * 3));
        }

        [Test]
        public void GivenAMetal_ThenItsReflectionTakesTheBaseColourAndItsDiffuseIsGone()
        {
            var gold = Plastic(1, 0.6f, 0.1f, 0.4f);
            gold.Metalness = SurfaceInput.Scalar(1, Origin);
            var dielectric = Plastic(1, 0.6f, 0.1f, 0.4f);
            var metal = SwatchRenderer.Render(gold, s_NoImages);
            Assert.That(Difference(metal, SwatchRenderer.Render(dielectric, s_NoImages)), Is.GreaterThan(5));
            var c = At(metal, 0.5, 0.25);
            Assert.That(c[0], Is.GreaterThan(c[2] * 2), "the reflection is gold, not white");
        }

        [Test]
        public void GivenHigherRoughness_ThenTheKeyHighlightIsDimmerAndWider()
        {
            var sharp = SwatchRenderer.Render(Plastic(0.1f, 0.1f, 0.1f, 0.15f), s_NoImages);
            var rough = SwatchRenderer.Render(Plastic(0.1f, 0.1f, 0.1f, 0.7f), s_NoImages);
            var peakSharp = Enumerable.Range(0, sharp.Width * sharp.Height).Max(i => sharp.Linear[i * 3 + 1]);
            var peakRough = Enumerable.Range(0, rough.Width * rough.Height).Max(i => rough.Linear[i * 3 + 1]);
            Assert.That(peakSharp, Is.GreaterThan(2 * peakRough));
        }

        [Test]
        public void GivenEnergyPreservation_ThenARoughMetalIsBrighterThanSingleScatterGgx()
        {
            var metal = Plastic(0.9f, 0.9f, 0.9f, 0.9f);
            metal.Metalness = SurfaceInput.Scalar(1, Origin);
            var preserving = MeanLuminance(SwatchRenderer.Render(metal, PbrShadingModel.Universal, s_NoImages));
            var singleScatter = new PbrShadingModel("single-scatter GGX", DiffuseModel.Lambert, false, false, 0.7f, 0.0632f, false);
            var single = MeanLuminance(SwatchRenderer.Render(metal, singleScatter, s_NoImages));
            Assert.That(preserving, Is.GreaterThan(single * 1.05));
        }

        [Test]
        public void GivenAStandardSurfaceGraphWithDiffuseRoughness_ThenOrenNayarDrawsItFlatterThanLambert()
        {
            Swatch Draw(float diffuseRoughness)
            {
                var material = new OctaneNode(OctaneNodeTypes.StandardSurface, "matte");
                material.SetPin("baseColor", OctaneValueNodes.Rgb(0.8f, 0.8f, 0.8f));
                material.SetPin("base", OctaneValueNodes.Grayscale(1));
                material.SetPin("specular", OctaneValueNodes.Grayscale(0));
                material.SetPin("diffuseRoughness", OctaneValueNodes.Grayscale(diffuseRoughness));
                var graph = new OctaneGraph("matte");
                graph.Add(material);
                return SwatchRenderer.Render(graph, s_NoImages);
            }
            var smooth = Draw(0);
            var rough = Draw(1);
            Assert.That(rough.Model, Does.Contain("Oren-Nayar"), "Standard surface's default diffuse BSDF (catalogue)");
            Assert.That(Difference(smooth, rough), Is.GreaterThan(1));
            var lambert = SwatchRenderer.Render(new SurfaceDescription("matte") { BaseColor = SurfaceInput.Color(0.8f, 0.8f, 0.8f, Origin), SpecularWeight = SurfaceInput.Scalar(0, Origin) }, s_NoImages);
            Assert.That(Difference(smooth, lambert), Is.LessThan(0.01), "Oren-Nayar at roughness 0 is Lambert");
        }

        [Test]
        public void GivenACoat_ThenAShiftedSharpHighlightAppearsOverARoughBase()
        {
            var bare = Plastic(0.05f, 0.2f, 0.05f, 0.8f);
            var coated = Plastic(0.05f, 0.2f, 0.05f, 0.8f);
            coated.CoatWeight = SurfaceInput.Scalar(1, Origin);
            coated.CoatRoughness = SurfaceInput.Scalar(0.05f, Origin);
            var a = SwatchRenderer.Render(bare, s_NoImages);
            var b = SwatchRenderer.Render(coated, s_NoImages);
            var peakBare = Enumerable.Range(0, a.Width * a.Height).Max(i => a.Linear[i * 3]);
            var peakCoated = Enumerable.Range(0, b.Width * b.Height).Max(i => b.Linear[i * 3]);
            Assert.That(peakCoated, Is.GreaterThan(3 * peakBare));
        }

        [Test]
        public void GivenSheen_ThenTheRimBrightens()
        {
            var velvet = Plastic(0.3f, 0.02f, 0.1f, 0.8f);
            velvet.SheenWeight = SurfaceInput.Scalar(1, Origin);
            velvet.SheenColor = SurfaceInput.Color(1, 1, 1, Origin);
            velvet.SheenRoughness = SurfaceInput.Scalar(0.3f, Origin);
            Assert.That(Difference(SwatchRenderer.Render(velvet, s_NoImages), SwatchRenderer.Render(Plastic(0.3f, 0.02f, 0.1f, 0.8f), s_NoImages)), Is.GreaterThan(2));
        }

        [Test]
        public void GivenAFlatNormalMap_ThenNothingChanges_AndAStripedOneChangesTheShading()
        {
            var images = new MemoryTextureSource()
                .Add("flat.png", MemoryTextureSource.Solid(4, 4, 128, 128, 255))
                .Add("tilted.png", MemoryTextureSource.Solid(4, 4, 200, 128, 220));
            var flat = Plastic();
            flat.Normal = new NormalMapInput(new TextureReference("flat.png", ColorSpace.Linear), 1, NormalConvention.OpenGl, Origin);
            var tilted = Plastic();
            tilted.Normal = new NormalMapInput(new TextureReference("tilted.png", ColorSpace.Linear), 1, NormalConvention.OpenGl, Origin);
            var plain = SwatchRenderer.Render(Plastic(), images);
            Assert.That(Difference(plain, SwatchRenderer.Render(flat, images)), Is.LessThan(0.5));
            Assert.That(Difference(plain, SwatchRenderer.Render(tilted, images)), Is.GreaterThan(2));
        }

        [Test]
        public void GivenADirectXNormalMap_ThenItShadesLikeTheFlippedOpenGlMap()
        {
            var images = new MemoryTextureSource()
                .Add("gl.png", MemoryTextureSource.Solid(4, 4, 128, 200, 220))
                .Add("dx.png", MemoryTextureSource.Solid(4, 4, 128, 56, 220));
            var gl = Plastic();
            gl.Normal = new NormalMapInput(new TextureReference("gl.png", ColorSpace.Linear), 1, NormalConvention.OpenGl, Origin);
            var dx = Plastic();
            dx.Normal = new NormalMapInput(new TextureReference("dx.png", ColorSpace.Linear), 1, NormalConvention.DirectX, Origin);
            Assert.That(Difference(SwatchRenderer.Render(gl, images), SwatchRenderer.Render(dx, images)), Is.LessThan(0.6));
        }

        [Test]
        public void GivenABumpMap_ThenStripesAppearInTheShading()
        {
            var images = new MemoryTextureSource().Add("bump.png", MemoryTextureSource.Stripes(64, 64, 4));
            var bumped = Plastic(0.5f, 0.5f, 0.5f);
            bumped.Bump = new BumpInput(new TextureReference("bump.png", ColorSpace.Linear), 0.001f, Origin);
            var swatch = SwatchRenderer.Render(bumped, images);
            Assert.That(Difference(swatch, SwatchRenderer.Render(Plastic(0.5f, 0.5f, 0.5f), images)), Is.GreaterThan(0.5));
            var flat = Plastic(0.5f, 0.5f, 0.5f);
            flat.Bump = new BumpInput(new TextureReference("bump.png", ColorSpace.Linear), 0, Origin);
            Assert.That(Difference(SwatchRenderer.Render(flat, images), SwatchRenderer.Render(Plastic(0.5f, 0.5f, 0.5f), images)), Is.Zero, "height 0 is no bump");
        }

        [Test]
        public void GivenAUvOffsetOfHalf_ThenATwoColourTextureSwapsSides()
        {
            var rgba = new byte[] { 255, 0, 0, 255, 0, 0, 255, 255 };
            var images = new MemoryTextureSource().Add("two.png", TextureImage.FromRgba8(2, 1, rgba));
            SurfaceDescription With(UvTransform transform)
            {
                var s = new SurfaceDescription("t");
                s.BaseColor = SurfaceInput.FromTexture(new TextureReference("two.png", ColorSpace.Srgb) { Transform = transform, Clamp = true }, Origin);
                return s;
            }
            var plain = SwatchRenderer.Render(With(UvTransform.Identity), images);
            var shifted = SwatchRenderer.Render(With(new UvTransform(1, 1, 0.5f, 0, 0)), images);
            var left = At(plain, 0.3, 0.5);
            Assert.That(left[0], Is.GreaterThan(left[2]), "left half red");
            var shiftedLeft = At(shifted, 0.3, 0.5);
            Assert.That(shiftedLeft[2], Is.GreaterThan(shiftedLeft[0]), "the offset brings blue to the left (clamped beyond)");
        }

        [Test]
        public void GivenWrapVersusClamp_WhenScaledDown_ThenOnlyWrapRepeatsTheTexture()
        {
            var images = new MemoryTextureSource().Add("stripes.png", MemoryTextureSource.Stripes(8, 8, 4));
            SurfaceDescription With(bool clamp)
            {
                var s = new SurfaceDescription("t");
                s.BaseColor = SurfaceInput.FromTexture(new TextureReference("stripes.png", ColorSpace.Srgb) { Transform = new UvTransform(4, 4, 0, 0, 0), Clamp = clamp }, Origin);
                return s;
            }
            Assert.That(RowVariance(SwatchRenderer.Render(With(false), images), 0.5), Is.GreaterThan(2 * RowVariance(SwatchRenderer.Render(With(true), images), 0.5)));
        }

        [Test]
        public void GivenAnUndecodableTexture_ThenAFlatPlaceholderIsDrawnAndTheCornerIsMarked()
        {
            var s = new SurfaceDescription("t");
            s.BaseColor = SurfaceInput.FromTexture(new TextureReference("albedo.exr", ColorSpace.Srgb), Origin);
            var swatch = SwatchRenderer.Render(s, new MemoryTextureSource());
            Assert.That(swatch.HasPlaceholder, Is.True);
            Assert.That(swatch.MissingImages.Single().Key, Is.EqualTo("albedo.exr"));
            Assert.That(swatch.MissingImages.Single().Value, Is.EqualTo(MemoryTextureSource.Refusal));
            var corner = ((swatch.Width - 2) + swatch.Width) * 4;
            Assert.That(new[] { swatch.Rgba[corner], swatch.Rgba[corner + 1], swatch.Rgba[corner + 2] }, Is.EqualTo(new byte[] { 255, 140, 0 }).Or.EqualTo(new byte[] { 20, 20, 20 }));
            Assert.That(swatch.Notes, Has.Some.Contains("placeholder"));
        }

        [Test]
        public void GivenAMissingTexture_ThenItIsLeftOutAndTheConstantStays_AsTheBuilderDoes()
        {
            var s = new SurfaceDescription("t");
            s.BaseColor = SurfaceInput.Product(new[] { 0.1f, 0.5f, 0.1f }, new TextureReference("gone.png", ColorSpace.Srgb) { IsMissing = true }, Origin);
            var images = new MemoryTextureSource();
            var swatch = SwatchRenderer.Render(s, images);
            Assert.That(swatch.HasPlaceholder, Is.False);
            Assert.That(images.Loads, Is.Zero, "a file the resolver did not find is not asked for");
            Assert.That(swatch.Notes, Has.Some.EqualTo("'gone.png' not found: drawn without it"));
            Assert.That(AppearanceDifference.Compare(swatch, SwatchRenderer.Render(Plastic(0.1f, 0.5f, 0.1f, 0.0632f), new MemoryTextureSource())).Mean, Is.LessThan(0.01));
        }

        [Test]
        public void GivenAnSrgbColourMap_ThenItIsDecodedToLinear_AndALinearDataMapIsNot()
        {
            var images = new MemoryTextureSource().Add("grey.png", MemoryTextureSource.Solid(2, 2, 128, 128, 128));
            var asColour = new SurfaceDescription("c") { BaseColor = SurfaceInput.FromTexture(new TextureReference("grey.png", ColorSpace.Srgb), Origin) };
            var asData = new SurfaceDescription("d") { BaseColor = SurfaceInput.FromTexture(new TextureReference("grey.png", ColorSpace.Linear), Origin) };
            var colour = At(SwatchRenderer.Render(asColour, images), 0.5, 0.75);
            var data = At(SwatchRenderer.Render(asData, images), 0.5, 0.75);
            Assert.That(data[1] / colour[1], Is.EqualTo(0.502 / 0.2158).Within(0.15), "sRGB 128 is linear 0.216");
        }

        [Test]
        public void GivenAHugeImage_ThenItIsReducedToTheSampleLimit()
        {
            var image = TextureImage.FromRgba8(2048, 1024, new byte[2048 * 1024 * 4]);
            Assert.That(image.Width, Is.EqualTo(TextureImage.MaxSize));
            Assert.That(image.Height, Is.EqualTo(TextureImage.MaxSize / 2));
        }

        [Test]
        public void GivenACachingSource_WhenAnImageIsAskedTwice_ThenItIsLoadedOnce()
        {
            var inner = new MemoryTextureSource().Add("a.png", MemoryTextureSource.Solid(1, 1, 1, 2, 3));
            var cache = new CachingTextureSource(inner);
            Assert.That(cache.Load("a.png", out _), Is.SameAs(cache.Load("a.png", out _)));
            Assert.That(cache.Load("b.png", out var problem), Is.Null);
            Assert.That(cache.Load("b.png", out problem), Is.Null);
            Assert.That(problem, Is.EqualTo(MemoryTextureSource.Refusal));
            Assert.That(inner.Loads, Is.EqualTo(2));
        }

        [Test]
        public void GivenACachingSourceOverItsBudget_ThenTheLeastRecentlyUsedImageIsDecodedAgain()
        {
            var inner = new MemoryTextureSource()
                .Add("a.png", MemoryTextureSource.Solid(16, 16, 1, 2, 3))
                .Add("b.png", MemoryTextureSource.Solid(16, 16, 1, 2, 3))
                .Add("c.png", MemoryTextureSource.Solid(16, 16, 1, 2, 3));
            // Room for two 16 x 16 images as they are held before anything samples them (their RGBA bytes, 1 KiB each).
            var cache = new CachingTextureSource(inner, 2 * 16 * 16 * 4);
            cache.Load("a.png", out _);
            cache.Load("b.png", out _);
            cache.Load("a.png", out _);
            cache.Load("c.png", out _);
            Assert.That(inner.Loads, Is.EqualTo(3));
            cache.Load("a.png", out _);
            Assert.That(inner.Loads, Is.EqualTo(3), "a was used last before c: still cached");
            cache.Load("b.png", out _);
            Assert.That(inner.Loads, Is.EqualTo(4), "b was the least recently used: decoded again");
        }

        [Test]
        public void GivenThePngEncoder_ThenTheFileStartsWithThePngSignatureAndEndsWithIend()
        {
            var png = SwatchPng.Encode(SwatchRenderer.Render(Plastic(), s_NoImages));
            Assert.That(png.Take(8), Is.EqualTo(new byte[] { 137, 80, 78, 71, 13, 10, 26, 10 }));
            Assert.That(System.Text.Encoding.ASCII.GetString(png, png.Length - 8, 4), Is.EqualTo("IEND"));
        }
    }
}

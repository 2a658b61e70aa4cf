using System.Collections.Generic;
using System.Threading;
using System.Threading.Tasks;
using MaterialConverter.Preview;
using NUnit.Framework;

namespace MaterialConverter.Tests.Preview
{
    /// <summary>What the preview keeps of images and swatches: as small as a swatch needs, decoded once, pixels dropped once drawn.</summary>
    [TestFixture]
    public class TextureMemoryTests
    {
        [TestCase(512, 512, 215, 2)]
        [TestCase(1024, 1024, 215, 4)]
        [TestCase(2048, 1024, 0, 4)]
        [TestCase(300, 300, 215, 1)]
        [TestCase(512, 256, 215, 1)]
        [TestCase(4096, 4096, 215, 16)]
        public void GivenAnImageSize_ThenTheReductionKeepsATexelPerSwatchPixelAndNoMore(int width, int height, int needed, int factor)
        {
            Assert.That(TextureImage.ReductionFactor(width, height, needed), Is.EqualTo(factor));
        }

        [Test]
        public void GivenTheDefaultSwatch_ThenItNeedsOneTexelPerPixelWhereTheSphereShowsMostOfAMap()
        {
            // pi x 128 / (2 x 0.36 x 2.6): half the sphere's circumference in pixels.
            Assert.That(new SwatchOptions().TexelsNeeded, Is.EqualTo(215));
        }

        [Test]
        public void GivenRowsStreamedIntoTheBuilder_ThenTheImageIsTheirBlockAverage()
        {
            var builder = new TextureImageBuilder(4, 2, 1);
            Assert.That(builder.Factor, Is.EqualTo(2), "a 4 x 2 image keeps 1 texel a side at factor 2");
            builder.AddRow(new byte[] { 0, 0, 0, 255, 100, 0, 0, 255, 10, 10, 10, 255, 20, 20, 20, 255 });
            builder.AddRow(new byte[] { 0, 0, 0, 255, 101, 0, 0, 255, 30, 30, 30, 255, 40, 40, 40, 255 });
            var image = builder.Build();
            Assert.That((image.Width, image.Height), Is.EqualTo((2, 1)));
            Assert.That(image.Pixels, Is.EqualTo(new[] { 50f / 255, 0, 0, 1, 25f / 255, 25f / 255, 25f / 255, 1 }).Within(1e-6));
        }

        [Test]
        public void GivenManyThreadsAskingForOneImage_ThenItIsDecodedOnceAndReduced()
        {
            var inner = new CountingSource(MemoryTextureSource.Solid(512, 512, 200, 100, 50));
            var cache = new CachingTextureSource(inner, CachingTextureSource.DefaultBudgetBytes, 215);
            var images = new TextureImage?[16];
            Parallel.For(0, images.Length, i => images[i] = cache.Load("a.png", out _));
            Assert.That(inner.Loads, Is.EqualTo(1));
            Assert.That(images, Has.All.SameAs(images[0]));
            Assert.That(images[0]!.Width, Is.EqualTo(256));
        }

        [Test]
        public void GivenABudgetForOneImage_WhenASecondIsLoaded_ThenTheFirstIsEvictedAndDecodedAgain()
        {
            var inner = new CountingSource(MemoryTextureSource.Solid(64, 64, 1, 2, 3));
            // 64 x 64 RGBA bytes (16 KB) fit; two do not.
            var cache = new CachingTextureSource(inner, 20000);
            cache.Load("a.png", out _);
            cache.Load("b.png", out _);
            cache.Load("a.png", out _);
            Assert.That(inner.Loads, Is.EqualTo(3));
        }

        [Test]
        public void GivenADrawnSwatch_WhenItsPixelsAreDropped_ThenOnlyItsStoredPngAndMeanColourRemain()
        {
            var swatch = SwatchRenderer.Render(new MaterialConverter.Model.Surface.SurfaceDescription("plain"), new MemoryTextureSource());
            var mean = swatch.MeanColor;
            var expected = SwatchPng.Encode(swatch);
            var store = new ListStore();
            swatch.DropPixels(store);
            Assert.That(swatch.HasPixels, Is.False);
            Assert.That(swatch.File, Is.EqualTo("swatch-0.png"));
            Assert.That(store.Stored, Has.Count.EqualTo(1));
            Assert.That(store.Stored[0], Is.EqualTo(expected));
            Assert.That(swatch.MeanColor, Is.EqualTo(mean));
            Assert.That(() => swatch.Rgba, Throws.InvalidOperationException);
            swatch.DropPixels(store);
            Assert.That(store.Stored, Has.Count.EqualTo(1), "a second drop stores nothing");
        }

        private sealed class ListStore : ISwatchStore
        {
            public List<byte[]> Stored { get; } = new List<byte[]>();

            public string Store(byte[] png)
            {
                Stored.Add(png);
                return "swatch-" + (Stored.Count - 1) + ".png";
            }
        }

        private sealed class CountingSource : ITextureSource
        {
            private readonly TextureImage m_Image;
            private int m_Loads;

            public CountingSource(TextureImage image) => m_Image = image;

            public int Loads => m_Loads;

            public TextureImage? Load(string path, out string? problem)
            {
                Interlocked.Increment(ref m_Loads);
                Thread.Sleep(5);
                problem = null;
                return m_Image;
            }
        }
    }
}

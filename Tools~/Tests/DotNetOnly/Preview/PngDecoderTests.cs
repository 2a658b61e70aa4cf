using System;
using System.Linq;
using MaterialConverter.Cli;
using MaterialConverter.Preview;
using NUnit.Framework;
using StbImageSharp;

namespace MaterialConverter.Tests.Preview
{
    /// <summary>The CLI's own PNG decoder against StbImageSharp as the oracle, and what it keeps of a large image.</summary>
    [TestFixture]
    public class PngDecoderTests
    {
        private static byte[] Samples(int width, int height, int channels, int seed)
        {
            var samples = new byte[width * height * channels];
            var state = (uint)seed;
            for (var i = 0; i < samples.Length; i++)
            {
                state = state * 1664525u + 1013904223u;
                samples[i] = (byte)(state >> 24);
            }
            return samples;
        }

        [TestCase(0)]
        [TestCase(2)]
        [TestCase(4)]
        [TestCase(6)]
        public void GivenEveryFilterInOneImage_WhenDecodedUnreduced_ThenItMatchesStbImageSharp(int colourType)
        {
            var channels = colourType switch { 0 => 1, 2 => 3, 4 => 2, _ => 4 };
            var png = TestPng.Encode(13, 10, colourType, Samples(13, 10, channels, colourType + 7), y => y % 5);
            var outcome = PngDecoder.Decode(png, 0, long.MaxValue, out var image, out var problem);
            Assert.That(outcome, Is.EqualTo(PngDecoder.Outcome.Decoded), problem);
            var oracle = ImageResult.FromMemory(png, ColorComponents.RedGreenBlueAlpha);
            Assert.That((image!.Width, image.Height), Is.EqualTo((13, 10)));
            Assert.That(image.Pixels, Is.EqualTo(oracle.Data.Select(b => b * (1f / 255f)).ToArray()));
        }

        [TestCase(2, 1)]
        [TestCase(2, 2)]
        [TestCase(2, 3)]
        [TestCase(2, 7)]
        [TestCase(2, 64)]
        [TestCase(6, 1)]
        [TestCase(6, 3)]
        [TestCase(6, 5)]
        [TestCase(6, 61)]
        [TestCase(0, 9)]
        [TestCase(4, 9)]
        public void GivenRunsOfPaethRowsAmongTheOtherFilters_WhenDecodedUnreduced_ThenItMatchesStbImageSharp(int colourType, int width)
        {
            // Consecutive Paeth rows are unfiltered two at a time, in runs that can start on any row and cross the decoder's
            // reads: every row Paeth, then a seeded mix in which Paeth is the most common filter, as image editors write.
            var channels = colourType switch { 0 => 1, 2 => 3, 4 => 2, _ => 4 };
            const int height = 300;
            var random = new Random(width * 31 + colourType);
            var mix = new int[height];
            for (var y = 0; y < height; y++) mix[y] = random.Next(3) == 0 ? random.Next(4) : 4;
            foreach (var filters in new Func<int, int>[] { _ => 4, y => mix[y] })
            {
                var png = TestPng.Encode(width, height, colourType, Samples(width, height, channels, width + colourType), filters);
                Assert.That(PngDecoder.Decode(png, 0, long.MaxValue, out var image, out var problem), Is.EqualTo(PngDecoder.Outcome.Decoded), problem);
                var oracle = ImageResult.FromMemory(png, ColorComponents.RedGreenBlueAlpha);
                Assert.That(image!.Pixels, Is.EqualTo(oracle.Data.Select(b => b * (1f / 255f)).ToArray()));
            }
        }

        [Test]
        public void GivenA512PngForA128Swatch_WhenDecoded_ThenItIsTheBoxFilteredHalfOfTheFullDecode()
        {
            var needed = new SwatchOptions().TexelsNeeded;
            var png = TestPng.Noise(512, 512, 3);
            Assert.That(PngDecoder.Decode(png, needed, long.MaxValue, out var image, out _), Is.EqualTo(PngDecoder.Outcome.Decoded));
            var full = ImageResult.FromMemory(png, ColorComponents.RedGreenBlueAlpha);
            var reference = TextureImage.FromRgba8(512, 512, full.Data, needed);
            Assert.That((image!.Width, image.Height), Is.EqualTo((256, 256)), "the first level with a texel per swatch pixel (" + needed + ")");
            Assert.That(image.Pixels, Is.EqualTo(reference.Pixels));
        }

        [Test]
        public void GivenA512Png_WhenDecodedForASwatch_ThenTheFullSizeImageIsNeverAllocated()
        {
            // A smooth image compresses well, so what the decode allocates is its own working set, not the file.
            var samples = new byte[512 * 512 * 3];
            for (var i = 0; i < samples.Length; i++) samples[i] = (byte)(i / 1536);
            var png = TestPng.Encode(512, 512, 2, samples, _ => 2);
            PngDecoder.Decode(png, 215, long.MaxValue, out _, out _);
            var before = GC.GetAllocatedBytesForCurrentThread();
            Assert.That(PngDecoder.Decode(png, 215, long.MaxValue, out var image, out _), Is.EqualTo(PngDecoder.Outcome.Decoded));
            var allocated = GC.GetAllocatedBytesForCurrentThread() - before;
            const long fullRgba = 512 * 512 * 4;
            Assert.That(image!.Width, Is.EqualTo(256));
            Assert.That(allocated, Is.LessThan(fullRgba / 2), "the reduced image (256 KB) and a few rows, never the 1 MB full-size RGBA");
        }

        [Test]
        public void GivenATruncatedPng_ThenItFailsWithAReason()
        {
            var png = TestPng.Noise(64, 64, 1);
            var cut = png.Take(png.Length / 2).ToArray();
            Assert.That(PngDecoder.Decode(cut, 0, long.MaxValue, out var image, out var problem), Is.EqualTo(PngDecoder.Outcome.Failed));
            Assert.That(image, Is.Null);
            Assert.That(problem, Does.Contain("chunk").Or.Contain("damaged").Or.Contain("ends"));
        }

        [TestCase(1, 4096)]
        [TestCase(4096, 1)]
        [TestCase(3, 3000)]
        public void GivenAStripNarrowerThanTheReduction_WhenDecoded_ThenItIsOneBlockWideOnItsShortSide(int width, int height)
        {
            var samples = new byte[width * height * 3];
            for (var i = 0; i < samples.Length; i++) samples[i] = (byte)(i / 3 % 256);
            var png = TestPng.Encode(width, height, 2, samples);

            Assert.That(PngDecoder.Decode(png, 8, long.MaxValue, out var image, out var problem), Is.EqualTo(PngDecoder.Outcome.Decoded), problem);
            var full = TextureImage.FromRgba8(width, height, ImageResult.FromMemory(png, ColorComponents.RedGreenBlueAlpha).Data, 8);
            Assert.That((image!.Width, image.Height), Is.EqualTo((full.Width, full.Height)), "the streamed reduction and the in-memory one agree");
            Assert.That(Math.Min(image.Width, image.Height), Is.EqualTo(1), "the short side is one block");
            Assert.That(Math.Max(image.Width, image.Height), Is.LessThanOrEqualTo(TextureImage.MaxSize));
        }

        [Test]
        public void GivenMutatedPngs_WhenDecoded_ThenEachIsDecodedLeftToStbOrRefusedWithAReasonAndNoneThrows()
        {
            // Deterministic corruption of every filter type and colour layout: header fields, chunk lengths, the zlib stream,
            // filter bytes. A texture on disk can be any of these; the decoder must say so, never throw.
            var random = new Random(20261218);
            var outcomes = new int[3];
            foreach (var (colourType, paethOnly) in new[] { (0, false), (2, false), (4, false), (6, false), (2, true), (6, true) })
            {
                // Rows of every filter, and rows all Paeth (which the decoder takes two at a time).
                Func<int, int> filters = paethOnly ? _ => 4 : row => row % 5;
                var original = TestPng.Encode(24, 17, colourType, Samples(24, 17, new[] { 1, 0, 3, 0, 2, 0, 4 }[colourType], colourType), filters);
                for (var round = 0; round < 400; round++)
                {
                    var png = (byte[])original.Clone();
                    for (var k = 0; k < 1 + round % 6; k++) png[8 + random.Next(png.Length - 8)] = (byte)random.Next(256);
                    if (round % 7 == 0) png = png.Take(8 + random.Next(png.Length - 8)).ToArray();
                    var outcome = PngDecoder.Decode(png, random.Next(2) == 0 ? 0 : 8, 1 << 20, out var image, out var problem);
                    outcomes[(int)outcome]++;
                    if (outcome == PngDecoder.Outcome.Failed) Assert.That(problem, Is.Not.Null.And.Not.Empty, "a refusal says why");
                    else if (outcome == PngDecoder.Outcome.Decoded) Assert.That(image, Is.Not.Null);
                }
            }
            Assert.That(outcomes[(int)PngDecoder.Outcome.Failed], Is.GreaterThan(0), "some mutations are refused");
        }

        [Test]
        public void GivenAPngLargerThanTheLimit_ThenItIsRefusedBeforeDecoding()
        {
            var png = TestPng.Noise(64, 64, 2);
            Assert.That(PngDecoder.Decode(png, 0, 64 * 63, out _, out var problem), Is.EqualTo(PngDecoder.Outcome.Failed));
            Assert.That(problem, Does.Contain("64 x 64"));
        }
    }
}

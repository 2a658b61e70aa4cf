using System.Collections.Generic;
using System.Linq;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Source;
using MaterialConverter.Model.Textures;
using MaterialConverter.Readers.Mtl;
using NUnit.Framework;
using static MaterialConverter.Tests.Mtl.MtlTestText;

namespace MaterialConverter.Tests.Mtl
{
    /// <summary>Each map option with its arity, file names after options (spaces, quotes, '#'), and malformed options.</summary>
    [TestFixture]
    public class MtlMapOptionTests
    {
        private static SourceTexture Texture(string statement, out SourceMaterial material)
        {
            material = Single("newmtl m\n" + statement + "\n");
            Assert.That(material.Textures, Has.Count.EqualTo(1), statement);
            return material.Textures[0];
        }

        private static SourceTexture Texture(string statement)
        {
            var texture = Texture(statement, out var material);
            Assert.That(material.Diagnostics, Is.Empty, statement);
            return texture;
        }

        private static string Options(SourceTexture texture) => string.Join(";", texture.Options.Select(o => o.Key + "=" + o.Value));

        [TestCase("-blendu on", "-blendu=on")]
        [TestCase("-blendv off", "-blendv=off")]
        [TestCase("-cc on", "-cc=on")]
        [TestCase("-boost 1.5", "-boost=1.5")]
        [TestCase("-texres 512", "-texres=512")]
        [TestCase("-mm 0.1 0.3", "-mm=0.1 0.3")]
        [TestCase("-mm 0.2", "-mm=0.2")]
        [TestCase("-t 0.1 0.2 0.3", "-t=0.1 0.2 0.3")]
        [TestCase("-type sphere", "-type=sphere")]
        [TestCase("-colorspace sRGB", "-colorspace=sRGB")]
        [TestCase("-BLENDU ON", "-blendu=ON")]
        public void GivenOption_WhenRead_ThenKeptWithItsArguments(string option, string expected)
        {
            var texture = Texture("map_Kd " + option + " tex.png");
            Assert.That(texture.PathAsWritten, Is.EqualTo("tex.png"));
            Assert.That(Options(texture), Is.EqualTo(expected));
        }

        [TestCase("-o 0.1", new[] { 0.1, 0, 0 })]
        [TestCase("-o 0.1 0.2", new[] { 0.1, 0.2, 0 })]
        [TestCase("-o 0.1 0.2 0.3", new[] { 0.1, 0.2, 0.3 })]
        [TestCase("-o -0.1 -.2 1.3", new[] { -0.1, -0.2, 1.3 })]
        public void GivenOffsetWithOneToThreeNumbers_WhenRead_ThenUvOffsetDefaultsToZero(string option, double[] expected)
        {
            Assert.That(Texture("map_Kd " + option + " tex.png").UvOffset, Is.EqualTo(expected));
        }

        [TestCase("-s 2", new[] { 2.0, 1, 1 })]
        [TestCase("-s 0.1 0.2", new[] { 0.1, 0.2, 1 })]
        [TestCase("-s 0.4 0.5 0.6", new[] { 0.4, 0.5, 0.6 })]
        public void GivenScaleWithOneToThreeNumbers_WhenRead_ThenUvScaleDefaultsToOne(string option, double[] expected)
        {
            Assert.That(Texture("map_Kd " + option + " tex.png").UvScale, Is.EqualTo(expected));
        }

        [Test]
        public void GivenNoOptions_WhenRead_ThenDefaults()
        {
            var texture = Texture("map_Kd tex.png");
            Assert.That(texture.UvOffset, Is.EqualTo(new[] { 0.0, 0, 0 }));
            Assert.That(texture.UvScale, Is.EqualTo(new[] { 1.0, 1, 1 }));
            Assert.That(texture.Strength, Is.EqualTo(1));
            Assert.That(texture.Clamp, Is.False);
            Assert.That(texture.Channel, Is.EqualTo(TextureChannel.Default));
            Assert.That(texture.Options, Is.Empty);
        }

        [Test]
        public void GivenBumpMultiplier_WhenRead_ThenStrength()
        {
            var texture = Texture("bump -bm 2.5 bump.png");
            Assert.That(texture.Strength, Is.EqualTo(2.5));
            Assert.That(Options(texture), Is.EqualTo("-bm=2.5"));
        }

        [TestCase("on", true)]
        [TestCase("off", false)]
        public void GivenClamp_WhenRead_ThenClampFlag(string value, bool expected)
        {
            Assert.That(Texture("map_Kd -clamp " + value + " tex.png").Clamp, Is.EqualTo(expected));
        }

        [TestCase("r", TextureChannel.Red)]
        [TestCase("g", TextureChannel.Green)]
        [TestCase("b", TextureChannel.Blue)]
        [TestCase("m", TextureChannel.Matte)]
        [TestCase("l", TextureChannel.Luminance)]
        [TestCase("z", TextureChannel.Depth)]
        [TestCase("R", TextureChannel.Red)]
        public void GivenImfchan_WhenRead_ThenChannel(string value, TextureChannel expected)
        {
            Assert.That(Texture("bump -imfchan " + value + " bump.png").Channel, Is.EqualTo(expected));
        }

        [Test]
        public void GivenEveryOptionOnOneLine_WhenRead_ThenAllKeptInOrder()
        {
            var texture = Texture("map_Kd -blendu off -blendv on -boost 2 -cc off -clamp on -imfchan r -mm 1 2 -o 0.1 0.2 0.3 -s 0.4 0.5 0.6 -t 0.7 0.8 0.9 -texres 512 -type sphere d.png");
            Assert.That(texture.Options.Select(o => o.Key), Is.EqualTo(new[] { "-blendu", "-blendv", "-boost", "-cc", "-clamp", "-imfchan", "-mm", "-o", "-s", "-t", "-texres", "-type" }));
            Assert.That(texture.PathAsWritten, Is.EqualTo("d.png"));
        }

        [Test]
        public void GivenFileNameWithSpaces_WhenRead_ThenTheRestOfTheLineIsTheName()
        {
            Assert.That(Texture("map_Kd texture 01.png").PathAsWritten, Is.EqualTo("texture 01.png"));
            Assert.That(Texture("bump -bm 2 bump 01.png").PathAsWritten, Is.EqualTo("bump 01.png"));
            Assert.That(Texture("map_Kd space dir/space  tex.png   ").PathAsWritten, Is.EqualTo("space dir/space  tex.png"), "inner spacing kept, trailing trimmed");
        }

        [Test]
        public void GivenQuotedFileName_WhenRead_ThenQuotesRemoved()
        {
            Assert.That(Texture("map_Kd -s 2 \"my textures/wood grain.png\"").PathAsWritten, Is.EqualTo("my textures/wood grain.png"));
        }

        [Test]
        public void GivenUnclosedQuote_WhenRead_ThenRestOfLineWithInfo()
        {
            var texture = Texture("map_Kd \"wood grain.png", out var material);
            Assert.That(texture.PathAsWritten, Is.EqualTo("wood grain.png"));
            Assert.That(Codes(material), Is.EqualTo(new[] { MtlCodes.UnclosedQuote }));
        }

        [Test]
        public void GivenWindowsPaths_WhenRead_ThenKeptAsWritten()
        {
            Assert.That(Texture("map_Kd .\\images\\cesium.png").PathAsWritten, Is.EqualTo(".\\images\\cesium.png"));
            Assert.That(Texture("map_Kd C:\\My Textures\\wood.png").PathAsWritten, Is.EqualTo("C:\\My Textures\\wood.png"));
        }

        [Test]
        public void GivenCommentAfterFileNameWithExtension_WhenRead_ThenCommentDropped()
        {
            Assert.That(Texture("map_Kd wood.png # the diffuse map").PathAsWritten, Is.EqualTo("wood.png"));
        }

        [Test]
        public void GivenHashInsideFileName_WhenRead_ThenKept()
        {
            Assert.That(Texture("map_Kd tex#1.png").PathAsWritten, Is.EqualTo("tex#1.png"));
            var texture = Texture("map_Kd Map #3.png", out var material);
            Assert.That(texture.PathAsWritten, Is.EqualTo("Map #3.png"), "3ds Max style names");
            Assert.That(Codes(material), Is.EqualTo(new[] { MtlCodes.HashInFileName }));
            Assert.That(Texture("map_Kd Map #3.png # the diffuse map", out _).PathAsWritten, Is.EqualTo("Map #3.png"), "a later comment after the extension still ends the name");
        }

        [Test]
        public void GivenOptionsAfterFileName_WhenRead_ThenReadAsOptionsWithInfo()
        {
            var texture = Texture("map_bump -imfchan r bumpmap2.jpg -bm 1.5", out var material);
            Assert.That(texture.PathAsWritten, Is.EqualTo("bumpmap2.jpg"));
            Assert.That(texture.Strength, Is.EqualTo(1.5));
            Assert.That(texture.Channel, Is.EqualTo(TextureChannel.Red));
            Assert.That(Codes(material), Is.EqualTo(new[] { MtlCodes.OptionsAfterFileName }));
        }

        [Test]
        public void GivenDashWordInsideFileName_WhenRead_ThenStaysPartOfTheName()
        {
            Assert.That(Texture("map_Kd my tex -old.png").PathAsWritten, Is.EqualTo("my tex -old.png"));
        }

        [Test]
        public void GivenUnknownOptions_WhenRead_ThenSkippedWithTheirArgumentsAndTheFileNameSurvives()
        {
            var texture = Texture("map_Ks -unknown hello world -single-unknown -s 2 tex.png", out var material);
            Assert.That(texture.PathAsWritten, Is.EqualTo("tex.png"));
            Assert.That(texture.UvScale, Is.EqualTo(new[] { 2.0, 1, 1 }));
            Assert.That(Options(texture), Is.EqualTo("-unknown=hello world;-single-unknown=;-s=2"));
            Assert.That(Codes(material), Is.EqualTo(new[] { MtlCodes.UnknownOption, MtlCodes.UnknownOption }));
            Assert.That(material.Diagnostics.All(d => d.Severity == Severity.Info), Is.True, "no MTL reader applies an unknown option: nothing the source shows is dropped");
        }

        [Test]
        public void GivenUnknownOptionJustBeforeTheFileName_WhenRead_ThenItTakesNoArgument()
        {
            Assert.That(Texture("map_Kd -single-unknown tex.png", out _).PathAsWritten, Is.EqualTo("tex.png"));
        }

        [TestCase("map_Kd -clamp tex.png")]
        [TestCase("map_Kd -bm tex.png")]
        [TestCase("map_Kd -o tex.png")]
        [TestCase("map_Kd -imfchan q tex.png")]
        [TestCase("map_Kd -bm nan tex.png")]
        public void GivenOptionWithBadArgument_WhenRead_ThenOptionIgnoredAndFileNameKept(string statement)
        {
            var texture = Texture(statement, out var material);
            Assert.That(texture.PathAsWritten, Does.EndWith("tex.png"));
            Assert.That(Codes(material).First(), Is.EqualTo(MtlCodes.BadOptionArgument));
            Assert.That(material.Diagnostics[0].Location.Column, Is.EqualTo(8));
        }

        [Test]
        public void GivenUnknownProjectionType_WhenRead_ThenKeptWithError()
        {
            var texture = Texture("refl -type cylinder sky.png", out var material);
            Assert.That(Options(texture), Is.EqualTo("-type=cylinder"));
            Assert.That(texture.PathAsWritten, Is.EqualTo("sky.png"));
            Assert.That(Codes(material), Is.EqualTo(new[] { MtlCodes.BadOptionArgument }));
        }

        [Test]
        public void GivenNumbersThatLookLikeTheFileName_WhenRead_ThenTheLastTokenStaysTheFileName()
        {
            var texture = Texture("map_Kd -o 1 2");
            Assert.That(texture.UvOffset, Is.EqualTo(new[] { 1.0, 0, 0 }));
            Assert.That(texture.PathAsWritten, Is.EqualTo("2"));
        }

        [TestCase("map_Kd")]
        [TestCase("map_Kd   ")]
        [TestCase("map_Kd -clamp on")]
        [TestCase("map_Kd # nothing")]
        [TestCase("map_Kd \"\"")]
        public void GivenMapWithoutFileName_WhenRead_ThenIgnoredWithError(string statement)
        {
            var material = Single("newmtl m\n" + statement + "\n");
            Assert.That(material.Textures, Is.Empty);
            Assert.That(material.Properties, Is.Empty);
            Assert.That(Codes(material), Does.Contain(MtlCodes.MissingFileName));
        }

        [Test]
        public void GivenOptionsContinuedOverLines_WhenRead_ThenJoined()
        {
            var material = Single("newmtl m\nmap_Ks \\\n\t-blendv \\\n\toff \\\n\t-s \\\n\t1.4 \\\n\t1.5 \\\n\ttex.png\n");
            var texture = material.Textures.Single();
            Assert.That(Options(texture), Is.EqualTo("-blendv=off;-s=1.4 1.5"));
            Assert.That(texture.PathAsWritten, Is.EqualTo("tex.png"));
            Assert.That(texture.Location.ToString(), Is.EqualTo("test.mtl:8:2"), "located on its own physical line");
        }

        [Test]
        public void GivenEachKnownOption_WhenReadAlone_ThenNoDiagnosticAndKeptUnderItsCanonicalName()
        {
            var arguments = new Dictionary<string, string>
            {
                { "-blendu", "on" }, { "-blendv", "off" }, { "-bm", "1" }, { "-boost", "1" }, { "-cc", "on" }, { "-clamp", "on" }, { "-colorspace", "linear" },
                { "-imfchan", "r" }, { "-mm", "0 1" }, { "-o", "1" }, { "-s", "1" }, { "-t", "1" }, { "-texres", "256" }, { "-type", "sphere" },
            };
            foreach (var pair in arguments)
            {
                var statement = "map_Kd " + pair.Key + " " + pair.Value + " t.png";
                var material = Single("newmtl m\n" + statement + "\n");
                Assert.That(material.Diagnostics, Is.Empty, statement);
                Assert.That(material.Textures.Single().Options.Single(), Is.EqualTo(new KeyValuePair<string, string>(pair.Key, pair.Value)), statement);
            }
        }

        private static SourceTexture ReadFromDisk(string statement, params string[] files) => ReadFromDisk(statement, out _, files);

        private static SourceTexture ReadFromDisk(string statement, out SourceMaterial material, params string[] files)
        {
            var fileSystem = new InMemoryFileSystem().AddFile("/m/test.mtl", "newmtl m\n" + statement + "\n");
            foreach (var file in files) fileSystem.AddFile("/m/" + file);
            var library = MtlReader.ReadFile("/m/test.mtl", new MtlReaderOptions { FileSystem = fileSystem, ResolveTexture = new TextureResolver(fileSystem).Resolve });
            material = library.Materials.Single();
            return material.Textures.Single();
        }

        [Test]
        public void GivenANameWithSpacesWhoseShorterRunExists_WhenRead_ThenThatFileIsUsedAndTheRestReported()
        {
            var texture = ReadFromDisk("map_Kd my wood.png old", out var material, "my wood.png");

            Assert.That(texture.PathAsWritten, Is.EqualTo("my wood.png"));
            Assert.That(texture.ResolvedPath, Is.EqualTo("/m/my wood.png"));
            var note = material.Diagnostics.Single(d => d.Code == MtlCodes.FileNameFromDisk);
            Assert.That(note.Message, Does.Contain("'my wood.png old' names no file, but 'my wood.png' does"));
            Assert.That(note.Action, Does.Contain("ignored the words after it"));
        }

        [Test]
        public void GivenANumberAnOptionSwallowedThatBelongsToTheName_WhenRead_ThenTheLongerExistingNameWinsAndTheOptionKeepsTheRest()
        {
            var texture = ReadFromDisk("map_Kd -s 1 2 3 file.png", out var material, "3 file.png");

            Assert.That(texture.PathAsWritten, Is.EqualTo("3 file.png"), "file.png does not exist; the run that takes back the 3 does");
            Assert.That(Options(texture), Is.EqualTo("-s=1 2"));
            Assert.That(material.Diagnostics.Select(d => d.Code), Has.Member(MtlCodes.FileNameFromDisk));
        }

        [Test]
        public void GivenANameThatExistsAsWritten_WhenRead_ThenNoShorterRunIsTried()
        {
            var texture = ReadFromDisk("map_Kd my wood.png", out var material, "my wood.png", "wood.png");

            Assert.That(texture.PathAsWritten, Is.EqualTo("my wood.png"));
            Assert.That(material.Diagnostics.Where(d => d.Code == MtlCodes.FileNameFromDisk), Is.Empty);
        }

        [Test]
        public void GivenANameWithSpacesThatNoRunNames_WhenRead_ThenKeptAsWrittenAndReportedMissing()
        {
            var texture = ReadFromDisk("map_Kd my wood.png", out var material);

            Assert.That(texture.PathAsWritten, Is.EqualTo("my wood.png"));
            Assert.That(texture.ResolvedPath, Is.Null);
            Assert.That(material.Diagnostics.Where(d => d.Code == MtlCodes.FileNameFromDisk), Is.Empty);
        }
    }
}

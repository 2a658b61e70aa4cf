using System.Linq;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Source;
using MaterialConverter.Model.Textures;
using NUnit.Framework;

namespace MaterialConverter.Tests.Textures
{
    /// <summary>Every step of the texture search, on an in-memory tree.</summary>
    [TestFixture]
    public class TextureResolverTests
    {
        private const string Mtl = "/proj/models";

        private static InMemoryFileSystem Tree()
            => new InMemoryFileSystem()
                .AddFile("/proj/models/scene.mtl")
                .AddFile("/proj/models/wood.png")
                .AddFile("/proj/models/images/cesium.png")
                .AddFile("/proj/models/Mixed/Case.PNG")
                .AddFile("/proj/models/my tex.png")
                .AddFile("/proj/models/textures/body/paint.png")
                .AddFile("/proj/models/Textures/rust.png")
                .AddFile("/proj/maps/stone.png")
                .AddFile("/proj/models/materials/scene2.mtl")
                .AddFile("/library/a/b/c/deep.png")
                .AddFile("/library/x/shared.png")
                .AddFile("/library/y/body/shared.png")
                .AddDirectory("/proj/models/justafolder.png");

        private static TextureResolution Resolve(string written, string? model = null, InMemoryFileSystem? fileSystem = null, TextureResolverOptions? options = null)
            => new TextureResolver(fileSystem ?? Tree(), options).Resolve(written, Mtl, model);

        private static void AssertFound(TextureResolution result, string path, TextureResolutionKind kind)
        {
            Assert.That(result.ResolvedPath, Is.EqualTo(path), result.ToString() + " tried " + string.Join(", ", result.Tried));
            Assert.That(result.Kind, Is.EqualTo(kind));
            Assert.That(result.Found, Is.True);
        }

        [TestCase("wood.png")]
        [TestCase("./wood.png")]
        [TestCase(".\\wood.png")]
        [TestCase("  \"wood.png\" ")]
        [TestCase("images/../wood.png")]
        public void GivenRelativePath_WhenResolved_ThenFoundAsWritten(string written)
        {
            var result = Resolve(written);
            AssertFound(result, "/proj/models/wood.png", TextureResolutionKind.AsWritten);
            Assert.That(result.How, Is.EqualTo("as written"));
        }

        [TestCase(".\\images\\cesium.png")]
        [TestCase("images\\\\cesium.png")]
        [TestCase("images/cesium.png")]
        public void GivenWindowsOrPosixSeparators_WhenResolved_ThenFoundAsWritten(string written)
        {
            AssertFound(Resolve(written), "/proj/models/images/cesium.png", TextureResolutionKind.AsWritten);
        }

        [Test]
        public void GivenParentRelativePath_WhenResolved_ThenFoundAsWritten()
        {
            AssertFound(Resolve("../maps/stone.png"), "/proj/maps/stone.png", TextureResolutionKind.AsWritten);
        }

        [TestCase("WOOD.png", "/proj/models/wood.png")]
        [TestCase("mixed/case.png", "/proj/models/Mixed/Case.PNG")]
        [TestCase("IMAGES\\Cesium.PNG", "/proj/models/images/cesium.png")]
        public void GivenWrongCase_WhenResolved_ThenFoundPerSegmentWithCaseDiffers(string written, string expected)
        {
            AssertFound(Resolve(written), expected, TextureResolutionKind.CaseDiffers);
        }

        [TestCase("my%20tex.png", "%XX escapes")]
        [TestCase("my\\ tex.png", "escaped spaces")]
        [TestCase("file:///proj/models/my%20tex.png", "file:// URI")]
        [TestCase("file://localhost/proj/models/wood.png", "file:// URI")]
        public void GivenEncodedPath_WhenResolved_ThenFoundDecoded(string written, string decoding)
        {
            var result = Resolve(written);
            Assert.That(result.Found, Is.True, string.Join(", ", result.Tried));
            Assert.That(result.Kind, Is.EqualTo(TextureResolutionKind.Decoded));
            Assert.That(result.How, Does.Contain(decoding));
        }

        [Test]
        public void GivenPlainNameWithSpaces_WhenResolved_ThenFoundAsWritten()
        {
            AssertFound(Resolve("my tex.png"), "/proj/models/my tex.png", TextureResolutionKind.AsWritten);
        }

        [TestCase("C:\\Users\\artist\\Desktop\\wood.png")]
        [TestCase("D:/projects/wood.png")]
        [TestCase("\\\\server\\share\\wood.png")]
        [TestCase("/home/artist/wood.png")]
        public void GivenAbsolutePathFromAnotherMachine_WhenResolved_ThenFoundByFileNameBesideTheReferencingFile(string written)
        {
            var result = Resolve(written);
            AssertFound(result, "/proj/models/wood.png", TextureResolutionKind.ByFileName);
            Assert.That(result.How, Is.EqualTo("by file name beside the referencing file"));
        }

        [Test]
        public void GivenAbsolutePosixPathThatExists_WhenResolved_ThenAsWritten()
        {
            AssertFound(Resolve("/proj/maps/stone.png"), "/proj/maps/stone.png", TextureResolutionKind.AsWritten);
        }

        [Test]
        public void GivenDriveLetterFileSystem_WhenAbsoluteWindowsPathExists_ThenAsWrittenOrCaseDiffers()
        {
            var fileSystem = new InMemoryFileSystem(usesDriveLetters: true).AddFile("C:/proj/tex/a.png").AddFile("C:/proj/models/scene.mtl");
            var resolver = new TextureResolver(fileSystem);
            AssertFound(resolver.Resolve("C:\\proj\\tex\\a.png", "C:\\proj\\models"), "C:/proj/tex/a.png", TextureResolutionKind.AsWritten);
            AssertFound(resolver.Resolve("C:\\PROJ\\Tex\\A.png", "C:/proj/models"), "C:/proj/tex/a.png", TextureResolutionKind.CaseDiffers);
            AssertFound(resolver.Resolve("..\\tex\\a.png", "C:\\proj\\models"), "C:/proj/tex/a.png", TextureResolutionKind.AsWritten);
            Assert.That(resolver.Resolve("/proj/tex/a.png", "C:/proj/models").Kind, Is.Not.EqualTo(TextureResolutionKind.AsWritten), "a POSIX root means nothing on a drive-letter file system");
        }

        [Test]
        public void GivenPathRelativeToTheModelNotTheMtl_WhenResolved_ThenRelativeToModel()
        {
            var resolver = new TextureResolver(Tree());
            var result = resolver.Resolve("images/cesium.png", "/proj/models/materials", "/proj/models");
            AssertFound(result, "/proj/models/images/cesium.png", TextureResolutionKind.RelativeToModel);
        }

        [Test]
        public void GivenAbsolutePathWhoseEndExistsBesideTheModel_WhenResolved_ThenByTheEndOfItsPath()
        {
            var result = Resolve("D:\\art\\car\\textures\\body\\paint.png");
            AssertFound(result, "/proj/models/textures/body/paint.png", TextureResolutionKind.ByFileName);
            Assert.That(result.How, Does.Contain("textures/body/paint.png"));
        }

        [Test]
        public void GivenFileInATexturesFolderBeside_WhenResolved_ThenSiblingFolderIgnoringItsCase()
        {
            var result = Resolve("rust.png");
            AssertFound(result, "/proj/models/Textures/rust.png", TextureResolutionKind.SiblingFolder);
            Assert.That(result.How, Is.EqualTo("by file name in /proj/models/Textures"));
        }

        [Test]
        public void GivenFileInAMapsFolderBesideTheParent_WhenResolved_ThenSiblingFolder()
        {
            AssertFound(Resolve("C:\\old\\stone.png"), "/proj/maps/stone.png", TextureResolutionKind.SiblingFolder);
        }

        [Test]
        public void GivenParentSiblingsOff_WhenResolved_ThenNotFoundThere()
        {
            Assert.That(Resolve("stone.png", options: new TextureResolverOptions { SearchParentSiblings = false }).Found, Is.False);
        }

        [Test]
        public void GivenSearchFolder_WhenResolved_ThenFoundByNameDeepInside()
        {
            var options = new TextureResolverOptions();
            options.SearchFolders.Add("/library");
            var result = Resolve("deep.png", options: options);
            AssertFound(result, "/library/a/b/c/deep.png", TextureResolutionKind.SearchFolder);
            Assert.That(result.How, Is.EqualTo("by file name in search folder /library"));
            Assert.That(result.OtherCandidates, Is.EqualTo(0));
        }

        [Test]
        public void GivenSeveralFilesWithTheNameInTheSearchFolders_WhenResolved_ThenTheBestPathMatchWithAmbiguousInfo()
        {
            var options = new TextureResolverOptions();
            options.SearchFolders.Add("/library");
            var resolver = new TextureResolver(Tree(), options);
            var texture = new SourceTexture("map_Kd", "C:\\art\\body\\shared.png", SourceLocation.At("scene.mtl", 3, 8));
            var diagnostics = new DiagnosticBag();
            Assert.That(TextureBinding.Resolve(texture, resolver.Resolve, Mtl, null, diagnostics), Is.True);
            Assert.That(texture.ResolvedPath, Is.EqualTo("/library/y/body/shared.png"), "shares the folder name 'body' with the written path");
            Assert.That(diagnostics.Select(d => d.Code), Is.EqualTo(new[] { TextureCodes.FoundInSearchFolder, TextureCodes.Ambiguous }));
            Assert.That(diagnostics[1].Message, Does.Contain("2 files"));
            Assert.That(diagnostics[0].Location.ToString(), Is.EqualTo("scene.mtl:3:8"));
        }

        [Test]
        public void GivenMissingSearchFolder_WhenResolved_ThenResolverInfoAndSearchGoesOn()
        {
            var options = new TextureResolverOptions();
            options.SearchFolders.Add("/nope");
            options.SearchFolders.Add("/library");
            var resolver = new TextureResolver(Tree(), options);
            Assert.That(resolver.Resolve("deep.png", Mtl).Found, Is.True);
            Assert.That(resolver.Diagnostics.Select(d => d.Code), Is.EqualTo(new[] { TextureCodes.SearchFolderMissing }));
        }

        [Test]
        public void GivenIndexLimits_WhenReached_ThenReportedOnce()
        {
            var fileSystem = Tree();
            for (var i = 0; i < 50; i++) fileSystem.AddFile("/big/f" + i + ".png");
            var options = new TextureResolverOptions { MaxIndexedFiles = 10, MaxSearchDepth = 1 };
            options.SearchFolders.Add("/big");
            options.SearchFolders.Add("/library");
            var resolver = new TextureResolver(fileSystem, options);
            Assert.That(resolver.Resolve("f1.png", Mtl).Found, Is.True, "sorted: f0, f1, f10... are indexed first");
            Assert.That(resolver.Resolve("deep.png", Mtl).Found, Is.False);
            Assert.That(resolver.Diagnostics.Select(d => d.Code), Is.EqualTo(new[] { TextureCodes.SearchIndexTruncated }));

            var shallow = new TextureResolverOptions { MaxSearchDepth = 1 };
            shallow.SearchFolders.Add("/library");
            var depthLimited = new TextureResolver(Tree(), shallow);
            Assert.That(depthLimited.Resolve("deep.png", Mtl).Found, Is.False);
            Assert.That(depthLimited.Resolve("shared.png", Mtl).Found, Is.True);
            Assert.That(depthLimited.Diagnostics.Select(d => d.Code), Is.EqualTo(new[] { TextureCodes.SearchIndexTruncated }));
        }

        [Test]
        public void GivenPathThatNamesAFolder_WhenResolved_ThenNeverReturned()
        {
            var result = Resolve("justafolder.png");
            Assert.That(result.Found, Is.False);
            Assert.That(result.Kind, Is.EqualTo(TextureResolutionKind.Missing));
        }

        [Test]
        public void GivenMissingTexture_WhenResolvedIntoABag_ThenReportedWithEveryPlaceTriedAndNothingInvented()
        {
            var resolver = new TextureResolver(Tree());
            var texture = new SourceTexture("map_Kd", "/cesium2.png", SourceLocation.At("scene.mtl", 7, 8));
            var diagnostics = new DiagnosticBag();
            Assert.That(TextureBinding.Resolve(texture, resolver.Resolve, Mtl, null, diagnostics), Is.False);
            Assert.That(texture.ResolvedPath, Is.Null);
            Assert.That(texture.ResolvedHow, Is.Null);
            var diagnostic = diagnostics.Single();
            Assert.That(diagnostic.Code, Is.EqualTo(TextureCodes.Missing));
            Assert.That(diagnostic.Severity, Is.EqualTo(Severity.Info), "the graph builder reports the loss (OCB001) where the texture is used");
            Assert.That(diagnostic.Message, Does.StartWith("'/cesium2.png' not found; looked in "));
            Assert.That(diagnostic.Message, Does.Contain("/cesium2.png, /proj/models/cesium2.png"));
            var tried = resolver.Resolve("/cesium2.png", Mtl).Tried;
            Assert.That(tried, Does.Contain("/proj/models/textures/cesium2.png"));
            Assert.That(tried, Does.Contain("/proj/maps/cesium2.png"));
        }

        [TestCase("")]
        [TestCase("   ")]
        [TestCase("\"\"")]
        [TestCase("a\0b.png")]
        public void GivenUnusablePath_WhenResolved_ThenInvalidWithError(string written)
        {
            var diagnostics = new DiagnosticBag();
            var texture = new SourceTexture("map_Kd", written, SourceLocation.None);
            Assert.That(TextureBinding.Resolve(texture, new TextureResolver(Tree()).Resolve, Mtl, null, diagnostics), Is.False);
            Assert.That(diagnostics.Single().Code, Is.EqualTo(TextureCodes.InvalidPath));
        }

        [Test]
        public void GivenFoundElsewhere_WhenResolvedIntoABag_ThenOneInfoPerKind()
        {
            var resolver = new TextureResolver(Tree());
            string Code(string written)
            {
                var diagnostics = new DiagnosticBag();
                TextureBinding.Resolve(new SourceTexture("map_Kd", written, SourceLocation.None), resolver.Resolve, Mtl, null, diagnostics);
                return diagnostics.Count == 0 ? "none" : diagnostics.Single().Code + "/" + diagnostics.Single().Severity;
            }
            Assert.That(Code("wood.png"), Is.EqualTo("none"));
            Assert.That(Code("WOOD.PNG"), Is.EqualTo(TextureCodes.CaseDiffers + "/Info"));
            Assert.That(Code("my%20tex.png"), Is.EqualTo(TextureCodes.Decoded + "/Info"));
            Assert.That(Code("C:\\x\\wood.png"), Is.EqualTo(TextureCodes.FoundNearby + "/Info"));
            Assert.That(Code("rust.png"), Is.EqualTo(TextureCodes.FoundNearby + "/Info"));
        }

        [Test]
        public void GivenByFileNameOff_WhenResolved_ThenTailsNotTried()
        {
            var options = new TextureResolverOptions { SearchByFileName = false };
            options.SiblingFolderNames.Clear();
            Assert.That(Resolve("C:\\x\\wood.png", options: options).Found, Is.False);
        }

        [Test]
        public void GivenThousandsOfMaterialsSharingTextures_WhenResolved_ThenListingsAndAnswersAreCached()
        {
            var fileSystem = Tree();
            var resolver = new TextureResolver(fileSystem);
            var material = new SourceMaterial("m", "mtl", SourceLocation.None);
            for (var i = 0; i < 5000; i++)
                material.Textures.Add(new SourceTexture("map_Kd", i % 3 == 0 ? "wood.png" : i % 3 == 1 ? "RUST.png" : "C:\\art\\missing" + (i % 7) + ".png", SourceLocation.None));
            var missing = material.Textures.Count(t => !TextureBinding.Resolve(t, resolver.Resolve, Mtl, null, material.Diagnostics));
            Assert.That(missing, Is.EqualTo(1666));
            Assert.That(fileSystem.ListingCount, Is.LessThan(40), "folders are listed once each");
            Assert.That(resolver.Resolve("wood.png", Mtl), Is.SameAs(resolver.Resolve("wood.png", Mtl)));
        }

        [Test]
        public void GivenClearCache_WhenAFileAppears_ThenItIsFound()
        {
            var fileSystem = Tree();
            var resolver = new TextureResolver(fileSystem);
            Assert.That(resolver.Resolve("new.png", Mtl).Found, Is.False);
            fileSystem.AddFile("/proj/models/new.png");
            Assert.That(resolver.Resolve("new.png", Mtl).Found, Is.False, "cached");
            resolver.ClearCache();
            Assert.That(resolver.Resolve("new.png", Mtl).Found, Is.True);
        }
    }
}

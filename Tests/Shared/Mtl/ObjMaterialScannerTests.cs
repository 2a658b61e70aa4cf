using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Readers.Mtl;
using NUnit.Framework;

namespace MaterialConverter.Tests.Mtl
{
    /// <summary>The OBJ scan for mtllib / usemtl / exporter, inline and on every corpus OBJ.</summary>
    [TestFixture]
    public class ObjMaterialScannerTests
    {
        /// <summary>The .obj files in ../shared/corpus when these tests were written.</summary>
        private const int ExpectedObjFiles = 35;

        private static ObjScanResult Scan(string text) => ObjMaterialScanner.Scan(Encoding.UTF8.GetBytes(text), "test.obj");

        private static ObjScanResult ScanInMemory(InMemoryFileSystem fileSystem, string objPath)
            => ObjMaterialScanner.ScanFile(objPath, new ObjScanOptions { FileSystem = fileSystem });

        private static string Corpus(string relative) => Path.Combine(SharedData.Corpus, relative.Replace('/', Path.DirectorySeparatorChar));

        private static List<string> Codes(ObjScanResult result) => result.Diagnostics.Select(d => d.Code).ToList();

        [Test]
        public void GivenObjText_WhenScanned_ThenMtllibUsemtlAndHeaderOnly()
        {
            var result = Scan("# Blender v2.78 (sub 0) OBJ File: ''\n# www.blender.org\nmtllib box.mtl\no Cube\nv 1 1 1\nvt 0 0\nf 1 2 3\nusemtl Red\nf 1 2 3\n  USEMTL  Green Glass \nusemtl\nusemtl Red\n");
            Assert.That(result.HeaderComment, Is.EqualTo("# Blender v2.78 (sub 0) OBJ File: ''\n# www.blender.org"));
            Assert.That(result.Exporter!.DisplayName, Is.EqualTo("Blender 2.78"));
            Assert.That(result.MtlLibStatements.Single().Text, Is.EqualTo("box.mtl"));
            Assert.That(result.MaterialUses.Select(u => u.Text + "@" + u.Location.Line + ":" + u.Location.Column), Is.EqualTo(new[] { "Red@8:1", "Green Glass@10:3", "@11:1", "Red@12:1" }));
            Assert.That(result.UsedMaterialNames(), Is.EqualTo(new[] { "Red", "Green Glass", "" }));
            Assert.That(result.LineCount, Is.EqualTo(12));
            Assert.That(result.Diagnostics, Is.Empty);
        }

        [Test]
        public void GivenKeywordPrefixes_WhenScanned_ThenOnlyWholeKeywordsCount()
        {
            var result = Scan("mtllibx a.mtl\nusemtlfoo\nusemtl Material #25\n");
            Assert.That(result.MtlLibStatements, Is.Empty);
            Assert.That(result.MaterialUses.Single().Text, Is.EqualTo("Material #25"), "usemtl names keep '#', like newmtl names");
        }

        [Test]
        public void GivenCrlfBomAndContinuations_WhenScanned_ThenSameStatements()
        {
            var bytes = new byte[] { 0xEF, 0xBB, 0xBF }.Concat(Encoding.UTF8.GetBytes("mtllib a.mtl \\\r\n b.mtl\r\nf 1 2 \\\r\n3\r\nusemtl M\r\n")).ToArray();
            var result = ObjMaterialScanner.Scan(bytes, "test.obj");
            Assert.That(result.MtlLibStatements.Single().Text, Is.EqualTo("a.mtl   b.mtl"));
            Assert.That(result.MaterialUses.Single().Location.Line, Is.EqualTo(5));
        }

        [Test]
        public void GivenUtf16Obj_WhenScanned_ThenDecodedWithInfo()
        {
            var result = ObjMaterialScanner.Scan(Encoding.BigEndianUnicode.GetPreamble().Concat(Encoding.BigEndianUnicode.GetBytes("mtllib a.mtl\nusemtl Default\n")).ToArray(), "test.obj");
            Assert.That(result.Encoding, Is.EqualTo("UTF-16BE"));
            Assert.That(result.MaterialUses.Single().Text, Is.EqualTo("Default"));
            Assert.That(Codes(result), Is.EqualTo(new[] { ObjCodes.Encoding }));
        }

        [Test]
        public void GivenTooLargeObj_WhenScanned_ThenRefused()
        {
            var result = ObjMaterialScanner.Scan(new byte[100], "test.obj", new ObjScanOptions { MaxFileSize = 10 });
            Assert.That(Codes(result), Is.EqualTo(new[] { ObjCodes.FileTooLarge }));
        }

        [Test]
        public void GivenLongUsemtlLine_WhenScanned_ThenSkippedWithError()
        {
            var result = ObjMaterialScanner.Scan(Encoding.UTF8.GetBytes("usemtl " + new string('x', 200) + "\nusemtl ok\n"), "test.obj", new ObjScanOptions { MaxLineLength = 100 });
            Assert.That(result.MaterialUses.Single().Text, Is.EqualTo("ok"));
            Assert.That(Codes(result), Is.EqualTo(new[] { ObjCodes.LineTooLong }));
        }

        [Test]
        public void GivenMtllibWithSpacesInOneFileName_WhenResolved_ThenTheWholeLineIsOneLibrary()
        {
            var fileSystem = new InMemoryFileSystem().AddFile("/m/scene.obj", "mtllib my scene materials.mtl\n").AddFile("/m/my scene materials.mtl", "newmtl a\n");
            var result = ScanInMemory(fileSystem, "/m/scene.obj");
            Assert.That(result.Libraries.Select(l => l.Name + "=" + l.ResolvedPath), Is.EqualTo(new[] { "my scene materials.mtl=/m/my scene materials.mtl" }));
            Assert.That(result.Diagnostics, Is.Empty);
        }

        [Test]
        public void GivenSeveralNamesOnOneMtllib_WhenResolved_ThenEachNameSeparately()
        {
            var fileSystem = new InMemoryFileSystem().AddFile("/m/scene.obj", "mtllib a.mtl b\\ c.mtl \"d e.mtl\" missing.mtl\n")
                .AddFile("/m/a.mtl").AddFile("/m/b c.mtl").AddFile("/m/d e.mtl");
            var result = ScanInMemory(fileSystem, "/m/scene.obj");
            Assert.That(result.Libraries.Select(l => l.Name + "=" + (l.ResolvedPath ?? "-")), Is.EqualTo(new[] { "a.mtl=/m/a.mtl", "b c.mtl=/m/b c.mtl", "d e.mtl=/m/d e.mtl", "missing.mtl=-" }));
            Assert.That(Codes(result), Is.EqualTo(new[] { ObjCodes.MissingLibrary }));
            Assert.That(result.Diagnostics[0].Severity, Is.EqualTo(Severity.Lost));
        }

        [Test]
        public void GivenNamesWithSpacesBesideOtherNames_WhenResolved_ThenEachIsTheLongestRunOfWordsThatExists()
        {
            var fileSystem = new InMemoryFileSystem().AddFile("/m/scene.obj", "mtllib my materials.mtl other.mtl old stuff.mtl\n")
                .AddFile("/m/my materials.mtl").AddFile("/m/other.mtl").AddFile("/m/materials.mtl");
            var result = ScanInMemory(fileSystem, "/m/scene.obj");

            Assert.That(result.Libraries.Select(l => l.Name + "=" + (l.ResolvedPath ?? "-")),
                Is.EqualTo(new[] { "my materials.mtl=/m/my materials.mtl", "other.mtl=/m/other.mtl", "old stuff.mtl=-" }),
                "the longest existing run wins over the shorter materials.mtl; a missing name runs to the next .mtl word, as obj2gltf groups it");
            Assert.That(Codes(result), Is.EqualTo(new[] { ObjCodes.MissingLibrary }));
        }

        [Test]
        public void GivenSeveralMtllibStatements_WhenResolved_ThenAllInOrderAndDuplicatesOnce()
        {
            var fileSystem = new InMemoryFileSystem().AddFile("/m/scene.obj", "mtllib a.mtl\nmtllib ../shared/b.mtl\nmtllib ./a.mtl\n").AddFile("/m/a.mtl").AddFile("/shared/b.mtl");
            var result = ScanInMemory(fileSystem, "/m/scene.obj");
            Assert.That(result.Libraries.Select(l => l.ResolvedPath), Is.EqualTo(new[] { "/m/a.mtl", "/shared/b.mtl" }));
            Assert.That(Codes(result), Is.EqualTo(new[] { ObjCodes.DuplicateLibrary }));
        }

        [Test]
        public void GivenMtllibWithWrongCaseOrWindowsPath_WhenResolved_ThenFoundWithInfo()
        {
            var fileSystem = new InMemoryFileSystem().AddFile("/m/scene.obj", "mtllib Materials\\\\Scene.MTL\nmtllib C:\\Users\\me\\other.mtl\n").AddFile("/m/materials/scene.mtl").AddFile("/m/other.mtl");
            var result = ScanInMemory(fileSystem, "/m/scene.obj");
            Assert.That(result.Libraries.Select(l => l.ResolvedPath), Is.EqualTo(new[] { "/m/materials/scene.mtl", "/m/other.mtl" }));
            Assert.That(Codes(result), Is.EqualTo(new[] { ObjCodes.LibraryFoundElsewhere, ObjCodes.LibraryFoundElsewhere }));
        }

        [Test]
        public void GivenNoMtllibButSameNamedMtl_WhenResolved_ThenImplicitLibraryWithInfo()
        {
            var fileSystem = new InMemoryFileSystem().AddFile("/m/Scene.obj", "usemtl a\n").AddFile("/m/Scene.mtl", "newmtl a\n");
            var result = ScanInMemory(fileSystem, "/m/Scene.obj");
            var library = result.Libraries.Single();
            Assert.That(library.IsImplicit, Is.True);
            Assert.That(library.ResolvedPath, Is.EqualTo("/m/Scene.mtl"));
            Assert.That(Codes(result), Is.EqualTo(new[] { ObjCodes.ImplicitLibrary }));
            Assert.That(result.Diagnostics[0].Severity, Is.EqualTo(Severity.Info));
        }

        [Test]
        public void GivenImplicitLibraryTurnedOff_WhenResolved_ThenNone()
        {
            var fileSystem = new InMemoryFileSystem().AddFile("/m/Scene.obj", "usemtl a\n").AddFile("/m/Scene.mtl", "newmtl a\n");
            Assert.That(ScanInMemory(fileSystem, "/m/Scene.obj").Libraries, Has.Count.EqualTo(1));
            var result = ObjMaterialScanner.ScanFile("/m/Scene.obj", new ObjScanOptions { FileSystem = fileSystem, UseImplicitLibrary = false });
            Assert.That(result.Libraries, Is.Empty);
        }

        [Test]
        public void GivenEmptyMtllib_WhenResolved_ThenError()
        {
            var fileSystem = new InMemoryFileSystem().AddFile("/m/s.obj", "mtllib\n");
            Assert.That(Codes(ScanInMemory(fileSystem, "/m/s.obj")), Is.EqualTo(new[] { ObjCodes.EmptyMtllib }));
        }

        [Test]
        public void GivenMissingObj_WhenScanFile_ThenReadFailed()
        {
            Assert.That(Codes(ScanInMemory(new InMemoryFileSystem(), "/nowhere.obj")), Is.EqualTo(new[] { ObjCodes.ReadFailed }));
        }

        [Test]
        public void GivenUsemtlNotInAnyLibrary_WhenReported_ThenLostOncePerNameButBareUsemtlIgnored()
        {
            var result = Scan("usemtl a\nusemtl ghost\nusemtl ghost\nusemtl\n");
            ObjMaterialScanner.ReportUndefinedMaterials(result, new[] { MtlReader.Read("newmtl a\n", "a.mtl") });
            var diagnostic = result.Diagnostics.Single();
            Assert.That(diagnostic.Code, Is.EqualTo(ObjCodes.UndefinedMaterial));
            Assert.That(diagnostic.Location.Line, Is.EqualTo(2));
        }

        // ----- corpus ------------------------------------------------------------------------------------------------

        [Test]
        public void GivenEveryCorpusObj_WhenScannedAndItsLibrariesRead_ThenNoExceptionAndEveryUsedNameDefinedOrExplained()
        {
            var files = Directory.EnumerateFiles(SharedData.Corpus, "*.*", SearchOption.AllDirectories).Where(f => f.EndsWith(".obj", StringComparison.OrdinalIgnoreCase)).ToList();
            Assert.That(files, Has.Count.EqualTo(ExpectedObjFiles), "corpus .obj files found");
            var undefined = new List<string>();
            foreach (var file in files)
            {
                var result = ObjMaterialScanner.ScanFile(file);
                var libraries = result.Libraries.Where(l => l.Found).Select(l => MtlReader.ReadFile(l.ResolvedPath!, new MtlReaderOptions { ExporterHint = result.Exporter })).ToList();
                ObjMaterialScanner.ReportUndefinedMaterials(result, libraries);
                undefined.AddRange(result.Diagnostics.Where(d => d.Code == ObjCodes.UndefinedMaterial).Select(d => Path.GetFileName(file)));
            }
            Assert.That(undefined, Is.EquivalentTo(new[] { "box-missing-mtllib.obj", "box_UTF16BE.obj" }), "only the OBJs whose MTL is missing upstream");
        }

        [Test]
        public void GivenBlender331SpaceTextureObj_WhenScanned_ThenTheMtllibWithASpaceIsOneFile()
        {
            var result = ObjMaterialScanner.ScanFile(Corpus("ufbx+ufbx/data/blender_331_space texture_0_obj.obj"));
            Assert.That(result.Exporter!.DisplayName, Is.EqualTo("Blender 3.3.1"));
            var library = result.Libraries.Single();
            Assert.That(library.Name, Is.EqualTo("blender_331_space texture_0_mtl.mtl"));
            Assert.That(library.ResolvedPath, Does.EndWith("/blender_331_space texture_0_mtl.mtl"));
            Assert.That(result.Diagnostics, Is.Empty);
        }

        [Test]
        public void GivenTinyObjLoaderIssue46_WhenScanned_ThenThreeEscapedNamesOneFound()
        {
            var result = ObjMaterialScanner.ScanFile(Corpus("tinyobjloader+tinyobjloader/models/mtl filename with whitespace issue46.obj"));
            Assert.That(result.Libraries.Select(l => l.Name + (l.Found ? "" : " (missing)")), Is.EqualTo(new[]
            {
                "invalid-file-without-spaces.mtl (missing)", "invalid file with spaces.mtl (missing)", "mtl filename with whitespace issue46.mtl",
            }));
            Assert.That(Codes(result), Is.EqualTo(new[] { ObjCodes.MissingLibrary, ObjCodes.MissingLibrary }));
        }

        [Test]
        public void GivenCubeMtllibAfterG_WhenScanned_ThenTheWrongExtensionIsMissingAndTheSameNamedMtlIsUsed()
        {
            var result = ObjMaterialScanner.ScanFile(Corpus("assimp+assimp/test/models/OBJ/cube_mtllib_after_g.obj"));
            Assert.That(result.Libraries.Select(l => l.Name + ":" + l.Found + ":" + l.IsImplicit), Is.EqualTo(new[] { "cube_mtllib_after_g.mat:False:False", "cube_mtllib_after_g.mtl:True:True" }));
            Assert.That(Codes(result), Is.EqualTo(new[] { ObjCodes.MissingLibrary, ObjCodes.ImplicitLibrary }));
            Assert.That(result.MtlLibStatements.Single().Location.Line, Is.EqualTo(2), "mtllib comes after g");
        }

        [Test]
        public void GivenBoxMissingMtllib_WhenScanned_ThenMissingAndNoImplicit()
        {
            var result = ObjMaterialScanner.ScanFile(Corpus("CesiumGS+obj2gltf/specs/data/box-missing-mtllib/box-missing-mtllib.obj"));
            Assert.That(result.Libraries.Single().Found, Is.False);
            Assert.That(Codes(result), Is.EqualTo(new[] { ObjCodes.MissingLibrary }));
        }

        [Test]
        public void GivenObj2GltfLibraryPaths_WhenScanned_ThenSiblingFolderAndDoubleBackslashResolve()
        {
            var external = ObjMaterialScanner.ScanFile(Corpus("CesiumGS+obj2gltf/specs/data/box-external-resources/box-external-resources.obj"));
            Assert.That(external.Libraries.Select(l => l.ResolvedPath!.Substring(l.ResolvedPath.LastIndexOf("/data/", StringComparison.Ordinal))), Is.EqualTo(new[]
            {
                "/data/box-external-resources/box-external-resources.mtl", "/data/box/box.mtl",
            }));
            var windows = ObjMaterialScanner.ScanFile(Corpus("CesiumGS+obj2gltf/specs/data/box-windows-paths/box-windows-paths.obj"));
            Assert.That(windows.Libraries.Single().ResolvedPath, Does.EndWith("/box-windows-paths/materials/box-windows-paths.mtl"));
        }

        [Test]
        public void GivenSpiderAndRegr01Obj_WhenScanned_ThenExporterAndUsemtlOrderAndLatin1Names()
        {
            var spider = ObjMaterialScanner.ScanFile(Corpus("assimp+assimp/test/models/OBJ/spider.obj"));
            Assert.That(spider.Exporter!.Kind, Is.EqualTo(WavefrontExporterKind.MilkShape));
            Assert.That(spider.UsedMaterialNames(), Is.EqualTo(new[] { "HLeibTex", "Skin", "BeinTex", "Augentex" }));
            Assert.That(spider.MaterialUses, Has.Count.EqualTo(19));
            Assert.That(spider.MaterialUses[0].Location.Line, Is.EqualTo(1823));

            var regr01 = ObjMaterialScanner.ScanFile(Corpus("assimp+assimp/test/models/OBJ/regr01.obj"));
            Assert.That(regr01.Exporter!.DisplayName, Is.EqualTo("3ds Max (Max2Obj) 4.0"));
            Assert.That(regr01.UsedMaterialNames(), Has.Count.EqualTo(12));
            Assert.That(regr01.UsedMaterialNames(), Does.Contain("Terraindæk"));
            var mtl = MtlReader.ReadFile(regr01.Libraries.Single().ResolvedPath!);
            Assert.That(regr01.UsedMaterialNames().All(n => mtl.Find(n) != null), Is.True, "OBJ and MTL decode the Latin-1 name the same way");
            Assert.That(Codes(regr01), Is.EqualTo(new[] { ObjCodes.Encoding }));
        }

        [Test]
        public void GivenNamesWithSpacesAndEmptyNames_WhenScanned_ThenTheyMatchTheMtl()
        {
            var spaces = ObjMaterialScanner.ScanFile(Corpus("assimp+assimp/test/models/OBJ/box_mat_with_spaces.obj"));
            var spacesMtl = MtlReader.ReadFile(spaces.Libraries.Single().ResolvedPath!);
            Assert.That(spacesMtl.Find(spaces.MaterialUses.Single().Text)!.Name, Is.EqualTo("Material name with many, many spaces"));

            var empty = ObjMaterialScanner.ScanFile(Corpus("assimp+assimp/test/models/OBJ/empty_mat.obj"));
            Assert.That(empty.MaterialUses.Single().Text, Is.EqualTo(""));
            Assert.That(MtlReader.ReadFile(empty.Libraries.Single().ResolvedPath!).Find(""), Is.Not.Null, "Blender 2.61's 'newmtl ' is used by its bare 'usemtl '");

            var lightwave = ObjMaterialScanner.ScanFile(Corpus("assimp+assimp/test/models/OBJ/space_in_material_name.obj"));
            Assert.That(lightwave.Exporter!.Kind, Is.EqualTo(WavefrontExporterKind.LightWave));
            Assert.That(lightwave.MaterialUses.Single().Text, Is.EqualTo("Hard Shiny Plastic White"));
        }

        [Test]
        public void GivenUtf16BeCorpusObj_WhenScanned_ThenDecodedAndNoLibrary()
        {
            var result = ObjMaterialScanner.ScanFile(Corpus("assimp+assimp/test/models/OBJ/box_UTF16BE.obj"));
            Assert.That(result.Encoding, Is.EqualTo("UTF-16BE"));
            Assert.That(result.MaterialUses.Single().Text, Is.EqualTo("Default"));
            Assert.That(result.Libraries, Is.Empty);
        }

        [Test]
        public void GivenBlenderObjHint_WhenItsLegacyMtlIsRead_ThenTheMtlGetsTheObjVersion()
        {
            var obj = ObjMaterialScanner.ScanFile(Corpus("mikedh+trimesh/models/box.obj"));
            var mtl = MtlReader.ReadFile(obj.Libraries.Single().ResolvedPath!, new MtlReaderOptions { ExporterHint = obj.Exporter });
            Assert.That(mtl.Exporter!.DisplayName, Is.EqualTo("Blender 2.82"));
            Assert.That(mtl.Materials.Select(m => m.Exporter), Is.EqualTo(new[] { "Blender 2.82", "Blender 2.82" }));
        }
    }
}

using System.Collections.Generic;
using System.IO;
using System.Linq;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Textures;
using MaterialConverter.Readers.Fbx;
using NUnit.Framework;

namespace MaterialConverter.Tests.Fbx
{
    /// <summary>What the reader keeps from real files: versions and byte orders, names, values with template defaults, texture bindings.</summary>
    [TestFixture]
    public class FbxReaderTests
    {
        [Test]
        public void GivenBlenderBinary7400_WhenRead_ThenMaterialsTexturesModelsAndTemplateDefaultsAreKept()
        {
            var result = FbxCorpus.Read("assimp+assimp/test/models/FBX/spider.fbx");

            Assert.That(result.Document!.Version, Is.EqualTo(7400));
            Assert.That(result.Document.IsAscii, Is.False);
            Assert.That(result.Document.Creator, Does.StartWith("Blender (stable FBX IO)"));
            Assert.That(result.Materials.Select(m => m.Name), Is.EqualTo(new[] { "BeinTex", "Skin", "Augentex", "HLeibTex" }));
            var skin = FbxCorpus.Material(result, "Skin");
            Assert.That(FbxCorpus.Numbers(skin, "DiffuseColor")[0], Is.EqualTo(0.8274509906768799).Within(1e-9));
            Assert.That(skin.Find("DiffuseColor")!.IsDefault, Is.False);
            // Blender omits values equal to its FbxSurfacePhong template; they come from Definitions, marked as defaults.
            var opacity = skin.Find("Opacity");
            Assert.That(opacity, Is.Not.Null);
            Assert.That(opacity!.IsDefault, Is.True);
            Assert.That(opacity.Location.Path, Does.StartWith("Definitions > ObjectType \"Material\" > PropertyTemplate \"FbxSurfacePhong\""));
            Assert.That(skin.Properties.Count(p => p.Name == "ShadingModel"), Is.EqualTo(1));
            var texture = skin.FindTexture("DiffuseColor");
            Assert.That(texture!.PathAsWritten, Is.EqualTo(@"D:\projects\assimp_int\test\models\OBJ\wal67ar_small.jpg"));
            Assert.That(result.ModelsUsing(skin), Is.EquivalentTo(new[] { "OK", "Kopf2", "Brust", "Kopf" }));
            Assert.That(skin.Location.ByteOffset, Is.GreaterThan(0));
            Assert.That(skin.Location.Path, Is.EqualTo("Objects > Material \"Skin\""));
        }

        [Test]
        public void GivenBigEndianBinary_WhenRead_ThenItIsByteSwappedAndSaysSo()
        {
            var result = FbxCorpus.Read(FbxCorpus.Ufbx + "maya_cube_big_endian_7400_binary.fbx");

            Assert.That(result.Document!.IsBigEndian, Is.True);
            Assert.That(FbxCorpus.WithCode(result, FbxCodes.BigEndian), Has.Count.EqualTo(1));
            var lambert = FbxCorpus.Material(result, "lambert1");
            Assert.That(FbxCorpus.Numbers(lambert, "DiffuseColor"), Is.EqualTo(new[] { 0.5, 0.5, 0.5 }).Within(1e-6));
            Assert.That(result.ModelsUsing(lambert), Is.EqualTo(new[] { "pCube1" }));
        }

        [Test]
        public void GivenFbx58_WhenRead_ThenItIsRefusedAsLegacy()
        {
            var result = FbxCorpus.Read(FbxCorpus.Ufbx + "max2009_cube_texture_5800_ascii.fbx");

            Assert.That(result.Materials, Is.Empty);
            Assert.That(result.Diagnostics.Single().Code, Is.EqualTo(FbxCodes.LegacyFormat));
            Assert.That(result.Diagnostics.Single().Severity, Is.EqualTo(Severity.Error));
        }

        [Test]
        public void GivenHeaderWhoseNulBytesBecameSpaces_WhenRead_ThenItIsRejectedCleanly()
        {
            var result = FbxCorpus.Read("assimp+assimp/test/models/FBX/transparentTest.fbx");

            var d = result.Diagnostics.Single();
            Assert.That(d.Code, Is.EqualTo(FbxCodes.DamagedHeader));
            Assert.That(d.Message, Does.Contain("text-mode transfer"));
            Assert.That(result.Document, Is.Null);
        }

        [Test]
        public void GivenAscii61_WhenRead_ThenNamedConnectionsBindTheTexture()
        {
            var result = FbxCorpus.Read(FbxCorpus.Ufbx + "max2009_cube_texture_6100_ascii.fbx");

            Assert.That(result.Document!.Version, Is.EqualTo(6100));
            var clouds = FbxCorpus.Material(result, "Clouds");
            Assert.That(clouds.Find("ShininessExponent")!.Value.Scalar(), Is.EqualTo(1.99999991737042).Within(1e-12));
            Assert.That(clouds.FindTexture("DiffuseColor")!.PathAsWritten, Is.EqualTo(@"..\..\tiny_clouds.png"));
            Assert.That(FbxCorpus.Option(clouds.FindTexture("DiffuseColor")!, "UVSet"), Is.EqualTo("UVChannel_1"));
            Assert.That(clouds.Location.Line, Is.EqualTo(252));
            Assert.That(result.ModelsUsing(clouds), Is.EqualTo(new[] { "Box01" }));
        }

        [Test]
        public void GivenAsciiQuotesAndBinaryColons_WhenRead_ThenNamesAreExact()
        {
            Assert.That(FbxCorpus.Read(FbxCorpus.Ufbx + "max_quote_7500_ascii.fbx").Materials.Single().Name, Is.EqualTo("&&q&qu&quo&quot\"\""));
            Assert.That(FbxCorpus.Read(FbxCorpus.Ufbx + "max_colon_name_7500_binary.fbx").Materials.Single().Name, Is.EqualTo("Material::Pink"));
        }

        [Test]
        public void GivenNonAsciiNames_WhenRead_ThenTheyAreDecodedAsUtf8()
        {
            var result = FbxCorpus.Read(FbxCorpus.Ufbx + "blender_279_unicode_7400_binary.fbx");

            Assert.That(result.ModelsUsing(result.Materials.Single()), Is.EqualTo(new[] { "aβカ😂" }));
        }

        [Test]
        public void GivenNamesThatAreDifferentInvalidUtf8_WhenRead_ThenTheyStayDistinctAndAreReported()
        {
            var result = FbxCorpus.Read(FbxCorpus.Ufbx + "synthetic_unicode_error_identity_7700_binary.fbx");

            var names = result.Materials.Select(m => m.Name).ToList();
            Assert.That(names, Has.Count.EqualTo(3));
            Assert.That(names.Distinct().Count(), Is.EqualTo(3), string.Join(" | ", names));
            Assert.That(names.Count(n => n.Contains("\\x")), Is.EqualTo(2));
            Assert.That(FbxCorpus.WithCode(result, FbxCodes.InvalidUtf8), Has.Count.EqualTo(1));
        }

        [Test]
        public void GivenLayeredTexture_WhenRead_ThenTheFirstLayerIsBoundWithTheLayerFacts()
        {
            var result = FbxCorpus.Read(FbxCorpus.Ufbx + "maya_texture_layers_7500_binary.fbx");

            var diffuse = FbxCorpus.Material(result, "lambert2").FindTexture("DiffuseColor")!;
            Assert.That(FbxCorpus.Option(diffuse, "LayeredTexture"), Is.EqualTo("layeredTexture1"));
            Assert.That(FbxCorpus.Option(diffuse, "Layers"), Is.EqualTo("3"));
            Assert.That(FbxCorpus.Option(diffuse, "BlendModes"), Is.EqualTo("2 4 1"));
            Assert.That(FbxCorpus.Option(diffuse, "Alphas"), Is.EqualTo("0.75 0.5 1"));
            // Layer 0 as ufbx orders them (test_material.h maya_texture_layers: weight, diffuse, ambient).
            Assert.That(diffuse.PathAsWritten, Is.EqualTo(@"textures\checkerboard_weight.png"));
        }

        [Test]
        public void GivenAnimatedMaterialColour_WhenRead_ThenTheStoredValueIsKeptAndTheAnimationNoted()
        {
            var result = FbxCorpus.Read(FbxCorpus.Ufbx + "maya_material_anim_7700_ascii.fbx");

            var d = FbxCorpus.WithCode(result, FbxCodes.AnimatedProperty).Single();
            Assert.That(d.Message, Does.Contain("DiffuseColor"));
            Assert.That(d.Location.Line, Is.GreaterThan(0));
        }

        [Test]
        public void Given3dsMaxOslMapChain_WhenRead_ThenTheBitmapInsideIsBound()
        {
            var result = FbxCorpus.Read(FbxCorpus.Ufbx + "max_texture_mapping_7700_binary.fbx");

            var material = result.Materials.Single();
            Assert.That(material.FindTexture("3dsMax|Parameters|base_color_map")!.PathAsWritten, Is.EqualTo(@"D:\Dev\clean\ufbx\data\textures\checkerboard_diffuse.png"));
            Assert.That(FbxCorpus.WithCode(result, FbxCodes.FileNameFromMapParameter), Is.Not.Empty);
        }

        [Test]
        public void GivenMaterialsOnly_WhenRead_ThenGeometryIsSkippedByOffsetAndTheFullTreeOptionReadsIt()
        {
            var path = "ufbx+ufbx/data/maya_textured_cube_7500_binary.fbx";
            var lean = FbxCorpus.Read(path).Document!;
            var full = FbxCorpus.Read(path, new FbxReaderOptions { MaterialsOnly = false }).Document!;

            var leanGeometry = lean.Objects.First(o => o.ClassName == "Geometry").Record;
            var fullGeometry = full.Objects.First(o => o.ClassName == "Geometry").Record;
            Assert.That(leanGeometry.ChildrenSkipped, Is.True);
            Assert.That(leanGeometry.Children, Is.Empty);
            var vertices = fullGeometry.Find("Vertices")!.Values.Single().Array!;
            var decoded = vertices.Decode(out var problem);
            Assert.That(problem, Is.Null);
            Assert.That(decoded!.Length, Is.EqualTo(vertices.Count));
            Assert.That(decoded.Length % 3, Is.Zero);
            Assert.That(lean.Objects.First(o => o.ClassName == "Material").Record.Children, Is.Not.Empty);
        }

        [Test]
        public void GivenCompressedByteArray_WhenDecoded_ThenItInflatesToTheDeclaredCount()
        {
            var document = FbxCorpus.Read("assimp+assimp/test/models/FBX/boxWithCompressedCTypeArray.FBX", new FbxReaderOptions { MaterialsOnly = false }).Document!;

            var arrays = Descendants(document.Root).SelectMany(r => r.Values).Where(v => v.Array != null && v.Array.ElementType == 'c').Select(v => v.Array!).ToList();
            Assert.That(arrays, Is.Not.Empty);
            foreach (var array in arrays)
            {
                Assert.That(array.Encoding, Is.EqualTo(1));
                Assert.That(array.Decode(out var problem), Has.Length.EqualTo(array.Count), problem);
            }
        }

        [Test]
        public void GivenDuplicatedMaterialNames_WhenRead_ThenBothAreKeptAndReported()
        {
            var result = FbxCorpus.Read("assimp+assimp/test/models-nonbsd/FBX/2013_BINARY/jeep1.fbx");

            Assert.That(result.Materials.Select(m => m.Name), Is.EqualTo(new[] { "Material01", "Material01" }));
            Assert.That(FbxCorpus.WithCode(result, FbxCodes.DuplicateName), Has.Count.EqualTo(1));
        }

        [Test]
        public void GivenATextureLookup_WhenNothingIsFound_ThenEveryCandidateIsAskedInOrderAndTheWrittenPathReportedMissing()
        {
            var asked = new List<string>();
            TextureResolution Nowhere(string written, string folder, string? model)
            {
                asked.Add(written);
                return new TextureResolution(written, null, TextureResolutionKind.Missing, "not found", new[] { folder + "/" + written }, 0);
            }

            var result = FbxReader.Read(FbxBinaryBuilder.MaterialScene(7400).Build(), "/models/scene.fbx", new FbxReaderOptions { ResolveTexture = Nowhere });

            Assert.That(asked, Is.EqualTo(new[] { @"textures\bricks.png", "C:/art/bricks.png", System.IO.Path.Combine("/models", "scene.fbm", "bricks.png") }),
                "RelativeFilename, then FileName, then the FBX SDK's media folder (no copy was extracted)");
            var texture = result.Materials.Single().FindTexture("DiffuseColor")!;
            Assert.That(texture.ResolvedPath, Is.Null);
            Assert.That(FbxCorpus.WithCode(result, TextureCodes.Missing).Single().Message, Does.Contain(@"'textures\bricks.png' not found"));
        }

        [Test]
        public void GivenNoTextureLookup_WhenRead_ThenTexturesStayUnresolvedAndNothingIsReported()
        {
            var result = FbxReader.Read(FbxBinaryBuilder.MaterialScene(7400).Build(), "/models/scene.fbx");

            Assert.That(result.Materials.Single().FindTexture("DiffuseColor")!.ResolvedPath, Is.Null);
            Assert.That(FbxCorpus.WithCode(result, TextureCodes.Missing), Is.Empty);
        }

        [Test]
        public void GivenSynthesisedScene_WhenRead_ThenValuesTemplateAndConnectionAreRead([Values(7400, 7500)] int version)
        {
            var result = FbxReader.Read(FbxBinaryBuilder.MaterialScene(version).Build(), "scene.fbx");

            Assert.That(FbxCorpus.All(result), Is.Empty, string.Join("\n", FbxCorpus.All(result)));
            var red = result.Materials.Single();
            Assert.That(red.Name, Is.EqualTo("Red"));
            Assert.That(FbxCorpus.Numbers(red, "DiffuseColor"), Is.EqualTo(new[] { 1.0, 0.0, 0.0 }));
            Assert.That(red.Find("ShininessExponent")!.IsDefault, Is.True);
            Assert.That(red.Find("ShininessExponent")!.Value.Scalar(), Is.EqualTo(20));
            Assert.That(red.FindTexture("DiffuseColor")!.PathAsWritten, Is.EqualTo(@"textures\bricks.png"));
            Assert.That(FbxCorpus.Option(red.FindTexture("DiffuseColor")!, "FileName"), Is.EqualTo("C:/art/bricks.png"));
            Assert.That(result.ModelsUsing(red), Is.EqualTo(new[] { "Cube" }));
        }

        [Test]
        public void GivenFilesReadOneAfterAnother_WhenEachIsReadAgain_ThenTheResultsAreTheSame()
        {
            // A thread reuses its scene and string table from read to read: nothing of one file may show in the next, so a
            // read after others on one thread gives what the same read gives on a thread that has read nothing yet.
            var files = new[] { "assimp+assimp/test/models/FBX/spider.fbx", FbxCorpus.Ufbx + "maya_texture_layers_7500_binary.fbx", FbxCorpus.Ufbx + "max2009_cube_texture_6100_ascii.fbx", FbxCorpus.Ufbx + "synthetic_unicode_error_identity_7700_binary.fbx" };
            var alone = files.Select(f => OnFreshThread(() => Describe(FbxCorpus.Read(f)))).ToList();
            var inTurn = OnFreshThread(() => files.Concat(files.Reverse()).Select(f => Describe(FbxCorpus.Read(f))).ToList());

            Assert.That(inTurn.Take(files.Length), Is.EqualTo(alone));
            Assert.That(inTurn.Skip(files.Length).Reverse(), Is.EqualTo(alone));
            Assert.That(alone.Select(d => d.Length), Has.All.GreaterThan(100));
        }

        [Test]
        public void GivenMaterialsOnlyReadOfAFile_WhenItsTreeIsInspected_ThenItIsTheTreeAStreamReadKeeps()
        {
            const string file = FbxCorpus.Ufbx + "maya_textured_cube_7500_binary.fbx";
            var lazy = FbxCorpus.Read(file).Document!;
            FbxDocument kept;
            using (var stream = File.OpenRead(FbxCorpus.PathOf(file))) kept = FbxReader.Read(stream, file).Document!;

            Assert.That(Tree(lazy.Root), Is.EqualTo(Tree(kept.Root)));
            Assert.That(lazy.Objects.Select(o => o.Id + " " + o.ClassName + " " + o.Name), Is.EqualTo(kept.Objects.Select(o => o.Id + " " + o.ClassName + " " + o.Name)));
            Assert.That(lazy.Objects.Single(o => o.ClassName == "Geometry").Record.ChildrenSkipped, Is.True);
        }

        private static T OnFreshThread<T>(System.Func<T> work)
        {
            var result = default(T)!;
            System.Exception? failure = null;
            var thread = new System.Threading.Thread(() =>
            {
                try
                {
                    result = work();
                }
                catch (System.Exception e)
                {
                    failure = e;
                }
            });
            thread.Start();
            thread.Join();
            // An ignored or inconclusive test (no corpus beside a fresh clone) keeps its outcome across the thread.
            if (failure is ResultStateException outcome) System.Runtime.ExceptionServices.ExceptionDispatchInfo.Capture(outcome).Throw();
            if (failure != null) throw new System.InvalidOperationException("the read failed", failure);
            return result;
        }

        /// <summary>Every material of a read as text: names, values, locations, textures with their options, diagnostics, models.</summary>
        private static string Describe(FbxReadResult result)
        {
            var text = new System.Text.StringBuilder();
            foreach (var d in FbxCorpus.All(result)) text.Append(d).Append('\n');
            foreach (var m in result.Materials)
            {
                text.Append(m.Name).Append(' ').Append(m.Flavour).Append(' ').Append(m.Location).Append('\n');
                foreach (var p in m.Properties) text.Append(p).Append(' ').Append(p.Location).Append('\n');
                foreach (var t in m.Textures) text.Append(t).Append(' ').Append(t.Location).Append(' ').Append(string.Join(";", t.Options)).Append('\n');
                text.Append(string.Join(",", result.ModelsUsing(m))).Append('\n');
            }
            return text.ToString();
        }

        private static System.Collections.Generic.List<string> Tree(FbxRecord root)
            => Descendants(root).Select(r => r.Path + " @" + r.Offset + "-" + r.EndOffset + (r.ChildrenSkipped ? " skipped" : "") + ": " + string.Join(", ", r.Values)).ToList();

        private static System.Collections.Generic.IEnumerable<FbxRecord> Descendants(FbxRecord record)
        {
            foreach (var child in record.Children)
            {
                yield return child;
                foreach (var d in Descendants(child)) yield return d;
            }
        }
    }
}

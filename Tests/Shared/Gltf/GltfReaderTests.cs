using System;
using System.IO;
using System.Linq;
using System.Text;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Readers.Gltf;
using MaterialConverter.Model.Textures;
using NUnit.Framework;

namespace MaterialConverter.Tests.Gltf
{
    /// <summary>The glTF reader on the corpus and on small hand-made files: containers, JSON, images, extraction, limits.</summary>
    [TestFixture]
    public class GltfReaderTests
    {
        /// <summary>The 1x1 PNG signature plus a few bytes: enough for extraction to sniff and copy.</summary>
        private static readonly byte[] s_Png = { 0x89, (byte)'P', (byte)'N', (byte)'G', 0x0D, 0x0A, 0x1A, 0x0A, 1, 2, 3, 4, 5 };

        [Test]
        public void GivenTheCorpus_WhenListed_ThenAll31GltfAndGlbFilesAreFound()
        {
            var files = GltfTestSupport.CorpusFiles().ToList();
            Assert.That(files, Has.Count.EqualTo(GltfTestSupport.CorpusFileCount), string.Join("\n", files));
            Assert.That(files.Count(f => f.EndsWith(".glb", StringComparison.Ordinal)), Is.EqualTo(3));
        }

        [TestCaseSource(typeof(GltfTestSupport), nameof(GltfTestSupport.CorpusCases))]
        public void GivenACorpusFile_WhenRead_ThenItHasMaterialsAndNoErrors(string file)
        {
            var document = GltfReader.ReadFile(GltfTestSupport.CorpusPath(file));

            Assert.That(document.Diagnostics.Where(d => d.Severity == Severity.Error), Is.Empty, GltfTestSupport.Describe(document.Diagnostics));
            Assert.That(document.Materials, Is.Not.Empty);
            foreach (var material in document.Materials)
                Assert.That(material.Diagnostics.Where(d => d.Severity == Severity.Error), Is.Empty, material.Name + ":\n" + GltfTestSupport.Describe(material.Diagnostics));
            Assert.That(document.Version, Is.EqualTo("2.0"));
        }

        [Test]
        public void GivenTheCorpus_WhenEveryFileIsRead_ThenTheMaterialCountsMatchTheManifest()
        {
            var total = GltfTestSupport.CorpusFiles().Sum(f => GltfReader.ReadFile(GltfTestSupport.CorpusPath(f)).Materials.Count);
            // MANIFEST.md per-row counts: assimp 19+9+1+1+1+5+2, Blender-IO 2+1+1+2+2+3+1+1+1+1+18+5+5+5+7+1+2+18, glTFast 24+6+10+1,
            // trimesh 6+5.
            Assert.That(total, Is.EqualTo(166));
        }

        [Test]
        public void GivenAGlbWithAnImageInTheBinaryChunk_WhenExtracted_ThenTheExactBytesAreWrittenInsideTheFolder()
        {
            var json = "{\"asset\":{\"version\":\"2.0\"},\"buffers\":[{\"byteLength\":20}],\"bufferViews\":[{\"buffer\":0,\"byteOffset\":4,\"byteLength\":13}],"
                       + "\"images\":[{\"bufferView\":0,\"mimeType\":\"image/png\",\"name\":\"../../../etc/passwd\"}],\"textures\":[{\"source\":0}],"
                       + "\"materials\":[{\"name\":\"m\",\"pbrMetallicRoughness\":{\"baseColorTexture\":{\"index\":0}}}]}";
            var bin = new byte[20];
            Array.Copy(s_Png, 0, bin, 4, s_Png.Length);
            var folder = TestPaths.NewTempFolder();

            var document = GltfReader.Read(Glb(json, bin), Path.Combine(folder, "model.glb"), new GltfReaderOptions { ExtractImagesTo = Path.Combine(folder, "images") });

            var texture = document.Materials[0].Textures.Single();
            Assert.That(document.IsBinary, Is.True);
            Assert.That(texture.ResolvedPath, Is.Not.Null, GltfTestSupport.Describe(document.Diagnostics));
            Assert.That(Path.GetDirectoryName(texture.ResolvedPath), Is.EqualTo(Path.Combine(folder, "images")));
            Assert.That(Path.GetFileName(texture.ResolvedPath), Is.EqualTo("model_image0_etc_passwd.png"), "the image name is sanitised, never a path");
            Assert.That(File.ReadAllBytes(texture.ResolvedPath!), Is.EqualTo(s_Png));
            GltfTestSupport.Single(document.Diagnostics, GltfCodes.ImageExtracted);
        }

        [Test]
        public void GivenADataUriImage_WhenExtractedTwice_ThenTheIdenticalFileIsReused()
        {
            var uri = "data:image/png;base64," + Convert.ToBase64String(s_Png);
            var json = GltfTestSupport.Document("{\"pbrMetallicRoughness\":{\"baseColorTexture\":{\"index\":0}}}").Replace("{\"uri\":\"t0.png\"}", "{\"uri\":\"" + uri + "\"}");
            var folder = TestPaths.NewTempFolder();
            var options = new GltfReaderOptions { ExtractImagesTo = folder };

            var first = GltfTestSupport.Read(json, options);
            var second = GltfTestSupport.Read(json, options);

            Assert.That(Directory.GetFiles(folder), Has.Length.EqualTo(1));
            Assert.That(File.ReadAllBytes(first.Materials[0].Textures[0].ResolvedPath!), Is.EqualTo(s_Png));
            Assert.That(second.Materials[0].Textures[0].ResolvedPath, Is.EqualTo(first.Materials[0].Textures[0].ResolvedPath));
            StringAssert.Contains("identical file reused", GltfTestSupport.Single(second.Diagnostics, GltfCodes.ImageExtracted).Message);
        }

        [Test]
        public void GivenAnEmbeddedImageOverTheLimit_WhenExtracted_ThenItIsRefusedAndNothingIsWritten()
        {
            var uri = "data:image/png;base64," + Convert.ToBase64String(new byte[300]);
            var json = GltfTestSupport.Document("{\"pbrMetallicRoughness\":{\"baseColorTexture\":{\"index\":0}}}").Replace("{\"uri\":\"t0.png\"}", "{\"uri\":\"" + uri + "\"}");
            var folder = TestPaths.NewTempFolder();

            var document = GltfTestSupport.Read(json, new GltfReaderOptions { ExtractImagesTo = folder, MaxImageBytes = 100 });

            Assert.That(GltfTestSupport.Single(document.Diagnostics, GltfCodes.TooLarge).Severity, Is.EqualTo(Severity.Error));
            Assert.That(Directory.GetFiles(folder), Is.Empty);
            Assert.That(document.Materials[0].Textures[0].ResolvedPath, Is.Null);
        }

        [Test]
        public void GivenNoExtractionFolder_WhenAnImageIsEmbedded_ThenTheTextureIsMissingWithAnInfo()
        {
            var uri = "data:image/png;base64," + Convert.ToBase64String(s_Png);
            var json = GltfTestSupport.Document("{\"pbrMetallicRoughness\":{\"baseColorTexture\":{\"index\":0}}}").Replace("{\"uri\":\"t0.png\"}", "{\"uri\":\"" + uri + "\"}");

            var document = GltfTestSupport.Read(json);

            Assert.That(document.Materials[0].Textures[0].ResolvedPath, Is.Null);
            Assert.That(document.Materials[0].Textures[0].PathAsWritten, Is.EqualTo("images[0] (embedded image/png)"));
            Assert.That(GltfTestSupport.Single(document.Diagnostics, GltfCodes.EmbeddedNotExtracted).Severity, Is.EqualTo(Severity.Info));
        }

        [Test]
        public void GivenABufferViewPastItsBuffer_WhenExtracted_ThenItIsAnErrorAndNothingIsRead()
        {
            var json = "{\"asset\":{\"version\":\"2.0\"},\"buffers\":[{\"byteLength\":8}],\"bufferViews\":[{\"buffer\":0,\"byteOffset\":4,\"byteLength\":13}],"
                       + "\"images\":[{\"bufferView\":0,\"mimeType\":\"image/png\"}],\"textures\":[{\"source\":0}],"
                       + "\"materials\":[{\"pbrMetallicRoughness\":{\"baseColorTexture\":{\"index\":0}}}]}";
            var folder = TestPaths.NewTempFolder();

            var document = GltfReader.Read(Glb(json, new byte[8]), Path.Combine(folder, "m.glb"), new GltfReaderOptions { ExtractImagesTo = folder });

            StringAssert.Contains("runs past buffer 0", GltfTestSupport.Single(document.Diagnostics, GltfCodes.ImageInvalid).Message);
            Assert.That(Directory.GetFiles(folder), Is.Empty);
        }

        [Test]
        public void GivenATruncatedGlb_WhenRead_ThenTheHeaderMismatchIsAnError()
        {
            var glb = Glb("{\"asset\":{\"version\":\"2.0\"},\"materials\":[{\"name\":\"kept\"}]}", new byte[64]);
            var cut = glb.Take(glb.Length - 40).ToArray();

            var document = GltfReader.Read(cut, "cut.glb");

            var diagnostics = document.Diagnostics.Where(d => d.Code == GltfCodes.InvalidGlb).ToList();
            Assert.That(diagnostics, Has.Count.EqualTo(2), GltfTestSupport.Describe(document.Diagnostics));
            StringAssert.Contains("(truncated)", diagnostics[0].Message);
            StringAssert.Contains("chunk 1", diagnostics[1].Message);
            Assert.That(document.Materials.Single().Name, Is.EqualTo("kept"), "the JSON chunk still fits and is read");
        }

        [TestCase(1u, GltfCodes.UnsupportedVersion)]
        [TestCase(3u, GltfCodes.InvalidGlb)]
        public void GivenAGlbOfAnotherVersion_WhenRead_ThenNothingIsRead(uint version, string code)
        {
            var glb = Glb("{\"asset\":{\"version\":\"2.0\"}}", null);
            BitConverter.GetBytes(version).CopyTo(glb, 4);

            var document = GltfReader.Read(glb, "old.glb");

            Assert.That(GltfTestSupport.Single(document.Diagnostics, code).Location.ByteOffset, Is.EqualTo(4));
            Assert.That(document.Materials, Is.Empty);
        }

        [Test]
        public void GivenAGlbWhoseFirstChunkIsNotJson_WhenRead_ThenItIsRefused()
        {
            var glb = Glb("{}", null);
            glb[16] = (byte)'X';

            var document = GltfReader.Read(glb, "bad.glb");

            StringAssert.Contains("not JSON", GltfTestSupport.Single(document.Diagnostics, GltfCodes.InvalidGlb).Message);
        }

        [Test]
        public void GivenAJsonChunkOverTheLimit_WhenRead_ThenItIsRefused()
        {
            var document = GltfReader.Read(Glb("{\"asset\":{\"version\":\"2.0\"}}", null), "big.glb", new GltfReaderOptions { MaxJsonBytes = 8 });

            Assert.That(GltfTestSupport.Single(document.Diagnostics, GltfCodes.TooLarge).Severity, Is.EqualTo(Severity.Error));
        }

        [Test]
        public void GivenBrokenJson_WhenRead_ThenTheErrorHasItsLine()
        {
            var document = GltfTestSupport.Read("{\"asset\":{\"version\":\"2.0\"},\n\"materials\":[{\"name\": }]}");

            var error = GltfTestSupport.Single(document.Diagnostics, GltfCodes.InvalidJson);
            Assert.That(error.Location.Line, Is.EqualTo(2));
            Assert.That(document.Materials, Is.Empty);
        }

        [Test]
        public void GivenJsonNestedOneHundredThousandDeep_WhenRead_ThenTheDepthLimitStopsItWithoutAStackOverflow()
        {
            var deep = new string('[', 100000) + new string(']', 100000);
            var document = GltfTestSupport.Read("{\"asset\":{\"version\":\"2.0\"},\"materials\":[{\"extras\":" + deep + "}]}");
            Assert.That(document.Diagnostics.Count, Is.GreaterThan(0));
            Assert.That(document.Diagnostics.Any(d => d.Severity == MaterialConverter.Model.Diagnostics.Severity.Error), Is.True, string.Join("\n", document.Diagnostics));
        }

        [Test]
        public void GivenJsonNestedBeyondTheLimit_WhenRead_ThenItIsRefusedWithoutOverflow()
        {
            var deep = new string('[', 5000) + new string(']', 5000);

            var document = GltfTestSupport.Read("{\"asset\":{\"version\":\"2.0\"},\"extras\":" + deep + "}");

            StringAssert.Contains("MaxDepth of 64", GltfTestSupport.Single(document.Diagnostics, GltfCodes.InvalidJson).Message);
        }

        [TestCase("{\"asset\":{\"version\":\"1.0\"}}", "'1.0'")]
        [TestCase("{\"materials\":[]}", "no asset")]
        public void GivenAFileThatIsNotGltf2_WhenRead_ThenItIsRefused(string json, string expected)
        {
            var document = GltfTestSupport.Read(json);

            StringAssert.Contains(expected, GltfTestSupport.Single(document.Diagnostics, GltfCodes.UnsupportedVersion).Message);
        }

        [Test]
        public void GivenAByteOrderMark_WhenRead_ThenItIsSkippedWithAnInfo()
        {
            var bytes = new byte[] { 0xEF, 0xBB, 0xBF }.Concat(Encoding.UTF8.GetBytes(GltfTestSupport.Document("{\"name\":\"bom\"}"))).ToArray();

            var document = GltfReader.Read(bytes, "bom.gltf");

            Assert.That(document.Materials.Single().Name, Is.EqualTo("bom"));
            Assert.That(GltfTestSupport.Single(document.Diagnostics, GltfCodes.ByteOrderMark).Severity, Is.EqualTo(Severity.Info));
        }

        [Test]
        public void GivenAMissingFile_WhenRead_ThenItIsAnErrorNotAnException()
        {
            var document = GltfReader.ReadFile(Path.Combine(TestPaths.NewTempFolder(), "absent.gltf"));

            Assert.That(GltfTestSupport.Single(document.Diagnostics, GltfCodes.FileUnreadable).Severity, Is.EqualTo(Severity.Error));
        }

        [Test]
        public void GivenMembersOfTheWrongType_WhenRead_ThenEachIsReportedWithItsPointerAndLeftOut()
        {
            var material = GltfTestSupport.Material("{\"name\":\"m\",\"pbrMetallicRoughness\":{\"baseColorFactor\":[1,0,0],\"metallicFactor\":\"high\"},\"doubleSided\":1}");

            var wrong = material.Diagnostics.Where(d => d.Code == GltfCodes.WrongType).Select(d => d.Location.Path).ToList();
            Assert.That(wrong, Is.EquivalentTo(new[]
            {
                "/materials/0/pbrMetallicRoughness/baseColorFactor", "/materials/0/pbrMetallicRoughness/metallicFactor", "/materials/0/doubleSided",
            }));
            Assert.That(material.Find("pbrMetallicRoughness.baseColorFactor"), Is.Null);
            Assert.That(material.Find("pbrMetallicRoughness.metallicFactor"), Is.Null);
        }

        [Test]
        public void GivenATextureIndexOutOfRange_WhenRead_ThenTheReferenceIsDroppedAsAnError()
        {
            var material = GltfTestSupport.Material("{\"normalTexture\":{\"index\":9}}");

            var error = GltfTestSupport.Single(material.Diagnostics, GltfCodes.BadIndex);
            Assert.That(error.Location.Path, Is.EqualTo("/materials/0/normalTexture/index"));
            Assert.That(material.Textures, Is.Empty);
        }

        [Test]
        public void GivenAnUnknownMaterialExtension_WhenRead_ThenAnInfoNamesIt()
        {
            var material = GltfTestSupport.Material("{\"name\":\"m\",\"extensions\":{\"VENDOR_fancy\":{},\"KHR_materials_ior\":{\"ior\":1.3}}}");

            var info = GltfTestSupport.Single(material.Diagnostics, GltfCodes.UnknownExtension);
            Assert.That(info.Severity, Is.EqualTo(Severity.Info));
            StringAssert.Contains("VENDOR_fancy", info.Message);
            Assert.That(material.Find("KHR_materials_ior.ior")!.Value.Scalar(), Is.EqualTo(1.3).Within(1e-9));
        }

        [Test]
        public void GivenARequiredExtensionTheReaderLacks_WhenRead_ThenItIsReported()
        {
            var document = GltfTestSupport.Read(GltfTestSupport.Document("{}", "\"extensionsRequired\":[\"KHR_draco_mesh_compression\",\"VENDOR_shading\"],"));

            StringAssert.Contains("VENDOR_shading", GltfTestSupport.Single(document.Diagnostics, GltfCodes.RequiredExtension).Message);
        }

        [Test]
        public void GivenATextureOnlyInKtx2_WhenRead_ThenTheBasisuSourceIsUsedAndTheFormatIsLost()
        {
            var json = "{\"asset\":{\"version\":\"2.0\"},\"images\":[{\"uri\":\"a.ktx2\",\"mimeType\":\"image/ktx2\"}],"
                       + "\"textures\":[{\"extensions\":{\"KHR_texture_basisu\":{\"source\":0}}}],\"materials\":[{\"emissiveTexture\":{\"index\":0}}]}";

            var document = GltfTestSupport.Read(json);

            var texture = document.Materials[0].Textures.Single();
            Assert.That(texture.PathAsWritten, Is.EqualTo("a.ktx2"));
            Assert.That(texture.Options.Single(o => o.Key == "imageExtension").Value, Is.EqualTo("KHR_texture_basisu"));
            Assert.That(GltfTestSupport.Single(document.Diagnostics, GltfCodes.ImageFormat).Severity, Is.EqualTo(Severity.Lost));
        }

        [Test]
        public void GivenRemoteAndPercentEncodedUris_WhenRead_ThenRemoteIsNotFetchedAndEncodedNamesResolve()
        {
            var folder = TestPaths.NewTempFolder();
            File.WriteAllBytes(Path.Combine(folder, "my tex.png"), s_Png);
            var json = GltfTestSupport.Document("{\"pbrMetallicRoughness\":{\"baseColorTexture\":{\"index\":0}},\"emissiveTexture\":{\"index\":1},\"emissiveFactor\":[1,1,1]}")
                .Replace("\"t0.png\"", "\"my%20tex.png\"").Replace("\"t1.png\"", "\"https://example.com/x.png\"");

            var document = GltfTestSupport.Read(json, path: Path.Combine(folder, "m.gltf"));

            var textures = document.Materials[0].Textures;
            Assert.That(textures[0].ResolvedPath, Is.EqualTo(Path.Combine(folder, "my tex.png")));
            Assert.That(textures[0].ResolvedHow, Is.EqualTo("as written"));
            Assert.That(textures[1].ResolvedPath, Is.Null);
            Assert.That(GltfTestSupport.Single(document.Diagnostics, GltfCodes.RemoteImage).Severity, Is.EqualTo(Severity.Info));
            var converted = MaterialConverter.Pipeline.MaterialConversion.Convert(document.Materials[0], MaterialConverter.Model.Options.EffectiveOptions.Defaults,
                MaterialConverter.Interpretation.Gltf.GltfInterpreter.Interpret);
            Assert.That(converted.Diagnostics.Single(d => d.Code == MaterialConverter.Octane.Building.OctaneBuildCodes.MissingTexture).Severity, Is.EqualTo(Severity.Lost),
                "the loss is reported once, where the graph leaves the texture out");
        }

        [Test]
        public void GivenACustomResolver_WhenAnImageIsMissing_ThenTheResolverDecides()
        {
            TextureResolution Resolve(string relative, string modelFolder, string? model)
                => new TextureResolution(relative, "/found/" + relative, TextureResolutionKind.SearchFolder, "search folder", new string[0], 0);

            var document = GltfTestSupport.Read(GltfTestSupport.Document("{\"normalTexture\":{\"index\":3}}"), new GltfReaderOptions { ResolveTexture = Resolve });

            Assert.That(document.Materials[0].Textures[0].ResolvedPath, Is.EqualTo("/found/t3.png"));
            Assert.That(document.Materials[0].Textures[0].ResolvedHow, Is.EqualTo("search folder"));
        }

        [Test]
        public void GivenTextureInfoAndTransform_WhenRead_ThenRawValuesTexCoordOverrideAndSamplerAreKept()
        {
            var material = GltfTestSupport.Material(
                "{\"normalTexture\":{\"index\":2,\"texCoord\":1,\"scale\":0.5,\"extensions\":{\"KHR_texture_transform\":{\"offset\":[0.25,0.5],\"rotation\":0.3,\"scale\":[2,3],\"texCoord\":2}}}}");

            var texture = material.FindTexture("normalTexture")!;
            Assert.That(texture.UvSet, Is.EqualTo(2), "KHR_texture_transform texCoord overrides the textureInfo's");
            Assert.That(texture.UvOffset, Is.EqualTo(new[] { 0.25, 0.5, 0 }));
            Assert.That(texture.UvScale, Is.EqualTo(new[] { 2.0, 3.0, 1 }));
            Assert.That(texture.UvRotation, Is.EqualTo(0.3).Within(1e-12));
            Assert.That(texture.Strength, Is.EqualTo(0.5));
            Assert.That(texture.Options.Single(o => o.Key == "wrapS").Value, Is.EqualTo("33071"));
            Assert.That(texture.Options.Single(o => o.Key == "wrapT").Value, Is.EqualTo("33648"));
            Assert.That(texture.Location.Path, Is.EqualTo("/materials/0/normalTexture"));
        }

        [Test]
        public void GivenVariants_WhenRead_ThenTheDocumentListsThemAndEachMaterialNamesItsOwn()
        {
            var document = GltfReader.ReadFile(GltfTestSupport.CorpusPath("KhronosGroup+glTF-Blender-IO/tests/roundtrip/18_variants/18_variants.gltf"));

            Assert.That(document.Variants, Is.EqualTo(new[] { "Variant_Red", "Variant_Blue" }));
            GltfTestSupport.Single(document.Diagnostics, GltfCodes.Variants);
            var white = document.Materials.Single(m => m.Name == "White");
            Assert.That(white.Find("KHR_materials_variants")!.Value.Text, Is.EqualTo("Variant_Blue, Variant_Red"));
        }

        [Test]
        public void GivenMeshes_WhenRead_ThenDefaultMaterialUseIsKnownAndAbsentWithoutPrimitives()
        {
            var withMesh = GltfTestSupport.Read(GltfTestSupport.Document("{},{}").Replace("\"materials\":", "\"meshes\":[{\"primitives\":[{\"attributes\":{},\"material\":1}]}],\"materials\":"));
            var library = GltfTestSupport.Read(GltfTestSupport.Document("{}"));

            Assert.That(withMesh.IsUsedByDefault(0), Is.False);
            Assert.That(withMesh.IsUsedByDefault(1), Is.True);
            Assert.That(library.IsUsedByDefault(0), Is.Null);
        }

        [Test]
        public void GivenNoMaterials_WhenRead_ThenAnInfoSaysSo()
        {
            var document = GltfTestSupport.Read("{\"asset\":{\"version\":\"2.0\"},\"meshes\":[{\"primitives\":[{\"attributes\":{}}]}]}");

            StringAssert.Contains("default material", GltfTestSupport.Single(document.Diagnostics, GltfCodes.NoMaterials).Message);
        }

        [Test]
        public void GivenAnUnnamedMaterial_WhenRead_ThenItIsNamedFromItsIndex()
        {
            var material = GltfTestSupport.Material("{}");

            Assert.That(material.Name, Is.EqualTo("material_0"));
            GltfTestSupport.Single(material.Diagnostics, GltfCodes.UnnamedMaterial);
        }

        [Test]
        public void GivenLineInformation_WhenAPropertyIsRead_ThenItsLocationHasLineColumnAndPointer()
        {
            var document = GltfTestSupport.Read("{\"asset\":{\"version\":\"2.0\"},\n\"materials\":[\n{\"name\":\"m\",\n\"alphaCutoff\":0.3}]}");

            var cutoff = document.Materials[0].Find("alphaCutoff")!;
            Assert.That(cutoff.Location.Line, Is.EqualTo(4));
            Assert.That(cutoff.Location.Path, Is.EqualTo("/materials/0/alphaCutoff"));
            Assert.That(cutoff.Location.File, Is.EqualTo(GltfTestSupport.VirtualPath));
        }

        /// <summary>A GLB 2.0 container: header, JSON chunk (space-padded), optional BIN chunk (zero-padded).</summary>
        internal static byte[] Glb(string json, byte[]? bin)
        {
            var jsonBytes = Encoding.UTF8.GetBytes(json);
            var jsonPadded = (jsonBytes.Length + 3) / 4 * 4;
            var binPadded = bin == null ? 0 : (bin.Length + 3) / 4 * 4;
            var total = 12 + 8 + jsonPadded + (bin == null ? 0 : 8 + binPadded);
            var stream = new MemoryStream();
            var writer = new BinaryWriter(stream);
            writer.Write(GlbMagic);
            writer.Write(2u);
            writer.Write((uint)total);
            writer.Write((uint)jsonPadded);
            writer.Write(0x4E4F534Au);
            writer.Write(jsonBytes);
            for (var i = jsonBytes.Length; i < jsonPadded; i++) writer.Write((byte)' ');
            if (bin != null)
            {
                writer.Write((uint)binPadded);
                writer.Write(0x004E4942u);
                writer.Write(bin);
                for (var i = bin.Length; i < binPadded; i++) writer.Write((byte)0);
            }
            writer.Flush();
            return stream.ToArray();
        }

        private const uint GlbMagic = 0x46546C67;
    }
}

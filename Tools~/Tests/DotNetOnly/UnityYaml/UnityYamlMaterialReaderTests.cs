using System.IO;
using System.Linq;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Readers.UnityMaterial;
using MaterialConverter.UnityYaml;
using MaterialConverter.Tests.Unity;
using NUnit.Framework;

namespace MaterialConverter.Tests.UnityYaml
{
    /// <summary>The .mat YAML reader and the .meta GUID lookup, on the corpus and on small hand-made projects.</summary>
    [TestFixture]
    public class UnityYamlMaterialReaderTests
    {
        private const string MatHeader = "%YAML 1.1\n%TAG !u! tag:unity3d.com,2011:\n--- !u!21 &2100000\nMaterial:\n";

        [Test]
        public void GivenTheCorpus_WhenListed_ThenAll51MaterialFilesAreFound()
        {
            Assert.That(UnityCorpus.Files().ToList(), Has.Count.EqualTo(UnityCorpus.MaterialFileCount));
        }

        [TestCaseSource(typeof(UnityCorpus), nameof(UnityCorpus.Cases))]
        public void GivenACorpusMat_WhenRead_ThenItHasOneMaterialAndNoErrors(string relative)
        {
            var file = new UnityYamlMaterialReader(UnityCorpus.ProjectOf(relative)).Read(UnityCorpus.PathOf(relative));

            Assert.That(file.Diagnostics.Where(d => d.Severity == Severity.Error), Is.Empty, string.Join("\n", file.Diagnostics));
            Assert.That(file.Materials, Has.Count.EqualTo(1));
            var m = file.Materials[0];
            Assert.That(m.Diagnostics.Where(d => d.Severity == Severity.Error), Is.Empty, string.Join("\n", m.Diagnostics));
            Assert.That(m.ShaderGuid, Is.Not.Null);
            Assert.That(m.Floats, Is.Not.Empty);
        }

        [TestCaseSource(typeof(UnityCorpus), nameof(UnityCorpus.Cases))]
        public void GivenACorpusMat_WhenMadeASourceMaterialAndBack_ThenTheSnapshotIsUnchanged(string relative)
        {
            var snapshot = new UnityYamlMaterialReader(UnityCorpus.ProjectOf(relative)).Read(UnityCorpus.PathOf(relative)).Materials.Single();

            var back = UnitySourceMaterial.ToSnapshot(UnitySourceMaterial.From(snapshot));

            Assert.That(SnapshotBuilder.Describe(back!), Is.EqualTo(SnapshotBuilder.Describe(snapshot)));
        }

        [Test]
        public void GivenTheSpecularScaleMaterial_WhenRead_ThenEveryFieldIsThereWithItsLine()
        {
            var relative = "Unity-Technologies+usd-unity-sdk/package/com.unity.formats.usd/Tests/Editor/Data/002-TextureValueScale/SpecularScaleS0.mat";
            var m = new UnityYamlMaterialReader(UnityCorpus.ProjectOf(relative)).Read(UnityCorpus.PathOf(relative)).Materials.Single();

            Assert.That(m.Name, Is.EqualTo("SpecularScaleS0"));
            Assert.That(m.ShaderGuid, Is.EqualTo("0000000000000000f000000000000000"));
            Assert.That(m.ShaderFileId, Is.EqualTo(45));
            Assert.That(m.Keywords, Is.EqualTo(new[] { "_SPECGLOSSMAP" }));
            Assert.That(m.RenderQueue, Is.EqualTo(-1));
            Assert.That(m.Float("_GlossMapScale")!.Value, Is.EqualTo(0));
            Assert.That(m.Float("_Parallax")!.Value, Is.EqualTo(0.02).Within(1e-12));
            var spec = m.Color("_SpecColor")!;
            Assert.That(new[] { spec.R, spec.G, spec.B, spec.A }, Is.EqualTo(new[] { 0.2, 0.2, 0.2, 1 }));
            Assert.That(spec.Space, Is.EqualTo(UnityColorSpace.Unknown), "a .mat does not say; the interpreter knows the shader's [HDR] flags");
            var map = m.Texture("_SpecGlossMap")!;
            Assert.That(map.Guid, Is.EqualTo("56600c2350c25a143b20995549c92e8b"));
            Assert.That(map.AssetPath, Is.EqualTo("package/com.unity.formats.usd/Tests/Editor/Data/002-TextureValueScale/002-cat.jpg"));
            Assert.That((map.ConvertToNormalMap, map.HeightmapScale), Is.EqualTo(((bool?)false, (double?)0.25)), "an ordinary texture: convertToNormalMap 0, the default Bumpiness");
            Assert.That(map.ResolvedPath, Is.Not.Null.And.EndsWith("002-cat.jpg"));
            Assert.That(m.Texture("_BumpMap")!.IsBound, Is.False);
            Assert.That(map.Location.Line, Is.GreaterThan(0));
            Assert.That(m.Float("_Glossiness")!.Location.Path, Is.EqualTo("Material/m_SavedProperties/m_Floats/_Glossiness"));
        }

        [Test]
        public void GivenATextureMeta_WhenRead_ThenSrgbAndWrapModesComeFromItsImporter()
        {
            var relative = "Unity-Technologies+usd-unity-sdk/package/com.unity.formats.usd/Tests/Editor/Data/001_TextureWrapModes/001-TextureWrapModes-Clamp.mat";
            var mirror = relative.Replace("Clamp", "Mirror");
            var reader = new UnityYamlMaterialReader(UnityCorpus.ProjectOf(relative));

            var clamp = reader.Read(UnityCorpus.PathOf(relative)).Materials.Single().Texture("_MainTex")!;
            var mirrored = reader.Read(UnityCorpus.PathOf(mirror)).Materials.Single().Texture("_MainTex")!;

            Assert.That(clamp.Srgb, Is.True);
            Assert.That(clamp.WrapU, Is.EqualTo(UnityTextureWrap.Clamp));
            Assert.That(clamp.WrapV, Is.EqualTo(UnityTextureWrap.Clamp));
            Assert.That(mirrored.WrapU, Is.EqualTo(UnityTextureWrap.Mirror));
        }

        [Test]
        public void GivenATextureImportedWithCreateFromGrayscale_WhenRead_ThenItsImporterSaysSoWithItsBumpiness()
        {
            var relative = "Unity-Technologies+usd-unity-sdk/package/com.unity.formats.usd/Samples/ImportMaterials/Table.mat";
            var m = new UnityYamlMaterialReader(UnityCorpus.ProjectOf(relative)).Read(UnityCorpus.PathOf(relative)).Materials.Single();

            var detail = m.Texture("_DetailNormalMap")!;
            Assert.That(detail.AssetPath, Does.EndWith("Textures/detailMap.png"));
            Assert.That((detail.ConvertToNormalMap, detail.HeightmapScale), Is.EqualTo(((bool?)true, (double?)0.127)), "bumpmap: convertToNormalMap 1, heightScale 0.127");
            Assert.That(m.Texture("_MainTex")!.ConvertToNormalMap, Is.Null, "an empty slot has no importer");
        }

        [Test]
        public void GivenAGuidWithoutMeta_WhenRead_ThenItIsReportedAndTheSlotStaysUnresolved()
        {
            var relative = "Unity-Technologies+usd-unity-sdk/package/com.unity.formats.usd/Tests/Editor/Data/SkinnedCharacter/Player/Player.mat";
            var m = new UnityYamlMaterialReader(UnityCorpus.ProjectOf(relative)).Read(UnityCorpus.PathOf(relative)).Materials.Single();

            var ramp = m.Texture("_Ramp")!;
            Assert.That(ramp.IsBound, Is.True);
            Assert.That(ramp.AssetPath, Is.Null);
            StringAssert.Contains("79be2c25a12e980469d7d935c889c16a", m.Diagnostics.Single(d => d.Code == UnityMaterialCodes.GuidNotFound).Message);
        }

        [Test]
        public void GivenAMaterialInAnAssetsFolder_WhenNoProjectIsGiven_ThenTheProjectAboveAssetsIsUsed()
        {
            var relative = "Unity-Technologies+com.unity.perception/PerceptionHDRP/Assets/DefaultAssets/Materials/DryWall_Mat.mat";
            var file = new UnityYamlMaterialReader().Read(UnityCorpus.PathOf(relative));

            Assert.That(file.ProjectRoot, Is.EqualTo(Path.Combine(SharedData.Corpus, "Unity-Technologies+com.unity.perception", "PerceptionHDRP")));
            StringAssert.Contains("Assets folder", file.Diagnostics.Single(d => d.Code == UnityMaterialCodes.ProjectRoot).Message);
            Assert.That(file.Materials.Single().Texture("_BaseColorMap")!.ResolvedPath, Does.EndWith("Drywall_Albedo.tif"));
        }

        [Test]
        public void GivenTheOldSerialisation_WhenRead_ThenFirstSecondEntriesAreRead()
        {
            var project = TestPaths.NewTempFolder();
            File.WriteAllText(Path.Combine(project, "a.png"), "png");
            File.WriteAllText(Path.Combine(project, "a.png.meta"), "fileFormatVersion: 2\nguid: 11112222333344445555666677778888\nTextureImporter:\n  textureType: 1\n  wrapMode: 1\n");
            var mat = Path.Combine(project, "old.mat");
            File.WriteAllText(mat, MatHeader + "  serializedVersion: 3\n  m_Name: Old\n  m_Shader: {fileID: 46, guid: 0000000000000000f000000000000000, type: 0}\n"
                + "  m_ShaderKeywords: _NORMALMAP\n  m_SavedProperties:\n    serializedVersion: 2\n    m_TexEnvs:\n    - first:\n        name: _BumpMap\n      second:\n"
                + "        m_Texture: {fileID: 2800000, guid: 11112222333344445555666677778888, type: 3}\n        m_Scale: {x: 2, y: 2}\n        m_Offset: {x: 0, y: 0}\n"
                + "    m_Floats:\n    - first:\n        name: _BumpScale\n      second: 0.5\n    m_Colors:\n    - first:\n        name: _Color\n      second: {r: 1, g: 0, b: 0, a: 1}\n");

            var m = new UnityYamlMaterialReader(project).Read(mat).Materials.Single();

            Assert.That(m.Float("_BumpScale")!.Value, Is.EqualTo(0.5));
            Assert.That(m.Color("_Color")!.R, Is.EqualTo(1));
            var bump = m.Texture("_BumpMap")!;
            Assert.That(bump.AssetPath, Is.EqualTo("a.png"));
            Assert.That(bump.ScaleU, Is.EqualTo(2));
            Assert.That(bump.IsNormalMap, Is.True);
            Assert.That(bump.Srgb, Is.False, "the Normal map texture type is sampled linearly");
            Assert.That(bump.WrapU, Is.EqualTo(UnityTextureWrap.Clamp));
        }

        [Test]
        public void GivenValidKeywordsAndTagsAndInfinity_WhenRead_ThenKeywordsTagsAreKeptAndInfinityIsLeftOut()
        {
            var folder = TestPaths.NewTempFolder();
            var mat = Path.Combine(folder, "new.mat");
            File.WriteAllText(mat, MatHeader + "  m_Name: New\n  m_Shader: {fileID: 4800000, guid: 6e4ae4064600d784cac1e41a9e6f2e59, type: 3}\n"
                + "  m_ValidKeywords:\n  - _MASKMAP\n  - _NORMALMAP\n  m_InvalidKeywords: []\n  m_CustomRenderQueue: 2450\n  stringTagMap:\n    RenderType: TransparentCutout\n"
                + "  m_SavedProperties:\n    serializedVersion: 3\n    m_Ints:\n    - _MaterialID: 2\n    m_Floats:\n    - _Far: Infinity\n    m_Colors:\n    - _Fade: {r: 0, g: Infinity, b: 0, a: 0}\n");

            var file = new UnityYamlMaterialReader(folder).Read(mat);
            var m = file.Materials.Single();

            Assert.That(m.Keywords, Is.EqualTo(new[] { "_MASKMAP", "_NORMALMAP" }));
            Assert.That(m.RenderQueue, Is.EqualTo(2450));
            Assert.That(m.Tags["RenderType"], Is.EqualTo("TransparentCutout"));
            Assert.That(m.Float("_MaterialID")!.Value, Is.EqualTo(2), "m_Ints are found by Float too");
            Assert.That(m.Float("_Far"), Is.Null);
            Assert.That(m.Color("_Fade"), Is.Null);
            Assert.That(m.Diagnostics.Count(d => d.Code == UnityMaterialCodes.NotFinite && d.Severity == Severity.Info), Is.EqualTo(2));
        }

        [Test]
        public void GivenBrokenYaml_WhenRead_ThenItIsAnErrorWithALineNotAnException()
        {
            var folder = TestPaths.NewTempFolder();
            var mat = Path.Combine(folder, "bad.mat");
            File.WriteAllText(mat, MatHeader + "  m_Name: Bad\n  m_Shader: {fileID: 46, guid: [\n");

            var file = new UnityYamlMaterialReader(folder).Read(mat);

            Assert.That(file.Diagnostics.Single(d => d.Code == UnityMaterialCodes.InvalidYaml).Location.Line, Is.GreaterThan(0));
            Assert.That(file.Materials, Is.Empty);
        }

        [Test]
        public void GivenHostileNesting_WhenRead_ThenItIsRefusedBeforeParsing()
        {
            var folder = TestPaths.NewTempFolder();
            var mat = Path.Combine(folder, "deep.mat");
            File.WriteAllText(mat, MatHeader + "  m_Name: " + new string('[', 100000) + "\n");

            var file = new UnityYamlMaterialReader(folder).Read(mat);

            StringAssert.Contains("brackets", file.Diagnostics.Single(d => d.Code == UnityMaterialCodes.InvalidYaml).Message);
        }

        [Test]
        public void GivenAFileWithoutAMaterial_WhenRead_ThenItSaysSo()
        {
            var folder = TestPaths.NewTempFolder();
            var mat = Path.Combine(folder, "prefab.mat");
            File.WriteAllText(mat, "%YAML 1.1\n%TAG !u! tag:unity3d.com,2011:\n--- !u!1 &1\nGameObject:\n  m_Name: x\n");

            Assert.That(new UnityYamlMaterialReader(folder).Read(mat).Diagnostics.Single(d => d.Code == UnityMaterialCodes.NoMaterial).Severity, Is.EqualTo(Severity.Error));
        }

        [Test]
        public void GivenABuiltinTexture_WhenRead_ThenItIsLeftOutWithAnInfo()
        {
            var folder = TestPaths.NewTempFolder();
            var mat = Path.Combine(folder, "b.mat");
            File.WriteAllText(mat, MatHeader + "  m_Name: B\n  m_Shader: {fileID: 46, guid: 0000000000000000f000000000000000, type: 0}\n  m_SavedProperties:\n    m_TexEnvs:\n"
                + "    - _MainTex:\n        m_Texture: {fileID: 10305, guid: 0000000000000000f000000000000000, type: 0}\n        m_Scale: {x: 1, y: 1}\n        m_Offset: {x: 0, y: 0}\n");

            var m = new UnityYamlMaterialReader(folder).Read(mat).Materials.Single();

            Assert.That(m.Texture("_MainTex")!.IsBound, Is.False);
            Assert.That(m.Diagnostics.Single(d => d.Code == UnityMaterialCodes.BuiltinTexture).Severity, Is.EqualTo(Severity.Info));
        }

        [Test]
        public void GivenAMissingFile_WhenRead_ThenItIsAnError()
        {
            var file = new UnityYamlMaterialReader().Read(Path.Combine(TestPaths.NewTempFolder(), "none.mat"));

            Assert.That(file.Diagnostics.Single().Code, Is.EqualTo(UnityMaterialCodes.FileUnreadable));
        }
    }
}

using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text.RegularExpressions;
using MaterialConverter.Model.Options;
using MaterialConverter.Octane.Io;
using MaterialConverter.Pipeline;
using MaterialConverter.Readers.UnityMaterial;
using MaterialConverter.Tests.Unity;
using MaterialConverter.UnityYaml;
using NUnit.Framework;

namespace MaterialConverter.Tests.UnityYaml
{
    /// <summary>
    /// The two readers of one material: matconv's YAML reader on a .mat and its .meta files, and the editor's reader on what
    /// SerializedObject and the AssetDatabase show of the same asset (made by hand here, as Unity would give it). They must
    /// make the same snapshot (the editor knowing the shader's name besides) and the same graph.
    /// </summary>
    [TestFixture]
    public class SerializedMaterialParityTests
    {
        private const string WoodGuid = "aaaa0000bbbb1111cccc2222dddd3333";
        private const string BumpGuid = "eeee4444ffff5555aaaa6666bbbb7777";
        private const string GoneGuid = "99998888777766665555444433332222";

        private string m_Project = "";
        private string m_Mat = "";

        [SetUp]
        public void SetUp()
        {
            m_Project = TestPaths.NewTempFolder();
            Directory.CreateDirectory(Path.Combine(m_Project, "Assets", "T"));
            Directory.CreateDirectory(Path.Combine(m_Project, "Assets", "M"));
            Texture("wood.png", WoodGuid, srgb: 1, type: 0, flip: 0, wrapU: 1, wrapV: -1);
            Texture("bump.png", BumpGuid, srgb: 1, type: 1, flip: 1, wrapU: 0, wrapV: 0);
            m_Mat = Path.Combine(m_Project, "Assets", "M", "Crate.mat");
            File.WriteAllText(m_Mat, "%YAML 1.1\n%TAG !u! tag:unity3d.com,2011:\n--- !u!21 &2100000\nMaterial:\n  serializedVersion: 8\n  m_Name: Crate\n"
                + "  m_Shader: {fileID: 46, guid: 0000000000000000f000000000000000, type: 0}\n  m_ValidKeywords:\n  - _NORMALMAP\n  - _EMISSION\n  m_InvalidKeywords: []\n"
                + "  m_CustomRenderQueue: 2450\n  stringTagMap:\n    RenderType: TransparentCutout\n  m_SavedProperties:\n    serializedVersion: 3\n    m_TexEnvs:\n"
                + Slot("_BumpMap", "{fileID: 2800000, guid: " + BumpGuid + ", type: 3}", "1", "1", "0", "0")
                + Slot("_DetailAlbedoMap", "{fileID: 0}", "1", "1", "0", "0")
                + Slot("_MainTex", "{fileID: 2800000, guid: " + WoodGuid + ", type: 3}", "2", "3", "0.25", "0.5")
                + Slot("_BaseColorMap", "{fileID: 2800000, guid: " + WoodGuid + ", type: 3}", "1", "1", "0", "0")
                + Slot("_Ramp", "{fileID: 2800000, guid: " + GoneGuid + ", type: 3}", "1", "1", "0", "0")
                + "    m_Ints:\n    - _MaterialID: 1\n    m_Floats:\n    - _BumpScale: 0.8\n    - _Far: Infinity\n    - _Glossiness: 0.62\n    - _Metallic: 0.75\n"
                + "    m_Colors:\n    - _Color: {r: 0.8, g: 0.5, b: 0.25, a: 1}\n    - _EmissionColor: {r: 0.1, g: 0.2, b: 0.3, a: 1}\n");
        }

        private void Texture(string name, string guid, int srgb, int type, int flip, int wrapU, int wrapV)
        {
            var path = Path.Combine(m_Project, "Assets", "T", name);
            File.WriteAllBytes(path, new byte[] { 0x89, 0x50, 0x4E, 0x47 });
            File.WriteAllText(path + ".meta", "fileFormatVersion: 2\nguid: " + guid + "\nTextureImporter:\n  serializedVersion: 12\n  mipmaps:\n    sRGBTexture: " + srgb
                + "\n  bumpmap:\n    convertToNormalMap: 0\n    heightScale: 0.25\n    flipGreenChannel: " + flip + "\n  textureSettings:\n    wrapU: " + wrapU
                + "\n    wrapV: " + wrapV + "\n  textureType: " + type + "\n");
        }

        private static string Slot(string name, string texture, string su, string sv, string ou, string ov)
            => "    - " + name + ":\n        m_Texture: " + texture + "\n        m_Scale: {x: " + su + ", y: " + sv + "}\n        m_Offset: {x: " + ou + ", y: " + ov + "}\n";

        /// <summary>What the editor shows of Crate.mat: SerializedObject's entries (m_TexEnvs sorted by name, as Unity keeps them) and each reference looked up.</summary>
        private UnitySerializedMaterial AsTheEditorSeesIt()
        {
            var m = new UnitySerializedMaterial("Crate")
            {
                Shader = new UnityObjectReference(UnityReferenceState.Loaded) { Name = "Standard", TypeName = "Shader", Guid = UnityShaderNames.BuiltinGuid, FileId = 46, AssetPath = "Resources/unity_builtin_extra" },
                CustomRenderQueue = 2450,
            };
            m.ValidKeywords.AddRange(new[] { "_NORMALMAP", "_EMISSION" });
            m.Tags.Add(new KeyValuePair<string, string>("RenderType", "TransparentCutout"));
            var wood = new UnityTextureImporterSettings { SrgbTexture = true, TextureType = 0, FlipGreenChannel = false, ConvertToNormalMap = false, HeightmapScale = 0.25, WrapU = 1, WrapV = -1 };
            var bump = new UnityTextureImporterSettings { SrgbTexture = true, TextureType = 1, FlipGreenChannel = true, ConvertToNormalMap = false, HeightmapScale = 0.25, WrapU = 0, WrapV = 0 };
            m.TexEnvs.Add(new UnitySerializedTexture("_BumpMap", Loaded("bump.png", BumpGuid, bump)));
            m.TexEnvs.Add(new UnitySerializedTexture("_DetailAlbedoMap", UnityObjectReference.None));
            m.TexEnvs.Add(new UnitySerializedTexture("_MainTex", Loaded("wood.png", WoodGuid, wood)) { ScaleU = 2, ScaleV = 3, OffsetU = 0.25, OffsetV = 0.5 });
            m.TexEnvs.Add(new UnitySerializedTexture("_BaseColorMap", Loaded("wood.png", WoodGuid, wood)));
            m.TexEnvs.Add(new UnitySerializedTexture("_Ramp", new UnityObjectReference(UnityReferenceState.Missing) { Guid = GoneGuid, FileId = 2800000 }));
            m.Ints.Add(new UnitySerializedValue("_MaterialID", 1));
            m.Floats.Add(new UnitySerializedValue("_BumpScale", 0.8));
            m.Floats.Add(new UnitySerializedValue("_Far", double.PositiveInfinity));
            m.Floats.Add(new UnitySerializedValue("_Glossiness", 0.62));
            m.Floats.Add(new UnitySerializedValue("_Metallic", 0.75));
            m.Colors.Add(new UnitySerializedValue("_Color", 0.8, 0.5, 0.25, 1));
            m.Colors.Add(new UnitySerializedValue("_EmissionColor", 0.1, 0.2, 0.3, 1));
            return m;
        }

        private UnityObjectReference Loaded(string file, string guid, UnityTextureImporterSettings importer) => new UnityObjectReference(UnityReferenceState.Loaded)
        {
            Name = Path.GetFileNameWithoutExtension(file), TypeName = "Texture2D", IsTexture = true, Guid = guid, FileId = 2800000,
            AssetPath = "Assets/T/" + file, FullPath = Path.GetFullPath(Path.Combine(m_Project, "Assets", "T", file)), Importer = importer,
        };

        /// <summary>Describe without the YAML's lines and columns, which Unity's API cannot give.</summary>
        private static string WithoutLines(UnityMaterialSnapshot s) => Regex.Replace(SnapshotBuilder.Describe(s), @":\d+:\d+ ", " ");

        [Test]
        public void GivenOneMaterial_WhenReadFromItsYamlAndFromWhatTheEditorShows_ThenTheSnapshotsAreTheSame()
        {
            var yaml = new UnityYamlMaterialReader(m_Project).Read(m_Mat).Materials.Single();
            var editor = UnitySerializedMaterialReader.Read(AsTheEditorSeesIt(), m_Mat);

            Assert.That(editor.ShaderName, Is.EqualTo("Standard"));
            Assert.That(UnityShaderNames.Resolve(yaml.ShaderName, yaml.ShaderGuid, yaml.ShaderFileId, out _), Is.EqualTo("Standard"), "the .mat names the same shader by GUID and file id");
            yaml.ShaderName = editor.ShaderName;
            Assert.That(WithoutLines(editor), Is.EqualTo(WithoutLines(yaml)));
            Assert.That(editor.Diagnostics.Select(d => d.Code + " " + d.Severity + " " + d.Location.Path), Is.EqualTo(yaml.Diagnostics.Select(d => d.Code + " " + d.Severity + " " + d.Location.Path)));
            Assert.That(editor.Diagnostics.Select(d => d.Code), Is.EqualTo(new[] { UnityMaterialCodes.GuidNotFound, UnityMaterialCodes.NotFinite }), "the test covers what it claims");
        }

        [Test]
        public void GivenOneMaterial_WhenConvertedThroughEitherReader_ThenTheGraphsAreTheSame()
        {
            var yaml = new ConversionRunner(new ConversionOptions()) { UnityMaterials = new UnityYamlMaterialReader(m_Project) }.Convert(m_Mat).Materials.Single();
            var editor = new ConversionRunner(new ConversionOptions()) { UnityMaterials = new Fixed(UnitySerializedMaterialReader.Read(AsTheEditorSeesIt(), m_Mat)) }.Convert(m_Mat).Materials.Single();

            var yamlXml = OcsWriter.Write(yaml.Build.Document).Xml!;
            Assert.That(yamlXml, Does.Contain("wood.png").And.Contain("bump.png"), "the graph uses both textures");
            Assert.That(OcsWriter.Write(editor.Build.Document).Xml, Is.EqualTo(yamlXml));
            Assert.That(editor.Surface.Flavour, Is.EqualTo(yaml.Surface.Flavour));
        }

        /// <summary>A host's reader that gives the one snapshot it was made with.</summary>
        private sealed class Fixed : IUnityMaterialFileReader
        {
            private readonly UnityMaterialSnapshot m_Snapshot;

            public Fixed(UnityMaterialSnapshot snapshot)
            {
                m_Snapshot = snapshot;
            }

            public bool ReadsOnAnyThread => true;

            public UnityMaterialFile Read(string path)
            {
                var file = new UnityMaterialFile(path);
                file.Materials.Add(m_Snapshot);
                return file;
            }
        }
    }
}

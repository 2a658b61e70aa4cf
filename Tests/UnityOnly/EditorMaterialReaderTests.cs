using System.Linq;
using MaterialConverter.Editor.Integration;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Readers.UnityMaterial;
using NUnit.Framework;
using UnityEditor;
using UnityEngine;

namespace MaterialConverter.Editor.Tests
{
    /// <summary>Unity materials read in a real editor: SerializedObject's view of a saved material, its references looked up in the AssetDatabase.</summary>
    public class EditorMaterialReaderTests
    {
        private const string FormerShader = "Hidden/MatConvTests/Former";

        private TemporaryProject? m_Project;

        private TemporaryProject Project => m_Project!;

        [SetUp]
        public void SetUp() => m_Project = new TemporaryProject();

        [TearDown]
        public void TearDown() => m_Project?.Dispose();

        /// <summary>A 2 x 2 TGA imported with Unity's defaults (sRGB, Repeat); returns its asset path.</summary>
        private string Wood() => Project.Write("wood.tga", TemporaryProject.Tga(2, 2, Enumerable.Repeat((byte)160, 16).ToArray()));

        /// <summary>Saves <paramref name="material"/> as an asset of the test's folder; returns its asset path.</summary>
        private string Save(Material material, string name)
        {
            var path = Project.Folder + "/" + name + ".mat";
            AssetDatabase.CreateAsset(material, path);
            AssetDatabase.SaveAssets();
            return path;
        }

        [Test]
        public void GivenAStandardMaterialWithATextureAKeywordAFloatAColourAndAStaleSlot_WhenScanned_ThenTheSnapshotAndTheGraphHoldThem()
        {
            // A shader with a slot Standard lacks: the material keeps that slot when it is switched to Standard, as materials do.
            Project.Write("Former.shader", "Shader \"" + FormerShader + "\"\n{\n    Properties\n    {\n        _FormerMap (\"\", 2D) = \"white\" {}\n    }\n    SubShader\n    {\n        Pass\n        {\n        }\n    }\n}\n");
            var woodPath = Wood();
            var wood = AssetDatabase.LoadAssetAtPath<Texture2D>(woodPath);
            var material = new Material(Shader.Find(FormerShader));
            material.SetTexture("_FormerMap", wood);
            material.shader = Shader.Find("Standard");
            material.SetTexture("_MainTex", wood);
            material.SetColor("_Color", new Color(0.8f, 0.5f, 0.25f, 1));
            material.SetFloat("_Metallic", 0.75f);
            material.EnableKeyword("_EMISSION");
            var path = Save(material, "Crate");

            var item = Project.Session(path).Items.Single();

            var s = UnitySourceMaterial.ToSnapshot(item.Result.Source)!;
            Assert.That((s.Name, s.ShaderName, s.ShaderGuid, s.ShaderFileId), Is.EqualTo(("Crate", "Standard", UnityShaderNames.BuiltinGuid, 46L)));
            Assert.That(s.Keywords, Has.Member("_EMISSION"));
            Assert.That(s.Float("_Metallic")!.Value, Is.EqualTo(0.75), "the stored float, as its YAML text says it");
            var color = s.Color("_Color")!;
            Assert.That(new[] { color.R, color.G, color.B, color.A }, Is.EqualTo(new[] { 0.8, 0.5, 0.25, 1 }), "stored, not linearised");
            Assert.That(color.Space, Is.EqualTo(UnityColorSpace.Unknown));
            var main = s.Texture("_MainTex")!;
            Assert.That((main.Guid, main.FileId, main.AssetPath), Is.EqualTo((AssetDatabase.AssetPathToGUID(woodPath), 2800000L, woodPath)));
            Assert.That(main.ResolvedPath, Is.EqualTo(UnityProject.FullPath(woodPath)));
            Assert.That((main.Srgb, main.IsNormalMap, main.WrapU), Is.EqualTo(((bool?)true, (bool?)false, (UnityTextureWrap?)UnityTextureWrap.Repeat)));
            var stale = s.Texture("_FormerMap");
            Assert.That(stale, Is.Not.Null, "the slot of the former shader is kept");
            Assert.That(stale!.AssetPath, Is.EqualTo(woodPath));
            Assert.That(item.Result.Surface.Flavour, Is.EqualTo("Standard"));
            Assert.That(item.Result.Surface.BaseColor!.Texture!.Path, Does.EndWith("wood.tga"), "the graph's base colour is the texture");
            Assert.That(item.Result.Diagnostics.Where(d => d.Severity == Severity.Error), Is.Empty, string.Join("\n", item.Result.Diagnostics));
        }

        [Test]
        public void GivenANormalMapImportedWithAFlippedGreenChannelAndClamped_WhenRead_ThenTheSlotHasTheImportersFacts()
        {
            var bumpPath = Project.Write("bump_n.tga", TemporaryProject.Tga(1, 1, new byte[] { 128, 128, 255, 255 }));
            var importer = (TextureImporter)AssetImporter.GetAtPath(bumpPath);
            importer.textureType = TextureImporterType.NormalMap;
            importer.flipGreenChannel = true;
            importer.wrapModeU = TextureWrapMode.Clamp;
            importer.wrapModeV = TextureWrapMode.Mirror;
            importer.SaveAndReimport();
            var material = new Material(Shader.Find("Standard"));
            material.SetTexture("_BumpMap", AssetDatabase.LoadAssetAtPath<Texture2D>(bumpPath));
            var path = Save(material, "Bumpy");

            var bump = new EditorMaterialReader().Read(UnityProject.FullPath(path)).Materials.Single().Texture("_BumpMap")!;

            Assert.That((bump.IsNormalMap, bump.Srgb, bump.FlipGreenChannel), Is.EqualTo(((bool?)true, (bool?)false, (bool?)true)));
            Assert.That((bump.WrapU, bump.WrapV), Is.EqualTo(((UnityTextureWrap?)UnityTextureWrap.Clamp, (UnityTextureWrap?)UnityTextureWrap.Mirror)));
            Assert.That(bump.ConvertToNormalMap, Is.False);
        }

        [Test]
        public void GivenAMaterialWhoseTextureWasDeleted_WhenRead_ThenTheSlotKeepsItsGuidAndSaysItIsMissing()
        {
            var woodPath = Wood();
            var guid = AssetDatabase.AssetPathToGUID(woodPath);
            var material = new Material(Shader.Find("Standard"));
            material.SetTexture("_MainTex", AssetDatabase.LoadAssetAtPath<Texture2D>(woodPath));
            var path = Save(material, "Orphan");
            AssetDatabase.DeleteAsset(woodPath);

            var snapshot = new EditorMaterialReader().Read(UnityProject.FullPath(path)).Materials.Single();

            var main = snapshot.Texture("_MainTex")!;
            Assert.That((main.Guid, main.IsBound, main.ResolvedPath), Is.EqualTo((guid, true, (string?)null)), "still bound, so the graph reports it missing");
            Assert.That(snapshot.Diagnostics.Select(d => d.Code), Has.Member(UnityMaterialCodes.GuidNotFound));
        }
    }
}

using System.Collections.Generic;
using System.Linq;
using MaterialConverter.Interpretation.Unity;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Options;
using MaterialConverter.Readers.UnityMaterial;
using NUnit.Framework;

namespace MaterialConverter.Tests.Unity
{
    /// <summary>
    /// What the editor reads of a material (SerializedObject's values, references looked up in the AssetDatabase), made by
    /// hand, into the snapshot the YAML reader would make: every field, the stale slots, and each odd reference a diagnostic.
    /// </summary>
    [TestFixture]
    public class UnitySerializedMaterialReaderTests
    {
        private const string File = "/p/Assets/M/Crate.mat";
        private const string Guid = "0123456789abcdef0123456789abcdef";
        private const string UrpLitGuid = "933532a4fcc9baf4fa0491de14d08ed7";

        private static UnityObjectReference Shader(string name, string guid, long fileId)
            => new UnityObjectReference(UnityReferenceState.Loaded) { Name = name, TypeName = "Shader", Guid = guid, FileId = fileId, AssetPath = "Resources/unity_builtin_extra" };

        private static UnityObjectReference Texture(string file, bool onDisk = true, UnityTextureImporterSettings? importer = null)
            => new UnityObjectReference(UnityReferenceState.Loaded)
            {
                Name = System.IO.Path.GetFileNameWithoutExtension(file), TypeName = "Texture2D", IsTexture = true, Guid = Guid, FileId = 2800000,
                AssetPath = "Assets/T/" + file, FullPath = onDisk ? "/p/Assets/T/" + file : null, Importer = importer,
            };

        private static UnitySerializedMaterial Crate()
        {
            var m = new UnitySerializedMaterial("Crate") { Shader = Shader("Standard", UnityShaderNames.BuiltinGuid, 46), ShaderKeywords = "_EMISSION _NORMALMAP", CustomRenderQueue = 2450 };
            m.ValidKeywords.AddRange(new[] { "_NORMALMAP", "_ALPHATEST_ON" });
            m.Tags.Add(new KeyValuePair<string, string>("RenderType", "TransparentCutout"));
            m.TexEnvs.Add(new UnitySerializedTexture("_MainTex", Texture("wood.png", importer: new UnityTextureImporterSettings { SrgbTexture = true, TextureType = 0, WrapU = 1, WrapV = -1 }))
                { ScaleU = 2, ScaleV = 3, OffsetU = 0.25, OffsetV = 0.5 });
            m.TexEnvs.Add(new UnitySerializedTexture("_BumpMap", UnityObjectReference.None));
            // A slot of the shader the material had before; Standard does not read it, but the material keeps it.
            m.TexEnvs.Add(new UnitySerializedTexture("_BaseColorMap", Texture("old.png")));
            m.Ints.Add(new UnitySerializedValue("_MaterialID", 1));
            m.Floats.Add(new UnitySerializedValue("_Metallic", 0.75));
            m.Floats.Add(new UnitySerializedValue("_Glossiness", 0.4));
            m.Colors.Add(new UnitySerializedValue("_Color", 0.8, 0.5, 0.25, 1));
            return m;
        }

        [Test]
        public void GivenASerializedStandardMaterial_WhenRead_ThenEveryFieldIsInTheSnapshotAtItsPropertyPath()
        {
            var s = UnitySerializedMaterialReader.Read(Crate(), File);

            Assert.That((s.Name, s.ShaderName, s.ShaderGuid, s.ShaderFileId), Is.EqualTo(("Crate", "Standard", UnityShaderNames.BuiltinGuid, 46L)));
            Assert.That(s.Keywords, Is.EqualTo(new[] { "_EMISSION", "_NORMALMAP", "_ALPHATEST_ON" }), "each keyword once, m_ShaderKeywords first");
            Assert.That(s.RenderQueue, Is.EqualTo(2450));
            Assert.That(s.Tags["RenderType"], Is.EqualTo("TransparentCutout"));
            Assert.That(s.Float("_Metallic")!.Value, Is.EqualTo(0.75));
            Assert.That(s.Ints.Single().Name, Is.EqualTo("_MaterialID"));
            var color = s.Color("_Color")!;
            Assert.That(new[] { color.R, color.G, color.B, color.A }, Is.EqualTo(new[] { 0.8, 0.5, 0.25, 1 }));
            Assert.That(color.Space, Is.EqualTo(UnityColorSpace.Unknown), "as stored: the interpreter knows the shader's [HDR] flags");
            var main = s.Texture("_MainTex")!;
            Assert.That((main.Guid, main.FileId, main.AssetPath, main.ResolvedPath), Is.EqualTo((Guid, 2800000L, "Assets/T/wood.png", "/p/Assets/T/wood.png")));
            Assert.That((main.ScaleU, main.ScaleV, main.OffsetU, main.OffsetV), Is.EqualTo((2.0, 3.0, 0.25, 0.5)));
            Assert.That((main.Srgb, main.IsNormalMap, main.WrapU, main.WrapV), Is.EqualTo(((bool?)true, (bool?)false, (UnityTextureWrap?)UnityTextureWrap.Clamp, (UnityTextureWrap?)UnityTextureWrap.Repeat)),
                "wrap -1 is the importer's default, Repeat");
            Assert.That(s.Texture("_BumpMap")!.IsBound, Is.False, "an empty slot is kept, unbound");
            Assert.That(s.Texture("_BaseColorMap")!.AssetPath, Is.EqualTo("Assets/T/old.png"), "the stale slot is kept");
            Assert.That(s.Textures.Select(t => t.Name), Is.EqualTo(new[] { "_MainTex", "_BumpMap", "_BaseColorMap" }));
            Assert.That(s.Float("_Glossiness")!.Location.Path, Is.EqualTo("Material/m_SavedProperties/m_Floats/_Glossiness"));
            Assert.That(s.Float("_Glossiness")!.Location.File, Is.EqualTo(File));
            Assert.That(s.ShaderLocation.Path, Is.EqualTo("Material/m_Shader"));
            Assert.That(s.Diagnostics, Is.Empty, string.Join("\n", s.Diagnostics));
        }

        [Test]
        public void GivenASerializedSnapshot_WhenMadeASourceMaterialAndBack_ThenNothingIsLost()
        {
            var s = UnitySerializedMaterialReader.Read(Crate(), File);

            var back = UnitySourceMaterial.ToSnapshot(UnitySourceMaterial.From(s))!;

            Assert.That(SnapshotBuilder.Describe(back), Is.EqualTo(SnapshotBuilder.Describe(s)));
        }

        [Test]
        public void GivenATextureImportedAsANormalMapFromGrayscale_WhenRead_ThenTheImporterFactsFollowTheYamlReadersRules()
        {
            var m = new UnitySerializedMaterial("N") { Shader = Shader("Standard", UnityShaderNames.BuiltinGuid, 46) };
            var importer = new UnityTextureImporterSettings
            {
                SrgbTexture = true, TextureType = UnityTextureImporterSettings.NormalMapType, FlipGreenChannel = true, ConvertToNormalMap = true, HeightmapScale = 0.127, WrapU = 2, WrapV = 3,
            };
            m.TexEnvs.Add(new UnitySerializedTexture("_BumpMap", Texture("height.png", importer: importer)));
            m.TexEnvs.Add(new UnitySerializedTexture("_DetailNormalMap", Texture("detail.png", importer: new UnityTextureImporterSettings { HeightmapScale = double.NaN, WrapU = 7 })));

            var s = UnitySerializedMaterialReader.Read(m, File);

            var bump = s.Texture("_BumpMap")!;
            Assert.That(bump.IsNormalMap, Is.True);
            Assert.That(bump.Srgb, Is.False, "the Normal map texture type is sampled linearly whatever sRGBTexture says");
            Assert.That((bump.FlipGreenChannel, bump.ConvertToNormalMap, bump.HeightmapScale), Is.EqualTo(((bool?)true, (bool?)true, (double?)0.127)));
            Assert.That((bump.WrapU, bump.WrapV), Is.EqualTo(((UnityTextureWrap?)UnityTextureWrap.Mirror, (UnityTextureWrap?)UnityTextureWrap.MirrorOnce)));
            var detail = s.Texture("_DetailNormalMap")!;
            Assert.That(detail.HeightmapScale, Is.Null, "a Bumpiness that is not a number is not kept");
            Assert.That((detail.Srgb, detail.WrapU, detail.WrapV), Is.EqualTo(((bool?)null, (UnityTextureWrap?)UnityTextureWrap.Repeat, (UnityTextureWrap?)null)), "unknown stays unknown");
        }

        [Test]
        public void GivenReferencesTheAssetDatabaseCannotFollow_WhenRead_ThenEachIsADiagnosticAndNothingThrows()
        {
            var m = new UnitySerializedMaterial("Odd") { Shader = Shader("Standard", UnityShaderNames.BuiltinGuid, 46) };
            m.TexEnvs.Add(new UnitySerializedTexture("_GoneGuid", new UnityObjectReference(UnityReferenceState.Missing) { Guid = Guid, FileId = 2800000 }));
            m.TexEnvs.Add(new UnitySerializedTexture("_GoneObject", new UnityObjectReference(UnityReferenceState.Missing) { Guid = Guid, FileId = 21300000, AssetPath = "Assets/T/sheet.png" }));
            m.TexEnvs.Add(new UnitySerializedTexture("_Untraceable", new UnityObjectReference(UnityReferenceState.Missing)));
            m.TexEnvs.Add(new UnitySerializedTexture("_InMemory", new UnityObjectReference(UnityReferenceState.Loaded) { Name = "made", TypeName = "Texture2D", IsTexture = true }));
            m.TexEnvs.Add(new UnitySerializedTexture("_White", new UnityObjectReference(UnityReferenceState.Loaded)
                { Name = "UnityWhite", TypeName = "Texture2D", IsTexture = true, Guid = UnitySnapshotRules.BuiltinExtraGuid, FileId = 10305, AssetPath = "Resources/unity_builtin_extra" }));
            m.TexEnvs.Add(new UnitySerializedTexture("_NotATexture", new UnityObjectReference(UnityReferenceState.Loaded)
                { Name = "Crate", TypeName = "Material", Guid = Guid, FileId = 2100000, AssetPath = "Assets/M/Crate.mat", FullPath = File }));
            m.TexEnvs.Add(new UnitySerializedTexture("_NotOnDisk", Texture("lfs.png", onDisk: false)));

            var s = UnitySerializedMaterialReader.Read(m, File);

            string Code(string slot) => s.Diagnostics.Single(d => d.Location.Path!.EndsWith("/" + slot)).Code;
            Assert.That(Code("_GoneGuid"), Is.EqualTo(UnityMaterialCodes.GuidNotFound));
            Assert.That(s.Texture("_GoneGuid")!.IsBound, Is.True, "still bound: a slot the shader uses is reported missing when the graph is built");
            Assert.That(Code("_GoneObject"), Is.EqualTo(UnityMaterialCodes.AssetMissing));
            Assert.That((s.Texture("_GoneObject")!.AssetPath, s.Texture("_GoneObject")!.ResolvedPath), Is.EqualTo(("Assets/T/sheet.png", (string?)null)));
            Assert.That(Code("_Untraceable"), Is.EqualTo(UnityMaterialCodes.GuidNotFound));
            Assert.That(Code("_InMemory"), Is.EqualTo(UnityMaterialCodes.GuidNotFound));
            Assert.That(Code("_White"), Is.EqualTo(UnityMaterialCodes.BuiltinTexture));
            Assert.That(Code("_NotATexture"), Is.EqualTo(UnityMaterialCodes.WrongShape));
            StringAssert.Contains("holds a Material ('Crate'), not a texture", s.Diagnostics.Single(d => d.Code == UnityMaterialCodes.WrongShape).Message);
            Assert.That(Code("_NotOnDisk"), Is.EqualTo(UnityMaterialCodes.AssetMissing));
            Assert.That(s.Texture("_NotOnDisk")!.ResolvedPath, Is.Null);
            foreach (var slot in new[] { "_Untraceable", "_InMemory", "_White", "_NotATexture" }) Assert.That(s.Texture(slot)!.IsBound, Is.False, slot);
            Assert.That(s.Textures, Has.Count.EqualTo(7), "every slot is kept with its tiling");
            foreach (var d in s.Diagnostics) Assert.That(d.Severity, Is.EqualTo(DiagnosticTable.SeverityOf(d.Code)), d.ToString());
        }

        [Test]
        public void GivenAShaderThatIsNotInTheProject_WhenRead_ThenItIsNamedByItsGuidAndInterpretedAsThatShader()
        {
            var m = new UnitySerializedMaterial("Lit") { Shader = new UnityObjectReference(UnityReferenceState.Missing) { Guid = UrpLitGuid, FileId = 4800000 } };
            m.Colors.Add(new UnitySerializedValue("_BaseColor", 1, 0, 0, 1));

            var s = UnitySerializedMaterialReader.Read(m, File);

            Assert.That(s.ShaderName, Is.Null);
            Assert.That((s.ShaderGuid, s.ShaderFileId), Is.EqualTo((UrpLitGuid, 4800000L)));
            var missing = s.Diagnostics.Single(d => d.Code == UnityMaterialCodes.ShaderMissing);
            Assert.That(missing.Severity, Is.EqualTo(Severity.Info));
            StringAssert.Contains("Universal Render Pipeline/Lit", missing.Action);
            Assert.That(UnitySourceMaterial.From(s).Flavour, Is.EqualTo("Universal Render Pipeline/Lit"), "a URP material converts as URP Lit in a project without URP");
        }

        [Test]
        public void GivenNoShader_WhenRead_ThenItIsSaidAndTheMaterialIsStillRead()
        {
            var m = new UnitySerializedMaterial("Bare");
            m.Floats.Add(new UnitySerializedValue("_Metallic", 1));

            var s = UnitySerializedMaterialReader.Read(m, File);

            StringAssert.Contains("names no shader", s.Diagnostics.Single(d => d.Code == UnityMaterialCodes.ShaderMissing).Message);
            Assert.That(s.Float("_Metallic")!.Value, Is.EqualTo(1));
        }

        [Test]
        public void GivenInfinityAndValuesOfAnotherShape_WhenRead_ThenInfinityIsLeftOutWithAnInfoAndTheOthersAreErrors()
        {
            var m = new UnitySerializedMaterial("Hdrp") { Shader = Shader("HDRP/Lit", "6e4ae4064600d784cac1e41a9e6f2e59", 4800000) };
            m.Floats.Add(new UnitySerializedValue("_Far", double.PositiveInfinity));
            m.Floats.Add(UnitySerializedValue.OtherShape("_Text", "a String"));
            m.Colors.Add(new UnitySerializedValue("_CameraFadeParams", 0, double.PositiveInfinity, 0, 0));
            m.Colors.Add(new UnitySerializedValue("_Short", 1, 2));

            var s = UnitySerializedMaterialReader.Read(m, File);

            Assert.That(s.Floats, Is.Empty);
            Assert.That(s.Colors, Is.Empty);
            Assert.That(s.Diagnostics.Where(d => d.Code == UnityMaterialCodes.NotFinite).Select(d => d.Severity), Is.EqualTo(new[] { Severity.Info, Severity.Info }));
            StringAssert.Contains("_Far is Infinity", s.Diagnostics.First(d => d.Code == UnityMaterialCodes.NotFinite).Message);
            var shapes = s.Diagnostics.Where(d => d.Code == UnityMaterialCodes.WrongShape).Select(d => d.Message).ToList();
            Assert.That(shapes, Is.EqualTo(new[] { "_Text is not a number (a String).", "_Short is not a colour {r, g, b, a} (2 numbers)." }));
        }

        [Test]
        public void GivenAnHdrpMaterialWithAnOcclusionMapLeftByItsFormerShader_WhenInterpreted_ThenTheStaleSlotIsReportedNotUsed()
        {
            var m = new UnitySerializedMaterial("Rock") { Shader = Shader("HDRP/Lit", "6e4ae4064600d784cac1e41a9e6f2e59", 4800000) };
            m.ValidKeywords.Add("_MASKMAP");
            m.TexEnvs.Add(new UnitySerializedTexture("_MaskMap", Texture("rock_mask.png", importer: new UnityTextureImporterSettings { SrgbTexture = false })));
            m.TexEnvs.Add(new UnitySerializedTexture("_OcclusionMap", Texture("rock_ao.png")));

            var surface = UnityInterpreter.Interpret(UnitySourceMaterial.From(UnitySerializedMaterialReader.Read(m, File)), EffectiveOptions.Defaults);

            var stale = surface.Diagnostics.Single(d => d.Code == UnityInterpretationCodes.StaleSlot);
            Assert.That(stale.Location.Path, Is.EqualTo("Material/m_SavedProperties/m_TexEnvs/_OcclusionMap"));
            StringAssert.Contains("rock_ao", stale.Message);
        }
    }
}

using System.Collections.Generic;
using System.Linq;
using MaterialConverter.Interpretation.Unity;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Options;
using MaterialConverter.Model.Source;
using MaterialConverter.Pipeline;
using MaterialConverter.Readers.UnityMaterial;
using NUnit.Framework;

namespace MaterialConverter.Tests.Unity
{
    /// <summary>
    /// Unity materials cross the same seam as every format: the snapshot becomes a SourceMaterial with nothing lost, the
    /// interpreter reads that SourceMaterial, and so what is done to it (a texture the user re-points) reaches the graph.
    /// </summary>
    [TestFixture]
    public class UnitySourceMaterialTests
    {
        private static SourceLocation At(string path) => new SourceLocation("proj/Assets/m.mat", 3, 5, path);

        /// <summary>Every field a snapshot can hold, each with a value unlike its default.</summary>
        private static UnityMaterialSnapshot Rich(string? shaderName)
        {
            var s = new UnityMaterialSnapshot("Rich", At("Material"))
            {
                ShaderName = shaderName,
                ShaderGuid = "bbe1e5f715b2d5d47bcef602f91dee54",
                ShaderFileId = UnityShaderNames.ShaderGraphFileId,
                ShaderLocation = At("m_Shader"),
                RenderQueue = 2450,
            };
            s.Floats.Add(new UnityFloatProperty("_Metallic", 0.25, At("_Metallic")));
            s.Floats.Add(new UnityFloatProperty("_Glossiness", 0.7, At("_Glossiness")));
            s.Ints.Add(new UnityFloatProperty("_QueueOffset", 3, At("_QueueOffset")));
            s.Colors.Add(new UnityColorProperty("_Color", 0.8, 0.2, 0.1, 0.5, UnityColorSpace.Gamma, At("_Color")));
            s.Colors.Add(new UnityColorProperty("_EmissionColor", 2.5, 1, 0, 1, UnityColorSpace.Linear, At("_EmissionColor")));
            s.Colors.Add(new UnityColorProperty("_SpecColor", 0.2, 0.2, 0.2, 1, UnityColorSpace.Unknown, At("_SpecColor")));
            s.Textures.Add(new UnityTextureProperty("_MainTex", At("_MainTex"))
            {
                Guid = "0123456789abcdef0123456789abcdef", FileId = 2800000, AssetPath = "Assets/Textures/albedo.png", ResolvedPath = "/proj/Assets/Textures/albedo.png",
                ScaleU = 2, ScaleV = 3, OffsetU = 0.25, OffsetV = -0.5, Srgb = true, WrapU = UnityTextureWrap.Clamp, WrapV = UnityTextureWrap.MirrorOnce, IsNormalMap = false,
            });
            s.Textures.Add(new UnityTextureProperty("_BumpMap", At("_BumpMap"))
            {
                Guid = "fedcba9876543210fedcba9876543210", FileId = 2800000, ResolvedPath = null, IsNormalMap = true, FlipGreenChannel = true,
                ConvertToNormalMap = true, HeightmapScale = 0.127,
            });
            s.Textures.Add(new UnityTextureProperty("_DetailAlbedoMap", At("_DetailAlbedoMap")) { ScaleU = 4, ScaleV = 4 });
            s.Keywords.AddRange(new[] { "_NORMALMAP", "_EMISSION" });
            s.Tags["RenderType"] = "TransparentCutout";
            return s;
        }

        [TestCase("Standard")]
        [TestCase(null)]
        public void GivenASnapshotWithEveryField_WhenMadeASourceMaterialAndBack_ThenNothingIsLost(string? shaderName)
        {
            var snapshot = Rich(shaderName);

            var back = UnitySourceMaterial.ToSnapshot(UnitySourceMaterial.From(snapshot));

            Assert.That(back, Is.Not.Null);
            Assert.That(SnapshotBuilder.Describe(back!), Is.EqualTo(SnapshotBuilder.Describe(snapshot)));
        }

        [Test]
        public void GivenAShaderKnownOnlyByReference_WhenRead_ThenTheReaderNamesIt()
        {
            var graph = UnitySourceMaterial.From(Rich(null));
            var urp = UnitySourceMaterial.From(new UnityMaterialSnapshot("u", At("Material")) { ShaderGuid = "933532a4fcc9baf4fa0491de14d08ed7", ShaderFileId = 4800000 });

            Assert.That(graph.Flavour, Is.EqualTo("Shader Graph bbe1e5f715b2d5d47bcef602f91dee54"), "a 64-bit file id survives exactly");
            Assert.That(urp.Flavour, Is.EqualTo("Universal Render Pipeline/Lit"));
        }

        [Test]
        public void GivenAMaterialOfAnotherFormat_WhenTurnedIntoASnapshot_ThenThereIsNone()
        {
            Assert.That(UnitySourceMaterial.ToSnapshot(new SourceMaterial("m", "fbx", SourceLocation.None)), Is.Null);
        }

        [Test]
        public void GivenAUnityMaterialWhoseTextureTheUserRepointed_WhenConverted_ThenTheGraphReadsTheChosenFile()
        {
            var source = UnitySourceMaterial.From(new SnapshotBuilder("Standard").C("_Color", 1, 1, 1).T("_MainTex", "Textures/old.png", missing: true).Snapshot);
            var options = EffectiveOptions.Defaults.With(new MaterialOverrides { Textures = new Dictionary<string, string> { ["_MainTex"] = "/proj/Assets/Textures/chosen.png" } });

            var result = MaterialConversion.Convert(source, options, UnityInterpreter.Interpret);

            var files = result.Build.Graph.Nodes.Select(n => n.FindAttribute("filename")?.Text).Where(f => f != null).ToList();
            Assert.That(files, Is.EqualTo(new[] { "/proj/Assets/Textures/chosen.png" }), "the graph reads the file the user chose, not the missing one");
            Assert.That(result.Surface.BaseColor!.Texture!.Path, Is.EqualTo("/proj/Assets/Textures/chosen.png"));
            Assert.That(result.Diagnostics.Select(d => d.Code), Has.Member(ConversionCodes.TextureChosenByUser));
        }
    }
}

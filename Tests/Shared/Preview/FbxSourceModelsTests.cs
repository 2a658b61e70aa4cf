using System.Collections.Generic;
using MaterialConverter.Interpretation.Fbx;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Options;
using MaterialConverter.Model.Source;
using MaterialConverter.Pipeline;
using MaterialConverter.Preview;
using NUnit.Framework;

namespace MaterialConverter.Tests.Preview
{
    /// <summary>
    /// The FBX source swatch's own detection of a material's application model and exporter, as a table of cases: each
    /// identity the rules name, their order where two could match, and the fallbacks.
    /// </summary>
    [TestFixture]
    public class FbxSourceModelsTests
    {
        private const string k_Blender412 = "Blender (stable FBX IO) - 3.6.0 - 4.37.5";

        private static SourceMaterial Material(string? exporter, params (string Name, object Value)[] properties)
        {
            var m = new SourceMaterial("m", "fbx", SourceLocation.None) { Exporter = exporter };
            foreach (var (name, value) in properties)
                m.Properties.Add(new SourceProperty(name,
                    value is string text ? SourceValue.Of(text) : value is double[] numbers ? SourceValue.Of(numbers) : SourceValue.Of(System.Convert.ToDouble(value)), SourceLocation.None));
            return m;
        }

        private static IEnumerable<TestCaseData> Cases()
        {
            TestCaseData Case(FbxSourceModel expected, string why, string? exporter, params (string, object)[] properties)
                => new TestCaseData(Material(exporter, properties), expected).SetArgDisplayNames(why, expected.ToString());

            yield return Case(FbxSourceModel.StingrayPbs, "RenderApiSfxPbsShader", null, ("Implementation|RenderAPI", "SFX_PBS_SHADER"));
            yield return Case(FbxSourceModel.StingrayPbs, "MayaTypeId1166017", null, ("Maya|TypeId", 1166017));
            yield return Case(FbxSourceModel.StandardSurfaceMaya, "ArnoldTypeId1138001", null, ("Maya|TypeId", 1138001));
            yield return Case(FbxSourceModel.StandardSurfaceMaya, "StandardSurfaceTypeId", null, ("Maya|TypeId", 1398031443));
            yield return Case(FbxSourceModel.StandardSurfaceMaya, "OslStandardSslWithoutMaxClass", null, ("Implementation|ShaderLanguage", "StandardSSL"));
            yield return Case(FbxSourceModel.StandardSurfaceMax, "MaxArnoldClassIds", null, ("3dsMax|ClassIDa", 2121471519), ("3dsMax|ClassIDb", 1660373836));
            yield return Case(FbxSourceModel.MaxPhysical, "MaxArnoldClassIdsFromAPhysicalMaterial", null,
                ("3dsMax|ClassIDa", 2121471519), ("3dsMax|ClassIDb", 1660373836), ("3dsMax|ORIGINAL_MTL", "PHYSICAL_MTL"));
            yield return Case(FbxSourceModel.MaxPhysical, "MaxPhysicalClassIdsBeforeStandardSsl", null,
                ("3dsMax|ClassIDa", 1030429932), ("3dsMax|ClassIDb", -559038463), ("Implementation|ShaderLanguage", "StandardSSL"));
            yield return Case(FbxSourceModel.MaxPhysical, "OriginalMtlPhysicalAlone", null, ("3dsMax|ORIGINAL_MTL", "PHYSICAL_MTL"));
            yield return Case(FbxSourceModel.MaxPbrMetalRough, "MaxPbrClassIds", null, ("3dsMax|ClassIDa", -804315648), ("3dsMax|ClassIDb", -1099438848));
            yield return Case(FbxSourceModel.MaxPbrMetalRough, "MaxPbrMetalRoughParameters", null,
                ("3dsMax|main|metalness", 0.5), ("3dsMax|main|roughness", 0.5), ("3dsMax|main|useGlossiness", 0));
            yield return Case(FbxSourceModel.MaxPbrSpecGloss, "MaxPbrSpecGlossParameters", null, ("3dsMax|main|Specular", "x"), ("3dsMax|main|glossiness", 0.5));
            yield return Case(FbxSourceModel.MaxGltf, "MaxGltfClassIds", null, ("3dsMax|ClassIDa", 943849874), ("3dsMax|ClassIDb", 1174294043));
            yield return Case(FbxSourceModel.MaxOpenPbr, "MaxOpenPbrClassIds", null, ("3dsMax|ClassIDa", -246079949), ("3dsMax|ClassIDb", 939201335));
            yield return Case(FbxSourceModel.BlenderPrincipled, "BlenderAddOn412Phong", k_Blender412, ("ShadingModel", "phong"));
            yield return Case(FbxSourceModel.Phong, "BlenderAddOn35Phong", "Blender (stable FBX IO) - 2.79 (sub 0) - 3.7.13", ("ShadingModel", "phong"));
            yield return Case(FbxSourceModel.StandardSurfaceMaya, "AnIdentityInABlenderFile", k_Blender412, ("Maya|TypeId", 1138001));
            yield return Case(FbxSourceModel.Lambert, "ShadingModelLambert", "FBX SDK/FBX Plugins version 2019.0", ("ShadingModel", "Lambert"));
            yield return Case(FbxSourceModel.Phong, "ShadingModelPhong", null, ("ShadingModel", "phong"));
            yield return Case(FbxSourceModel.Phong, "AnUnknownShadingModel", null, ("ShadingModel", "blinn"));
            yield return Case(FbxSourceModel.Phong, "NoShadingModel", null);
            yield return Case(FbxSourceModel.Phong, "ANonNumericTypeId", null, ("Maya|TypeId", "1138001"));
        }

        [TestCaseSource(nameof(Cases))]
        public void GivenAMaterialsIdentityProperties_ThenItsApplicationModelIsDetected(SourceMaterial material, FbxSourceModel expected) => Assert.That(FbxSourceModels.Detect(material), Is.EqualTo(expected));

        /// <summary>
        /// The point of a detection of its own: an interpreter that misses the Arnold identity reads the classic fallback
        /// properties Maya also writes (a grey Lambert), while the source side still draws the red Standard Surface.
        /// </summary>
        [Test]
        public void GivenAnInterpreterThatMisdetectsAnArnoldMaterial_ThenTheSourceSideStillDrawsIt_AndTheDifferenceRises()
        {
            // As Maya writes it: every attribute, and a classic DiffuseColor beside the shader's own baseColor.
            SourceMaterial Arnold(bool withIdentity)
            {
                var properties = new List<(string, object)>
                {
                    ("Maya|baseColor", new[] { 0.8, 0.05, 0.05 }), ("Maya|base", 1), ("Maya|specularRoughness", 0.3), ("Maya|metalness", 0),
                    ("ShadingModel", "lambert"), ("DiffuseColor", new[] { 0.5, 0.5, 0.5 }),
                };
                if (withIdentity) properties.Add(("Maya|TypeId", 1138001));
                return Material("Maya 2020", properties.ToArray());
            }
            double Difference(System.Func<SourceMaterial, EffectiveOptions, MaterialConverter.Model.Surface.SurfaceDescription> interpret)
                => MaterialConversion.Convert(Arnold(true), EffectiveOptions.Defaults, interpret).AddPreview(new MemoryTextureSource(), new PreviewSettings()).Difference!.Mean;

            var right = Difference(FbxInterpreter.Interpret);
            var misdetected = Difference((m, o) => FbxInterpreter.Interpret(Arnold(false), o));
            TestContext.WriteLine("detected " + right.ToString("0.00") + ", misdetected " + misdetected.ToString("0.00"));
            Assert.That(right, Is.LessThan(1));
            Assert.That(misdetected, Is.GreaterThan(ConversionOptions.DefaultReviewThreshold));
        }

        [TestCase("Blender (stable FBX IO) - 4.0.2 - 5.8.13", true, true, false)]
        [TestCase("Blender (stable FBX IO) - 2.80 (sub 75) - 4.12.0", true, true, false)]
        [TestCase("Blender (stable FBX IO) - 2.79 (sub 0) - 3.7.13", true, false, false)]
        [TestCase("Blender version 2.49", true, false, false)]
        [TestCase("3ds Max 2023 / FBX SDK 2020.3", false, false, true)]
        [TestCase("Autodesk 3dsmax 2012", false, false, true)]
        [TestCase("Maya 2020", false, false, false)]
        [TestCase(null, false, false, false)]
        public void GivenAnExporterName_ThenBlenderItsAddOnEncodingAnd3dsMaxAreTold(string? exporter, bool blender, bool principled, bool max)
        {
            var e = FbxSourceExporter.Of(exporter);
            Assert.That(new[] { e.IsBlender, e.IsBlenderPrincipled, e.IsBlenderInternal, e.Is3dsMax }, Is.EqualTo(new[] { blender, principled, blender && !principled, max }));
        }
    }
}

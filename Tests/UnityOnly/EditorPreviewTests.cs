using System.Linq;
using MaterialConverter.Editor.Integration;
using MaterialConverter.Workflow;
using NUnit.Framework;
using UnityEditor;
using UnityEngine;

namespace MaterialConverter.Editor.Tests
{
    /// <summary>Editor previews in a real editor: imported textures read back whatever their format, and Unity drawing a Unity material.</summary>
    public class EditorPreviewTests
    {
        private TemporaryProject? m_Project;

        private TemporaryProject Project => m_Project!;

        [SetUp]
        public void SetUp() => m_Project = new TemporaryProject();

        [TearDown]
        public void TearDown() => m_Project?.Dispose();

        [Test]
        public void GivenATgaUnityImportedCompressedAndNotReadable_WhenPreviewed_ThenItsPixelsComeBackTopRowFirst()
        {
            // 2 x 2: red, green / blue, white (top row first).
            var tga = Project.Write("swatch.tga", TemporaryProject.Tga(2, 2, new byte[] { 255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255 }));
            var importer = (TextureImporter)AssetImporter.GetAtPath(tga);
            Assume.That(importer.isReadable, Is.False, "Unity's default import: not readable");

            var image = new UnityTextureSource().Load(UnityProject.FullPath(tga), out var problem);

            Assert.That(image, Is.Not.Null, problem);
            Assert.That((image!.Width, image.Height), Is.EqualTo((2, 2)));
            Assert.That(image.Pixels[0], Is.GreaterThan(0.8f), "top left is red");
            Assert.That(image.Pixels[1], Is.LessThan(0.2f));
            Assert.That(image.Pixels[2 * 4 + 2], Is.GreaterThan(0.8f), "bottom left is blue");
            Assert.That(image.IsLinear, Is.False, "an sRGB texture comes back sRGB-encoded, as in the file");
        }

        [Test]
        public void GivenAnExrUnityImported_WhenPreviewed_ThenValuesAboveOneComeBackLinear()
        {
            var source = new Texture2D(2, 2, TextureFormat.RGBAFloat, false, true);
            source.SetPixels(Enumerable.Repeat(new Color(4, 2, 0.5f, 1), 4).ToArray());
            source.Apply();
            var exr = Project.Write("sky.exr", source.EncodeToEXR());
            Object.DestroyImmediate(source);

            var image = new UnityTextureSource().Load(UnityProject.FullPath(exr), out var problem);

            Assert.That(image, Is.Not.Null, problem);
            Assert.That(image!.IsLinear, Is.True);
            Assert.That(image.Pixels[0], Is.EqualTo(4).Within(0.1), "HDR kept above 1");
        }

        [Test]
        public void GivenATextureImportedAsANormalMap_WhenPreviewed_ThenItIsUnpackedToTangentSpaceRgb()
        {
            var tga = Project.Write("bump_n.tga", TemporaryProject.Tga(1, 1, new byte[] { 204, 128, 230, 255 }));
            var importer = (TextureImporter)AssetImporter.GetAtPath(tga);
            importer.textureType = TextureImporterType.NormalMap;
            importer.SaveAndReimport();

            var image = new UnityTextureSource().Load(UnityProject.FullPath(tga), out var problem);

            Assert.That(image, Is.Not.Null, problem);
            Assert.That(image!.Pixels[0], Is.EqualTo(0.8f).Within(0.03), "X");
            Assert.That(image.Pixels[1], Is.EqualTo(0.5f).Within(0.03), "Y");
            Assert.That(image.Pixels[2], Is.EqualTo(0.9f).Within(0.03), "Z");
        }

        [Test]
        public void GivenAUnityMaterialSource_WhenPreviewed_ThenUnityDrawsTheSphereOverTheBackdrop()
        {
            var path = Project.Folder + "/Red.mat";
            var red = new Material(Shader.Find(PipelineMaterialValues.ShaderName(UnityProject.Pipeline))) { color = Color.red };
            AssetDatabase.CreateAsset(red, path);
            AssetDatabase.SaveAssets();
            var session = Project.Session(path);
            var item = session.Items.Single();
            // The editor's reader read it: the shader by name, the red base colour in the converted surface.
            Assert.That(item.Result.Source.Flavour, Is.EqualTo(red.shader.name));
            var baseColor = item.Result.Surface.BaseColor!.Constant!;
            Assert.That(baseColor[0], Is.EqualTo(1).Within(1e-4), "red");
            Assert.That(baseColor[1], Is.EqualTo(0).Within(1e-4));
            using (var previews = new EditorPreviews())
            {
                var picture = previews.UnitySource(item, 64);
                Assert.That(picture, Is.Not.Null, "a Unity material is drawn by Unity");
                Assert.That((picture!.width, picture.height), Is.EqualTo((64, 64)));
                var centre = picture.GetPixel(32, 32);
                var corner = picture.GetPixel(1, 1);
                Assert.That(centre.r, Is.GreaterThan(centre.g + 0.1f), "the red sphere fills the centre");
                Assert.That(corner.r - corner.g, Is.LessThan(0.05f), "the grey backdrop is at the corner");
                Object.DestroyImmediate(picture);
            }
        }
    }
}

using System.IO;
using System.Linq;
using MaterialConverter.Editor.Integration;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Readers.UnityMaterial;
using NUnit.Framework;

namespace MaterialConverter.Tests.Integration
{
    /// <summary>
    /// The editor's .mat reader where the stand-ins allow: which paths Unity can load, and every editor host getting it. Its
    /// walk of SerializedObject runs only in Unity (Tests/UnityOnly); what it gives is tested in Tests/Shared/Unity.
    /// </summary>
    public class EditorMaterialReaderTests
    {
        private const string Root = "/work/Game";

        [TestCase("/work/Game/Assets/Materials/Rock.mat", "Assets/Materials/Rock.mat")]
        [TestCase("/work/Game/Packages/com.studio.props/Materials/Crate.mat", "Packages/com.studio.props/Materials/Crate.mat")]
        [TestCase("/work/game/assets/Rock.mat", "assets/Rock.mat")]
        public void GivenAMaterialInTheProject_WhenMapped_ThenUnityLoadsItByItsProjectPath(string full, string expected)
        {
            var diagnostics = new DiagnosticBag();

            Assert.That(EditorMaterialReader.AssetPathOf(full, Root, diagnostics), Is.EqualTo(expected));
            Assert.That(diagnostics, Is.Empty);
        }

        [TestCase("/downloads/Rock.mat")]
        [TestCase("/work/Game/Library/PackageCache/com.unity.render-pipelines.universal@14.0.9/Runtime/Materials/Lit.mat")]
        [TestCase("/work/GameOther/Assets/Rock.mat")]
        public void GivenAMaterialOutsideTheProjectsAssetsAndPackages_WhenMapped_ThenItIsAnErrorThatSaysWhatToDo(string full)
        {
            var diagnostics = new DiagnosticBag();

            Assert.That(EditorMaterialReader.AssetPathOf(full, Root, diagnostics), Is.Null);
            var d = diagnostics.Single();
            Assert.That((d.Code, d.Severity, d.Location.File), Is.EqualTo((UnityMaterialCodes.NotInProject, Severity.Error, full)));
            StringAssert.Contains(Root, d.Message);
            StringAssert.Contains("matconv", d.Action);
        }

        [Test]
        public void GivenTheEditorsConverter_ThenItReadsUnityMaterialsWithTheEditorReader()
            => Assert.That(UnityProject.NewConverter().UnityMaterials, Is.InstanceOf<EditorMaterialReader>());

        [Test]
        public void GivenTheEditorLayerSources_WhenSearchedForConverters_ThenEachHostTakesTheEditorsConverter()
        {
            var editor = Path.Combine(TestPaths.PackageRoot, "Editor");
            var files = Directory.GetFiles(Path.Combine(editor, "Window"), "*.cs").Concat(Directory.GetFiles(Path.Combine(editor, "Integration"), "*.cs")).ToList();
            Assert.That(files.Count, Is.GreaterThan(30));

            var direct = files.Where(f => Path.GetFileName(f) != "UnityProject.cs" && File.ReadAllText(f).Contains("new RunnerSourceConverter(")).Select(Path.GetFileName).ToList();

            Assert.That(direct, Is.Empty, "converters made without UnityProject.NewConverter read no .mat file");
            StringAssert.Contains("UnityProject.NewConverter()", File.ReadAllText(Path.Combine(editor, "Window", "ConverterWindow.cs")));
        }
    }
}

using System.Linq;
using MaterialConverter.Model.Options;
using MaterialConverter.Model.Textures;
using MaterialConverter.Octane.Catalogue;
using MaterialConverter.Pipeline;
using MaterialConverter.Workflow;
using NUnit.Framework;

namespace MaterialConverter.Tests.Workflow
{
    /// <summary>Scan, selection, include flags, overrides applied to a multi-selection, texture fixes, filter and sort.</summary>
    public class ConverterSessionTests
    {
        [Test]
        public void GivenTheAssetsFolder_WhenScanned_ThenOneItemPerMaterialWithItsModelAsSource()
        {
            var fixture = new WorkflowFixture();
            var session = fixture.Scanned();

            Assert.That(session.Items.Select(i => i.SourceAssetPath + " " + i.MaterialName), Is.EqualTo(new[]
            {
                "Assets/Models/box.obj Red", "Assets/Models/box.obj Blue", "Assets/Models/box.obj Material", "Assets/Props/crate.obj Material",
            }));
            var red = fixture.Item(WorkflowFixture.Box, "Red");
            Assert.That(red.SourceFormat, Is.EqualTo("obj"));
            Assert.That(red.LibraryFileName, Is.EqualTo("box.mtl"));
            Assert.That(red.Key, Is.EqualTo("Assets/Models/box.obj#box.mtl:Red"));
            Assert.That(red.Included, Is.True);
            Assert.That(red.Flavour, Is.Not.Empty);
            Assert.That(red.Curve, Is.Not.Empty, "an Ns was mapped by a curve");
            Assert.That(session.RunDiagnostics, Is.Empty);
        }

        [Test]
        public void GivenManyFiles_WhenScannedOnOneThreadAndOnFour_ThenItemsDiagnosticsAndGraphsAreTheSame()
        {
            string[] Scan(int jobs)
            {
                var fixture = new WorkflowFixture();
                for (var i = 0; i < 12; i++)
                    fixture.FileSystem.AddFile(WorkflowFixture.Root + "/Assets/Lib" + i + "/model.obj", "mtllib model.mtl\nusemtl Red\nf 1 2 3\n")
                        .AddFile(WorkflowFixture.Root + "/Assets/Lib" + i + "/model.mtl", WorkflowFixture.BoxMtl.Replace("Ns 200", "Ns " + (10 + i)));
                fixture.Session.Jobs = jobs;
                var session = fixture.Scanned();
                return session.Items.Select(item => item.Key + " " + item.Status + " "
                    + string.Join("; ", item.Result.Diagnostics.Select(d => d.ToString()))
                    + " " + MaterialConverter.Octane.Io.OcsWriter.Write(item.Result.Build.Document).Xml).ToArray();
            }

            var one = Scan(1);
            Assert.That(one, Has.Length.EqualTo(4 + 12 * 3));
            Assert.That(Scan(4), Is.EqualTo(one));
        }

        [Test]
        public void GivenAThreadBoundUnityMaterialReader_WhenScannedOnFourJobs_ThenItsFilesAreReadOnTheScanningThread()
        {
            var fixture = new WorkflowFixture();
            for (var i = 0; i < 4; i++) fixture.FileSystem.AddFile(WorkflowFixture.Root + "/Assets/Materials/m" + i + ".mat", "%YAML 1.1");
            var reader = new ThreadBoundReader();
            var session = new ConverterSession(new RunnerSourceConverter(fixture.FileSystem, null, reader), WorkflowFixture.Root) { Jobs = 4 };
            session.AddInputs(new[] { "Assets" });
            session.Scan();
            Assert.That(reader.Threads, Has.Count.EqualTo(4));
            Assert.That(reader.Threads, Has.All.EqualTo(System.Threading.Thread.CurrentThread.ManagedThreadId));
            Assert.That(session.Files.Count, Is.EqualTo(2 + 4), "the two models and the four .mat files, in plan order");
        }

        private sealed class ThreadBoundReader : MaterialConverter.Readers.UnityMaterial.IUnityMaterialFileReader
        {
            public System.Collections.Generic.List<int> Threads { get; } = new System.Collections.Generic.List<int>();

            public bool ReadsOnAnyThread => false;

            public MaterialConverter.Readers.UnityMaterial.UnityMaterialFile Read(string path)
            {
                Threads.Add(System.Threading.Thread.CurrentThread.ManagedThreadId);
                return new MaterialConverter.Readers.UnityMaterial.UnityMaterialFile(path);
            }
        }

        [Test]
        public void GivenAMissingTexture_WhenScanned_ThenTheItemIsLostWithoutAskingForReview()
        {
            var fixture = new WorkflowFixture();
            fixture.Scanned();
            var red = fixture.Item(WorkflowFixture.Box, "Red");
            var blue = fixture.Item(WorkflowFixture.Box, "Blue");

            Assert.That(red.Status, Is.EqualTo(ItemStatus.Lost));
            Assert.That(red.ReviewSuggested, Is.False, "a loss is the status's to show; review is for judgement calls");
            Assert.That(blue.Status, Is.Not.EqualTo(ItemStatus.Lost));
        }

        [Test]
        public void GivenAnAssumedInterpretation_WhenConvertedAgain_ThenTheItemAsksForReviewWithTheDiagnosticAsItsReason()
        {
            var fixture = new WorkflowFixture();
            var session = fixture.Scanned();
            var red = fixture.Item(WorkflowFixture.Box, "Red");

            session.ApplyOverrides(new[] { red }, o => o.Interpretation = SourceInterpretation.Pbr);

            Assert.That(red.ReviewSuggested, Is.True, "PBR without a known PBR exporter is an assumption to confirm");
            Assert.That(red.ReviewReasons, Has.Some.StartsWith(MaterialConverter.Interpretation.Mtl.MtlInterpretationCodes.InterpretationAssumed + ": "));
            Assert.That(red.ReviewReasons, Is.EqualTo(ReviewRule.Reasons(red.Result)), "the window shows the rule every host uses");
            Assert.That(fixture.Item(WorkflowFixture.Box, "Blue").ReviewSuggested, Is.False);
        }

        [Test]
        public void GivenTwoSelectedItems_WhenAnOverrideIsApplied_ThenBothAreConvertedAgainWithItAndTheOthersAreNot()
        {
            var fixture = new WorkflowFixture();
            var session = fixture.Scanned();
            var red = fixture.Item(WorkflowFixture.Box, "Red");
            var crate = fixture.Item(WorkflowFixture.Crate, "Material");
            var blue = fixture.Item(WorkflowFixture.Box, "Blue");
            var blueCurve = blue.Curve;
            var redResult = red.Result;
            session.Select(new[] { red, crate });

            session.ApplyOverrides(session.SelectedItems, o =>
            {
                o.Interpretation = SourceInterpretation.Empirical;
                o.RoughnessCurve = RoughnessCurveKind.Legacy;
                o.Target = OctaneTarget.StandardSurface;
            });

            Assert.That(fixture.Item(WorkflowFixture.Box, "Red"), Is.SameAs(red), "rows keep their identity");
            Assert.That(red.Result, Is.Not.SameAs(redResult), "converted again");
            foreach (var item in new[] { red, crate })
            {
                Assert.That(item.HasOverrides, Is.True);
                var options = session.EffectiveOptionsFor(item);
                Assert.That(options.RoughnessCurve, Is.EqualTo(RoughnessCurveKind.Legacy));
                Assert.That(options.Target, Is.EqualTo(OctaneTarget.StandardSurface));
                Assert.That(item.Curve, Does.Contain("Legacy").IgnoreCase, item.Key);
                Assert.That(item.Result.Build.Material.Type, Is.EqualTo(OctaneNodeTypes.StandardSurface), item.Key);
            }
            Assert.That(blue.HasOverrides, Is.False);
            Assert.That(blue.Curve, Is.EqualTo(blueCurve));
            Assert.That(blue.Result.Build.Material.Type, Is.EqualTo(OctaneNodeTypes.Universal));
        }

        [Test]
        public void GivenOverrides_WhenCleared_ThenTheGlobalOptionsApplyAgain()
        {
            var fixture = new WorkflowFixture();
            var session = fixture.Scanned();
            var red = fixture.Item(WorkflowFixture.Box, "Red");
            session.ApplyOverrides(new[] { red }, o => o.Target = OctaneTarget.StandardSurface);

            session.ClearOverrides(new[] { red });

            Assert.That(red.HasOverrides, Is.False);
            Assert.That(red.Result.Build.Material.Type, Is.EqualTo(OctaneNodeTypes.Universal));
        }

        [Test]
        public void GivenAMissingTexture_WhenTheUserPointsTheSlotAtAFile_ThenItIsUsedAndNoLongerReportedMissing()
        {
            var fixture = new WorkflowFixture();
            var session = fixture.Scanned();
            var red = fixture.Item(WorkflowFixture.Box, "Red");

            session.SetTexture(red, "map_Kd", "Assets/Textures/red_fixed.png");

            Assert.That(red.Result.Diagnostics.Select(d => d.Code), Has.No.Member(TextureCodes.Missing));
            Assert.That(red.Result.Diagnostics.Select(d => d.Code), Has.Member(ConversionCodes.TextureChosenByUser));
            Assert.That(red.Status, Is.Not.EqualTo(ItemStatus.Lost));
            Assert.That(red.Result.Surface.BaseColor!.Texture!.Path, Is.EqualTo("/proj/Assets/Textures/red_fixed.png"));
            Assert.That(red.Overrides.Textures!["map_Kd"], Is.EqualTo("Assets/Textures/red_fixed.png"), "kept project-relative");

            session.SetTexture(red, "map_Kd", null);
            Assert.That(red.Status, Is.EqualTo(ItemStatus.Lost));
            Assert.That(red.HasOverrides, Is.False);
        }

        [Test]
        public void GivenExcludedItems_WhenScannedAgain_ThenTheyStayExcludedAndKeepTheirOverrides()
        {
            var fixture = new WorkflowFixture();
            var session = fixture.Scanned();
            var blue = fixture.Item(WorkflowFixture.Box, "Blue");
            session.SetIncluded(new[] { blue }, false);
            session.ApplyOverrides(new[] { blue }, o => o.InferMetallic = false);

            session.Scan();

            Assert.That(fixture.Item(WorkflowFixture.Box, "Blue"), Is.SameAs(blue));
            Assert.That(blue.Included, Is.False);
            Assert.That(blue.Overrides.InferMetallic, Is.False);
        }

        [Test]
        public void GivenAFilter_WhenTheListIsAsked_ThenOnlyMatchingItemsAreVisible()
        {
            var fixture = new WorkflowFixture();
            var session = fixture.Scanned();

            session.Filter.Search = "crate material";
            Assert.That(session.Visible().Select(i => i.Key), Is.EqualTo(new[] { "Assets/Props/crate.obj#crate.mtl:Material" }));

            session.Filter.Search = "";
            session.Filter.Status = ItemStatus.Lost;
            Assert.That(session.Visible().Select(i => i.MaterialName), Is.EqualTo(new[] { "Red" }));

            session.Filter.Status = null;
            session.Filter.ReviewOnly = true;
            Assert.That(session.Visible(), Is.Empty, "nothing here is a judgement call");
            session.ApplyOverrides(new[] { fixture.Item(WorkflowFixture.Box, "Blue") }, o => o.Interpretation = SourceInterpretation.Pbr);
            Assert.That(session.Visible().Select(i => i.MaterialName), Is.EqualTo(new[] { "Blue" }));

            session.Filter.ReviewOnly = false;
            session.Filter.Format = "mtl";
            Assert.That(session.Visible(), Is.Empty);
        }

        [Test]
        public void GivenASortColumn_WhenTheListIsAsked_ThenItemsAreInThatOrderWithScanOrderBreakingTies()
        {
            var fixture = new WorkflowFixture();
            var session = fixture.Scanned();

            session.Sort = SortColumn.Material;
            Assert.That(session.Visible().Select(i => i.MaterialName), Is.EqualTo(new[] { "Blue", "Material", "Material", "Red" }));
            Assert.That(session.Visible()[1].SourceAssetPath, Is.EqualTo(WorkflowFixture.Box));

            session.SortDescending = true;
            Assert.That(session.Visible().Select(i => i.MaterialName), Is.EqualTo(new[] { "Red", "Material", "Material", "Blue" }));
            Assert.That(session.Visible()[1].SourceAssetPath, Is.EqualTo(WorkflowFixture.Box), "ties keep scan order");

            session.Sort = SortColumn.Status;
            Assert.That(session.Visible()[0].MaterialName, Is.EqualTo("Red"), "worst first when descending");
        }

        [Test]
        public void GivenAMissingInput_WhenScanned_ThenARunDiagnosticSaysSo()
        {
            var fixture = new WorkflowFixture();
            var session = fixture.Scanned("Assets/Nothing/here.obj");

            Assert.That(session.Items, Is.Empty);
            Assert.That(session.RunDiagnostics.Select(d => d.Code), Is.EqualTo(new[] { ConversionCodes.InputNotFound }));
        }

        [Test]
        public void GivenAFileDefiningANameTwice_WhenOneCopyIsOverridden_ThenBothCarryTheOverride()
        {
            var fixture = new WorkflowFixture();
            fixture.FileSystem.AddFile("/proj/Assets/Twice/twice.mtl", "newmtl Same\nKd 1 0 0\nnewmtl Same\nKd 0 1 0\n");
            var session = fixture.Scanned("Assets/Twice");
            Assert.That(session.Items.Select(i => i.Key), Is.EqualTo(new[] { "Assets/Twice/twice.mtl#Same", "Assets/Twice/twice.mtl#Same#1" }));

            session.ApplyOverrides(new[] { session.Items[1] }, o => o.Target = OctaneTarget.StandardSurface);

            Assert.That(session.Items.All(i => i.Overrides.Target == OctaneTarget.StandardSurface), Is.True);
        }

        [Test]
        public void GivenScannedFbxAndObjFiles_WhenTheFbxReadersAreCrossChecked_ThenTheSelectedFbxSourcesAreReadElseEveryOne()
        {
            var fixture = new WorkflowFixture();
            fixture.FileSystem.AddFile(WorkflowFixture.Root + "/Assets/Models/scene.fbx", Fbx.FbxBinaryBuilder.MaterialScene(7400).Build())
                .AddFile(WorkflowFixture.Root + "/Assets/Models/other.fbx", Fbx.FbxBinaryBuilder.MaterialScene(7500).Build());
            var session = fixture.Scanned();

            Assert.That(session.FbxFilesToCrossCheck(), Is.EqualTo(new[] { "/proj/Assets/Models/other.fbx", "/proj/Assets/Models/scene.fbx" }), "nothing selected: every FBX source, OBJ ones left out");

            session.Select(new[] { fixture.Item(WorkflowFixture.Box, "Red"), fixture.Item("Assets/Models/scene.fbx", "Red") });
            Assert.That(session.FbxFilesToCrossCheck(), Is.EqualTo(new[] { "/proj/Assets/Models/scene.fbx" }));
        }

        [Test]
        public void GivenTheSdkReaderChosen_WhenTheStateIsSavedAndRestored_ThenTheChoiceSurvives()
        {
            var session = new WorkflowFixture().Session;
            session.ReadFbxWith = FbxReaderChoice.AutodeskFbxSdk;

            var restored = new WorkflowFixture().Session;
            restored.RestoreState(SessionState.FromJson(session.SaveState().ToJson(), out _));

            Assert.That(restored.ReadFbxWith, Is.EqualTo(FbxReaderChoice.AutodeskFbxSdk));
        }
    }
}

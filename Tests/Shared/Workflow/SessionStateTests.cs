using System.Linq;
using MaterialConverter.Model.Options;
using MaterialConverter.Pipeline;
using MaterialConverter.Workflow;
using NUnit.Framework;

namespace MaterialConverter.Tests.Workflow
{
    /// <summary>What survives closing the window or a domain reload, and the conversion manifest on disk.</summary>
    public class SessionStateTests
    {
        [Test]
        public void GivenASessionWithChoices_WhenSavedAndRestoredInANewOne_ThenTheScanShowsThemAgain()
        {
            var first = new WorkflowFixture();
            var session = first.Scanned();
            var red = first.Item(WorkflowFixture.Box, "Red");
            var crate = first.Item(WorkflowFixture.Crate, "Material");
            session.ApplyOverrides(new[] { red }, o => { o.RoughnessCurve = RoughnessCurveKind.Custom; o.CustomCurve = new System.Collections.Generic.List<CurvePoint> { new CurvePoint(0, 1), new CurvePoint(1000, 0.1) }; });
            session.SetTexture(red, "map_Kd", "Assets/Textures/red_fixed.png");
            session.SetIncluded(new[] { crate }, false);
            session.ChooseCollision("Material", crate.Key);
            session.Output.Naming = OutputNaming.SourceAndMaterial;
            session.Reassign.Prefabs = ReassignScope.RecursiveUp;
            session.Filter.Search = "box";
            session.Sort = SortColumn.Status;
            session.Select(new[] { red });
            session.Options.Target = OctaneTarget.StandardSurface;

            var json = session.SaveState().ToJson();
            var second = new WorkflowFixture();
            var state = SessionState.FromJson(json, out var problem);
            second.Session.RestoreState(state);
            second.Session.Scan();

            Assert.That(problem, Is.Null);
            var restoredRed = second.Item(WorkflowFixture.Box, "Red");
            Assert.That(restoredRed.Overrides.RoughnessCurve, Is.EqualTo(RoughnessCurveKind.Custom));
            Assert.That(restoredRed.Curve, Does.Contain("Custom").IgnoreCase, "converted with the restored override, not just showing it");
            Assert.That(restoredRed.Status, Is.Not.EqualTo(ItemStatus.Lost), "the texture fix applies again");
            Assert.That(second.Item(WorkflowFixture.Crate, "Material").Included, Is.False);
            Assert.That(second.Session.CollisionChoice("Material"), Is.EqualTo(crate.Key));
            Assert.That(second.Session.Output.Naming, Is.EqualTo(OutputNaming.SourceAndMaterial));
            Assert.That(second.Session.Reassign.Prefabs, Is.EqualTo(ReassignScope.RecursiveUp));
            Assert.That(second.Session.Filter.Search, Is.EqualTo("box"));
            Assert.That(second.Session.Sort, Is.EqualTo(SortColumn.Status));
            Assert.That(second.Session.SelectedItems.Single().Key, Is.EqualTo(red.Key));
            Assert.That(second.Session.Options.Target, Is.EqualTo(OctaneTarget.StandardSurface));
            Assert.That(second.Session.Inputs, Is.EqualTo(new[] { "Assets" }));
        }

        [Test]
        public void GivenUnreadableState_WhenRead_ThenDefaultsAndAReason()
        {
            var state = SessionState.FromJson("{ not json", out var problem);
            Assert.That(problem, Does.Contain("could not be read"));
            Assert.That(state.Output.Folder, Is.EqualTo(OutputSettings.DefaultFolder));
            Assert.That(SessionState.FromJson("", out problem).Inputs, Is.Empty);
            Assert.That(problem, Is.Null);
        }

        [Test]
        public void GivenAManifest_WhenWrittenAndRead_ThenEntriesSurviveAndClassifyFiles()
        {
            var manifest = new ConversionManifest();
            manifest.Record(new ManifestEntry { Path = "Assets/Out/a.ocs", Kind = OutputKind.Ocs, Hash = "abc", Source = "Assets/a.obj", Material = "A" });
            var read = ConversionManifest.FromJson(manifest.ToJson());

            Assert.That(read.ReadProblem, Is.Null);
            Assert.That(read.Find("assets/out/A.ocs")!.Material, Is.EqualTo("A"), "asset paths compare case-insensitively");
            Assert.That(read.Classify("Assets/Out/a.ocs", null, "x"), Is.EqualTo(WriteAction.Create));
            Assert.That(read.Classify("Assets/Out/a.ocs", "abc", "abc"), Is.EqualTo(WriteAction.Unchanged));
            Assert.That(read.Classify("Assets/Out/a.ocs", "abc", "def"), Is.EqualTo(WriteAction.Update));
            Assert.That(read.Classify("Assets/Out/a.ocs", "zzz", "def"), Is.EqualTo(WriteAction.SkipEdited));
            Assert.That(read.Classify("Assets/Out/b.ocs", "zzz", "def"), Is.EqualTo(WriteAction.SkipForeign));
        }

        [Test]
        public void GivenACorruptManifest_WhenRead_ThenItVouchesForNothing()
        {
            var read = ConversionManifest.FromJson("[1, 2");
            Assert.That(read.Count, Is.Zero);
            Assert.That(read.ReadProblem, Does.Contain("every existing output counts as the user's"));
            Assert.That(read.Classify("Assets/Out/a.ocs", "abc", "abc"), Is.EqualTo(WriteAction.SkipForeign));
        }

        [Test]
        public void GivenBytes_WhenHashed_ThenSha256Hex()
        {
            Assert.That(ContentHash.Of(System.Text.Encoding.ASCII.GetBytes("abc")), Is.EqualTo("ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"));
        }
    }
}

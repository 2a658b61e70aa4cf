using System.Collections.Generic;
using System.Linq;
using System.Text;
using MaterialConverter.Pipeline;
using MaterialConverter.Workflow;
using NUnit.Framework;

namespace MaterialConverter.Tests.Workflow
{
    /// <summary>
    /// A PBR Override material with its graph stored inside (Octane for Unity's sub-asset): the graph's hash, recorded in the
    /// manifest, decides whether it was edited, because the plugin rewrites the material's own properties whenever it renders.
    /// </summary>
    public class StoredGraphPlanTests
    {
        private const string Material = "Assets/Octane Materials/crate/Material.mat";

        /// <summary>The crate applied once with Octane for Unity, its graph stored (hash "graph-1"); the stored graph is what <paramref name="graphs"/> says afterwards.</summary>
        private static (WorkflowFixture Fixture, PlanContext Context) Applied(Dictionary<string, string> graphs)
        {
            var fixture = new WorkflowFixture();
            fixture.Scanned(WorkflowFixture.Crate);
            var context = fixture.Context();
            context.OctaneInstalled = true;
            context.CurrentGraphHash = path => graphs.TryGetValue(path, out var hash) ? hash : null;
            var plan = fixture.Session.BuildPlan(fixture.Manifest, context);
            foreach (var write in plan.Writes.Where(w => w.Writes))
            {
                var bytes = write.Bytes ?? Encoding.UTF8.GetBytes("%YAML material with its graph\n");
                fixture.Project[write.Path] = bytes;
                fixture.Manifest.Record(write.Written(ContentHash.Of(bytes), new System.DateTime(2025, 1, 2, 3, 4, 5, System.DateTimeKind.Utc),
                    write.Kind == OutputKind.OctaneMaterial ? "graph-1" : null));
            }
            graphs[Material] = "graph-1";
            return (fixture, context);
        }

        [Test]
        public void GivenAStoredGraph_WhenOnlyTheMaterialFileChanged_ThenItIsUpdatedWithoutAsking()
        {
            var graphs = new Dictionary<string, string>();
            var (fixture, context) = Applied(graphs);
            fixture.Project[Material] = Encoding.UTF8.GetBytes("%YAML material, displayTexture set to Octane's preview\n");

            var plan = fixture.Session.BuildPlan(ConversionManifest.FromJson(fixture.Manifest.ToJson()), context);

            Assert.That(plan.Writes.Single(w => w.Path == Material).Action, Is.EqualTo(WriteAction.Update));
            Assert.That(plan.Conflicts, Is.Empty);
            Assert.That(fixture.Item(WorkflowFixture.Crate, "Material").EditedSinceWritten, Is.False);
        }

        [Test]
        public void GivenAStoredGraphEditedInOctane_WhenPlanned_ThenItIsKeptWithAGraphConflictUntilConfirmed()
        {
            var graphs = new Dictionary<string, string>();
            var (fixture, context) = Applied(graphs);
            graphs[Material] = "graph-edited";
            fixture.Project[Material] = Encoding.UTF8.GetBytes("%YAML material with the edited graph\n");
            var manifest = ConversionManifest.FromJson(fixture.Manifest.ToJson());

            var plan = fixture.Session.BuildPlan(manifest, context);

            Assert.That(plan.Writes.Single(w => w.Path == Material).Action, Is.EqualTo(WriteAction.SkipEdited));
            var conflict = plan.Conflicts.Single();
            Assert.That(conflict.Code, Is.EqualTo(WorkflowCodes.GraphEditedSinceStored));
            Assert.That(conflict.Kind, Is.EqualTo(ConflictKind.EditedSinceWritten), "confirmed like any edited output");
            Assert.That(conflict.Message, Does.Contain("Octane graph"));
            Assert.That(fixture.Item(WorkflowFixture.Crate, "Material").EditedSinceWritten, Is.True);

            fixture.Session.ConfirmOverwrite(Material, true);
            var confirmed = fixture.Session.BuildPlan(manifest, context);

            Assert.That(confirmed.Writes.Single(w => w.Path == Material).Action, Is.EqualTo(WriteAction.OverwriteAfterBackup));
        }

        [Test]
        public void GivenAMaterialWrittenWithoutAGraph_WhenAGraphAppearsInIt_ThenThatGraphIsTheUsers()
        {
            var fixture = new WorkflowFixture();
            fixture.Scanned(WorkflowFixture.Crate);
            var context = fixture.Context();
            context.OctaneInstalled = true;
            fixture.Execute(fixture.Session.BuildPlan(fixture.Manifest, context));
            fixture.Project[Material] = Encoding.UTF8.GetBytes("%YAML material with a graph made in Octane\n");
            context.CurrentGraphHash = path => path == Material ? "made-in-octane" : null;

            var plan = fixture.Session.BuildPlan(fixture.Manifest, context);

            Assert.That(plan.Writes.Single(w => w.Path == Material).Action, Is.EqualTo(WriteAction.SkipEdited));
            Assert.That(plan.Conflicts.Single().Code, Is.EqualTo(WorkflowCodes.GraphEditedSinceStored));
        }

        [Test]
        public void GivenAStoredGraphThatCannotBeReadNow_WhenPlanned_ThenTheFileHashDecidesAsForAnyMaterial()
        {
            var graphs = new Dictionary<string, string>();
            var (fixture, context) = Applied(graphs);
            graphs.Clear();
            fixture.Project[Material] = Encoding.UTF8.GetBytes("%YAML material changed while Octane for Unity was removed\n");

            var plan = fixture.Session.BuildPlan(ConversionManifest.FromJson(fixture.Manifest.ToJson()), context);

            Assert.That(plan.Writes.Single(w => w.Path == Material).Action, Is.EqualTo(WriteAction.SkipEdited));
            Assert.That(plan.Conflicts.Single().Code, Is.EqualTo(WorkflowCodes.EditedSinceWritten));
        }

        [Test]
        public void GivenAManifestWithAGraphHash_WhenWrittenAndRead_ThenTheHashSurvives()
        {
            var graphs = new Dictionary<string, string>();
            var (fixture, _) = Applied(graphs);

            var read = ConversionManifest.FromJson(fixture.Manifest.ToJson());

            Assert.That(read.Find(Material)!.GraphHash, Is.EqualTo("graph-1"));
            Assert.That(read.Find("Assets/Octane Materials/crate/Material.ocs")!.GraphHash, Is.Null);
            Assert.That(fixture.Manifest.ToJson(), Does.Not.Contain("\"GraphHash\": null"), "absent, not null, where no graph was stored");
        }

        [Test]
        public void GivenAGraphTheConverterNeverStored_WhenTheMaterialFileIsAsRecorded_ThenTheGraphIsStillTheUsers()
        {
            var fixture = new WorkflowFixture();
            fixture.Scanned(WorkflowFixture.Crate);
            var context = fixture.Context();
            context.OctaneInstalled = true;
            fixture.Execute(fixture.Session.BuildPlan(fixture.Manifest, context));
            // Octane saved a graph into the material after the plan, and the Apply that refused to replace it recorded the file.
            context.CurrentGraphHash = path => path == Material ? "saved-by-octane" : null;

            var plan = fixture.Session.BuildPlan(fixture.Manifest, context);

            Assert.That(plan.Writes.Single(w => w.Path == Material).Action, Is.EqualTo(WriteAction.SkipEdited));
            Assert.That(plan.Conflicts.Single().Code, Is.EqualTo(WorkflowCodes.GraphEditedSinceStored));
        }
    }
}

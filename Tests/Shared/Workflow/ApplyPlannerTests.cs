using System.Linq;
using System.Text;
using MaterialConverter.Model.Options;
using MaterialConverter.Pipeline;
using MaterialConverter.Workflow;
using NUnit.Framework;

namespace MaterialConverter.Tests.Workflow
{
    /// <summary>Scan -> override -> plan: what Apply would write, skip, replace and reassign, and what the user must decide.</summary>
    public class ApplyPlannerTests
    {
        private static MaterialSlot Scene(string materialName, string? materialAsset, int index = 0)
            => new MaterialSlot(SlotKind.Scene, "Assets/Scenes/Main.unity", "World/Crate", index, materialName, materialAsset);

        [Test]
        public void GivenAFreshProject_WhenPlanned_ThenEveryIncludedMaterialCreatesItsGraphAndMaterial()
        {
            var fixture = new WorkflowFixture();
            fixture.Scanned();
            fixture.Session.SetIncluded(new[] { fixture.Item(WorkflowFixture.Box, "Blue") }, false);

            var plan = fixture.Plan();

            Assert.That(plan.Writes.Select(w => w.Action + " " + w.Kind + " " + w.Path), Is.EqualTo(new[]
            {
                "Create Ocs Assets/Octane Materials/box/Red.ocs",
                "Create PipelineMaterial Assets/Octane Materials/box/Red.mat",
                "Create Ocs Assets/Octane Materials/box/Material.ocs",
                "Create PipelineMaterial Assets/Octane Materials/box/Material.mat",
                "Create Ocs Assets/Octane Materials/crate/Material.ocs",
                "Create PipelineMaterial Assets/Octane Materials/crate/Material.mat",
            }));
            Assert.That(plan.Writes.Where(w => w.Kind == OutputKind.Ocs).All(w => w.Bytes != null && w.Bytes.Length > 100), Is.True);
            Assert.That(plan.Conflicts, Is.Empty);
            Assert.That(plan.IsReady, Is.True);
            Assert.That(plan.HasWork, Is.True);
            Assert.That(plan.Summary(), Does.StartWith("6 file(s) to create, 0 to update"));
        }

        [Test]
        public void GivenOctaneForUnity_WhenPlannedWithBothMaterials_ThenAPbrOverrideMaterialIsReassignedAndAPipelineOneWrittenBeside()
        {
            var fixture = new WorkflowFixture();
            fixture.Scanned(WorkflowFixture.Crate);
            fixture.Session.Output.UnityMaterials = UnityMaterialMode.OctaneAndPipeline;
            var context = fixture.Context(new MaterialSlot(SlotKind.Model, WorkflowFixture.Crate, "", -1, "Material", WorkflowFixture.Crate));
            context.OctaneInstalled = true;
            context.Pipeline = PipelineKind.Universal;

            var plan = fixture.Session.BuildPlan(fixture.Manifest, context);

            Assert.That(plan.Writes.Select(w => w.Kind + " " + w.Path), Is.EqualTo(new[]
            {
                "Ocs Assets/Octane Materials/crate/Material.ocs",
                "OctaneMaterial Assets/Octane Materials/crate/Material.mat",
                "PipelineMaterial Assets/Octane Materials/crate/Material (URP Lit).mat",
            }));
            Assert.That(plan.Reassignments.Single().MaterialPath, Is.EqualTo("Assets/Octane Materials/crate/Material.mat"));
        }

        [Test]
        public void GivenAnApplyDone_WhenPlannedAgainUnchanged_ThenTheGraphIsUnchangedAndTheMaterialUpdated()
        {
            var fixture = new WorkflowFixture();
            fixture.Scanned(WorkflowFixture.Crate);
            fixture.Execute(fixture.Plan());

            var again = fixture.Plan();

            Assert.That(again.Writes.Select(w => w.Action + " " + w.Kind), Is.EqualTo(new[] { "Unchanged Ocs", "Update PipelineMaterial" }));
            Assert.That(again.Conflicts, Is.Empty);
            var entry = fixture.Manifest.Find("Assets/Octane Materials/crate/Material.ocs")!;
            Assert.That(entry.Source, Is.EqualTo(WorkflowFixture.Crate));
            Assert.That(entry.Material, Is.EqualTo("Material"));
            Assert.That(entry.Options.RoughnessCurve, Is.EqualTo(RoughnessCurveKind.Physical), "the options used are recorded in full");
            Assert.That(entry.WrittenUtc, Is.EqualTo("2025-01-02T03:04:05.0000000Z"));
        }

        [Test]
        public void GivenAnOutputEditedSinceWritten_WhenPlanned_ThenItIsSkippedAndMarkedUntilTheUserConfirmsABackup()
        {
            var fixture = new WorkflowFixture();
            fixture.Scanned(WorkflowFixture.Crate);
            fixture.Execute(fixture.Plan());
            fixture.Session.ApplyOverrides(fixture.Session.Items, o => o.RoughnessCurve = RoughnessCurveKind.Legacy);
            const string material = "Assets/Octane Materials/crate/Material.mat";
            fixture.Project[material] = Encoding.UTF8.GetBytes("%YAML edited by hand\n");

            var plan = fixture.Plan();

            var item = fixture.Item(WorkflowFixture.Crate, "Material");
            Assert.That(item.Status, Is.EqualTo(ItemStatus.EditedSinceWritten));
            Assert.That(plan.Writes.Select(w => w.Action + " " + w.Kind), Is.EqualTo(new[] { "Update Ocs", "SkipEdited PipelineMaterial" }));
            var conflict = plan.Conflicts.Single();
            Assert.That(conflict.Kind, Is.EqualTo(ConflictKind.EditedSinceWritten));
            Assert.That(conflict.Code, Is.EqualTo(WorkflowCodes.EditedSinceWritten));
            Assert.That(conflict.Subject, Is.EqualTo(material));
            Assert.That(conflict.Resolved, Is.False);
            Assert.That(conflict.Blocking, Is.False, "skipping is the safe default");
            Assert.That(plan.IsReady, Is.True);

            fixture.Session.ConfirmOverwrite(material, true);
            var confirmed = fixture.Plan();

            Assert.That(confirmed.Writes.Select(w => w.Action + " " + w.Kind), Is.EqualTo(new[] { "Update Ocs", "OverwriteAfterBackup PipelineMaterial" }));
            Assert.That(confirmed.Conflicts.Single().Resolved, Is.True);
            Assert.That(confirmed.Summary(), Does.Contain("1 to replace after a backup"));
        }

        [Test]
        public void GivenAFileTheConverterNeverWrote_WhenPlanned_ThenItIsLeftAloneAsTheUsers()
        {
            var fixture = new WorkflowFixture();
            fixture.Scanned(WorkflowFixture.Crate);
            fixture.Project["Assets/Octane Materials/crate/Material.ocs"] = Encoding.UTF8.GetBytes("<OCS2 mine/>");

            var plan = fixture.Plan();

            Assert.That(plan.Writes[0].Action, Is.EqualTo(WriteAction.SkipForeign));
            Assert.That(plan.Conflicts.Single().Kind, Is.EqualTo(ConflictKind.NotWrittenByConverter));
            Assert.That(fixture.Item(WorkflowFixture.Crate, "Material").Status, Is.Not.EqualTo(ItemStatus.EditedSinceWritten), "not ours, so not 'edited'");
        }

        [Test]
        public void GivenTwoDifferentMaterialsWithOneName_WhenASceneSlotUsesThatName_ThenTheCollisionBlocksUntilResolved()
        {
            var fixture = new WorkflowFixture();
            fixture.Scanned();
            fixture.Session.Reassign.Scenes = SceneScope.OpenScenes;
            var slot = Scene("Material", "Assets/Materials/Material.mat");

            var plan = fixture.Plan(slot);

            var collision = plan.Conflicts.Single();
            Assert.That(collision.Kind, Is.EqualTo(ConflictKind.NameCollision));
            Assert.That(collision.Subject, Is.EqualTo("Material"));
            Assert.That(collision.Items.Select(i => i.SourceAssetPath), Is.EqualTo(new[] { WorkflowFixture.Box, WorkflowFixture.Crate }));
            Assert.That(collision.Blocking, Is.True);
            Assert.That(plan.IsReady, Is.False);
            Assert.That(plan.Reassignments, Is.Empty, "never guessed");

            var crate = fixture.Item(WorkflowFixture.Crate, "Material");
            fixture.Session.ChooseCollision("Material", crate.Key);
            var chosen = fixture.Plan(slot);

            Assert.That(chosen.IsReady, Is.True);
            var reassignment = chosen.Reassignments.Single();
            Assert.That(reassignment.Item, Is.SameAs(crate));
            Assert.That(reassignment.Match, Is.EqualTo(SlotMatch.Choice));
            Assert.That(reassignment.MaterialPath, Is.EqualTo("Assets/Octane Materials/crate/Material.mat"));

            fixture.Session.ChooseCollision("Material", "");
            var none = fixture.Plan(slot);
            Assert.That(none.IsReady, Is.True);
            Assert.That(none.Reassignments, Is.Empty);
            Assert.That(none.Conflicts.Single().Resolved, Is.True);
        }

        [Test]
        public void GivenTheSameNameWithIdenticalContent_WhenPlanned_ThenThereIsNoCollision()
        {
            var fixture = new WorkflowFixture();
            fixture.FileSystem.AddFile("/proj/Assets/Props/crate.mtl", WorkflowFixture.BoxMtl.Substring(WorkflowFixture.BoxMtl.IndexOf("newmtl Material")));
            fixture.Scanned();
            fixture.Session.Reassign.Scenes = SceneScope.OpenScenes;

            var plan = fixture.Plan(Scene("Material", "Assets/Materials/Material.mat"));

            Assert.That(plan.Conflicts, Is.Empty);
            Assert.That(plan.Reassignments.Single().Match, Is.EqualTo(SlotMatch.Name));
        }

        [Test]
        public void GivenACollisionNoSlotUses_WhenPlanned_ThenNothingIsAsked()
        {
            var fixture = new WorkflowFixture();
            fixture.Scanned();
            fixture.Session.Reassign.Scenes = SceneScope.OpenScenes;

            var plan = fixture.Plan(Scene("Blue", null));

            Assert.That(plan.Conflicts, Is.Empty);
            Assert.That(plan.Reassignments.Single().Item.MaterialName, Is.EqualTo("Blue"));
        }

        [Test]
        public void GivenAModelSlot_WhenPlanned_ThenItIsRemappedBySourceIdentityAndSceneSlotsOfThatModelFollowTheRemap()
        {
            var fixture = new WorkflowFixture();
            fixture.Scanned();
            fixture.Session.Reassign.Scenes = SceneScope.OpenScenes;
            var model = new MaterialSlot(SlotKind.Model, WorkflowFixture.Box, "", -1, "Material", WorkflowFixture.Box);
            var sceneUsingModelMaterial = Scene("Material", WorkflowFixture.Box);

            var plan = fixture.Plan(model, sceneUsingModelMaterial);

            Assert.That(plan.Conflicts, Is.Empty, "source identity is no collision");
            var remap = plan.Reassignments.Single();
            Assert.That(remap.Slot.Kind, Is.EqualTo(SlotKind.Model));
            Assert.That(remap.Match, Is.EqualTo(SlotMatch.Source));
            Assert.That(remap.MaterialPath, Is.EqualTo("Assets/Octane Materials/box/Material.mat"));

            fixture.Session.Reassign.RemapModels = false;
            var withoutRemap = fixture.Plan(model, sceneUsingModelMaterial);
            Assert.That(withoutRemap.Reassignments.Single().Slot.Kind, Is.EqualTo(SlotKind.Scene));
            Assert.That(withoutRemap.Reassignments.Single().Match, Is.EqualTo(SlotMatch.Source));
        }

        [Test]
        public void GivenASlotThatAlreadyHoldsAConvertedMaterial_WhenPlanned_ThenItIsLeftAlone()
        {
            var fixture = new WorkflowFixture();
            fixture.Scanned();
            fixture.Session.Reassign.Scenes = SceneScope.Selection;

            var plan = fixture.Plan(Scene("Material", "Assets/Octane Materials/crate/Material.mat"));

            Assert.That(plan.Reassignments, Is.Empty);
            Assert.That(plan.Conflicts, Is.Empty);
        }

        [Test]
        public void GivenPrefabs_WhenPlannedWithALocalScope_ThenOnlyPrefabsBesideTheSourceAreReassigned()
        {
            var fixture = new WorkflowFixture();
            fixture.Scanned(WorkflowFixture.Box);
            fixture.Session.Reassign.Prefabs = ReassignScope.Local;
            var near = new MaterialSlot(SlotKind.Prefab, "Assets/Models/Prefabs/Box.prefab", "Box", 0, "Blue", "Assets/Materials/Blue.mat");
            var far = new MaterialSlot(SlotKind.Prefab, "Assets/Elsewhere/Box.prefab", "Box", 0, "Blue", "Assets/Materials/Blue.mat");

            var plan = fixture.Plan(near, far);

            Assert.That(plan.Reassignments.Select(r => r.Slot.OwnerPath), Is.EqualTo(new[] { "Assets/Models/Prefabs/Box.prefab" }));
            fixture.Session.Reassign.Prefabs = ReassignScope.ProjectWide;
            Assert.That(fixture.Plan(near, far).Reassignments.Count, Is.EqualTo(2));
        }

        [Test]
        public void GivenNoUnityMaterials_WhenPlanned_ThenOnlyGraphsAreWrittenAndNothingReassigned()
        {
            var fixture = new WorkflowFixture();
            fixture.Scanned(WorkflowFixture.Crate);
            fixture.Session.Output.UnityMaterials = UnityMaterialMode.None;

            var plan = fixture.Plan(new MaterialSlot(SlotKind.Model, WorkflowFixture.Crate, "", -1, "Material", WorkflowFixture.Crate));

            Assert.That(plan.Writes.Select(w => w.Kind), Is.EqualTo(new[] { OutputKind.Ocs }));
            Assert.That(plan.Reassignments, Is.Empty);
        }

        [Test]
        public void GivenAForeignFileAtTheMaterialPath_WhenPlanned_ThenNoSlotIsPointedAtIt()
        {
            var fixture = new WorkflowFixture();
            fixture.Scanned(WorkflowFixture.Crate);
            fixture.Project["Assets/Octane Materials/crate/Material.mat"] = Encoding.UTF8.GetBytes("%YAML someone else's\n");

            var plan = fixture.Plan(new MaterialSlot(SlotKind.Model, WorkflowFixture.Crate, "", -1, "Material", WorkflowFixture.Crate));

            Assert.That(plan.Writes[1].Action, Is.EqualTo(WriteAction.SkipForeign));
            Assert.That(plan.Reassignments, Is.Empty);
        }
    }
}

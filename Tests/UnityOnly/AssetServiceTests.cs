using System.IO;
using System.Linq;
using MaterialConverter.Editor.Integration;
using MaterialConverter.Workflow;
using NUnit.Framework;
using UnityEditor;
using UnityEngine;

namespace MaterialConverter.Editor.Tests
{
    /// <summary>Apply in a real editor: files written and recorded, cancel rolls back, edited outputs are kept until confirmed and backed up.</summary>
    public class AssetServiceTests
    {
        private TemporaryProject? m_Project;

        private TemporaryProject Project => m_Project!;

        [SetUp]
        public void SetUp() => m_Project = new TemporaryProject();

        [TearDown]
        public void TearDown() => m_Project?.Dispose();

        [Test]
        public void GivenAnMtl_WhenApplied_ThenTheGraphAndTheMaterialAreWrittenAndRecorded()
        {
            // Arrange
            var session = Project.Session(Project.Write("crate.mtl", TemporaryProject.CrateMtl));
            var prepared = AssetService.Prepare(session);

            // Act
            var result = AssetService.Apply(session, prepared);

            // Assert
            Assert.That(result.Status, Is.EqualTo(ApplyStatus.Succeeded), result.Summary());
            var ocs = Project.Out + "/crate/Wood.ocs";
            var mat = Project.Out + "/crate/Wood.mat";
            Assert.That(File.Exists(UnityProject.FullPath(ocs)), Is.True);
            var material = AssetDatabase.LoadAssetAtPath<Material>(mat);
            Assert.That(material, Is.Not.Null);
            Assert.That(material.shader, Is.EqualTo(Shader.Find(PipelineMaterialValues.ShaderName(UnityProject.Pipeline))));
            var manifest = ManifestStore.Load();
            Assert.That(manifest.Find(ocs)!.Hash, Is.EqualTo(UnityProject.Hash(ocs)));
            Assert.That(manifest.Find(mat)!.Hash, Is.EqualTo(UnityProject.Hash(mat)));
        }

        [Test]
        public void GivenAnApplyInProgress_WhenCancelled_ThenEverythingItCreatedIsRemoved()
        {
            // Arrange
            var session = Project.Session(Project.Write("crate.mtl", TemporaryProject.CrateMtl));
            var prepared = AssetService.Prepare(session);

            // Act: cancel at the second step, after the graph was written.
            var steps = 0;
            var result = AssetService.Apply(session, prepared, (step, fraction) => ++steps > 1);

            // Assert
            Assert.That(result.Status, Is.EqualTo(ApplyStatus.Cancelled));
            Assert.That(result.Diagnostics.Select(d => d.Code), Has.Member(WorkflowCodes.Cancelled));
            Assert.That(File.Exists(UnityProject.FullPath(Project.Out + "/crate/Wood.ocs")), Is.False);
            Assert.That(AssetDatabase.IsValidFolder(Project.Out), Is.False, "the folders it made are gone too");
            Assert.That(ManifestStore.Load().Find(Project.Out + "/crate/Wood.ocs"), Is.Null, "nothing recorded");
        }

        [Test]
        public void GivenAMaterialEditedSinceWritten_WhenAppliedAgain_ThenItIsKeptUntilConfirmedAndThenBackedUp()
        {
            // Arrange: apply once, then edit the material by hand.
            var session = Project.Session(Project.Write("crate.mtl", TemporaryProject.CrateMtl));
            Assert.That(AssetService.Apply(session, AssetService.Prepare(session)).Status, Is.EqualTo(ApplyStatus.Succeeded));
            var mat = Project.Out + "/crate/Wood.mat";
            var material = AssetDatabase.LoadAssetAtPath<Material>(mat);
            material.renderQueue = 3001;
            EditorUtility.SetDirty(material);
            AssetDatabase.SaveAssets();

            // Act 1: a plan without confirmation leaves it alone.
            var skipped = AssetService.Prepare(session);
            var first = AssetService.Apply(session, skipped);

            // Assert 1
            Assert.That(skipped.Plan.Conflicts.Single().Kind, Is.EqualTo(ConflictKind.EditedSinceWritten));
            Assert.That(first.Status, Is.EqualTo(ApplyStatus.Succeeded));
            Assert.That(AssetDatabase.LoadAssetAtPath<Material>(mat).renderQueue, Is.EqualTo(3001));

            // Act 2: confirmed, it is backed up and replaced.
            session.ConfirmOverwrite(mat, true);
            var second = AssetService.Apply(session, AssetService.Prepare(session));

            // Assert 2
            Assert.That(second.Status, Is.EqualTo(ApplyStatus.Succeeded), second.Summary());
            Assert.That(second.Backups.Count, Is.EqualTo(1));
            Assert.That(File.Exists(UnityProject.FullPath(second.Backups[0])), Is.True);
            Assert.That(second.Backups[0], Does.Contain(AssetService.BackupFolderName));
        }
    }
}

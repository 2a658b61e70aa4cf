using System.IO;
using System.Linq;
using MaterialConverter.Editor.Integration;
using MaterialConverter.Workflow;
using NUnit.Framework;
using UnityEditor;
using UnityEngine;

namespace MaterialConverter.Editor.Tests
{
    /// <summary>
    /// Apply storing each graph in its PBR Override material, in a real editor, with <see cref="OctaneUnity.OctaneMaterialAssetSerializable"/>
    /// standing in for Octane for Unity's storage (and a shader of the plugin's name when the plugin is absent): one hidden
    /// sub-asset made and reused, OctaneXML equal to the .ocs written, Textures complete, a cancel half-way rolled back,
    /// and a graph edited since kept until confirmed, then backed up.
    /// </summary>
    public class OctaneGraphStorageTests
    {
        private const string Wood = "newmtl Wood\nKd 0.6 0.4 0.2\nNs 10\nillum 2\n";
        private TemporaryProject? m_Project;

        private TemporaryProject Project => m_Project!;
        private string Material => Project.Out + "/crate/Wood.mat";
        private string Ocs => Project.Out + "/crate/Wood.ocs";

        [SetUp]
        public void SetUp()
        {
            m_Project = new TemporaryProject();
            Project.EnsureOctaneShader();
            // Inconclusive, not failed, only in a project that also has the real plugin: two types of that name, and the sink refuses to guess.
            Assume.That(OctaneGraphSinks.Current, Is.Not.Null, "graphs cannot be stored here: " + OctaneGraphSinks.Unavailable);
        }

        [TearDown]
        public void TearDown() => m_Project?.Dispose();

        private ConverterSession Session(string mtl)
        {
            var session = Project.Session(Project.Write("crate.mtl", mtl));
            session.Output.UnityMaterials = UnityMaterialMode.Automatic;
            return session;
        }

        private static ApplyResult Apply(ConverterSession session, ApplyProgress? progress = null) => AssetService.Apply(session, AssetService.Prepare(session), progress);

        private OctaneUnity.OctaneMaterialAssetSerializable[] Stored() => AssetDatabase.LoadAllAssetsAtPath(Material).OfType<OctaneUnity.OctaneMaterialAssetSerializable>().ToArray();

        [Test]
        public void GivenAnMtl_WhenAppliedTwice_ThenThePbrOverrideMaterialHoldsOneHiddenSubAssetWithTheOcsText()
        {
            var session = Session(Wood);

            var first = Apply(session);

            Assert.That(first.Status, Is.EqualTo(ApplyStatus.Succeeded), first.Summary() + "\n" + first.Diagnostics);
            Assert.That(AssetDatabase.LoadAssetAtPath<Material>(Material).shader.name, Is.EqualTo(OctaneForUnity.PbrOverrideShaderName));
            var stored = Stored().Single();
            Assert.That(stored.hideFlags, Is.EqualTo(HideFlags.HideInHierarchy));
            Assert.That(stored.OctaneXML, Is.EqualTo(File.ReadAllText(UnityProject.FullPath(Ocs))));
            Assert.That(ManifestStore.Load().Find(Material)!.GraphHash, Is.EqualTo(UnityProject.Hash(Ocs)));

            Project.Write("crate.mtl", "newmtl Wood\nKd 0.1 0.2 0.9\nNs 300\nillum 2\n");
            session.Scan();
            var second = Apply(session);

            Assert.That(second.Status, Is.EqualTo(ApplyStatus.Succeeded), second.Summary() + "\n" + second.Diagnostics);
            Assert.That(Stored(), Has.Length.EqualTo(1), "the sub-asset is reused, not added again");
            Assert.That(Stored()[0].OctaneXML, Is.EqualTo(File.ReadAllText(UnityProject.FullPath(Ocs))));
        }

        [Test]
        public void GivenATextureOfTheProject_WhenApplied_ThenTexturesHoldsItAndTheImagePathContainsItsAssetPath()
        {
            var texture = Project.Write("wood.tga", TemporaryProject.Tga(1, 1, new byte[] { 200, 120, 60, 255 }));
            var session = Session("newmtl Wood\nKd 1 1 1\nmap_Kd wood.tga\nillum 2\n");

            var result = Apply(session);

            Assert.That(result.Status, Is.EqualTo(ApplyStatus.Succeeded), result.Summary());
            var stored = Stored().Single();
            Assert.That(stored.Textures, Is.EqualTo(new[] { AssetDatabase.LoadAssetAtPath<Texture2D>(texture) }).AsCollection);
            Assert.That(stored.OctaneXML.Replace('\\', '/'), Does.Contain(texture), "Octane for Unity links a node whose path contains the texture's asset path");
        }

        [Test]
        public void GivenAStoredGraph_WhenAReApplyIsCancelledHalfWay_ThenTheMaterialHoldsTheGraphItHadAndNothingIsRecorded()
        {
            var session = Session(Wood);
            Assert.That(Apply(session).Status, Is.EqualTo(ApplyStatus.Succeeded));
            var before = Stored().Single().OctaneXML;
            var recorded = ManifestStore.Load().Find(Material)!.GraphHash;
            Project.Write("crate.mtl", "newmtl Wood\nKd 0.1 0.2 0.9\nillum 2\nnewmtl Iron\nKd 0.5 0.5 0.5\nPm 1\nillum 2\n");
            session.Scan();

            // Steps: Wood.ocs, Wood.mat (graph stored), Iron.ocs, Iron.mat: cancel before the last, after Wood's graph changed.
            var steps = 0;
            var result = Apply(session, (step, fraction) => ++steps == 4);

            Assert.That(result.Status, Is.EqualTo(ApplyStatus.Cancelled));
            Assert.That(steps, Is.EqualTo(4));
            Assert.That(Stored().Single().OctaneXML, Is.EqualTo(before), "the graph stored before is back");
            Assert.That(File.Exists(UnityProject.FullPath(Project.Out + "/crate/Iron.mat")), Is.False);
            Assert.That(ManifestStore.Load().Find(Material)!.GraphHash, Is.EqualTo(recorded));
        }

        [Test]
        public void GivenAGraphEditedInOctane_WhenAppliedAgain_ThenItIsKeptUntilConfirmedAndThenBackedUpAndReplaced()
        {
            var session = Session(Wood);
            Assume.That(Apply(session).Status, Is.EqualTo(ApplyStatus.Succeeded));
            var stored = Stored().Single();
            var edited = stored.OctaneXML.Replace("0.6 0.4 0.2", "0.9 0.9 0.9").Replace("</OCS2>", "<!-- edited in Octane -->\n</OCS2>");
            stored.OctaneXML = edited;
            EditorUtility.SetDirty(stored);
            AssetDatabase.SaveAssets();

            var skipped = AssetService.Prepare(session);
            var kept = AssetService.Apply(session, skipped);

            Assert.That(skipped.Plan.Conflicts.Single().Code, Is.EqualTo(WorkflowCodes.GraphEditedSinceStored));
            Assert.That(kept.Status, Is.EqualTo(ApplyStatus.Succeeded));
            Assert.That(Stored().Single().OctaneXML, Is.EqualTo(edited));

            session.ConfirmOverwrite(Material, true);
            var replaced = Apply(session);

            Assert.That(replaced.Status, Is.EqualTo(ApplyStatus.Succeeded), replaced.Summary());
            Assert.That(Stored().Single().OctaneXML, Is.EqualTo(File.ReadAllText(UnityProject.FullPath(Ocs))));
            var backup = replaced.Backups.Single(b => b.EndsWith(".mat"));
            Assert.That(File.ReadAllText(UnityProject.FullPath(backup + AssetService.GraphBackupSuffix)), Is.EqualTo(edited));
        }
    }
}

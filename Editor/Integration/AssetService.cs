using System;
using System.Collections.Generic;
using System.IO;
using System.Text;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Octane.Io;
using MaterialConverter.Pipeline;
using MaterialConverter.Workflow;
using UnityEditor;
using UnityEditor.SceneManagement;
using UnityEngine;

namespace MaterialConverter.Editor.Integration
{
    /// <summary>
    /// The one place that changes the project: prepares a plan (slots, manifest, pipeline) and executes it. Execution is one
    /// Undo group; file writes run inside <c>AssetDatabase.StartAssetEditing</c>/<c>StopAssetEditing</c> (in try/finally, so
    /// the editor is never left in batch mode); every step reports progress and may be cancelled; any failure or a cancel
    /// rolls back what this Apply did (<see cref="ApplyJournal"/> for files, remaps and folders, Undo for scene objects), and
    /// only a successful Apply records its files in the manifest. Backups of replaced files go to a <c>Backups~</c> folder in
    /// the output folder, which Unity does not import.
    /// </summary>
    public static class AssetService
    {
        public const string UndoName = "Apply Octane Material Converter";
        public const string BackupFolderName = "Backups~";
        /// <summary>Appended to a PBR Override material's backup for the copy of the graph XML it held ("Red.mat.OctaneXML.xml").</summary>
        public const string GraphBackupSuffix = "." + OctanePluginStorage.XmlField + ".xml";

        /// <summary>Reads the project (slots in reach, manifest, file and stored-graph hashes) and plans an Apply of <paramref name="session"/>.</summary>
        public static PreparedApply Prepare(ConverterSession session)
        {
            var manifest = ManifestStore.Load();
            var slots = SlotCollector.Collect(session);
            var context = NewContext();
            context.Slots.AddRange(slots.Slots);
            var plan = session.BuildPlan(manifest, context);
            var sink = OctaneGraphSinks.Current;
            var refusals = new List<KeyValuePair<string, string>>();
            if (sink != null)
            {
                var ocs = OcsBytes(plan);
                foreach (var write in plan.Writes)
                {
                    if (write.Kind != OutputKind.OctaneMaterial || !write.Writes) continue;
                    var refusal = sink.Refusal(GraphXml(write.Item, ocs));
                    if (refusal != null) refusals.Add(new KeyValuePair<string, string>(write.Path, refusal));
                }
            }
            return new PreparedApply(plan, slots, manifest, context.Pipeline, context.OctaneInstalled, sink, OctaneGraphSinks.Unavailable, refusals);
        }

        /// <summary>What a plan (and the window's edited-since-written flags) is computed against: the project as it is now.</summary>
        public static PlanContext NewContext() => new PlanContext
        {
            OctaneInstalled = OctaneForUnity.IsInstalled,
            Pipeline = UnityProject.Pipeline,
            CurrentHash = UnityProject.Hash,
            CurrentGraphHash = path => OctaneGraphSinks.Current?.StoredGraphHash(path),
        };

        /// <summary>Executes a prepared plan; returns what happened. A blocked plan (unresolved name collision) changes nothing.</summary>
        public static ApplyResult Apply(ConverterSession session, PreparedApply prepared, ApplyProgress? progress = null)
        {
            var result = new ApplyResult();
            var plan = prepared.Plan;
            if (!plan.IsReady)
            {
                result.Status = ApplyStatus.Blocked;
                foreach (var conflict in plan.Conflicts)
                    if (conflict.Blocking) result.Diagnostics.Add(Severity.Error, conflict.Code, SourceLocation.None, conflict.Message, "nothing was applied");
                return result;
            }

            var journal = new ApplyJournal();
            var steps = new Steps(progress, CountSteps(plan));
            Undo.IncrementCurrentGroup();
            Undo.SetCurrentGroupName(UndoName);
            var group = Undo.GetCurrentGroup();
            var written = new List<KeyValuePair<PlannedWrite, string>>();
            var graphs = new Dictionary<string, string>(StringComparer.OrdinalIgnoreCase);
            try
            {
                CreateFolders(plan, journal);
                var materials = WriteFiles(plan, prepared, journal, steps, result, graphs);
                AssetDatabase.SaveAssets();
                foreach (var write in plan.Writes)
                {
                    if (!write.Writes) continue;
                    var hash = UnityProject.Hash(write.Path) ?? throw new IOException(write.Path + " was not written");
                    written.Add(new KeyValuePair<PlannedWrite, string>(write, hash));
                }
                Reassign(plan, prepared.Slots, materials, journal, steps, result);
                Undo.CollapseUndoOperations(group);
            }
            catch (Exception e)
            {
                var cancelled = e is OperationCanceledException;
                Undo.RevertAllDownToGroup(group);
                journal.Rollback(result.Diagnostics);
                AssetDatabase.SaveAssets();
                result.Status = cancelled ? ApplyStatus.Cancelled : ApplyStatus.Failed;
                result.Written.Clear();
                result.Reassigned = 0;
                result.ChangedScenes.Clear();
                result.Diagnostics.Add(Severity.Error, cancelled ? WorkflowCodes.Cancelled : WorkflowCodes.WriteFailed, SourceLocation.None,
                    cancelled ? "the Apply was cancelled" : "the Apply failed: " + e.Message, "rolled back what it had done");
                return result;
            }

            var now = DateTime.UtcNow;
            foreach (var pair in written)
            {
                prepared.Manifest.Record(pair.Key.Written(pair.Value, now, graphs.TryGetValue(pair.Key.Path, out var graph) ? graph : null));
                result.Written.Add(pair.Key.Path);
            }
            ManifestStore.Save(prepared.Manifest);
            session.ClearConfirmations();
            return result;
        }

        private static int CountSteps(ApplyPlan plan)
        {
            var n = plan.Reassignments.Count;
            foreach (var write in plan.Writes)
                if (write.Writes) n++;
            return Math.Max(1, n);
        }

        // Folders are made before the asset-editing batch: an asset can only be created in a folder the database knows.
        private static void CreateFolders(ApplyPlan plan, ApplyJournal journal)
        {
            foreach (var write in plan.Writes)
            {
                if (!write.Writes) continue;
                var folder = ProjectPaths.Folder(write.Path);
                var parts = folder.Split('/');
                var current = parts[0];
                for (var i = 1; i < parts.Length; i++)
                {
                    var next = current + "/" + parts[i];
                    if (!AssetDatabase.IsValidFolder(next))
                    {
                        AssetDatabase.CreateFolder(current, parts[i]);
                        journal.FolderCreated(next);
                    }
                    current = next;
                }
            }
        }

        /// <summary>The planned <c>.ocs</c> bytes of every item that writes one.</summary>
        private static Dictionary<ScannedItem, byte[]> OcsBytes(ApplyPlan plan)
        {
            var bytes = new Dictionary<ScannedItem, byte[]>();
            foreach (var write in plan.Writes)
                if (write.Kind == OutputKind.Ocs && write.Bytes != null) bytes[write.Item] = write.Bytes;
            return bytes;
        }

        /// <summary>The graph of <paramref name="item"/> as its <c>.ocs</c> holds it: the planned bytes, or written now when no <c>.ocs</c> is asked for.</summary>
        private static string GraphXml(ScannedItem item, Dictionary<ScannedItem, byte[]> ocs)
        {
            if (ocs.TryGetValue(item, out var bytes)) return Encoding.UTF8.GetString(bytes);
            return OcsWriter.Write(item.Result.Build.Document).Xml ?? throw new InvalidOperationException("the graph of " + item.MaterialName + " does not validate");
        }

        private static Dictionary<string, Material> WriteFiles(ApplyPlan plan, PreparedApply prepared, ApplyJournal journal, Steps steps, ApplyResult result, Dictionary<string, string> graphs)
        {
            var ocs = OcsBytes(plan);
            var materials = new Dictionary<string, Material>(StringComparer.OrdinalIgnoreCase);
            var stamp = DateTime.Now.ToString("yyyyMMdd-HHmmss", System.Globalization.CultureInfo.InvariantCulture);

            AssetDatabase.StartAssetEditing();
            try
            {
                foreach (var write in plan.Writes)
                {
                    if (!write.Writes) continue;
                    steps.Next("Writing " + write.Path);
                    journal.BeforeWrite(write.Path);
                    string? backup = null;
                    if (write.Action == WriteAction.OverwriteAfterBackup)
                    {
                        backup = Backup(write.Path, stamp, result.Diagnostics);
                        result.Backups.Add(backup);
                    }
                    if (write.Kind == OutputKind.Ocs)
                    {
                        File.WriteAllBytes(UnityProject.FullPath(write.Path), write.Bytes!);
                        AssetDatabase.ImportAsset(write.Path);
                        continue;
                    }
                    var xml = write.Kind == OutputKind.OctaneMaterial ? GraphXml(write.Item, ocs) : null;
                    var material = MaterialWriter.Write(write, prepared.Pipeline, xml, prepared.Manifest.Find(write.Path), backup == null ? null : backup + GraphBackupSuffix,
                        result.Diagnostics, out var graphHash);
                    if (material == null) throw new InvalidOperationException("the material " + write.Path + " could not be written (its shader is missing)");
                    materials[write.Path] = material;
                    // A graph left in place (refused, or not storable here) is still the one the manifest knew, if any.
                    var recorded = graphHash ?? prepared.Manifest.Find(write.Path)?.GraphHash;
                    if (recorded != null) graphs[write.Path] = recorded;
                }
            }
            finally
            {
                AssetDatabase.StopAssetEditing();
            }
            return materials;
        }

        private static string Backup(string assetPath, string stamp, DiagnosticBag diagnostics)
        {
            var backup = BackupPath(assetPath, stamp);
            var full = UnityProject.FullPath(backup);
            Directory.CreateDirectory(Path.GetDirectoryName(full)!);
            File.Copy(UnityProject.FullPath(assetPath), full, true);
            diagnostics.Add(Severity.Info, WorkflowCodes.BackedUp, new SourceLocation(assetPath), "backed up to " + backup + " before replacing it");
            return backup;
        }

        /// <summary>"Assets/Out/box/Red.mat" -> "Assets/Out/box/Backups~/20250102-030405/Red.mat": beside the file, invisible to Unity.</summary>
        public static string BackupPath(string assetPath, string stamp)
            => ProjectPaths.Folder(assetPath) + "/" + BackupFolderName + "/" + stamp + "/" + assetPath.Substring(assetPath.LastIndexOf('/') + 1);

        private static void Reassign(ApplyPlan plan, SlotCollection slots, Dictionary<string, Material> written, ApplyJournal journal, Steps steps, ApplyResult result)
        {
            var byOwner = new Dictionary<string, List<PlannedReassignment>>(StringComparer.OrdinalIgnoreCase);
            var scenes = new List<PlannedReassignment>();
            foreach (var reassignment in plan.Reassignments)
            {
                if (reassignment.Slot.Kind == SlotKind.Scene)
                {
                    scenes.Add(reassignment);
                    continue;
                }
                var key = reassignment.Slot.Kind + "\n" + reassignment.Slot.OwnerPath;
                if (!byOwner.TryGetValue(key, out var list)) byOwner[key] = list = new List<PlannedReassignment>();
                list.Add(reassignment);
            }

            AssetDatabase.StartAssetEditing();
            try
            {
                foreach (var group in byOwner.Values)
                    if (group[0].Slot.Kind == SlotKind.Model) Remap(group, written, journal, steps, result);
            }
            finally
            {
                AssetDatabase.StopAssetEditing();
            }

            foreach (var group in byOwner.Values)
                if (group[0].Slot.Kind == SlotKind.Prefab) EditPrefab(group, slots, written, journal, steps, result);

            foreach (var reassignment in scenes)
            {
                steps.Next("Reassigning " + reassignment.Slot.ObjectPath);
                var renderer = slots.SceneRenderers[reassignment.Slot];
                if (renderer == null) continue;
                Undo.RecordObject(renderer, UndoName);
                var materials = renderer.sharedMaterials;
                materials[reassignment.Slot.Index] = MaterialAt(reassignment.MaterialPath, written);
                renderer.sharedMaterials = materials;
                PrefabUtility.RecordPrefabInstancePropertyModifications(renderer);
                var scene = renderer.gameObject.scene;
                EditorSceneManager.MarkSceneDirty(scene);
                if (!result.ChangedScenes.Contains(scene.path)) result.ChangedScenes.Add(scene.path);
                result.Reassigned++;
            }
        }

        // AddRemap keys a model's material by type and name, as the Model Importer's Materials tab does; the remap is stored
        // in the model's .meta, so it survives every reimport. SaveAndReimport inside the batch reimports each model once.
        private static void Remap(List<PlannedReassignment> group, Dictionary<string, Material> written, ApplyJournal journal, Steps steps, ApplyResult result)
        {
            var modelPath = group[0].Slot.OwnerPath;
            var importer = AssetImporter.GetAtPath(modelPath) as ModelImporter;
            if (importer == null)
            {
                result.Diagnostics.Add(Severity.Lost, WorkflowCodes.NoModelImporter, new SourceLocation(modelPath), "the model has no model importer", "its materials were not remapped");
                return;
            }
            var existing = importer.GetExternalObjectMap();
            var remapped = false;
            foreach (var reassignment in group)
            {
                steps.Next("Remapping " + reassignment.Slot.MaterialName + " in " + modelPath);
                if (!CanRemap(reassignment.Slot.MaterialName))
                {
                    result.Diagnostics.Add(Severity.Lost, WorkflowCodes.UnnamedMaterial, new SourceLocation(modelPath),
                        "a material of the model has no name, and Unity's importer remaps materials by name", "that slot was not remapped; the rest of the Apply went on");
                    continue;
                }
                var identifier = new AssetImporter.SourceAssetIdentifier(typeof(Material), reassignment.Slot.MaterialName);
                journal.BeforeRemap(modelPath, identifier, existing.TryGetValue(identifier, out var previous) ? previous : null);
                importer.AddRemap(identifier, MaterialAt(reassignment.MaterialPath, written));
                remapped = true;
                result.Reassigned++;
            }
            if (remapped) importer.SaveAndReimport();
        }

        /// <summary>Whether a model material of this name can be remapped: <c>SourceAssetIdentifier</c> throws on a null or empty name.</summary>
        internal static bool CanRemap(string materialName) => !string.IsNullOrEmpty(materialName);

        // Prefab contents are edited outside Undo (Unity offers none for it); the journal keeps the prefab's bytes instead.
        private static void EditPrefab(List<PlannedReassignment> group, SlotCollection slots, Dictionary<string, Material> written, ApplyJournal journal, Steps steps, ApplyResult result)
        {
            var path = group[0].Slot.OwnerPath;
            journal.BeforeWrite(path);
            var root = PrefabUtility.LoadPrefabContents(path);
            try
            {
                var renderers = root.GetComponentsInChildren<Renderer>(true);
                foreach (var reassignment in group)
                {
                    steps.Next("Reassigning " + reassignment.Slot.ObjectPath + " in " + path);
                    var renderer = renderers[slots.PrefabRendererIndex[reassignment.Slot]];
                    var materials = renderer.sharedMaterials;
                    materials[reassignment.Slot.Index] = MaterialAt(reassignment.MaterialPath, written);
                    renderer.sharedMaterials = materials;
                    result.Reassigned++;
                }
                PrefabUtility.SaveAsPrefabAsset(root, path);
            }
            finally
            {
                PrefabUtility.UnloadPrefabContents(root);
            }
        }

        private static Material MaterialAt(string path, Dictionary<string, Material> written)
        {
            if (written.TryGetValue(path, out var material)) return material;
            var existing = AssetDatabase.LoadAssetAtPath<Material>(path);
            if (existing == null) throw new InvalidOperationException("the material " + path + " does not exist");
            return existing;
        }

        /// <summary>Progress over the whole Apply; a cancel is an exception, so the rollback path handles it like a failure.</summary>
        private sealed class Steps
        {
            private readonly ApplyProgress? m_Progress;
            private readonly int m_Total;
            private int m_Done;

            public Steps(ApplyProgress? progress, int total)
            {
                m_Progress = progress;
                m_Total = total;
            }

            public void Next(string step)
            {
                if (m_Progress != null && m_Progress(step, (float)m_Done / m_Total)) throw new OperationCanceledException();
                m_Done++;
            }
        }
    }
}

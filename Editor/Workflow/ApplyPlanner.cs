using System;
using System.Collections.Generic;
using MaterialConverter.Model.Options;
using MaterialConverter.Octane.Io;
using MaterialConverter.Pipeline;

namespace MaterialConverter.Workflow
{
    /// <summary>
    /// Turns the window's state into an <see cref="ApplyPlan"/>, without touching anything. Rules, in order:
    /// <list type="number">
    /// <item>Each included material writes its <c>.ocs</c> and Unity material(s) at the layout's paths. A path that holds a file
    /// the manifest does not know, or one whose hash changed since it was written, is skipped and reported, unless the user
    /// confirmed that path: then it is backed up and replaced.</item>
    /// <item>A model slot is remapped to the material of the same name converted from that model (source identity).</item>
    /// <item>A prefab or scene slot already holding a converted material is left alone; one holding a material imported from a
    /// scanned model is matched to that model's material (and skipped when the model's own remap will reach it); any other is
    /// matched by material name. When included materials with different content share the name, the slot waits for the
    /// user's choice, and the collision blocks Apply: it is never guessed.</item>
    /// <item>A slot is only reassigned to a material that will exist after Apply, and a prefab only within the chosen scope.</item>
    /// </list>
    /// </summary>
    internal static class ApplyPlanner
    {
        public static ApplyPlan Build(ConverterSession session, ConversionManifest manifest, PlanContext context)
        {
            session.RefreshOutputs(manifest, context);
            var writes = new List<PlannedWrite>();
            var conflicts = new List<PlanConflict>();
            var ocsHash = new Dictionary<ScannedItem, string>();
            var primaryExists = new HashSet<ScannedItem>();

            foreach (var item in session.Items)
            {
                if (!item.Included) continue;
                var options = MaterialOverrides.Record(session.EffectiveOptionsFor(item));
                var written = OcsWriter.Write(item.Result.Build.Document);
                var bytes = written.Bytes;
                if (bytes == null)
                {
                    conflicts.Add(new PlanConflict(ConflictKind.InvalidGraph, WorkflowCodes.InvalidGraph, item.MaterialName,
                        "the graph of '" + item.MaterialName + "' does not validate, so nothing is written for it (see its diagnostics)", new[] { item }, false));
                    continue;
                }
                ocsHash[item] = ContentHash.Of(bytes);

                var outputs = item.Outputs;
                if (outputs.OcsPath != null)
                    writes.Add(Plan(session, manifest, context, conflicts, item, OutputKind.Ocs, outputs.OcsPath, bytes, ocsHash[item], options));
                if (outputs.MaterialPath != null && outputs.MaterialKind.HasValue)
                {
                    var kind = outputs.MaterialKind.Value == UnityMaterialKind.OctanePbrOverride ? OutputKind.OctaneMaterial : OutputKind.PipelineMaterial;
                    var write = Plan(session, manifest, context, conflicts, item, kind, outputs.MaterialPath, null, null, options);
                    writes.Add(write);
                    if (write.ExistsAfterApply) primaryExists.Add(item);
                }
                if (outputs.SecondaryMaterialPath != null)
                    writes.Add(Plan(session, manifest, context, conflicts, item, OutputKind.PipelineMaterial, outputs.SecondaryMaterialPath, null, null, options));
            }

            var reassignments = PlanReassignments(session, manifest, context, ocsHash, primaryExists, conflicts);
            return new ApplyPlan(writes, reassignments, conflicts);
        }

        private static PlannedWrite Plan(
            ConverterSession session, ConversionManifest manifest, PlanContext context, List<PlanConflict> conflicts,
            ScannedItem item, OutputKind kind, string path, byte[]? bytes, string? newHash, MaterialOverrides options)
        {
            var graphHash = kind == OutputKind.OctaneMaterial ? context.CurrentGraphHash(path) : null;
            var action = manifest.Classify(path, context.CurrentHash(path), newHash, graphHash);
            if (action == WriteAction.SkipEdited || action == WriteAction.SkipForeign)
            {
                var confirmed = session.IsOverwriteConfirmed(path);
                var edited = action == WriteAction.SkipEdited;
                var graphEdited = edited && manifest.IsGraphEdited(path, graphHash);
                conflicts.Add(new PlanConflict(
                    edited ? ConflictKind.EditedSinceWritten : ConflictKind.NotWrittenByConverter,
                    graphEdited ? WorkflowCodes.GraphEditedSinceStored : edited ? WorkflowCodes.EditedSinceWritten : WorkflowCodes.NotWrittenByConverter,
                    path,
                    (graphEdited ? "holds an Octane graph other than the one the converter stored (edited in Octane's node editor, or saved again by Octane for Unity)"
                        : edited ? "was edited since the converter wrote it" : "exists and the converter did not write it")
                        + (confirmed ? "; it will be backed up, then replaced" : "; it is left as it is unless you confirm replacing it (after a backup)"),
                    new[] { item }, confirmed));
                if (confirmed) action = WriteAction.OverwriteAfterBackup;
            }
            return new PlannedWrite(item, kind, path, action, bytes, options);
        }

        private static List<PlannedReassignment> PlanReassignments(
            ConverterSession session, ConversionManifest manifest, PlanContext context,
            Dictionary<ScannedItem, string> ocsHash, HashSet<ScannedItem> primaryExists, List<PlanConflict> conflicts)
        {
            var result = new List<PlannedReassignment>();
            var reassign = session.Reassign;
            var included = new List<ScannedItem>();
            var ourMaterials = new HashSet<string>(StringComparer.OrdinalIgnoreCase);
            foreach (var entry in manifest.Entries)
                if (entry.Kind != OutputKind.Ocs) ourMaterials.Add(entry.Path);
            foreach (var item in session.Items)
            {
                if (item.Outputs.MaterialPath != null) ourMaterials.Add(item.Outputs.MaterialPath);
                if (item.Outputs.SecondaryMaterialPath != null) ourMaterials.Add(item.Outputs.SecondaryMaterialPath);
                if (item.Included && ocsHash.ContainsKey(item)) included.Add(item);
            }

            var remappedModels = new HashSet<string>(StringComparer.OrdinalIgnoreCase);
            foreach (var slot in context.Slots)
            {
                if (slot.Kind != SlotKind.Model || !reassign.RemapModels) continue;
                var item = FromSource(included, slot.OwnerPath, slot.MaterialName);
                if (item == null || !primaryExists.Contains(item)) continue;
                result.Add(new PlannedReassignment(slot, item, item.Outputs.MaterialPath!, SlotMatch.Source));
                remappedModels.Add(slot.OwnerPath);
            }

            var collisions = new Dictionary<string, List<ScannedItem>>(StringComparer.Ordinal);
            var collisionSlots = new Dictionary<string, int>(StringComparer.Ordinal);
            foreach (var slot in context.Slots)
            {
                if (slot.Kind == SlotKind.Model) continue;
                if (slot.Kind == SlotKind.Prefab && reassign.Prefabs == ReassignScope.None) continue;
                if (slot.Kind == SlotKind.Scene && reassign.Scenes == SceneScope.None) continue;
                if (slot.MaterialAssetPath != null && ourMaterials.Contains(slot.MaterialAssetPath)) continue;

                ScannedItem? chosen = null;
                var match = SlotMatch.Source;
                if (slot.MaterialAssetPath != null)
                {
                    chosen = FromSource(included, slot.MaterialAssetPath, slot.MaterialName);
                    if (chosen != null && remappedModels.Contains(slot.MaterialAssetPath)) continue;
                }
                if (chosen == null)
                {
                    var candidates = included.FindAll(i => string.Equals(i.MaterialName, slot.MaterialName, StringComparison.Ordinal));
                    if (candidates.Count == 0) continue;
                    candidates = candidates.FindAll(i => InScope(reassign, slot, i));
                    if (candidates.Count == 0) continue;
                    if (Distinct(candidates, ocsHash))
                    {
                        var choice = session.CollisionChoice(slot.MaterialName);
                        if (choice == null)
                        {
                            if (!collisions.ContainsKey(slot.MaterialName)) collisions[slot.MaterialName] = candidates;
                            collisionSlots[slot.MaterialName] = (collisionSlots.TryGetValue(slot.MaterialName, out var n) ? n : 0) + 1;
                            continue;
                        }
                        if (!collisions.ContainsKey(slot.MaterialName)) collisions[slot.MaterialName] = candidates;
                        collisionSlots[slot.MaterialName] = (collisionSlots.TryGetValue(slot.MaterialName, out var m) ? m : 0) + 1;
                        chosen = candidates.Find(i => i.Key == choice);
                        match = SlotMatch.Choice;
                        if (chosen == null) continue;
                    }
                    else
                    {
                        chosen = candidates[0];
                        match = SlotMatch.Name;
                    }
                }
                if (!InScope(reassign, slot, chosen) || !primaryExists.Contains(chosen)) continue;
                result.Add(new PlannedReassignment(slot, chosen, chosen.Outputs.MaterialPath!, match));
            }

            foreach (var pair in collisions)
            {
                var choice = session.CollisionChoice(pair.Key);
                var names = new List<string>();
                foreach (var candidate in pair.Value) names.Add(candidate.SourceAssetPath);
                var message = collisionSlots[pair.Key] + " slot(s) use a material named '" + pair.Key + "', and " + pair.Value.Count
                    + " different converted materials have that name (from " + string.Join(", ", names) + "): "
                    + (choice == null ? "choose which one they get, or none" : choice.Length == 0 ? "you chose to leave them as they are" : "you chose the one from " + pair.Value.Find(i => i.Key == choice)?.SourceAssetPath);
                conflicts.Add(new PlanConflict(ConflictKind.NameCollision, WorkflowCodes.NameCollision, pair.Key, message, pair.Value, choice != null));
            }
            return result;
        }

        private static ScannedItem? FromSource(List<ScannedItem> included, string sourceAssetPath, string materialName)
        {
            foreach (var item in included)
                if (string.Equals(item.SourceAssetPath, sourceAssetPath, StringComparison.OrdinalIgnoreCase)
                    && string.Equals(item.MaterialName, materialName, StringComparison.Ordinal)) return item;
            return null;
        }

        private static bool InScope(ReassignOptions reassign, MaterialSlot slot, ScannedItem item)
            => slot.Kind != SlotKind.Prefab || ReassignScopes.Covers(reassign.Prefabs, item.SourceAssetPath, slot.OwnerPath);

        // Materials with the same graph are the same material for reassignment: picking any of them guesses nothing.
        private static bool Distinct(List<ScannedItem> candidates, Dictionary<ScannedItem, string> ocsHash)
        {
            for (var i = 1; i < candidates.Count; i++)
                if (ocsHash[candidates[i]] != ocsHash[candidates[0]]) return true;
            return false;
        }
    }
}

using System;
using System.Collections.Generic;
using MaterialConverter.Editor.Integration;
using MaterialConverter.Pipeline;
using MaterialConverter.Workflow;
using UnityEngine.UIElements;

namespace MaterialConverter.Editor.Window
{
    /// <summary>
    /// The plan the user confirms before anything is written: what will be created, updated, replaced after a backup or
    /// skipped, which slots get which material, and every conflict with its decision (replace an edited file after a backup;
    /// choose which material a shared name stands for). Apply stays disabled while a name collision is unresolved. After an
    /// Apply it shows the result.
    /// </summary>
    internal sealed class PlanPanel
    {
        private readonly VisualElement m_Root;

        public PlanPanel(VisualElement root)
        {
            m_Root = root;
        }

        /// <param name="replan">Called after a decision: the window prepares the plan again and shows it.</param>
        public void Show(PreparedApply prepared, ConverterSession session, Action replan, Action<PreparedApply> apply, Action back)
        {
            var plan = prepared.Plan;
            m_Root.Clear();
            var title = new Label("Apply plan");
            title.AddToClassList("plan__title");
            m_Root.Add(title);
            m_Root.Add(new HelpBox(
                "Nothing has been written yet. Apply runs as one Undo step (Edit > Undo reverts scene objects and changed materials); "
                + "prefab edits and new files cannot be undone that way, so commit or back up your project first. "
                + "If Apply fails or you cancel it, everything it did is rolled back.", HelpBoxMessageType.Info));
            if (!prepared.OctaneInstalled)
                m_Root.Add(new HelpBox("Octane for Unity is not installed: the Unity materials use the " + PipelineMaterialValues.ShaderName(prepared.Pipeline)
                    + " shader with the converted PBR values; the .ocs graphs are written beside them.", HelpBoxMessageType.Info));
            var graphs = GraphNotice(prepared);
            if (graphs != null) m_Root.Add(new HelpBox(graphs, prepared.GraphSink == null || prepared.GraphRefusals.Count > 0 ? HelpBoxMessageType.Warning : HelpBoxMessageType.Info));
            if (prepared.Manifest.ReadProblem != null) m_Root.Add(new HelpBox(prepared.Manifest.ReadProblem, HelpBoxMessageType.Warning));
            m_Root.Add(new Label(plan.Summary()));

            if (plan.Conflicts.Count > 0)
            {
                var conflicts = new Foldout { text = "Conflicts (" + plan.Conflicts.Count + ")" };
                conflicts.AddToClassList("section");
                foreach (var conflict in plan.Conflicts) conflicts.Add(Conflict(conflict, session, replan));
                m_Root.Add(conflicts);
            }
            m_Root.Add(Writes(plan));
            m_Root.Add(Reassignments(plan));

            var buttons = new VisualElement();
            buttons.AddToClassList("plan__buttons");
            var applyButton = new Button(() => apply(prepared)) { text = "Apply" };
            applyButton.SetEnabled(plan.IsReady && plan.HasWork);
            applyButton.tooltip = !plan.IsReady ? "Resolve the name collisions above first." : plan.HasWork ? "Write and reassign as listed." : "Nothing to do.";
            buttons.Add(applyButton);
            buttons.Add(new Button(back) { text = "Back to the list" });
            m_Root.Add(buttons);
        }

        public void ShowResult(ApplyResult result, Action back)
        {
            m_Root.Clear();
            var title = new Label("Apply " + result.Status.ToString().ToLowerInvariant());
            title.AddToClassList("plan__title");
            m_Root.Add(title);
            m_Root.Add(new HelpBox(result.Summary(), result.Status == ApplyStatus.Succeeded ? HelpBoxMessageType.Info : HelpBoxMessageType.Error));
            foreach (var path in result.Backups) m_Root.Add(new Label("backup: " + path));
            if (result.ChangedScenes.Count > result.SavedScenes.Count)
                m_Root.Add(new HelpBox("Reassigned scene objects are in " + (result.ChangedScenes.Count - result.SavedScenes.Count) + " open scene(s), marked changed: save them (File > Save).", HelpBoxMessageType.Info));
            foreach (var d in result.Diagnostics)
            {
                var row = new Label(d.ToString());
                row.AddToClassList("diagnostic");
                row.AddToClassList("diagnostic--" + d.Severity.ToString().ToLowerInvariant());
                m_Root.Add(row);
            }
            m_Root.Add(new Button(back) { text = "Back to the list" });
        }

        private static VisualElement Conflict(PlanConflict conflict, ConverterSession session, Action replan)
        {
            var box = new VisualElement();
            box.AddToClassList("conflict");
            box.EnableInClassList("conflict--blocking", conflict.Blocking);
            box.Add(new Label(conflict.Code + "  " + conflict.Subject + ": " + conflict.Message));
            if (conflict.Kind == ConflictKind.EditedSinceWritten || conflict.Kind == ConflictKind.NotWrittenByConverter)
            {
                var toggle = new Toggle("Back up, then replace");
                toggle.SetValueWithoutNotify(conflict.Resolved);
                toggle.RegisterValueChangedCallback(e =>
                {
                    session.ConfirmOverwrite(conflict.Subject, e.newValue);
                    replan();
                });
                box.Add(toggle);
            }
            else if (conflict.Kind == ConflictKind.NameCollision)
            {
                var choice = session.CollisionChoice(conflict.Subject);
                var index = choice == null ? 0 : choice.Length == 0 ? 1 : 2 + IndexOf(conflict.Items, choice);
                var dropdown = Dropdowns.Create("Slots named '" + conflict.Subject + "' get", CollisionChoices(conflict), index);
                dropdown.RegisterValueChangedCallback(e =>
                {
                    var picked = dropdown.index;
                    session.ChooseCollision(conflict.Subject, picked <= 0 ? null : picked == 1 ? "" : conflict.Items[picked - 2].Key);
                    replan();
                });
                box.Add(dropdown);
            }
            return box;
        }

        /// <summary>Where the graphs of the plan's PBR Override materials go, which ones the plugin cannot load, and that a running Octane keeps its own; null when the plan writes none.</summary>
        private static string? GraphNotice(PreparedApply prepared)
        {
            var materials = 0;
            foreach (var write in prepared.Plan.Writes)
                if (write.Kind == OutputKind.OctaneMaterial && write.Writes) materials++;
            if (materials == 0) return null;
            if (prepared.GraphSink == null)
                return "The graphs of the " + materials + " PBR Override material(s) will not be stored in them: " + prepared.GraphStorageProblem
                    + ". The .ocs files are written; load each by hand (see the manual).";
            var text = "Each PBR Override material gets its graph in " + prepared.GraphSink.Description + ". If Octane is running and already holds one of them, "
                + "its live graph wins: switch that material's shader away from Octane/PBR Override and back to load the converted one.";
            foreach (var refusal in prepared.GraphRefusals) text += "\n" + refusal.Key + ": " + refusal.Value + "; its graph will not be stored (choose the Universal target).";
            return text;
        }

        /// <summary>The choices of a name collision: undecided, none, then each candidate by its source path.</summary>
        public static List<string> CollisionChoices(PlanConflict conflict)
        {
            var labels = new List<string> { "(choose)", "Leave these slots as they are" };
            foreach (var item in conflict.Items) labels.Add("The one from " + item.SourceAssetPath);
            return labels;
        }

        private static int IndexOf(IReadOnlyList<ScannedItem> items, string key)
        {
            for (var i = 0; i < items.Count; i++)
                if (items[i].Key == key) return i;
            return -2;
        }

        private static VisualElement Writes(ApplyPlan plan)
        {
            var foldout = new Foldout { text = "Files (" + plan.Writes.Count + ")", value = plan.Writes.Count <= 30 };
            foldout.AddToClassList("section");
            foreach (var write in plan.Writes)
            {
                var row = new Label(Describe(write.Action) + "  " + write.Path);
                row.AddToClassList("plan__write");
                row.AddToClassList("plan__write--" + write.Action.ToString().ToLowerInvariant());
                foldout.Add(row);
            }
            return foldout;
        }

        private static VisualElement Reassignments(ApplyPlan plan)
        {
            var foldout = new Foldout { text = "Reassignments (" + plan.Reassignments.Count + ")", value = plan.Reassignments.Count <= 30 };
            foldout.AddToClassList("section");
            foreach (var r in plan.Reassignments)
            {
                var where = r.Slot.Kind == SlotKind.Model ? "model " + r.Slot.OwnerPath : r.Slot.Kind.ToString().ToLowerInvariant() + " " + r.Slot.OwnerPath + " : " + r.Slot.ObjectPath + " [" + r.Slot.Index + "]";
                var row = new Label(where + "  '" + r.Slot.MaterialName + "'  \u2192  " + r.MaterialPath + "  (by " + r.Match.ToString().ToLowerInvariant() + ")");
                foldout.Add(row);
            }
            if (plan.Reassignments.Count == 0) foldout.Add(new Label("No slot is reassigned (see the reassignment options in the toolbar)."));
            return foldout;
        }

        private static string Describe(WriteAction action)
        {
            switch (action)
            {
                case WriteAction.Create: return "create";
                case WriteAction.Update: return "update";
                case WriteAction.Unchanged: return "unchanged";
                case WriteAction.SkipEdited: return "skip (edited since written)";
                case WriteAction.SkipForeign: return "skip (not written by the converter)";
                default: return "back up, then replace";
            }
        }
    }
}

using System.Collections.Generic;
using System.Text;
using MaterialConverter.Pipeline;

namespace MaterialConverter.Workflow
{
    /// <summary>
    /// What Apply will do, computed before anything is touched so the user can read it and confirm: every file to create,
    /// update or leave, every slot to reassign, and every conflict. The editor layer executes exactly this list.
    /// </summary>
    public sealed class ApplyPlan
    {
        public ApplyPlan(List<PlannedWrite> writes, List<PlannedReassignment> reassignments, List<PlanConflict> conflicts)
        {
            Writes = writes;
            Reassignments = reassignments;
            Conflicts = conflicts;
        }

        public IReadOnlyList<PlannedWrite> Writes { get; }
        public IReadOnlyList<PlannedReassignment> Reassignments { get; }
        public IReadOnlyList<PlanConflict> Conflicts { get; }

        /// <summary>True when no conflict blocks Apply (an unresolved name collision does).</summary>
        public bool IsReady
        {
            get
            {
                foreach (var conflict in Conflicts)
                    if (conflict.Blocking) return false;
                return true;
            }
        }

        /// <summary>True when executing the plan would change something.</summary>
        public bool HasWork
        {
            get
            {
                foreach (var write in Writes)
                    if (write.Writes) return true;
                return Reassignments.Count > 0;
            }
        }

        public int Count(WriteAction action)
        {
            var n = 0;
            foreach (var write in Writes)
                if (write.Action == action) n++;
            return n;
        }

        public int Count(SlotKind kind)
        {
            var n = 0;
            foreach (var reassignment in Reassignments)
                if (reassignment.Slot.Kind == kind) n++;
            return n;
        }

        /// <summary>A few lines for the confirmation dialog and the batch log.</summary>
        public string Summary()
        {
            var text = new StringBuilder();
            text.Append(Count(WriteAction.Create)).Append(" file(s) to create, ")
                .Append(Count(WriteAction.Update)).Append(" to update, ")
                .Append(Count(WriteAction.OverwriteAfterBackup)).Append(" to replace after a backup, ")
                .Append(Count(WriteAction.Unchanged)).Append(" unchanged, ")
                .Append(Count(WriteAction.SkipEdited) + Count(WriteAction.SkipForeign)).Append(" skipped.\n");
            text.Append(Count(SlotKind.Model)).Append(" model material remap(s), ")
                .Append(Count(SlotKind.Prefab)).Append(" prefab slot(s), ")
                .Append(Count(SlotKind.Scene)).Append(" scene slot(s) to reassign.");
            var open = 0;
            foreach (var conflict in Conflicts)
                if (!conflict.Resolved) open++;
            if (open > 0) text.Append('\n').Append(open).Append(" unresolved conflict(s)").Append(IsReady ? "." : ", of which name collisions block Apply.");
            return text.ToString();
        }
    }
}

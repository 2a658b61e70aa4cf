using System.Collections.Generic;
using MaterialConverter.Pipeline;
using MaterialConverter.Workflow;

namespace MaterialConverter.Editor.Integration
{
    /// <summary>
    /// A plan together with what executing it needs and only the editor can know: the slots it was computed from (with their
    /// renderers), the manifest it read, the pipeline, whether Octane for Unity was there and where the graphs of its PBR
    /// Override materials will be stored. Prepared, shown, then applied as one; a plan is not valid after the project
    /// changed, so prepare again rather than keep one.
    /// </summary>
    public sealed class PreparedApply
    {
        public PreparedApply(ApplyPlan plan, SlotCollection slots, ConversionManifest manifest, PipelineKind pipeline, bool octaneInstalled,
            IOctaneGraphSink? graphSink, string? graphStorageProblem, IReadOnlyList<KeyValuePair<string, string>> graphRefusals)
        {
            Plan = plan;
            Slots = slots;
            Manifest = manifest;
            Pipeline = pipeline;
            OctaneInstalled = octaneInstalled;
            GraphSink = graphSink;
            GraphStorageProblem = graphStorageProblem;
            GraphRefusals = graphRefusals;
        }

        public ApplyPlan Plan { get; }
        public SlotCollection Slots { get; }
        public ConversionManifest Manifest { get; }
        public PipelineKind Pipeline { get; }
        public bool OctaneInstalled { get; }
        /// <summary>Where graphs are stored, or null when they cannot be (then <see cref="GraphStorageProblem"/> says why).</summary>
        public IOctaneGraphSink? GraphSink { get; }
        public string? GraphStorageProblem { get; }
        /// <summary>PBR Override materials of the plan whose graph the installed plugin cannot load (path, reason): their graphs will not be stored.</summary>
        public IReadOnlyList<KeyValuePair<string, string>> GraphRefusals { get; }
    }
}

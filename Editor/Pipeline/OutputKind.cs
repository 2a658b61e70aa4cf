namespace MaterialConverter.Pipeline
{
    /// <summary>The kinds of file the converter writes: per material (Apply in the editor, matconv), and matconv's reports.</summary>
    public enum OutputKind
    {
        /// <summary>The Octane graph, <c>.ocs</c> XML.</summary>
        Ocs,
        /// <summary>A Unity material with the <c>Octane/PBR Override</c> shader.</summary>
        OctaneMaterial,
        /// <summary>A Unity material of the active pipeline's lit shader.</summary>
        PipelineMaterial,
        /// <summary>matconv's report.json or HTML report.</summary>
        Report,
    }
}

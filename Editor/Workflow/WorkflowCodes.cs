namespace MaterialConverter.Workflow
{
    /// <summary>Diagnostic codes of the editor workflow: planning and applying (Documentation~/editor-window.md).</summary>
    public static class WorkflowCodes
    {
        /// <summary>An output the converter wrote was edited since; it was left alone (or, confirmed, backed up and replaced).</summary>
        public const string EditedSinceWritten = "APL001";
        /// <summary>A file the converter did not write is at an output path; it was left alone (or, confirmed, backed up and replaced).</summary>
        public const string NotWrittenByConverter = "APL002";
        /// <summary>Two different materials share a name a slot is matched by; the slot waits for the user's choice.</summary>
        public const string NameCollision = "APL003";
        /// <summary>The material's graph does not validate, so no output was written for it.</summary>
        public const string InvalidGraph = "APL004";
        /// <summary>An output could not be written; the Apply stopped and what it had done was rolled back.</summary>
        public const string WriteFailed = "APL005";
        /// <summary>The user cancelled the Apply; what it had done was rolled back.</summary>
        public const string Cancelled = "APL006";
        /// <summary>The Unity material could not be given its shader (the shader is not in the project); the material was not written.</summary>
        public const string ShaderMissing = "APL008";
        /// <summary>Info: the graph was not stored in the PBR Override material, as the project has no Octane for Unity graph storage (or another shape of it); load the .ocs by hand (see the manual).</summary>
        public const string GraphNotAttached = "APL009";
        /// <summary>A model's importer is not a model importer (or is missing), so its materials cannot be remapped.</summary>
        public const string NoModelImporter = "APL010";
        /// <summary>The graph was stored in the PBR Override material, where Octane for Unity reads it.</summary>
        public const string GraphAttached = "APL011";
        /// <summary>A texture the material uses is not an asset of the project, so the Unity material cannot reference it (the graph does).</summary>
        public const string TextureNotInProject = "APL012";
        /// <summary>A file was backed up before being replaced; the message names the copy.</summary>
        public const string BackedUp = "APL013";
        /// <summary>A PBR Override material holds an Octane graph other than the one the converter stored (edited in Octane's node editor); kept unless confirmed, then backed up.</summary>
        public const string GraphEditedSinceStored = "APL014";
        /// <summary>Octane for Unity is running and already holds the material: its live graph wins until the material is reloaded.</summary>
        public const string LiveGraphWins = "APL015";
        /// <summary>The installed Octane for Unity cannot load this graph (a Standard Surface graph for a 1.x plugin); it was not stored.</summary>
        public const string GraphNotLoadableByPlugin = "APL016";
        /// <summary>A model material without a name cannot be remapped (Unity's SourceAssetIdentifier needs one); it was skipped.</summary>
        public const string UnnamedMaterial = "APL017";
        /// <summary>Info: batch mode (and the one-call API) saved a scene whose renderers the Apply reassigned.</summary>
        public const string SceneSaved = "APL018";
        // APL030-APL031 were split from codes once raised at two severities (editor-window.md, "One severity per code").
        /// <summary>Error: the graph's XML is not one OCS2 graph, so it was not stored in the PBR Override material; the message says why.</summary>
        public const string GraphRefused = "APL030";
        /// <summary>Error: batch mode could not save a scene whose renderers the Apply reassigned (an untitled scene, or the save failed).</summary>
        public const string SceneNotSaved = "APL031";
    }
}

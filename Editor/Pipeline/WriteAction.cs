namespace MaterialConverter.Pipeline
{
    /// <summary>What Apply does with one output file.</summary>
    public enum WriteAction
    {
        /// <summary>The file does not exist: it is created.</summary>
        Create,
        /// <summary>The converter wrote the file and nobody changed it since: it is replaced.</summary>
        Update,
        /// <summary>The file already holds exactly this content: nothing is written.</summary>
        Unchanged,
        /// <summary>The converter wrote the file but it was edited since: left alone unless the user confirms.</summary>
        SkipEdited,
        /// <summary>A file the converter did not write is in the way: left alone unless the user confirms.</summary>
        SkipForeign,
        /// <summary>The user confirmed replacing an edited or foreign file: it is copied to a backup first.</summary>
        OverwriteAfterBackup,
    }
}

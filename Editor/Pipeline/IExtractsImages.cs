namespace MaterialConverter.Pipeline
{
    /// <summary>
    /// A format that extracts embedded images into a folder of its own per source file. The runner claims those folders'
    /// names in plan order before files convert in parallel, so "model_2.fbm" goes to the same file on every run.
    /// </summary>
    public interface IExtractsImages
    {
        /// <summary>What the folder's name adds to the source file's stem (".fbm", or "").</summary>
        string ImageFolderExtension { get; }
    }
}

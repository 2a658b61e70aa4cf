
namespace MaterialConverter.Readers.UnityMaterial
{
    /// <summary>
    /// Reads Unity material files (.mat YAML) into snapshots. The core defines the shape and never parses YAML itself (it also
    /// compiles inside Unity, where the editor fills snapshots from the Material API); matconv supplies the YAML reader.
    /// </summary>
    public interface IUnityMaterialFileReader
    {
        /// <summary>Reads every Material in <paramref name="path"/>; never throws on bad data (problems are diagnostics).</summary>
        UnityMaterialFile Read(string path);

        /// <summary>
        /// Whether <see cref="Read"/> may run on any thread, beside other reads (a parallel scan); false when it calls an API
        /// bound to one thread (the editor's AssetDatabase), so its files are read on the thread that scans.
        /// </summary>
        bool ReadsOnAnyThread { get; }
    }
}


using MaterialConverter.Model.Options;

namespace MaterialConverter.Pipeline
{
    /// <summary>
    /// One file the converter wrote into the project: what it is, which material of which source it came from, the options
    /// it was converted with, and the SHA-256 of the bytes as written, which is how a later Apply tells "ours, untouched"
    /// from "edited by someone since".
    /// </summary>
    public sealed class ManifestEntry
    {
        /// <summary>Project-relative path of the written file.</summary>
        public string Path { get; set; } = "";
        public OutputKind Kind { get; set; }
        /// <summary>The item key (source path and material) the file was written for.</summary>
        public string Item { get; set; } = "";
        /// <summary>The source asset, project-relative.</summary>
        public string Source { get; set; } = "";
        public string Material { get; set; } = "";
        /// <summary>The options the material was converted with, every member set, so the record does not depend on later defaults.</summary>
        public MaterialOverrides Options { get; set; } = new MaterialOverrides();
        /// <summary>SHA-256 of the file as written, lowercase hex.</summary>
        public string Hash { get; set; } = "";
        /// <summary>
        /// For a PBR Override material whose graph Apply stored inside it (Octane for Unity's sub-asset), the SHA-256 of that
        /// graph's XML as stored, lowercase hex; null when no graph was stored. It is how a later Apply tells an untouched graph
        /// from one edited in Octane's node editor, whatever else Octane for Unity rewrote in the material.
        /// </summary>
        public string? GraphHash { get; set; }
        /// <summary>When it was written, UTC, ISO 8601 ("o" format).</summary>
        public string WrittenUtc { get; set; } = "";
    }
}

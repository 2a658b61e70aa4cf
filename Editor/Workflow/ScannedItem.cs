using System.Collections.Generic;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Options;
using MaterialConverter.Pipeline;

namespace MaterialConverter.Workflow
{
    /// <summary>
    /// One row of the converter window: a material as the scan converted it, whether it is included, the user's overrides
    /// for it, where its outputs go and whether one of them was edited since it was written. Format-agnostic: it only knows
    /// the <see cref="MaterialResult"/> a reader and interpreter produced. The result is replaced in place when the material
    /// is converted again, so the row (and the window's selection) keeps its identity.
    /// </summary>
    public sealed class ScannedItem
    {
        private MaterialResult m_Result;

        public ScannedItem(string key, string sourceAssetPath, string sourceFormat, string libraryFileName, MaterialResult result)
        {
            Key = key;
            SourceAssetPath = sourceAssetPath;
            SourceFormat = sourceFormat;
            LibraryFileName = libraryFileName;
            m_Result = result;
        }

        /// <summary>Stable identity across scans: source path, material name and, for a repeated name, its index.</summary>
        public string Key { get; }
        /// <summary>The source file (project-relative when inside the project): the model for materials a model brings.</summary>
        public string SourceAssetPath { get; }
        /// <summary>The source file's format ("obj", "mtl", ...), which the toolbar's format filter matches.</summary>
        public string SourceFormat { get; }
        /// <summary>The name of the file that defines the material (an OBJ's MTL library), which file-qualified overrides are keyed by.</summary>
        public string LibraryFileName { get; }

        public MaterialResult Result
        {
            get => m_Result;
            internal set => m_Result = value;
        }

        public string MaterialName => m_Result.Source.Name;
        public int DuplicateIndex => m_Result.Source.DuplicateIndex;
        /// <summary>The flavour the interpreter decided, or the reader's when it decided none.</summary>
        public string Flavour => m_Result.Surface.Flavour.Length > 0 ? m_Result.Surface.Flavour : m_Result.Source.Flavour;
        public string Interpretation => m_Result.Surface.Interpretation;
        /// <summary>The roughness curve used, or empty when the material had no exponent to map.</summary>
        public string Curve => m_Result.Surface.RoughnessCurve ?? "";

        /// <summary>Whether Apply writes this material (the list's checkbox).</summary>
        public bool Included { get; internal set; } = true;
        /// <summary>The user's per-material choices; null members keep the global options.</summary>
        public MaterialOverrides Overrides { get; internal set; } = new MaterialOverrides();
        public ItemOutputs Outputs { get; internal set; } = ItemOutputs.None;
        /// <summary>Set when an output of this material exists with a hash other than the one the manifest recorded.</summary>
        public bool EditedSinceWritten { get; internal set; }

        public ItemStatus Status => EditedSinceWritten ? ItemStatus.EditedSinceWritten : FromSeverity(m_Result.WorstSeverity);

        /// <summary>
        /// Why a human should look at this material before applying it, by the <see cref="ReviewRule"/> every host uses; empty
        /// when nothing calls for a look. The appearance difference joins in once the detail pane has drawn the preview.
        /// </summary>
        public IReadOnlyList<string> ReviewReasons => ReviewRule.Reasons(m_Result);
        public bool ReviewSuggested => ReviewRule.AsksForReview(m_Result);

        public bool HasOverrides => !Overrides.IsEmpty;

        /// <summary>
        /// The key an item gets: the source path and material name; the defining library when it is another file (an OBJ's
        /// MTL libraries may repeat a name), and the index of a name a file repeats.
        /// </summary>
        public static string KeyFor(string sourceAssetPath, string libraryFileName, string materialName, int duplicateIndex)
        {
            var sourceName = sourceAssetPath.Substring(sourceAssetPath.LastIndexOf('/') + 1);
            var library = string.Equals(sourceName, libraryFileName, System.StringComparison.Ordinal) ? "" : libraryFileName + ":";
            return sourceAssetPath + "#" + library + materialName + (duplicateIndex > 0 ? "#" + duplicateIndex : "");
        }

        public static ItemStatus FromSeverity(Severity? worst)
        {
            switch (worst)
            {
                case Severity.Approximated: return ItemStatus.Approximated;
                case Severity.Lost: return ItemStatus.Lost;
                case Severity.Error: return ItemStatus.Error;
                default: return ItemStatus.Ok;
            }
        }

        public override string ToString() => Key;
    }
}

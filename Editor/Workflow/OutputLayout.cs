using System.Collections.Generic;
using MaterialConverter.Pipeline;

namespace MaterialConverter.Workflow
{
    /// <summary>
    /// Decides every item's output paths from the output settings. Names are made safe and unique with
    /// <see cref="OutputNames"/> (case-insensitively, per folder), over all items in scan order whether included or not, so
    /// ticking a checkbox never renames another material's outputs. One stem per material serves the graph and its Unity
    /// materials ("Skin.ocs", "Skin.mat", "Skin (URP Lit).mat").
    /// </summary>
    internal static class OutputLayout
    {
        public const string OcsExtension = ".ocs";
        public const string MaterialExtension = ".mat";

        public static void Assign(IReadOnlyList<ScannedItem> items, OutputSettings settings, bool octaneInstalled, PipelineKind pipeline)
        {
            var root = settings.Folder.Replace('\\', '/').TrimEnd('/');
            var primary = PrimaryKind(settings.UnityMaterials, octaneInstalled);
            var secondary = settings.UnityMaterials == UnityMaterialMode.OctaneAndPipeline && octaneInstalled;
            var sourceFolders = new OutputNames();
            var folderOfSource = new Dictionary<string, string>(System.StringComparer.OrdinalIgnoreCase);
            var namesInFolder = new Dictionary<string, OutputNames>(System.StringComparer.OrdinalIgnoreCase);
            foreach (var item in items)
            {
                string folder;
                string name;
                switch (settings.Naming)
                {
                    case OutputNaming.MaterialName:
                        folder = root;
                        name = item.MaterialName;
                        break;
                    case OutputNaming.SourceAndMaterial:
                        folder = root;
                        name = ProjectPaths.Stem(item.SourceAssetPath) + "-" + item.MaterialName;
                        break;
                    default:
                        if (!folderOfSource.TryGetValue(item.SourceAssetPath, out var sub))
                        {
                            sub = sourceFolders.Claim(ProjectPaths.Stem(item.SourceAssetPath), "");
                            folderOfSource[item.SourceAssetPath] = sub;
                        }
                        folder = root + "/" + sub;
                        name = item.MaterialName;
                        break;
                }
                if (!namesInFolder.TryGetValue(folder, out var names))
                {
                    names = new OutputNames();
                    namesInFolder[folder] = names;
                }
                var stem = folder + "/" + names.Claim(name, "");
                var secondaryPath = secondary ? folder + "/" + names.Claim(name + " (" + PipelineMaterialValues.ShortName(pipeline) + ")", "") + MaterialExtension : null;
                item.Outputs = new ItemOutputs(
                    settings.WriteOcs ? stem + OcsExtension : null,
                    primary.HasValue ? stem + MaterialExtension : null,
                    primary,
                    secondaryPath);
            }
        }

        /// <summary>The Unity material Apply reassigns, or null when the mode writes none.</summary>
        public static UnityMaterialKind? PrimaryKind(UnityMaterialMode mode, bool octaneInstalled)
        {
            switch (mode)
            {
                case UnityMaterialMode.None: return null;
                case UnityMaterialMode.PipelineOnly: return UnityMaterialKind.Pipeline;
                default: return octaneInstalled ? UnityMaterialKind.OctanePbrOverride : UnityMaterialKind.Pipeline;
            }
        }
    }
}

using System.IO;
using MaterialConverter.Model.IO;
using MaterialConverter.Pipeline;
using MaterialConverter.Workflow;
using UnityEngine;
using UnityEngine.Rendering;

namespace MaterialConverter.Editor.Integration
{
    /// <summary>The few facts about the open project the workflow needs: where it is, which pipeline it renders with, file hashes.</summary>
    public static class UnityProject
    {
        /// <summary>The project-relative folder of the project's packages (embedded, local and cached ones alike).</summary>
        public const string PackagesFolder = "Packages";

        /// <summary>The folder holding Assets/, with '/' separators (Unity's own convention on every platform).</summary>
        public static string Root => Path.GetDirectoryName(Application.dataPath)!.Replace('\\', '/');

        /// <summary>The full path of a project-relative asset path.</summary>
        public static string FullPath(string assetPath) => ProjectPaths.ToFull(assetPath, Root);

        /// <summary>
        /// The file of an asset path: below the project for <c>Assets/...</c>; for <c>Packages/...</c> wherever the Package
        /// Manager keeps the package, which Path.GetFullPath resolves in the editor (Unity Manual, "Accessing package assets").
        /// </summary>
        public static string FileOf(string assetPath)
            => ProjectPaths.IsUnder(assetPath, PackagesFolder) ? PathText.Normalize(Path.GetFullPath(assetPath)) : FullPath(assetPath);

        /// <summary>The project-relative path of a full path, or the full path when it is outside the project.</summary>
        public static string AssetPath(string fullPath) => ProjectPaths.ToProject(fullPath, Root);

        /// <summary>True when the path lies inside the project's Assets folder, where Unity can load it as an asset.</summary>
        public static bool IsAsset(string path) => ProjectPaths.IsUnder(path, ReassignScopes.AssetsFolder);

        /// <summary>
        /// The active pipeline, from the render pipeline asset's type: none is built-in; the URP and HDRP asset types are
        /// told by name so the package needs neither pipeline as a dependency.
        /// </summary>
        public static PipelineKind Pipeline
        {
            get
            {
                var asset = GraphicsSettings.currentRenderPipeline;
                if (asset == null) return PipelineKind.BuiltIn;
                var type = asset.GetType().FullName ?? "";
                if (type.Contains("HighDefinition") || type.Contains("HDRenderPipeline")) return PipelineKind.HighDefinition;
                return type.Contains("Universal") ? PipelineKind.Universal : PipelineKind.BuiltIn;
            }
        }

        /// <summary>SHA-256 of a project file, or null when it does not exist (the plan's view of "is anything there").</summary>
        public static string? Hash(string assetPath)
        {
            var full = FullPath(assetPath);
            return File.Exists(full) ? ContentHash.Of(File.ReadAllBytes(full)) : null;
        }

        /// <summary>The converter the editor reads sources with: the converter's readers, and Unity's own API for .mat files (<see cref="EditorMaterialReader"/>).</summary>
        public static RunnerSourceConverter NewConverter() => new RunnerSourceConverter(unityMaterials: new EditorMaterialReader());

        /// <summary>A session over this project, reading sources from disk with <see cref="NewConverter"/>.</summary>
        public static ConverterSession NewSession() => NewSession(NewConverter());

        /// <summary>A session over this project reading through <paramref name="converter"/> (the window keeps it to switch the FBX reader).</summary>
        public static ConverterSession NewSession(RunnerSourceConverter converter) => new ConverterSession(converter, Root);
    }
}

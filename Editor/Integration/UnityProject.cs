using System.IO;
using MaterialConverter.Pipeline;
using MaterialConverter.Workflow;
using UnityEngine;
using UnityEngine.Rendering;

namespace MaterialConverter.Editor.Integration
{
    /// <summary>The few facts about the open project the workflow needs: where it is, which pipeline it renders with, file hashes.</summary>
    public static class UnityProject
    {
        /// <summary>The folder holding Assets/, with '/' separators (Unity's own convention on every platform).</summary>
        public static string Root => Path.GetDirectoryName(Application.dataPath)!.Replace('\\', '/');

        /// <summary>The full path of a project-relative asset path.</summary>
        public static string FullPath(string assetPath) => ProjectPaths.ToFull(assetPath, Root);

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

        /// <summary>A session over this project, reading sources from disk with the converter's readers.</summary>
        public static ConverterSession NewSession() => NewSession(new RunnerSourceConverter());

        /// <summary>A session over this project reading through <paramref name="converter"/> (the window keeps it to switch the FBX reader).</summary>
        public static ConverterSession NewSession(RunnerSourceConverter converter) => new ConverterSession(converter, Root);
    }
}

using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Pipeline;
using MaterialConverter.Workflow;
using UnityEditor;
using UnityEngine;

namespace MaterialConverter.Editor.Integration
{
    /// <summary>
    /// Creates or updates one Unity material of a plan: the shader (PBR Override or the pipeline's lit shader), the converted
    /// PBR values where the shader has the property, and, for a PBR Override material, the graph stored through the current
    /// <see cref="IOctaneGraphSink"/>. An existing material is changed in place (recorded for Undo), so every reference to it
    /// keeps working. Part of <see cref="AssetService"/>'s batch; never called on its own.
    /// </summary>
    internal static class MaterialWriter
    {
        /// <param name="graphXml">The graph for a PBR Override material (the <c>.ocs</c> text).</param>
        /// <param name="previous">What the manifest recorded for this path, which says whether the graph it holds is the one the converter stored.</param>
        /// <param name="graphBackup">Where the graph it holds is saved before a confirmed replacement, or null.</param>
        /// <param name="graphHash">The hash of the graph stored in the material, or null when none was.</param>
        /// <returns>The material, or null (with a diagnostic) when its shader is not in the project.</returns>
        public static Material? Write(PlannedWrite write, PipelineKind pipeline, string? graphXml, ManifestEntry? previous, string? graphBackup,
            DiagnosticBag diagnostics, out string? graphHash)
        {
            graphHash = null;
            var created = false;
            var octane = write.Kind == OutputKind.OctaneMaterial;
            var shaderName = octane ? OctaneForUnity.PbrOverrideShaderName : PipelineMaterialValues.ShaderName(pipeline);
            var shader = Shader.Find(shaderName);
            if (shader == null)
            {
                diagnostics.Add(Severity.Error, WorkflowCodes.ShaderMissing, new SourceLocation(write.Path),
                    "the shader '" + shaderName + "' is not in the project", "the material was not written");
                return null;
            }

            var material = AssetDatabase.LoadAssetAtPath<Material>(write.Path);
            if (material != null)
            {
                Undo.RecordObject(material, AssetService.UndoName);
                material.shader = shader;
            }
            else
            {
                material = new Material(shader) { name = ProjectPaths.Stem(write.Path) };
                created = true;
            }

            var surface = write.Item.Result.Surface;
            if (!octane)
            {
                foreach (var row in PipelineMaterialValues.For(surface, pipeline)) Set(material, row, write, diagnostics);
            }
            else if (surface.BaseColor?.Texture != null && !surface.BaseColor.Texture.IsMissing && material.HasProperty(OctaneForUnity.DisplayTextureProperty))
            {
                SetTexture(material, OctaneForUnity.DisplayTextureProperty, surface.BaseColor.Texture.Path, write, diagnostics);
            }

            if (created) AssetDatabase.CreateAsset(material, write.Path);
            else EditorUtility.SetDirty(material);

            if (octane && graphXml != null) graphHash = StoreGraph(material, write, graphXml, previous, graphBackup, diagnostics);
            return material;
        }

        private static void Set(Material material, Workflow.MaterialProperty row, PlannedWrite write, DiagnosticBag diagnostics)
        {
            switch (row.Kind)
            {
                case MaterialPropertyKind.Keyword:
                    material.EnableKeyword(row.Name);
                    return;
                case MaterialPropertyKind.RenderQueue:
                    material.renderQueue = (int)row.Values[0];
                    return;
            }
            if (!material.HasProperty(row.Name)) return;
            switch (row.Kind)
            {
                case MaterialPropertyKind.Color:
                    material.SetColor(row.Name, new Color(row.Values[0], row.Values[1], row.Values[2], row.Values[3]));
                    break;
                case MaterialPropertyKind.Float:
                    material.SetFloat(row.Name, row.Values[0]);
                    break;
                case MaterialPropertyKind.Texture:
                    SetTexture(material, row.Name, row.TexturePath!, write, diagnostics);
                    break;
            }
        }

        private static void SetTexture(Material material, string property, string fullPath, PlannedWrite write, DiagnosticBag diagnostics)
        {
            var assetPath = UnityProject.AssetPath(fullPath);
            var texture = UnityProject.IsAsset(assetPath) ? AssetDatabase.LoadAssetAtPath<Texture>(assetPath) : null;
            if (texture != null)
            {
                material.SetTexture(property, texture);
                return;
            }
            diagnostics.Add(Severity.Lost, WorkflowCodes.TextureNotInProject, new SourceLocation(write.Path),
                "'" + fullPath + "' is not a texture asset of this project, so the Unity material cannot use it (the .ocs graph does)",
                "left " + property + " empty; import the file into Assets and apply again");
        }

        private static string? StoreGraph(Material material, PlannedWrite write, string xml, ManifestEntry? previous, string? backup, DiagnosticBag diagnostics)
        {
            var sink = OctaneGraphSinks.Current;
            if (sink == null)
            {
                diagnostics.Add(Severity.Info, WorkflowCodes.GraphNotAttached, new SourceLocation(write.Path),
                    "the graph was not stored in the material: " + OctaneGraphSinks.Unavailable, OctaneGraphSinks.ManualPath);
                return null;
            }
            var request = new OctaneGraphRequest(material, write.Path, xml)
            {
                ExpectedGraphHash = previous?.GraphHash,
                ReplaceConfirmed = write.Action == WriteAction.OverwriteAfterBackup,
                BackupPath = write.Action == WriteAction.OverwriteAfterBackup ? backup : null,
            };
            return sink.Store(request, diagnostics);
        }
    }
}

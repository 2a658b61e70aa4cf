using System;
using System.Collections.Generic;
using System.Text;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Octane.Catalogue;
using MaterialConverter.Pipeline;
using MaterialConverter.Workflow;
using UnityEngine;

namespace MaterialConverter.Editor.Integration
{
    /// <summary>
    /// Stores a graph the way Octane for Unity saves its own (docs: Documentation~/editor-window.md): in the material's
    /// hidden <see cref="OctanePluginStorage"/> sub-asset, created once and reused, with <c>OctaneXML</c> set to the
    /// <c>.ocs</c> text (<see cref="PluginGraphXml"/>) and <c>Textures</c> to every texture asset the graph's image nodes
    /// name, whose paths contain the texture's asset path as the plugin's matching needs. A graph the material holds that
    /// the converter did not store there (edited in Octane's node editor) is replaced only with the user's confirmation, and
    /// saved beside the backups first. A failure half-way takes back what this store did, then lets the Apply roll back.
    /// Unity objects here come straight from the asset database, never destroyed ones, so they are tested with <c>is null</c>
    /// rather than Unity's overloaded <c>==</c>: the same rules then run outside the editor, in the tests.
    /// </summary>
    public sealed class OctanePluginGraphSink : IOctaneGraphSink
    {
        private static readonly UTF8Encoding s_Utf8 = new UTF8Encoding(false);

        private readonly OctanePluginStorage? m_Storage;
        private readonly IGraphAssetStore m_Store;
        private readonly string m_ProjectRoot;
        private readonly Func<Material, bool?> m_Live;

        /// <summary>The editor's sink: the plugin's storage as found in the loaded assemblies, Unity's asset database, this project.</summary>
        public OctanePluginGraphSink()
        {
            m_Storage = OctanePluginStorage.Find(out var problem);
            Unavailable = m_Storage == null ? problem : null;
            m_Store = new UnityGraphAssetStore();
            m_ProjectRoot = UnityProject.Root;
            var plugin = m_Storage?.Type.Assembly;
            m_Live = material => plugin == null ? null : OctaneLiveGraphs.Holds(material, plugin);
        }

        /// <summary>A sink over a given storage type and store (tests; a bridge for another project layout).</summary>
        public OctanePluginGraphSink(OctanePluginStorage storage, IGraphAssetStore store, string projectRoot, Func<Material, bool?> live)
        {
            m_Storage = storage;
            m_Store = store;
            m_ProjectRoot = projectRoot;
            m_Live = live;
        }

        public string? Unavailable { get; }

        public string Description => m_Storage == null
            ? "nowhere: " + Unavailable
            : "the " + OctanePluginStorage.XmlField + " of each material's " + OctanePluginStorage.TypeName + " sub-asset (" + m_Storage.PluginName + ")";

        /// <summary>SHA-256 of a graph's XML as stored: the bytes an <c>.ocs</c> of the same text has, so the two hashes match.</summary>
        public static string HashOf(string xml) => ContentHash.Of(s_Utf8.GetBytes(xml));

        public string? StoredGraphHash(string materialPath)
        {
            if (m_Storage == null) return null;
            var asset = Existing(materialPath, out _);
            var xml = asset is null ? "" : m_Storage.GetXml(asset);
            return xml.Length == 0 ? null : HashOf(xml);
        }

        public string? Refusal(string ocsXml)
        {
            if (m_Storage == null) return Unavailable;
            var graph = PluginGraphXml.Read(ocsXml, out var problem);
            return graph == null ? problem : Refusal(graph);
        }

        public string? Store(OctaneGraphRequest request, DiagnosticBag diagnostics)
        {
            var where = new SourceLocation(request.MaterialPath);
            if (m_Storage == null)
            {
                diagnostics.Add(Severity.Info, WorkflowCodes.GraphNotAttached, where, "the graph was not stored in the material: " + Unavailable, OctaneGraphSinks.ManualPath);
                return null;
            }
            var graph = PluginGraphXml.Read(request.OcsXml, out var problem);
            if (graph == null)
            {
                diagnostics.Add(Severity.Error, WorkflowCodes.GraphRefused, where, "the graph was not stored in the material: " + problem, OctaneGraphSinks.ManualPath);
                return null;
            }
            var refusal = Refusal(graph);
            if (refusal != null)
            {
                diagnostics.Add(Severity.Error, WorkflowCodes.GraphNotLoadableByPlugin, where, refusal,
                    "the graph was not stored; choose the Universal material target for this material and apply again (the .ocs was written)");
                return null;
            }

            var existing = Existing(request.MaterialPath, out var count);
            if (count > 1)
                diagnostics.Add(Severity.Info, WorkflowCodes.GraphAttached, where, "the material holds " + count + " " + OctanePluginStorage.TypeName
                    + " sub-assets; the first, which Octane for Unity reads, was used");
            var held = existing is null ? "" : m_Storage.GetXml(existing);
            if (held.Length > 0 && !IsExpected(HashOf(held), request.ExpectedGraphHash))
            {
                if (!request.ReplaceConfirmed)
                {
                    diagnostics.Add(Severity.Lost, WorkflowCodes.GraphEditedSinceStored, where,
                        "the material holds an Octane graph the converter did not store (edited in Octane's node editor, or saved again by Octane for Unity); it was kept",
                        "to replace it, confirm it in the plan (a backup is made) and apply again");
                    return null;
                }
                if (request.BackupPath != null)
                {
                    m_Store.WriteText(request.BackupPath, held);
                    diagnostics.Add(Severity.Info, WorkflowCodes.BackedUp, where, "the Octane graph it held was saved to " + request.BackupPath + " before it was replaced");
                }
            }

            var textures = Textures(graph, where, diagnostics);
            Write(existing, request.MaterialPath, graph.Xml, textures);
            diagnostics.Add(Severity.Info, WorkflowCodes.GraphAttached, where, "stored the graph in the material, where Octane for Unity reads it ("
                + (existing is null ? "new" : "existing") + " " + OctanePluginStorage.TypeName + " sub-asset, " + textures.Length + " texture(s) linked, written for Octane version "
                + (graph.TargetOctaneVersion?.ToString(System.Globalization.CultureInfo.InvariantCulture) ?? "unstated") + ", " + m_Storage.PluginName + ")");
            if (m_Live(request.Material) == true)
                diagnostics.Add(Severity.Info, WorkflowCodes.LiveGraphWins, where,
                    "Octane for Unity is running and already holds this material: its live graph wins, and it saves that graph back over the stored one when it changes",
                    "to load the converted graph, switch the material's shader away from " + OctaneForUnity.PbrOverrideShaderName + " and back (Octane then reloads it)");
            return HashOf(graph.Xml);
        }

        private string? Refusal(PluginGraphXml graph)
        {
            if (graph.HasNode(OctaneNodeTypes.StandardSurface) && m_Storage!.LoadsStandardSurface == false)
                return m_Storage.PluginName + " has no Standard Surface node (its 1.2 releases load Universal materials only), so it cannot load this graph";
            return null;
        }

        private static bool IsExpected(string heldHash, string? expected) => expected != null && string.Equals(heldHash, expected, StringComparison.OrdinalIgnoreCase);

        private ScriptableObject? Existing(string materialPath, out int count)
        {
            ScriptableObject? first = null;
            count = 0;
            foreach (var asset in m_Store.AssetsAt(materialPath))
            {
                if (!(asset is ScriptableObject candidate) || !m_Storage!.IsStorage(candidate)) continue;
                count++;
                first ??= candidate;
            }
            return first;
        }

        // Octane for Unity matches an image node to Textures[] when the node's path contains the texture's asset path; the
        // graph's paths are absolute, so a texture of the project matches, and one outside it cannot be linked at all.
        private Texture2D[] Textures(PluginGraphXml graph, SourceLocation where, DiagnosticBag diagnostics)
        {
            var textures = new List<Texture2D>();
            var seen = new HashSet<string>(StringComparer.OrdinalIgnoreCase);
            foreach (var file in graph.ImageFiles)
            {
                var assetPath = ProjectPaths.ToProject(file, m_ProjectRoot);
                if (!ProjectPaths.IsUnder(assetPath, ReassignScopes.AssetsFolder))
                {
                    diagnostics.Add(Severity.Lost, WorkflowCodes.TextureNotInProject, where,
                        "the graph's image '" + file + "' is not in the project's Assets folder, so Octane for Unity cannot link it to a texture of the material",
                        "import the file into Assets and apply again");
                    continue;
                }
                if (!seen.Add(assetPath)) continue;
                var texture = m_Store.LoadTexture(assetPath);
                if (texture is null)
                {
                    diagnostics.Add(Severity.Lost, WorkflowCodes.TextureNotInProject, where,
                        "the graph's image '" + assetPath + "' is not a texture asset (not imported yet, or imported as another type)",
                        "left it out of the material's textures; reimport it as a texture and apply again");
                    continue;
                }
                textures.Add(texture);
            }
            return textures.ToArray();
        }

        /// <summary>Sets the sub-asset's fields, creating and adding it first when the material has none; undoes itself when a step fails.</summary>
        private void Write(ScriptableObject? existing, string materialPath, string xml, Texture2D[] textures)
        {
            var storage = m_Storage!;
            if (!(existing is null))
            {
                var previousXml = storage.GetXml(existing);
                var previousTextures = storage.GetTextures(existing);
                m_Store.RecordUndo(existing);
                try
                {
                    storage.SetXml(existing, xml);
                    storage.SetTextures(existing, textures);
                    m_Store.MarkDirty(existing);
                }
                catch
                {
                    storage.SetXml(existing, previousXml);
                    storage.SetTextures(existing, previousTextures);
                    throw;
                }
                return;
            }
            var created = m_Store.Create(storage.Type);
            try
            {
                storage.SetXml(created, xml);
                storage.SetTextures(created, textures);
                m_Store.AddTo(created, materialPath);
                m_Store.MarkDirty(created);
            }
            catch
            {
                m_Store.Remove(created);
                throw;
            }
        }
    }
}

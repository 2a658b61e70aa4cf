using System.Collections.Generic;
using MaterialConverter.Octane.Catalogue;
using MaterialConverter.Octane.Graph;

namespace MaterialConverter.Preview
{
    /// <summary>
    /// The converted side of a preview, read from the built graph itself (the builder's output, not the SurfaceDescription
    /// it was built from), so that a pin written wrong, a wrong gamma or a missing node shows as an appearance difference.
    /// The material is the node feeding the graph's Material out linker (else the first material node); Universal and
    /// Standard surface are read pin by pin, any other material type is noted and drawn as a Universal material left at its
    /// defaults.
    /// </summary>
    public static class OctaneGraphAppearance
    {
        public static ConvertedAppearance Read(OctaneGraph graph)
        {
            var notes = new List<string>();
            var pins = new OctanePinReader(notes);
            var material = FindMaterial(graph);
            switch (material?.Type)
            {
                case OctaneNodeTypes.Universal:
                    return OctaneUniversalAppearance.Read(material, pins, notes);
                case OctaneNodeTypes.StandardSurface:
                    return OctaneStandardSurfaceAppearance.Read(material, pins, notes);
                case null:
                    pins.Note("the graph has no material node: drawn as a Universal material at its defaults");
                    break;
                default:
                    pins.Note("the " + OctanePinReader.NameOf(material.Type) + " is not drawn: drawn as a Universal material at its defaults");
                    break;
            }
            return OctaneUniversalAppearance.Read(new OctaneNode(OctaneNodeTypes.Universal, material?.Name ?? graph.Name), pins, notes);
        }

        private static OctaneNode? FindMaterial(OctaneGraph graph)
        {
            foreach (var node in graph.Nodes)
                if (node.Type == OctaneNodeTypes.MaterialOut && node.FindPin("input")?.Source is OctaneNode linked) return linked;
            foreach (var node in graph.Nodes)
                if (OctaneNodeCatalogue.OutputOf(node.Type) == OctanePinType.Material && !OctaneNodeCatalogue.IsOutputLinker(node.Type)) return node;
            return null;
        }
    }
}

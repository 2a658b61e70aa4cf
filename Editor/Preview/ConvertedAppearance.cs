using System.Collections.Generic;
using MaterialConverter.Model.Surface;

namespace MaterialConverter.Preview
{
    /// <summary>
    /// A built Octane material as the converted swatch draws it, read back from the graph's pins by
    /// <see cref="OctaneGraphAppearance"/>: the shader's inputs (every channel set, Octane's defaults from the catalogue),
    /// the BSDF the material node selects, and what the reading could not draw.
    /// </summary>
    public sealed class ConvertedAppearance
    {
        internal ConvertedAppearance(SurfaceDescription surface, PbrShadingModel model, SurfaceInput? diffuseRoughness, List<string> notes)
        {
            Surface = surface;
            Model = model;
            DiffuseRoughness = diffuseRoughness;
            Notes = notes;
        }

        /// <summary>The shader's inputs, in the terms of <see cref="Model"/>: they are the graph's pins, not an interpretation of the source.</summary>
        public SurfaceDescription Surface { get; }
        public PbrShadingModel Model { get; }
        /// <summary>The Oren-Nayar roughness when <see cref="Model"/> draws the diffuse so (Standard surface's <c>diffuseRoughness</c>).</summary>
        public SurfaceInput? DiffuseRoughness { get; }
        /// <summary>Nodes, pins and values of the graph the swatch does not draw, each saying what it drew instead.</summary>
        public IReadOnlyList<string> Notes { get; }
    }
}

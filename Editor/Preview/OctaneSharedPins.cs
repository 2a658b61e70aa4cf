using MaterialConverter.Model.Surface;
using MaterialConverter.Octane.Catalogue;
using MaterialConverter.Octane.Graph;

namespace MaterialConverter.Preview
{
    /// <summary>
    /// The pins Universal and Standard surface read alike: opacity (a Comparison node in it is an alpha cut-out), bump with
    /// its height, normal, displacement, and the emission node.
    /// </summary>
    internal static class OctaneSharedPins
    {
        private const string k_GreaterOrEqual = "Greater or equal (A >= B)";
        private const string k_Greater = "Greater (A > B)";

        public static void Read(OctaneNode material, OctanePinReader pins, SurfaceDescription s)
        {
            Opacity(material, pins, s);
            s.Bump = pins.Bump(material, "bump", "bumpHeight");
            s.Normal = pins.Normal(material, "normal");
            Displacement(material, pins, s);
            // A medium (volume absorption or scattering) and a material layer change the look, and the swatch has neither.
            foreach (var pin in new[] { "medium", "layer" })
                if (pins.Source(material, pin) is OctaneNode linked)
                    pins.Note(OctanePinReader.Where(material, pin) + ": the " + OctanePinReader.NameOf(linked.Type) + " node is not drawn");
        }

        /// <summary>
        /// The Texture emission node's colour and power. Its power is per unit of area only with Surface brightness on (node
        /// description), which is how a swatch can show it; with it off the swatch still draws it so, and says so.
        /// </summary>
        public static OctanePinValue? Emission(OctaneNode material, OctanePinReader pins, out float power)
        {
            power = 0;
            var node = pins.Source(material, "emission");
            if (node == null) return null;
            if (node.Type != OctaneNodeTypes.TextureEmission)
            {
                pins.Unsupported(node, OctanePinReader.Where(material, "emission"));
                return null;
            }
            power = pins.Float(node, "power");
            if (!pins.Bool(node, "surfaceBrightness")) pins.Note(OctanePinReader.Where(node, "surfaceBrightness") + " is off: its power is the whole surface's, drawn as if per unit of area");
            return pins.Texture(node, "efficiency or texture", true);
        }

        /// <summary>
        /// Opacity; a Comparison there that picks white where the input reaches a constant and black elsewhere (its defaults)
        /// is a hard cut at that constant. Any other Comparison is noted and the surface drawn opaque.
        /// </summary>
        private static void Opacity(OctaneNode material, OctanePinReader pins, SurfaceDescription s)
        {
            var source = pins.Source(material, "opacity");
            if (source == null || source.Type != OctaneNodeTypes.Comparison)
            {
                var opacity = pins.Texture(material, "opacity", false);
                if (opacity != null && !opacity.Is(1)) s.Opacity = opacity.ToInput(OctanePinReader.Origin);
                return;
            }
            var input = pins.Texture(source, "texture1", false);
            var cutoff = pins.Texture(source, "texture2", false);
            var operation = pins.EnumLabel(source, "operationType");
            var above = pins.Texture(source, "texture3", false);
            var below = pins.Texture(source, "texture4", false);
            if (input != null && cutoff != null && cutoff.Texture == null && (operation == k_GreaterOrEqual || operation == k_Greater)
                && above != null && above.Is(1) && below != null && below.Is(0))
            {
                s.Opacity = input.ToInput(OctanePinReader.Origin);
                s.OpacityCutoff = cutoff.ConstantOr(0.5f);
                return;
            }
            pins.Note(OctanePinReader.Where(material, "opacity") + ": this Comparison is not an alpha cut-out the swatch draws; drawn opaque");
        }

        /// <summary>Texture or Vertex displacement: read so the swatch can say it does not draw it.</summary>
        private static void Displacement(OctaneNode material, OctanePinReader pins, SurfaceDescription s)
        {
            var node = pins.Source(material, "displacement");
            if (node == null) return;
            if (node.Type != OctaneNodeTypes.TextureDisplacement && node.Type != OctaneNodeTypes.VertexDisplacement)
            {
                pins.Unsupported(node, OctanePinReader.Where(material, "displacement"));
                return;
            }
            var height = pins.Texture(node, "texture", false);
            if (height?.Texture != null)
                s.Displacement = new DisplacementInput(height.Texture, pins.Float(node, "amount"), pins.Float(node, "black_level"), OctanePinReader.Origin);
        }
    }
}

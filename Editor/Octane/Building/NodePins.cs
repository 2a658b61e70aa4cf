using System;
using MaterialConverter.Model;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Source;
using MaterialConverter.Model.Surface;
using MaterialConverter.Octane.Catalogue;
using MaterialConverter.Octane.Graph;

namespace MaterialConverter.Octane.Building
{
    /// <summary>
    /// Writes surface channels into the pins of one node (a material, an emission node): a constant inline, a texture linked, or
    /// constant x texture through a Multiply node. Constants are clamped to the pin's hard range from the catalogue.
    /// </summary>
    internal sealed class NodePins
    {
        private readonly OctaneGraph m_Graph;
        private readonly OctaneNode m_Node;
        private readonly OctaneNodeDefinition? m_Definition;
        private readonly TextureNodes m_Textures;
        private readonly DiagnosticBag m_Diagnostics;
        private readonly OctaneFeatures m_Features;

        public NodePins(OctaneGraph graph, OctaneNode node, TextureNodes textures, DiagnosticBag diagnostics, OctaneFeatures features)
        {
            m_Graph = graph;
            m_Node = node;
            m_Definition = OctaneNodeCatalogue.Find(node.Type);
            m_Textures = textures;
            m_Diagnostics = diagnostics;
            m_Features = features;
        }

        public OctaneNode Target => m_Node;
        public TextureNodes Textures => m_Textures;
        public OctaneFeatures Features => m_Features;
        public DiagnosticBag Diagnostics => m_Diagnostics;

        /// <summary>Whether the target version has the pin <paramref name="pin"/> on this node's type.</summary>
        public bool Has(string pin) => m_Features.HasPin(m_Node.Type, pin);

        /// <summary>Whether the target version has the enum value <paramref name="value"/> of <paramref name="pin"/> on this node's type.</summary>
        public bool Has(string pin, int value) => m_Features.HasValue(m_Node.Type, pin, value);

        /// <summary>Pins of another node of the same graph (an emission or displacement node the material links to).</summary>
        public NodePins For(OctaneNode node) => new NodePins(m_Graph, node, m_Textures, m_Diagnostics, m_Features);

        /// <summary>
        /// A colour texture pin (albedo, coating, sheen, transmission colour, ...). A data texture that names one channel (a
        /// weight packed in a map: glTF clearcoatTexture R, transmissionTexture R) is read as a float image, whose grey value feeds
        /// all three components. A colour (sRGB) map stays a colour image whatever channel it names: MTL -imfchan, for one, only
        /// has a meaning for scalar maps.
        /// </summary>
        public void Color(string pin, SurfaceInput? input, string channel)
        {
            if (input == null) return;
            var weight = input.Texture != null && input.Texture.Channel != TextureChannel.Default && input.Texture.ColorSpace == ColorSpace.Linear;
            var image = input.Texture == null ? null
                : weight ? m_Textures.Scalar(input.Texture, input.Origin, channel)
                : m_Textures.Color(input.Texture, input.Origin, channel);
            var constant = input.Constant == null ? null : ClampAll(pin, ToColor(input.Constant), input.Origin);
            if (image != null && constant != null && input.DecalMask != null)
            {
                var mask = m_Textures.Scalar(input.DecalMask, input.Origin, channel + " decal mask");
                if (mask != null)
                {
                    Decal(pin, image, mask, constant);
                    return;
                }
            }
            Link(pin, image, constant, true);
        }

        /// <summary>A float texture pin (metallic, roughness, opacity, ...); an affine input goes through <see cref="Affine"/>.</summary>
        public void Scalar(string pin, SurfaceInput? input, string channel)
        {
            if (input == null) return;
            if (input.IsAffine)
            {
                Affine(pin, input, channel);
                return;
            }
            var image = input.Texture != null ? m_Textures.Scalar(input.Texture, input.Origin, channel) : null;
            var constant = input.Constant == null ? null : ClampAll(pin, new[] { input.ScalarOr(0) }, input.Origin);
            Link(pin, image, constant, false);
        }

        /// <summary>
        /// Multiplies what <paramref name="pin"/> holds (a value, or the node it links) by a mapped factor's image through a
        /// Multiply node; a factor without a map, or whose map is missing (reported by the texture nodes), changes nothing,
        /// since its constant part is already in the pin.
        /// </summary>
        public void MultiplyByMap(string pin, SurfaceInput factor, string channel)
        {
            if (factor.Texture == null) return;
            var held = m_Node.FindPin(pin);
            if (held == null || held.Source == null) return;
            var image = m_Textures.Scalar(factor.Texture, factor.Origin, channel);
            if (image == null) return;
            var multiply = new OctaneNode(OctaneNodeTypes.Multiply, m_Node.Name + " " + pin + " x " + channel);
            if (held.Inline != null) multiply.SetPin("texture1", held.Inline);
            else multiply.Connect("texture1", held.Target!);
            multiply.Connect("texture2", image);
            m_Graph.Add(multiply);
            m_Node.Connect(pin, multiply);
        }

        /// <summary>
        /// offset + scale x map, exactly: 1 - map is the image's own invert; otherwise a Range node (2021.1) maps the map's 0..1
        /// onto offset..offset + scale; before 2021.1 Multiply and Add (over an Invert texture when the scale is negative:
        /// a + b t = (a + b) + |b| (1 - t)) compute the same. A missing map leaves offset + scale, the value at a white texel,
        /// as every factor is left when its map is missing.
        /// </summary>
        private void Affine(string pin, SurfaceInput input, string channel)
        {
            var scale = input.ScalarOr(1);
            var offset = input.Offset;
            var texture = input.Texture!;
            if (offset == 1 && scale == -1)
            {
                var inverted = texture.With(texture.ColorSpace, texture.Channel);
                inverted.Invert = !texture.Invert;
                Link(pin, m_Textures.Scalar(inverted, input.Origin, channel), null, false);
                return;
            }
            var image = m_Textures.Scalar(texture, input.Origin, channel);
            if (image == null)
            {
                m_Node.SetPin(pin, OctaneValueNodes.Grayscale(ClampAll(pin, new[] { offset + scale }, input.Origin)[0]));
                return;
            }
            var low = ClampAll(pin, new[] { offset }, input.Origin)[0];
            var high = ClampAll(pin, new[] { offset + scale }, input.Origin)[0];
            if (m_Features.HasNode(OctaneNodeTypes.Range))
            {
                var range = new OctaneNode(OctaneNodeTypes.Range, m_Node.Name + " " + pin + " remap");
                range.Connect("input", image);
                range.SetPin("outputMin", OctaneValueNodes.Grayscale(low));
                range.SetPin("outputMax", OctaneValueNodes.Grayscale(high));
                m_Graph.Add(range);
                m_Node.Connect(pin, range);
                return;
            }
            var source = image;
            if (high < low)
            {
                var invert = new OctaneNode(OctaneNodeTypes.Invert, m_Node.Name + " " + pin + " (1 - map)");
                invert.Connect("texture", image);
                m_Graph.Add(invert);
                source = invert;
            }
            var multiply = new OctaneNode(OctaneNodeTypes.Multiply, m_Node.Name + " " + pin + " scale");
            multiply.Connect("texture1", source);
            multiply.SetPin("texture2", OctaneValueNodes.Grayscale(Math.Abs(high - low)));
            m_Graph.Add(multiply);
            var add = new OctaneNode(OctaneNodeTypes.Add, m_Node.Name + " " + pin + " remap");
            add.Connect("texture1", multiply);
            add.SetPin("texture2", OctaneValueNodes.Grayscale(Math.Min(low, high)));
            m_Graph.Add(add);
            m_Node.Connect(pin, add);
            m_Features.Substituted(Severity.Info, input.Origin.Location, "Range texture (it came with 2021.1)",
                "wrote the " + channel + " remap " + OctaneText.Format(low) + ".." + OctaneText.Format(high) + " with "
                + (high < low ? "Invert, " : "") + "Multiply and Add nodes, which compute the same");
        }

        /// <summary>
        /// A float texture pin cut at <paramref name="cutoff"/>: 1 where the input reaches it, else 0 (an alpha cut-out, glTF
        /// MASK, Unity's clip). A textured input goes through a Comparison node (A &gt;= B selects texture3, default white,
        /// else texture4, default black); a constant is cut here. Before 2021.1 the Comparison has no operation: it picks
        /// texture3 where A &lt; B and texture4 where A &gt;= B (OctaneBlender 21.15 node_oct_texture_compare.c), so the two
        /// values are swapped, which cuts at the same threshold.
        /// </summary>
        public void Threshold(string pin, SurfaceInput? input, float cutoff, string channel)
        {
            if (input == null) return;
            var image = input.Texture != null ? m_Textures.Scalar(input.Texture, input.Origin, channel) : null;
            var constant = input.Constant == null ? null : ClampAll(pin, new[] { input.ScalarOr(0) }, input.Origin);
            if (image == null)
            {
                if (constant != null) m_Node.SetPin(pin, OctaneValueNodes.Grayscale(constant[0] >= cutoff ? 1 : 0));
                return;
            }
            var compare = new OctaneNode(OctaneNodeTypes.Comparison, m_Node.Name + " " + pin + " cut-out");
            compare.Connect("texture1", Source(pin, image, constant, false));
            compare.SetPin("texture2", OctaneValueNodes.Grayscale(cutoff));
            if (m_Features.HasValue(OctaneNodeTypes.Comparison, "operationType", k_GreaterOrEqual))
                compare.SetPin("operationType", OctaneValueNodes.Enum(k_GreaterOrEqual));
            else
            {
                compare.SetPin("texture3", OctaneValueNodes.Grayscale(0));
                compare.SetPin("texture4", OctaneValueNodes.Grayscale(1));
                m_Features.Substituted(Severity.Info, input.Origin.Location, "Comparison operation (operationType came with 2021.1)",
                    "cut the " + channel + " with the Comparison's fixed A < B test: texture3 = 0 below the cut-off, texture4 = 1 from it on");
            }
            m_Graph.Add(compare);
            m_Node.Connect(pin, compare);
        }

        /// <summary>Comparison's "Greater or equal (A &gt;= B)" operation.</summary>
        private const int k_GreaterOrEqual = 5;

        /// <summary>A PT_FLOAT pin, which takes constants only.</summary>
        public void Constant(string pin, SurfaceInput? input, string channel)
        {
            if (input == null) return;
            if (input.Texture != null)
                m_Diagnostics.Add(Severity.Lost, OctaneBuildCodes.TextureOnConstantPin, input.Origin.Location,
                    "Octane's '" + pin + "' pin takes a constant, but the " + channel + " is textured ('" + input.Texture.Path + "').",
                    input.Constant != null ? "used the constant part only" : "used the pin's default");
            if (input.Constant == null) return;
            Constant(pin, input.ScalarOr(0), input.Origin);
        }

        public void Constant(string pin, float value, ValueOrigin origin)
        {
            var clamped = ClampAll(pin, new[] { value }, origin);
            m_Node.SetPin(pin, OctaneValueNodes.Float(clamped[0]));
        }

        public void Enum(string pin, int value) => m_Node.SetPin(pin, OctaneValueNodes.Enum(value));

        public void Bool(string pin, bool value) => m_Node.SetPin(pin, OctaneValueNodes.Bool(value));

        /// <summary>Links an already built node (normal map, emission, displacement) to a pin.</summary>
        public void Node(string pin, OctaneNode? node)
        {
            if (node != null) m_Node.Connect(pin, node);
        }

        public void Add(OctaneNode node) => m_Graph.Add(node);

        /// <summary>Reports a channel the target cannot hold.</summary>
        public void NoPin(string channel, SurfaceInput? input, string targetName, string hint)
        {
            if (input == null) return;
            m_Diagnostics.Add(Severity.Lost, OctaneBuildCodes.NoPinForChannel, input.Origin.Location,
                targetName + " has no pin for " + channel + " (" + input + ").", hint);
        }

        private void Link(string pin, OctaneNode? image, float[]? constant, bool color)
        {
            if (image == null)
            {
                if (constant != null) m_Node.SetPin(pin, ValueNode(constant, color));
                return;
            }
            m_Node.Connect(pin, Source(pin, image, constant, color));
        }

        /// <summary>The image itself, or constant x image through a Multiply node (added to the graph).</summary>
        private OctaneNode Source(string pin, OctaneNode image, float[]? constant, bool color)
        {
            if (constant == null || ValueMath.IsOne(constant)) return image;
            var multiply = new OctaneNode(OctaneNodeTypes.Multiply, m_Node.Name + " " + pin);
            multiply.Connect("texture1", image);
            multiply.SetPin("texture2", ValueNode(constant, color));
            m_Graph.Add(multiply);
            return multiply;
        }

        /// <summary>Mix texture (38): amount 1 selects texture1 (reference §5, Mix amount), so the mask lays the image over the constant.</summary>
        private void Decal(string pin, OctaneNode image, OctaneNode mask, float[] constant)
        {
            var mix = new OctaneNode(OctaneNodeTypes.MixTexture, m_Node.Name + " " + pin + " decal");
            mix.Connect("amount", mask);
            mix.Connect("texture1", image);
            mix.SetPin("texture2", ValueNode(constant, true));
            m_Graph.Add(mix);
            m_Node.Connect(pin, mix);
        }

        private static OctaneNode ValueNode(float[] constant, bool color)
            => color ? OctaneValueNodes.Rgb(constant[0], constant[1], constant[2]) : OctaneValueNodes.Grayscale(constant[0]);

        private static float[] ToColor(float[] constant)
            => constant.Length >= 3 ? new[] { constant[0], constant[1], constant[2] } : new[] { constant[0], constant[0], constant[0] };

        private float[] ClampAll(string pin, float[] values, ValueOrigin origin)
        {
            var definition = m_Definition?.FindPin(pin);
            var min = definition?.Min;
            var max = definition?.Max;
            var result = (float[])values.Clone();
            var changed = false;
            for (var i = 0; i < result.Length; i++)
            {
                var v = result[i];
                if (float.IsNaN(v)) { result[i] = (float)(min ?? 0); changed = true; continue; }
                if (min.HasValue && v < min.Value) { result[i] = (float)min.Value; changed = true; }
                if (max.HasValue && v > max.Value) { result[i] = (float)max.Value; changed = true; }
            }
            if (changed)
                m_Diagnostics.Add(Severity.Approximated, OctaneBuildCodes.ValueClamped, origin.Location,
                    "The value " + OctaneText.Format(values) + " for '" + pin + "' (from " + origin.Source + ") is outside Octane's range "
                    + (min.HasValue ? min.Value.ToString(System.Globalization.CultureInfo.InvariantCulture) : "-inf") + ".."
                    + (max.HasValue ? max.Value.ToString(System.Globalization.CultureInfo.InvariantCulture) : "inf") + ".",
                    "clamped to " + OctaneText.Format(result));
            return result;
        }
    }
}

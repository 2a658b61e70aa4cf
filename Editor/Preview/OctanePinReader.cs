using System;
using System.Collections.Generic;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Source;
using MaterialConverter.Model.Surface;
using MaterialConverter.Octane.Building;
using MaterialConverter.Octane.Catalogue;
using MaterialConverter.Octane.Graph;

namespace MaterialConverter.Preview
{
    /// <summary>
    /// Reads the pins of a built Octane graph back into values the swatch shader draws. What a pin holds when nothing is
    /// in it, its range and what its enum values mean come from <see cref="OctaneNodeCatalogue"/>, never from the builder,
    /// so a builder that writes the wrong pin, value or node shows up in the picture. The texture nodes it follows are the
    /// ones a material graph needs (images with gamma, invert, power, transform, projection and border modes; Multiply, Mix,
    /// Invert, Channel picker and inverter); any other node, or a combination the shader cannot draw, is noted and the
    /// pin's default drawn instead, never guessed.
    /// </summary>
    internal sealed class OctanePinReader
    {
        /// <summary>Deeper chains than any material graph needs are cut, so a linked cycle in a file read from disk ends.</summary>
        private const int k_MaxDepth = 24;

        /// <summary>Where every value read back comes from.</summary>
        public static readonly ValueOrigin Origin = new ValueOrigin("Octane graph", SourceLocation.None);

        private readonly List<string> m_Notes;
        private int m_Depth;

        public OctanePinReader(List<string> notes)
        {
            m_Notes = notes;
        }

        /// <summary>The catalogue's default of a pin as numbers (enum and bool defaults too), or null for a link pin or an unknown one.</summary>
        public static float[]? DefaultOf(int nodeType, string pin)
        {
            var text = OctaneNodeCatalogue.FindPin(nodeType, pin)?.DefaultText;
            return text != null && OctaneText.TryParseFloats(text, out var values) && values.Length > 0 ? values : null;
        }

        /// <summary>Records, once, something of the graph the swatch does not draw as Octane would.</summary>
        public void Note(string note)
        {
            if (!m_Notes.Contains(note)) m_Notes.Add(note);
        }

        /// <summary>The node linked (or inline) in <paramref name="pin"/>, or null when it is empty.</summary>
        public OctaneNode? Source(OctaneNode node, string pin)
        {
            Definition(node, pin);
            return node.FindPin(pin)?.Source;
        }

        /// <summary>A PT_FLOAT pin (or one component of a vector pin): its Float value, else the catalogue default, kept in the catalogue's range.</summary>
        public float Float(OctaneNode node, string pin, int component = 0)
        {
            var definition = Definition(node, pin);
            var values = Numbers(node, pin, definition);
            var value = values != null && values.Length > component ? values[component] : 0;
            return Clamp(value, definition);
        }

        /// <summary>A vector PT_FLOAT pin (scale, translation) with <paramref name="count"/> components.</summary>
        public float[] Floats(OctaneNode node, string pin, int count)
        {
            var definition = Definition(node, pin);
            var values = Numbers(node, pin, definition) ?? new float[0];
            var result = new float[count];
            for (var i = 0; i < count; i++) result[i] = Clamp(i < values.Length ? values[i] : 0, definition);
            return result;
        }

        public bool Bool(OctaneNode node, string pin)
        {
            var values = Numbers(node, pin, Definition(node, pin));
            return values != null && values.Length > 0 && values[0] != 0;
        }

        public int Int(OctaneNode node, string pin) => (int)Math.Round(Float(node, pin));

        /// <summary>The catalogue's label of an enum pin's value ("GGX (energy preserving)"), or null (noted) when the catalogue lists no such value.</summary>
        public string? EnumLabel(OctaneNode node, string pin)
        {
            var definition = Definition(node, pin);
            var values = Numbers(node, pin, definition);
            if (definition == null || values == null || values.Length == 0) return null;
            var value = (int)Math.Round(values[0]);
            foreach (var item in definition.EnumValues)
                if (item.Value == value) return item.Label;
            Note(Where(node, pin) + ": value " + value + " is not one the node definition lists; its default drawn");
            return null;
        }

        /// <summary>
        /// A texture pin as the shader draws it: the linked or inline node evaluated, or the catalogue default when the pin is
        /// empty or holds what the shader cannot draw (noted). Null for an empty link-only pin, which has no default.
        /// </summary>
        public OctanePinValue? Texture(OctaneNode node, string pin, bool color)
        {
            var definition = Definition(node, pin);
            var source = node.FindPin(pin)?.Source;
            if (source != null)
            {
                var value = Evaluate(source, color, Where(node, pin));
                if (value != null) return value.Texture == null ? OctanePinValue.Of(ClampAll(value.Constant!, definition)) : value;
            }
            var fallback = definition?.DefaultText != null && OctaneText.TryParseFloats(definition.DefaultText, out var numbers) && numbers.Length > 0 ? numbers : null;
            return fallback == null ? null : OctanePinValue.Of(fallback);
        }

        /// <summary>
        /// A tangent-space normal map: an image, or a Channel inverter over one (its green flip is the DirectX convention). The
        /// image's power is the strength: OTOY's own converter writes a normal map's strength there (octane-conventions.md).
        /// </summary>
        public NormalMapInput? Normal(OctaneNode node, string pin)
        {
            var source = Source(node, pin);
            if (source == null) return null;
            var convention = NormalConvention.OpenGl;
            if (source.Type == OctaneNodeTypes.ChannelInverter)
            {
                if (Bool(source, "invert") || Bool(source, "invert2")) Note(Where(node, pin) + ": red or blue inverted on the normal map is not drawn");
                if (Bool(source, "invert1")) convention = NormalConvention.DirectX;
                source = Source(source, "texture");
                if (source == null) return null;
            }
            if (!IsImage(source.Type))
            {
                Unsupported(source, Where(node, pin));
                return null;
            }
            var value = Image(source, true, Where(node, pin));
            return value == null ? null : new NormalMapInput(value.Texture!, value.Factor, convention, Origin);
        }

        /// <summary>A bump map (linked image) and the height a value of 1 stands for (<paramref name="heightPin"/>), scaled by any constant on the way.</summary>
        public BumpInput? Bump(OctaneNode node, string pin, string heightPin)
        {
            var source = Source(node, pin);
            if (source == null) return null;
            var value = Evaluate(source, false, Where(node, pin));
            if (value == null || value.Texture == null) return null;
            if (value.Mask != null)
            {
                Note(Where(node, pin) + ": a masked bump map is not drawn");
                return null;
            }
            return new BumpInput(value.Texture, Float(node, heightPin) * value.Factor, Origin);
        }

        /// <summary>What a node outputs, or null (noted) when it is not a texture the shader can draw.</summary>
        private OctanePinValue? Evaluate(OctaneNode node, bool color, string where)
        {
            if (m_Depth >= k_MaxDepth)
            {
                Note(where + ": the texture chain is deeper than " + k_MaxDepth + " nodes (a cycle?); the pin's default drawn");
                return null;
            }
            m_Depth++;
            try
            {
                return EvaluateNode(node, color, where);
            }
            finally
            {
                m_Depth--;
            }
        }

        private OctanePinValue? EvaluateNode(OctaneNode node, bool color, string where)
        {
            switch (node.Type)
            {
                case OctaneNodeTypes.RgbColor:
                case OctaneNodeTypes.GrayscaleColor:
                case OctaneNodeTypes.FloatValue:
                    var constant = Value(node);
                    if (constant == null) return null;
                    return OctanePinValue.Of(node.Type == OctaneNodeTypes.RgbColor && constant.Length >= 3 ? new[] { constant[0], constant[1], constant[2] } : new[] { constant[0] });
                case OctaneNodeTypes.RgbImage:
                case OctaneNodeTypes.GrayscaleImage:
                case OctaneNodeTypes.AlphaImage:
                    return Image(node, color, where);
                case OctaneNodeTypes.Multiply:
                    return Multiply(node, color, where);
                case OctaneNodeTypes.MixTexture:
                    return Mix(node, color, where);
                case OctaneNodeTypes.ChannelPicker:
                    return Pick(node, where);
                case OctaneNodeTypes.Invert:
                    return Inverted(Linked(node, "texture", color, where), node, where);
                case OctaneNodeTypes.ChannelInverter:
                    var all = Bool(node, "invert") && Bool(node, "invert1") && Bool(node, "invert2");
                    var none = !Bool(node, "invert") && !Bool(node, "invert1") && !Bool(node, "invert2");
                    if (!all && !none) break;
                    var input = Linked(node, "texture", color, where);
                    return none ? input : Inverted(input, node, where);
            }
            Unsupported(node, where);
            return null;
        }

        private OctanePinValue? Linked(OctaneNode node, string pin, bool color, string where)
        {
            var source = node.FindPin(pin)?.Source;
            if (source != null) return Evaluate(source, color, where);
            Note(where + ": " + NameOf(node.Type) + " has nothing in '" + pin + "'; the pin's default drawn");
            return null;
        }

        /// <summary>An image node: file, gamma (decoded as sRGB at 2.2, linearly at 1), invert, transform, UV set, border modes, and power as a factor.</summary>
        private OctanePinValue? Image(OctaneNode node, bool color, string where)
        {
            var file = node.FindAttribute("filename")?.Text;
            if (string.IsNullOrEmpty(file))
            {
                Note(where + ": the " + NameOf(node.Type) + " has no file; the pin's default drawn");
                return null;
            }
            var reference = new TextureReference(file!, ColorSpaceOf(node, where), ChannelOf(node.Type, color, where))
            {
                Invert = Bool(node, "invert"),
                Transform = Transform(node, where),
                UvSet = UvSet(node, where),
                WrapU = Wrap(node, "borderModeU", where),
                WrapV = Wrap(node, "borderModeV", where),
                PathAsWritten = file,
            };
            if (Source(node, "colorSpace") != null) Note(where + ": the image's OCIO colour space is not drawn; its legacy gamma is");
            if (reference.Invert && !Bool(node, "linearSpaceInvert")) Note(where + ": inverting before linearisation is drawn after it");
            var power = Texture(node, "power", false);
            if (power != null && power.Texture != null) Note(where + ": a textured image power is not drawn");
            var factor = power == null || power.Texture != null ? 1 : power.ConstantOr(1);
            return new OctanePinValue(factor == 1 ? null : new[] { factor }, reference);
        }

        /// <summary>Legacy gamma 2.2 is drawn as sRGB decoding (the two differ by under 1 % of a byte), 1 as linear; other gammas as the nearer, noted.</summary>
        private ColorSpace ColorSpaceOf(OctaneNode image, string where)
        {
            var gamma = Float(image, "gamma");
            var srgb = Math.Abs(gamma - 2.2f) <= Math.Abs(gamma - 1f);
            if (Math.Abs(gamma - 2.2f) > 0.01f && Math.Abs(gamma - 1f) > 0.01f)
                Note(where + ": image gamma " + OctaneText.Format(gamma) + " drawn as " + (srgb ? "sRGB (2.2)" : "linear (1)"));
            return srgb ? ColorSpace.Srgb : ColorSpace.Linear;
        }

        /// <summary>
        /// Alpha image reads alpha; Grayscale image and an RGB image in a float pin the mean of RGB (what the swatch's scalar
        /// lookups take as a greyscale node's value); a Grayscale image in a colour pin is drawn by its luminance, noted.
        /// </summary>
        private TextureChannel ChannelOf(int type, bool color, string where)
        {
            if (type == OctaneNodeTypes.AlphaImage) return TextureChannel.Alpha;
            if (type != OctaneNodeTypes.GrayscaleImage || !color) return TextureChannel.Default;
            Note(where + ": a Grayscale image in a colour pin is drawn by its luminance");
            return TextureChannel.Luminance;
        }

        /// <summary>
        /// The image's UV transform as the lookup the swatch samples with. Octane's Transform nodes place the texture
        /// (Documentation~/octane.md, "UV transform"): M = T R S, and a surface point p samples the image at M⁻¹ p, so the
        /// lookup is the placement's inverse. The UV tiling and offset node (465) holds a tiling, read as it is.
        /// </summary>
        private UvTransform Transform(OctaneNode image, string where)
        {
            var node = Source(image, "transform");
            if (node == null) return UvTransform.Identity;
            float[] scale, rotation, translation;
            switch (node.Type)
            {
                case OctaneNodeTypes.TransformValue:
                    scale = Attribute(node, "scale");
                    rotation = Attribute(node, "rotation");
                    translation = Attribute(node, "translation");
                    break;
                case OctaneNodeTypes.Transform2D:
                    scale = Floats(node, "scale", 2);
                    rotation = new[] { 0, 0, Float(node, "rotation") };
                    translation = Floats(node, "translation", 2);
                    break;
                case OctaneNodeTypes.Transform3D:
                    scale = Floats(node, "scale", 3);
                    rotation = Floats(node, "rotation", 3);
                    translation = Floats(node, "translation", 3);
                    break;
                case OctaneNodeTypes.UvTilingOffset:
                    var tiling = Floats(node, "uvTiling", 2);
                    var offset = Floats(node, "uvOffset", 2);
                    return new UvTransform(tiling[0], tiling[1], offset[0], offset[1], 0);
                default:
                    Unsupported(node, where);
                    return UvTransform.Identity;
            }
            if (rotation.Length < 3 || scale.Length < 2 || translation.Length < 2)
            {
                Note(where + ": the image transform is incomplete; drawn untransformed");
                return UvTransform.Identity;
            }
            if (rotation[0] != 0 || rotation[1] != 0) Note(where + ": a rotation out of the UV plane is not drawn");
            return LookupOf(scale[0], scale[1], rotation[2], translation[0], translation[1], where);
        }

        /// <summary>The placement's lookup (<see cref="UvPlacement.LookupOf"/>); the shear Octane renders where it is not exact is noted, not drawn.</summary>
        private UvTransform LookupOf(float scaleU, float scaleV, float rotationDegrees, float translateU, float translateV, string where)
        {
            var lookup = UvPlacement.LookupOf(scaleU, scaleV, rotationDegrees, translateU, translateV, out var exact);
            if (!exact) Note(where + ": a rotated placement with unequal scales shears in Octane; drawn without the shear");
            return lookup;
        }

        /// <summary>Mesh UV projection's 1-based UV set as the 0-based set the swatch notes; any other projection is noted and drawn as UV set 1.</summary>
        private int UvSet(OctaneNode image, string where)
        {
            var node = Source(image, "projection");
            if (node == null) return 0;
            if (node.Type == OctaneNodeTypes.MeshUvProjection) return Math.Max(0, Int(node, "uvSet") - 1);
            Unsupported(node, where);
            return 0;
        }

        private TextureWrap Wrap(OctaneNode image, string pin, string where)
        {
            switch (EnumLabel(image, pin))
            {
                case "Mirror": return TextureWrap.Mirror;
                case "Clamp value": return TextureWrap.Clamp;
                case "Black color":
                case "White color":
                    Note(where + ": border mode '" + EnumLabel(image, pin) + "' drawn as clamp");
                    return TextureWrap.Clamp;
                default: return TextureWrap.Repeat;
            }
        }

        /// <summary>texture1 x texture2 (texture2 white when empty); an image times an image has no single-image form.</summary>
        private OctanePinValue? Multiply(OctaneNode node, bool color, string where)
        {
            var a = Linked(node, "texture1", color, where);
            var b = Texture(node, "texture2", color);
            if (a == null || b == null) return null;
            var product = OctanePinValue.Product(a, b);
            if (product == null) Note(where + ": a Multiply of two images is not drawn; the pin's default drawn");
            return product;
        }

        /// <summary>Mix texture: amount 1 selects texture1 (octane-reference.md §5). A linked amount over an image and a constant is a decal.</summary>
        private OctanePinValue? Mix(OctaneNode node, bool color, string where)
        {
            var amount = Texture(node, "amount", false);
            if (amount != null && amount.Is(1)) return Linked(node, "texture1", color, where);
            if (amount != null && amount.Is(0)) return Linked(node, "texture2", color, where);
            var first = Linked(node, "texture1", color, where);
            var second = Linked(node, "texture2", color, where);
            if (amount == null || first == null || second == null) return null;
            if (amount.Texture == null && first.Texture == null && second.Texture == null)
            {
                var k = amount.ConstantOr(0.5f);
                var a = first.Constant!;
                var b = second.Constant!;
                var length = Math.Max(a.Length, b.Length);
                var mixed = new float[length];
                for (var i = 0; i < length; i++) mixed[i] = a[Math.Min(i, a.Length - 1)] * k + b[Math.Min(i, b.Length - 1)] * (1 - k);
                return OctanePinValue.Of(mixed);
            }
            if (amount.Texture != null && amount.Constant == null && amount.Mask == null && first.Texture != null && first.Constant == null && first.Mask == null && second.Texture == null)
                return new OctanePinValue(second.Constant, first.Texture, amount.Texture);
            Note(where + ": this Mix texture has no form the swatch draws; the pin's default drawn");
            return null;
        }

        /// <summary>Channel picker: one channel (the catalogue's labels "1", "2", "3") of an image, in the image's own colour space.</summary>
        private OctanePinValue? Pick(OctaneNode node, string where)
        {
            var input = Linked(node, "texture", true, where);
            if (input == null) return null;
            var channel = EnumLabel(node, "colorChannel") switch
            {
                "1" => TextureChannel.Red,
                "2" => TextureChannel.Green,
                "3" => TextureChannel.Blue,
                _ => (TextureChannel?)null,
            };
            if (input.Texture == null || input.Mask != null || input.Texture.Channel != TextureChannel.Default || channel == null)
            {
                Note(where + ": this Channel picker has no form the swatch draws; the pin's default drawn");
                return null;
            }
            if (EnumLabel(node, "colorSpaceConversion") != DefaultLabel(node.Type, "colorSpaceConversion"))
                Note(where + ": the Channel picker's colour space conversion is not drawn");
            var picked = input.Texture.With(input.Texture.ColorSpace, channel.Value);
            return new OctanePinValue(input.Constant, picked);
        }

        /// <summary>1 - value: a constant inverted, an image's invert flag toggled; constant x image has no inverted single-image form.</summary>
        private OctanePinValue? Inverted(OctanePinValue? input, OctaneNode node, string where)
        {
            if (input == null) return null;
            if (input.Texture == null) return OctanePinValue.Of(Array.ConvertAll(input.Constant!, c => 1 - c));
            if (input.Constant == null && input.Mask == null)
            {
                var flipped = input.Texture.With(input.Texture.ColorSpace, input.Texture.Channel);
                flipped.Invert = !input.Texture.Invert;
                return new OctanePinValue(null, flipped);
            }
            Note(where + ": the " + NameOf(node.Type) + " over a scaled image is not drawn; the pin's default drawn");
            return null;
        }

        /// <summary>Notes a node the swatch does not draw, where it was found.</summary>
        public void Unsupported(OctaneNode node, string where)
            => Note(where + ": the " + NameOf(node.Type) + " node is not drawn; the pin's default drawn");

        private static bool IsImage(int type) => type == OctaneNodeTypes.RgbImage || type == OctaneNodeTypes.GrayscaleImage || type == OctaneNodeTypes.AlphaImage;

        private OctanePinDefinition? Definition(OctaneNode node, string pin)
        {
            var definition = OctaneNodeCatalogue.FindPin(node.Type, pin);
            if (definition == null) Note(NameOf(node.Type) + " has no pin '" + pin + "' in the node definitions; it is not drawn");
            return definition;
        }

        /// <summary>The numbers a value pin holds (its inline or linked value node's <c>value</c>), else the catalogue default.</summary>
        private float[]? Numbers(OctaneNode node, string pin, OctanePinDefinition? definition)
        {
            var source = node.FindPin(pin)?.Source;
            if (source != null)
            {
                var value = Value(source);
                if (value != null) return value;
                if (!IsValueNode(source.Type)) Unsupported(source, Where(node, pin));
            }
            return definition?.DefaultText != null && OctaneText.TryParseFloats(definition.DefaultText, out var numbers) ? numbers : null;
        }

        /// <summary>A value node's numbers (its <c>value</c> attribute, else the catalogue's), or null when it is no value node or they are not finite numbers.</summary>
        private float[]? Value(OctaneNode node)
        {
            if (!IsValueNode(node.Type)) return null;
            var text = node.FindAttribute("value")?.Text ?? OctaneNodeCatalogue.FindAttribute(node.Type, "value")?.DefaultText;
            if (text != null && OctaneText.TryParseFloats(text, out var values) && values.Length > 0 && Array.TrueForAll(values, IsFinite)) return values;
            Note("a " + NameOf(node.Type) + " holds '" + text + "', not finite numbers; the pin's default drawn");
            return null;
        }

        private static bool IsValueNode(int type)
            => type == OctaneNodeTypes.RgbColor || type == OctaneNodeTypes.GrayscaleColor || type == OctaneNodeTypes.FloatValue
            || type == OctaneNodeTypes.IntValue || type == OctaneNodeTypes.BoolValue || type == OctaneNodeTypes.EnumValue;

        /// <summary>An attribute of a Transform value as numbers, else the catalogue's default for it.</summary>
        private static float[] Attribute(OctaneNode node, string name)
        {
            var text = node.FindAttribute(name)?.Text ?? OctaneNodeCatalogue.FindAttribute(node.Type, name)?.DefaultText;
            return text != null && OctaneText.TryParseFloats(text, out var values) && Array.TrueForAll(values, IsFinite) ? values : new float[0];
        }

        private static string? DefaultLabel(int type, string pin)
        {
            var definition = OctaneNodeCatalogue.FindPin(type, pin);
            var value = DefaultOf(type, pin);
            if (definition == null || value == null) return null;
            foreach (var item in definition.EnumValues)
                if (item.Value == (int)value[0]) return item.Label;
            return null;
        }

        private static float Clamp(float value, OctanePinDefinition? definition)
        {
            if (definition?.Min is double min && value < min) return (float)min;
            if (definition?.Max is double max && value > max) return (float)max;
            return value;
        }

        private static float[] ClampAll(float[] values, OctanePinDefinition? definition) => Array.ConvertAll(values, v => Clamp(v, definition));

        private static bool IsFinite(float v) => !float.IsNaN(v) && !float.IsInfinity(v);

        public static string NameOf(int type) => OctaneNodeCatalogue.Find(type)?.Name ?? "node type " + type;

        public static string Where(OctaneNode node, string pin) => NameOf(node.Type) + " '" + pin + "'";
    }
}

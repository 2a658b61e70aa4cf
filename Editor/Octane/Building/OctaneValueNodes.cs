
using MaterialConverter.Octane.Catalogue;
using MaterialConverter.Octane.Graph;

namespace MaterialConverter.Octane.Building
{
    /// <summary>The inline value nodes Octane writes inside pins for plain values (octane-reference.md §1.4).</summary>
    internal static class OctaneValueNodes
    {
        /// <summary>Grayscale color (31): a float value in a texture pin.</summary>
        public static OctaneNode Grayscale(float value) => WithValue(OctaneNodeTypes.GrayscaleColor, OctaneAttribute.Float("value", value));

        /// <summary>RGB color (33): a colour in a texture pin, linear.</summary>
        public static OctaneNode Rgb(float r, float g, float b) => WithValue(OctaneNodeTypes.RgbColor, OctaneAttribute.Float3("value", r, g, b));

        /// <summary>Float value (6) for PT_FLOAT pins: always three components, unused ones 0.</summary>
        public static OctaneNode Float(float x, float y = 0, float z = 0) => WithValue(OctaneNodeTypes.FloatValue, OctaneAttribute.Float3("value", x, y, z));

        /// <summary>Int value (9) for PT_INT pins: AT_INT3 padded with 0.</summary>
        public static OctaneNode Int(int value) => WithValue(OctaneNodeTypes.IntValue, OctaneAttribute.Int3("value", value));

        public static OctaneNode Bool(bool value) => WithValue(OctaneNodeTypes.BoolValue, OctaneAttribute.Bool("value", value));

        public static OctaneNode Enum(int value) => WithValue(OctaneNodeTypes.EnumValue, OctaneAttribute.Int("value", value));

        /// <summary>Transform value (67) as Octane writes it inline: rotation order YXZ (2), rotation in degrees (a placement: see UvPlacement).</summary>
        public static OctaneNode Transform(float scaleX, float scaleY, float rotationZDegrees, float translateX, float translateY)
        {
            var node = new OctaneNode(OctaneNodeTypes.TransformValue);
            node.Attributes.Add(OctaneAttribute.Int("rotationOrder", 2));
            node.Attributes.Add(OctaneAttribute.Float3("rotation", 0, 0, rotationZDegrees));
            node.Attributes.Add(OctaneAttribute.Float3("scale", scaleX, scaleY, 1));
            node.Attributes.Add(OctaneAttribute.Float3("translation", translateX, translateY, 0));
            return node;
        }

        /// <summary>Mesh UV projection (78) for a 1-based Octane UV set, with a <c>compatibilityVersion</c> when the target writes one.</summary>
        public static OctaneNode MeshUvProjection(int uvSet, int? compatibilityVersion)
        {
            var node = new OctaneNode(OctaneNodeTypes.MeshUvProjection);
            if (compatibilityVersion.HasValue) node.Attributes.Add(OctaneAttribute.Int("compatibilityVersion", compatibilityVersion.Value));
            node.SetPin("uvSet", Int(uvSet));
            return node;
        }

        private static OctaneNode WithValue(int type, OctaneAttribute value)
        {
            var node = new OctaneNode(type);
            node.Attributes.Add(value);
            return node;
        }
    }
}

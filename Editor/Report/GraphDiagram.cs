using System;
using System.Collections.Generic;
using System.Text;
using MaterialConverter.Octane.Catalogue;
using MaterialConverter.Octane.Graph;

namespace MaterialConverter.Report
{
    /// <summary>
    /// An Octane material graph drawn as an SVG node diagram, flowing left to right into the Material out node: one box
    /// per top-level node (type, name, image file), one row per pin with its inline value or a socket, and a curve for
    /// every link. Columns are the longest path to the output, rows follow the order of the pins they feed, so the
    /// diagram reads like Octane's node editor. Deterministic: the same graph gives the same text.
    /// </summary>
    internal static class GraphDiagram
    {
        private const int k_NodeWidth = 230;
        private const int k_ColumnGap = 70;
        private const int k_HeaderHeight = 34;
        private const int k_RowHeight = 17;
        private const int k_NodeGap = 18;
        private const int k_Margin = 12;

        public static string ToSvg(OctaneGraph graph)
        {
            var nodes = new List<OctaneNode>(graph.Nodes);
            var column = Columns(nodes);
            var maxColumn = 0;
            foreach (var node in nodes) maxColumn = Math.Max(maxColumn, column[node]);

            // Rows: a node sits in its column in the order of the first pin it feeds, output side first.
            var boxes = new Dictionary<OctaneNode, Box>();
            var columnHeights = new int[maxColumn + 1];
            for (var c = 0; c <= maxColumn; c++)
            {
                var members = new List<OctaneNode>();
                foreach (var node in nodes) if (column[node] == c) members.Add(node);
                members.Sort((a, b) => OrderKey(a, nodes, boxes).CompareTo(OrderKey(b, nodes, boxes)));
                var y = k_Margin;
                foreach (var node in members)
                {
                    var box = new Box(node, k_Margin + (maxColumn - c) * (k_NodeWidth + k_ColumnGap), y);
                    boxes[node] = box;
                    y += box.Height + k_NodeGap;
                }
                columnHeights[c] = y;
            }
            var width = k_Margin * 2 + (maxColumn + 1) * k_NodeWidth + maxColumn * k_ColumnGap;
            var height = k_Margin;
            foreach (var h in columnHeights) height = Math.Max(height, h);

            var svg = new StringBuilder();
            svg.Append("<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"graph\" role=\"img\" width=\"").Append(width).Append("\" height=\"").Append(height)
                .Append("\" viewBox=\"0 0 ").Append(width).Append(' ').Append(height).Append("\" aria-label=\"Octane node graph of ")
                .Append(HtmlText.Escape(graph.Name)).Append("\">");
            foreach (var node in nodes)
            {
                var box = boxes[node];
                for (var i = 0; i < node.Pins.Count; i++)
                {
                    var target = node.Pins[i].Target;
                    if (target == null || !boxes.TryGetValue(target, out var from)) continue;
                    double x1 = from.X + k_NodeWidth, y1 = from.Y + k_HeaderHeight / 2.0, x2 = box.X, y2 = box.PinY(i);
                    var bend = Math.Max(30, (x2 - x1) / 2);
                    svg.Append("<path class=\"link\" data-from=\"").Append(HtmlText.Escape(Title(target))).Append("\" data-to=\"")
                        .Append(HtmlText.Escape(node.Pins[i].Name)).Append("\" d=\"M").Append(N(x1)).Append(',').Append(N(y1))
                        .Append(" C").Append(N(x1 + bend)).Append(',').Append(N(y1)).Append(' ').Append(N(x2 - bend)).Append(',').Append(N(y2))
                        .Append(' ').Append(N(x2)).Append(',').Append(N(y2)).Append("\"/>");
                }
            }
            foreach (var node in nodes) boxes[node].Write(svg);
            svg.Append("</svg>");
            return svg.ToString();
        }

        /// <summary>Column 0 is the output; every other node sits one column left of the furthest-left node it feeds.</summary>
        private static Dictionary<OctaneNode, int> Columns(List<OctaneNode> nodes)
        {
            var column = new Dictionary<OctaneNode, int>();
            foreach (var node in nodes) column[node] = 0;
            // Longest path by relaxation; bounded by the node count, so a cycle in a hand-made file cannot loop forever.
            for (var pass = 0; pass < nodes.Count; pass++)
            {
                var changed = false;
                foreach (var node in nodes)
                foreach (var pin in node.Pins)
                {
                    if (pin.Target == null || !column.ContainsKey(pin.Target)) continue;
                    if (column[pin.Target] < column[node] + 1 && column[node] + 1 < nodes.Count)
                    {
                        column[pin.Target] = column[node] + 1;
                        changed = true;
                    }
                }
                if (!changed) break;
            }
            return column;
        }

        /// <summary>Vertical order key: the row of the first pin (of an already placed node) this node feeds.</summary>
        private static double OrderKey(OctaneNode node, List<OctaneNode> nodes, Dictionary<OctaneNode, Box> placed)
        {
            var best = double.MaxValue;
            foreach (var consumer in nodes)
            {
                if (!placed.TryGetValue(consumer, out var box)) continue;
                for (var i = 0; i < consumer.Pins.Count; i++)
                    if (consumer.Pins[i].Target == node) best = Math.Min(best, box.PinY(i));
            }
            return best == double.MaxValue ? nodes.IndexOf(node) : best;
        }

        internal static string Title(OctaneNode node) => OctaneNodeCatalogue.Find(node.Type)?.Name ?? "Node type " + node.Type;

        /// <summary>The inline value of a pin as text: enum names, the first component of a float node, else the attribute text.</summary>
        internal static string InlineValue(OctaneNode owner, OctanePin pin)
        {
            var inline = pin.Inline!;
            var value = inline.Attributes.Count > 0 ? inline.Attributes[0].Text : "";
            foreach (var attribute in inline.Attributes) if (attribute.Name == "value") value = attribute.Text;
            if (inline.Pins.Count > 0 || value.Length == 0) return Title(inline);
            var definition = OctaneNodeCatalogue.FindPin(owner.Type, pin.Name);
            if (definition == null) return value;
            if (definition.ValueKind == OctaneValueKind.Enum)
                foreach (var item in definition.EnumValues)
                    if (item.Value.ToString(System.Globalization.CultureInfo.InvariantCulture) == value) return item.Label;
            if (definition.ValueKind == OctaneValueKind.Bool) return value == "1" ? "on" : "off";
            if (definition.ValueKind == OctaneValueKind.Float)
            {
                var space = value.IndexOf(' ');
                if (space > 0) return value.Substring(0, space);
            }
            return value;
        }

        private static string N(double v) => HtmlText.Number(v, "0.#");

        /// <summary>One node's box: header with type and name, an optional file row, then its pins.</summary>
        private sealed class Box
        {
            private readonly OctaneNode m_Node;
            private readonly string? m_File;

            public Box(OctaneNode node, int x, int y)
            {
                m_Node = node;
                X = x;
                Y = y;
                foreach (var attribute in node.Attributes)
                    if (attribute.Name == "filename") m_File = System.IO.Path.GetFileName(attribute.Text.Replace('\\', '/'));
                Height = k_HeaderHeight + (m_File != null ? k_RowHeight : 0) + node.Pins.Count * k_RowHeight + 6;
            }

            public int X { get; }
            public int Y { get; }
            public int Height { get; }

            public double PinY(int index) => Y + k_HeaderHeight + (m_File != null ? k_RowHeight : 0) + index * k_RowHeight + k_RowHeight / 2.0;

            public void Write(StringBuilder svg)
            {
                var kind = m_Node.Type == OctaneNodeTypes.Universal || m_Node.Type == OctaneNodeTypes.StandardSurface ? "material"
                    : OctaneNodeCatalogue.IsOutputLinker(m_Node.Type) ? "output" : m_File != null ? "image" : "helper";
                svg.Append("<g class=\"node ").Append(kind).Append("\" data-type=\"").Append(m_Node.Type).Append("\">");
                svg.Append("<rect class=\"box\" x=\"").Append(X).Append("\" y=\"").Append(Y).Append("\" width=\"").Append(k_NodeWidth)
                    .Append("\" height=\"").Append(Height).Append("\" rx=\"5\"/>");
                svg.Append("<rect class=\"header\" x=\"").Append(X).Append("\" y=\"").Append(Y).Append("\" width=\"").Append(k_NodeWidth)
                    .Append("\" height=\"").Append(k_HeaderHeight).Append("\" rx=\"5\"/>");
                Text(svg, "title", X + 8, Y + 14, Title(m_Node));
                Text(svg, "name", X + 8, Y + 28, Clip(m_Node.Name ?? "", 34));
                svg.Append("<circle class=\"socket out\" cx=\"").Append(X + k_NodeWidth).Append("\" cy=\"").Append(N(Y + k_HeaderHeight / 2.0)).Append("\" r=\"4\"/>");
                if (m_File != null) Text(svg, "file", X + 8, Y + k_HeaderHeight + 12, "file: " + Clip(m_File, 30));
                for (var i = 0; i < m_Node.Pins.Count; i++)
                {
                    var pin = m_Node.Pins[i];
                    var y = PinY(i);
                    svg.Append("<g class=\"pin\" data-pin=\"").Append(HtmlText.Escape(pin.Name)).Append("\">");
                    if (pin.Target != null)
                        svg.Append("<circle class=\"socket in\" cx=\"").Append(X).Append("\" cy=\"").Append(N(y)).Append("\" r=\"4\"/>");
                    Text(svg, "pin-label", X + 10, y + 4, pin.Name);
                    var value = pin.Inline != null ? InlineValue(m_Node, pin) : pin.Target == null ? "(unset)" : null;
                    if (value != null) Text(svg, "pin-value", X + k_NodeWidth - 8, y + 4, Clip(value, 22), true);
                    svg.Append("</g>");
                }
                svg.Append("</g>");
            }

            private static void Text(StringBuilder svg, string cls, double x, double y, string text, bool right = false)
            {
                svg.Append("<text class=\"").Append(cls).Append("\" x=\"").Append(N(x)).Append("\" y=\"").Append(N(y)).Append('"');
                if (right) svg.Append(" text-anchor=\"end\"");
                svg.Append('>').Append(HtmlText.Escape(text)).Append("</text>");
            }

            private static string Clip(string text, int max) => text.Length <= max ? text : text.Substring(0, max - 1) + "\u2026";
        }
    }
}

using System;
using System.Collections.Generic;
using System.Globalization;
using System.Linq;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Options;
using MaterialConverter.Model.Source;
using MaterialConverter.Model.Surface;
using MaterialConverter.Octane.Building;
using MaterialConverter.Octane.Catalogue;
using MaterialConverter.Octane.Graph;
using NUnit.Framework;

namespace MaterialConverter.Tests.Octane
{
    /// <summary>
    /// offset + scale x map written exactly with the texture math nodes each Octane version has: the graph is evaluated at
    /// texel values 0..1 and must give offset + scale x t.
    /// </summary>
    public class AffineInputTests
    {
        private static readonly ValueOrigin s_Origin = new ValueOrigin("test", SourceLocation.None);

        private static float Value(OctaneNode inline) => float.Parse(inline.FindAttribute("value")!.Text.Split(' ')[0], CultureInfo.InvariantCulture);

        /// <summary>The value a float-texture pin's graph gives where the image reads <paramref name="t"/>.</summary>
        private static double Evaluate(OctanePin pin, double t)
        {
            if (pin.Inline != null) return Value(pin.Inline);
            var node = pin.Target!;
            double In(string name) => Evaluate(node.FindPin(name)!, t);
            double Or(string name, double fallback) => node.FindPin(name) == null ? fallback : In(name);
            switch (node.Type)
            {
                case OctaneNodeTypes.GrayscaleImage:
                case OctaneNodeTypes.AlphaImage:
                case OctaneNodeTypes.RgbImage:
                case OctaneNodeTypes.ChannelPicker:
                    var inverted = node.FindPin("invert")?.Inline?.FindAttribute("value")?.Text == "1";
                    return inverted ? 1 - t : t;
                case OctaneNodeTypes.Invert: return 1 - In("texture");
                case OctaneNodeTypes.Multiply: return In("texture1") * In("texture2");
                case OctaneNodeTypes.Add: return In("texture1") + In("texture2");
                case OctaneNodeTypes.Range:
                    var x = (In("input") - Or("inputMin", 0)) / (Or("inputMax", 1) - Or("inputMin", 0));
                    return Or("outputMin", 0) + Math.Max(0, Math.Min(1, x)) * (Or("outputMax", 1) - Or("outputMin", 0));
                default: throw new AssertionException("no arithmetic for node type " + node.Type);
            }
        }

        private static SurfaceDescription Rough(float offset, float scale, bool missing = false)
            => new SurfaceDescription("remapped")
            {
                SpecularRoughness = SurfaceInput.Affine(offset, scale, new TextureReference("/t/mask.png", ColorSpace.Linear, TextureChannel.Alpha) { IsMissing = missing }, s_Origin),
            };

        public static IEnumerable<TestCaseData> Cases()
        {
            foreach (var version in new[] { OctaneVersion.V2020_1, OctaneVersion.V2021_1, OctaneVersion.V2024_1 })
            foreach (var (offset, scale) in new[] { (1f, -0.7f), (0.9f, -0.6f), (0.2f, 0.5f), (1f, -1f), (0.3f, 0f) })
                yield return new TestCaseData(version.Name, offset, scale).SetName("GivenOffset" + offset + "AndScale" + scale + "_WhenBuiltFor" + version.Name + "_ThenEveryTexelGetsOffsetPlusScaleTimesIt");
        }

        [TestCaseSource(nameof(Cases))]
        public void GivenAnAffineInput_WhenBuilt_ThenEveryTexelGetsOffsetPlusScaleTimesIt(string version, float offset, float scale)
        {
            var result = OctaneGraphBuilder.Build(Rough(offset, scale), OctaneTarget.Universal, OctaneVersion.Parse(version));
            var pin = result.Material.FindPin("roughness")!;

            foreach (var t in new[] { 0, 0.25, 0.5, 1 })
                Assert.That(Evaluate(pin, t), Is.EqualTo(offset + scale * t).Within(1e-6), "texel " + t);
            var nodes = result.Graph.Nodes.Select(n => n.Type).ToList();
            if (offset == 1 && scale == -1) Assert.That(nodes, Has.No.Member(OctaneNodeTypes.Range).And.No.Member(OctaneNodeTypes.Add), "1 - map is the image's invert");
            else if (version == "2020.1") Assert.That(nodes, Has.No.Member(OctaneNodeTypes.Range));
            else Assert.That(nodes.Count(n => n == OctaneNodeTypes.Range), Is.EqualTo(1));
        }

        [Test]
        public void GivenAnAffineInputWhoseMapIsMissing_WhenBuilt_ThenThePinHoldsTheValueAtAWhiteTexel()
        {
            var result = OctaneGraphBuilder.Build(Rough(1, -0.7f, missing: true), OctaneTarget.Universal);

            Assert.That(Value(result.Material.FindPin("roughness")!.Inline!), Is.EqualTo(0.3f).Within(1e-6), "1 - 0.7 x 1, as a missing map leaves its factor");
            Assert.That(result.Diagnostics.Single(d => d.Code == OctaneBuildCodes.MissingTexture).Severity, Is.EqualTo(Severity.Lost));
        }

        [Test]
        public void GivenAnAffineInput_WhenDescribed_ThenTheOffsetIsPartOfTheText()
        {
            Assert.That(Rough(1, -0.7f).SpecularRoughness!.ToString(), Does.StartWith("1 + -0.7 x /t/mask.png"));
        }
    }
}

using System;
using System.Globalization;
using System.Linq;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Options;
using MaterialConverter.Model.Surface;
using MaterialConverter.Octane.Building;
using MaterialConverter.Octane.Catalogue;
using MaterialConverter.Octane.Graph;
using MaterialConverter.Octane.Validation;
using NUnit.Framework;

namespace MaterialConverter.Tests.Octane
{
    /// <summary>
    /// Transmission colour at a depth becomes Universal's Absorption medium by Beer's law (σ = −ln(c) / d per metre, absorption x
    /// density = σ); Standard surface keeps its own transmissionColor and transmissionDepth, which are the same law.
    /// </summary>
    public class AbsorptionMediumTests
    {
        private static readonly ValueOrigin s_Origin = new ValueOrigin("test", SourceLocation.None);

        /// <summary>Solid glass that keeps 80 / 50 / 20 % of red, green and blue over 0.25 m.</summary>
        public static SurfaceDescription Glass(float r = 0.8f, float g = 0.5f, float b = 0.2f, float depth = 0.25f, bool thinWalled = false)
            => new SurfaceDescription("glass")
            {
                TransmissionWeight = SurfaceInput.Scalar(1, s_Origin),
                TransmissionColor = SurfaceInput.Color(r, g, b, s_Origin),
                TransmissionDepth = SurfaceInput.Scalar(depth, s_Origin),
                SpecularIor = SurfaceInput.Scalar(1.5f, s_Origin),
                ThinWalled = thinWalled,
            };

        private static float[] Values(OctaneNode inline) => inline.FindAttribute("value")!.Text.Split(' ').Select(v => float.Parse(v, CultureInfo.InvariantCulture)).ToArray();

        /// <summary>What the medium keeps of each channel after <paramref name="metres"/>: exp(−absorption x density x distance).</summary>
        private static double[] Kept(OctaneNode medium, double metres)
        {
            var absorption = Values(medium.FindPin("absorption")!.Inline!);
            var density = Values(medium.FindPin("scale")!.Inline!)[0];
            return absorption.Select(a => Math.Exp(-a * density * metres)).ToArray();
        }

        [Test]
        public void GivenAColourAtADepth_WhenBuiltForUniversal_ThenTheMediumKeepsThatColourAtThatDepthAndItsPowersElsewhere()
        {
            var result = OctaneGraphBuilder.Build(Glass(), OctaneTarget.Universal);
            var medium = result.Material.FindPin("medium")!.Target!;

            Assert.That(medium.Type, Is.EqualTo(OctaneNodeTypes.Absorption));
            Assert.That(medium.FindPin("invertAbsorption")!.Inline!.FindAttribute("value")!.Text, Is.EqualTo("0"), "the colour is absorption, not transparency");
            Assert.That(Kept(medium, 0.25), Is.EqualTo(new[] { 0.8, 0.5, 0.2 }).Within(1e-5), "Beer's law at the depth");
            Assert.That(Kept(medium, 0.5), Is.EqualTo(new[] { 0.64, 0.25, 0.04 }).Within(1e-5), "twice the depth: the colour squared");
            Assert.That(Values(medium.FindPin("absorption")!.Inline!).Max(), Is.EqualTo(1f), "the strongest channel's coefficient is the density");
            Assert.That(Values(result.Material.FindPin("transmission")!.Inline!), Is.EqualTo(new[] { 1f, 1f, 1f }), "the volume carries the colour, not the surface");
            Assert.That(result.Material.FindPin("transmissionType")!.Inline!.FindAttribute("value")!.Text, Is.EqualTo("0"), "specular transmission");
            Assert.That(result.Diagnostics.Where(d => d.Code == OctaneBuildCodes.NoPinForChannel), Is.Empty, "nothing is dropped");
        }

        [Test]
        public void GivenAColourAtADepth_WhenBuiltForStandardSurface_ThenItsOwnBeerLawPinsHoldIt()
        {
            var material = OctaneGraphBuilder.Build(Glass(), OctaneTarget.StandardSurface).Material;

            Assert.That(Values(material.FindPin("transmissionColor")!.Inline!), Is.EqualTo(new[] { 0.8f, 0.5f, 0.2f }));
            Assert.That(Values(material.FindPin("transmissionDepth")!.Inline!)[0], Is.EqualTo(0.25f));
            Assert.That(material.FindPin("medium"), Is.Null);
        }

        [TestCase("2020.1")]
        [TestCase("2022.1")]
        [TestCase("2024.1")]
        public void GivenEachVersion_WhenTheMediumIsBuilt_ThenItValidatesForThatVersion(string version)
        {
            var target = OctaneVersion.Parse(version);
            var result = OctaneGraphBuilder.Build(Glass(), OctaneTarget.Universal, target);

            Assert.That(result.Material.FindPin("medium")!.Target!.Type, Is.EqualTo(OctaneNodeTypes.Absorption), "the node and its pins are in every target");
            var problems = OctaneGraphValidator.Validate(result.Document, OctaneIdRule.Ignore, target).Where(d => d.Severity == Severity.Error).ToList();
            Assert.That(problems, Is.Empty, string.Join("\n", problems));
        }

        [Test]
        public void GivenAChannelThatKeepsNothing_WhenBuilt_ThenAlmostAllOfItIsAbsorbedAndTheClampIsReported()
        {
            var result = OctaneGraphBuilder.Build(Glass(1, 0, 1), OctaneTarget.Universal);
            var medium = result.Material.FindPin("medium")!.Target!;

            Assert.That(Kept(medium, 0.25)[1], Is.EqualTo(1e-4).Within(1e-6));
            Assert.That(Kept(medium, 0.25)[0], Is.EqualTo(1).Within(1e-9));
            Assert.That(result.Diagnostics.Single(d => d.Code == OctaneBuildCodes.ValueClamped).Severity, Is.EqualTo(Severity.Approximated));
        }

        [Test]
        public void GivenAThinWallOrNoDepthOrWhite_WhenBuilt_ThenThereIsNoMedium()
        {
            var thin = OctaneGraphBuilder.Build(Glass(thinWalled: true), OctaneTarget.Universal);
            Assert.That(thin.Material.FindPin("medium"), Is.Null);
            Assert.That(thin.Diagnostics.Single(d => d.Code == OctaneBuildCodes.NoPinForChannel).Action, Does.Contain("thin-walled"));

            var surfaceTint = Glass(depth: 0);
            var atSurface = OctaneGraphBuilder.Build(surfaceTint, OctaneTarget.Universal);
            Assert.That(atSurface.Material.FindPin("medium"), Is.Null);
            Assert.That(Values(atSurface.Material.FindPin("transmission")!.Inline!), Is.EqualTo(new[] { 0.8f, 0.5f, 0.2f }), "depth 0 tints at the surface");
            Assert.That(atSurface.Diagnostics.Where(d => d.Code == OctaneBuildCodes.NoPinForChannel), Is.Empty);

            var white = OctaneGraphBuilder.Build(Glass(1, 1, 1), OctaneTarget.Universal);
            Assert.That(white.Material.FindPin("medium"), Is.Null);
            Assert.That(white.Diagnostics.Where(d => d.Code == OctaneBuildCodes.NoPinForChannel), Is.Empty, "white absorbs nothing");
        }
    }
}

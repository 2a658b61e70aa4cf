using System.Linq;
using MaterialConverter.Interpretation.Unity;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Options;
using MaterialConverter.Octane.Building;
using NUnit.Framework;

namespace MaterialConverter.Tests.Unity
{
    /// <summary>Standard's and URP's switches that turn highlights or reflections off, followed as Unity renders them (the keyword).</summary>
    public class UnityReflectionSwitchTests
    {
        private const string Standard = "Standard";
        private const string Urp = "Universal Render Pipeline/Lit";

        private static string Value(MaterialConverter.Octane.Graph.OctaneNode material, string pin) => material.FindPin(pin)!.Inline!.FindAttribute("value")!.Text;

        [TestCase(Standard, "_GLOSSYREFLECTIONS_OFF", "_GlossyReflections")]
        [TestCase(Urp, "_ENVIRONMENTREFLECTIONS_OFF", "_EnvironmentReflections")]
        public void GivenHighlightsAndReflectionsOff_WhenConverted_ThenTheMaterialDoesNotReflect(string shader, string reflections, string reflectionsFloat)
        {
            var s = new SnapshotBuilder(shader).C(shader == Urp ? "_BaseColor" : "_Color", 1, 1, 1).F("_Metallic", 0.5).F("_SpecularHighlights", 0).F(reflectionsFloat, 0)
                .K("_SPECULARHIGHLIGHTS_OFF", reflections).Interpret();

            Assert.That(s.SpecularWeight!.Constant, Is.EqualTo(new[] { 0f }));
            Assert.That(s.Metalness!.Constant, Is.EqualTo(new[] { 0f }), "a metal would still reflect in Octane");
            Assert.That(s.BaseColor!.Constant![0], Is.LessThan(1f), "Unity's diffuse of a half metal is dimmed by 1 - metallic");
            Assert.That(s.Diagnostics.Single(d => d.Code == UnityInterpretationCodes.ReflectionsOff).Severity, Is.EqualTo(Severity.Info));
            var material = OctaneGraphBuilder.Build(s, OctaneTarget.Universal).Material;
            Assert.That(Value(material, "specular"), Is.EqualTo("0"));
            Assert.That(Value(material, "metallic"), Is.EqualTo("0"));
        }

        [TestCase(Standard, "_SPECULARHIGHLIGHTS_OFF")]
        [TestCase(Standard, "_GLOSSYREFLECTIONS_OFF")]
        [TestCase(Urp, "_SPECULARHIGHLIGHTS_OFF")]
        [TestCase(Urp, "_ENVIRONMENTREFLECTIONS_OFF")]
        public void GivenOneSwitchOff_WhenConverted_ThenTheSpecularStaysAndTheDifferenceIsReported(string shader, string keyword)
        {
            var s = new SnapshotBuilder(shader).F("_Metallic", 0.5).K(keyword).Interpret();

            Assert.That(s.SpecularWeight, Is.Null, "the one specular lobe stays");
            Assert.That(s.Metalness!.ScalarOr(-1), Is.GreaterThan(0f));
            StringAssert.Contains(keyword, s.Diagnostics.Single(d => d.Code == UnityInterpretationCodes.ReflectionSwitch).Message);
            Assert.That(s.Diagnostics.Single(d => d.Code == UnityInterpretationCodes.ReflectionSwitch).Severity, Is.EqualTo(Severity.Approximated));
        }

        [Test]
        public void GivenTheTogglesOffButNoKeywords_WhenConverted_ThenUnitysKeywordsWinAndEachMismatchIsReported()
        {
            var s = new SnapshotBuilder(Standard).F("_SpecularHighlights", 0).F("_GlossyReflections", 0).K("_NORMALMAP").Interpret();

            Assert.That(s.SpecularWeight, Is.Null);
            Assert.That(s.Diagnostics.Count(d => d.Code == UnityInterpretationCodes.KeywordOff && d.Message.Contains("renders by the keyword")), Is.EqualTo(2));
            Assert.That(s.Diagnostics.Where(d => d.Code == UnityInterpretationCodes.ReflectionSwitch || d.Code == UnityInterpretationCodes.ReflectionsOff), Is.Empty);
        }

        [Test]
        public void GivenBothOffWithAMappedMetal_WhenConverted_ThenNothingReflectsAndTheUndimmedAlbedoIsReported()
        {
            var s = new SnapshotBuilder(Standard).T("_MetallicGlossMap", "mg.png").K("_METALLICGLOSSMAP", "_SPECULARHIGHLIGHTS_OFF", "_GLOSSYREFLECTIONS_OFF").Interpret();

            Assert.That(s.Metalness!.Texture, Is.Null);
            Assert.That(s.Metalness.Constant, Is.EqualTo(new[] { 0f }));
            Assert.That(s.Diagnostics.Single(d => d.Code == UnityInterpretationCodes.ReflectionSwitch).Severity, Is.EqualTo(Severity.Approximated));
        }
    }
}


using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Options;
using MaterialConverter.Octane.Catalogue;

namespace MaterialConverter.Octane.Building
{
    /// <summary>
    /// What the target Octane version has, by the catalogue's minimum versions, and the one place that reports what the
    /// builder wrote instead of a feature the version lacks (OCB010).
    /// </summary>
    internal sealed class OctaneFeatures
    {
        private readonly DiagnosticBag m_Diagnostics;

        public OctaneFeatures(OctaneVersion version, DiagnosticBag diagnostics)
        {
            Version = version;
            m_Diagnostics = diagnostics;
        }

        public OctaneVersion Version { get; }

        public bool HasNode(int type) => OctaneNodeCatalogue.Get(type).ExistsIn(Version.Number);

        public bool HasPin(int type, string pin) => OctaneNodeCatalogue.Get(type).HasPin(pin, Version.Number);

        public bool HasValue(int type, string pin, int value) => OctaneNodeCatalogue.Get(type).HasValue(pin, value, Version.Number);

        public bool HasAttribute(int type, string attribute) => OctaneNodeCatalogue.Get(type).HasAttribute(attribute, Version.Number);

        /// <summary>
        /// Reports that the target lacks <paramref name="missing"/> and what was written instead: Info when the replacement is
        /// exact (OCB020), Approximated when it changes the look (OCB010).
        /// </summary>
        public void Substituted(Severity severity, SourceLocation location, string missing, string instead)
            => m_Diagnostics.Add(severity, severity == Severity.Info ? OctaneBuildCodes.ExactInTargetVersion : OctaneBuildCodes.NotInTargetVersion, location,
                "Octane " + Version.Name + " has no " + missing + ".", instead);
    }
}

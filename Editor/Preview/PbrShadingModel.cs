using MaterialConverter.Octane.Catalogue;

namespace MaterialConverter.Preview
{
    /// <summary>
    /// Which physically based model draws a <see cref="MaterialConverter.Model.Surface.SurfaceDescription"/>, and the defaults it gives inputs that
    /// are not set. The converted side is an Octane material read from its graph (<see cref="OctaneGraphAppearance"/>); a PBR
    /// source is drawn with its own application's model.
    /// </summary>
    public sealed class PbrShadingModel
    {
        /// <summary>
        /// Octane's Universal material with the BSDF the graph builder selects (GGX energy preserving) and its default Lambertian
        /// diffuse: Fresnel from the dielectric IOR scaled by the specular pin, no specular tint, the albedo and the transmission
        /// separate colours; defaults are the catalogue's pin defaults (albedo, roughness).
        /// </summary>
        public static readonly PbrShadingModel Universal = new PbrShadingModel(
            "Octane Universal material (GGX energy preserving, Lambert)", DiffuseModel.Lambert, true, false,
            UniversalDefault("albedo"), UniversalDefault("roughness"), true, true);

        /// <summary>Blender's Principled BSDF, which reads the MTL PBR extension: multiscatter GGX, Lambert, base 0.8, roughness 0.5.</summary>
        public static readonly PbrShadingModel Principled = new PbrShadingModel(
            "Blender Principled BSDF (multiscatter GGX, Lambert)", DiffuseModel.Lambert, true, true, 0.8f, 0.5f, false);

        /// <summary>
        /// The glTF 2.0 metal-rough BRDF (spec appendix B): GGX, Lambert, hard alpha cut-outs. With the energy compensation the
        /// specification points viewers to (Turquin 2019) and that three.js, Filament, Babylon.js and Blender apply: without
        /// it a rough white metal, glTF's default material, would lose two thirds of its light at normal incidence.
        /// </summary>
        public static readonly PbrShadingModel Gltf = new PbrShadingModel(
            "glTF 2.0 metal-rough BRDF (GGX energy compensated, Lambert)", DiffuseModel.Lambert, true, true, 1f, 1f, true);

        public PbrShadingModel(string name, DiffuseModel diffuse, bool energyPreserving, bool keepsSpecularColor,
            float defaultBase, float defaultRoughness, bool honoursOpacityCutoff, bool separateTransmission = false)
        {
            Name = name;
            Diffuse = diffuse;
            EnergyPreserving = energyPreserving;
            KeepsSpecularColor = keepsSpecularColor;
            DefaultBase = defaultBase;
            DefaultRoughness = defaultRoughness;
            HonoursOpacityCutoff = honoursOpacityCutoff;
            SeparateTransmission = separateTransmission;
        }

        public string Name { get; }
        public DiffuseModel Diffuse { get; }
        /// <summary>Adds back the energy single-scattering GGX loses at high roughness (Kulla and Conty 2017, Fdez-Aguera 2019).</summary>
        public bool EnergyPreserving { get; }
        public bool KeepsSpecularColor { get; }
        /// <summary>Base colour when none is given.</summary>
        public float DefaultBase { get; }
        /// <summary>Specular roughness when none is given.</summary>
        public float DefaultRoughness { get; }
        /// <summary>Whether <see cref="MaterialConverter.Model.Surface.SurfaceDescription.OpacityCutoff"/> cuts hard (glTF MASK; Octane through the builder's Comparison node) or opacity stays soft.</summary>
        public bool HonoursOpacityCutoff { get; }
        /// <summary>
        /// Whether the base colour and the transmission are separate layers (Universal's albedo and transmission pins) instead of
        /// the transmission weight taking its share of the base (Standard Surface, OpenPBR, glTF).
        /// </summary>
        public bool SeparateTransmission { get; }

        /// <summary>A grey default of a Universal material pin, from the catalogue (which the catalogue tests check against the node definitions).</summary>
        private static float UniversalDefault(string pin)
        {
            var value = OctanePinReader.DefaultOf(OctaneNodeTypes.Universal, pin) ?? throw new System.Collections.Generic.KeyNotFoundException("Universal material has no default for '" + pin + "'.");
            return value.Length >= 3 ? (value[0] + value[1] + value[2]) / 3 : value[0];
        }
    }
}

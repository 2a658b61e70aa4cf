using System.Collections.Generic;
using MaterialConverter.Model.Surface;
using MaterialConverter.Octane.Catalogue;
using MaterialConverter.Octane.Graph;

namespace MaterialConverter.Preview
{
    /// <summary>
    /// A Standard surface material node (277) read pin by pin. Its pins are Autodesk Standard Surface's (weights and colours
    /// apart), which is also how the swatch shader layers a surface. Its emission is the linked emission node scaled by
    /// <c>emissionWeight</c> and tinted by <c>emissionColor</c> (the weight's description: "the scale multiplier for emission",
    /// default 0; octane-conventions.md, "Standard Surface emission").
    /// </summary>
    internal static class OctaneStandardSurfaceAppearance
    {
        /// <summary>
        /// Autodesk Standard Surface's specular lobe is GGX with the energy the single-scattering lobe loses put back (the
        /// specification's "energy-preserving" microfacet model); the node has no BSDF choice. The diffuse is what
        /// <c>diffuseBrdf</c> selects.
        /// </summary>
        private const string k_Name = "Octane Standard surface (GGX energy preserving, ";

        public static ConvertedAppearance Read(OctaneNode m, OctanePinReader pins, List<string> notes)
        {
            var s = new SurfaceDescription(m.Name ?? "") { Flavour = "Octane Standard surface material", Interpretation = "Octane graph" };
            s.BaseWeight = Input(pins.Texture(m, "base", false));
            s.BaseColor = Input(pins.Texture(m, "baseColor", true));
            s.Metalness = Input(pins.Texture(m, "metallic", false));
            s.SpecularWeight = Input(pins.Texture(m, "specular", false));
            s.SpecularColor = Input(pins.Texture(m, "specularColor", true));
            s.SpecularRoughness = Input(pins.Texture(m, "roughness", false));
            s.SpecularIor = Input(pins.Texture(m, "ior", false));
            var anisotropy = pins.Texture(m, "anisotropyTexture", false);
            if (anisotropy != null && !anisotropy.Is(0)) s.SpecularAnisotropy = anisotropy.ToInput(OctanePinReader.Origin);

            var transmission = pins.Texture(m, "transmission", false);
            if (transmission != null && !transmission.Is(0))
            {
                s.TransmissionWeight = transmission.ToInput(OctanePinReader.Origin);
                s.TransmissionColor = Input(pins.Texture(m, "transmissionColor", true));
                s.ThinWalled = pins.Bool(m, "thinWall");
            }
            var subsurface = pins.Texture(m, "subsurface", false);
            if (subsurface != null && !subsurface.Is(0)) s.SubsurfaceWeight = subsurface.ToInput(OctanePinReader.Origin);

            var coating = pins.Texture(m, "coating", false);
            if (coating != null && !coating.Is(0))
            {
                s.CoatWeight = coating.ToInput(OctanePinReader.Origin);
                s.CoatColor = Input(pins.Texture(m, "coatingColor", true));
                s.CoatRoughness = Input(pins.Texture(m, "coatingRoughness", false));
                s.CoatIor = Input(pins.Texture(m, "coatingIor", false));
                s.CoatNormal = pins.Normal(m, "coatingNormal");
            }
            var sheen = pins.Texture(m, "sheen", false);
            if (sheen != null && !sheen.Is(0))
            {
                s.SheenWeight = sheen.ToInput(OctanePinReader.Origin);
                s.SheenColor = Input(pins.Texture(m, "sheenColor", true));
                s.SheenRoughness = Input(pins.Texture(m, "sheenRoughness", false));
            }
            var film = pins.Texture(m, "filmwidth", false);
            if (film != null && !film.Is(0)) s.ThinFilmThickness = film.ToInput(OctanePinReader.Origin);

            Emission(m, pins, s);
            OctaneSharedPins.Read(m, pins, s);

            var diffuseLabel = pins.EnumLabel(m, "diffuseBrdf");
            var orenNayar = diffuseLabel == "Oren-Nayar";
            if (!orenNayar && diffuseLabel != "Lambertian") pins.Note(OctanePinReader.Where(m, "diffuseBrdf") + " '" + diffuseLabel + "' drawn as Lambertian");
            var model = new PbrShadingModel(k_Name + (orenNayar ? "Oren-Nayar)" : "Lambert)"), orenNayar ? DiffuseModel.OrenNayar : DiffuseModel.Lambert,
                true, true, Default("base") * Default("baseColor"), Default("roughness"), true);
            return new ConvertedAppearance(s, model, orenNayar ? Input(pins.Texture(m, "diffuseRoughness", false)) : null, notes);
        }

        /// <summary>Emission node colour x <c>emissionColor</c> x <c>emissionWeight</c> at the node's power; two textured factors are noted.</summary>
        private static void Emission(OctaneNode m, OctanePinReader pins, SurfaceDescription s)
        {
            var node = OctaneSharedPins.Emission(m, pins, out var power);
            var weight = pins.Texture(m, "emissionWeight", false)!;
            var tint = pins.Texture(m, "emissionColor", true)!;
            if (node == null)
            {
                if (!weight.Is(0)) pins.Note(OctanePinReader.Where(m, "emissionWeight") + " is set but no emission node is linked: nothing emitted");
                return;
            }
            var tinted = OctanePinValue.Product(node, tint);
            var color = tinted == null ? null : OctanePinValue.Product(tinted, weight);
            if (color == null)
            {
                pins.Note(OctanePinReader.Where(m, "emission") + ": more than one textured factor of the emission is not drawn; the emission node alone is");
                color = node;
            }
            if (power <= 0 || color.Is(0)) return;
            s.EmissionColor = color.ToInput(OctanePinReader.Origin);
            s.EmissionStrength = SurfaceInput.Scalar(power, OctanePinReader.Origin);
        }

        private static float Default(string pin) => OctanePinReader.DefaultOf(OctaneNodeTypes.StandardSurface, pin)?[0] ?? 0;

        private static SurfaceInput? Input(OctanePinValue? value) => value?.ToInput(OctanePinReader.Origin);
    }
}

using System.Collections.Generic;
using MaterialConverter.Model.Surface;
using MaterialConverter.Octane.Catalogue;
using MaterialConverter.Octane.Graph;

namespace MaterialConverter.Preview
{
    /// <summary>
    /// A Universal material node (130) read pin by pin (octane-reference.md §3, §5). Its albedo and its transmission are separate
    /// colours (for coloured glass Octane's manual sets the albedo black), its coating and sheen are colours that are also their
    /// weights, and it has no specular colour. The BSDF is what <c>brdf</c> and <c>diffuseBrdf</c> select, by the catalogue's labels.
    /// </summary>
    internal static class OctaneUniversalAppearance
    {
        public static ConvertedAppearance Read(OctaneNode m, OctanePinReader pins, List<string> notes)
        {
            var s = new SurfaceDescription(m.Name ?? "") { Flavour = "Octane Universal material", Interpretation = "Octane graph" };
            var albedo = pins.Texture(m, "albedo", true)!;
            s.Metalness = Input(pins.Texture(m, "metallic", false));
            s.SpecularWeight = Input(pins.Texture(m, "specular", false));
            s.SpecularRoughness = Input(pins.Texture(m, "roughness", false));
            s.SpecularIor = SurfaceInput.Scalar(pins.Float(m, "index4"), OctanePinReader.Origin);
            if (pins.Source(m, "indexMap") != null) pins.Note(OctanePinReader.Where(m, "indexMap") + " is not drawn; 'index4' is");
            var anisotropy = pins.Float(m, "anisotropy");
            if (anisotropy != 0) s.SpecularAnisotropy = SurfaceInput.Scalar(anisotropy, OctanePinReader.Origin);
            if (pins.EnumLabel(m, "metallicMode") != "Artistic") pins.Note(OctanePinReader.Where(m, "metallicMode") + " other than Artistic is drawn as Artistic (albedo as the metal's colour)");
            if (pins.Texture(m, "edgeTint", true) is OctanePinValue tint && !tint.Is(1)) pins.Note(OctanePinReader.Where(m, "edgeTint") + " is not drawn (metals go to white at grazing angles)");

            albedo = Transmission(m, pins, s, albedo);
            s.BaseColor = albedo.ToInput(OctanePinReader.Origin);

            var coating = pins.Texture(m, "coating", true);
            if (coating != null && !coating.Is(0))
            {
                s.CoatWeight = SurfaceInput.Scalar(1, OctanePinReader.Origin);
                s.CoatColor = coating.ToInput(OctanePinReader.Origin);
                s.CoatRoughness = Input(pins.Texture(m, "coatingRoughness", false));
                s.CoatIor = SurfaceInput.Scalar(pins.Float(m, "coatingIndex"), OctanePinReader.Origin);
                s.CoatNormal = pins.Normal(m, "coatingNormal");
            }
            var sheen = pins.Texture(m, "sheen", true);
            if (sheen != null && !sheen.Is(0))
            {
                s.SheenColor = sheen.ToInput(OctanePinReader.Origin);
                s.SheenRoughness = Input(pins.Texture(m, "sheenRoughness", false));
            }
            var film = pins.Texture(m, "filmwidth", false);
            if (film != null && !film.Is(0)) s.ThinFilmThickness = film.ToInput(OctanePinReader.Origin);

            var emission = OctaneSharedPins.Emission(m, pins, out var power);
            if (emission != null && !emission.Is(0) && power > 0)
            {
                s.EmissionColor = emission.ToInput(OctanePinReader.Origin);
                s.EmissionStrength = SurfaceInput.Scalar(power, OctanePinReader.Origin);
            }
            OctaneSharedPins.Read(m, pins, s);
            var model = Model(m, pins);
            // Universal has one roughness pin; an Oren-Nayar diffuse is drawn with it.
            return new ConvertedAppearance(s, model, model.Diffuse == DiffuseModel.OrenNayar ? s.SpecularRoughness : null, notes);
        }

        /// <summary>
        /// The transmission colour, when linked, by <c>transmissionType</c>: Specular refracts, Thin wall shows straight through;
        /// the diffuse types (Diffuse, Thin wall (diffuse)) scatter it, which the swatch draws as diffuse reflection: added to a
        /// constant albedo, else noted. Returns the albedo to draw.
        /// </summary>
        private static OctanePinValue Transmission(OctaneNode m, OctanePinReader pins, SurfaceDescription s, OctanePinValue albedo)
        {
            var transmission = pins.Texture(m, "transmission", true);
            if (transmission == null || transmission.Is(0)) return albedo;
            var type = pins.EnumLabel(m, "transmissionType");
            if (type == "Diffuse" || type == "Thin wall (diffuse)")
            {
                if (albedo.Texture == null && transmission.Texture == null)
                {
                    pins.Note("diffuse transmission drawn as diffuse");
                    var a = albedo.Constant!;
                    var t = transmission.Constant!;
                    return OctanePinValue.Of(a[0] + t[0], a[a.Length > 1 ? 1 : 0] + t[t.Length > 1 ? 1 : 0], a[a.Length > 2 ? 2 : 0] + t[t.Length > 2 ? 2 : 0]);
                }
                pins.Note("textured diffuse transmission is not drawn");
                return albedo;
            }
            s.TransmissionWeight = SurfaceInput.Scalar(1, OctanePinReader.Origin);
            s.TransmissionColor = transmission.ToInput(OctanePinReader.Origin);
            s.ThinWalled = type == "Thin wall";
            return albedo;
        }

        /// <summary>
        /// The BSDF by the catalogue's labels of <c>brdf</c> and <c>diffuseBrdf</c>: "GGX (energy preserving)" is GGX with
        /// the energy compensation, "GGX" without it; the legacy models (Octane, Beckmann, STD) are drawn as GGX, noted.
        /// </summary>
        private static PbrShadingModel Model(OctaneNode m, OctanePinReader pins)
        {
            var brdf = pins.EnumLabel(m, "brdf");
            var energyPreserving = brdf == "GGX (energy preserving)";
            if (!energyPreserving && brdf != "GGX") pins.Note(OctanePinReader.Where(m, "brdf") + " '" + brdf + "' drawn as GGX");
            var diffuseLabel = pins.EnumLabel(m, "diffuseBrdf");
            var diffuse = diffuseLabel == "Oren-Nayar" ? DiffuseModel.OrenNayar : DiffuseModel.Lambert;
            if (diffuseLabel != "Lambertian" && diffuseLabel != "Oren-Nayar") pins.Note(OctanePinReader.Where(m, "diffuseBrdf") + " '" + diffuseLabel + "' drawn as Lambertian");
            var universal = PbrShadingModel.Universal;
            if (energyPreserving && diffuse == DiffuseModel.Lambert) return universal;
            return new PbrShadingModel("Octane Universal material (" + (energyPreserving ? "GGX energy preserving" : "GGX") + ", " + (diffuse == DiffuseModel.OrenNayar ? "Oren-Nayar" : "Lambert") + ")",
                diffuse, energyPreserving, false, universal.DefaultBase, universal.DefaultRoughness, true, true);
        }

        private static SurfaceInput? Input(OctanePinValue? value) => value?.ToInput(OctanePinReader.Origin);
    }
}

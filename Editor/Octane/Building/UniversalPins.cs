
using MaterialConverter.Model;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Surface;

namespace MaterialConverter.Octane.Building
{
    /// <summary>
    /// SurfaceDescription -> Universal material (130) pins (octane-reference.md §3, §5). Universal has no specular colour,
    /// no coat colour separate from coat weight, and no subsurface pins: those are reported, not guessed. Transmission colour
    /// at a depth becomes an Absorption medium on <c>medium</c> (<see cref="AbsorptionMedium"/>).
    /// </summary>
    internal static class UniversalPins
    {
        private const string k_Target = "Universal material";
        private const int k_Ggx = 2;
        private const int k_GgxEnergyPreserving = 6;
        private const int k_TransmissionSpecular = 0;
        private const int k_TransmissionDiffuse = 1;
        private const int k_TransmissionThinWall = 2;
        private const int k_TransmissionThinWallDiffuse = 3;

        public static void Fill(NodePins pins, SurfaceDescription s, DiagnosticBag diagnostics)
        {
            // Thin-walled subsurface without specular transmission is diffuse transmission (OpenPBR thin-walled subsurface):
            // Universal's "Thin wall (diffuse)" transmission type, which Octane recommends for leaves.
            var diffuseTransmission = s.ThinWalled && s.SubsurfaceWeight != null && s.TransmissionWeight == null;
            var transmissionInput = diffuseTransmission ? s.SubsurfaceWeight : s.TransmissionWeight;
            var transmission = transmissionInput?.ScalarOr(0) ?? 0;
            // A mapped weight varies per texel, so its factor alone would darken the opaque texels too: the albedo stays as given.
            pins.Color("albedo", Albedo(s, transmissionInput?.Texture != null ? 0 : transmission, transmissionInput), "base colour");
            // Universal has no base weight pin: a mapped weight scales the albedo per texel (its constant part is in Albedo).
            if (s.BaseWeight != null) pins.MultiplyByMap("albedo", s.BaseWeight, "base weight");
            pins.Scalar("metallic", s.Metalness, "metalness");
            pins.Scalar("specular", s.SpecularWeight, "specular weight");
            if (s.SpecularColor != null && !IsWhite(s.SpecularColor))
                pins.NoPin("specular colour", s.SpecularColor, k_Target, "dropped the tint; choose the Standard surface target to keep it");
            // Always explicit: the default 0 is Octane's legacy pre-3.07 model (reference §5, BSDF model). OTOY's own converter
            // writes GGX for a GGX source and GGX (energy preserving) otherwise (bsdf_principled.py); the latter came with 2021.1.
            if (pins.Has("brdf", k_GgxEnergyPreserving)) pins.Enum("brdf", k_GgxEnergyPreserving);
            else
            {
                pins.Enum("brdf", k_Ggx);
                pins.Features.Substituted(Severity.Approximated, SourceLocation.None, "GGX (energy preserving) BSDF (it came with 2021.1)",
                    "wrote GGX (brdf 2), which loses some energy at high roughness: rough surfaces render slightly darker");
            }
            pins.Scalar("roughness", s.SpecularRoughness, "roughness");
            pins.Constant("anisotropy", s.SpecularAnisotropy, "anisotropy");
            pins.Scalar("rotation", s.SpecularRotation, "anisotropy rotation");
            pins.Constant("index4", s.SpecularIor, "IOR");

            if (diffuseTransmission)
            {
                if (pins.Has("transmissionType", k_TransmissionThinWallDiffuse)) pins.Enum("transmissionType", k_TransmissionThinWallDiffuse);
                else
                {
                    pins.Enum("transmissionType", k_TransmissionDiffuse);
                    pins.Features.Substituted(Severity.Approximated, s.SubsurfaceWeight!.Origin.Location, "'Thin wall (diffuse)' transmission (it came with a 2021.1 update)",
                        "wrote Diffuse transmission, whose layer order depends on the side the light comes from");
                }
                pins.Color("transmission", Weighted(s.SubsurfaceColor, s.SubsurfaceWeight), "diffuse transmission");
            }
            else if (transmission > 0 || s.TransmissionWeight?.Texture != null)
            {
                pins.Enum("transmissionType", s.ThinWalled ? k_TransmissionThinWall : k_TransmissionSpecular);
                if (AbsorptionMedium.Applies(s))
                {
                    // The colour is reached at the depth inside the volume (Beer's law), not at the surface: the medium carries it.
                    pins.Color("transmission", s.TransmissionWeight, "transmission");
                    pins.Node("medium", AbsorptionMedium.Build(pins, s));
                }
                else
                {
                    pins.Color("transmission", Weighted(s.TransmissionColor, s.TransmissionWeight!), "transmission");
                    if (AbsorptionMedium.Absorbs(s))
                        pins.NoPin("transmission depth", s.TransmissionDepth, k_Target, s.ThinWalled
                            ? "dropped; a thin-walled surface has no inside to absorb in, so the colour tints the surface"
                            : "dropped; an Absorption medium takes a constant colour and depth, so the textured one tints the surface");
                }
            }
            SharedPins.Dispersion(pins, s, "index4");

            if (s.CoatWeight != null)
            {
                pins.Color("coating", Weighted(s.CoatColor, s.CoatWeight), "coat");
                pins.Scalar("coatingRoughness", s.CoatRoughness, "coat roughness");
                pins.Constant("coatingIndex", s.CoatIor, "coat IOR");
                if (s.CoatNormal != null) pins.Node("coatingNormal", pins.Textures.Normal(s.CoatNormal, "coat normal map"));
            }

            if (s.SheenWeight != null || s.SheenColor != null)
            {
                pins.Color("sheen", Weighted(s.SheenColor, s.SheenWeight), "sheen");
                pins.Scalar("sheenRoughness", s.SheenRoughness, "sheen roughness");
            }

            if (s.ThinFilmThickness != null)
            {
                // Universal's film width is in micrometres [I] (Standard surface's 0..2000 range is nanometres).
                pins.Scalar("filmwidth", Scaled(s.ThinFilmThickness, 0.001f), "thin-film thickness");
                pins.Constant("filmindex", s.ThinFilmIor, "thin-film IOR");
            }

            if (!diffuseTransmission)
                pins.NoPin("subsurface", s.SubsurfaceWeight, k_Target, "dropped; Universal scatters through a medium, which needs a scale only a render can check");
        }

        /// <summary>
        /// Base colour x base weight; glass keeps only the part of the albedo that is not transmitted. Only the dielectric
        /// part transmits (glTF, OpenPBR): on a metal the albedo is the reflection's colour and stays, so a constant metalness
        /// scales the darkening down; a mapped one cannot per texel and leaves the dielectric rule.
        /// </summary>
        private static SurfaceInput? Albedo(SurfaceDescription s, float transmission, SurfaceInput? transmissionInput)
        {
            var color = s.BaseColor;
            var weight = s.BaseWeight?.ScalarOr(1) ?? 1;
            var metal = s.Metalness != null && s.Metalness.Texture == null ? ValueMath.Clamp01(s.Metalness.ScalarOr(0)) : 0;
            var factor = weight * (1 - ValueMath.Clamp01(transmission) * (1 - metal));
            if (color == null)
                return factor == 1 && s.BaseWeight?.Texture == null ? null : SurfaceInput.Color(0.8f * factor, 0.8f * factor, 0.8f * factor, s.BaseWeight?.Origin ?? transmissionInput!.Origin);
            return factor == 1 ? color : Scaled(color, factor);
        }

        /// <summary>
        /// Colour x weight as one channel. A textured weight over a constant colour becomes constant x texture (glTF
        /// transmissionFactor x transmissionTexture tinted by a constant); when both are textured the weight's constant part is used.
        /// </summary>
        internal static SurfaceInput Weighted(SurfaceInput? color, SurfaceInput? weight)
        {
            if (color == null) return weight!;
            if (weight == null) return color;
            if (weight.Texture != null && color.Texture == null && color.Constant != null)
            {
                var w = weight.ScalarOr(1);
                var c = color.Constant.Length >= 3 ? color.Constant : new[] { color.Constant[0], color.Constant[0], color.Constant[0] };
                return SurfaceInput.Product(new[] { c[0] * w, c[1] * w, c[2] * w }, weight.Texture, weight.Origin, weight.Note);
            }
            return Scaled(color, weight.ScalarOr(1));
        }

        internal static SurfaceInput Scaled(SurfaceInput input, float factor)
        {
            if (factor == 1) return input;
            var constant = input.Constant ?? new[] { 1f };
            var scaled = new float[constant.Length];
            for (var i = 0; i < scaled.Length; i++) scaled[i] = constant[i] * factor;
            return input.Texture != null ? SurfaceInput.Product(scaled, input.Texture, input.Origin, input.Note)
                : scaled.Length == 3 ? SurfaceInput.Color(scaled[0], scaled[1], scaled[2], input.Origin, input.Note)
                : SurfaceInput.Scalar(scaled[0], input.Origin, input.Note);
        }

        internal static bool IsWhite(SurfaceInput input)
        {
            if (input.Texture != null || input.Constant == null) return false;
            foreach (var c in input.Constant)
                if (c != 1f) return false;
            return true;
        }

    }
}

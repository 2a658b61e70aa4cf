
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Surface;
using MaterialConverter.Octane.Catalogue;
using MaterialConverter.Octane.Graph;

namespace MaterialConverter.Octane.Building
{
    /// <summary>The pins Universal and Standard surface share: opacity, bump, normal, displacement, emission, dispersion.</summary>
    internal static class SharedPins
    {
        private const int k_DispersionAbbe = 1;
        /// <summary>1/λF² − 1/λC² for the Fraunhofer F (486.1327 nm) and C (656.2725 nm) lines, in µm⁻², which define the Abbe number.</summary>
        private static readonly double s_FraunhoferSpread = 1 / (0.4861327 * 0.4861327) - 1 / (0.6562725 * 0.6562725);

        public static void Fill(NodePins pins, SurfaceDescription s, DiagnosticBag diagnostics, string targetName)
        {
            if (s.OpacityCutoff.HasValue) pins.Threshold("opacity", s.Opacity, s.OpacityCutoff.Value, "opacity");
            else pins.Scalar("opacity", s.Opacity, "opacity");

            if (s.Bump != null) Bump(pins, s.Bump);
            if (s.Normal != null) pins.Node("normal", pins.Textures.Normal(s.Normal, "normal map"));
            if (s.Displacement != null) Displacement(pins, s.Displacement);
            if (s.EmissionColor != null) Emission(pins, s);
            if (s.DoubleSided)
                diagnostics.Add(Severity.Info, OctaneBuildCodes.DoubleSidedIgnored, SourceLocation.None,
                    "The source marks the material double-sided; in Octane that is a property of the mesh, not of " + targetName + ".",
                    s.EmissionColor != null ? "wrote nothing for the surface (Octane renders both sides of a mesh by default); its emission is double-sided"
                        : "wrote nothing for it (Octane renders both sides of a mesh by default)");
        }

        /// <summary>
        /// A height map on <c>bump</c> with <c>bumpHeight</c>, the height a texture value of 1 stands for (2023.1;
        /// universal_material.py; no unit is stated, and the default 0.001 reads as a millimetre, so the converter writes metres).
        /// Older versions scale the bump by a legacy strength with no unit at all, so the height is reported, not guessed.
        /// </summary>
        private static void Bump(NodePins pins, BumpInput bump)
        {
            var image = pins.Textures.Scalar(bump.Texture.With(ColorSpace.Linear, bump.Texture.Channel), bump.Origin, "bump");
            if (image == null) return;
            pins.Node("bump", image);
            if (pins.Has("bumpHeight")) pins.Constant("bumpHeight", bump.Height, bump.Origin);
            else
                pins.Features.Substituted(Severity.Approximated, bump.Origin.Location, "bump height (bumpHeight came with 2023.1)",
                    "the bump map uses Octane's legacy bump strength; the source's height of " + OctaneText.Format(bump.Height) + " m is not applied");
        }

        /// <summary>
        /// Dispersion as an Abbe number (dispersionMode 1, 2023.1). Before that the coefficient is Cauchy's B (n = A + B / λ²;
        /// the pin's description), so the Abbe number V becomes B = (n − 1) / (V (1/λF² − 1/λC²)) with λ in µm: the only unit
        /// that puts real glasses (B ≈ 0.004 for V 64) inside that pin's 0..1 range.
        /// </summary>
        internal static void Dispersion(NodePins pins, SurfaceDescription s, string iorPin)
        {
            var abbe = s.TransmissionDispersionAbbe;
            if (abbe == null || abbe.ScalarOr(0) <= 0) return;
            if (pins.Has("dispersionMode", k_DispersionAbbe))
            {
                pins.Enum("dispersionMode", k_DispersionAbbe);
                pins.Constant("dispersion_coefficient_B", abbe, "dispersion Abbe number");
                return;
            }
            var ior = s.SpecularIor?.ScalarOr(1.5f) ?? 1.5f;
            var cauchy = (float)((ior - 1) / (abbe.ScalarOr(0) * s_FraunhoferSpread));
            pins.Constant("dispersion_coefficient_B", cauchy, abbe.Origin);
            pins.Features.Substituted(Severity.Approximated, abbe.Origin.Location, "Abbe-number dispersion (dispersionMode came with 2023.1)",
                "wrote Cauchy's B = " + OctaneText.Format(cauchy) + " µm² for Abbe number " + OctaneText.Format(abbe.ScalarOr(0)) + " at IOR " + OctaneText.Format(ior)
                + " (the " + iorPin + " pin), assuming Octane reads B in µm²");
        }

        private static void Displacement(NodePins pins, DisplacementInput displacement)
        {
            var image = pins.Textures.Scalar(displacement.Texture.With(ColorSpace.Linear, displacement.Texture.Channel), displacement.Origin, "displacement");
            if (image == null) return;
            var node = new OctaneNode(OctaneNodeTypes.TextureDisplacement, pins.Target.Name + " displacement");
            node.Connect("texture", image);
            var nodePins = pins.For(node);
            nodePins.Constant("amount", displacement.Amount, displacement.Origin);
            nodePins.Constant("black_level", displacement.MidLevel, displacement.Origin);
            pins.Add(node);
            pins.Node("displacement", node);
        }

        /// <summary>
        /// Texture emission (54) with surface brightness on and power = strength, as OTOY's own converter writes it
        /// (utils/converters/bsdf_principled.py). It emits from both sides only when the source material is double-sided:
        /// a single-sided source lights nothing behind its faces.
        /// </summary>
        private static void Emission(NodePins pins, SurfaceDescription s)
        {
            var node = new OctaneNode(OctaneNodeTypes.TextureEmission, pins.Target.Name + " emission");
            var emissionPins = pins.For(node);
            emissionPins.Color("efficiency or texture", s.EmissionColor, "emission colour");
            // A map that is missing (OCB001) with no factor beside it leaves nothing to emit; an empty pin would emit Octane's default.
            if (node.FindPin("efficiency or texture")?.Source == null) return;
            emissionPins.Constant("power", s.EmissionStrength != null ? s.EmissionStrength.ScalarOr(1) : 1f, s.EmissionStrength?.Origin ?? s.EmissionColor!.Origin);
            emissionPins.Bool("surfaceBrightness", true);
            if (s.DoubleSided) emissionPins.Bool("doubleSided", true);
            pins.Add(node);
            pins.Node("emission", node);
        }
    }
}

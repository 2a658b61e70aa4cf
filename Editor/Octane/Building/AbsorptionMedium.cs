using System;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Surface;
using MaterialConverter.Octane.Catalogue;
using MaterialConverter.Octane.Graph;

namespace MaterialConverter.Octane.Building
{
    /// <summary>
    /// Transmission colour at a depth (Standard Surface's transmission_color and transmission_depth, glTF's attenuationColor at
    /// attenuationDistance) as an Absorption medium (58) for Universal's <c>medium</c> pin, by Beer's law: white light that
    /// travels d metres keeps c of each channel, so the absorption coefficient is σ = −ln(c) / d per metre. The medium's
    /// absorption is σ × density (the node's <c>scale</c>, "Density" in OctaneBlender), so density = max σ and absorption =
    /// σ / density, a colour in 0..1; <c>invertAbsorption</c> is off so that the colour is absorption, not transparency
    /// (absorption.py). Light that crosses x metres then keeps exp(−σ x) = c^(x / d), as the source defines.
    /// </summary>
    internal static class AbsorptionMedium
    {
        /// <summary>A channel that keeps nothing would need an infinite coefficient; this much of it is kept instead (σ d ≈ 9.2).</summary>
        private const float k_SmallestTransmittance = 1e-4f;

        /// <summary>Whether <paramref name="s"/> asks for any absorption at a depth: a depth that is textured or above 0, with a colour that is not white.</summary>
        public static bool Absorbs(SurfaceDescription s)
        {
            var depth = s.TransmissionDepth;
            var color = s.TransmissionColor;
            return depth != null && (depth.Texture != null || depth.ScalarOr(0) > 0)
                && color != null && (color.Texture != null || color.Constant != null && Array.Exists(color.Constant, v => v < 1));
        }

        /// <summary>
        /// Whether <paramref name="s"/> asks for absorption inside a solid volume that a constant colour and depth can give: a
        /// depth above 0, a colour below white, and a surface that is not thin-walled (a thin wall has no inside).
        /// </summary>
        public static bool Applies(SurfaceDescription s)
        {
            var depth = s.TransmissionDepth;
            var color = s.TransmissionColor;
            return !s.ThinWalled && depth != null && depth.Texture == null && depth.ScalarOr(0) > 0
                && color != null && color.Texture == null && color.Constant != null && Array.Exists(color.Constant, v => v < 1);
        }

        /// <summary>The Absorption node for <paramref name="s"/> (see <see cref="Applies"/>), added to the graph.</summary>
        public static OctaneNode Build(NodePins pins, SurfaceDescription s)
        {
            var color = s.TransmissionColor!;
            var depth = s.TransmissionDepth!.ScalarOr(0);
            var c = color.Constant!.Length >= 3 ? color.Constant : new[] { color.Constant[0], color.Constant[0], color.Constant[0] };
            var sigma = new float[3];
            var clamped = false;
            for (var i = 0; i < 3; i++)
            {
                var kept = c[i] >= 1 ? 1 : c[i] < k_SmallestTransmittance || float.IsNaN(c[i]) ? k_SmallestTransmittance : c[i];
                clamped |= kept != c[i] && c[i] < 1;
                sigma[i] = (float)(-Math.Log(kept) / depth);
            }
            var density = Math.Max(sigma[0], Math.Max(sigma[1], sigma[2]));
            var node = new OctaneNode(OctaneNodeTypes.Absorption, pins.Target.Name + " absorption");
            node.SetPin("absorption", OctaneValueNodes.Rgb(sigma[0] / density, sigma[1] / density, sigma[2] / density));
            var medium = pins.For(node);
            medium.Constant("scale", density, color.Origin);
            medium.Bool("invertAbsorption", false);
            pins.Add(node);
            if (clamped)
                pins.Diagnostics.Add(Severity.Approximated, OctaneBuildCodes.ValueClamped, color.Origin.Location,
                    "The transmission colour " + OctaneText.Format(c) + " has a channel that lets no light through at " + OctaneText.Format(depth) + " m, which needs an infinite absorption.",
                    "absorbed all but " + OctaneText.Format(k_SmallestTransmittance) + " of that channel over the depth");
            return node;
        }
    }
}

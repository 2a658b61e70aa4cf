using System;
using MaterialConverter.Model.Options;

namespace MaterialConverter.Interpretation
{
    /// <summary>Which formula turns this material's exponent into roughness, and why: the outcome of the empirical-vs-PBR rule.</summary>
    internal sealed class RoughnessDecision
    {
        private RoughnessDecision(bool isPbr, string curveName, Func<double, double> toRoughness, string reason)
        {
            IsPbr = isPbr;
            CurveName = curveName;
            ToRoughness = toRoughness;
            Reason = reason;
        }

        public bool IsPbr { get; }
        public string CurveName { get; }
        public Func<double, double> ToRoughness { get; }
        public string Reason { get; }
        public string Interpretation => IsPbr ? "PBR" : "Empirical";

        /// <summary>
        /// Auto: PBR when the exporter is known to encode roughness, else empirical. Empirical: the user's curve.
        /// PBR: the exporter's inverse, or the user's curve when no known exporter wrote the file (<paramref name="fallbackNote"/> says so).
        /// </summary>
        public static RoughnessDecision Decide(EffectiveOptions options, ExponentEncoding? exporterEncoding, string exporterName, out string? fallbackNote)
        {
            fallbackNote = null;
            var curve = CurveOf(options);
            var curveName = RoughnessCurves.DisplayName(curve.kind);
            switch (options.Interpretation)
            {
                case SourceInterpretation.Empirical:
                    return new RoughnessDecision(false, curveName, curve.function, "interpretation set to Empirical");
                case SourceInterpretation.Pbr:
                    if (exporterEncoding != null)
                        return new RoughnessDecision(true, exporterEncoding.Name, exporterEncoding.ToRoughness, "interpretation set to PBR; " + exporterName + " encoding inverted");
                    fallbackNote = "interpretation is PBR but no known PBR exporter wrote this file (" + exporterName + "); used the " + curveName + " curve";
                    return new RoughnessDecision(true, curveName, curve.function, fallbackNote);
                default:
                    if (exporterEncoding != null)
                        return new RoughnessDecision(true, exporterEncoding.Name, exporterEncoding.ToRoughness, exporterName + " encodes roughness in the exponent");
                    return new RoughnessDecision(false, curveName, curve.function, "no PBR exporter detected (" + exporterName + ")");
            }
        }

        private static (RoughnessCurveKind kind, Func<double, double> function) CurveOf(EffectiveOptions options)
        {
            if (options.RoughnessCurve == RoughnessCurveKind.Custom && RoughnessCurves.CheckCustom(options.CustomCurve) != null)
                return (RoughnessCurveKind.Physical, RoughnessCurves.Physical);
            return (options.RoughnessCurve, RoughnessCurves.Get(options.RoughnessCurve, options.CustomCurve));
        }
    }
}

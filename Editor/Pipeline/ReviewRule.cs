using System.Collections.Generic;
using System.Globalization;
using MaterialConverter.Model.Diagnostics;

namespace MaterialConverter.Pipeline
{
    /// <summary>
    /// When a material is flagged "review suggested", for every format and every host (the window, <c>matconv</c>'s summary,
    /// report.json, the HTML report, batch mode): it has a diagnostic whose code asks for review in the
    /// <see cref="DiagnosticTable"/> (a judgement call a person should confirm: an interpretation assumed without evidence, a
    /// metal guessed from colours, a guessed normal-map convention, a normal map found in a bump slot, ...), or its appearance
    /// difference is above the review threshold. The difference counts once the preview has been drawn; without one, the codes
    /// alone decide. Losses and errors are not reasons: the material's status shows them.
    /// </summary>
    public static class ReviewRule
    {
        public static bool AsksForReview(MaterialResult result)
        {
            if (DifferenceAboveThreshold(result)) return true;
            foreach (var d in result.Diagnostics)
                if (DiagnosticTable.AsksForReview(d.Code)) return true;
            return false;
        }

        /// <summary>Why to review <paramref name="result"/>: each diagnostic that asks for it, then the difference when it is above the threshold; empty when nothing does.</summary>
        public static IReadOnlyList<string> Reasons(MaterialResult result)
        {
            var reasons = new List<string>();
            foreach (var d in result.Diagnostics)
            {
                if (!DiagnosticTable.AsksForReview(d.Code)) continue;
                var reason = d.Code + ": " + d.Message + (string.IsNullOrEmpty(d.Action) ? "" : " (" + d.Action + ")");
                if (!reasons.Contains(reason)) reasons.Add(reason);
            }
            if (DifferenceAboveThreshold(result))
                reasons.Add("the source and converted swatches differ by mean \u0394E00 " + result.Preview!.Difference!.Mean.ToString("0.0", CultureInfo.InvariantCulture)
                    + ", above the review threshold " + result.Preview.Threshold.ToString("0.0", CultureInfo.InvariantCulture));
            return reasons;
        }

        private static bool DifferenceAboveThreshold(MaterialResult result) => result.Preview?.ReviewSuggested == true;
    }
}

using System.Collections.Generic;
using System.IO;
using System.Linq;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Pipeline;

namespace MaterialConverter.Cli
{
    /// <summary>The human-readable end of a convert run: per file, per material status, and the diagnostics that matter.</summary>
    public static class ConsoleSummary
    {
        public static void Write(IReadOnlyList<FileResult> files, IReadOnlyDictionary<MaterialResult, string> outputs, string root, bool quiet, TextWriter output)
        {
            int materials = 0, written = 0, approximated = 0, lost = 0, errors = 0, review = 0;
            foreach (var file in files)
            {
                var fileErrors = file.Diagnostics.Where(d => d.Severity == Severity.Error).ToList();
                if (!quiet || fileErrors.Count > 0)
                    output.WriteLine(file.Path + " (" + file.Format + (file.Exporter != null ? ", " + file.Exporter : "") + "): "
                        + file.Materials.Count + " material(s)");
                foreach (var d in quiet ? fileErrors : file.Diagnostics.Where(d => d.Severity >= Severity.Lost).ToList()) output.WriteLine("  " + d);
                foreach (var material in file.Materials)
                {
                    materials++;
                    if (outputs.ContainsKey(material)) written++;
                    var a = material.Diagnostics.CountOf(Severity.Approximated);
                    var l = material.Diagnostics.CountOf(Severity.Lost);
                    var e = material.Diagnostics.CountOf(Severity.Error);
                    approximated += a;
                    lost += l;
                    errors += e;
                    var asksForReview = ReviewRule.AsksForReview(material);
                    if (asksForReview) review++;
                    if (quiet && e == 0) continue;
                    var status = e > 0 ? "error" : l > 0 ? "lost " + l : a > 0 ? "approx " + a : "ok";
                    var used = material.IsUsed == false ? ", unused" : "";
                    output.WriteLine("  " + status.PadRight(9) + " " + material.Source.Name + " [" + material.Surface.Flavour + ", " + material.Surface.Interpretation
                        + (material.Surface.RoughnessCurve != null ? ", " + material.Surface.RoughnessCurve : "") + used + "]" + (asksForReview ? " review suggested" : "")
                        + (outputs.TryGetValue(material, out var path) ? " -> " + path : " (not written)"));
                    foreach (var d in material.Diagnostics.Where(d => d.Severity >= (quiet ? Severity.Error : Severity.Lost))) output.WriteLine("      " + d);
                    if (!quiet) foreach (var reason in ReviewRule.Reasons(material)) output.WriteLine("      review: " + reason);
                }
            }
            output.WriteLine(materials + " material(s) from " + files.Count + " file(s): " + written + " written to " + root
                + "; " + approximated + " approximated, " + lost + " lost, " + errors + " error(s); " + review + " with review suggested. Details: " + Path.Combine(root, ConvertCommand.ReportFileName));
        }
    }
}

using System.Collections.Generic;
using System.IO;
using System.Linq;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Pipeline;

namespace MaterialConverter.Cli
{
    /// <summary>
    /// The human-readable end of a convert run: per file, per material status, and the diagnostics that matter. Files are
    /// added as the run hands them over (their text kept, not the files), and the whole is printed at the end.
    /// </summary>
    public sealed class ConsoleSummary
    {
        private readonly bool m_Quiet;
        private readonly StringWriter m_Text = new StringWriter();
        private int m_Files, m_Materials, m_Written, m_Approximated, m_Lost, m_Errors, m_Review;

        public ConsoleSummary(bool quiet)
        {
            m_Quiet = quiet;
        }

        public static void Write(IReadOnlyList<FileResult> files, IReadOnlyDictionary<MaterialResult, string> outputs, string root, bool quiet, TextWriter output)
        {
            var summary = new ConsoleSummary(quiet);
            foreach (var file in files) summary.Add(file, outputs);
            summary.Write(root, output);
        }

        public void Add(FileResult file, IReadOnlyDictionary<MaterialResult, string> outputs)
        {
            var quiet = m_Quiet;
            var output = m_Text;
            m_Files++;
            var fileErrors = file.Diagnostics.Where(d => d.Severity == Severity.Error).ToList();
            if (!quiet || fileErrors.Count > 0)
                output.WriteLine(file.Path + " (" + file.Format + (file.Exporter != null ? ", " + file.Exporter : "") + "): "
                    + file.Materials.Count + " material(s)");
            foreach (var d in quiet ? fileErrors : file.Diagnostics.Where(d => d.Severity >= Severity.Lost).ToList()) output.WriteLine("  " + d);
            foreach (var material in file.Materials)
            {
                m_Materials++;
                if (outputs.ContainsKey(material)) m_Written++;
                var a = material.Diagnostics.CountOf(Severity.Approximated);
                var l = material.Diagnostics.CountOf(Severity.Lost);
                var e = material.Diagnostics.CountOf(Severity.Error);
                m_Approximated += a;
                m_Lost += l;
                m_Errors += e;
                var asksForReview = ReviewRule.AsksForReview(material);
                if (asksForReview) m_Review++;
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

        public void Write(string root, TextWriter output)
        {
            output.Write(m_Text.ToString());
            output.WriteLine(m_Materials + " material(s) from " + m_Files + " file(s): " + m_Written + " written to " + root
                + "; " + m_Approximated + " approximated, " + m_Lost + " lost, " + m_Errors + " error(s); " + m_Review + " with review suggested. Details: " + Path.Combine(root, ConvertCommand.ReportFileName));
        }
    }
}

using System.Collections.Generic;
using System.Linq;
using MaterialConverter.Model.Diagnostics;
using NUnit.Framework;

namespace MaterialConverter.Tests
{
    /// <summary>The runtime half of the table's check: diagnostics a run produced carry the severity their code has in the table.</summary>
    public static class DiagnosticTableAssert
    {
        /// <summary>"where: severity CODE" for each diagnostic whose code has no row or another severity than its row's.</summary>
        public static IEnumerable<string> Mismatches(IEnumerable<Diagnostic> diagnostics, string where)
        {
            foreach (var d in diagnostics)
            {
                if (!DiagnosticTable.TryGet(d.Code, out var row)) yield return where + ": " + d.Code + " has no row in the table (" + d + ")";
                else if (row.Severity != d.Severity) yield return where + ": " + d.Code + " raised as " + d.Severity + ", the table says " + row.Severity + " (" + d + ")";
            }
        }

        public static void Conform(IEnumerable<Diagnostic> diagnostics, string where)
            => Assert.That(Mismatches(diagnostics, where).ToList(), Is.Empty);
    }
}

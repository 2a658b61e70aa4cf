namespace MaterialConverter.Model.Diagnostics
{
    /// <summary>One code of <see cref="DiagnosticTable"/>: what it always weighs, whether it asks for review, and where the manual explains it.</summary>
    public sealed class DiagnosticRow
    {
        public DiagnosticRow(string code, Severity severity, bool asksForReview, string page)
        {
            Code = code;
            Severity = severity;
            AsksForReview = asksForReview;
            Page = page;
        }

        public string Code { get; }
        /// <summary>The one severity every diagnostic with this code has.</summary>
        public Severity Severity { get; }
        /// <summary>The code marks a judgement call a person should confirm (a guessed convention, an inferred value).</summary>
        public bool AsksForReview { get; }
        /// <summary>The page of Documentation~ whose table has the code's row.</summary>
        public string Page { get; }

        public override string ToString() => Code + " " + Severity.ToString().ToLowerInvariant() + (AsksForReview ? " (review)" : "") + " " + Page;
    }
}

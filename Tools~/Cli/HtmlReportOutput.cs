using System.Collections.Generic;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Pipeline;
using MaterialConverter.Report;

namespace MaterialConverter.Cli
{
    /// <summary>
    /// <c>--report FILE.html</c>: the HTML report written as the run's files arrive (<see cref="HtmlReportWriter"/>), its
    /// section pages and swatch files (<see cref="SwatchFiles"/>) beside it in <c>FILE_files/</c>, everything through the
    /// manifest like every other output, so it never replaces a file matconv did not write. At the end, the pages and
    /// swatches of an earlier report that this run did not write again are removed.
    /// </summary>
    public sealed class HtmlReportOutput
    {
        private readonly OutputManifest m_Manifest;
        private readonly string m_Page;
        private readonly string m_Folder;
        private readonly bool m_Force;
        private readonly HtmlReportWriter m_Writer;
        private Diagnostic? m_Problem;

        private HtmlReportOutput(OutputManifest manifest, string page, bool force)
        {
            m_Manifest = manifest;
            m_Page = page;
            m_Folder = HtmlReport.FilesFolder(page);
            m_Force = force;
            Swatches = new SwatchFiles(manifest, m_Folder, force);
            m_Writer = new HtmlReportWriter(HtmlReport.DefaultTitle, HtmlReport.FilesFolder(System.IO.Path.GetFileName(page)),
                (name, html) => Keep(m_Manifest.Write(m_Folder + "/" + name, System.Text.Encoding.UTF8.GetBytes(html), m_Force)));
        }

        /// <summary>The report at <paramref name="path"/> (relative to the output folder, or absolute inside it), or null with why not.</summary>
        public static HtmlReportOutput? Create(OutputManifest manifest, string root, string path, bool force, out Diagnostic? problem)
        {
            var relative = RelativePath(root, path);
            problem = relative == null
                ? new Diagnostic(Severity.Error, ConversionCodes.OutputFailed, new SourceLocation(path),
                    "the HTML report must be written inside the output folder", "not written; give a name such as report.html")
                : null;
            return relative == null ? null : new HtmlReportOutput(manifest, relative, force);
        }

        /// <summary>The report's path relative to the output folder (forward slashes), or null when it would leave it.</summary>
        private static string? RelativePath(string root, string path)
        {
            var relative = System.IO.Path.IsPathRooted(path) ? System.IO.Path.GetRelativePath(root, path) : path;
            relative = relative.Replace('\\', '/');
            if (relative.StartsWith("../", System.StringComparison.Ordinal) || relative == ".." || System.IO.Path.IsPathRooted(relative)) return null;
            return relative;
        }

        /// <summary>Where the previews put their swatches.</summary>
        public SwatchFiles Swatches { get; }

        public void Add(FileResult file, IReadOnlyDictionary<MaterialResult, string> outputs) => m_Writer.Add(file, outputs);

        /// <summary>Writes the main page, removes what an earlier report left, and returns the first problem, or null.</summary>
        public Diagnostic? Finish()
        {
            Keep(m_Manifest.Write(m_Page, System.Text.Encoding.UTF8.GetBytes(m_Writer.Finish()), m_Force));
            m_Manifest.RemoveStale(m_Folder);
            return m_Problem;
        }

        private void Keep(Diagnostic? problem) => m_Problem ??= problem;
    }
}

using System;
using System.Collections.Generic;
using System.Text;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Pipeline;

namespace MaterialConverter.Report
{
    /// <summary>
    /// Writes the HTML report (<see cref="HtmlReport"/>) as a run's files arrive, so a run holds at most one page of
    /// materials for it however many it converts: each material's summary row is kept as text, its section is rendered
    /// with the next <see cref="HtmlReport.MaterialsPerPage"/>; when more arrive, those sections go to a page of their own
    /// (<c>report_files/part-0001.html</c>, ...) through the host's callback. A run that never fills a page has every
    /// section on the main page. Swatch files are linked below the files folder.
    /// </summary>
    public sealed class HtmlReportWriter
    {
        private readonly string m_Title;
        private readonly string m_FilesFolder;
        private readonly Action<string, string>? m_WritePart;
        private readonly List<Pending> m_Pending = new List<Pending>();
        private readonly List<Row> m_Rows = new List<Row>();
        private readonly List<KeyValuePair<string, DiagnosticBag>> m_FileDiagnostics = new List<KeyValuePair<string, DiagnosticBag>>();
        private int m_Files;
        private int m_Review;
        private double? m_Threshold;
        private int m_Parts;

        /// <param name="filesFolder">The folder of swatch files and section pages, relative to the main page ("report_files").</param>
        /// <param name="writePart">Takes a section page: its name within that folder ("part-0001.html") and its text; null keeps every section on the main page.</param>
        public HtmlReportWriter(string title, string filesFolder, Action<string, string>? writePart)
        {
            m_Title = title;
            m_FilesFolder = filesFolder.Length == 0 || filesFolder.EndsWith("/", StringComparison.Ordinal) ? filesFolder : filesFolder + "/";
            m_WritePart = writePart;
        }

        /// <summary>Adds a file's materials, in the order the report lists them; <paramref name="outputs"/> maps the written ones to their .ocs path.</summary>
        public void Add(FileResult file, IReadOnlyDictionary<MaterialResult, string> outputs)
        {
            m_Files++;
            if (file.Diagnostics.Count > 0) m_FileDiagnostics.Add(new KeyValuePair<string, DiagnosticBag>(file.Path, file.Diagnostics));
            foreach (var material in file.Materials)
            {
                if (m_WritePart != null && m_Pending.Count == HtmlReport.MaterialsPerPage) WritePart(true);
                var output = outputs.TryGetValue(material, out var path) ? path : null;
                if (ReviewRule.AsksForReview(material)) m_Review++;
                if (material.Preview != null) m_Threshold = material.Preview.Threshold;
                m_Rows.Add(new Row(material.Source.Name, m_Parts, HtmlReport.RowAfterLink(file, material, output)));
                m_Pending.Add(new Pending(file, material, output));
            }
        }

        /// <summary>Writes the last section page, when there are pages, and returns the main page.</summary>
        public string Finish()
        {
            var inline = m_Parts == 0;
            if (!inline) WritePart(false);
            var html = new StringBuilder(64 * 1024 + m_Rows.Count * 700 + (inline ? m_Pending.Count * 40 * 1024 : 0));
            HtmlReport.Head(html, m_Title);
            HtmlReport.Header(html, m_Title, m_Rows.Count, m_Files, m_Review, m_Threshold);
            HtmlReport.SummaryStart(html);
            for (var i = 0; i < m_Rows.Count; i++)
            {
                var row = m_Rows[i];
                HtmlReport.RowStart(html, row.Name);
                if (!inline) html.Append(m_FilesFolder).Append(HtmlReport.PartName(row.Part));
                html.Append("#m").Append(i + 1).Append("\">").Append(row.AfterLink);
            }
            HtmlReport.SummaryEnd(html);
            if (inline) Sections(html, m_FilesFolder);
            HtmlReport.FileDiagnostics(html, m_FileDiagnostics);
            html.Append("</body>\n</html>\n");
            return html.ToString();
        }

        /// <summary>The pending sections as a page of their own, with links to the summary and the neighbouring pages.</summary>
        private void WritePart(bool more)
        {
            var first = m_Rows.Count - m_Pending.Count;
            var last = m_Rows.Count;
            var html = new StringBuilder(64 * 1024 + m_Pending.Count * 40 * 1024);
            HtmlReport.Head(html, m_Title + " \u2014 materials " + (first + 1) + "\u2013" + last);
            html.Append("<header>\n<h1>").Append(HtmlText.Escape(m_Title)).Append("</h1>\n<p class=\"meta\">Materials ").Append(first + 1).Append("\u2013").Append(last)
                .Append(" \u00B7 <a href=\"../").Append(HtmlText.Escape(MainPageName)).Append("#summary\">summary</a>");
            if (m_Parts > 0) html.Append(" \u00B7 <a href=\"").Append(HtmlReport.PartName(m_Parts - 1)).Append("\">previous</a>");
            if (more) html.Append(" \u00B7 <a href=\"").Append(HtmlReport.PartName(m_Parts + 1)).Append("\">next</a>");
            html.Append("</p>\n</header>\n");
            Sections(html, "");
            html.Append("</body>\n</html>\n");
            m_WritePart!(HtmlReport.PartName(m_Parts), html.ToString());
            m_Parts++;
            m_Pending.Clear();
        }

        /// <summary>The main page's file name, which section pages link back to: the files folder's name without "_files".</summary>
        private string MainPageName
        {
            get
            {
                var folder = m_FilesFolder.TrimEnd('/');
                folder = folder.Substring(folder.LastIndexOf('/') + 1);
                return (folder.EndsWith("_files", StringComparison.Ordinal) ? folder.Substring(0, folder.Length - "_files".Length) : folder) + ".html";
            }
        }

        private void Sections(StringBuilder html, string swatchPrefix)
        {
            var first = m_Rows.Count - m_Pending.Count;
            for (var i = 0; i < m_Pending.Count; i++)
                HtmlReport.Material(html, first + i, m_Pending[i].File, m_Pending[i].Material, m_Pending[i].Output, swatchPrefix);
        }

        private readonly struct Row
        {
            public Row(string name, int part, string afterLink)
            {
                Name = name;
                Part = part;
                AfterLink = afterLink;
            }

            public string Name { get; }
            public int Part { get; }
            public string AfterLink { get; }
        }

        private readonly struct Pending
        {
            public Pending(FileResult file, MaterialResult material, string? output)
            {
                File = file;
                Material = material;
                Output = output;
            }

            public FileResult File { get; }
            public MaterialResult Material { get; }
            public string? Output { get; }
        }
    }
}

using System;
using System.Collections.Generic;
using System.IO;

namespace MaterialConverter.Pipeline
{
    /// <summary>
    /// Writes report.json (<see cref="ConversionReport"/>) as a run's files arrive, holding none of them: each file's entry
    /// goes as text to a store the host gives (a temporary file), the summary is counted on the way, and
    /// <see cref="Finish"/> writes the report with the entries read back from the store. The text is exactly
    /// <c>ConversionReport.ToText(ConversionReport.Build(...))</c>.
    /// </summary>
    public sealed class ConversionReportWriter
    {
        /// <summary>The line break Newtonsoft's indented text uses on this platform.</summary>
        private static readonly string NewLine = Environment.NewLine;
        private readonly TextWriter m_Entries;
        private readonly ConversionReport.Tally m_Tally = new ConversionReport.Tally();
        private bool m_Any;

        /// <param name="entries">Where the file entries are kept until <see cref="Finish"/>; read back from its start there.</param>
        public ConversionReportWriter(TextWriter entries)
        {
            m_Entries = entries;
        }

        public void Add(FileResult file, IReadOnlyDictionary<MaterialResult, string> outputs)
        {
            m_Tally.Add(file);
            m_Entries.Write(m_Any ? "," + NewLine + "    " : "    ");
            m_Entries.Write(ConversionReport.FileEntryText(file, outputs));
            m_Any = true;
        }

        /// <summary>Writes the whole report to <paramref name="report"/>; <paramref name="entries"/> reads back what the store was given.</summary>
        public void Finish(TextWriter report, TimeSpan total, TextReader entries)
        {
            m_Entries.Flush();
            report.Write("{" + NewLine + "  \"schema\": " + ConversionReport.SchemaVersion + "," + NewLine + "  \"tool\": \"matconv\"," + NewLine + "  \"summary\": ");
            report.Write(ConversionReport.Indented(m_Tally.ToJson(total), "  "));
            if (!m_Any)
            {
                report.Write("," + NewLine + "  \"files\": []" + NewLine + "}");
                return;
            }
            report.Write("," + NewLine + "  \"files\": [" + NewLine);
            var buffer = new char[1 << 16];
            int read;
            while ((read = entries.Read(buffer, 0, buffer.Length)) > 0) report.Write(buffer, 0, read);
            report.Write(NewLine + "  ]" + NewLine + "}");
        }
    }
}

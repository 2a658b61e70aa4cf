using System;
using System.Collections.Generic;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Pipeline;
using MaterialConverter.Preview;

namespace MaterialConverter.Cli
{
    /// <summary>
    /// The HTML report's swatch folder (<c>report_files/swatches/</c>): each swatch is written there the moment it is
    /// drawn, named by its content (the first 16 hex digits of its SHA-256), so the same swatch is one file however many
    /// materials show it, and the name does not depend on which thread drew it first. Writes go through the
    /// <see cref="OutputManifest"/> like every output. Thread-safe.
    /// </summary>
    public sealed class SwatchFiles : ISwatchStore
    {
        public const string Folder = "swatches";

        private readonly OutputManifest m_Manifest;
        private readonly string m_FilesFolder;
        private readonly bool m_Force;
        private readonly HashSet<string> m_Written = new HashSet<string>(StringComparer.Ordinal);
        private readonly List<Diagnostic> m_Problems = new List<Diagnostic>();

        /// <param name="filesFolder">The report's folder, relative to the output folder (<see cref="MaterialConverter.Report.HtmlReport.FilesFolder"/>).</param>
        public SwatchFiles(OutputManifest manifest, string filesFolder, bool force)
        {
            m_Manifest = manifest;
            m_FilesFolder = filesFolder;
            m_Force = force;
        }

        /// <summary>Swatches that could not be written, each once.</summary>
        public IReadOnlyList<Diagnostic> Problems
        {
            get
            {
                lock (m_Problems) return m_Problems.ToArray();
            }
        }

        /// <summary>"swatches/" and the first 16 hex digits of the PNG's SHA-256 (<see cref="ContentHash"/>).</summary>
        public static string NameOf(byte[] png) => Folder + "/" + ContentHash.Of(png).Substring(0, 16) + ".png";

        public string Store(byte[] png)
        {
            var name = NameOf(png);
            lock (m_Written)
                if (!m_Written.Add(name)) return name;
            var problem = m_Manifest.Write(m_FilesFolder + "/" + name, png, m_Force);
            if (problem != null) lock (m_Problems) m_Problems.Add(problem);
            return name;
        }
    }
}

using System;
using System.Collections.Generic;
using System.Text;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Source;

namespace MaterialConverter.Readers.Mtl
{
    /// <summary>
    /// The MTL grammar applied to decoded text in one pass: lines from <see cref="MtlLineReader"/>, keywords from the
    /// statement table (<see cref="MtlKeyword"/>), values by <see cref="MtlValueStatement"/>, maps by
    /// <see cref="MtlMapStatement"/>; this type builds the materials. Every problem is recorded with file:line:column and
    /// parsing goes on with the next line.
    /// <para>
    /// Decisions worth knowing: a material name is the rest of the newmtl line, trimmed, '#' included (3ds Max names
    /// materials "Material #25"). In value statements a '#' that starts a word begins a comment. Comment lines before the
    /// first statement are the header, from which the exporter is recognised (<see cref="WavefrontExporter"/>).
    /// </para>
    /// </summary>
    internal sealed class MtlParser
    {
        private readonly MtlLibrary m_Library;
        private readonly MtlReaderOptions m_Options;
        private readonly MtlLineReader m_Lines;
        private readonly MtlValueStatement m_Values = new MtlValueStatement();
        private readonly MtlMapStatement m_Maps = new MtlMapStatement();
        private readonly Dictionary<string, int> m_NameCounts = new Dictionary<string, int>(StringComparer.Ordinal);
        private readonly StringBuilder m_Header = new StringBuilder();

        private MtlLine m_Line = null!;
        private bool m_SeenStatement;
        private bool m_Stopped;
        private SourceMaterial? m_Material;
        private Dictionary<string, Repeated>? m_Repeated;
        private int m_OrphanCount;
        private SourceLocation? m_FirstOrphan;
        private string m_FirstOrphanKeyword = "";

        private readonly Func<string, bool>? m_FileExists;

        /// <param name="fileExists">Whether a map's name as written names a file (names with spaces); null never asks.</param>
        public MtlParser(string text, MtlLibrary library, MtlReaderOptions options, Func<string, bool>? fileExists = null)
        {
            m_Library = library;
            m_Options = options;
            m_FileExists = fileExists;
            m_Lines = new MtlLineReader(text, library.FileName, options.MaxLineLength);
        }

        public void Parse()
        {
            while (!m_Stopped && m_Lines.MoveNext())
            {
                m_Line = m_Lines.Line;
                if (m_Lines.TooLongLength > 0)
                    Report(Severity.Error, MtlCodes.LineTooLong, SourceLocation.At(m_Library.FileName, m_Line.Number, 1),
                        "line is " + m_Lines.TooLongLength + " characters long; the limit is " + m_Options.MaxLineLength, "skipped the line");
                else ProcessLine();
            }
            m_Library.LineCount = m_Lines.PhysicalLineCount;
            if (!m_SeenStatement) FinishHeader();
            FinishMaterial();
            if (m_OrphanCount > 0)
                m_Library.Diagnostics.Add(new Diagnostic(Severity.Lost, MtlCodes.StatementBeforeNewmtl, m_FirstOrphan ?? SourceLocation.None,
                    m_OrphanCount + " statement(s) before the first newmtl belong to no material (first: '" + m_FirstOrphanKeyword + "')", "ignored them", m_OrphanCount));
        }

        private void Report(Severity severity, string code, SourceLocation location, string message, string? action = null)
            => (m_Material?.Diagnostics ?? m_Library.Diagnostics).Add(severity, code, location, message, action);

        private void ProcessLine()
        {
            var line = m_Line;
            var p = line.SkipBlanks(line.Start);
            if (p >= line.End) return;
            if (line.Text[p] == '#')
            {
                if (!m_SeenStatement)
                {
                    if (m_Header.Length > 0) m_Header.Append('\n');
                    m_Header.Append(line.Text, p, line.TrimEnd(p, line.End) - p);
                }
                return;
            }
            var keywordEnd = line.WordEnd(p);
            if (!m_SeenStatement)
            {
                m_SeenStatement = true;
                FinishHeader();
            }
            var word = line.Slice(p, keywordEnd);
            var keyword = MtlKeyword.Find(word);
            var args = line.SkipBlanks(keywordEnd);
            if (keyword != null && keyword.Kind == MtlStatementKind.NewMaterial)
            {
                NewMaterial(p, args);
                return;
            }
            if (keyword == null && m_Options.DetectMisspelledNewmtl && MtlMisspelledNewmtl.Matches(word, line.TrimEnd(args, line.End) > args, out var glued))
            {
                NewMaterial(p, glued ? p + MtlMisspelledNewmtl.KeywordLength : args, word.ToString());
                return;
            }
            if (m_Material == null)
            {
                if (m_OrphanCount++ == 0)
                {
                    m_FirstOrphan = line.Location(p);
                    m_FirstOrphanKeyword = line.Substring(p, keywordEnd);
                }
                return;
            }
            if (keyword == null) Unknown(p, keywordEnd, args);
            else if (keyword.Kind == MtlStatementKind.Texture) Texture(keyword.Canonical, keyword.IsPbr, p, args);
            else m_Values.Read(line, keyword, p, args, m_Material);
        }

        private void FinishHeader()
        {
            m_Library.HeaderComment = m_Header.ToString();
            m_Library.Exporter = WavefrontExporter.Merge(WavefrontExporter.Detect(m_Library.HeaderComment), m_Options.ExporterHint);
        }

        private void NewMaterial(int keywordPos, int nameStart, string? misspelling = null)
        {
            var name = m_Line.Substring(nameStart, m_Line.TrimEnd(nameStart, m_Line.End));
            FinishMaterial();
            var location = m_Line.Location(keywordPos);
            if (m_Library.Materials.Count >= m_Options.MaxMaterials)
            {
                m_Library.Diagnostics.Add(Severity.Error, MtlCodes.TooManyMaterials, location,
                    "more than " + m_Options.MaxMaterials + " materials", "stopped reading; material '" + name + "' and everything after it were not read");
                m_Stopped = true;
                return;
            }
            var material = new SourceMaterial(name, MtlReader.Format, location)
            {
                Flavour = MtlReader.ClassicFlavour,
                Exporter = m_Library.Exporter?.DisplayName,
            };
            m_Library.Materials.Add(material);
            m_Material = material;
            if (misspelling != null)
                Report(Severity.Approximated, MtlCodes.MisspelledNewmtl, location,
                    "'" + misspelling + "' is not an MTL keyword; it looks like a misspelled newmtl", "started a new material '" + name + "' so the previous one does not take its statements");
            if (m_NameCounts.TryGetValue(name, out var seen))
            {
                material.DuplicateIndex = seen;
                Report(Severity.Info, MtlCodes.DuplicateName, location,
                    "material '" + name + "' is defined " + (seen + 1) + " times", "kept both (duplicate #" + seen + "); usemtl finds the first");
            }
            m_NameCounts[name] = seen + 1;
            if (name.Length == 0) Report(Severity.Info, MtlCodes.EmptyName, location, "newmtl without a name", "kept the material with an empty name");
        }

        private void FinishMaterial()
        {
            if (m_Material != null && m_Repeated != null)
                foreach (var entry in m_Repeated.Values)
                    m_Material.Diagnostics.Add(new Diagnostic(Severity.Info, entry.Code, entry.Location, entry.Message, entry.Action, entry.Count));
            m_Material = null;
            m_Repeated = null;
        }

        /// <summary>Counts a diagnostic reported once per keyword and material (unknown statements), located at its first use.</summary>
        private void Repeat(string key, string code, SourceLocation location, string message, string action)
        {
            m_Repeated ??= new Dictionary<string, Repeated>(StringComparer.OrdinalIgnoreCase);
            if (m_Repeated.TryGetValue(key, out var entry)) entry.Count++;
            else m_Repeated[key] = new Repeated(code, location, message, action);
        }

        private void Unknown(int keywordPos, int keywordEnd, int args)
        {
            var keyword = m_Line.Substring(keywordPos, keywordEnd);
            var location = m_Line.Location(keywordPos);
            if (keyword.StartsWith("map_", StringComparison.OrdinalIgnoreCase) && keyword.Length > 4)
            {
                Repeat(keyword, MtlCodes.UnknownMapStatement, location, "unknown map statement '" + keyword + "'", "kept it as a texture in slot '" + keyword + "'");
                Texture(keyword, false, keywordPos, args);
                return;
            }
            m_Material!.Properties.Add(new SourceProperty(keyword, SourceValue.Of(m_Line.Substring(args, m_Line.ValueEnd(args))), location));
            Repeat(keyword, MtlCodes.UnknownStatement, location, "unknown statement '" + keyword + "'", "kept it as a text property");
        }

        private void Texture(string slot, bool isPbr, int keywordPos, int args)
        {
            var material = m_Material!;
            var texture = m_Maps.Read(m_Line, slot, keywordPos, args, material.Diagnostics, m_FileExists);
            if (texture == null) return;
            material.Textures.Add(texture);
            material.Properties.Add(new SourceProperty(slot, SourceValue.Of(texture.PathAsWritten), m_Line.Location(keywordPos)));
            if (isPbr) material.Flavour = MtlReader.PbrFlavour;
        }

        /// <summary>A diagnostic reported once per keyword and material with a repeat count.</summary>
        private sealed class Repeated
        {
            public Repeated(string code, SourceLocation location, string message, string action)
            {
                Code = code;
                Location = location;
                Message = message;
                Action = action;
            }

            public string Code { get; }
            public SourceLocation Location { get; }
            public string Message { get; }
            public string Action { get; }
            public int Count { get; set; } = 1;
        }
    }
}

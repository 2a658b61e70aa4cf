using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text.RegularExpressions;
using MaterialConverter.Model.Diagnostics;
using NUnit.Framework;

namespace MaterialConverter.Tests
{
    /// <summary>
    /// What the package's source text and manual say about diagnostic codes, read from the files themselves so the optional
    /// FBX SDK reader, the editor layer and the dotnet tools count as much as the core: every code constant of every
    /// <c>*Codes</c> class, every severity a call site writes beside a code, and every row of the manual's code tables.
    /// </summary>
    public static class DiagnosticSources
    {
        /// <summary>The folders whose C# raises diagnostics: the package's Editor tree and the dotnet tools that add their own.</summary>
        public static readonly string[] SourceFolders = { "Editor", "Tools~/UnityYaml", "Tools~/Cli" };

        public sealed class CodeConstant
        {
            public CodeConstant(string className, string name, string code, string file)
            {
                ClassName = className;
                Name = name;
                Code = code;
                File = file;
            }

            public string ClassName { get; }
            public string Name { get; }
            public string Code { get; }
            public string File { get; }
            public string Reference => ClassName + "." + Name;
            public override string ToString() => Reference + " = " + Code;
        }

        /// <summary>A severity a call site gives a code, at <see cref="Where"/> (package-relative file:line).</summary>
        public sealed class Site
        {
            public Site(string code, Severity severity, string where)
            {
                Code = code;
                Severity = severity;
                Where = where;
            }

            public string Code { get; }
            public Severity Severity { get; }
            public string Where { get; }
            public override string ToString() => Where + ": " + Severity + " " + Code;
        }

        /// <summary>A row of a code table in Documentation~: its code, the severity cell as written, the page and line.</summary>
        public sealed class ManualRow
        {
            public ManualRow(string code, string severity, string page, int line)
            {
                Code = code;
                Severity = severity;
                Page = page;
                Line = line;
            }

            public string Code { get; }
            public string Severity { get; }
            public string Page { get; }
            public int Line { get; }
            /// <summary>A retired code keeps its row, with "—" for its severity, so its number is never given out again.</summary>
            public bool IsRetired => Severity == "\u2014";
            public override string ToString() => Page + ":" + Line + " " + Code + " " + Severity;
        }

        private static readonly Regex s_CodesClass = new Regex(@"static\s+class\s+(\w+Codes)\b");
        private static readonly Regex s_Constant = new Regex("public\\s+const\\s+string\\s+(\\w+)\\s*=\\s*\"(\\w+)\"");
        private static readonly Regex s_ManualRow = new Regex(@"^\|\s*([A-Z]+[0-9]{3})\s*\|\s*([^|]*?)\s*\|");

        // A severity beside a code: "Severity.X, XCodes.Y", either side possibly a conditional of two ("c ? Severity.A : Severity.B").
        private static readonly Regex s_Pair = new Regex(
            @"(?:\?\s*Severity\.(?<s1>\w+)\s*:\s*Severity\.(?<s2>\w+)|\bSeverity\.(?<s0>\w+))\s*,\s*"
            + @"(?:(?<c0>\w+Codes\.\w+)\b(?!\s*[?:(])|[^;]*?\?\s*(?<c1>\w+Codes\.\w+)\s*:\s*(?<c2>\w+Codes\.\w+))");

        // A method taking the code to raise: "Name(..., string code, ...)" without a severity parameter of its own.
        private static readonly Regex s_Helper = new Regex(@"\b(?<name>\w+)\s*\((?<parameters>[^()]*\bstring\s+code\b[^()]*)\)\s*(?<body>=>|\{)");
        private static readonly Regex s_SeverityOfCode = new Regex(@"\bSeverity\.(\w+)\s*,\s*code\b");
        private static readonly Regex s_CodeConstantUse = new Regex(@"\b(\w+Codes\.\w+)\b");

        private static List<string>? s_Files;

        /// <summary>Every C# file of <see cref="SourceFolders"/>, package-relative with '/' separators.</summary>
        public static IReadOnlyList<string> Files()
        {
            if (s_Files != null) return s_Files;
            var files = new List<string>();
            foreach (var folder in SourceFolders)
            {
                var full = Path.Combine(TestPaths.PackageRoot, folder);
                files.AddRange(Directory.EnumerateFiles(full, "*.cs", SearchOption.AllDirectories)
                    .Where(f => !f.Contains(Path.DirectorySeparatorChar + "bin" + Path.DirectorySeparatorChar) && !f.Contains(Path.DirectorySeparatorChar + "obj" + Path.DirectorySeparatorChar))
                    .Select(f => f.Substring(TestPaths.PackageRoot.Length + 1).Replace('\\', '/')));
            }
            files.Sort(StringComparer.Ordinal);
            return s_Files = files;
        }

        /// <summary>The file's text with every comment line blanked (kept as an empty line, so line numbers hold).</summary>
        public static string Code(string file)
        {
            var lines = File.ReadAllLines(Path.Combine(TestPaths.PackageRoot, file));
            for (var i = 0; i < lines.Length; i++)
                if (lines[i].TrimStart().StartsWith("//", StringComparison.Ordinal)) lines[i] = "";
            return string.Join("\n", lines);
        }

        public static List<CodeConstant> Constants()
        {
            var constants = new List<CodeConstant>();
            foreach (var file in Files())
            {
                var text = Code(file);
                var codesClass = s_CodesClass.Match(text);
                if (!codesClass.Success) continue;
                foreach (Match m in s_Constant.Matches(text))
                    constants.Add(new CodeConstant(codesClass.Groups[1].Value, m.Groups[1].Value, m.Groups[2].Value, file));
            }
            return constants;
        }

        public static List<ManualRow> ManualRows()
        {
            var rows = new List<ManualRow>();
            foreach (var path in Directory.GetFiles(Path.Combine(TestPaths.PackageRoot, "Documentation~"), "*.md").OrderBy(p => p, StringComparer.Ordinal))
            {
                var lines = File.ReadAllLines(path);
                for (var i = 0; i < lines.Length; i++)
                {
                    var m = s_ManualRow.Match(lines[i]);
                    if (m.Success) rows.Add(new ManualRow(m.Groups[1].Value, m.Groups[2].Value, Path.GetFileName(path), i + 1));
                }
            }
            return rows;
        }

        /// <summary>
        /// Every severity written beside a code in the source: direct pairs and conditionals, and calls of helpers that take the
        /// code and always raise it at one severity (<c>Error(FbxCodes.X, ...)</c>, <c>NormalMapInBumpSlot.Connected(...)</c>).
        /// A code passed on through a variable is invisible here; the runtime checks over the corpus see it.
        /// </summary>
        public static List<Site> Sites(out IReadOnlyDictionary<string, Severity> helpers)
        {
            var constants = Constants().ToDictionary(c => c.Reference, c => c.Code, StringComparer.Ordinal);
            var texts = Files().ToDictionary(f => f, Code, StringComparer.Ordinal);
            var resolved = Helpers(texts.Values);
            helpers = resolved;
            var sites = new List<Site>();
            foreach (var pair in texts)
            {
                foreach (Match m in s_Pair.Matches(pair.Value))
                {
                    var severities = m.Groups["s0"].Success ? new[] { m.Groups["s0"].Value } : new[] { m.Groups["s1"].Value, m.Groups["s2"].Value };
                    var codes = m.Groups["c0"].Success ? new[] { m.Groups["c0"].Value } : new[] { m.Groups["c1"].Value, m.Groups["c2"].Value };
                    var where = pair.Key + ":" + LineOf(pair.Value, m.Index);
                    // Two conditionals pair up in order; a single side goes with each of the other's.
                    if (severities.Length == codes.Length)
                        for (var i = 0; i < codes.Length; i++) sites.Add(Resolve(constants, codes[i], severities[i], where));
                    else
                        foreach (var severity in severities)
                        foreach (var code in codes)
                            sites.Add(Resolve(constants, code, severity, where));
                }
                foreach (var helper in resolved)
                {
                    foreach (Match call in new Regex(@"\b" + helper.Key + @"\s*\(").Matches(pair.Value))
                    {
                        var arguments = Arguments(pair.Value, call.Index + call.Length);
                        foreach (Match use in s_CodeConstantUse.Matches(arguments))
                            sites.Add(Resolve(constants, use.Groups[1].Value, helper.Value.ToString(), pair.Key + ":" + LineOf(pair.Value, call.Index)));
                    }
                }
            }
            return sites;
        }

        /// <summary>Helpers by name whose every declaration raises the code it is given at one severity, directly or through another helper.</summary>
        private static Dictionary<string, Severity> Helpers(IEnumerable<string> texts)
        {
            var declared = new List<(string name, string body)>();
            foreach (var text in texts)
                foreach (Match m in s_Helper.Matches(text))
                {
                    if (Regex.IsMatch(m.Groups["parameters"].Value, @"\bSeverity\s+\w+")) continue;
                    var start = m.Index + m.Length;
                    var body = m.Groups["body"].Value == "=>" ? text.Substring(start, Math.Max(0, text.IndexOf(';', start) - start)) : Block(text, start);
                    declared.Add((m.Groups["name"].Value, body));
                }
            var severities = new Dictionary<string, HashSet<Severity>>(StringComparer.Ordinal);
            for (var pass = 0; pass < 4; pass++)
                foreach (var (name, body) in declared)
                {
                    if (!severities.TryGetValue(name, out var set)) severities[name] = set = new HashSet<Severity>();
                    foreach (Match m in s_SeverityOfCode.Matches(body))
                        if (Enum.TryParse<Severity>(m.Groups[1].Value, out var s)) set.Add(s);
                    foreach (var other in severities)
                        if (other.Key != name && Regex.IsMatch(body, @"\b" + other.Key + @"\s*\([^;]*\bcode\b")) set.UnionWith(other.Value);
                }
            return severities.Where(p => p.Value.Count == 1).ToDictionary(p => p.Key, p => p.Value.Single(), StringComparer.Ordinal);
        }

        private static Site Resolve(Dictionary<string, string> constants, string reference, string severity, string where)
        {
            if (!constants.TryGetValue(reference, out var code)) Assert.Fail(where + ": " + reference + " is not a constant of a *Codes class");
            if (!Enum.TryParse<Severity>(severity, out var parsed)) Assert.Fail(where + ": Severity." + severity + " is not a severity");
            return new Site(code!, parsed, where);
        }

        /// <summary>The text from <paramref name="start"/> (just after an opening parenthesis) to its closing one.</summary>
        private static string Arguments(string text, int start)
        {
            var depth = 1;
            for (var i = start; i < text.Length; i++)
            {
                if (text[i] == '(') depth++;
                else if (text[i] == ')' && --depth == 0) return text.Substring(start, i - start);
                else if (text[i] == ';') return text.Substring(start, i - start);
            }
            return text.Substring(start);
        }

        /// <summary>A method body from just after its opening brace to the matching closing one.</summary>
        private static string Block(string text, int start)
        {
            var depth = 1;
            for (var i = start; i < text.Length; i++)
            {
                if (text[i] == '{') depth++;
                else if (text[i] == '}' && --depth == 0) return text.Substring(start, i - start);
            }
            return text.Substring(start);
        }

        private static int LineOf(string text, int index)
        {
            var line = 1;
            for (var i = 0; i < index; i++)
                if (text[i] == '\n') line++;
            return line;
        }
    }
}

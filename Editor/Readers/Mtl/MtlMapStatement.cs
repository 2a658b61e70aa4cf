using System;
using System.Collections.Generic;
using System.Text;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.IO;
using MaterialConverter.Model.Source;

namespace MaterialConverter.Readers.Mtl
{
    /// <summary>
    /// A map statement (<c>map_Kd [-options args] file name</c>): its options with their arities (<see cref="MtlMapOption"/>)
    /// and its file name. The file name is everything after the options (names with spaces), or the inside of double
    /// quotes; a "#..." after it is a comment only when the text before it already ends in an extension; options written
    /// after the file name (tinyobjloader issue 85) are read when everything after the name parses as options. When the reader
    /// can ask whether a file exists, a name that does not is resolved as obj2gltf and Blender read names with spaces: the
    /// longest run of words that names an existing file wins, taking back numbers an option would otherwise have swallowed
    /// (<c>-s 1 2 3 file.png</c> with a file "3 file.png") or leaving trailing words out (MTL032).
    /// </summary>
    internal sealed class MtlMapStatement
    {
        private readonly double[] m_Numbers = new double[3];
        private MtlLine m_Line = null!;
        private DiagnosticBag m_Diagnostics = null!;

        private List<MtlToken> Tokens => m_Line.Tokens;

        /// <summary>
        /// The texture the statement binds to <paramref name="slot"/>, or null when it names no file (reported).
        /// <paramref name="exists"/> answers whether a name as written names a file (null: never asked).
        /// </summary>
        public SourceTexture? Read(MtlLine line, string slot, int keywordPos, int args, DiagnosticBag diagnostics, Func<string, bool>? exists = null)
        {
            m_Line = line;
            m_Diagnostics = diagnostics;
            line.Tokenize(args, line.End, true);
            var count = Tokens.Count;
            if (count == 0 || StartsWithHash(0))
            {
                Report(Severity.Error, MtlCodes.MissingFileName, keywordPos, slot + " without a file name", "ignored the statement");
                return null;
            }
            var pending = new TextureOptions();
            var first = ReadOptions(0, count, true, false, pending);
            if (first >= count || StartsWithHash(first))
            {
                Report(Severity.Error, MtlCodes.MissingFileName, keywordPos, slot + " has options but no file name", "ignored the statement");
                return null;
            }

            var last = count;
            var hashKept = false;
            for (var j = first + 1; j < count; j++)
            {
                if (!StartsWithHash(j)) continue;
                var before = line.Substring(Tokens[first].Start, Tokens[j - 1].End);
                if (PathText.HasExtension(before))
                {
                    last = j;
                    break;
                }
                if (!hashKept)
                    Report(Severity.Info, MtlCodes.HashInFileName, Tokens[j].Start, "'#' after '" + before + "', which has no file extension", "kept it as part of the file name");
                hashKept = true;
            }
            var trailing = -1;
            var trailingEnd = last;
            for (var k = first + 1; k < last; k++)
            {
                if (!IsOptionToken(k) || ReadOptions(k, last, false, true, null) != last) continue;
                ReadOptions(k, last, false, false, pending);
                trailing = k;
                Report(Severity.Info, MtlCodes.OptionsAfterFileName, Tokens[k].Start, "map options after the file name", "read them as options");
                last = k;
                break;
            }

            if (exists != null && line.Text[Tokens[first].Start] != '"' && !exists(line.Substring(Tokens[first].Start, Tokens[last - 1].End))
                && ExistingRun(first, last, exists, out var runStart, out var runEnd))
            {
                Report(Severity.Info, MtlCodes.FileNameFromDisk, Tokens[runStart].Start,
                    "'" + line.Substring(Tokens[first].Start, Tokens[last - 1].End) + "' names no file, but '" + line.Substring(Tokens[runStart].Start, Tokens[runEnd - 1].End) + "' does",
                    runEnd < last ? "used that file and ignored the words after it" : "used that file; the words before it are not option arguments");
                if (runStart != first)
                {
                    pending = new TextureOptions();
                    ReadOptions(0, runStart, false, false, pending);
                    if (trailing >= 0) ReadOptions(trailing, trailingEnd, false, false, pending);
                }
                first = runStart;
                last = runEnd;
            }

            var nameToken = Tokens[first];
            string path;
            if (line.Text[nameToken.Start] == '"')
            {
                var closed = nameToken.Length >= 2 && line.Text[nameToken.End - 1] == '"';
                path = closed
                    ? line.Substring(nameToken.Start + 1, nameToken.End - 1)
                    : line.Substring(nameToken.Start + 1, line.TrimEnd(nameToken.Start + 1, nameToken.End));
                if (!closed)
                    Report(Severity.Info, MtlCodes.UnclosedQuote, nameToken.Start, "the quoted file name is not closed", "took the rest of the line");
                if (closed && last > first + 1)
                    Report(Severity.Info, MtlCodes.ExtraValues, Tokens[first + 1].Start, slot + ": text after the quoted file name", "ignored it");
            }
            else
            {
                path = line.Substring(nameToken.Start, Tokens[last - 1].End);
            }
            if (path.Trim().Length == 0)
            {
                Report(Severity.Error, MtlCodes.MissingFileName, nameToken.Start, slot + " has an empty file name", "ignored the statement");
                return null;
            }

            var texture = new SourceTexture(slot, path, line.Location(nameToken.Start));
            pending.ApplyTo(texture);
            return texture;
        }

        /// <summary>
        /// The longest run of words that names an existing file: starting earlier than <paramref name="first"/> where the words
        /// before the run still parse as options, or ending before <paramref name="last"/>; false when none exists.
        /// </summary>
        private bool ExistingRun(int first, int last, Func<string, bool> exists, out int start, out int end)
        {
            var best = 0;
            start = end = -1;
            for (var s = 1; s <= first; s++)
            {
                if (IsOptionToken(s) || (s < first && ReadOptions(0, s, false, true, null) != s)) continue;
                for (var e = last; e > s && e - s > best; e--)
                {
                    if (s == first && e == last) continue;
                    if (!exists(m_Line.Substring(Tokens[s].Start, Tokens[e - 1].End))) continue;
                    best = e - s;
                    start = s;
                    end = e;
                }
            }
            if (first == 0)
                for (var e = last - 1; e > 0 && e > best; e--)
                    if (exists(m_Line.Substring(Tokens[0].Start, Tokens[e - 1].End)))
                    {
                        start = 0;
                        end = e;
                        break;
                    }
            return start >= 0;
        }

        private void Report(Severity severity, string code, int position, string message, string action)
            => m_Diagnostics.Add(severity, code, m_Line.Location(position), message, action);

        private bool IsOptionToken(int index)
        {
            var token = Tokens[index];
            return token.Length >= 2 && m_Line.Text[token.Start] == '-' && char.IsLetter(m_Line.Text[token.Start + 1]);
        }

        private bool StartsWithHash(int index) => m_Line.Text[Tokens[index].Start] == '#';

        /// <summary>
        /// Reads options from token <paramref name="from"/> until a token that is not an option; returns the index after them.
        /// <paramref name="leaveOne"/> keeps the last token for the file name. <paramref name="strict"/> (a dry run for
        /// options written after the file name) fails with -1 at anything unknown or malformed instead of reporting it.
        /// </summary>
        private int ReadOptions(int from, int to, bool leaveOne, bool strict, TextureOptions? pending)
        {
            // Required arguments may take the last token; optional ones (more numbers, an unknown option's words) leave it for the file name.
            var optionalLimit = leaveOne ? to - 1 : to;
            var i = from;
            while (i < to && IsOptionToken(i))
            {
                var optionToken = Tokens[i];
                var option = MtlMapOption.Find(m_Line.SpanOf(optionToken));
                var j = i + 1;
                if (option == null)
                {
                    if (strict) return -1;
                    while (j < optionalLimit && !IsOptionToken(j)) j++;
                    if (pending != null)
                    {
                        pending.Options.Add(new KeyValuePair<string, string>(m_Line.TextOf(optionToken), ArgumentText(i + 1, j)));
                        Report(Severity.Info, MtlCodes.UnknownOption, optionToken.Start,
                            "unknown map option '" + m_Line.TextOf(optionToken) + "'" + (j > i + 1 ? " with " + (j - i - 1) + " argument(s)" : ""), "skipped it");
                    }
                    i = j;
                    continue;
                }

                string? problem = null;
                switch (option.Args)
                {
                    case MtlMapOption.Arguments.OnOff:
                        if (j < to && MtlNumbers.TryOnOff(m_Line.SpanOf(Tokens[j]), out var on))
                        {
                            if (pending != null && option.Name == "-clamp") pending.Clamp = on;
                            j++;
                        }
                        else problem = "expects on or off";
                        break;
                    case MtlMapOption.Arguments.Numbers:
                        var n = 0;
                        while (n < option.MaxCount && j < (n < option.MinCount ? to : optionalLimit) && MtlNumbers.TryParse(m_Line.SpanOf(Tokens[j]), out m_Numbers[n], out _))
                        {
                            n++;
                            j++;
                        }
                        if (n < option.MinCount) problem = "expects a number";
                        else pending?.SetNumbers(option.Name, m_Numbers, n);
                        break;
                    case MtlMapOption.Arguments.Channel:
                        if (j < to && TryChannel(Tokens[j], out var channel))
                        {
                            if (pending != null) pending.Channel = channel;
                            j++;
                        }
                        else problem = "expects one of r g b m l z";
                        break;
                    default:
                        if (j < to && !IsOptionToken(j))
                        {
                            if (pending != null && option.Name == "-type" && !MtlMapOption.IsKnownType(m_Line.SpanOf(Tokens[j])))
                                Report(Severity.Error, MtlCodes.BadOptionArgument, Tokens[j].Start,
                                    "-type '" + m_Line.TextOf(Tokens[j]) + "' is not sphere or cube_top/bottom/front/back/left/right", "kept it as written");
                            j++;
                        }
                        else problem = "expects a word";
                        break;
                }
                if (problem != null)
                {
                    if (strict) return -1;
                    if (pending != null)
                        Report(Severity.Error, MtlCodes.BadOptionArgument, optionToken.Start,
                            option.Name + " " + problem + (j < to ? ", not '" + m_Line.TextOf(Tokens[j]) + "'" : ""), "ignored the option");
                }
                else
                {
                    pending?.Options.Add(new KeyValuePair<string, string>(option.Name, ArgumentText(i + 1, j)));
                }
                i = j;
            }
            return i;
        }

        /// <summary>An option's arguments as written, one blank between them (continuation lines leave tabs and runs of blanks).</summary>
        private string ArgumentText(int from, int to)
        {
            if (to == from + 1) return m_Line.TextOf(Tokens[from]);
            var text = new StringBuilder();
            for (var i = from; i < to; i++)
            {
                if (i > from) text.Append(' ');
                text.Append(m_Line.Text, Tokens[i].Start, Tokens[i].Length);
            }
            return text.ToString();
        }

        private bool TryChannel(MtlToken token, out TextureChannel channel)
        {
            channel = TextureChannel.Default;
            if (token.Length != 1) return false;
            switch (char.ToLowerInvariant(m_Line.Text[token.Start]))
            {
                case 'r': channel = TextureChannel.Red; return true;
                case 'g': channel = TextureChannel.Green; return true;
                case 'b': channel = TextureChannel.Blue; return true;
                case 'm': channel = TextureChannel.Matte; return true;
                case 'l': channel = TextureChannel.Luminance; return true;
                case 'z': channel = TextureChannel.Depth; return true;
                default: return false;
            }
        }

        /// <summary>
        /// Option values gathered before the file name is known (SourceTexture needs the path to exist). Omitted -o and -s
        /// components take the spec's values ("-o u [v [w]]": 0; "-s u [v [w]]": 1).
        /// </summary>
        private sealed class TextureOptions
        {
            private double[]? m_Offset;
            private double[]? m_Scale;
            private double? m_Strength;

            public List<KeyValuePair<string, string>> Options { get; } = new List<KeyValuePair<string, string>>();
            public bool Clamp { get; set; }
            public TextureChannel Channel { get; set; } = TextureChannel.Default;

            public void SetNumbers(string option, double[] numbers, int count)
            {
                switch (option)
                {
                    case "-o":
                        m_Offset = new[] { numbers[0], count > 1 ? numbers[1] : 0, count > 2 ? numbers[2] : 0 };
                        break;
                    case "-s":
                        m_Scale = new[] { numbers[0], count > 1 ? numbers[1] : 1, count > 2 ? numbers[2] : 1 };
                        break;
                    case "-bm":
                        m_Strength = numbers[0];
                        break;
                }
            }

            public void ApplyTo(SourceTexture texture)
            {
                if (m_Offset != null) texture.UvOffset = m_Offset;
                if (m_Scale != null) texture.UvScale = m_Scale;
                if (m_Strength != null) texture.Strength = m_Strength.Value;
                texture.Clamp = Clamp;
                texture.Channel = Channel;
                texture.Options.AddRange(Options);
            }
        }
    }
}

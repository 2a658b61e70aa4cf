using System;
using System.Buffers.Binary;
using System.Text;
using MaterialConverter.Model.Diagnostics;

namespace MaterialConverter.Readers.Fbx
{
    /// <summary>
    /// Binary FBX (6.x-7.x), record by record, into an <see cref="IFbxRecordSink"/>. The layout is Blender's parse_fbx.py and
    /// ufbx's: a 27-byte header (magic, 0x1A, an endianness byte, uint32 version), then records of (end offset, property count,
    /// property list length, name length, name, properties, children, a null record closing the child list). From version
    /// 7500 the three header fields are 64-bit (25-byte headers and null records instead of 13). Records are walked by end
    /// offset, so a materials-only read decodes the records it needs and passes over geometry and animation unread; the values
    /// it reads stay in the file until the sink asks for them (<see cref="FbxBinaryValues"/>). Every declared length is checked
    /// against its parent record and the file; a problem is a located diagnostic.
    /// </summary>
    internal sealed class FbxBinaryParser : IDisposable
    {
        public const int HeaderLength = 27;
        /// <summary>"Kaydara FBX Binary  " then NUL: 21 bytes (ufbx ufbxi_binary_magic).</summary>
        private static readonly byte[] s_Magic = Encoding.ASCII.GetBytes("Kaydara FBX Binary  \0");

        private enum Mode
        {
            /// <summary>Values and every child.</summary>
            Full,
            /// <summary>Values only; children passed over by the end offset.</summary>
            ValuesOnly,
            /// <summary>Objects: each child chosen by <see cref="ObjectMode"/>.</summary>
            Objects,
        }

        /// <summary>A record being read, for the path of a diagnostic: its name and, once its values are read, the two that may label it.</summary>
        private struct Frame
        {
            public string Name;
            public bool ValuesRead;
            public int ValueCount;
            public FbxBinaryValues.Entry First;
            public FbxBinaryValues.Entry Second;
            public string? Path;
        }

        private readonly FbxInput m_Input;
        private readonly FbxReaderOptions m_Options;
        private readonly DiagnosticBag m_Diagnostics;
        private readonly string? m_File;
        private readonly FbxBinaryStrings m_Strings;
        private FbxBinaryValues? m_Values;
        private IFbxRecordSink? m_Sink;
        /// <summary>The records being read, the nameless root first; a diagnostic's path is built from them only when one is reported.</summary>
        private Frame[] m_Frames = new Frame[16];
        /// <summary>Where the bytes of the last <see cref="Load"/> are: read in place from the input's block, never copied.</summary>
        private byte[] m_Buffer = new byte[0];
        private int m_At;
        /// <summary>The input's block as last seen, and its generation then (see <see cref="Load"/>).</summary>
        private byte[] m_View = new byte[0];
        private long m_ViewStart;
        private int m_ViewLength;
        private int m_ViewGeneration = -1;
        private bool m_Wide;
        private bool m_BigEndian;
        private int m_RecordHeader;
        private bool m_Utf8Reported;

        public FbxBinaryParser(FbxInput input, FbxReaderOptions options, DiagnosticBag diagnostics, string? file)
        {
            m_Input = input;
            m_Options = options;
            m_Diagnostics = diagnostics;
            m_File = file;
            m_Strings = new FbxBinaryStrings(input);
        }

        public int Version { get; private set; }
        public bool IsBigEndian => m_BigEndian;

        /// <summary>Decodes strings the sink kept by offset (<see cref="FbxValueList.TextOffset"/>) while the input is open.</summary>
        public FbxBinaryStrings Strings => m_Strings;

        /// <summary>Gives the string pool back; the strings decoded stay valid.</summary>
        public void Dispose() => m_Strings.Dispose();

        /// <summary>True when the first bytes start with the binary magic, damaged or not.</summary>
        public static bool LooksBinary(byte[] head, int count)
        {
            const string prefix = "Kaydara FBX Binary";
            if (count < prefix.Length) return false;
            for (var i = 0; i < prefix.Length; i++)
                if (head[i] != prefix[i]) return false;
            return true;
        }

        /// <summary>Reads the header, then every record into <paramref name="sink"/>; false when the header itself is unusable (with an error reported).</summary>
        public bool Parse(IFbxRecordSink sink)
        {
            var head = m_Input.ReadBytes(0, HeaderLength);
            if (head == null)
            {
                Error(FbxCodes.Truncated, 0, -1, "The file is shorter than the 27-byte binary FBX header.", "nothing read");
                return false;
            }
            for (var i = 0; i < s_Magic.Length; i++)
            {
                if (head[i] == s_Magic[i]) continue;
                var spaces = head[20] == 0x20;
                Error(FbxCodes.DamagedHeader, i, -1,
                    "The binary FBX header is damaged at byte " + i + (spaces ? ": its NUL bytes are spaces, as after a text-mode transfer that rewrote every 0x00" : "") + ".",
                    "nothing read; re-export or re-download the file in binary mode");
                return false;
            }
            if (head[21] != 0x1A || head[22] > 1)
            {
                Error(FbxCodes.DamagedHeader, 21, -1, "The binary FBX header has unexpected bytes after the magic (0x" + head[21].ToString("X2") + " 0x" + head[22].ToString("X2") + ").", "nothing read");
                return false;
            }
            m_BigEndian = head[22] == 1;
            var version = m_BigEndian ? BinaryPrimitives.ReadInt32BigEndian(new ReadOnlySpan<byte>(head, 23, 4)) : BinaryPrimitives.ReadInt32LittleEndian(new ReadOnlySpan<byte>(head, 23, 4));
            Version = version;
            if (version < 6000)
            {
                Error(FbxCodes.UnsupportedVersion, 23, -1, "Binary FBX version " + version + " is older than 6.0, which this reader supports.", "nothing read");
                return false;
            }
            if (version > 7700)
                m_Diagnostics.Add(Severity.Info, FbxCodes.NewerVersion, new SourceLocation(m_File, 0, 0, null, 23),
                    "Binary FBX version " + version + " is newer than 7700, the newest this reader knows.", "read it with the 7.5+ layout");
            if (m_BigEndian)
                m_Diagnostics.Add(Severity.Info, FbxCodes.BigEndian, new SourceLocation(m_File, 0, 0, null, 22),
                    "The file is big-endian binary FBX " + version + ".", "read it with every number byte-swapped");
            m_Wide = version >= 7500;
            m_RecordHeader = m_Wide ? 25 : 13;

            m_Sink = sink;
            m_Values = new FbxBinaryValues(m_Input, m_Strings, m_BigEndian);
            m_Frames[0] = new Frame { Name = "", ValuesRead = true, Path = "" };
            ParseList(HeaderLength, m_Input.Length, 0, Mode.Full, true);
            if (m_Input.IoError != null)
                Error(FbxCodes.IoError, -1, -1, "Reading the file failed: " + m_Input.IoError + ".", "what was read before is kept");
            return true;
        }

        /// <summary>Parses records from <paramref name="start"/> up to <paramref name="end"/>; the top level may end early at a null record.</summary>
        private void ParseList(long start, long end, int parent, Mode mode, bool topLevel)
        {
            var at = start;
            var sawNull = false;
            while (at < end)
            {
                if (!topLevel && end - at == m_RecordHeader && IsNullRecord(at))
                {
                    at = end;
                    sawNull = true;
                    break;
                }
                var next = ParseRecord(at, end, parent, mode, topLevel, out var isNull);
                if (isNull)
                {
                    at = next;
                    sawNull = true;
                    break;
                }
                if (next < 0) return;
                at = next;
            }
            if (topLevel) return;
            if (at != end || !sawNull)
                m_Diagnostics.Add(Severity.Info, FbxCodes.ListEnd, new SourceLocation(m_File, 0, 0, PathOf(parent), at),
                    "The children of " + m_Frames[parent].Name + " end at byte " + at + (sawNull ? "" : " without a null record") + ", not at the declared end " + end + ".",
                    "used the declared end");
        }

        /// <summary>Parses one record at <paramref name="offset"/>; returns the offset after it, or -1 when the list cannot continue.</summary>
        private long ParseRecord(long offset, long limit, int parent, Mode parentMode, bool topLevel, out bool isNull)
        {
            isNull = false;
            if (limit - offset < m_RecordHeader || !Load(offset, m_RecordHeader))
            {
                if (topLevel && limit - offset < m_RecordHeader) return -1;
                Error(FbxCodes.Truncated, offset, parent, "A record header at byte " + offset + " runs past the end of " + Where(parent) + ".", "stopped reading this list");
                return -1;
            }
            var end = Field(0);
            var count = Field(1);
            var listLength = Field(2);
            var nameLength = m_Buffer[m_At + m_RecordHeader - 1];
            if (end == 0)
            {
                isNull = true;
                return offset + m_RecordHeader;
            }
            var nameAt = offset + m_RecordHeader;
            var valuesAt = nameAt + nameLength;
            if (end > limit || end < 0)
            {
                Error(FbxCodes.Truncated, offset, parent, "A record at byte " + offset + " declares its end at byte " + end + ", past the end of " + Where(parent) + " (" + limit + ").", "stopped reading this list");
                return -1;
            }
            if (end < valuesAt || listLength < 0 || listLength > end - valuesAt || count < 0 || count > listLength)
            {
                Error(FbxCodes.BadRecord, offset, parent, "The record header at byte " + offset + " is inconsistent (end " + end + ", " + count + " properties in " + listLength + " bytes).",
                    end > offset ? "skipped the record" : "stopped reading this list");
                return end > offset ? end : -1;
            }

            if (!Load(nameAt, nameLength)) return -1;
            var name = FbxStringPool.IsAscii(m_Buffer, m_At, nameLength) ? m_Strings.Pool.Get(m_Buffer, m_At, nameLength) : Encoding.ASCII.GetString(m_Buffer, m_At, nameLength);
            var mode = parentMode == Mode.Objects ? ObjectMode(name) : topLevel ? TopLevelMode(name) : parentMode;
            var frame = Push(parent, name);

            // A record parsed whole is fetched in one read; of the others (Objects itself, skipped records) only the values.
            if (mode == Mode.Full) m_Input.Prefetch(offset, end - offset);
            else m_Input.Prefetch(valuesAt, listLength);
            var values = m_Values!;
            values.Clear();
            ParseValues(frame, valuesAt, valuesAt + listLength, (int)count);
            ValuesRead(frame);
            m_Sink!.Enter(name, values, offset, 0);

            // Whatever follows the properties is the child list (closed by a null record); nothing there means no children.
            var remaining = end - (valuesAt + listLength);
            var skipped = false;
            if (remaining > 0)
            {
                if (mode == Mode.ValuesOnly)
                {
                    // Not even the closing null record is read: a skipped record costs one header read, whatever its size.
                    skipped = remaining > m_RecordHeader;
                }
                else if (parent + 1 > m_Options.MaxDepth)
                {
                    skipped = true;
                    Error(FbxCodes.TooDeep, offset, frame, "Records nest deeper than " + m_Options.MaxDepth + " levels here.", "skipped the deeper records");
                }
                else
                {
                    ParseList(valuesAt + listLength, end, frame, mode == Mode.Objects ? Mode.Objects : Mode.Full, false);
                }
            }
            m_Sink.Leave(end, skipped);
            return end;
        }

        private Mode TopLevelMode(string name)
        {
            if (!m_Options.MaterialsOnly) return Mode.Full;
            if (name == FbxPath.Objects) return Mode.Objects;
            return FbxSceneBuilder.IsWholeSection(name) ? Mode.Full : Mode.ValuesOnly;
        }

        private Mode ObjectMode(string name)
        {
            if (!m_Options.MaterialsOnly) return Mode.Full;
            return FbxSceneBuilder.IsMaterialRecord(name) ? Mode.Full : Mode.ValuesOnly;
        }

        private void ParseValues(int frame, long at, long end, int count)
        {
            var values = m_Values!;
            for (var i = 0; i < count; i++)
            {
                if (at >= end || !Load(at, 1))
                {
                    Error(FbxCodes.BadProperty, at, frame, "Property " + (i + 1) + " of " + count + " starts past the record's property list.", "dropped the remaining properties");
                    return;
                }
                var type = (char)m_Buffer[m_At];
                at++;
                var size = ScalarSize(type);
                if (size > 0)
                {
                    if (end - at < size || !Load(at, size))
                    {
                        Error(FbxCodes.BadProperty, at, frame, "A '" + type + "' property runs past the record's property list.", "dropped the remaining properties");
                        return;
                    }
                    AddScalar(values, type);
                    at += size;
                    continue;
                }
                if (type == 'S' || type == 'R')
                {
                    if (end - at < 4 || !Load(at, 4))
                    {
                        Error(FbxCodes.BadProperty, at, frame, "A '" + type + "' property's length runs past the property list.", "dropped the remaining properties");
                        return;
                    }
                    var length = U32(0);
                    at += 4;
                    if (length > end - at)
                    {
                        Error(FbxCodes.BadProperty, at, frame, "A '" + type + "' property declares " + length + " bytes, more than its property list holds (" + (end - at) + ").", "dropped the remaining properties");
                        return;
                    }
                    // Strings are checked here, once, so the first invalid one is reported where it is; a raw value a tree would keep must be readable.
                    if (type == 'S' || length <= FbxBinaryValues.InlineRawLimit)
                    {
                        if (!Load(at, (int)length)) return;
                        if (type == 'S') CheckUtf8((int)length, at, frame);
                    }
                    values.AddPayload(type, at, length);
                    at += length;
                    continue;
                }
                var elementSize = FbxArray.ElementSize(type);
                if (elementSize == 0)
                {
                    Error(FbxCodes.BadProperty, at - 1, frame, "Unknown property type code 0x" + ((int)type).ToString("X2") + ".", "dropped the remaining properties");
                    return;
                }
                if (end - at < 12 || !Load(at, 12))
                {
                    Error(FbxCodes.BadProperty, at, frame, "An array header runs past the property list.", "dropped the remaining properties");
                    return;
                }
                var elements = U32(0);
                var encoding = (int)U32(4);
                var stored = U32(8);
                at += 12;
                if (stored > end - at)
                {
                    Error(FbxCodes.BadProperty, at, frame, "An array declares " + stored + " stored bytes, more than its property list holds (" + (end - at) + ").", "dropped the remaining properties");
                    return;
                }
                var decoded = elements * elementSize;
                if (elements > int.MaxValue || decoded > m_Options.MaxArrayBytes)
                {
                    Error(FbxCodes.ArrayTooLarge, at, frame, "An array declares " + elements + " elements (" + decoded + " bytes), over the limit of " + m_Options.MaxArrayBytes + " bytes.", "kept it undecoded");
                    values.AddArray(type, 0, encoding, at, stored, true);
                    at += stored;
                    continue;
                }
                if (encoding == 0 && stored != decoded)
                    Error(FbxCodes.BadArray, at, frame, "An uncompressed array of " + elements + " '" + type + "' stores " + stored + " bytes instead of " + decoded + ".", "the array will not decode");
                values.AddArray(type, elements, encoding, at, stored, false);
                at += stored;
            }
        }

        private void AddScalar(FbxBinaryValues values, char type)
        {
            var span = new ReadOnlySpan<byte>(m_Buffer, m_At, ScalarSize(type));
            switch (type)
            {
                case 'Y':
                    values.AddInteger(type, m_BigEndian ? BinaryPrimitives.ReadInt16BigEndian(span) : BinaryPrimitives.ReadInt16LittleEndian(span));
                    return;
                case 'C':
                    values.AddInteger(type, span[0]);
                    return;
                case 'I':
                    values.AddInteger(type, m_BigEndian ? BinaryPrimitives.ReadInt32BigEndian(span) : BinaryPrimitives.ReadInt32LittleEndian(span));
                    return;
                case 'L':
                    values.AddInteger(type, m_BigEndian ? BinaryPrimitives.ReadInt64BigEndian(span) : BinaryPrimitives.ReadInt64LittleEndian(span));
                    return;
                case 'F':
                    values.AddNumber(type, BitConverter.Int32BitsToSingle(m_BigEndian ? BinaryPrimitives.ReadInt32BigEndian(span) : BinaryPrimitives.ReadInt32LittleEndian(span)));
                    return;
                default:
                    values.AddNumber(type, BitConverter.Int64BitsToDouble(m_BigEndian ? BinaryPrimitives.ReadInt64BigEndian(span) : BinaryPrimitives.ReadInt64LittleEndian(span)));
                    return;
            }
        }

        /// <summary>Byte sizes of the scalar type codes (Blender parse_fbx.py read_data_dict); 0 for strings, raw values and arrays.</summary>
        private static int ScalarSize(char type)
        {
            switch (type)
            {
                case 'C':
                    return 1;
                case 'Y':
                    return 2;
                case 'I':
                case 'F':
                    return 4;
                case 'L':
                case 'D':
                    return 8;
                default:
                    return 0;
            }
        }

        /// <summary>Reports the first string of the file that is not valid UTF-8 (its bytes are loaded at m_Buffer[m_At]).</summary>
        private void CheckUtf8(int length, long offset, int frame)
        {
            if (m_Utf8Reported || FbxStringPool.IsAscii(m_Buffer, m_At, length) || FbxText.IsValid(m_Buffer, m_At, length)) return;
            m_Utf8Reported = true;
            var text = FbxText.Decode(m_Buffer, m_At, length, out _);
            m_Diagnostics.Add(Severity.Info, FbxCodes.InvalidUtf8, new SourceLocation(m_File, 0, 0, PathOf(frame), offset),
                "A string is not valid UTF-8: \"" + text + "\".", "showed the invalid bytes as \\xNN (reported once per file)");
        }

        private int Push(int parent, string name)
        {
            var frame = parent + 1;
            if (frame == m_Frames.Length) Array.Resize(ref m_Frames, frame * 2);
            m_Frames[frame] = new Frame { Name = name };
            return frame;
        }

        private void ValuesRead(int frame)
        {
            ref var f = ref m_Frames[frame];
            var values = m_Values!;
            f.ValuesRead = true;
            f.ValueCount = values.Count;
            if (values.Count > 0) f.First = values[0];
            if (values.Count > 1) f.Second = values[1];
        }

        /// <summary>
        /// The path of the record at <paramref name="frame"/>, as <see cref="FbxRecord.Path"/> would give it; while its values
        /// are still being read it carries no label of its own (as a tree record whose values are not set yet).
        /// </summary>
        private string PathOf(int frame)
        {
            ref var f = ref m_Frames[frame];
            if (f.Path != null) return f.Path;
            var path = FbxPath.Of(frame == 1 ? null : PathOf(frame - 1), f.Name, Label(frame));
            if (f.ValuesRead) f.Path = path;
            return path;
        }

        private string? Label(int frame)
        {
            ref var f = ref m_Frames[frame];
            if (frame == 2 && m_Frames[1].Name == FbxPath.Objects)
            {
                var index = f.ValuesRead && f.ValueCount > 0 ? FbxText.ObjectNameIndex(FbxValue.IsNumericType(f.First.Type), f.ValueCount) : -1;
                return index < 0 ? "" : FbxText.SplitName(AsText(index == 0 ? f.First : f.Second), out _);
            }
            if (FbxPath.IsLabelledByFirstValue(f.Name) && f.ValuesRead && f.ValueCount > 0) return AsText(f.First);
            return null;
        }

        private string AsText(FbxBinaryValues.Entry value)
        {
            if (value.Type == 'S') return m_Strings.Decode(value.Offset, (int)value.Length);
            if (value.Type == 'F' || value.Type == 'D') return BitConverter.Int64BitsToDouble(value.Bits).ToString("R", System.Globalization.CultureInfo.InvariantCulture);
            if (FbxValue.IsNumericType(value.Type)) return value.Bits.ToString(System.Globalization.CultureInfo.InvariantCulture);
            return "";
        }

        private long Field(int index)
        {
            if (m_Wide)
            {
                var span = new ReadOnlySpan<byte>(m_Buffer, m_At + index * 8, 8);
                var value = m_BigEndian ? BinaryPrimitives.ReadUInt64BigEndian(span) : BinaryPrimitives.ReadUInt64LittleEndian(span);
                return value > long.MaxValue ? -1 : (long)value;
            }
            return U32(index * 4);
        }

        private long U32(int at)
        {
            var span = new ReadOnlySpan<byte>(m_Buffer, m_At + at, 4);
            return m_BigEndian ? BinaryPrimitives.ReadUInt32BigEndian(span) : BinaryPrimitives.ReadUInt32LittleEndian(span);
        }

        private bool IsNullRecord(long at)
        {
            if (!Load(at, m_RecordHeader)) return false;
            for (var i = 0; i < m_RecordHeader; i++)
                if (m_Buffer[m_At + i] != 0) return false;
            return true;
        }

        /// <summary>
        /// Makes <paramref name="count"/> bytes at <paramref name="offset"/> readable at m_Buffer[m_At]; false when they are not in
        /// the file. Most loads fall inside the input's block, so that test is made here, on a view of the block that is valid
        /// while the block has not been read again (anything may read through the input, the sink decoding a string included).
        /// </summary>
        [System.Runtime.CompilerServices.MethodImpl(System.Runtime.CompilerServices.MethodImplOptions.AggressiveInlining)]
        private bool Load(long offset, int count)
        {
            var at = offset - m_ViewStart;
            if (m_ViewGeneration == m_Input.Generation && at >= 0 && count >= 0 && at <= m_ViewLength - count)
            {
                m_Buffer = m_View;
                m_At = (int)at;
                return true;
            }
            return LoadAndView(offset, count);
        }

        private bool LoadAndView(long offset, int count)
        {
            if (!m_Input.Ensure(offset, count, out m_Buffer, out m_At)) return false;
            if (ReferenceEquals(m_Buffer, m_Input.Block))
            {
                m_View = m_Buffer;
                m_ViewStart = m_Input.BlockStart;
                m_ViewLength = m_Input.BlockLength;
                m_ViewGeneration = m_Input.Generation;
            }
            return true;
        }

        private string Where(int parent) => parent == 0 ? "the file" : "its parent " + m_Frames[parent].Name;

        /// <summary>An error at <paramref name="offset"/>, located at the record of <paramref name="frame"/> (-1: no record).</summary>
        private void Error(string code, long offset, int frame, string message, string action)
            => m_Diagnostics.Add(Severity.Error, code, new SourceLocation(m_File, 0, 0, frame < 0 ? null : PathOf(frame), offset), message, action);
    }
}

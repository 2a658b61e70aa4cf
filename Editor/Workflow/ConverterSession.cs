using System;
using System.Collections.Generic;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Options;
using MaterialConverter.Pipeline;

namespace MaterialConverter.Workflow
{
    /// <summary>
    /// The converter window's state and logic, without Unity: the inputs, the scanned items (one per material), include
    /// flags, per-material overrides (applied to every selected item at once, each change re-converting only the files
    /// concerned), selection, filter and sort, output and reassignment settings, and the choices a plan needs (confirmed
    /// overwrites, name-collision winners). <see cref="BuildPlan"/> turns it into the <see cref="ApplyPlan"/> the user confirms.
    /// Paths the user sees are project-relative; readers get full paths through the <see cref="ISourceConverter"/>.
    /// </summary>
    public sealed class ConverterSession
    {
        private readonly ISourceConverter m_Converter;
        private readonly List<string> m_Inputs = new List<string>();
        private readonly List<ScannedItem> m_Items = new List<ScannedItem>();
        private readonly Dictionary<string, ScannedItem> m_ByKey = new Dictionary<string, ScannedItem>(StringComparer.Ordinal);
        private readonly List<FileResult> m_Files = new List<FileResult>();
        private readonly List<string> m_FileSources = new List<string>();
        private readonly Dictionary<string, KeyValuePair<string, string>> m_MaterialOfKey = new Dictionary<string, KeyValuePair<string, string>>(StringComparer.Ordinal);
        private readonly Dictionary<string, MaterialOverrides> m_Overrides = new Dictionary<string, MaterialOverrides>(StringComparer.Ordinal);
        private readonly HashSet<string> m_Excluded = new HashSet<string>(StringComparer.Ordinal);
        private readonly HashSet<string> m_Selected = new HashSet<string>(StringComparer.Ordinal);
        private readonly Dictionary<string, string> m_CollisionChoices = new Dictionary<string, string>(StringComparer.Ordinal);
        private readonly HashSet<string> m_ConfirmedOverwrites = new HashSet<string>(StringComparer.OrdinalIgnoreCase);

        public ConverterSession(ISourceConverter converter, string projectRoot)
        {
            m_Converter = converter;
            ProjectRoot = projectRoot;
        }

        /// <summary>The folder that holds Assets/ (full path); project-relative paths are relative to it.</summary>
        public string ProjectRoot { get; }
        /// <summary>The global options; a change takes effect at the next <see cref="Scan"/>.</summary>
        public ConversionOptions Options { get; set; } = new ConversionOptions();
        public OutputSettings Output { get; private set; } = new OutputSettings();
        public ReassignOptions Reassign { get; private set; } = new ReassignOptions();
        /// <summary>How many files a scan converts at once (<see cref="ParallelWork"/>): every core unless a host says otherwise.</summary>
        public int Jobs { get; set; } = ParallelWork.DefaultJobs;
        /// <summary>Which reader the host reads FBX files with; saved with the state, applied by the host to its converter.</summary>
        public FbxReaderChoice ReadFbxWith { get; set; } = FbxReaderChoice.BuiltIn;
        public ItemFilter Filter { get; private set; } = new ItemFilter();
        public SortColumn Sort { get; set; } = SortColumn.Source;
        public bool SortDescending { get; set; }

        public IReadOnlyList<string> Inputs => m_Inputs;
        /// <summary>Every scanned material, in scan order (inputs in order, folders sorted, materials in file order).</summary>
        public IReadOnlyList<ScannedItem> Items => m_Items;
        /// <summary>The files the last scan read, for their file-level diagnostics.</summary>
        public IReadOnlyList<FileResult> Files => m_Files;
        /// <summary>Problems with the inputs themselves (missing, unsupported).</summary>
        public DiagnosticBag RunDiagnostics { get; private set; } = new DiagnosticBag();

        /// <summary>Adds files or folders (project-relative or full paths); returns how many were new.</summary>
        public int AddInputs(IEnumerable<string> paths)
        {
            var added = 0;
            foreach (var path in paths)
            {
                var normalized = path.Replace('\\', '/').TrimEnd('/');
                if (normalized.Length == 0 || m_Inputs.Exists(i => string.Equals(i, normalized, StringComparison.OrdinalIgnoreCase))) continue;
                m_Inputs.Add(normalized);
                added++;
            }
            return added;
        }

        public void ClearInputs() => m_Inputs.Clear();

        /// <summary>
        /// Reads and converts every input again, <see cref="Jobs"/> files at a time, with the result a one-thread scan gives:
        /// files whose reader is bound to the scanning thread (the editor's Unity material reader, see
        /// <see cref="ISourceConverter.ConvertsOnAnyThread"/>) are converted on it, the others on worker threads while it
        /// waits. Rows whose key survives keep their identity, checkbox and overrides.
        /// </summary>
        public void Scan()
        {
            RunDiagnostics = new DiagnosticBag();
            var full = new List<string>();
            foreach (var input in m_Inputs) full.Add(m_Converter.GetFullPath(ProjectPaths.ToFull(input, ProjectRoot)));
            var planned = m_Converter.Plan(full, Options, RunDiagnostics);
            var sources = planned.ConvertAll(path => ProjectPaths.ToProject(path, ProjectRoot));
            var converted = ParallelWork.Map(planned.Count, Jobs, i => m_Converter.Convert(planned[i], OptionsFor(sources[i])),
                i => m_Converter.ConvertsOnAnyThread(planned[i]));
            m_Files.Clear();
            m_FileSources.Clear();
            for (var i = 0; i < planned.Count; i++)
            {
                m_Files.Add(Learn(planned[i], sources[i], converted[i]));
                m_FileSources.Add(sources[i]);
            }
            RebuildItems();
        }

        /// <summary>
        /// The items the list shows: filtered, then sorted (stable, scan order breaks ties). In memory only, and what each
        /// keystroke in the window's search field costs (Tools~/Benchmarks SessionBenchmark: 5,000 rows).
        /// </summary>
        public List<ScannedItem> Visible()
        {
            var rows = new List<KeyValuePair<int, ScannedItem>>(m_Items.Count);
            for (var i = 0; i < m_Items.Count; i++)
                if (Filter.Matches(m_Items[i])) rows.Add(new KeyValuePair<int, ScannedItem>(i, m_Items[i]));
            var sign = SortDescending ? -1 : 1;
            rows.Sort((a, b) =>
            {
                var c = Compare(a.Value, b.Value);
                return c != 0 ? sign * c : a.Key.CompareTo(b.Key);
            });
            var visible = new List<ScannedItem>(rows.Count);
            foreach (var row in rows) visible.Add(row.Value);
            return visible;
        }

        public IReadOnlyList<ScannedItem> SelectedItems => m_Items.FindAll(i => m_Selected.Contains(i.Key));

        public void Select(IEnumerable<ScannedItem> items)
        {
            m_Selected.Clear();
            foreach (var item in items) m_Selected.Add(item.Key);
        }

        public bool IsSelected(ScannedItem item) => m_Selected.Contains(item.Key);

        public void SetIncluded(IEnumerable<ScannedItem> items, bool included)
        {
            foreach (var item in items)
            {
                item.Included = included;
                if (included) m_Excluded.Remove(item.Key);
                else m_Excluded.Add(item.Key);
            }
        }

        /// <summary>
        /// Changes the overrides of every given item with <paramref name="edit"/> (the same change for all: that is how a
        /// multi-selection is edited) and converts their files again so list, graph and diagnostics show the result.
        /// </summary>
        public void ApplyOverrides(IEnumerable<ScannedItem> items, Action<MaterialOverrides> edit)
        {
            var touched = new List<ScannedItem>();
            foreach (var item in WithNamesakes(items))
            {
                if (!m_Overrides.TryGetValue(item.Key, out var overrides)) overrides = new MaterialOverrides();
                edit(overrides);
                item.Overrides = overrides;
                if (item.HasOverrides) m_Overrides[item.Key] = overrides;
                else m_Overrides.Remove(item.Key);
                touched.Add(item);
            }
            Reconvert(touched);
        }

        public void ClearOverrides(IEnumerable<ScannedItem> items) => ApplyOverrides(items, o => o.Clear());

        /// <summary>Points one texture slot of one material at a file (project-relative or full path), or back to what the reader found (null).</summary>
        public void SetTexture(ScannedItem item, string slot, string? path) => ApplyOverrides(new[] { item }, o =>
        {
            if (path == null)
            {
                o.Textures?.Remove(slot);
                if (o.Textures != null && o.Textures.Count == 0) o.Textures = null;
                return;
            }
            o.Textures ??= new Dictionary<string, string>(StringComparer.OrdinalIgnoreCase);
            o.Textures[slot] = path;
        });

        /// <summary>The options <paramref name="item"/> is converted with: globals, the options file's overrides, then the item's own.</summary>
        public EffectiveOptions EffectiveOptionsFor(ScannedItem item) => Options.For(item.LibraryFileName, item.MaterialName).With(WithFullPaths(item.Overrides));

        /// <summary>The item chosen for a name shared by different materials: its key, "" for none, or null while undecided.</summary>
        public string? CollisionChoice(string materialName) => m_CollisionChoices.TryGetValue(materialName, out var key) ? key : null;

        /// <summary>Chooses the item slots named <paramref name="materialName"/> get (a key), none (""), or clears the choice (null).</summary>
        public void ChooseCollision(string materialName, string? itemKey)
        {
            if (itemKey == null) m_CollisionChoices.Remove(materialName);
            else m_CollisionChoices[materialName] = itemKey;
        }

        public bool IsOverwriteConfirmed(string path) => m_ConfirmedOverwrites.Contains(path);

        /// <summary>Confirms (or withdraws) replacing an edited or foreign file at <paramref name="path"/>, after a backup. Valid for the next Apply only.</summary>
        public void ConfirmOverwrite(string path, bool confirmed)
        {
            if (confirmed) m_ConfirmedOverwrites.Add(path);
            else m_ConfirmedOverwrites.Remove(path);
        }

        /// <summary>Forgets every confirmation: each Apply asks afresh, so a confirmation never outlives the plan it was given for.</summary>
        public void ClearConfirmations() => m_ConfirmedOverwrites.Clear();

        /// <summary>Computes every item's output paths and whether one of them was edited since it was written.</summary>
        public void RefreshOutputs(ConversionManifest manifest, PlanContext context)
        {
            OutputLayout.Assign(m_Items, Output, context.OctaneInstalled, context.Pipeline);
            foreach (var item in m_Items)
            {
                var octane = item.Outputs.MaterialKind == UnityMaterialKind.OctanePbrOverride;
                item.EditedSinceWritten = IsEdited(manifest, context, item.Outputs.OcsPath, false)
                    || IsEdited(manifest, context, item.Outputs.MaterialPath, octane) || IsEdited(manifest, context, item.Outputs.SecondaryMaterialPath, false);
            }
        }

        public ApplyPlan BuildPlan(ConversionManifest manifest, PlanContext context) => ApplyPlanner.Build(this, manifest, context);

        /// <summary>
        /// The FBX files a reader cross-check reads, full paths in list order: the sources of the selected items, or of every
        /// item when none is selected.
        /// </summary>
        public IReadOnlyList<string> FbxFilesToCrossCheck()
        {
            var items = m_Selected.Count > 0 ? SelectedItems : (IReadOnlyList<ScannedItem>)m_Items;
            var files = new List<string>();
            foreach (var item in items)
            {
                if (!string.Equals(item.SourceFormat, "fbx", StringComparison.OrdinalIgnoreCase)) continue;
                var full = m_Converter.GetFullPath(ProjectPaths.ToFull(item.SourceAssetPath, ProjectRoot));
                if (!files.Contains(full)) files.Add(full);
            }
            return files;
        }

        public SessionState SaveState()
        {
            var state = new SessionState
            {
                Inputs = new List<string>(m_Inputs),
                Options = ConversionOptions.FromJson(Options.ToJson()),
                Output = Output.Clone(),
                Reassign = Reassign.Clone(),
                ReadFbxWith = ReadFbxWith,
                Filter = Filter.Clone(),
                Sort = Sort,
                SortDescending = SortDescending,
            };
            foreach (var pair in m_Overrides) state.Overrides[pair.Key] = pair.Value;
            state.Excluded.AddRange(m_Excluded);
            state.Excluded.Sort(StringComparer.Ordinal);
            foreach (var pair in m_CollisionChoices) state.CollisionChoices[pair.Key] = pair.Value;
            state.Selected.AddRange(m_Selected);
            state.Selected.Sort(StringComparer.Ordinal);
            return state;
        }

        /// <summary>Restores a saved state; call <see cref="Scan"/> afterwards to see the items again.</summary>
        public void RestoreState(SessionState state)
        {
            m_Inputs.Clear();
            AddInputs(state.Inputs);
            Options = state.Options;
            Output = state.Output;
            Reassign = state.Reassign;
            ReadFbxWith = state.ReadFbxWith;
            Filter = state.Filter;
            Sort = state.Sort;
            SortDescending = state.SortDescending;
            m_Overrides.Clear();
            foreach (var pair in state.Overrides)
                if (pair.Value != null) m_Overrides[pair.Key] = pair.Value;
            m_Excluded.Clear();
            m_Excluded.UnionWith(state.Excluded);
            m_CollisionChoices.Clear();
            foreach (var pair in state.CollisionChoices) m_CollisionChoices[pair.Key] = pair.Value;
            m_Selected.Clear();
            m_Selected.UnionWith(state.Selected);
            m_ConfirmedOverwrites.Clear();
        }

        /// <summary>
        /// The items plus every other material of the same name defined by the same file: options address a material by file
        /// and name, so materials a file defines twice share their overrides, and both rows must say so.
        /// </summary>
        private List<ScannedItem> WithNamesakes(IEnumerable<ScannedItem> items)
        {
            var result = new List<ScannedItem>();
            var seen = new HashSet<ScannedItem>();
            foreach (var item in items)
            {
                foreach (var other in m_Items)
                {
                    if (other != item && (other.SourceAssetPath != item.SourceAssetPath || other.LibraryFileName != item.LibraryFileName || other.MaterialName != item.MaterialName)) continue;
                    if (seen.Add(other)) result.Add(other);
                }
                if (seen.Add(item)) result.Add(item);
            }
            return result;
        }

        private void Reconvert(List<ScannedItem> items)
        {
            var sources = new HashSet<string>(StringComparer.Ordinal);
            foreach (var item in items) sources.Add(item.SourceAssetPath);
            for (var i = 0; i < m_Files.Count; i++)
            {
                if (!sources.Contains(m_FileSources[i])) continue;
                m_Files[i] = ConvertFile(m_Files[i].Path, m_FileSources[i]);
            }
            RebuildItems();
        }

        /// <summary>
        /// Converts one file with the overrides of its items. Overrides are keyed by item, but the options address a material
        /// by the file that defines it, which is only known once the file was read: a file read for the first time with
        /// overrides waiting for it (a restored state) is therefore converted a second time.
        /// </summary>
        private FileResult ConvertFile(string fullPath, string source) => Learn(fullPath, source, m_Converter.Convert(fullPath, OptionsFor(source)));

        /// <summary>Records which material each key of <paramref name="result"/> names; converts again when that brings overrides (see <see cref="ConvertFile"/>).</summary>
        private FileResult Learn(string fullPath, string source, FileResult result)
        {
            var learned = false;
            foreach (var material in result.Materials)
            {
                var library = LibraryOf(result, material);
                var key = ScannedItem.KeyFor(source, library, material.Source.Name, material.Source.DuplicateIndex);
                if (m_MaterialOfKey.ContainsKey(key)) continue;
                m_MaterialOfKey[key] = new KeyValuePair<string, string>(library, material.Source.Name);
                if (m_Overrides.ContainsKey(key)) learned = true;
            }
            return learned ? m_Converter.Convert(fullPath, OptionsFor(source)) : result;
        }

        private ConversionOptions OptionsFor(string source)
        {
            var options = ConversionOptions.FromJson(Options.ToJson());
            var prefix = source + "#";
            foreach (var pair in m_Overrides)
            {
                if (!pair.Key.StartsWith(prefix, StringComparison.Ordinal) || !m_MaterialOfKey.TryGetValue(pair.Key, out var material)) continue;
                var materialKey = MaterialKey.InFile(material.Key, material.Value).ToString();
                options.Materials.TryGetValue(materialKey, out var existing);
                options.Materials[materialKey] = WithFullPaths(pair.Value).Over(existing);
            }
            return options;
        }

        private void RebuildItems()
        {
            var previous = new Dictionary<string, ScannedItem>(m_ByKey, StringComparer.Ordinal);
            m_Items.Clear();
            m_ByKey.Clear();
            for (var f = 0; f < m_Files.Count; f++)
            {
                var file = m_Files[f];
                var source = m_FileSources[f];
                foreach (var material in file.Materials)
                {
                    var library = LibraryOf(file, material);
                    var key = ScannedItem.KeyFor(source, library, material.Source.Name, material.Source.DuplicateIndex);
                    if (m_ByKey.ContainsKey(key)) continue;
                    if (previous.TryGetValue(key, out var item)) item.Result = material;
                    else item = new ScannedItem(key, source, file.Format, library, material);
                    item.Included = !m_Excluded.Contains(key);
                    item.Overrides = m_Overrides.TryGetValue(key, out var overrides) ? overrides : new MaterialOverrides();
                    m_Items.Add(item);
                    m_ByKey[key] = item;
                }
            }
        }

        private MaterialOverrides WithFullPaths(MaterialOverrides overrides)
        {
            if (overrides.Textures == null || overrides.Textures.Count == 0) return overrides;
            var copy = overrides.Over(null);
            copy.Textures = new Dictionary<string, string>(StringComparer.OrdinalIgnoreCase);
            foreach (var pair in overrides.Textures) copy.Textures[pair.Key] = m_Converter.GetFullPath(ProjectPaths.ToFull(pair.Value, ProjectRoot));
            return copy;
        }

        private static string LibraryOf(FileResult file, MaterialResult material)
            => System.IO.Path.GetFileName((material.Source.Location.File ?? file.Path).Replace('\\', '/'));

        private static bool IsEdited(ConversionManifest manifest, PlanContext context, string? path, bool holdsGraph)
            => path != null && manifest.Find(path) != null
                && manifest.Classify(path, context.CurrentHash(path), null, holdsGraph ? context.CurrentGraphHash(path) : null) == WriteAction.SkipEdited;

        private int Compare(ScannedItem a, ScannedItem b)
        {
            switch (Sort)
            {
                case SortColumn.Material: return string.Compare(a.MaterialName, b.MaterialName, StringComparison.OrdinalIgnoreCase);
                case SortColumn.Flavour: return string.Compare(a.Flavour, b.Flavour, StringComparison.OrdinalIgnoreCase);
                case SortColumn.Curve: return string.Compare(a.Curve, b.Curve, StringComparison.OrdinalIgnoreCase);
                case SortColumn.Status: return a.Status.CompareTo(b.Status);
                case SortColumn.Output: return string.Compare(a.Outputs.OcsPath ?? a.Outputs.MaterialPath, b.Outputs.OcsPath ?? b.Outputs.MaterialPath, StringComparison.OrdinalIgnoreCase);
                case SortColumn.Review: return a.ReviewReasons.Count.CompareTo(b.ReviewReasons.Count);
                default: return string.Compare(a.SourceAssetPath, b.SourceAssetPath, StringComparison.OrdinalIgnoreCase);
            }
        }
    }
}

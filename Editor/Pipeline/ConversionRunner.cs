using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.Linq;
using System.Threading.Tasks;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.IO;
using MaterialConverter.Readers.UnityMaterial;
using MaterialConverter.Model.Options;

namespace MaterialConverter.Pipeline
{
    /// <summary>
    /// Takes files and folders to converted materials, the same way for the CLI, Unity batch mode and the editor window:
    /// plans which source files to read (an OBJ brings its mtllib files; an MTL no planned OBJ references stands alone) and
    /// hands each to its format's <see cref="ISourceFileConversion"/>. It knows no format itself. <see cref="ConvertAll"/>
    /// converts a plan on several threads with the same results, in the same order, as one thread.
    /// </summary>
    public sealed class ConversionRunner
    {
        private readonly IFileSystem m_FileSystem;
        private readonly ConversionContext m_Context;
        private readonly List<ISourceFileConversion> m_Formats;
        /// <summary>Each planned file's path relative to the input folder it was found in (<see cref="FileResult.DisplayPath"/>).</summary>
        private readonly Dictionary<string, string> m_DisplayPaths = new Dictionary<string, string>(StringComparer.Ordinal);

        public ConversionRunner(ConversionOptions options, IFileSystem? fileSystem = null)
        {
            m_FileSystem = fileSystem ?? PhysicalFileSystem.Instance;
            m_Context = new ConversionContext(options, m_FileSystem);
            var mtl = new MtlFileConversion(m_Context);
            m_Formats = new List<ISourceFileConversion>
            {
                new ObjFileConversion(m_Context, mtl), mtl, new FbxFileConversion(m_Context), new GltfFileConversion(m_Context), new UnityMaterialFileConversion(m_Context),
            };
            SupportedExtensions = m_Formats.SelectMany(f => f.Extensions).ToArray();
        }

        /// <summary>
        /// Where embedded images are extracted: GLB bufferViews and data: URIs into a sub-folder named after the glTF file,
        /// FBX Video content into one named like the FBX SDK's own ("model.fbm" for model.fbx). A second file of the same name
        /// from another folder gets its own ("model_2.fbm"), so neither overwrites or borrows the other's images. Null leaves
        /// them unextracted (reported missing, saying that the file embeds them).
        /// </summary>
        public string? ImageFolder
        {
            get => m_Context.ImageFolder;
            set => m_Context.ImageFolder = value;
        }

        /// <summary>
        /// How FBX files are read: the built-in reader (default), or another <see cref="IFbxMaterialReader"/> such as the
        /// Autodesk FBX SDK's (<see cref="FbxMaterialReaders.FindSdk"/>). Textures are found and materials interpreted the
        /// same way whichever reads.
        /// </summary>
        public IFbxMaterialReader FbxMaterialReader
        {
            get => m_Context.FbxMaterialReader;
            set => m_Context.FbxMaterialReader = value;
        }

        /// <summary>Reads Unity .mat files into snapshots (matconv's YAML reader); without one, .mat inputs are reported.</summary>
        public IUnityMaterialFileReader? UnityMaterials
        {
            get => m_Context.UnityMaterials;
            set => m_Context.UnityMaterials = value;
        }

        /// <summary>The extensions of every format this runner reads (OBJ, MTL, FBX, glTF, GLB, Unity .mat), in a fixed order.</summary>
        public IReadOnlyList<string> SupportedExtensions { get; }

        /// <summary>Whether a format of this runner reads <paramref name="path"/>, by its extension.</summary>
        public bool IsSupported(string path) => FormatOf(path) != null;

        private ISourceFileConversion? FormatOf(string path)
        {
            var extension = System.IO.Path.GetExtension(path).ToLowerInvariant();
            return m_Formats.FirstOrDefault(f => f.Extensions.Contains(extension));
        }

        /// <summary>
        /// The source files to read for <paramref name="inputs"/>, in a stable order: named files as given, folders searched
        /// recursively (sorted). MTL files that a planned OBJ references are left to that OBJ, so nothing converts twice.
        /// </summary>
        public List<string> Plan(IEnumerable<string> inputs, DiagnosticBag diagnostics)
        {
            var files = new List<string>();
            var seen = new HashSet<string>(StringComparer.Ordinal);
            foreach (var input in inputs)
            {
                var full = m_FileSystem.GetFullPath(input);
                if (m_FileSystem.DirectoryExists(full))
                {
                    var found = new List<string>();
                    CollectFolder(full, found, 0);
                    found.Sort(StringComparer.Ordinal);
                    foreach (var file in found)
                    {
                        if (!seen.Add(file)) continue;
                        files.Add(file);
                        m_DisplayPaths[file] = RelativeTo(full, file);
                    }
                }
                else if (m_FileSystem.FileExists(full))
                {
                    if (!IsSupported(full))
                        diagnostics.Add(Severity.Error, ConversionCodes.UnsupportedInput, new SourceLocation(input),
                            "'" + input + "' is not a format this version reads (" + string.Join(" ", SupportedExtensions) + ").", "skipped it");
                    else if (seen.Add(full)) files.Add(full);
                }
                else
                {
                    diagnostics.Add(Severity.Error, ConversionCodes.InputNotFound, new SourceLocation(input), "'" + input + "' does not exist.", "skipped it");
                }
            }

            var readByOthers = new HashSet<string>(StringComparer.OrdinalIgnoreCase);
            foreach (var file in files)
                foreach (var other in FormatOf(file)!.FilesItReads(file))
                    readByOthers.Add(Normalize(other));
            var planned = new List<string>();
            foreach (var file in files)
                if (!readByOthers.Contains(Normalize(file))) planned.Add(file);
            return planned;
        }

        /// <summary>
        /// Whether converting <paramref name="path"/> may run on a worker thread beside other files; false when its reader
        /// calls a thread-bound host API (the editor's Unity material reader), so a parallel scan converts it on its own thread.
        /// </summary>
        public bool ConvertsOnAnyThread(string path) => FormatOf(path)?.ConvertsOnAnyThread ?? true;

        /// <summary>Converts one planned file with its format's conversion.</summary>
        public FileResult Convert(string path)
        {
            var format = FormatOf(path);
            FileResult result;
            if (format != null) result = format.Convert(path);
            else
            {
                result = new FileResult(path, System.IO.Path.GetExtension(path).TrimStart('.').ToLowerInvariant());
                result.Diagnostics.Add(Severity.Error, ConversionCodes.UnsupportedInput, new SourceLocation(path),
                    "'" + path + "' is not a format this version reads (" + string.Join(" ", SupportedExtensions) + ").", "skipped it");
            }
            if (m_DisplayPaths.TryGetValue(path, out var display)) result.DisplayPath = display;
            return result;
        }

        /// <summary>
        /// Converts <paramref name="plan"/> on up to <paramref name="jobs"/> threads and hands the files back in plan order,
        /// each with <paramref name="perMaterial"/> (a preview) already run on every material, also in parallel. Files are
        /// taken a few per thread at a time (<see cref="FilesPerJob"/>), the next few while the caller handles the last, so
        /// what is in flight stays bounded however long the plan. Every stage works on its own file or material, and the
        /// run's shared caches (texture lookup, images) give answers that do not depend on order, so output, report order and
        /// diagnostics are those of a one-thread run; with one job nothing leaves the calling thread, and a file whose reader
        /// is bound to a thread (<see cref="ConvertsOnAnyThread"/>) is converted on the calling thread, the plan then not
        /// drawn ahead. <paramref name="perMaterial"/> runs on any thread. Runs lazily, as the caller enumerates.
        /// </summary>
        public IEnumerable<FileResult> ConvertAll(IReadOnlyList<string> plan, int jobs, Action<FileResult, MaterialResult>? perMaterial = null)
        {
            jobs = Math.Max(1, jobs);
            foreach (var file in plan)
                if (FormatOf(file) is IExtractsImages extracts) m_Context.ImageFolderFor(m_FileSystem.GetFullPath(file), extracts.ImageFolderExtension);
            if (jobs == 1)
            {
                foreach (var path in plan)
                {
                    var file = Convert(path);
                    if (perMaterial != null) foreach (var material in file.Materials) perMaterial(file, material);
                    yield return file;
                }
                yield break;
            }
            var window = jobs * FilesPerJob;
            var anyThread = new bool[plan.Count];
            var allAnyThread = true;
            for (var i = 0; i < plan.Count; i++) allAnyThread &= anyThread[i] = ConvertsOnAnyThread(plan[i]);
            if (!allAnyThread)
            {
                for (var start = 0; start < plan.Count; start += window)
                    foreach (var file in Batch(plan, start, window, jobs, perMaterial, anyThread)) yield return file;
                yield break;
            }
            var next = Task.Run(() => Batch(plan, 0, window, jobs, perMaterial, anyThread));
            for (var start = 0; start < plan.Count; start += window)
            {
                var files = next.GetAwaiter().GetResult();
                var following = start + window;
                if (following < plan.Count) next = Task.Run(() => Batch(plan, following, window, jobs, perMaterial, anyThread));
                foreach (var file in files) yield return file;
            }
        }

        /// <summary>Up to <paramref name="count"/> planned files from <paramref name="start"/>, converted and given their per-material step, in plan order.</summary>
        private FileResult[] Batch(IReadOnlyList<string> plan, int start, int count, int jobs, Action<FileResult, MaterialResult>? perMaterial, bool[] anyThread)
        {
            var files = ParallelWork.Map(Math.Min(count, plan.Count - start), jobs, i => Convert(plan[start + i]), i => anyThread[start + i]);
            if (perMaterial == null) return files;
            var materials = new List<KeyValuePair<FileResult, MaterialResult>>();
            foreach (var file in files)
                foreach (var material in file.Materials) materials.Add(new KeyValuePair<FileResult, MaterialResult>(file, material));
            ParallelWork.ForEach(materials, jobs, pair => perMaterial(pair.Key, pair.Value));
            return files;
        }

        /// <summary>
        /// How many files a batch takes per thread. Materials, not files, are spread over the threads, so one is enough to keep
        /// them busy; small batches let the caller write each batch while the next is drawn, instead of waiting on a large one.
        /// </summary>
        public const int FilesPerJob = 1;

        private static string RelativeTo(string folder, string file)
        {
            var relative = file.Length > folder.Length && file.StartsWith(folder, StringComparison.Ordinal)
                ? file.Substring(folder.Length).TrimStart('/', '\\')
                : System.IO.Path.GetFileName(file);
            return relative.Replace('\\', '/');
        }

        private void CollectFolder(string folder, List<string> found, int depth)
        {
            // Bounded: a symlink loop or a huge tree must not hang a run.
            if (depth > 32) return;
            foreach (var file in m_FileSystem.EnumerateFiles(folder))
                if (IsSupported(file)) found.Add(m_FileSystem.GetFullPath(file));
            foreach (var sub in m_FileSystem.EnumerateDirectories(folder))
            {
                var name = System.IO.Path.GetFileName(sub);
                if (name.StartsWith(".", StringComparison.Ordinal)) continue;
                CollectFolder(sub, found, depth + 1);
            }
        }

        private string Normalize(string path) => PathText.Normalize(m_FileSystem.GetFullPath(path));
    }
}

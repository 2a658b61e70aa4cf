using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.Linq;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.IO;
using MaterialConverter.Readers.UnityMaterial;
using MaterialConverter.Model.Options;

namespace MaterialConverter.Pipeline
{
    /// <summary>
    /// Takes files and folders to converted materials, the same way for the CLI, Unity batch mode and the editor window:
    /// plans which source files to read (an OBJ brings its mtllib files; an MTL no planned OBJ references stands alone) and
    /// hands each to its format's <see cref="ISourceFileConversion"/>. It knows no format itself.
    /// </summary>
    public sealed class ConversionRunner
    {
        private readonly IFileSystem m_FileSystem;
        private readonly ConversionContext m_Context;
        private readonly List<ISourceFileConversion> m_Formats;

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
                        if (seen.Add(file)) files.Add(file);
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
            if (format != null) return format.Convert(path);
            var result = new FileResult(path, System.IO.Path.GetExtension(path).TrimStart('.').ToLowerInvariant());
            result.Diagnostics.Add(Severity.Error, ConversionCodes.UnsupportedInput, new SourceLocation(path),
                "'" + path + "' is not a format this version reads (" + string.Join(" ", SupportedExtensions) + ").", "skipped it");
            return result;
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

using System;
using System.Collections.Generic;
using System.Diagnostics;
using MaterialConverter.Interpretation.Mtl;
using MaterialConverter.Readers.Mtl;

namespace MaterialConverter.Pipeline
{
    /// <summary>
    /// A stand-alone MTL file (one no planned OBJ references), and the libraries an OBJ brings (<see cref="ObjFileConversion"/>):
    /// read with the run's limits and texture lookup, every material interpreted as MTL classic or PBR extension.
    /// </summary>
    internal sealed class MtlFileConversion : ISourceFileConversion
    {
        private static readonly string[] s_Extensions = { ".mtl" };
        private readonly ConversionContext m_Context;

        public MtlFileConversion(ConversionContext context)
        {
            m_Context = context;
        }

        public IReadOnlyList<string> Extensions => s_Extensions;

        public IEnumerable<string> FilesItReads(string fullPath) => Array.Empty<string>();

        public bool ConvertsOnAnyThread => true;

        public FileResult Convert(string path)
        {
            var clock = Stopwatch.StartNew();
            var library = Read(path, null, null);
            var result = new FileResult(path, "mtl") { Exporter = library.Exporter?.DisplayName };
            result.Diagnostics.AddRange(library.Diagnostics);
            AddMaterials(result, library, null);
            result.ReadTime = clock.Elapsed;
            return result;
        }

        /// <summary>Reads a library, for a model in <paramref name="objPath"/>'s folder whose exporter hints at the MTL's when given.</summary>
        internal MtlLibrary Read(string mtlPath, string? objPath, WavefrontExporter? objExporter)
        {
            var fileSystem = m_Context.FileSystem;
            var options = new MtlReaderOptions
            {
                FileSystem = fileSystem,
                ResolveTexture = m_Context.ResolveTexture,
                ModelFolder = objPath != null ? System.IO.Path.GetDirectoryName(fileSystem.GetFullPath(objPath)) : null,
                ExporterHint = objExporter,
                MaxFileSize = m_Context.Limits.MaxMaterialFileBytes,
                MaxLineLength = m_Context.Limits.MaxLineLength,
                MaxMaterials = m_Context.Limits.MaxMaterialsPerFile,
            };
            return MtlReader.ReadFile(mtlPath, options);
        }

        /// <summary>Converts every material of <paramref name="library"/>; with <paramref name="used"/>, marks which the model uses.</summary>
        internal void AddMaterials(FileResult result, MtlLibrary library, HashSet<string>? used)
        {
            foreach (var material in library.Materials)
            {
                var options = m_Context.Options.For(library.FileName, material.Name);
                var converted = MaterialConversion.Convert(material, options, MtlInterpreter.Interpret);
                if (used != null) converted.IsUsed = used.Contains(material.Name);
                result.Materials.Add(converted);
            }
        }
    }
}

using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.Linq;
using MaterialConverter.Interpretation.Fbx;
using MaterialConverter.Readers.Fbx;

namespace MaterialConverter.Pipeline
{
    /// <summary>
    /// An FBX file: read by the context's <see cref="IFbxMaterialReader"/> (the built-in one reads materials only, streamed
    /// from disk) with the run's limits and texture lookup, embedded media extracted into a folder named like the FBX SDK's
    /// own ("model.fbm"), every material interpreted by its flavour.
    /// </summary>
    internal sealed class FbxFileConversion : ISourceFileConversion, IExtractsImages
    {
        private static readonly string[] s_Extensions = { ".fbx" };
        private readonly ConversionContext m_Context;

        public FbxFileConversion(ConversionContext context)
        {
            m_Context = context;
        }

        public IReadOnlyList<string> Extensions => s_Extensions;

        public IEnumerable<string> FilesItReads(string fullPath) => Array.Empty<string>();

        /// <summary>Embedded images go to "model.fbm", the folder the FBX SDK itself would name.</summary>
        public string ImageFolderExtension => ".fbm";

        // The built-in reader keeps its buffers per thread; the FBX SDK reader serialises its own imports.
        public bool ConvertsOnAnyThread => true;

        public FileResult Convert(string path)
        {
            var clock = Stopwatch.StartNew();
            var full = m_Context.FileSystem.GetFullPath(path);
            var limits = m_Context.Limits;
            var options = new FbxReaderOptions
            {
                MaxEmbeddedBytes = limits.MaxDecompressedBytes,
                MaxArrayBytes = limits.MaxDecompressedBytes,
                MaxDepth = limits.MaxNestingDepth,
                // ASCII FBX is held in memory whole, so it never takes more than the reader's own 1 GiB bound.
                MaxAsciiBytes = Math.Min(limits.MaxModelFileBytes, new FbxReaderOptions().MaxAsciiBytes),
                EmbeddedFolder = m_Context.ImageFolderFor(full, ImageFolderExtension),
                ResolveTexture = m_Context.ResolveTexture,
            };
            var read = m_Context.FbxMaterialReader.Read(full, options);
            // A reader without the built-in record tree (the FBX SDK) names the exporter on each material only.
            var result = new FileResult(path, "fbx") { Exporter = read.Exporter ?? read.Materials.FirstOrDefault()?.Exporter };
            result.Diagnostics.AddRange(read.Diagnostics);
            result.ReadTime = clock.Elapsed;
            foreach (var material in read.Materials)
            {
                var converted = MaterialConversion.Convert(material, m_Context.Options.For(System.IO.Path.GetFileName(full), material.Name), FbxInterpreter.Interpret);
                converted.IsUsed = read.ModelsUsing(material).Count > 0;
                result.Materials.Add(converted);
            }
            return result;
        }
    }
}

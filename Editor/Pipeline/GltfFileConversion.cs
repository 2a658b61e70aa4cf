using System;
using System.Collections.Generic;
using System.Diagnostics;
using MaterialConverter.Interpretation.Gltf;
using MaterialConverter.Model.IO;
using MaterialConverter.Readers.Gltf;

namespace MaterialConverter.Pipeline
{
    /// <summary>
    /// One .gltf or .glb: read its materials (external images found through the run's texture lookup, embedded ones
    /// extracted into a folder named after the file when the run extracts images), interpret each, build and validate its graph.
    /// </summary>
    internal sealed class GltfFileConversion : ISourceFileConversion, IExtractsImages
    {
        private static readonly string[] s_Extensions = { ".gltf", ".glb" };
        private readonly ConversionContext m_Context;

        public GltfFileConversion(ConversionContext context)
        {
            m_Context = context;
        }

        public IReadOnlyList<string> Extensions => s_Extensions;

        public IEnumerable<string> FilesItReads(string fullPath) => Array.Empty<string>();

        /// <summary>Embedded images go to a folder named after the file ("model" for model.glb).</summary>
        public string ImageFolderExtension => "";

        public bool ConvertsOnAnyThread => true;

        public FileResult Convert(string path)
        {
            var clock = Stopwatch.StartNew();
            var fileSystem = m_Context.FileSystem;
            var full = fileSystem.GetFullPath(path);
            var limits = m_Context.Limits;
            var readerOptions = new GltfReaderOptions
            {
                MaxJsonBytes = limits.MaxMaterialFileBytes,
                MaxImageBytes = limits.MaxDecompressedBytes,
                MaxDepth = limits.MaxNestingDepth,
                ExtractImagesTo = m_Context.ImageFolderFor(full, ImageFolderExtension),
                ResolveTexture = m_Context.ResolveTexture,
            };
            // The physical reader seeks to image bytes and never loads meshes; other file systems hand over the whole file.
            var document = fileSystem is PhysicalFileSystem ? GltfReader.ReadFile(full, readerOptions) : GltfReader.Read(fileSystem.ReadAllBytes(full), full, readerOptions);
            var result = new FileResult(path, document.IsBinary ? "glb" : "gltf") { Exporter = document.Generator };
            result.Diagnostics.AddRange(document.Diagnostics);
            for (var i = 0; i < document.Materials.Count; i++)
            {
                var material = document.Materials[i];
                var converted = MaterialConversion.Convert(material, m_Context.Options.For(path, material.Name), GltfInterpreter.Interpret);
                converted.IsUsed = document.IsUsedByDefault(i);
                result.Materials.Add(converted);
            }
            result.ReadTime = clock.Elapsed;
            return result;
        }
    }
}

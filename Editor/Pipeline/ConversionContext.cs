using System;
using System.Collections.Generic;
using MaterialConverter.Model.IO;
using MaterialConverter.Model.Options;
using MaterialConverter.Model.Textures;
using MaterialConverter.Readers.UnityMaterial;

namespace MaterialConverter.Pipeline
{
    /// <summary>
    /// What every format's conversion shares within one run: the options, the file system, the one texture lookup every
    /// reader is given (so every format searches alike, with one cache), the readers a host plugs in, and the folders
    /// embedded images are extracted to. Thread-safe: the runner converts files on several threads at once.
    /// </summary>
    internal sealed class ConversionContext
    {
        private readonly TextureResolver m_Resolver;
        /// <summary>The extraction folder each source file got: two files named alike in different folders must not share one.</summary>
        private readonly Dictionary<string, string> m_ImageFolders = new Dictionary<string, string>(StringComparer.Ordinal);
        private readonly OutputNames m_ImageFolderNames = new OutputNames();

        public ConversionContext(ConversionOptions options, IFileSystem fileSystem)
        {
            Options = options;
            FileSystem = fileSystem;
            var resolverOptions = new TextureResolverOptions();
            resolverOptions.SearchFolders.AddRange(options.TextureSearchFolders);
            m_Resolver = new TextureResolver(fileSystem, resolverOptions);
            // One resolver for the run, so its caches serve every file; its answers do not depend on the order of questions.
            ResolveTexture = (written, referencing, model) =>
            {
                lock (m_Resolver) return m_Resolver.Resolve(written, referencing, model);
            };
            FbxMaterialReader = new BuiltInFbxMaterialReader(fileSystem);
        }

        public ConversionOptions Options { get; }
        public IFileSystem FileSystem { get; }
        public ReaderLimits Limits => Options.Limits;
        /// <summary>The run's texture lookup, handed to every reader's options.</summary>
        public TextureLookup ResolveTexture { get; }
        /// <summary>Where embedded images go (see <see cref="ConversionRunner.ImageFolder"/>); null leaves them unextracted.</summary>
        public string? ImageFolder { get; set; }
        public IUnityMaterialFileReader? UnityMaterials { get; set; }
        public IFbxMaterialReader FbxMaterialReader { get; set; }

        /// <summary>This source file's folder under <see cref="ImageFolder"/> ("stem + extension", unique per file), or null without one.</summary>
        public string? ImageFolderFor(string fullPath, string extension)
        {
            if (ImageFolder == null) return null;
            string? name;
            lock (m_ImageFolders)
            {
                if (!m_ImageFolders.TryGetValue(fullPath, out name))
                {
                    name = m_ImageFolderNames.Claim(System.IO.Path.GetFileNameWithoutExtension(fullPath), extension);
                    m_ImageFolders[fullPath] = name;
                }
            }
            return System.IO.Path.Combine(ImageFolder, name);
        }
    }
}

using System.Collections.Generic;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.IO;
using MaterialConverter.Model.Options;
using MaterialConverter.Pipeline;
using MaterialConverter.Readers.UnityMaterial;

namespace MaterialConverter.Workflow
{
    /// <summary>
    /// <see cref="ISourceConverter"/> over <see cref="ConversionRunner"/>: the same planning and conversion as <c>matconv</c>.
    /// A runner is made per call because its options are fixed at construction and a re-conversion brings new overrides.
    /// </summary>
    public sealed class RunnerSourceConverter : ISourceConverter
    {
        private readonly IFileSystem m_FileSystem;
        private ConversionRunner? m_ThreadRule;

        /// <param name="fileSystem">Where files are read; the physical one by default.</param>
        /// <param name="fbxReader">How FBX files are read; null for the built-in reader (see <see cref="FbxMaterialReaders"/>).</param>
        /// <param name="unityMaterials">How Unity .mat files are read (the editor gives its AssetDatabase reader); null reports them unread.</param>
        public RunnerSourceConverter(IFileSystem? fileSystem = null, IFbxMaterialReader? fbxReader = null, IUnityMaterialFileReader? unityMaterials = null)
        {
            m_FileSystem = fileSystem ?? PhysicalFileSystem.Instance;
            FbxReader = fbxReader;
            UnityMaterials = unityMaterials;
        }

        /// <summary>How FBX files are read; null for the built-in reader. A host may switch it between scans.</summary>
        public IFbxMaterialReader? FbxReader { get; set; }

        /// <summary>How Unity .mat files are read; null leaves them reported as unread (see <see cref="UnityMaterialFileConversion"/>).</summary>
        public IUnityMaterialFileReader? UnityMaterials { get; }

        public List<string> Plan(IEnumerable<string> inputs, ConversionOptions options, DiagnosticBag diagnostics)
            => new ConversionRunner(options, m_FileSystem).Plan(inputs, diagnostics);

        public FileResult Convert(string path, ConversionOptions options)
        {
            var runner = new ConversionRunner(options, m_FileSystem);
            if (FbxReader != null) runner.FbxMaterialReader = FbxReader;
            runner.UnityMaterials = UnityMaterials;
            return runner.Convert(path);
        }

        /// <summary>Asked once per planned file; the answer depends only on the readers, so one runner answers every call.</summary>
        public bool ConvertsOnAnyThread(string path)
            => (m_ThreadRule ??= new ConversionRunner(new ConversionOptions(), m_FileSystem) { UnityMaterials = UnityMaterials }).ConvertsOnAnyThread(path);

        public string GetFullPath(string path) => m_FileSystem.GetFullPath(path);
    }
}

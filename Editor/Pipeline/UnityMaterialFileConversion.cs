using System;
using System.Collections.Generic;
using System.Diagnostics;
using MaterialConverter.Interpretation.Unity;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Readers.UnityMaterial;

namespace MaterialConverter.Pipeline
{
    /// <summary>
    /// One Unity .mat: the host's reader (matconv's YAML reader; the editor's Material API) gives snapshots, each becomes a
    /// SourceMaterial and is interpreted by its shader, built and validated. Without a reader the file is reported, not guessed at.
    /// </summary>
    internal sealed class UnityMaterialFileConversion : ISourceFileConversion
    {
        private static readonly string[] s_Extensions = { ".mat" };
        private readonly ConversionContext m_Context;

        public UnityMaterialFileConversion(ConversionContext context)
        {
            m_Context = context;
        }

        public IReadOnlyList<string> Extensions => s_Extensions;

        public IEnumerable<string> FilesItReads(string fullPath) => Array.Empty<string>();

        public bool ConvertsOnAnyThread => m_Context.UnityMaterials?.ReadsOnAnyThread ?? true;

        public FileResult Convert(string path)
        {
            var clock = Stopwatch.StartNew();
            var result = new FileResult(path, UnitySourceMaterial.Format) { Exporter = "Unity Editor" };
            var reader = m_Context.UnityMaterials;
            if (reader == null)
            {
                result.Diagnostics.Add(Severity.Error, ConversionCodes.UnsupportedInput, new SourceLocation(path),
                    "Reading Unity .mat files needs a Unity material reader, which whoever runs this conversion did not give it (matconv reads the YAML and the .meta files; the Unity editor reads materials through the AssetDatabase).", "skipped it");
                return result;
            }
            var file = reader.Read(path);
            result.Diagnostics.AddRange(file.Diagnostics);
            foreach (var snapshot in file.Materials)
                result.Materials.Add(MaterialConversion.Convert(UnitySourceMaterial.From(snapshot), m_Context.Options.For(path, snapshot.Name), UnityInterpreter.Interpret));
            result.ReadTime = clock.Elapsed;
            return result;
        }
    }
}

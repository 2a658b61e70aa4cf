using System;
using System.Collections.Generic;
using System.Diagnostics;
using MaterialConverter.Readers.Mtl;

namespace MaterialConverter.Pipeline
{
    /// <summary>
    /// An OBJ file: scanned for its <c>mtllib</c> libraries and <c>usemtl</c> statements (geometry skipped), each library read
    /// and converted for this model (<see cref="MtlFileConversion"/>), materials marked used or not.
    /// </summary>
    internal sealed class ObjFileConversion : ISourceFileConversion
    {
        private static readonly string[] s_Extensions = { ".obj" };
        private readonly ConversionContext m_Context;
        private readonly MtlFileConversion m_Libraries;
        private readonly Dictionary<string, ObjScanResult> m_Scans = new Dictionary<string, ObjScanResult>(StringComparer.Ordinal);

        public ObjFileConversion(ConversionContext context, MtlFileConversion libraries)
        {
            m_Context = context;
            m_Libraries = libraries;
        }

        public IReadOnlyList<string> Extensions => s_Extensions;

        public IEnumerable<string> FilesItReads(string fullPath)
        {
            foreach (var library in Scan(fullPath).Libraries)
                if (library.ResolvedPath != null) yield return library.ResolvedPath;
        }

        // OBJ and MTL reading is pure: nothing shared between files.
        public bool ConvertsOnAnyThread => true;

        public FileResult Convert(string path)
        {
            var clock = Stopwatch.StartNew();
            var scan = Scan(path);
            var result = new FileResult(path, "obj") { Exporter = scan.Exporter?.DisplayName };
            var used = new HashSet<string>(scan.UsedMaterialNames(), StringComparer.Ordinal);
            var libraries = new List<MtlLibrary>();
            foreach (var reference in scan.Libraries)
            {
                if (reference.ResolvedPath == null) continue;
                libraries.Add(m_Libraries.Read(reference.ResolvedPath, path, scan.Exporter));
            }
            ObjMaterialScanner.ReportUndefinedMaterials(scan, libraries);
            result.Diagnostics.AddRange(scan.Diagnostics);
            foreach (var library in libraries)
            {
                result.Diagnostics.AddRange(library.Diagnostics);
                m_Libraries.AddMaterials(result, library, used);
            }
            result.ReadTime = clock.Elapsed;
            return result;
        }

        /// <summary>Scans once per run: planning and converting both need the OBJ's libraries (and files convert on several threads).</summary>
        private ObjScanResult Scan(string path)
        {
            lock (m_Scans)
                if (m_Scans.TryGetValue(path, out var known)) return known;
            var limits = m_Context.Limits;
            var options = new ObjScanOptions { FileSystem = m_Context.FileSystem, MaxFileSize = limits.MaxModelFileBytes, MaxLineLength = limits.MaxLineLength };
            var scan = ObjMaterialScanner.ScanFile(path, options);
            lock (m_Scans)
            {
                // A file is converted by one thread, so a second scan of it can only come from planning: keep the first.
                if (m_Scans.TryGetValue(path, out var known)) return known;
                m_Scans[path] = scan;
            }
            return scan;
        }
    }
}

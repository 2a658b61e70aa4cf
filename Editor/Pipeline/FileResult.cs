using System;
using System.Collections.Generic;
using MaterialConverter.Model.Diagnostics;

namespace MaterialConverter.Pipeline
{
    /// <summary>One source file converted: its materials and the diagnostics that belong to the file rather than to a material.</summary>
    public sealed class FileResult
    {
        public FileResult(string path, string format)
        {
            Path = path;
            Format = format;
            DisplayPath = System.IO.Path.GetFileName(path);
        }

        public string Path { get; }
        /// <summary>
        /// The path as a person tells this file from the others of the run: relative to the input folder it was found in
        /// ("lib_003/model.obj"), the file's name when it was named itself; forward slashes. Set by the runner.
        /// </summary>
        public string DisplayPath { get; set; } = "";
        /// <summary>"mtl", "obj", ...</summary>
        public string Format { get; }
        /// <summary>The exporting tool the file names, when it does.</summary>
        public string? Exporter { get; set; }
        public List<MaterialResult> Materials { get; } = new List<MaterialResult>();
        public DiagnosticBag Diagnostics { get; } = new DiagnosticBag();
        public TimeSpan ReadTime { get; set; }
    }
}

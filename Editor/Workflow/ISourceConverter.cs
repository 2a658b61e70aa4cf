using System.Collections.Generic;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Options;
using MaterialConverter.Pipeline;

namespace MaterialConverter.Workflow
{
    /// <summary>
    /// What the window's session needs from the conversion pipeline: which files to read for the inputs, and one file
    /// converted with given options. Behind an interface so the session stays format-agnostic (every reader plugs in behind
    /// <see cref="RunnerSourceConverter"/>) and tests can run it on an in-memory file system.
    /// </summary>
    public interface ISourceConverter
    {
        /// <summary>The source files to read for <paramref name="inputs"/> (files and folders), in a stable order.</summary>
        List<string> Plan(IEnumerable<string> inputs, ConversionOptions options, DiagnosticBag diagnostics);

        /// <summary>One planned file converted; per-material overrides are in <paramref name="options"/>.</summary>
        FileResult Convert(string path, ConversionOptions options);

        /// <summary>Whether <see cref="Convert"/> of <paramref name="path"/> may run on a worker thread (false: on the scanning thread).</summary>
        bool ConvertsOnAnyThread(string path);

        /// <summary>The full path the converter reads for a path the user gave (project-relative paths are relative to the project).</summary>
        string GetFullPath(string path);
    }
}

using System.Collections.Generic;

namespace MaterialConverter.Pipeline
{
    /// <summary>
    /// One source format taken through the pipeline: its reader with the run's options, then every material interpreted,
    /// built and validated. The runner plans and dispatches by extension; everything a format needs lives in its class.
    /// </summary>
    internal interface ISourceFileConversion
    {
        /// <summary>The file extensions this format reads, lower case with the dot (".fbx").</summary>
        IReadOnlyList<string> Extensions { get; }

        /// <summary>Other planned files this file reads itself (an OBJ's mtllib files), so they are not converted twice.</summary>
        IEnumerable<string> FilesItReads(string fullPath);

        FileResult Convert(string path);

        /// <summary>Whether <see cref="Convert"/> may run on any thread, beside other conversions (see <see cref="ConversionRunner.ConvertsOnAnyThread"/>).</summary>
        bool ConvertsOnAnyThread { get; }
    }
}

using System.Collections.Generic;
using System.Text;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.IO;
using MaterialConverter.Model.Source;

namespace MaterialConverter.Model.Textures
{
    /// <summary>
    /// Records what a <see cref="TextureLookup"/> found on a texture binding, and says so: the one rule every reader follows
    /// for an exact hit (silent), a file found elsewhere (Info, where), or none (Lost, every place tried).
    /// </summary>
    public static class TextureBinding
    {
        private const int k_MaxListedInMessage = 3;

        /// <summary>A lookup that checks the path as written only (relative to the referencing file, or absolute): a reader's default.</summary>
        public static TextureLookup AsWrittenOnly(IFileSystem fileSystem) => new TextureResolver(fileSystem, TextureResolverOptions.AsWrittenOnly()).Resolve;

        /// <summary>
        /// Looks <paramref name="texture"/> up, sets <see cref="SourceTexture.ResolvedPath"/> and <see cref="SourceTexture.ResolvedHow"/>,
        /// and reports anything but an exact hit to <paramref name="diagnostics"/>. Returns whether a file was found.
        /// </summary>
        public static bool Resolve(SourceTexture texture, TextureLookup lookup, string referencingFolder, string? modelFolder, DiagnosticBag diagnostics)
            => Bind(texture, lookup(texture.PathAsWritten, referencingFolder, modelFolder), diagnostics);

        /// <summary>Records <paramref name="found"/> on <paramref name="texture"/> and reports it; returns whether a file was found.</summary>
        public static bool Bind(SourceTexture texture, TextureResolution found, DiagnosticBag diagnostics)
        {
            texture.ResolvedPath = found.ResolvedPath;
            texture.ResolvedHow = found.Found ? found.How : null;
            Report(found, texture.Location, diagnostics);
            return found.Found;
        }

        private static void Report(TextureResolution result, SourceLocation location, DiagnosticBag diagnostics)
        {
            var written = "'" + result.PathAsWritten + "'";
            switch (result.Kind)
            {
                case TextureResolutionKind.AsWritten:
                    return;
                case TextureResolutionKind.CaseDiffers:
                    diagnostics.Add(Severity.Info, TextureCodes.CaseDiffers, location, written + " exists only with different letter case: " + result.ResolvedPath, "used that file");
                    return;
                case TextureResolutionKind.Decoded:
                    diagnostics.Add(Severity.Info, TextureCodes.Decoded, location, written + " found " + result.How + ": " + result.ResolvedPath, "used that file");
                    return;
                case TextureResolutionKind.SearchFolder:
                    diagnostics.Add(Severity.Info, TextureCodes.FoundInSearchFolder, location, written + " not found nearby; found " + result.How + ": " + result.ResolvedPath, "used that file");
                    if (result.OtherCandidates > 0)
                        diagnostics.Add(Severity.Info, TextureCodes.Ambiguous, location,
                            written + ": " + (result.OtherCandidates + 1) + " files in the search folders have this name", "chose the one whose path matches best: " + result.ResolvedPath);
                    return;
                case TextureResolutionKind.Missing:
                    diagnostics.Add(Severity.Info, TextureCodes.Missing, location, written + " not found; " + SummariseTried(result.Tried), "no file bound; the path is kept as written");
                    return;
                case TextureResolutionKind.Invalid:
                    diagnostics.Add(Severity.Error, TextureCodes.InvalidPath, location, written + " is not a usable file path (" + result.How + ")", "no file bound");
                    return;
                default:
                    diagnostics.Add(Severity.Info, TextureCodes.FoundNearby, location, written + " not found as written; found " + result.How + ": " + result.ResolvedPath, "used that file");
                    return;
            }
        }

        private static string SummariseTried(IReadOnlyList<string> tried)
        {
            var text = new StringBuilder("looked in ").Append(tried.Count).Append(tried.Count == 1 ? " place: " : " places: ");
            for (var i = 0; i < tried.Count && i < k_MaxListedInMessage; i++)
            {
                if (i > 0) text.Append(", ");
                text.Append(tried[i]);
            }
            if (tried.Count > k_MaxListedInMessage) text.Append(" (+").Append(tried.Count - k_MaxListedInMessage).Append(" more)");
            return text.ToString();
        }
    }
}

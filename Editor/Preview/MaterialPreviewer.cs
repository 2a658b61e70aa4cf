using System;
using System.Collections.Generic;
using System.Diagnostics;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Source;
using MaterialConverter.Octane.Graph;

namespace MaterialConverter.Preview
{
    /// <summary>
    /// Draws both swatches of a converted material and measures their difference: the source as its own application shades
    /// it (from the source properties alone) and the conversion as the built Octane graph's pins say (never from the
    /// SurfaceDescription between them), so a wrong interpretation and a wrong graph both show. What the preview itself has
    /// to say (no source model, an image it cannot decode) comes back in <see cref="MaterialPreview.Diagnostics"/>, for the host
    /// to add to the material's own.
    /// </summary>
    public static class MaterialPreviewer
    {
        public static MaterialPreview Preview(SourceMaterial sourceMaterial, OctaneGraph graph, ITextureSource textures, PreviewSettings settings)
        {
            var clock = Stopwatch.StartNew();
            var converted = SwatchRenderer.Render(graph, textures, settings.Swatch);
            var source = settings.Sources.Render(sourceMaterial, textures, settings.Swatch);
            var difference = source != null ? AppearanceDifference.Compare(source, converted) : null;
            var diagnostics = new DiagnosticBag();
            if (source == null)
                diagnostics.Add(Severity.Info, PreviewCodes.SourceNotPreviewed, sourceMaterial.Location,
                    "The preview has no model of how " + sourceMaterial.Format + " materials look in their own application.",
                    "drew the converted swatch only; no appearance difference");
            Report(diagnostics, converted, source);
            return new MaterialPreview(source, converted, difference, settings.ReviewThreshold, clock.Elapsed, diagnostics);
        }

        /// <summary>One PRV001 per image that exists but could not be decoded (missing files were reported when they were resolved, and are left out).</summary>
        private static void Report(DiagnosticBag diagnostics, Swatch converted, Swatch? source)
        {
            var reported = new HashSet<string>(StringComparer.Ordinal);
            foreach (var swatch in source == null ? new[] { converted } : new[] { converted, source })
            foreach (var missing in swatch.MissingImages)
            {
                if (!reported.Add(missing.Key)) continue;
                diagnostics.Add(Severity.Info, PreviewCodes.TextureNotDecoded, new SourceLocation(missing.Key),
                    "The preview cannot show '" + System.IO.Path.GetFileName(missing.Key) + "': " + missing.Value + ".",
                    "drew a flat placeholder tint, marked by a hatched corner; the Octane graph still uses the file");
            }
        }
    }
}

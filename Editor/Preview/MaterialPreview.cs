using System;
using MaterialConverter.Model.Diagnostics;

namespace MaterialConverter.Preview
{
    /// <summary>
    /// A material's two swatches, how far apart they look, and whether that is far enough that a person should check the
    /// conversion. Both swatches are approximations (<see cref="Swatch.Caption"/>).
    /// </summary>
    public sealed class MaterialPreview
    {
        public MaterialPreview(Swatch? source, Swatch converted, AppearanceDifference? difference, double threshold, TimeSpan time, DiagnosticBag diagnostics)
        {
            Diagnostics = diagnostics;
            Source = source;
            Converted = converted;
            Difference = difference;
            Threshold = threshold;
            Time = time;
        }

        /// <summary>The source as its own shading model draws it, or null when its format has no source model.</summary>
        public Swatch? Source { get; }
        /// <summary>The built Octane graph as its material node draws it.</summary>
        public Swatch Converted { get; }
        /// <summary>Source vs converted, or null without a source swatch.</summary>
        public AppearanceDifference? Difference { get; }
        /// <summary>The mean CIEDE2000 difference above which review is suggested.</summary>
        public double Threshold { get; }
        public TimeSpan Time { get; }
        /// <summary>What the preview reported: no source model (PRV002), images it could not decode (PRV001).</summary>
        public DiagnosticBag Diagnostics { get; }

        /// <summary>Drops both swatches' pixels (<see cref="Swatch.DropPixels"/>), keeping them as PNG in <paramref name="store"/> when there is one.</summary>
        public void DropPixels(ISwatchStore? store)
        {
            Source?.DropPixels(store);
            Converted.DropPixels(store);
        }

        /// <summary>True when the mean difference exceeds <see cref="Threshold"/>.</summary>
        public bool ReviewSuggested => Difference != null && Difference.Mean > Threshold;
    }
}

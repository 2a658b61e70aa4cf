using System;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Source;
using MaterialConverter.Model.Surface;
using MaterialConverter.Octane.Building;
using MaterialConverter.Preview;

namespace MaterialConverter.Pipeline
{
    /// <summary>One material taken through the whole pipeline: as read, as interpreted, as built, and everything said on the way.</summary>
    public sealed class MaterialResult
    {
        public MaterialResult(SourceMaterial source, SurfaceDescription surface, OctaneBuildResult build, DiagnosticBag diagnostics, TimeSpan interpretTime, TimeSpan buildTime)
        {
            Source = source;
            Surface = surface;
            Build = build;
            Diagnostics = diagnostics;
            InterpretTime = interpretTime;
            BuildTime = buildTime;
        }

        public SourceMaterial Source { get; }
        public SurfaceDescription Surface { get; }
        public OctaneBuildResult Build { get; }
        /// <summary>Reader, interpreter, builder and validation diagnostics of this material, in that order.</summary>
        public DiagnosticBag Diagnostics { get; }
        public TimeSpan InterpretTime { get; }
        public TimeSpan BuildTime { get; }
        /// <summary>Whether a model uses the material (OBJ usemtl), or null when no model was read.</summary>
        public bool? IsUsed { get; set; }
        /// <summary>Both swatches and their appearance difference, once <see cref="AddPreview"/> has run; null before.</summary>
        public MaterialPreview? Preview { get; private set; }

        /// <summary>
        /// Draws both swatches (<see cref="MaterialPreviewer"/>: the source from <see cref="Source"/>, the conversion from the built
        /// graph), keeps them as <see cref="Preview"/> and adds the preview's diagnostics.
        /// </summary>
        public MaterialPreview AddPreview(ITextureSource textures, PreviewSettings settings)
        {
            var preview = MaterialPreviewer.Preview(Source, Build.Graph, textures, settings);
            AttachPreview(preview);
            return preview;
        }

        /// <summary>Keeps <paramref name="preview"/>, drawn for this very material (now or by an earlier run: a preview cache's), and adds its diagnostics.</summary>
        public void AttachPreview(MaterialPreview preview)
        {
            Diagnostics.AddRange(preview.Diagnostics);
            Preview = preview;
        }

        /// <summary>The most severe diagnostic, or null when there is none.</summary>
        public Severity? WorstSeverity
        {
            get
            {
                Severity? worst = null;
                foreach (var d in Diagnostics)
                    if (worst == null || d.Severity > worst) worst = d.Severity;
                return worst;
            }
        }
    }
}

using System.Collections.Generic;
using MaterialConverter.Model.Options;
using MaterialConverter.Pipeline;
using MaterialConverter.Preview;

namespace MaterialConverter.Cli
{
    /// <summary>
    /// The preview half of <c>matconv convert</c>: swatches and appearance difference for every material, on whichever
    /// thread the runner gives it. Images are decoded by <see cref="StbTextureSource"/> once per run, reduced to what a swatch
    /// needs; each swatch goes to the report's swatch folder (and the cache) as PNG the moment it is drawn, and its pixels
    /// are dropped, so a material costs kilobytes however many there are. A material the <see cref="PreviewCache"/> knows
    /// is not drawn at all. Thread-safe.
    /// </summary>
    public sealed class PreviewOutput
    {
        private readonly CachingTextureSource m_Textures;
        private readonly PreviewSettings m_Settings;
        private readonly PreviewCache? m_Cache;
        private readonly SwatchFiles? m_ReportSwatches;
        private readonly ISwatchStore? m_Store;

        /// <param name="reportSwatches">The HTML report's swatch files, or null without a report.</param>
        /// <param name="cache">The preview cache, or null when it is off.</param>
        public PreviewOutput(PreviewSettings settings, SwatchFiles? reportSwatches, PreviewCache? cache)
        {
            m_Settings = settings;
            var texels = m_Settings.Swatch.TexelsNeeded;
            m_Textures = new CachingTextureSource(new StbTextureSource(texels), CachingTextureSource.DefaultBudgetBytes, texels);
            m_Cache = cache;
            m_ReportSwatches = reportSwatches;
            m_Store = reportSwatches == null && cache == null ? null : new Stores(reportSwatches, cache);
        }

        /// <summary>The preview cache this run reads and writes, or null when it is off.</summary>
        public PreviewCache? Cache => m_Cache;

        /// <summary>What a run's previews draw: the default swatch, and the options' review threshold.</summary>
        public static PreviewSettings SettingsFor(ConversionOptions options) => new PreviewSettings { ReviewThreshold = options.ReviewThreshold };

        /// <summary>Gives <paramref name="material"/> its preview: from the cache when it has it, else drawn (and then cached).</summary>
        public void Preview(FileResult file, MaterialResult material)
        {
            var key = m_Cache?.KeyOf(file, material);
            var cached = key != null ? m_Cache!.Find(key, m_ReportSwatches) : null;
            if (cached != null)
            {
                material.AttachPreview(cached);
                return;
            }
            var recorder = m_Cache != null ? new RecordingTextureSource(m_Textures) : null;
            var preview = material.AddPreview((ITextureSource?)recorder ?? m_Textures, m_Settings);
            preview.DropPixels(m_Store);
            if (key != null) m_Cache!.Put(key, preview, recorder!.Paths);
        }

        /// <summary>A drawn swatch's PNG into the cache and the report, under the one content name both use.</summary>
        private sealed class Stores : ISwatchStore
        {
            private readonly SwatchFiles? m_Report;
            private readonly PreviewCache? m_Cache;

            public Stores(SwatchFiles? report, PreviewCache? cache)
            {
                m_Report = report;
                m_Cache = cache;
            }

            public string Store(byte[] png)
            {
                var name = m_Cache?.StorePng(png);
                return m_Report?.Store(png) ?? name!;
            }
        }

        /// <summary>The images one preview asked for, so its cache entry can check them next time.</summary>
        private sealed class RecordingTextureSource : ITextureSource
        {
            private readonly ITextureSource m_Inner;
            private readonly HashSet<string> m_Paths = new HashSet<string>(System.StringComparer.Ordinal);

            public RecordingTextureSource(ITextureSource inner)
            {
                m_Inner = inner;
            }

            public IReadOnlyCollection<string> Paths => m_Paths;

            public TextureImage? Load(string path, out string? problem)
            {
                m_Paths.Add(path);
                return m_Inner.Load(path, out problem);
            }
        }
    }
}

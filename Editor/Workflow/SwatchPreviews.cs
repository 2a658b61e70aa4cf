using System.Runtime.CompilerServices;
using MaterialConverter.Pipeline;
using MaterialConverter.Preview;

namespace MaterialConverter.Workflow
{
    /// <summary>
    /// The CPU preview renderer of the editor's detail pane: renders both swatches of a material once (per size), keeps them
    /// while the material result lives, and hands them over bottom row first, as Texture2D expects, with the preview itself
    /// (the shading model that drew each side, their difference) for the captions.
    /// </summary>
    public sealed class SwatchPreviews
    {
        /// <summary>One cache for the session: materials of one model share their images, each reduced to what a default swatch samples.</summary>
        private readonly CachingTextureSource m_Textures;
        private readonly ConditionalWeakTable<MaterialResult, SizedPreview> m_Cache = new ConditionalWeakTable<MaterialResult, SizedPreview>();

        public SwatchPreviews(ITextureSource textures)
        {
            m_Textures = new CachingTextureSource(textures, CachingTextureSource.DefaultBudgetBytes, new SwatchOptions().TexelsNeeded);
        }

        /// <summary>Both swatches of <paramref name="material"/> at <paramref name="size"/> pixels, rendered once.</summary>
        public MaterialPreview Preview(MaterialResult material, int size)
        {
            if (!m_Cache.TryGetValue(material, out var cached) || cached.Size != size)
            {
                m_Cache.Remove(material);
                var settings = new PreviewSettings();
                settings.Swatch.Width = size;
                settings.Swatch.Height = size;
                cached = new SizedPreview(size, material.AddPreview(m_Textures, settings));
                m_Cache.Add(material, cached);
            }
            return cached.Preview;
        }

        /// <summary>One swatch ready for a Texture2D (bottom row first), or null when the source has no swatch.</summary>
        public PreviewImage? Render(MaterialResult material, PreviewSubject subject, int size)
        {
            var preview = Preview(material, size);
            var swatch = subject == PreviewSubject.Source ? preview.Source : preview.Converted;
            return swatch == null ? null : new PreviewImage(swatch.Width, swatch.Height, BottomUp(swatch.Rgba, swatch.Width, swatch.Height));
        }

        private static byte[] BottomUp(byte[] topDown, int width, int height)
        {
            var rows = new byte[topDown.Length];
            var stride = width * 4;
            for (var y = 0; y < height; y++) System.Array.Copy(topDown, y * stride, rows, (height - 1 - y) * stride, stride);
            return rows;
        }

        private sealed class SizedPreview
        {
            public SizedPreview(int size, MaterialPreview preview)
            {
                Size = size;
                Preview = preview;
            }

            public int Size { get; }
            public MaterialPreview Preview { get; }
        }
    }
}

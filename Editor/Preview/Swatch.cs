using System;
using System.Collections.Generic;

namespace MaterialConverter.Preview
{
    /// <summary>
    /// One rendered preview: a sphere over a checker backdrop. Always an approximation of what Octane (or the source
    /// application) would show: <see cref="Caption"/> says so wherever a swatch is displayed.
    /// Pixels are stored row by row, top row first (Unity's Texture2D wants bottom first: flip rows when uploading).
    /// A host that keeps thousands of swatches calls <see cref="DropPixels"/> once the difference is measured: the swatch is
    /// then only the name a store gave its PNG, its mean colour and its notes.
    /// </summary>
    public sealed class Swatch
    {
        /// <summary>The words every UI shows beside a swatch.</summary>
        public const string Caption = "Approximate preview (CPU renderer, not Octane)";

        private float[]? m_Linear;
        private byte[]? m_Rgba;
        private bool[]? m_Coverage;
        private byte[]? m_MeanColor;

        internal Swatch(int width, int height, string model, float[] linear, byte[] rgba, bool[] coverage)
        {
            Width = width;
            Height = height;
            Model = model;
            m_Linear = linear;
            m_Rgba = rgba;
            m_Coverage = coverage;
        }

        private Swatch(int width, int height, string model, byte[]? meanColor)
        {
            Width = width;
            Height = height;
            Model = model;
            m_MeanColor = meanColor;
        }

        /// <summary>
        /// A swatch drawn earlier and kept without pixels (a preview cache's): its PNG stored as <paramref name="file"/> (null
        /// when nothing shows it), with the mean colour <see cref="MeanColor"/> gives (null when no pixel shows the sphere).
        /// </summary>
        public static Swatch Stored(int width, int height, string model, string? file, byte[]? meanColor, bool hasPlaceholder)
            => new Swatch(width, height, model, meanColor == null ? null : (byte[])meanColor.Clone()) { File = file, HasPlaceholder = hasPlaceholder };

        public int Width { get; }
        public int Height { get; }
        /// <summary>The shading model that drew it ("Universal material (GGX energy preserving, Lambert)", "Blinn-Phong (MTL illum 2)").</summary>
        public string Model { get; }
        /// <summary>True until <see cref="DropPixels"/>: <see cref="Linear"/>, <see cref="Rgba"/> and <see cref="Coverage"/> are there.</summary>
        public bool HasPixels => m_Rgba != null;
        /// <summary>Linear-light RGB, 3 floats per pixel, before clamping.</summary>
        public float[] Linear => m_Linear ?? throw Dropped();
        /// <summary>sRGB-encoded RGBA bytes (alpha 255), 4 per pixel, including the placeholder mark when there is one.</summary>
        public byte[] Rgba => m_Rgba ?? throw Dropped();
        /// <summary>True where the pixel shows the sphere: the pixels the appearance difference compares.</summary>
        public bool[] Coverage => m_Coverage ?? throw Dropped();
        /// <summary>The name the store gave the PNG when the pixels were dropped (a report's swatch file); null otherwise.</summary>
        public string? File { get; private set; }
        /// <summary>What the user should know about this swatch (placeholders used, effects not drawn).</summary>
        public List<string> Notes { get; } = new List<string>();
        /// <summary>Images drawn as a placeholder tint: path and the reason it could not be used.</summary>
        public List<KeyValuePair<string, string>> MissingImages { get; } = new List<KeyValuePair<string, string>>();
        /// <summary>True when some texture was drawn as a flat placeholder tint; the top-right corner then carries a hatched mark.</summary>
        public bool HasPlaceholder { get; internal set; }

        /// <summary>The sphere's mean displayed colour (sRGB bytes R, G, B), or null when no pixel shows the sphere.</summary>
        public byte[]? MeanColor
        {
            get
            {
                if (m_Rgba == null) return m_MeanColor == null ? null : (byte[])m_MeanColor.Clone();
                double r = 0, g = 0, b = 0;
                var n = 0;
                for (var i = 0; i < m_Coverage!.Length; i++)
                {
                    if (!m_Coverage[i]) continue;
                    r += m_Rgba[i * 4];
                    g += m_Rgba[i * 4 + 1];
                    b += m_Rgba[i * 4 + 2];
                    n++;
                }
                return n == 0 ? null : new[] { (byte)(r / n), (byte)(g / n), (byte)(b / n) };
            }
        }

        /// <summary>
        /// Remembers the mean colour and releases the pixels; with a <paramref name="store"/> the swatch is first encoded as
        /// PNG (<see cref="SwatchPng"/>) into it, and only the name it gives (<see cref="File"/>) is kept. Does nothing the
        /// second time.
        /// </summary>
        public void DropPixels(ISwatchStore? store)
        {
            if (m_Rgba == null) return;
            m_MeanColor = MeanColor;
            if (store != null) File = store.Store(SwatchPng.Encode(this));
            m_Linear = null;
            m_Rgba = null;
            m_Coverage = null;
        }

        private static InvalidOperationException Dropped()
            => new InvalidOperationException("The swatch's pixels were dropped (DropPixels); only its File is left.");
    }
}

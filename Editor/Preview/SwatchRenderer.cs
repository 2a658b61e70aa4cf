using System;
using System.Numerics;
using MaterialConverter.Model.Surface;
using MaterialConverter.Octane.Graph;

namespace MaterialConverter.Preview
{
    /// <summary>
    /// The deterministic CPU swatch renderer: one sphere in the fixed studio of <see cref="SwatchScene"/>, one ray per
    /// pixel (four at the silhouette, see <see cref="SwatchGeometry"/>), linear light, sRGB bytes out. The same inputs give the same bytes on every machine
    /// that runs IEEE single-precision maths the same way; nothing random, no threads.
    /// </summary>
    public static class SwatchRenderer
    {
        /// <summary>The converted side: the material of a built Octane graph, read back from its pins (<see cref="OctaneGraphAppearance"/>).</summary>
        public static Swatch Render(OctaneGraph graph, ITextureSource textures, SwatchOptions? options = null)
            => Render(OctaneGraphAppearance.Read(graph), textures, options);

        /// <summary>A converted material as read from its graph, with what the reading could not draw in the swatch's notes.</summary>
        public static Swatch Render(ConvertedAppearance appearance, ITextureSource textures, SwatchOptions? options = null)
        {
            options = options ?? new SwatchOptions();
            var context = new PreviewContext(textures, options);
            foreach (var note in appearance.Notes) context.Note(note);
            return Draw(new PbrSurfaceShader(appearance.Surface, appearance.Model, context, appearance.DiffuseRoughness), context, options);
        }

        /// <summary><paramref name="surface"/> drawn with Octane Universal's BSDF and the catalogue's Universal defaults (<see cref="PbrShadingModel.Universal"/>).</summary>
        public static Swatch Render(SurfaceDescription surface, ITextureSource textures, SwatchOptions? options = null)
            => Render(surface, PbrShadingModel.Universal, textures, options);

        /// <summary><paramref name="surface"/> drawn with a chosen PBR model (a PBR source's own model, or an Octane BSDF).</summary>
        public static Swatch Render(SurfaceDescription surface, PbrShadingModel model, ITextureSource textures, SwatchOptions? options = null)
        {
            options = options ?? new SwatchOptions();
            var context = new PreviewContext(textures, options);
            return Draw(new PbrSurfaceShader(surface, model, context), context, options);
        }

        /// <summary>An empirical material drawn with the MTL specification's Blinn-Phong illumination models.</summary>
        public static Swatch Render(PhongMaterial material, ITextureSource textures, SwatchOptions? options = null)
        {
            options = options ?? new SwatchOptions();
            var context = new PreviewContext(textures, options);
            return Draw(new PhongSurfaceShader(material, context), context, options);
        }

        private static Swatch Draw(ISwatchShader shader, PreviewContext context, SwatchOptions options)
        {
            var geometry = SwatchGeometry.For(options.ClampedWidth, options.ClampedHeight);
            var linear = (float[])geometry.BackgroundLinear.Clone();
            var rgba = (byte[])geometry.BackgroundRgba.Clone();
            var swatch = new Swatch(geometry.Width, geometry.Height, shader.Model, linear, rgba, (bool[])geometry.Coverage.Clone());
            var samples = geometry.Samples;
            var first = geometry.FirstSample;
            foreach (var index in geometry.ShadedPixels)
            {
                int start = first[index], end = first[index + 1];
                var sum = Vector3.Zero;
                for (var s = start; s < end; s++)
                {
                    if (!samples[s].Hit)
                    {
                        sum += samples[s].Background;
                        continue;
                    }
                    var c = shader.Shade(in samples[s].Point);
                    sum += new Vector3(Finite(c.X), Finite(c.Y), Finite(c.Z));
                }
                var color = end - start == 1 ? sum : sum / (end - start);
                linear[index * 3] = color.X;
                linear[index * 3 + 1] = color.Y;
                linear[index * 3 + 2] = color.Z;
                rgba[index * 4] = ColorMath.EncodeByte(color.X);
                rgba[index * 4 + 1] = ColorMath.EncodeByte(color.Y);
                rgba[index * 4 + 2] = ColorMath.EncodeByte(color.Z);
            }
            foreach (var entry in context.Placeholders)
            {
                swatch.Notes.Add("placeholder tint for '" + entry.Key + "': " + entry.Value);
                swatch.MissingImages.Add(entry);
            }
            swatch.Notes.AddRange(context.Notes);
            if (context.Placeholders.Count > 0)
            {
                swatch.HasPlaceholder = true;
                MarkPlaceholder(swatch);
            }
            return swatch;
        }

        private static float Finite(float v) => float.IsNaN(v) || v < 0 ? 0 : float.IsInfinity(v) ? 1e4f : v;

        /// <summary>Hatched orange and black corner triangle: this swatch used a placeholder tint for some image.</summary>
        private static void MarkPlaceholder(Swatch swatch)
        {
            var size = Math.Max(8, swatch.Width / 6);
            for (var y = 0; y < size; y++)
            for (var x = swatch.Width - size + y; x < swatch.Width; x++)
            {
                var i = (y * swatch.Width + x) * 4;
                var stripe = ((x + y) / 3 & 1) == 0;
                swatch.Rgba[i] = stripe ? (byte)255 : (byte)20;
                swatch.Rgba[i + 1] = stripe ? (byte)140 : (byte)20;
                swatch.Rgba[i + 2] = stripe ? (byte)0 : (byte)20;
            }
        }
    }
}

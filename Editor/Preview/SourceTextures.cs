using MaterialConverter.Model.Source;
using MaterialConverter.Model.Surface;

namespace MaterialConverter.Preview
{
    /// <summary>
    /// A source texture as a source swatch samples it, from what the reader kept: the file it resolved (else the path as
    /// written, marked missing, which both sides then leave out), invert, UV set and clamp, and the UV scale, offset and
    /// rotation as the format wrote them (MTL -s and -o: texcoord = uv x scale + offset). Formats that place textures
    /// otherwise (FBX, glTF) replace the transform.
    /// </summary>
    internal static class SourceTextures
    {
        public static TextureReference Reference(SourceTexture source, ColorSpace colorSpace, TextureChannel channel)
            => new TextureReference(source.ResolvedPath ?? source.PathAsWritten, colorSpace, channel)
            {
                Invert = source.Invert,
                UvSet = source.UvSet,
                Clamp = source.Clamp,
                PathAsWritten = source.PathAsWritten,
                IsMissing = source.ResolvedPath == null,
                Transform = new UvTransform((float)At(source.UvScale, 0, 1), (float)At(source.UvScale, 1, 1), (float)At(source.UvOffset, 0, 0),
                    (float)At(source.UvOffset, 1, 0), (float)(Finite(source.UvRotation) * 180.0 / System.Math.PI)),
            };

        private static double At(double[] values, int index, double fallback)
            => values != null && values.Length > index && !double.IsNaN(values[index]) && !double.IsInfinity(values[index]) ? values[index] : fallback;

        private static double Finite(double v) => double.IsNaN(v) || double.IsInfinity(v) ? 0 : v;
    }
}

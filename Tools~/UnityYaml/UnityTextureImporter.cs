using System;
using System.IO;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Readers.UnityMaterial;
using YamlDotNet.Core;
using YamlDotNet.RepresentationModel;

namespace MaterialConverter.UnityYaml
{
    /// <summary>
    /// The TextureImporter settings of a texture's .meta that change how Unity samples it: sRGBTexture (mipmaps.sRGBTexture; a
    /// top-level linearTexture in old files), textureSettings.wrapU / wrapV (or the older single wrapMode), textureType
    /// (1 = Normal map), bumpmap.flipGreenChannel (a DirectX normal map Unity flips on import), and bumpmap.convertToNormalMap
    /// with heightScale (a grayscale height map Unity turns into normals on import).
    /// </summary>
    internal static class UnityTextureImporter
    {
        private const long k_MaxMetaBytes = 4L * 1024 * 1024;

        public static void Apply(string metaPath, UnityTextureProperty texture, DiagnosticBag diagnostics)
        {
            YamlNode? importer;
            try
            {
                if (new FileInfo(metaPath).Length > k_MaxMetaBytes) throw new IOException("larger than " + k_MaxMetaBytes + " bytes");
                var stream = new YamlStream();
                stream.Load(new StringReader(File.ReadAllText(metaPath)));
                importer = stream.Documents.Count > 0 ? UnityYamlNodes.Child(stream.Documents[0].RootNode, "TextureImporter") : null;
            }
            catch (Exception e) when (e is IOException || e is UnauthorizedAccessException || e is YamlException || e is InvalidOperationException || e is ArgumentException || e is FormatException || e is OverflowException)
            {
                diagnostics.Add(Severity.Info, UnityMaterialCodes.MetaUnreadable, new SourceLocation(metaPath),
                    "The importer settings of '" + texture.AssetPath + "' could not be read: " + e.Message, "assumed Unity's defaults (sRGB, repeat)");
                return;
            }
            if (importer == null) return;
            var srgb = UnityYamlNodes.Number(UnityYamlNodes.Find(importer, "sRGBTexture"));
            var linear = UnityYamlNodes.Number(UnityYamlNodes.Child(importer, "linearTexture"));
            if (srgb != null) texture.Srgb = srgb.Value != 0;
            else if (linear != null) texture.Srgb = linear.Value == 0;
            var type = UnityYamlNodes.Number(UnityYamlNodes.Child(importer, "textureType"));
            if (type != null)
            {
                texture.IsNormalMap = type.Value == 1;
                // The Normal map texture type is always sampled linearly, whatever sRGBTexture says.
                if (type.Value == 1) texture.Srgb = false;
            }
            var flip = UnityYamlNodes.Number(UnityYamlNodes.Find(importer, "flipGreenChannel"));
            if (flip != null) texture.FlipGreenChannel = flip.Value != 0;
            var fromGrayscale = UnityYamlNodes.Number(UnityYamlNodes.Find(importer, "convertToNormalMap"));
            if (fromGrayscale != null) texture.ConvertToNormalMap = fromGrayscale.Value != 0;
            var bumpiness = UnityYamlNodes.Number(UnityYamlNodes.Find(importer, "heightScale"));
            if (bumpiness != null && !double.IsNaN(bumpiness.Value) && !double.IsInfinity(bumpiness.Value)) texture.HeightmapScale = bumpiness.Value;
            var wrapU = UnityYamlNodes.Number(UnityYamlNodes.Find(importer, "wrapU"));
            var wrapV = UnityYamlNodes.Number(UnityYamlNodes.Find(importer, "wrapV"));
            var wrap = UnityYamlNodes.Number(UnityYamlNodes.Find(importer, "wrapMode"));
            texture.WrapU = Wrap(wrapU ?? wrap);
            texture.WrapV = Wrap(wrapV ?? wrap);
        }

        /// <summary>-1 means "the default" (Repeat) in importer files.</summary>
        private static UnityTextureWrap? Wrap(double? value)
        {
            if (value == null) return null;
            var v = (int)value.Value;
            return v >= 0 && v <= 3 ? (UnityTextureWrap)v : UnityTextureWrap.Repeat;
        }
    }
}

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
    /// with heightScale (a grayscale height map Unity turns into normals on import). They become
    /// <see cref="UnityTextureImporterSettings"/>, whose rules the editor's reader applies to the TextureImporter alike.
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
            var settings = new UnityTextureImporterSettings();
            var srgb = UnityYamlNodes.Number(UnityYamlNodes.Find(importer, "sRGBTexture"));
            var linear = UnityYamlNodes.Number(UnityYamlNodes.Child(importer, "linearTexture"));
            if (srgb != null) settings.SrgbTexture = srgb.Value != 0;
            else if (linear != null) settings.SrgbTexture = linear.Value == 0;
            var type = UnityYamlNodes.Number(UnityYamlNodes.Child(importer, "textureType"));
            if (type != null) settings.TextureType = (int)type.Value;
            var flip = UnityYamlNodes.Number(UnityYamlNodes.Find(importer, "flipGreenChannel"));
            if (flip != null) settings.FlipGreenChannel = flip.Value != 0;
            var fromGrayscale = UnityYamlNodes.Number(UnityYamlNodes.Find(importer, "convertToNormalMap"));
            if (fromGrayscale != null) settings.ConvertToNormalMap = fromGrayscale.Value != 0;
            settings.HeightmapScale = UnityYamlNodes.Number(UnityYamlNodes.Find(importer, "heightScale"));
            var wrap = UnityYamlNodes.Number(UnityYamlNodes.Find(importer, "wrapMode"));
            settings.WrapU = WrapMode(UnityYamlNodes.Number(UnityYamlNodes.Find(importer, "wrapU")) ?? wrap);
            settings.WrapV = WrapMode(UnityYamlNodes.Number(UnityYamlNodes.Find(importer, "wrapV")) ?? wrap);
            settings.ApplyTo(texture);
        }

        private static int? WrapMode(double? value) => value == null ? (int?)null : (int)value.Value;
    }
}

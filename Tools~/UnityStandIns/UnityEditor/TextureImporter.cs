using UnityEngine;

namespace UnityEditor
{
    /// <summary>
    /// Stand-in for <c>UnityEditor.TextureImporter</c>: how a texture was imported (normal map, sRGB), which decides how it is
    /// read back, and the settings a material snapshot records (wrap modes, green flip, Create from Grayscale and its Bumpiness).
    /// </summary>
    // UnityCsReference Editor/Mono/AssetPipeline/TextureImporter.bindings.cs: public sealed partial class TextureImporter : AssetImporter
    public sealed partial class TextureImporter : AssetImporter
    {
        // UnityCsReference Editor/Mono/AssetPipeline/TextureImporter.bindings.cs: public extern TextureImporterType textureType { get; set; }
        public TextureImporterType textureType { get => throw null; set => throw null; }

        // UnityCsReference Editor/Mono/AssetPipeline/TextureImporter.bindings.cs: public extern bool isReadable { get; set; }
        public bool isReadable { get => throw null; set => throw null; }

        // UnityCsReference Editor/Mono/AssetPipeline/TextureImporter.bindings.cs: public extern bool sRGBTexture { get; set; }
        public bool sRGBTexture { get => throw null; set => throw null; }

        // UnityCsReference Editor/Mono/AssetPipeline/TextureImporter.bindings.cs: public extern bool convertToNormalmap { get; set; }
        public bool convertToNormalmap { get => throw null; set => throw null; }

        // UnityCsReference Editor/Mono/AssetPipeline/TextureImporter.bindings.cs: public extern bool flipGreenChannel { get; set; }
        public bool flipGreenChannel { get => throw null; set => throw null; }

        // UnityCsReference Editor/Mono/AssetPipeline/TextureImporter.bindings.cs: [NativeProperty("NormalmapHeightScale")] public extern float heightmapScale { get; set; }
        public float heightmapScale { get => throw null; set => throw null; }

        // UnityCsReference Editor/Mono/AssetPipeline/TextureImporter.bindings.cs: [NativeProperty("WrapU")] public extern TextureWrapMode wrapModeU { get; set; }
        public TextureWrapMode wrapModeU { get => throw null; set => throw null; }

        // UnityCsReference Editor/Mono/AssetPipeline/TextureImporter.bindings.cs: [NativeProperty("WrapV")] public extern TextureWrapMode wrapModeV { get; set; }
        public TextureWrapMode wrapModeV { get => throw null; set => throw null; }
    }
}

namespace UnityEditor
{
    /// <summary>Stand-in for <c>UnityEditor.TextureImporterType</c>, with every value of 2022.3 that is not obsolete (those are compile errors in Unity).</summary>
    // UnityCsReference Editor/Mono/AssetPipeline/TextureImporterEnums.cs: public enum TextureImporterType { Default = 0, NormalMap = 1, GUI = 2, Sprite = 8, Cursor = 7, Cookie = 4, Lightmap = 6, SingleChannel = 10, Shadowmask = 11, DirectionalLightmap = 12, ... }
    public enum TextureImporterType
    {
        Default = 0,
        NormalMap = 1,
        GUI = 2,
        Sprite = 8,
        Cursor = 7,
        Cookie = 4,
        Lightmap = 6,
        SingleChannel = 10,
        Shadowmask = 11,
        DirectionalLightmap = 12,
    }
}

namespace UnityEngine
{
    /// <summary>Stand-in for <c>UnityEngine.TextureWrapMode</c>, with every value of 2022.3 (a TextureImporter's wrapModeU / wrapModeV).</summary>
    // UnityCsReference Runtime/Export/Graphics/GraphicsEnums.cs: public enum TextureWrapMode { Repeat = 0, Clamp = 1, Mirror = 2, MirrorOnce = 3 }
    public enum TextureWrapMode
    {
        Repeat = 0,
        Clamp = 1,
        Mirror = 2,
        MirrorOnce = 3,
    }
}

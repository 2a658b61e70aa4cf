namespace UnityEngine
{
    /// <summary>Stand-in for <c>UnityEngine.Vector2</c>: a texture slot's m_Scale and m_Offset as a SerializedProperty gives them.</summary>
    // UnityCsReference Runtime/Export/Math/Vector2.cs: public struct Vector2 : IEquatable<Vector2>, IFormattable
    public struct Vector2
    {
        // UnityCsReference Runtime/Export/Math/Vector2.cs: public float x;
        public float x;
        // UnityCsReference Runtime/Export/Math/Vector2.cs: public float y;
        public float y;
    }
}

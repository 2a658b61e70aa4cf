using System;

namespace UnityEditor
{
    /// <summary>Stand-in for <c>UnityEditor.SerializedObject</c>: an object's serialized data, read property by property (the editor's material reader).</summary>
    // UnityCsReference Editor/Mono/SerializedObject.bindings.cs: public class SerializedObject : IDisposable
    public class SerializedObject : IDisposable
    {
        // UnityCsReference Editor/Mono/SerializedObject.bindings.cs: public SerializedObject(Object obj)
        public SerializedObject(UnityEngine.Object obj) => throw null;

        // UnityCsReference Editor/Mono/SerializedObject.bindings.cs: public SerializedProperty FindProperty(string propertyPath)
        public SerializedProperty FindProperty(string propertyPath) => throw null;

        // UnityCsReference Editor/Mono/SerializedObject.bindings.cs: public void Dispose()
        public void Dispose() => throw null;
    }
}

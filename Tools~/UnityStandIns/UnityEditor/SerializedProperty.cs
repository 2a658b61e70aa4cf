using System;
using UnityEngine;

namespace UnityEditor
{
    /// <summary>Stand-in for <c>UnityEditor.SerializedProperty</c>: the members the editor's material reader walks a Material's serialized data with.</summary>
    // UnityCsReference Editor/Mono/SerializedProperty.bindings.cs: public class SerializedProperty : IDisposable
    public class SerializedProperty : IDisposable
    {
        // UnityCsReference Editor/Mono/SerializedProperty.bindings.cs: public SerializedPropertyType propertyType { get { ... } }
        public SerializedPropertyType propertyType => throw null;

        // UnityCsReference Editor/Mono/SerializedProperty.bindings.cs: public int intValue { get { ... } set { ... } }
        public int intValue { get => throw null; set => throw null; }

        // UnityCsReference Editor/Mono/SerializedProperty.bindings.cs: public float floatValue { get { ... } set { ... } }
        public float floatValue { get => throw null; set => throw null; }

        // UnityCsReference Editor/Mono/SerializedProperty.bindings.cs: public string stringValue { get { ... } set { ... } }
        public string stringValue { get => throw null; set => throw null; }

        // UnityCsReference Editor/Mono/SerializedProperty.bindings.cs: public Color colorValue { get { ... } set { ... } }
        public Color colorValue { get => throw null; set => throw null; }

        // UnityCsReference Editor/Mono/SerializedProperty.bindings.cs: public Vector2 vector2Value { get { ... } set { ... } }
        public Vector2 vector2Value { get => throw null; set => throw null; }

        // UnityCsReference Editor/Mono/SerializedProperty.bindings.cs: public UnityObject objectReferenceValue { get { ... } set { ... } } (UnityObject = UnityEngine.Object)
        public UnityEngine.Object objectReferenceValue { get => throw null; set => throw null; }

        // UnityCsReference Editor/Mono/SerializedProperty.bindings.cs: public int objectReferenceInstanceIDValue { get { ... } set { ... } } (non-zero with a null objectReferenceValue: the Inspector's "Missing", ObjectField.IsMissingObjectReference)
        public int objectReferenceInstanceIDValue { get => throw null; set => throw null; }

        // UnityCsReference Editor/Mono/SerializedProperty.bindings.cs: public bool isArray { get { ... } }
        public bool isArray => throw null;

        // UnityCsReference Editor/Mono/SerializedProperty.bindings.cs: public int arraySize { get { ... } set { ... } }
        public int arraySize { get => throw null; set => throw null; }

        // UnityCsReference Editor/Mono/SerializedProperty.bindings.cs: public SerializedProperty GetArrayElementAtIndex(int index) (null when out of range)
        public SerializedProperty GetArrayElementAtIndex(int index) => throw null;

        // UnityCsReference Editor/Mono/SerializedProperty.bindings.cs: public SerializedProperty FindPropertyRelative(string relativePropertyPath) (null when there is none)
        public SerializedProperty FindPropertyRelative(string relativePropertyPath) => throw null;

        // UnityCsReference Editor/Mono/SerializedProperty.bindings.cs: public void Dispose()
        public void Dispose() => throw null;
    }
}

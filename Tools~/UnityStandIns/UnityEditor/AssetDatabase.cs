using UnityEngine;

namespace UnityEditor
{
    /// <summary>Stand-in for <c>UnityEditor.AssetDatabase</c>: loading, finding, creating, importing, deleting and batching.</summary>
    // UnityCsReference Editor/Mono/AssetDatabase/AssetDatabase.cs: public sealed partial class AssetDatabase
    public sealed partial class AssetDatabase
    {
        // UnityCsReference Modules/AssetDatabase/Editor/ScriptBindings/AssetDatabase.bindings.cs: public static T LoadAssetAtPath<T>(string assetPath) where T : Object
        public static T LoadAssetAtPath<T>(string assetPath) where T : Object => throw null;

        // UnityCsReference Editor/Mono/AssetDatabase/AssetDatabaseSearching.cs: public static string[] FindAssets(string filter, string[] searchInFolders)
        public static string[] FindAssets(string filter, string[] searchInFolders) => throw null;

        // UnityCsReference Modules/AssetDatabase/Editor/ScriptBindings/AssetDatabase.bindings.cs: public static string AssetPathToGUID(string path)
        public static string AssetPathToGUID(string path) => throw null;

        // UnityCsReference Modules/AssetDatabase/Editor/ScriptBindings/AssetDatabase.bindings.cs: public static string GUIDToAssetPath(string guid)
        public static string GUIDToAssetPath(string guid) => throw null;

        // UnityCsReference Modules/AssetDatabase/Editor/ScriptBindings/AssetDatabase.bindings.cs: [Obsolete("Please use the overload of this function that uses a long data type for the localId parameter, ...", true)] public static bool TryGetGUIDAndLocalFileIdentifier(Object obj, out string guid, out int localId)
        [System.Obsolete("Please use the overload of this function that uses a long data type for the localId parameter, because this version can return a localID that has overflowed. This can happen when called on objects that are part of a Prefab.", true)]
        public static bool TryGetGUIDAndLocalFileIdentifier(Object obj, out string guid, out int localId) => throw null;

        // UnityCsReference Modules/AssetDatabase/Editor/ScriptBindings/AssetDatabase.bindings.cs: [Obsolete(..., true)] public static bool TryGetGUIDAndLocalFileIdentifier(int instanceID, out string guid, out int localId)
        [System.Obsolete("Please use the overload of this function that uses a long data type for the localId parameter, because this version can return a localID that has overflowed. This can happen when called on objects that are part of a Prefab.", true)]
        public static bool TryGetGUIDAndLocalFileIdentifier(int instanceID, out string guid, out int localId) => throw null;

        // UnityCsReference Modules/AssetDatabase/Editor/ScriptBindings/AssetDatabase.bindings.cs: public static bool TryGetGUIDAndLocalFileIdentifier(Object obj, out string guid, out long localId)
        public static bool TryGetGUIDAndLocalFileIdentifier(Object obj, out string guid, out long localId) => throw null;

        // UnityCsReference Modules/AssetDatabase/Editor/ScriptBindings/AssetDatabase.bindings.cs: public static bool TryGetGUIDAndLocalFileIdentifier(int instanceID, out string guid, out long localId)
        public static bool TryGetGUIDAndLocalFileIdentifier(int instanceID, out string guid, out long localId) => throw null;

        // UnityCsReference Modules/AssetDatabase/Editor/ScriptBindings/AssetDatabase.bindings.cs: extern public static string GetAssetPath(Object assetObject)
        public static string GetAssetPath(Object assetObject) => throw null;

        // UnityCsReference Modules/AssetDatabase/Editor/ScriptBindings/AssetDatabase.bindings.cs: extern public static void CreateAsset([NotNull] Object asset, string path)
        public static void CreateAsset(Object asset, string path) => throw null;

        // UnityCsReference Modules/AssetDatabase/Editor/ScriptBindings/AssetDatabase.bindings.cs: extern public static string CreateFolder(string parentFolder, string newFolderName)
        public static string CreateFolder(string parentFolder, string newFolderName) => throw null;

        // UnityCsReference Modules/AssetDatabase/Editor/ScriptBindings/AssetDatabase.bindings.cs: extern public static bool IsValidFolder(string path)
        public static bool IsValidFolder(string path) => throw null;

        // UnityCsReference Modules/AssetDatabase/Editor/ScriptBindings/AssetDatabase.bindings.cs: [uei.ExcludeFromDocs] public static void ImportAsset(string path)
        public static void ImportAsset(string path) => throw null;

        // UnityCsReference Modules/AssetDatabase/Editor/ScriptBindings/AssetDatabase.bindings.cs: extern public static void ImportAsset(string path, [uei.DefaultValue("ImportAssetOptions.Default")] ImportAssetOptions options) (an attribute for the documentation, not a C# default)
        public static void ImportAsset(string path, ImportAssetOptions options) => throw null;

        // UnityCsReference Modules/AssetDatabase/Editor/ScriptBindings/AssetDatabase.bindings.cs: extern public static Object[] LoadAllAssetsAtPath(string assetPath)
        public static Object[] LoadAllAssetsAtPath(string assetPath) => throw null;

        // UnityCsReference Modules/AssetDatabase/Editor/ScriptBindings/AssetDatabase.bindings.cs: extern public static void AddObjectToAsset([NotNull] Object objectToAdd, string path)
        public static void AddObjectToAsset(Object objectToAdd, string path) => throw null;

        // UnityCsReference Modules/AssetDatabase/Editor/ScriptBindings/AssetDatabase.bindings.cs: static public void AddObjectToAsset(Object objectToAdd, Object assetObject)
        public static void AddObjectToAsset(Object objectToAdd, Object assetObject) => throw null;

        // UnityCsReference Modules/AssetDatabase/Editor/ScriptBindings/AssetDatabase.bindings.cs: public static bool Contains(Object obj)
        public static bool Contains(Object obj) => throw null;

        // UnityCsReference Modules/AssetDatabase/Editor/ScriptBindings/AssetDatabase.bindings.cs: extern public static void RemoveObjectFromAsset([NotNull] Object objectToRemove)
        public static void RemoveObjectFromAsset(Object objectToRemove) => throw null;

        // UnityCsReference Modules/AssetDatabase/Editor/ScriptBindings/AssetDatabase.bindings.cs: extern public static bool DeleteAsset(string path)
        public static bool DeleteAsset(string path) => throw null;

        // UnityCsReference Modules/AssetDatabase/Editor/ScriptBindings/AssetDatabase.bindings.cs: extern public static void StartAssetEditing()
        public static void StartAssetEditing() => throw null;

        // UnityCsReference Modules/AssetDatabase/Editor/ScriptBindings/AssetDatabase.bindings.cs: extern public static void StopAssetEditing()
        public static void StopAssetEditing() => throw null;

        // UnityCsReference Modules/AssetDatabase/Editor/ScriptBindings/AssetDatabase.bindings.cs: extern public static void SaveAssets()
        public static void SaveAssets() => throw null;
    }
}

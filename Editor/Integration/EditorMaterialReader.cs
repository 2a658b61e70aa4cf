using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Readers.UnityMaterial;
using MaterialConverter.Workflow;
using UnityEditor;
using UnityEngine;

namespace MaterialConverter.Editor.Integration
{
    /// <summary>
    /// Unity materials in the editor: the .mat the runner names by its full path is loaded through the AssetDatabase, and each
    /// Material in it is read through <see cref="SerializedObject"/> into a <see cref="UnitySerializedMaterial"/>: every saved
    /// property as the asset holds it (stale slots of earlier shaders included, as in the file), each object reference looked
    /// up in the AssetDatabase (GUID, file id, path, file, TextureImporter). <see cref="UnitySerializedMaterialReader"/> then
    /// makes the snapshot matconv's YAML reader makes of the same file. Unity's API: call it on the main thread.
    /// </summary>
    public sealed class EditorMaterialReader : IUnityMaterialFileReader
    {
        /// <summary>The AssetDatabase and SerializedObject are Unity's main thread's only.</summary>
        public bool ReadsOnAnyThread => false;

        public UnityMaterialFile Read(string path)
        {
            var root = UnityProject.Root;
            var file = new UnityMaterialFile(path) { ProjectRoot = root };
            var assetPath = AssetPathOf(path, root, file.Diagnostics);
            if (assetPath == null) return file;
            if (!File.Exists(path))
            {
                file.Diagnostics.Add(Severity.Error, UnityMaterialCodes.FileUnreadable, new SourceLocation(path), "The file does not exist.", "read nothing");
                return file;
            }
            file.Diagnostics.Add(Severity.Info, UnityMaterialCodes.ProjectRoot, new SourceLocation(path),
                "Texture GUIDs are resolved by the AssetDatabase of the open project, " + root + ".", null);
            foreach (var asset in AssetDatabase.LoadAllAssetsAtPath(assetPath))
            {
                if (!(asset is Material material)) continue;
                try
                {
                    file.Materials.Add(UnitySerializedMaterialReader.Read(Serialized(material), path));
                }
                catch (Exception e) when (e is UnityException || e is ArgumentException || e is InvalidOperationException)
                {
                    file.Diagnostics.Add(Severity.Error, UnityMaterialCodes.FileUnreadable, new SourceLocation(path, path: "Material " + material.name),
                        "Unity could not read the material '" + material.name + "': " + e.Message, "left it out");
                }
            }
            if (file.Materials.Count == 0)
                file.Diagnostics.Add(Severity.Error, UnityMaterialCodes.NoMaterial, new SourceLocation(path),
                    "Unity loads no Material from '" + assetPath + "' (it is not a material, or Unity has not imported it yet: Assets > Refresh).", "read nothing");
            return file;
        }

        /// <summary>
        /// The project-relative path Unity loads <paramref name="fullPath"/> by ("Assets/..." or "Packages/..."), the way the
        /// rest of the editor layer maps paths; null, with a diagnostic, when it is outside those folders of the project.
        /// </summary>
        internal static string? AssetPathOf(string fullPath, string projectRoot, DiagnosticBag diagnostics)
        {
            var assetPath = ProjectPaths.ToProject(fullPath, projectRoot);
            if (ProjectPaths.IsUnder(assetPath, ReassignScopes.AssetsFolder) || ProjectPaths.IsUnder(assetPath, UnityProject.PackagesFolder)) return assetPath;
            diagnostics.Add(Severity.Error, UnityMaterialCodes.NotInProject, new SourceLocation(fullPath),
                "The material is not in the Assets or Packages folder of the open project (" + projectRoot + "), so Unity cannot load it.",
                "read nothing; copy it into the project's Assets folder, or convert it with matconv (which reads .mat files anywhere)");
            return null;
        }

        private static UnitySerializedMaterial Serialized(Material material)
        {
            var result = new UnitySerializedMaterial(material.name);
            using (var serialized = new SerializedObject(material))
            {
                result.Shader = Reference(serialized.FindProperty("m_Shader"));
                var keywords = serialized.FindProperty("m_ShaderKeywords");
                if (keywords != null && keywords.propertyType == SerializedPropertyType.String) result.ShaderKeywords = keywords.stringValue;
                foreach (var keyword in Elements(serialized.FindProperty("m_ValidKeywords")))
                    if (keyword.propertyType == SerializedPropertyType.String) result.ValidKeywords.Add(keyword.stringValue);
                var queue = serialized.FindProperty("m_CustomRenderQueue");
                if (queue != null && queue.propertyType == SerializedPropertyType.Integer) result.CustomRenderQueue = queue.intValue;
                foreach (var tag in Elements(serialized.FindProperty("stringTagMap")))
                {
                    var key = Text(tag.FindPropertyRelative("first"));
                    if (key != null) result.Tags.Add(new KeyValuePair<string, string>(key, Text(tag.FindPropertyRelative("second")) ?? ""));
                }
                var saved = serialized.FindProperty("m_SavedProperties");
                foreach (var (name, value) in Entries(saved, "m_TexEnvs")) result.TexEnvs.Add(Slot(name, value));
                foreach (var (name, value) in Entries(saved, "m_Ints")) result.Ints.Add(Number(name, value));
                foreach (var (name, value) in Entries(saved, "m_Floats")) result.Floats.Add(Number(name, value));
                foreach (var (name, value) in Entries(saved, "m_Colors")) result.Colors.Add(Colour(name, value));
            }
            return result;
        }

        /// <summary>The (first, second) pairs of a saved-properties list: Unity serialises its maps as arrays of pairs.</summary>
        private static IEnumerable<(string name, SerializedProperty? value)> Entries(SerializedProperty? saved, string list)
        {
            foreach (var entry in Elements(saved?.FindPropertyRelative(list)))
            {
                var name = Text(entry.FindPropertyRelative("first"));
                if (!string.IsNullOrEmpty(name)) yield return (name!, entry.FindPropertyRelative("second"));
            }
        }

        private static IEnumerable<SerializedProperty> Elements(SerializedProperty? array)
        {
            if (array == null || !array.isArray) yield break;
            for (var i = 0; i < array.arraySize; i++)
            {
                var element = array.GetArrayElementAtIndex(i);
                if (element != null) yield return element;
            }
        }

        private static string? Text(SerializedProperty? property)
            => property != null && property.propertyType == SerializedPropertyType.String ? property.stringValue : null;

        private static UnitySerializedValue Number(string name, SerializedProperty? value)
        {
            if (value != null && value.propertyType == SerializedPropertyType.Float) return new UnitySerializedValue(name, Stored(value.floatValue));
            if (value != null && value.propertyType == SerializedPropertyType.Integer) return new UnitySerializedValue(name, value.intValue);
            return UnitySerializedValue.OtherShape(name, Shape(value));
        }

        /// <summary>SerializedProperty's colorValue is the stored value, not linearised: the interpreter decides from the shader, as for a .mat file.</summary>
        private static UnitySerializedValue Colour(string name, SerializedProperty? value)
        {
            if (value == null || value.propertyType != SerializedPropertyType.Color) return UnitySerializedValue.OtherShape(name, Shape(value));
            var c = value.colorValue;
            return new UnitySerializedValue(name, Stored(c.r), Stored(c.g), Stored(c.b), Stored(c.a));
        }

        private static UnitySerializedTexture Slot(string name, SerializedProperty? value)
        {
            var slot = new UnitySerializedTexture(name, Reference(value?.FindPropertyRelative("m_Texture")));
            var scale = value?.FindPropertyRelative("m_Scale");
            if (scale != null && scale.propertyType == SerializedPropertyType.Vector2)
            {
                slot.ScaleU = Stored(scale.vector2Value.x);
                slot.ScaleV = Stored(scale.vector2Value.y);
            }
            var offset = value?.FindPropertyRelative("m_Offset");
            if (offset != null && offset.propertyType == SerializedPropertyType.Vector2)
            {
                slot.OffsetU = Stored(offset.vector2Value.x);
                slot.OffsetV = Stored(offset.vector2Value.y);
            }
            return slot;
        }

        /// <summary>
        /// An object reference with what the AssetDatabase knows of it. A reference whose object is gone keeps its instance id
        /// (the Inspector's "Missing"), through which the AssetDatabase still names the GUID and file id it was saved with.
        /// </summary>
        private static UnityObjectReference Reference(SerializedProperty? property)
        {
            if (property == null || property.propertyType != SerializedPropertyType.ObjectReference) return UnityObjectReference.None;
            string guid;
            long fileId;
            var target = property.objectReferenceValue;
            if (target == null)
            {
                var id = property.objectReferenceInstanceIDValue;
                if (id == 0) return UnityObjectReference.None;
                var missing = new UnityObjectReference(UnityReferenceState.Missing);
                if (AssetDatabase.TryGetGUIDAndLocalFileIdentifier(id, out guid, out fileId))
                {
                    missing.Guid = guid;
                    missing.FileId = fileId;
                    var path = AssetDatabase.GUIDToAssetPath(guid);
                    if (!string.IsNullOrEmpty(path)) missing.AssetPath = path;
                }
                return missing;
            }
            var loaded = new UnityObjectReference(UnityReferenceState.Loaded) { Name = target.name, TypeName = target.GetType().Name, IsTexture = target is Texture };
            if (AssetDatabase.TryGetGUIDAndLocalFileIdentifier(target, out guid, out fileId))
            {
                loaded.Guid = guid;
                loaded.FileId = fileId;
            }
            var assetPath = AssetDatabase.GetAssetPath(target);
            if (string.IsNullOrEmpty(assetPath)) return loaded;
            loaded.AssetPath = assetPath;
            var file = UnityProject.FileOf(assetPath);
            if (File.Exists(file)) loaded.FullPath = file;
            if (loaded.IsTexture && AssetImporter.GetAtPath(assetPath) is TextureImporter importer) loaded.Importer = Settings(importer);
            return loaded;
        }

        private static UnityTextureImporterSettings Settings(TextureImporter importer) => new UnityTextureImporterSettings
        {
            SrgbTexture = importer.sRGBTexture,
            TextureType = (int)importer.textureType,
            FlipGreenChannel = importer.flipGreenChannel,
            ConvertToNormalMap = importer.convertToNormalmap,
            HeightmapScale = Stored(importer.heightmapScale),
            WrapU = (int)importer.wrapModeU,
            WrapV = (int)importer.wrapModeV,
        };

        private static string Shape(SerializedProperty? value) => value == null ? "nothing" : "a " + value.propertyType;

        /// <summary>
        /// A stored float as the number its shortest text says (0.02, not 0.0199999995529651): what a .mat file holds and the
        /// YAML reader reads, so both readers give the same values.
        /// </summary>
        private static double Stored(float value)
        {
            if (float.IsNaN(value) || float.IsInfinity(value)) return value;
            return double.Parse(value.ToString("R", CultureInfo.InvariantCulture), NumberStyles.Float, CultureInfo.InvariantCulture);
        }
    }
}


namespace MaterialConverter.Readers.UnityMaterial
{
    /// <summary>
    /// An object reference of a serialized Unity material (<c>m_Shader</c>, a slot's <c>m_Texture</c>) with what the editor
    /// found for it in the AssetDatabase: the GUID and local file id, the object's name and type, its asset path, its file on
    /// disk and, for a texture, its importer settings. Plain values, made by hand in tests.
    /// </summary>
    public sealed class UnityObjectReference
    {
        public UnityObjectReference(UnityReferenceState state)
        {
            State = state;
        }

        /// <summary>A reference to nothing (fileID 0).</summary>
        public static UnityObjectReference None => new UnityObjectReference(UnityReferenceState.None);

        public UnityReferenceState State { get; }
        /// <summary>The asset's GUID, when Unity knows it (a missing asset's too; not an object made in memory).</summary>
        public string? Guid { get; set; }
        /// <summary>The object's local file id in its asset (2800000 for a texture file's texture, 46 for built-in Standard).</summary>
        public long FileId { get; set; }
        /// <summary>The loaded object's name (a shader's "Standard", "HDRP/Lit").</summary>
        public string? Name { get; set; }
        /// <summary>The loaded object's type name ("Texture2D", "Material"), for saying what a slot holds instead of a texture.</summary>
        public string? TypeName { get; set; }
        /// <summary>Whether the loaded object is a texture (UnityEngine.Texture or a subclass).</summary>
        public bool IsTexture { get; set; }
        /// <summary>The project-relative path of its asset ("Assets/T/a.png"; "Resources/unity_builtin_extra" for built-ins), when it has one.</summary>
        public string? AssetPath { get; set; }
        /// <summary>The asset's file on disk, or null when there is none.</summary>
        public string? FullPath { get; set; }
        /// <summary>The texture's TextureImporter settings, or null when it has no TextureImporter.</summary>
        public UnityTextureImporterSettings? Importer { get; set; }
    }
}

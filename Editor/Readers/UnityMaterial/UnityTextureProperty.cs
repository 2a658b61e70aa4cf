
using MaterialConverter.Model.Diagnostics;

namespace MaterialConverter.Readers.UnityMaterial
{
    /// <summary>
    /// A texture slot of a Unity material (m_TexEnvs): the asset it names (GUID and file id), the slot's tiling and offset, and
    /// what the texture's importer says (sRGB, wrap modes, normal map), when whoever filled the snapshot could find the texture.
    /// </summary>
    public sealed class UnityTextureProperty
    {
        public UnityTextureProperty(string name, SourceLocation location)
        {
            Name = name;
            Location = location;
        }

        /// <summary>The shader property (<c>_MainTex</c>, <c>_BaseMap</c>, ...).</summary>
        public string Name { get; }
        public SourceLocation Location { get; }
        /// <summary>The asset GUID, or null when the slot is empty.</summary>
        public string? Guid { get; set; }
        public long FileId { get; set; }
        /// <summary>m_Scale: UV = uv * scale + offset (V up).</summary>
        public double ScaleU { get; set; } = 1;
        public double ScaleV { get; set; } = 1;
        public double OffsetU { get; set; }
        public double OffsetV { get; set; }
        /// <summary>The asset's project-relative path (<c>Assets/Textures/a.png</c>), when the GUID was found.</summary>
        public string? AssetPath { get; set; }
        /// <summary>The file on disk, or null when it is missing (or the GUID was not found).</summary>
        public string? ResolvedPath { get; set; }
        /// <summary>TextureImporter sRGBTexture: whether Unity decodes the image from sRGB when sampling it; null when unknown.</summary>
        public bool? Srgb { get; set; }
        public UnityTextureWrap? WrapU { get; set; }
        public UnityTextureWrap? WrapV { get; set; }
        /// <summary>TextureImporter textureType 1 (Normal map): Unity unpacks it as a normal map.</summary>
        public bool? IsNormalMap { get; set; }
        /// <summary>
        /// TextureImporter flipGreenChannel ("invert the green channel values of a normal map", for maps in the other
        /// convention than Unity's Y+): true says the file is a DirectX (Y-) map; null when unknown.
        /// </summary>
        public bool? FlipGreenChannel { get; set; }
        /// <summary>
        /// TextureImporter convertToNormalmap ("Create from Grayscale"): the file is a height map Unity turns into normals at
        /// import; null when unknown.
        /// </summary>
        public bool? ConvertToNormalMap { get; set; }
        /// <summary>TextureImporter heightmapScale ("Bumpiness", default 0.25): the slope of those normals; null when unknown.</summary>
        public double? HeightmapScale { get; set; }

        /// <summary>A slot with a texture assigned (Unity writes empty slots as fileID 0).</summary>
        public bool IsBound => Guid != null && FileId != 0;

        public override string ToString() => Name + " -> " + (AssetPath ?? (Guid != null ? "guid " + Guid : "(none)"));
    }
}

using System.Collections.Generic;

namespace MaterialConverter.Readers.UnityMaterial
{
    /// <summary>
    /// One Unity material as its serialization holds it, every object reference looked up: what the editor reads through
    /// <c>SerializedObject</c> (m_Shader, m_ShaderKeywords, m_ValidKeywords, m_CustomRenderQueue, stringTagMap and every entry
    /// of m_SavedProperties, stale slots of earlier shaders included) and the AssetDatabase. Plain values, so that
    /// <see cref="UnitySerializedMaterialReader"/> makes the snapshot without Unity and tests can make one by hand.
    /// </summary>
    public sealed class UnitySerializedMaterial
    {
        public UnitySerializedMaterial(string name)
        {
            Name = name;
        }

        public string Name { get; }
        public UnityObjectReference Shader { get; set; } = UnityObjectReference.None;
        /// <summary>m_ShaderKeywords, space-separated (materials saved before Unity 2021.2); null when the material has none.</summary>
        public string? ShaderKeywords { get; set; }
        /// <summary>m_ValidKeywords (Unity 2021.2 on): the enabled keywords the shader declares.</summary>
        public List<string> ValidKeywords { get; } = new List<string>();
        /// <summary>m_CustomRenderQueue, when the material has it.</summary>
        public int? CustomRenderQueue { get; set; }
        /// <summary>stringTagMap, in order.</summary>
        public List<KeyValuePair<string, string>> Tags { get; } = new List<KeyValuePair<string, string>>();
        public List<UnitySerializedTexture> TexEnvs { get; } = new List<UnitySerializedTexture>();
        public List<UnitySerializedValue> Ints { get; } = new List<UnitySerializedValue>();
        public List<UnitySerializedValue> Floats { get; } = new List<UnitySerializedValue>();
        public List<UnitySerializedValue> Colors { get; } = new List<UnitySerializedValue>();
    }
}

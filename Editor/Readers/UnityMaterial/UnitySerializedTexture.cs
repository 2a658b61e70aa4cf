
namespace MaterialConverter.Readers.UnityMaterial
{
    /// <summary>One entry of m_TexEnvs as serialized: the slot's name, its <c>m_Texture</c> reference, <c>m_Scale</c> and <c>m_Offset</c>.</summary>
    public sealed class UnitySerializedTexture
    {
        public UnitySerializedTexture(string name, UnityObjectReference texture)
        {
            Name = name;
            Texture = texture;
        }

        public string Name { get; }
        public UnityObjectReference Texture { get; }
        public double ScaleU { get; set; } = 1;
        public double ScaleV { get; set; } = 1;
        public double OffsetU { get; set; }
        public double OffsetV { get; set; }
    }
}

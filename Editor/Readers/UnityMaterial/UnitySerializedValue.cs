
namespace MaterialConverter.Readers.UnityMaterial
{
    /// <summary>
    /// One entry of m_Ints, m_Floats or m_Colors as serialized: its name (<c>first</c>) and its value (<c>second</c>: one
    /// number, or r, g, b, a), or what the entry held instead when it had another shape.
    /// </summary>
    public sealed class UnitySerializedValue
    {
        public UnitySerializedValue(string name, params double[] values)
        {
            Name = name;
            Values = values;
        }

        private UnitySerializedValue(string name, string found)
        {
            Name = name;
            Found = found;
        }

        /// <summary>An entry whose value is not of its list's kind (<paramref name="found"/> says what it is: "a String").</summary>
        public static UnitySerializedValue OtherShape(string name, string found) => new UnitySerializedValue(name, found);

        public string Name { get; }
        /// <summary>The value: one number (m_Ints, m_Floats) or four (m_Colors); null when the entry had another shape.</summary>
        public double[]? Values { get; }
        /// <summary>What the entry held instead, when <see cref="Values"/> is null.</summary>
        public string? Found { get; }
    }
}

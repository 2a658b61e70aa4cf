
namespace MaterialConverter.Interpretation
{
    /// <summary>
    /// How many metres a height map's full range stands for when the source gives no unit of its own: Octane's defaults, the
    /// Universal material's <c>bumpHeight</c> and the Texture displacement node's <c>amount</c> (a test checks both against the
    /// node catalogue). A source's own factor (MTL <c>-bm</c>, FBX <c>BumpFactor</c>, <c>bump_map_amt</c>...) multiplies them.
    /// </summary>
    internal static class HeightScales
    {
        /// <summary>The bump height of a bump map value of 1.</summary>
        public const float Bump = 0.001f;
        /// <summary>The displacement of a displacement map value of 1.</summary>
        public const float Displacement = 0.001f;
    }
}

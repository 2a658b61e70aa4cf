
namespace MaterialConverter.Interpretation.Unity
{
    /// <summary>The shaders the converter knows by their properties' meaning.</summary>
    internal enum UnityShaderFamily
    {
        /// <summary>Built-in "Standard" (metallic setup).</summary>
        Standard,
        /// <summary>Built-in "Standard (Specular setup)".</summary>
        StandardSpecular,
        /// <summary>"Universal Render Pipeline/Lit".</summary>
        UrpLit,
        /// <summary>"Universal Render Pipeline/Complex Lit": Lit plus clear coat.</summary>
        UrpComplexLit,
        /// <summary>"HDRP/Lit".</summary>
        HdrpLit,
        /// <summary>"Universal Render Pipeline/Unlit", "HDRP/Unlit" and the built-in "Unlit/..." shaders.</summary>
        Unlit,
        /// <summary>Anything else: custom shaders and Shader Graphs.</summary>
        Unknown,
    }
}

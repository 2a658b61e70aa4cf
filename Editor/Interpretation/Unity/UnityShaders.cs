using System;
using MaterialConverter.Readers.UnityMaterial;

namespace MaterialConverter.Interpretation.Unity
{
    /// <summary>
    /// The family of a material's shader, by the shader's name (<see cref="UnityShaderNames"/> names shaders a .mat file only
    /// references by GUID): the families whose properties the interpreters know.
    /// </summary>
    internal static class UnityShaders
    {
        /// <summary>The family of the material's shader, its display name, and how it was recognised.</summary>
        public static UnityShaderFamily Identify(UnityMaterialSnapshot snapshot, out string name, out string how)
        {
            name = UnityShaderNames.Resolve(snapshot.ShaderName, snapshot.ShaderGuid, snapshot.ShaderFileId, out how);
            return ByName(name);
        }

        private static UnityShaderFamily ByName(string name)
        {
            switch (name)
            {
                case "Standard": return UnityShaderFamily.Standard;
                case "Standard (Specular setup)": return UnityShaderFamily.StandardSpecular;
                case "Universal Render Pipeline/Lit": return UnityShaderFamily.UrpLit;
                case "Universal Render Pipeline/Complex Lit": return UnityShaderFamily.UrpComplexLit;
                case "HDRP/Lit": return UnityShaderFamily.HdrpLit;
                case "Universal Render Pipeline/Unlit":
                case "HDRP/Unlit":
                    return UnityShaderFamily.Unlit;
            }
            return name.StartsWith("Unlit/", StringComparison.Ordinal) ? UnityShaderFamily.Unlit : UnityShaderFamily.Unknown;
        }
    }
}

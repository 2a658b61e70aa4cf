using System;
using System.Collections.Generic;
using System.Globalization;

namespace MaterialConverter.Readers.UnityMaterial
{
    /// <summary>
    /// Names a material's shader from what the material holds: its name when the editor filled the snapshot, else the GUID
    /// and file id a .mat file references. Built-in shaders share GUID 0000000000000000f000000000000000 and differ by file id
    /// (46 Standard, 45 Standard (Specular setup)); package shaders have fixed GUIDs in their .meta files.
    /// </summary>
    public static class UnityShaderNames
    {
        public const string BuiltinGuid = UnitySnapshotRules.BuiltinExtraGuid;
        /// <summary>The file id of a Shader Graph asset's shader (the perception sample's conveyor_metal_mat).</summary>
        public const long ShaderGraphFileId = -6465566751694194690;

        /// <summary>
        /// Package shader GUIDs from the shaders' .meta files, as .mat files in the corpus (MANIFEST.md rows 129-186) and public
        /// projects reference them: URP Lit.shader, URP Unlit.shader, HDRP Lit.shader, HDRP Unlit.shader.
        /// </summary>
        private static readonly Dictionary<string, string> s_PackageGuids = new Dictionary<string, string>(StringComparer.OrdinalIgnoreCase)
        {
            ["933532a4fcc9baf4fa0491de14d08ed7"] = "Universal Render Pipeline/Lit",
            ["650dd9526735d5b46b79224bc6e94025"] = "Universal Render Pipeline/Unlit",
            ["6e4ae4064600d784cac1e41a9e6f2e59"] = "HDRP/Lit",
            ["c4edd00ff2db5b24391a4fcb1762e459"] = "HDRP/Unlit",
        };

        /// <summary>The shader's display name, and how it was recognised ("by name", "by GUID ... and file id ...").</summary>
        public static string Resolve(string? name, string? guid, long fileId, out string how)
        {
            if (!string.IsNullOrEmpty(name))
            {
                how = "by name";
                return name!;
            }
            how = "by GUID " + (guid ?? "(none)") + " and file id " + fileId.ToString(CultureInfo.InvariantCulture);
            if (string.Equals(guid, BuiltinGuid, StringComparison.OrdinalIgnoreCase))
            {
                switch (fileId)
                {
                    case 46: return "Standard";
                    case 45: return "Standard (Specular setup)";
                }
                return "built-in shader " + fileId.ToString(CultureInfo.InvariantCulture);
            }
            if (guid != null && s_PackageGuids.TryGetValue(guid, out var known)) return known;
            return fileId == ShaderGraphFileId ? "Shader Graph " + guid : "custom shader " + (guid ?? "(none)");
        }
    }
}

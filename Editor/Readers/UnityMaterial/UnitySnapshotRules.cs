using System;
using System.Collections.Generic;
using MaterialConverter.Model.Diagnostics;

namespace MaterialConverter.Readers.UnityMaterial
{
    /// <summary>
    /// What every reader of Unity materials does alike when it fills a <see cref="UnityMaterialSnapshot"/> (matconv's YAML
    /// reader, the editor's <see cref="UnitySerializedMaterialReader"/>): which references are Unity's built-in resources,
    /// keywords kept once in order, non-finite numbers and colours left out with an Info, colours kept as stored.
    /// </summary>
    public static class UnitySnapshotRules
    {
        /// <summary>GUIDs of Unity's built-in resources ("unity_builtin_extra": Default-Material, UnityWhite ...; "unity default resources"), which have no file.</summary>
        public const string BuiltinExtraGuid = "0000000000000000f000000000000000";
        public const string BuiltinDefaultGuid = "0000000000000000e000000000000000";

        public static bool IsBuiltin(string? guid)
            => string.Equals(guid, BuiltinExtraGuid, StringComparison.OrdinalIgnoreCase) || string.Equals(guid, BuiltinDefaultGuid, StringComparison.OrdinalIgnoreCase);

        /// <summary>
        /// Unbinds a slot that holds one of Unity's built-in textures, with an Info, and says so; false for any other slot. The
        /// slot stays (its tiling is the material's), but there is no file to convert.
        /// </summary>
        public static bool LeaveOutBuiltin(UnityMaterialSnapshot snapshot, UnityTextureProperty texture)
        {
            if (!IsBuiltin(texture.Guid)) return false;
            snapshot.Diagnostics.Add(Severity.Info, UnityMaterialCodes.BuiltinTexture, texture.Location,
                texture.Name + " is a Unity built-in texture (file id " + texture.FileId + "), which has no file.", "left it out");
            texture.Guid = null;
            return true;
        }

        /// <summary>Adds an enabled keyword unless it is empty or already there (m_ShaderKeywords and m_ValidKeywords may both name it).</summary>
        public static void AddKeyword(UnityMaterialSnapshot snapshot, string keyword)
        {
            if (keyword.Length > 0 && !snapshot.Keywords.Contains(keyword)) snapshot.Keywords.Add(keyword);
        }

        /// <summary>Adds every keyword of a space-separated list (m_ShaderKeywords).</summary>
        public static void AddKeywords(UnityMaterialSnapshot snapshot, string keywords)
        {
            foreach (var k in keywords.Split(new[] { ' ' }, StringSplitOptions.RemoveEmptyEntries)) AddKeyword(snapshot, k);
        }

        /// <summary>Adds a float or int unless it is not finite; <paramref name="text"/> is the value as the source shows it.</summary>
        public static void AddNumber(List<UnityFloatProperty> into, DiagnosticBag diagnostics, string name, double value, string? text, SourceLocation at)
        {
            if (double.IsNaN(value) || double.IsInfinity(value))
            {
                diagnostics.Add(Severity.Info, UnityMaterialCodes.NotFinite, at, name + " is " + text + " (Unity writes Infinity for \"no limit\").", "left it out");
                return;
            }
            into.Add(new UnityFloatProperty(name, value, at));
        }

        /// <summary>
        /// Adds a colour (or vector) as stored unless a component is not finite. Neither a .mat file nor a SerializedProperty
        /// says how a colour is encoded: that depends on the shader's [HDR] flags, which the interpreter knows.
        /// </summary>
        public static void AddColor(UnityMaterialSnapshot snapshot, string name, double r, double g, double b, double a, SourceLocation at)
        {
            foreach (var v in new[] { r, g, b, a })
            {
                if (!double.IsNaN(v) && !double.IsInfinity(v)) continue;
                snapshot.Diagnostics.Add(Severity.Info, UnityMaterialCodes.NotFinite, at,
                    name + " has a component that is not a finite number (Unity writes Infinity for \"no limit\", as in HDRP's _CameraFadeParams).", "left it out");
                return;
            }
            snapshot.Colors.Add(new UnityColorProperty(name, r, g, b, a, UnityColorSpace.Unknown, at));
        }
    }
}

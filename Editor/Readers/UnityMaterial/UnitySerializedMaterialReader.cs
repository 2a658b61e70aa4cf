using System.Collections.Generic;
using System.Globalization;
using MaterialConverter.Model.Diagnostics;

namespace MaterialConverter.Readers.UnityMaterial
{
    /// <summary>
    /// A <see cref="UnitySerializedMaterial"/> (what the editor read through SerializedObject and the AssetDatabase) to the
    /// <see cref="UnityMaterialSnapshot"/> matconv's YAML reader makes of the same .mat: the same fields, the same locations
    /// (without a line: Unity's API has none), the same rules (<see cref="UnitySnapshotRules"/>,
    /// <see cref="UnityTextureImporterSettings"/>) and the same codes. What only the editor can tell is said as well: a
    /// shader or texture whose asset is missing, an object in a texture slot that is no texture. Never throws.
    /// </summary>
    public static class UnitySerializedMaterialReader
    {
        private const string k_Material = "Material";
        private const string k_Saved = "Material/m_SavedProperties/";

        /// <param name="file">The .mat file the material is in, for the locations.</param>
        public static UnityMaterialSnapshot Read(UnitySerializedMaterial material, string file)
        {
            var snapshot = new UnityMaterialSnapshot(material.Name, new SourceLocation(file, path: k_Material));
            Shader(snapshot, material.Shader, file);
            if (material.ShaderKeywords != null) UnitySnapshotRules.AddKeywords(snapshot, material.ShaderKeywords);
            foreach (var keyword in material.ValidKeywords) UnitySnapshotRules.AddKeyword(snapshot, keyword);
            if (material.CustomRenderQueue != null) snapshot.RenderQueue = material.CustomRenderQueue.Value;
            foreach (var tag in material.Tags) snapshot.Tags[tag.Key] = tag.Value;
            foreach (var entry in material.TexEnvs) Texture(snapshot, entry, file);
            foreach (var entry in material.Ints) Number(snapshot, snapshot.Ints, entry, file, "m_Ints");
            foreach (var entry in material.Floats) Number(snapshot, snapshot.Floats, entry, file, "m_Floats");
            foreach (var entry in material.Colors) Color(snapshot, entry, file);
            return snapshot;
        }

        private static void Shader(UnityMaterialSnapshot snapshot, UnityObjectReference shader, string file)
        {
            var at = new SourceLocation(file, path: k_Material + "/m_Shader");
            snapshot.ShaderLocation = at;
            snapshot.ShaderGuid = shader.Guid;
            snapshot.ShaderFileId = shader.FileId;
            if (shader.State == UnityReferenceState.Loaded)
            {
                snapshot.ShaderName = string.IsNullOrEmpty(shader.Name) ? null : shader.Name;
                return;
            }
            // Named as a .mat file names it, so a pipeline's shader is recognised in a project without that pipeline.
            var named = UnityShaderNames.Resolve(null, shader.Guid, shader.FileId, out var how);
            snapshot.Diagnostics.Add(Severity.Info, UnityMaterialCodes.ShaderMissing, at,
                shader.State == UnityReferenceState.None ? "The material names no shader."
                    : "The material's shader (GUID " + (shader.Guid ?? "unknown") + ", file id " + Id(shader.FileId) + ") is not in the project; Unity draws the material with its error shader.",
                "took it for '" + named + "' (" + how + ")");
        }

        private static void Texture(UnityMaterialSnapshot snapshot, UnitySerializedTexture entry, string file)
        {
            var name = entry.Name;
            var at = new SourceLocation(file, path: k_Saved + "m_TexEnvs/" + name);
            var texture = new UnityTextureProperty(name, at) { ScaleU = entry.ScaleU, ScaleV = entry.ScaleV, OffsetU = entry.OffsetU, OffsetV = entry.OffsetV };
            snapshot.Textures.Add(texture);
            var reference = entry.Texture;
            var d = snapshot.Diagnostics;
            if (reference.State == UnityReferenceState.None) return;
            if (reference.State == UnityReferenceState.Loaded && !reference.IsTexture)
            {
                d.Add(Severity.Error, UnityMaterialCodes.WrongShape, at, name + " holds " + Article(reference.TypeName) + " ('" + reference.Name + "'), not a texture.", "ignored it");
                return;
            }
            if (reference.Guid == null || reference.FileId == 0)
            {
                var what = reference.State == UnityReferenceState.Missing
                    ? " names an object Unity can neither load nor say the asset of (the Inspector shows it as Missing)."
                    : " holds the texture '" + reference.Name + "', which is no asset (made in memory and never saved), so it has no file.";
                d.Add(Severity.Info, UnityMaterialCodes.GuidNotFound, at, name + what, "left it out");
                return;
            }
            texture.Guid = reference.Guid;
            texture.FileId = reference.FileId;
            if (UnitySnapshotRules.LeaveOutBuiltin(snapshot, texture)) return;
            if (reference.AssetPath == null)
            {
                // Info, as in the YAML reader: materials keep stale slots of earlier shaders; a slot the shader uses is reported again, as Lost, when built.
                d.Add(Severity.Info, UnityMaterialCodes.GuidNotFound, at, name + " names GUID " + texture.Guid + ", which is no asset of the project (the Inspector shows it as Missing).",
                    "the texture is reported missing if the shader uses it");
                return;
            }
            texture.AssetPath = reference.AssetPath;
            if (reference.State == UnityReferenceState.Missing)
                d.Add(Severity.Info, UnityMaterialCodes.AssetMissing, at, name + " is '" + texture.AssetPath + "', which holds no object of file id " + Id(texture.FileId) + " Unity can load.",
                    "the texture is reported missing");
            else if (reference.FullPath == null)
                d.Add(Severity.Info, UnityMaterialCodes.AssetMissing, at, name + " is '" + texture.AssetPath + "', whose file is not on disk.", "the texture is reported missing");
            else texture.ResolvedPath = reference.FullPath;
            reference.Importer?.ApplyTo(texture);
        }

        private static void Number(UnityMaterialSnapshot snapshot, List<UnityFloatProperty> into, UnitySerializedValue entry, string file, string list)
        {
            var at = new SourceLocation(file, path: k_Saved + list + "/" + entry.Name);
            if (entry.Values == null || entry.Values.Length != 1)
            {
                snapshot.Diagnostics.Add(Severity.Error, UnityMaterialCodes.WrongShape, at, entry.Name + " is not a number (" + Found(entry) + ").", "ignored it");
                return;
            }
            UnitySnapshotRules.AddNumber(into, snapshot.Diagnostics, entry.Name, entry.Values[0], N(entry.Values[0]), at);
        }

        private static void Color(UnityMaterialSnapshot snapshot, UnitySerializedValue entry, string file)
        {
            var at = new SourceLocation(file, path: k_Saved + "m_Colors/" + entry.Name);
            var v = entry.Values;
            if (v == null || v.Length != 4)
            {
                snapshot.Diagnostics.Add(Severity.Error, UnityMaterialCodes.WrongShape, at, entry.Name + " is not a colour {r, g, b, a} (" + Found(entry) + ").", "ignored it");
                return;
            }
            UnitySnapshotRules.AddColor(snapshot, entry.Name, v[0], v[1], v[2], v[3], at);
        }

        private static string Found(UnitySerializedValue entry)
            => entry.Found ?? (entry.Values!.Length + " number" + (entry.Values.Length == 1 ? "" : "s"));

        private static string Article(string? typeName)
        {
            if (string.IsNullOrEmpty(typeName)) return "an object";
            return ("AEIOU".IndexOf(char.ToUpperInvariant(typeName![0])) >= 0 ? "an " : "a ") + typeName;
        }

        private static string Id(long fileId) => fileId.ToString(CultureInfo.InvariantCulture);

        /// <summary>A number as Unity's YAML writes it (Infinity, -Infinity, NaN included).</summary>
        private static string N(double value)
        {
            if (double.IsNaN(value)) return "NaN";
            if (double.IsPositiveInfinity(value)) return "Infinity";
            if (double.IsNegativeInfinity(value)) return "-Infinity";
            return value.ToString("R", CultureInfo.InvariantCulture);
        }
    }
}

using System;
using System.Collections.Generic;
using System.Globalization;
using MaterialConverter.Model.Source;

namespace MaterialConverter.Readers.UnityMaterial
{
    /// <summary>
    /// A Unity material snapshot as a <see cref="SourceMaterial"/>, losslessly, and back: the one seam every format crosses.
    /// Every float, int and colour under its property name (colours with their encoding), every texture slot's tiling as
    /// <c>&lt;slot&gt;_ST</c> (Unity's own name for it), every bound slot as a texture with its GUID and importer facts, the
    /// shader, keywords, render queue and tags. Interpreters read the SourceMaterial, so a texture the user re-points in the
    /// window reaches the graph as it does for every other format.
    /// </summary>
    public static class UnitySourceMaterial
    {
        public const string Format = "unity";
        public const string Shader = "m_Shader";
        public const string ShaderName = "m_Shader.name";
        public const string ShaderGuid = "m_Shader.guid";
        public const string ShaderFileId = "m_Shader.fileID";
        public const string Keywords = "keywords";
        public const string RenderQueue = "m_CustomRenderQueue";
        /// <summary>stringTagMap entries are <c>tag:&lt;key&gt;</c>.</summary>
        public const string TagPrefix = "tag:";
        /// <summary>A slot's tiling and offset (scale u, scale v, offset u, offset v), as the shader's <c>_MainTex_ST</c> vector.</summary>
        public const string TilingSuffix = "_ST";
        public const string GuidOption = "guid";
        public const string FileIdOption = "fileID";
        public const string SrgbOption = "sRGBTexture";
        public const string WrapUOption = "wrapU";
        public const string WrapVOption = "wrapV";
        public const string NormalMapOption = "normalMap";
        public const string FlipGreenOption = "flipGreenChannel";
        public const string ConvertToNormalMapOption = "convertToNormalMap";
        public const string HeightmapScaleOption = "heightScale";
        private const string k_Gamma = "gamma", k_Linear = "linear", k_Int = "int";

        public static SourceMaterial From(UnityMaterialSnapshot snapshot)
        {
            var shader = UnityShaderNames.Resolve(snapshot.ShaderName, snapshot.ShaderGuid, snapshot.ShaderFileId, out _);
            var material = new SourceMaterial(snapshot.Name, Format, snapshot.Location) { Flavour = shader, Exporter = "Unity Editor" };
            var shaderText = snapshot.ShaderName ?? "shader guid " + (snapshot.ShaderGuid ?? "(none)") + " fileID " + snapshot.ShaderFileId.ToString(CultureInfo.InvariantCulture);
            material.Properties.Add(new SourceProperty(Shader, SourceValue.Of(shaderText), snapshot.ShaderLocation));
            if (snapshot.ShaderName != null) material.Properties.Add(new SourceProperty(ShaderName, SourceValue.Of(snapshot.ShaderName), snapshot.ShaderLocation));
            if (snapshot.ShaderGuid != null) material.Properties.Add(new SourceProperty(ShaderGuid, SourceValue.Of(snapshot.ShaderGuid), snapshot.ShaderLocation));
            // As text: file ids are 64-bit (a Shader Graph's is -6465566751694194690), more than a double holds exactly.
            material.Properties.Add(new SourceProperty(ShaderFileId, SourceValue.Of(snapshot.ShaderFileId.ToString(CultureInfo.InvariantCulture)), snapshot.ShaderLocation));
            if (snapshot.Keywords.Count > 0)
                material.Properties.Add(new SourceProperty(Keywords, SourceValue.Of(string.Join(" ", snapshot.Keywords)), snapshot.Location));
            if (snapshot.RenderQueue >= 0)
                material.Properties.Add(new SourceProperty(RenderQueue, SourceValue.Of(snapshot.RenderQueue), snapshot.Location));
            foreach (var tag in snapshot.Tags) material.Properties.Add(new SourceProperty(TagPrefix + tag.Key, SourceValue.Of(tag.Value), snapshot.Location));
            foreach (var f in snapshot.Floats) material.Properties.Add(new SourceProperty(f.Name, SourceValue.Of(f.Value), f.Location));
            foreach (var i in snapshot.Ints) material.Properties.Add(new SourceProperty(i.Name, SourceValue.Of(i.Value), i.Location) { Encoding = k_Int });
            foreach (var c in snapshot.Colors)
                material.Properties.Add(new SourceProperty(c.Name, SourceValue.Of(c.R, c.G, c.B, c.A), c.Location)
                    { Encoding = c.Space == UnityColorSpace.Gamma ? k_Gamma : c.Space == UnityColorSpace.Linear ? k_Linear : null });
            foreach (var t in snapshot.Textures)
            {
                material.Properties.Add(new SourceProperty(t.Name + TilingSuffix, SourceValue.Of(t.ScaleU, t.ScaleV, t.OffsetU, t.OffsetV), t.Location));
                if (!t.IsBound) continue;
                var texture = new SourceTexture(t.Name, t.AssetPath ?? "guid " + t.Guid, t.Location)
                {
                    ResolvedPath = t.ResolvedPath,
                    ResolvedHow = t.ResolvedPath != null ? "GUID via .meta" : null,
                    UvScale = new[] { t.ScaleU, t.ScaleV, 1 },
                    UvOffset = new[] { t.OffsetU, t.OffsetV, 0 },
                };
                texture.Options.Add(new KeyValuePair<string, string>(GuidOption, t.Guid!));
                texture.Options.Add(new KeyValuePair<string, string>(FileIdOption, t.FileId.ToString(CultureInfo.InvariantCulture)));
                if (t.Srgb != null) texture.Options.Add(new KeyValuePair<string, string>(SrgbOption, t.Srgb.Value ? "1" : "0"));
                if (t.WrapU != null) texture.Options.Add(new KeyValuePair<string, string>(WrapUOption, t.WrapU.Value.ToString()));
                if (t.WrapV != null) texture.Options.Add(new KeyValuePair<string, string>(WrapVOption, t.WrapV.Value.ToString()));
                if (t.IsNormalMap != null) texture.Options.Add(new KeyValuePair<string, string>(NormalMapOption, t.IsNormalMap.Value ? "1" : "0"));
                if (t.FlipGreenChannel != null) texture.Options.Add(new KeyValuePair<string, string>(FlipGreenOption, t.FlipGreenChannel.Value ? "1" : "0"));
                if (t.ConvertToNormalMap != null) texture.Options.Add(new KeyValuePair<string, string>(ConvertToNormalMapOption, t.ConvertToNormalMap.Value ? "1" : "0"));
                if (t.HeightmapScale != null) texture.Options.Add(new KeyValuePair<string, string>(HeightmapScaleOption, t.HeightmapScale.Value.ToString("R", CultureInfo.InvariantCulture)));
                material.Textures.Add(texture);
            }
            material.Diagnostics.AddRange(snapshot.Diagnostics);
            return material;
        }

        /// <summary>
        /// The snapshot a Unity SourceMaterial was made from, with what was done to it since (a texture the user chose replaces
        /// the slot's file). Diagnostics stay on the SourceMaterial. Null for a material of another format.
        /// </summary>
        public static UnityMaterialSnapshot? ToSnapshot(SourceMaterial source)
        {
            if (source.Format != Format) return null;
            var snapshot = new UnityMaterialSnapshot(source.Name, source.Location);
            var bound = new Dictionary<string, SourceTexture>(StringComparer.Ordinal);
            foreach (var t in source.Textures) bound[t.Slot] = t;
            foreach (var p in source.Properties)
            {
                var name = p.Name;
                var numbers = p.Value.Numbers;
                if (name == Shader) continue;
                if (name == ShaderName) snapshot.ShaderName = p.Value.Text;
                else if (name == ShaderGuid) snapshot.ShaderGuid = p.Value.Text;
                else if (name == ShaderFileId) snapshot.ShaderFileId = long.Parse(p.Value.Text ?? "0", CultureInfo.InvariantCulture);
                else if (name == Keywords) snapshot.Keywords.AddRange((p.Value.Text ?? "").Split(new[] { ' ' }, StringSplitOptions.RemoveEmptyEntries));
                else if (name == RenderQueue) snapshot.RenderQueue = (int)p.Value.Scalar(-1);
                else if (name.StartsWith(TagPrefix, StringComparison.Ordinal)) snapshot.Tags[name.Substring(TagPrefix.Length)] = p.Value.Text ?? "";
                else if (numbers == null) continue;
                else if (name.EndsWith(TilingSuffix, StringComparison.Ordinal) && numbers.Length == 4) snapshot.Textures.Add(Slot(name.Substring(0, name.Length - TilingSuffix.Length), numbers, p, bound));
                else if (p.Encoding == k_Int) snapshot.Ints.Add(new UnityFloatProperty(name, numbers[0], p.Location));
                else if (numbers.Length == 4)
                    snapshot.Colors.Add(new UnityColorProperty(name, numbers[0], numbers[1], numbers[2], numbers[3],
                        p.Encoding == k_Gamma ? UnityColorSpace.Gamma : p.Encoding == k_Linear ? UnityColorSpace.Linear : UnityColorSpace.Unknown, p.Location));
                else snapshot.Floats.Add(new UnityFloatProperty(name, numbers[0], p.Location));
            }
            var shaderProperty = source.Find(Shader);
            if (shaderProperty != null) snapshot.ShaderLocation = shaderProperty.Location;
            return snapshot;
        }

        private static UnityTextureProperty Slot(string name, double[] tiling, SourceProperty property, Dictionary<string, SourceTexture> bound)
        {
            var slot = new UnityTextureProperty(name, property.Location) { ScaleU = tiling[0], ScaleV = tiling[1], OffsetU = tiling[2], OffsetV = tiling[3] };
            if (!bound.TryGetValue(name, out var texture)) return slot;
            slot.AssetPath = texture.PathAsWritten.StartsWith("guid ", StringComparison.Ordinal) ? null : texture.PathAsWritten;
            slot.ResolvedPath = texture.ResolvedPath;
            foreach (var option in texture.Options)
            {
                switch (option.Key)
                {
                    case GuidOption: slot.Guid = option.Value; break;
                    case FileIdOption: slot.FileId = long.Parse(option.Value, CultureInfo.InvariantCulture); break;
                    case SrgbOption: slot.Srgb = option.Value == "1"; break;
                    case WrapUOption: slot.WrapU = (UnityTextureWrap)Enum.Parse(typeof(UnityTextureWrap), option.Value); break;
                    case WrapVOption: slot.WrapV = (UnityTextureWrap)Enum.Parse(typeof(UnityTextureWrap), option.Value); break;
                    case NormalMapOption: slot.IsNormalMap = option.Value == "1"; break;
                    case FlipGreenOption: slot.FlipGreenChannel = option.Value == "1"; break;
                    case ConvertToNormalMapOption: slot.ConvertToNormalMap = option.Value == "1"; break;
                    case HeightmapScaleOption:
                        if (double.TryParse(option.Value, NumberStyles.Float, CultureInfo.InvariantCulture, out var scale)) slot.HeightmapScale = scale;
                        break;
                }
            }
            return slot;
        }
    }
}

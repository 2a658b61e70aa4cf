using System;
using System.Globalization;
using System.Text.RegularExpressions;

namespace MaterialConverter.Preview
{
    /// <summary>
    /// What the FBX source swatch needs to know of the tool that wrote a file, read from the header's application and
    /// Creator text (<see cref="MaterialConverter.Model.Source.SourceMaterial.Exporter"/>): Blender's FBX add-on writes its
    /// Principled BSDF into Phong properties from add-on 4.12 on, Blender Internal values (hardness, intensity) before
    /// (io_scene_fbx export_fbx_bin.py; ufbx reads 4.12.0 and later as UFBX_SHADER_BLENDER_PHONG); 3ds Max writes an
    /// opacity map, white opaque, in the transparency slots (anchors-mission.md §1.4).
    /// </summary>
    public sealed class FbxSourceExporter
    {
        /// <summary>"Blender (stable FBX IO) - 4.0.2 - 5.8.13": Blender's version, then the add-on's.</summary>
        private static readonly Regex s_AddOn = new Regex(@"Blender \(stable FBX IO\) - .+? - (\d+)\.(\d+)", RegexOptions.CultureInvariant);

        private FbxSourceExporter(bool blender, bool blenderPrincipled, bool max)
        {
            IsBlender = blender;
            IsBlenderPrincipled = blenderPrincipled;
            Is3dsMax = max;
        }

        public bool IsBlender { get; }
        /// <summary>Blender's add-on 4.12 or later: Phong properties that encode a Principled BSDF.</summary>
        public bool IsBlenderPrincipled { get; }
        /// <summary>Blender before add-on 4.12, or a Blender file whose add-on version is not stated.</summary>
        public bool IsBlenderInternal => IsBlender && !IsBlenderPrincipled;
        public bool Is3dsMax { get; }

        public static FbxSourceExporter Of(string? exporter)
        {
            var text = exporter ?? "";
            if (text.IndexOf("Blender", StringComparison.OrdinalIgnoreCase) < 0)
                return new FbxSourceExporter(false, false,
                    text.IndexOf("3ds Max", StringComparison.OrdinalIgnoreCase) >= 0 || text.IndexOf("3dsmax", StringComparison.OrdinalIgnoreCase) >= 0);
            var version = s_AddOn.Match(text);
            var major = version.Success ? int.Parse(version.Groups[1].Value, CultureInfo.InvariantCulture) : 0;
            var minor = version.Success ? int.Parse(version.Groups[2].Value, CultureInfo.InvariantCulture) : 0;
            return new FbxSourceExporter(true, major > 4 || (major == 4 && minor >= 12), false);
        }
    }
}

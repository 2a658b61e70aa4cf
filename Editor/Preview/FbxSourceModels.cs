using System;
using MaterialConverter.Model.Source;

namespace MaterialConverter.Preview
{
    /// <summary>
    /// Which application model the FBX source swatch draws, decided here from the material's own properties, apart from the
    /// converter's flavour detection, so that a flavour the interpreter gets wrong is drawn right on one side and shows as a
    /// difference. The identities are the ones Unity's FBX preprocessors test (renderAPI, Maya TypeId, 3ds Max ClassIDs:
    /// anchors-mission.md §1.2) and ufbx's shader classes add (3ds Max PBR, glTF and OpenPBR materials); the 3ds Max class
    /// IDs are tried before the OSL StandardSSL test, because 3ds Max shader graphs bind a Physical material to StandardSSL
    /// too (corpus: ufbx max_shadergraph_7700_ascii.fbx). Without any identity: Blender's Principled encoding, else the
    /// classic ShadingModel.
    /// </summary>
    public static class FbxSourceModels
    {
        /// <summary>3ds Max material classes, (ClassIDa, ClassIDb) as the FBX exporter writes them.</summary>
        private static readonly (long A, long B, FbxSourceModel Model)[] s_MaxClasses =
        {
            (2121471519, 1660373836, FbxSourceModel.StandardSurfaceMax),
            (1030429932, -559038463, FbxSourceModel.MaxPhysical),
            (-804315648, -1099438848, FbxSourceModel.MaxPbrMetalRough),
            (943849874, 1174294043, FbxSourceModel.MaxGltf),
            (-246079949, 939201335, FbxSourceModel.MaxOpenPbr),
        };

        public static FbxSourceModel Detect(SourceMaterial m)
        {
            var typeId = Integer(m, "Maya|TypeId");
            if (Text(m, "Implementation|RenderAPI") == "SFX_PBS_SHADER" || typeId == 1166017) return FbxSourceModel.StingrayPbs;
            if (typeId == 1138001 || typeId == 1398031443) return FbxSourceModel.StandardSurfaceMaya;

            var physical = Text(m, "3dsMax|ORIGINAL_MTL") == "PHYSICAL_MTL";
            foreach (var max in s_MaxClasses)
                if (Integer(m, "3dsMax|ClassIDa") == max.A && Integer(m, "3dsMax|ClassIDb") == max.B)
                    // Unity HDRP reads an Arnold-class material whose ORIGINAL_MTL is PHYSICAL_MTL as Physical.
                    return max.Model == FbxSourceModel.StandardSurfaceMax && physical ? FbxSourceModel.MaxPhysical : max.Model;
            if (physical) return FbxSourceModel.MaxPhysical;
            // 3ds Max PBR Material without class IDs: ufbx tells its two workflows apart by their parameters.
            if (Has(m, "3dsMax|main|glossiness") && (Has(m, "3dsMax|main|Specular") || Has(m, "3dsMax|main|specular")) && !Has(m, "3dsMax|main|metalness"))
                return FbxSourceModel.MaxPbrSpecGloss;
            if (Has(m, "3dsMax|main|metalness") && Has(m, "3dsMax|main|roughness") && Has(m, "3dsMax|main|useGlossiness")) return FbxSourceModel.MaxPbrMetalRough;
            if (Text(m, "Implementation|ShaderLanguage") == "StandardSSL") return FbxSourceModel.StandardSurfaceMaya;

            if (FbxSourceExporter.Of(m.Exporter).IsBlenderPrincipled) return FbxSourceModel.BlenderPrincipled;
            return string.Equals(m.Find("ShadingModel")?.Value.Text, "lambert", StringComparison.OrdinalIgnoreCase) ? FbxSourceModel.Lambert : FbxSourceModel.Phong;
        }

        private static bool Has(SourceMaterial m, string name) => m.Find(name) != null;

        private static string? Text(SourceMaterial m, string name) => m.Find(name)?.Value.Text;

        private static long? Integer(SourceMaterial m, string name)
        {
            var p = m.Find(name);
            if (p == null || !p.Value.IsNumeric) return null;
            var v = p.Value.Scalar();
            return double.IsNaN(v) || double.IsInfinity(v) || Math.Abs(v) > long.MaxValue / 2 ? (long?)null : (long)Math.Round(v);
        }
    }
}

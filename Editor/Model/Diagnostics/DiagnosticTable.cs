using System;
using System.Collections.Generic;

namespace MaterialConverter.Model.Diagnostics
{
    /// <summary>
    /// Every diagnostic code of the product, once: its one severity, whether it asks a person to review the material, and the
    /// manual page whose table documents it. A code's severity is a fact of the code, never of the call site: a case that
    /// weighs differently has a code of its own. Codes are written here as strings because their constants live in the
    /// stages that raise them (the <c>*Codes</c> classes), which the model cannot reference; DiagnosticTableTests keeps the
    /// constants, every call site, what the corpus conversions raise and the manual's rows in step with this table.
    /// <para>Lost means the converted material looks different because something was dropped. An input the renderer
    /// computes itself (ambient light, occlusion, traced reflections), one the source does not use either (a switched-off
    /// map, a filter on an opaque surface), or one whose loss another code already reports where the look changes (a
    /// missing texture: OCB001) is Info.</para>
    /// </summary>
    public static class DiagnosticTable
    {
        private const Severity Info = Severity.Info;
        private const Severity Approximated = Severity.Approximated;
        private const Severity Lost = Severity.Lost;
        private const Severity Error = Severity.Error;
        private const bool Review = true;

        private const string Conversion = "diagnostics.md";
        private const string Mtl = "diagnostics-mtl.md";
        private const string Fbx = "diagnostics-fbx.md";
        private const string Gltf = "diagnostics-gltf.md";
        private const string Unity = "diagnostics-unity.md";
        private const string Ocs = "diagnostics-ocs.md";
        private const string PreviewPage = "preview-and-report.md";
        private const string EditorWindow = "editor-window.md";

        private static readonly DiagnosticRow[] s_Rows =
        {
            // MtlCodes (diagnostics-mtl.md)
            Row("MTL001", Error, Mtl),
            Row("MTL002", Error, Mtl),
            Row("MTL003", Info, Mtl),
            Row("MTL004", Info, Mtl),
            Row("MTL005", Error, Mtl),
            Row("MTL006", Error, Mtl),
            Row("MTL007", Lost, Mtl),
            Row("MTL008", Approximated, Mtl),
            Row("MTL009", Info, Mtl),
            Row("MTL010", Info, Mtl),
            Row("MTL011", Info, Mtl),
            Row("MTL012", Error, Mtl),
            Row("MTL013", Error, Mtl),
            Row("MTL014", Error, Mtl),
            Row("MTL015", Approximated, Mtl),
            Row("MTL016", Info, Mtl),
            Row("MTL023", Error, Mtl),
            Row("MTL024", Info, Mtl),
            Row("MTL025", Error, Mtl),
            Row("MTL026", Info, Mtl),
            Row("MTL027", Info, Mtl),
            Row("MTL028", Info, Mtl),
            Row("MTL030", Info, Mtl),
            Row("MTL031", Approximated, Mtl),
            Row("MTL032", Info, Mtl),
            // ObjCodes (diagnostics-mtl.md)
            Row("OBJ001", Error, Mtl),
            Row("OBJ002", Error, Mtl),
            Row("OBJ003", Info, Mtl),
            Row("OBJ004", Lost, Mtl),
            Row("OBJ005", Info, Mtl),
            Row("OBJ006", Info, Mtl),
            Row("OBJ007", Error, Mtl),
            Row("OBJ008", Info, Mtl),
            Row("OBJ009", Lost, Mtl),
            Row("OBJ010", Error, Mtl),
            Row("OBJ020", Info, Mtl),
            // TextureCodes (diagnostics-mtl.md)
            Row("TEX001", Info, Mtl),
            Row("TEX002", Info, Mtl),
            Row("TEX003", Info, Mtl),
            Row("TEX004", Info, Mtl),
            Row("TEX005", Info, Mtl, Review),
            Row("TEX006", Info, Mtl),
            Row("TEX007", Error, Mtl),
            Row("TEX008", Info, Mtl),
            Row("TEX009", Info, Mtl),
            // MtlInterpretationCodes (diagnostics.md)
            Row("MTL017", Info, Conversion),
            Row("MTL018", Approximated, Conversion),
            Row("MTL019", Approximated, Conversion),
            Row("MTL020", Approximated, Conversion),
            Row("MTL021", Lost, Conversion),
            Row("MTL022", Approximated, Conversion),
            Row("MTL101", Info, Conversion),
            Row("MTL102", Approximated, Conversion),
            Row("MTL103", Approximated, Conversion, Review),
            Row("MTL104", Approximated, Conversion, Review),
            Row("MTL105", Approximated, Conversion),
            Row("MTL106", Lost, Conversion),
            Row("MTL107", Info, Conversion),
            Row("MTL108", Info, Conversion),
            Row("MTL109", Info, Conversion),
            Row("MTL110", Info, Conversion),
            Row("MTL111", Info, Conversion),
            Row("MTL112", Approximated, Conversion, Review),
            Row("MTL113", Approximated, Conversion),
            Row("MTL114", Info, Conversion),
            Row("MTL115", Info, Conversion),
            Row("MTL116", Info, Conversion),
            Row("MTL117", Info, Conversion),
            Row("MTL118", Approximated, Conversion),
            Row("MTL119", Approximated, Conversion),
            Row("MTL120", Lost, Conversion),
            Row("MTL121", Lost, Conversion),
            Row("MTL122", Lost, Conversion),
            Row("MTL123", Approximated, Conversion, Review),
            Row("MTL124", Lost, Conversion),
            Row("MTL130", Approximated, Conversion, Review),
            Row("MTL131", Error, Conversion),
            Row("MTL132", Approximated, Conversion, Review),
            Row("MTL133", Info, Conversion),
            Row("MTL134", Info, Conversion),
            Row("MTL135", Approximated, Conversion),
            // FbxCodes (diagnostics-fbx.md)
            Row("FBX001", Error, Fbx),
            Row("FBX002", Error, Fbx),
            Row("FBX003", Error, Fbx),
            Row("FBX004", Error, Fbx),
            Row("FBX005", Info, Fbx),
            Row("FBX006", Error, Fbx),
            Row("FBX007", Error, Fbx),
            Row("FBX008", Error, Fbx),
            Row("FBX009", Error, Fbx),
            Row("FBX010", Error, Fbx),
            Row("FBX011", Error, Fbx),
            Row("FBX012", Info, Fbx),
            Row("FBX013", Error, Fbx),
            Row("FBX014", Error, Fbx),
            Row("FBX015", Error, Fbx),
            Row("FBX016", Info, Fbx),
            Row("FBX017", Error, Fbx),
            Row("FBX018", Info, Fbx),
            Row("FBX020", Info, Fbx),
            Row("FBX035", Error, Fbx),
            Row("FBX021", Info, Fbx),
            Row("FBX022", Error, Fbx),
            Row("FBX023", Lost, Fbx),
            Row("FBX024", Lost, Fbx),
            Row("FBX025", Info, Fbx),
            Row("FBX026", Info, Fbx),
            Row("FBX027", Info, Fbx),
            Row("FBX028", Info, Fbx),
            Row("FBX029", Lost, Fbx),
            Row("FBX030", Error, Fbx),
            Row("FBX031", Info, Fbx),
            Row("FBX032", Info, Fbx),
            Row("FBX033", Error, Fbx),
            Row("FBX034", Info, Fbx),
            // FbxSdkCodes (diagnostics-fbx.md)
            Row("FBXSDK001", Error, Fbx),
            Row("FBXSDK002", Lost, Fbx),
            Row("FBXSDK003", Info, Fbx),
            Row("FBXSDK004", Error, Fbx),
            // FbxInterpretationCodes (diagnostics-fbx.md)
            Row("FBX101", Info, Fbx),
            Row("FBX102", Info, Fbx),
            Row("FBX103", Approximated, Fbx),
            Row("FBX104", Info, Fbx),
            Row("FBX105", Info, Fbx),
            Row("FBX106", Info, Fbx),
            Row("FBX107", Lost, Fbx),
            Row("FBX108", Info, Fbx),
            Row("FBX109", Approximated, Fbx, Review),
            Row("FBX110", Lost, Fbx),
            Row("FBX111", Info, Fbx),
            Row("FBX112", Info, Fbx),
            Row("FBX113", Lost, Fbx),
            Row("FBX114", Approximated, Fbx),
            Row("FBX115", Info, Fbx),
            Row("FBX116", Approximated, Fbx),
            Row("FBX117", Info, Fbx),
            Row("FBX118", Approximated, Fbx),
            Row("FBX119", Info, Fbx),
            Row("FBX120", Lost, Fbx),
            Row("FBX121", Approximated, Fbx),
            Row("FBX122", Approximated, Fbx),
            Row("FBX123", Info, Fbx, Review),
            Row("FBX124", Info, Fbx),
            Row("FBX125", Approximated, Fbx),
            Row("FBX126", Approximated, Fbx),
            Row("FBX127", Info, Fbx),
            Row("FBX128", Approximated, Fbx, Review),
            Row("FBX129", Lost, Fbx),
            Row("FBX135", Approximated, Fbx, Review),
            Row("FBX136", Error, Fbx),
            Row("FBX137", Approximated, Fbx, Review),
            Row("FBX138", Approximated, Fbx, Review),
            Row("FBX139", Approximated, Fbx),
            Row("FBX140", Info, Fbx),
            Row("FBX141", Info, Fbx),
            // GltfCodes (diagnostics-gltf.md)
            Row("GLTF001", Error, Gltf),
            Row("GLTF002", Error, Gltf),
            Row("GLTF003", Error, Gltf),
            Row("GLTF004", Error, Gltf),
            Row("GLTF005", Error, Gltf),
            Row("GLTF006", Error, Gltf),
            Row("GLTF007", Error, Gltf),
            Row("GLTF008", Info, Gltf),
            Row("GLTF009", Approximated, Gltf),
            Row("GLTF010", Info, Gltf),
            Row("GLTF011", Info, Gltf),
            Row("GLTF012", Info, Gltf),
            Row("GLTF013", Info, Gltf),
            Row("GLTF014", Error, Gltf),
            Row("GLTF015", Lost, Gltf),
            Row("GLTF016", Info, Gltf),
            Row("GLTF017", Info, Gltf),
            Row("GLTF018", Info, Gltf),
            Row("GLTF019", Info, Gltf),
            Row("GLTF020", Error, Gltf),
            Row("GLTF030", Info, Gltf),
            // GltfInterpretationCodes (diagnostics-gltf.md)
            Row("GLTF101", Info, Gltf),
            Row("GLTF102", Approximated, Gltf),
            Row("GLTF103", Approximated, Gltf),
            Row("GLTF104", Info, Gltf),
            Row("GLTF105", Info, Gltf),
            Row("GLTF106", Info, Gltf),
            Row("GLTF107", Approximated, Gltf),
            Row("GLTF108", Lost, Gltf),
            Row("GLTF109", Approximated, Gltf),
            Row("GLTF110", Approximated, Gltf),
            Row("GLTF112", Approximated, Gltf),
            Row("GLTF113", Info, Gltf),
            Row("GLTF115", Info, Gltf),
            Row("GLTF116", Approximated, Gltf),
            Row("GLTF118", Approximated, Gltf),
            Row("GLTF119", Info, Gltf),
            Row("GLTF120", Approximated, Gltf),
            Row("GLTF130", Approximated, Gltf, Review),
            Row("GLTF131", Approximated, Gltf),
            // UnityMaterialCodes (diagnostics-unity.md)
            Row("UMAT001", Error, Unity),
            Row("UMAT002", Error, Unity),
            Row("UMAT003", Error, Unity),
            Row("UMAT004", Error, Unity),
            Row("UMAT005", Info, Unity),
            Row("UMAT006", Info, Unity),
            Row("UMAT007", Info, Unity),
            Row("UMAT008", Info, Unity),
            Row("UMAT009", Info, Unity),
            Row("UMAT010", Info, Unity),
            Row("UMAT011", Info, Unity),
            Row("UMAT012", Error, Unity),
            Row("UMAT013", Info, Unity),
            // UnityInterpretationCodes (diagnostics-unity.md)
            Row("UMAT101", Info, Unity),
            Row("UMAT102", Approximated, Unity, Review),
            Row("UMAT103", Lost, Unity),
            Row("UMAT105", Info, Unity),
            Row("UMAT106", Info, Unity),
            Row("UMAT107", Info, Unity),
            Row("UMAT108", Lost, Unity),
            Row("UMAT109", Approximated, Unity),
            Row("UMAT110", Approximated, Unity),
            Row("UMAT111", Info, Unity),
            Row("UMAT112", Approximated, Unity),
            Row("UMAT113", Info, Unity),
            Row("UMAT114", Approximated, Unity),
            Row("UMAT115", Approximated, Unity),
            Row("UMAT116", Approximated, Unity),
            Row("UMAT117", Info, Unity),
            Row("UMAT118", Lost, Unity),
            Row("UMAT119", Lost, Unity),
            Row("UMAT120", Info, Unity),
            Row("UMAT121", Info, Unity),
            Row("UMAT122", Approximated, Unity, Review),
            Row("UMAT123", Approximated, Unity),
            Row("UMAT124", Info, Unity),
            Row("UMAT125", Approximated, Unity),
            Row("UMAT130", Approximated, Unity),
            Row("UMAT131", Lost, Unity),
            Row("UMAT132", Lost, Unity),
            Row("UMAT133", Info, Unity),
            // OctaneBuildCodes (diagnostics.md)
            Row("OCB001", Lost, Conversion),
            Row("OCB002", Lost, Conversion),
            Row("OCB003", Approximated, Conversion),
            Row("OCB004", Lost, Conversion),
            Row("OCB006", Info, Conversion),
            Row("OCB007", Info, Conversion),
            Row("OCB008", Info, Conversion),
            Row("OCB010", Approximated, Conversion),
            Row("OCB011", Approximated, Conversion),
            Row("OCB020", Info, Conversion),
            // OcsCodes (diagnostics-ocs.md)
            Row("OCS001", Error, Ocs),
            Row("OCS002", Error, Ocs),
            Row("OCS003", Error, Ocs),
            Row("OCS004", Error, Ocs),
            Row("OCS005", Error, Ocs),
            Row("OCS006", Error, Ocs),
            Row("OCS007", Error, Ocs),
            Row("OCS008", Lost, Ocs),
            Row("OCS009", Error, Ocs),
            Row("OCS010", Error, Ocs),
            Row("OCS020", Info, Ocs),
            Row("OCS021", Error, Ocs),
            Row("OCS022", Error, Ocs),
            Row("OCS023", Error, Ocs),
            Row("OCS024", Error, Ocs),
            Row("OCS025", Error, Ocs),
            Row("OCS026", Error, Ocs),
            Row("OCS027", Error, Ocs),
            Row("OCS028", Error, Ocs),
            Row("OCS029", Error, Ocs),
            Row("OCS030", Error, Ocs),
            Row("OCS031", Error, Ocs),
            Row("OCS032", Error, Ocs),
            Row("OCS033", Error, Ocs),
            Row("OCS034", Error, Ocs),
            Row("OCS035", Error, Ocs),
            Row("OCS036", Error, Ocs),
            Row("OCS040", Lost, Ocs),
            Row("OCS041", Lost, Ocs),
            Row("OCS042", Lost, Ocs),
            Row("OCS043", Lost, Ocs),
            Row("OCS044", Error, Ocs),
            Row("OCS045", Error, Ocs),
            // PreviewCodes (preview-and-report.md)
            Row("PRV001", Info, PreviewPage),
            Row("PRV002", Info, PreviewPage),
            // ConversionCodes (diagnostics.md)
            Row("RUN001", Error, Conversion),
            Row("RUN002", Error, Conversion),
            Row("RUN003", Error, Conversion),
            Row("RUN004", Error, Conversion),
            Row("RUN005", Info, Conversion),
            Row("APL007", Info, EditorWindow),
            // WorkflowCodes (editor-window.md)
            Row("APL001", Lost, EditorWindow),
            Row("APL002", Lost, EditorWindow),
            Row("APL003", Error, EditorWindow),
            Row("APL004", Error, EditorWindow),
            Row("APL005", Error, EditorWindow),
            Row("APL006", Error, EditorWindow),
            Row("APL008", Error, EditorWindow),
            Row("APL009", Info, EditorWindow),
            Row("APL010", Lost, EditorWindow),
            Row("APL011", Info, EditorWindow),
            Row("APL012", Lost, EditorWindow),
            Row("APL013", Info, EditorWindow),
            Row("APL014", Lost, EditorWindow),
            Row("APL015", Info, EditorWindow),
            Row("APL016", Error, EditorWindow),
            Row("APL017", Lost, EditorWindow),
            Row("APL018", Info, EditorWindow),
            Row("APL030", Error, EditorWindow),
            Row("APL031", Error, EditorWindow),
        };

        private static readonly Dictionary<string, DiagnosticRow> s_ByCode = Index(s_Rows);

        public static IReadOnlyList<DiagnosticRow> Rows => s_Rows;

        public static bool TryGet(string code, out DiagnosticRow row) => s_ByCode.TryGetValue(code, out row);

        /// <summary>The severity of <paramref name="code"/>; a code without a row is a programming error.</summary>
        public static Severity SeverityOf(string code)
            => TryGet(code, out var row) ? row.Severity : throw new ArgumentException("'" + code + "' is not a diagnostic code of the table", nameof(code));

        /// <summary>Whether a diagnostic with <paramref name="code"/> asks a person to review its material (false for an unknown code).</summary>
        public static bool AsksForReview(string code) => TryGet(code, out var row) && row.AsksForReview;

        private static DiagnosticRow Row(string code, Severity severity, string page, bool asksForReview = false)
            => new DiagnosticRow(code, severity, asksForReview, page);

        private static Dictionary<string, DiagnosticRow> Index(DiagnosticRow[] rows)
        {
            var index = new Dictionary<string, DiagnosticRow>(StringComparer.Ordinal);
            foreach (var row in rows) index.Add(row.Code, row);
            return index;
        }
    }
}

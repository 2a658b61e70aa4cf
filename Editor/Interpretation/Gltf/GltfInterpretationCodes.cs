
namespace MaterialConverter.Interpretation.Gltf
{
    /// <summary>Diagnostic codes of the glTF interpreter (Documentation~/diagnostics-gltf.md). Reader codes are GLTF0xx; these are GLTF1xx.</summary>
    internal static class GltfInterpretationCodes
    {
        /// <summary>Info: the occlusion map has no place in either Octane target; Octane traces occlusion itself.</summary>
        public const string OcclusionLost = "GLTF101";
        /// <summary>KHR_materials_unlit: shaded as an emission-only surface.</summary>
        public const string UnlitAsEmission = "GLTF102";
        /// <summary>A value lies outside the range the glTF specification allows; it was clamped into it.</summary>
        public const string OutOfRange = "GLTF103";
        /// <summary>Info: alphaMode OPAQUE ignores the base colour's alpha, which is below 1 here (§3.9.4).</summary>
        public const string AlphaIgnored = "GLTF104";
        /// <summary>Info: KHR_materials_pbrSpecularGlossiness factors were converted to metallic-roughness by Khronos's reference conversion.</summary>
        public const string SpecularGlossiness = "GLTF105";
        /// <summary>KHR_materials_volume thickness is a rasterizer's hint; Octane refracts through the real mesh.</summary>
        public const string VolumeThickness = "GLTF106";
        /// <summary>KHR_materials_iridescence became a thin film; weight or thickness-map floor could not be kept exactly.</summary>
        public const string Iridescence = "GLTF107";
        /// <summary>KHR_materials_anisotropy: the direction map (red/green) has no Octane equivalent.</summary>
        public const string AnisotropyDirection = "GLTF108";
        /// <summary>Transmission is tinted by a textured base colour and has its own texture: only one can drive the tint.</summary>
        public const string TransmissionTint = "GLTF109";
        /// <summary>A texCoord beyond the three UV sets Octane meshes carry; UV set 1 was used.</summary>
        public const string UvSetLimited = "GLTF110";
        /// <summary>KHR_materials_diffuse_transmission inside a volume became subsurface, whose radius glTF does not give.</summary>
        public const string DiffuseTransmission = "GLTF112";
        /// <summary>KHR_materials_dispersion became Octane's Abbe-number dispersion; or it has no effect without transmission.</summary>
        public const string Dispersion = "GLTF113";
        /// <summary>The material is one of the file's KHR_materials_variants.</summary>
        public const string Variant = "GLTF115";
        /// <summary>KHR_materials_ior 0 (specular-glossiness compatibility: Fresnel always 1) has no Octane equivalent.</summary>
        public const string IorZero = "GLTF116";
        /// <summary>An extension the specification forbids next to another (e.g. anything beside KHR_materials_unlit) was ignored.</summary>
        public const string ExtensionExcluded = "GLTF118";
        /// <summary>An extension or map has no effect as given (volume without transmission, an emissive map with a black factor).</summary>
        public const string NoEffect = "GLTF119";
        /// <summary>An HDR specularColorFactor asked for more F0 than Octane's IOR range gives, or sits on a transmissive surface.</summary>
        public const string SpecularAboveOne = "GLTF120";
        // GLTF130-GLTF131 were split from codes once raised at two severities (diagnostics-gltf.md, "One severity per code").
        /// <summary>Approximated: alphaMode is not OPAQUE, MASK or BLEND; it was read as OPAQUE (review).</summary>
        public const string AlphaModeUnknown = "GLTF130";
        /// <summary>Approximated: a specular-glossiness material has maps, which the conversion to metallic-roughness cannot follow per pixel.</summary>
        public const string SpecularGlossinessMaps = "GLTF131";
    }
}

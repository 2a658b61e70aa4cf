
namespace MaterialConverter.Interpretation.Fbx
{
    /// <summary>
    /// Diagnostic codes of the FBX interpreters (Documentation~/diagnostics-fbx.md). Reader codes are FBX0xx
    /// (<c>FbxCodes</c>); these are FBX1xx. A code never changes meaning.
    /// </summary>
    internal static class FbxInterpretationCodes
    {
        /// <summary>Info: which flavour rule matched the material, and why.</summary>
        public const string FlavourDetected = "FBX101";
        /// <summary>Info: which interpretation (empirical or PBR) and roughness curve turned the Phong exponent into roughness.</summary>
        public const string InterpretationChosen = "FBX102";
        /// <summary>Approximated: the Phong exponent is negative, missing or not finite; a default was used.</summary>
        public const string ExponentInvalid = "FBX103";
        /// <summary>Info: the transparency values follow one exporter's convention (Maya, 3ds Max, Blender) and disagree with another reading.</summary>
        public const string TransparencyConvention = "FBX104";
        /// <summary>Info: ReflectionFactor / ReflectionColor were not read as metalness (never trusted alone; Blender writes 1 with a black colour in its template).</summary>
        public const string ReflectionNotMetalness = "FBX105";
        /// <summary>Info: metalness read from Blender's encoding (its exporter writes metallic as ReflectionFactor).</summary>
        public const string MetallicInferred = "FBX106";
        /// <summary>Lost: a coloured ambient colour unlike the diffuse one, which the source's ambient light would show; a physically based material has no place for it.</summary>
        public const string AmbientLost = "FBX107";
        /// <summary>Info: a reflection map fakes mirror reflections; Octane traces them.</summary>
        public const string ReflectionLost = "FBX108";
        /// <summary>Approximated: a bump slot holds a tangent-space normal map (by its file name); it went to the normal pin.</summary>
        public const string NormalMapInBumpSlot = "FBX109";
        /// <summary>Lost: a layered texture feeds the slot; only its first layer is used, its blend modes are not kept.</summary>
        public const string LayeredTextureFirstLayer = "FBX110";
        /// <summary>Info: the texture names a UV set; Octane's UV set is chosen on the mesh, so the first set is assumed.</summary>
        public const string UvSetByName = "FBX111";
        /// <summary>Info: a map is connected but switched off in the material (use_*_map, *_map_on); it was not used.</summary>
        public const string MapSwitchedOff = "FBX112";
        /// <summary>Lost: a parameter of the source shader has no counterpart in the surface description; its value is named.</summary>
        public const string ParameterLost = "FBX113";
        /// <summary>Approximated: a value in physical units (luminance, Kelvin, scene-unit depths) was used without conversion.</summary>
        public const string UnitsAssumed = "FBX114";
        /// <summary>Info: the specular colour is tinted; only the Standard surface target keeps the tint.</summary>
        public const string SpecularTint = "FBX115";
        /// <summary>Approximated: the displacement scale is in scene units or absent; Octane's amount was set from it as stated.</summary>
        public const string DisplacementScaleAssumed = "FBX116";
        /// <summary>Info: a glossiness value or map was inverted into roughness (roughness = 1 - glossiness).</summary>
        public const string GlossinessInverted = "FBX117";
        /// <summary>Approximated: a specular/glossiness material was converted to the metal/rough model.</summary>
        public const string SpecGlossApproximated = "FBX118";
        /// <summary>Info: an ambient-occlusion map has no pin in the target material; Octane computes occlusion.</summary>
        public const string OcclusionLost = "FBX119";
        /// <summary>Lost: a texture is bound to a slot this flavour's interpreter does not use, or is a second map of a channel that takes one.</summary>
        public const string TextureUnused = "FBX120";
        /// <summary>Approximated: an exponent, specular or emission-weight map cannot be remapped per pixel; it was used inverted, as a weight or as is.</summary>
        public const string MapApproximated = "FBX121";
        /// <summary>Approximated: the texture's placement (scale with rotation, pivots, UV swap) cannot be expressed exactly by a 2D transform.</summary>
        public const string UvTransformApproximated = "FBX122";
        /// <summary>Info: the ShadingModel is neither lambert nor phong and no PBR rule matched; the classic properties were read.</summary>
        public const string UnknownShadingModel = "FBX123";
        /// <summary>Info: the material's image-based-lighting inputs (ShaderFX cube maps, BRDF tables) are replaced by Octane's own lighting.</summary>
        public const string LightingInputLost = "FBX124";
        /// <summary>Approximated: the source asks for an unlit (constant) material; it was shaded as an ordinary surface.</summary>
        public const string UnlitApproximated = "FBX125";
        /// <summary>Approximated: a value lies outside the range its channel accepts (an IOR below 1, a weight above 1) and was clamped.</summary>
        public const string ValueClamped = "FBX126";
        /// <summary>Info: textures on slots that repeat the flavour's own slots (3ds Max's mapM# array, the classic Phong fallback) were not used twice.</summary>
        public const string DuplicateSlotsSkipped = "FBX127";
        /// <summary>Approximated: a normal map named like a DirectX (Y-) map where the material states no convention; its green is flipped, as a guess.</summary>
        public const string NormalConventionGuessed = "FBX128";
        /// <summary>Lost: a bump slot holds a normal map (by its file name), but the material has one already; it was not used.</summary>
        public const string NormalMapInBumpSlotUnused = "FBX129";
        // FBX135-FBX141 were split from codes once raised at two or three severities (diagnostics-fbx.md, "One severity per code").
        /// <summary>Approximated: PBR was asked for, but no known PBR exporter wrote the file; the exponent went through the options' curve (review).</summary>
        public const string InterpretationAssumed = "FBX135";
        /// <summary>Error: the custom roughness curve cannot be used (too few points, not monotone); the Physical curve was used.</summary>
        public const string CustomCurveUnusable = "FBX136";
        /// <summary>Approximated: a bright, coloured specular colour over a near-black diffuse was read as a metal (review).</summary>
        public const string MetallicGuessed = "FBX137";
        /// <summary>Approximated: the transparency values would make the material invisible; the inverse convention was assumed and it was kept opaque (review).</summary>
        public const string InvisibleKeptOpaque = "FBX138";
        /// <summary>Approximated: a parameter of the source shader was converted to the nearest the surface description holds (a partial film applied fully, a coloured opacity as one value).</summary>
        public const string ParameterApproximated = "FBX139";
        /// <summary>Info: a parameter of the source shader that changes nothing here, or that Octane computes itself (a rasterizer's volume thickness); named, not converted.</summary>
        public const string ParameterNotNeeded = "FBX140";
        /// <summary>Info: an ambient colour at an exporter's default (grey, or the diffuse colour) or an ambient map: ambient light and occlusion are what a path tracer computes.</summary>
        public const string AmbientComputed = "FBX141";
    }
}

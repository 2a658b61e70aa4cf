
namespace MaterialConverter.Interpretation.Unity
{
    /// <summary>Diagnostic codes of the Unity material interpreters (Documentation~/diagnostics-unity.md). Reader codes are UMAT0xx; these are UMAT1xx.</summary>
    internal static class UnityInterpretationCodes
    {
        /// <summary>Info: an occlusion map (or mask-map green) has no place in either Octane target; Octane traces occlusion itself.</summary>
        public const string OcclusionLost = "UMAT101";
        /// <summary>The shader is not one the converter knows (a custom or Shader Graph shader): values were guessed from common names.</summary>
        public const string UnknownShader = "UMAT102";
        /// <summary>Lost: a texture of an unknown shader matched no common name; it was not used.</summary>
        public const string GuessUnused = "UMAT103";
        // UMAT104 (a smoothness scale or remap approximated) is retired: scales and remaps are written exactly with texture math nodes.
        /// <summary>Info: the specular workflow (specular colour instead of metallic) was converted to metallic-roughness exactly.</summary>
        public const string SpecularWorkflow = "UMAT105";
        /// <summary>A map's own tiling and offset are ignored by the shader, which tiles every main map by the base map's.</summary>
        public const string TilingFromMainMap = "UMAT106";
        /// <summary>A texture or value is set, but the keyword the shader needs for it is off, so Unity does not use it either.</summary>
        public const string KeywordOff = "UMAT107";
        /// <summary>Detail maps (a second, tiled albedo and normal map) have no Octane Universal or Standard surface input.</summary>
        public const string DetailLost = "UMAT108";
        /// <summary>Approximated: a parallax / height map, a view-dependent UV shift in Unity, was used as a bump map.</summary>
        public const string Parallax = "UMAT109";
        /// <summary>A blend mode other than plain alpha (premultiplied, additive, multiply) became plain opacity.</summary>
        public const string BlendMode = "UMAT110";
        /// <summary>A texture's importer colour space differs from the slot's usual one; Unity samples it as imported, and so does the graph.</summary>
        public const string ImportColorSpace = "UMAT111";
        /// <summary>A texture wraps with Mirror Once, which Octane has no border mode for.</summary>
        public const string WrapMirrorOnce = "UMAT112";
        /// <summary>Standard's [Gamma] _Metallic is linearised in Linear-space projects; a Linear project was assumed.</summary>
        public const string GammaMetallic = "UMAT113";
        /// <summary>HDRP emission is in physical units (nits) under HDRP's exposure; Octane's surface brightness is relative.</summary>
        public const string EmissionUnits = "UMAT114";
        /// <summary>Approximated: an HDRP material type (subsurface, translucent, iridescence) was approximated.</summary>
        public const string MaterialType = "UMAT115";
        /// <summary>An unlit shader: shaded as an emission-only material.</summary>
        public const string Unlit = "UMAT116";
        /// <summary>HDRP refraction became transmission: 1 - alpha, transmittance colour at absorption distance, IOR.</summary>
        public const string Refraction = "UMAT117";
        /// <summary>A UV mapping Octane's Mesh UV projection cannot reproduce (planar, triplanar, UV3).</summary>
        public const string UvMapping = "UMAT118";
        /// <summary>An object-space normal map has no Octane input (Octane's normal input is tangent space).</summary>
        public const string ObjectSpaceNormal = "UMAT119";
        /// <summary>The pipeline fixes the clear coat's roughness and IOR; the converter used the pipeline's values.</summary>
        public const string CoatFixed = "UMAT120";
        /// <summary>Which shader the material uses and how it was recognised (its name, or its GUID and file id).</summary>
        public const string ShaderIdentified = "UMAT121";
        /// <summary>A normal map named like a DirectX (Y-) map whose importer settings were not available; its green is flipped, as a guess.</summary>
        public const string NormalConventionGuessed = "UMAT122";
        // UMAT130-UMAT133 were split from codes once raised at two severities (diagnostics-unity.md, "One severity per code").
        /// <summary>Approximated: the specular workflow's conversion cannot follow a map per pixel (a specular map's F0, an albedo map scaled for a metal).</summary>
        public const string SpecularWorkflowApproximated = "UMAT130";
        /// <summary>Lost: a parallax / height map beside a normal map only shifts UVs with the view in Unity; it was not used.</summary>
        public const string ParallaxUnused = "UMAT131";
        /// <summary>Lost: a map of an HDRP material type that Octane has no input for (the anisotropy _TangentMap); it was not used.</summary>
        public const string MaterialTypeMapLost = "UMAT132";
        /// <summary>Info: a texture slot the shader does not read, left from an earlier shader; Unity does not use it either.</summary>
        public const string StaleSlot = "UMAT133";
        /// <summary>One of the switches that turn highlights or reflections off is on (or a mapped metal with both off): Octane's one specular lobe cannot follow it.</summary>
        public const string ReflectionSwitch = "UMAT123";
        /// <summary>Highlights and reflections are both off: the converted material does not reflect either.</summary>
        public const string ReflectionsOff = "UMAT124";
        /// <summary>A height map in the normal-map slot (imported with Create from Grayscale): used as a bump map, its strength by proportion.</summary>
        public const string HeightInNormalSlot = "UMAT125";
    }
}


namespace MaterialConverter.Interpretation.Mtl
{
    /// <summary>
    /// Diagnostic codes of the MTL interpreter (Documentation~/diagnostics.md). Reader codes are MTL0xx, these MTL1xx, but for
    /// MTL017-MTL022: what a value means, which the reader reported until it kept values as written (codes never change).
    /// </summary>
    public static class MtlInterpretationCodes
    {
        /// <summary>Info: a value outside the range the format documents (a colour component above 1 but Ke, Ns above 1000, illum above 10); kept.</summary>
        public const string OutOfRangeKept = "MTL017";
        /// <summary>Approximated: a fraction outside 0..1 (d, Tr, Pr, Pm...) or a negative colour component; clamped.</summary>
        public const string OutOfRangeClamped = "MTL018";
        /// <summary>Approximated: a colour with two values; the third was taken equal to the first, as one value means grey.</summary>
        public const string TwoComponentColour = "MTL019";
        /// <summary>Approximated: a CIE XYZ colour ("Kd xyz x y z") converted to linear sRGB (D65).</summary>
        public const string XyzColour = "MTL020";
        /// <summary>Lost: a spectral colour ("Kd spectral file.rfl factor"); no colour derived.</summary>
        public const string SpectralColour = "MTL021";
        /// <summary>Approximated: illum is not a whole number; rounded.</summary>
        public const string NonIntegerIllum = "MTL022";
        /// <summary>Info: which interpretation (empirical or PBR) and roughness curve were used, and why.</summary>
        public const string InterpretationChosen = "MTL101";
        /// <summary>Ns was negative, missing or not finite; a default was used.</summary>
        public const string ExponentInvalid = "MTL102";
        /// <summary>Both d and Tr are given and disagree (Tr should be 1 - d).</summary>
        public const string DissolveConflict = "MTL103";
        /// <summary>The transparency value would make the material invisible; the inverted convention was assumed.</summary>
        public const string InvertedTransparency = "MTL104";
        /// <summary>Approximated: an illum model with no Octane equivalent (0 flat colour, 10 shadow matte) was approximated.</summary>
        public const string IllumApproximated = "MTL105";
        /// <summary>Lost: a coloured ambient Ka unlike Kd, which the source's ambient light would show; a physically based material has no place for it.</summary>
        public const string AmbientLost = "MTL106";
        /// <summary>Info: reflection maps (refl) and their sharpness are replaced by Octane's ray-traced reflections.</summary>
        public const string ReflectionMapLost = "MTL107";
        /// <summary>The material was read as glass: transmission with IOR from Ni.</summary>
        public const string GlassFromIllum = "MTL108";
        /// <summary>Info: metalness read from Blender's encoding (Ka with a reflective illum model).</summary>
        public const string MetallicInferred = "MTL109";
        /// <summary>Ni cannot be an IOR for reflection (0, below 1, or exactly 1 on an opaque material); the default was kept.</summary>
        public const string IorIgnored = "MTL110";
        /// <summary>Info: a map option that changes no texel (-cc, -boost, -texres, -blendu/-blendv off) has no Octane equivalent and was ignored.</summary>
        public const string MapOptionIgnored = "MTL111";
        /// <summary>The bump slot holds a tangent-space normal map (by exporter or file name); it went to the normal pin.</summary>
        public const string NormalMapInBumpSlot = "MTL112";
        /// <summary>An exponent map (map_Ns) cannot be remapped exactly by nodes; it was approximated.</summary>
        public const string ExponentMapApproximated = "MTL113";
        /// <summary>Specular colour is tinted; the target may not keep the tint.</summary>
        public const string SpecularTint = "MTL114";
        /// <summary>Info: the transmission filter Tf is given on a material that is not glass, so it filters nothing there either; not used.</summary>
        public const string FilterWithoutGlass = "MTL115";
        /// <summary>Kd is missing; Blender's default base colour 0.8 was used.</summary>
        public const string DefaultBaseColor = "MTL116";
        /// <summary>map_Kd replaces Kd rather than multiplying it, because the exporter writes the untextured colour beside it.</summary>
        public const string DiffuseMapReplacesColor = "MTL117";
        /// <summary>Displacement has no scale in MTL; Octane's default amount was used.</summary>
        public const string DisplacementScaleAssumed = "MTL118";
        /// <summary>d -halo (view-dependent dissolve) has no Octane equivalent; plain opacity was used.</summary>
        public const string HaloIgnored = "MTL119";
        /// <summary>The decal map has nothing to lay over (no map_Kd); it was ignored.</summary>
        public const string DecalWithoutMap = "MTL120";
        /// <summary>A texture statement no rule reads (map_Ni, map_aniso, an unknown map_ slot); it is named so nothing is dropped silently.</summary>
        public const string UnusedMap = "MTL121";
        /// <summary>A map that replaces its constant was not found; the constant the file also gives was used.</summary>
        public const string MissingMapUsedConstant = "MTL122";
        /// <summary>A normal map named like a DirectX (Y-) map (MTL states no convention); its green channel is flipped, as a reported guess.</summary>
        public const string NormalConventionGuessed = "MTL123";
        /// <summary>The bump slot holds a normal map, but the material has one already (norm); it was not used.</summary>
        public const string NormalMapInBumpSlotUnused = "MTL124";
        // MTL130-MTL135 were split from codes once raised at two severities (diagnostics.md, "One severity per code").
        /// <summary>Approximated: PBR was asked for, but no known PBR exporter wrote the file; Ns went through the options' curve (review).</summary>
        public const string InterpretationAssumed = "MTL130";
        /// <summary>Error: the custom roughness curve cannot be used (too few points, not monotone); the Physical curve was used.</summary>
        public const string CustomCurveUnusable = "MTL131";
        /// <summary>Approximated: a bright, coloured Ks over a near-black Kd was read as a metal (review).</summary>
        public const string MetallicGuessed = "MTL132";
        /// <summary>Info: illum 0 or 1 turns highlights off, so Ks is not used, as in the source.</summary>
        public const string HighlightsOff = "MTL133";
        /// <summary>Info: Ka at an exporter's default (grey, or equal to Kd) or map_Ka: ambient light and occlusion are what a path tracer computes.</summary>
        public const string AmbientComputed = "MTL134";
        /// <summary>Approximated: a map option that changes the texels (-mm range, -t turbulence) has no Octane equivalent; the map was used as is.</summary>
        public const string MapOptionApproximated = "MTL135";
    }
}

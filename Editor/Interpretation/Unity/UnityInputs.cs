using System;
using System.Collections.Generic;
using System.Globalization;
using MaterialConverter.Model;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Source;
using MaterialConverter.Model.Surface;
using MaterialConverter.Readers.UnityMaterial;

namespace MaterialConverter.Interpretation.Unity
{
    /// <summary>
    /// Typed reading of one snapshot for an interpreter: values with origins, colours linearised as Unity linearises them,
    /// texture references with the importer's colour space and wrap modes and the main map's tiling, and the rules every Unity
    /// lit shader shares (smoothness to roughness, normal maps, occlusion, emission).
    /// </summary>
    internal sealed class UnityInputs
    {
        private readonly HashSet<string> m_HdrColors;
        private readonly HashSet<string> m_ReportedTiling = new HashSet<string>(StringComparer.Ordinal);
        private readonly HashSet<string> m_ReportedSpace = new HashSet<string>(StringComparer.Ordinal);

        /// <param name="mainTexture">The map whose tiling the shader applies to every main map (_MainTex, _BaseMap, _BaseColorMap).</param>
        /// <param name="hdrColors">Colour properties the shader declares [HDR]: stored linear, not gamma.</param>
        public UnityInputs(UnityMaterialSnapshot material, SurfaceDescription surface, string mainTexture, params string[] hdrColors)
        {
            Material = material;
            Surface = surface;
            MainTexture = mainTexture;
            m_HdrColors = new HashSet<string>(hdrColors, StringComparer.Ordinal);
        }

        public UnityMaterialSnapshot Material { get; }
        public SurfaceDescription Surface { get; }
        public string MainTexture { get; }
        public DiagnosticBag Diagnostics => Surface.Diagnostics;

        public UnityFloatProperty? FloatProperty(string name) => Material.Float(name);

        public float Float(string name, float fallback)
        {
            var p = Material.Float(name);
            return p == null ? fallback : (float)p.Value;
        }

        public bool Flag(string name) => Float(name, 0) != 0;

        public bool Keyword(string keyword) => Material.HasKeyword(keyword);

        public UnityColorProperty? ColorProperty(string name) => Material.Color(name);

        /// <summary>The colour as the shader receives it: RGB linear (gamma-stored ones converted), alpha as stored; null when absent.</summary>
        public float[]? Linear(string name)
        {
            var c = Material.Color(name);
            if (c == null) return null;
            var linear = c.Space == UnityColorSpace.Linear || (c.Space == UnityColorSpace.Unknown && m_HdrColors.Contains(name));
            return linear
                ? new[] { (float)c.R, (float)c.G, (float)c.B, (float)c.A }
                : new[] { GammaToLinear(c.R), GammaToLinear(c.G), GammaToLinear(c.B), (float)c.A };
        }

        /// <summary>
        /// UnityCG.cginc GammaToLinearSpaceExact (the conversion Unity applies to colour properties in Linear projects): the sRGB
        /// curve up to 1 and pow(v, 2.2) above, for HDR values stored in gamma.
        /// </summary>
        public static float GammaToLinear(double v)
        {
            if (v <= 0.04045) return (float)(v / 12.92);
            if (v < 1) return (float)Math.Pow((v + 0.055) / 1.055, 2.4);
            return (float)Math.Pow(v, 2.2);
        }

        /// <summary>The slot when a texture is assigned to it, else null.</summary>
        public UnityTextureProperty? Bound(string name)
        {
            var t = Material.Texture(name);
            return t != null && t.IsBound ? t : null;
        }

        /// <summary>A bound slot the shader only samples with <paramref name="keyword"/> on; reports the slot when the keyword is off.</summary>
        public UnityTextureProperty? Bound(string name, string keyword)
        {
            var t = Bound(name);
            if (t == null || Keyword(keyword)) return t;
            Diagnostics.Add(Severity.Info, UnityInterpretationCodes.KeywordOff, t.Location,
                name + " holds '" + Describe(t) + "' but the keyword " + keyword + " is off, so " + ShaderLabel + " does not sample it.", "not used");
            return null;
        }

        public string ShaderLabel => Surface.Flavour.Length > 0 ? Surface.Flavour : "the shader";

        /// <summary>
        /// A texture reference for a slot: the file (or the asset path when missing), the colour space Unity samples it in (the
        /// importer's sRGB flag when known, else <paramref name="usual"/>), the importer's wrap modes, and the tiling of
        /// <paramref name="tilingFrom"/> (the main map, for shaders that tile every map alike).
        /// </summary>
        public TextureReference Texture(UnityTextureProperty t, ColorSpace usual, TextureChannel channel, string? tilingFrom = null, int uvSet = 0)
        {
            var space = usual;
            // sRGB decoding never touches alpha, so a map read for its alpha is data whatever its importer says.
            if (channel != TextureChannel.Alpha && t.Srgb != null && (t.Srgb.Value ? ColorSpace.Srgb : ColorSpace.Linear) != usual)
            {
                space = t.Srgb.Value ? ColorSpace.Srgb : ColorSpace.Linear;
                if (m_ReportedSpace.Add(t.Name))
                    Diagnostics.Add(Severity.Info, UnityInterpretationCodes.ImportColorSpace, t.Location,
                    t.Name + " '" + Describe(t) + "' is imported as " + (t.Srgb.Value ? "sRGB" : "linear") + ", but holds " + (usual == ColorSpace.Srgb ? "colour" : "data") + ".",
                    "sampled as imported (gamma " + (t.Srgb.Value ? "2.2" : "1") + "), as Unity does");
            }
            var reference = new TextureReference(t.ResolvedPath ?? t.AssetPath ?? "guid " + t.Guid, space, channel)
            {
                PathAsWritten = t.AssetPath ?? "guid " + t.Guid,
                IsMissing = t.ResolvedPath == null,
                WrapU = Wrap(t, t.WrapU),
                WrapV = Wrap(t, t.WrapV),
                UvSet = uvSet,
            };
            var tiling = tilingFrom == null ? t : Material.Texture(tilingFrom) ?? t;
            reference.Transform = new UvTransform((float)tiling.ScaleU, (float)tiling.ScaleV, (float)tiling.OffsetU, (float)tiling.OffsetV, 0);
            if (tiling != t && (t.ScaleU != tiling.ScaleU || t.ScaleV != tiling.ScaleV || t.OffsetU != tiling.OffsetU || t.OffsetV != tiling.OffsetV) && m_ReportedTiling.Add(t.Name))
                Diagnostics.Add(Severity.Info, UnityInterpretationCodes.TilingFromMainMap, t.Location,
                    t.Name + " has its own tiling and offset, but " + ShaderLabel + " tiles it by " + tiling.Name + ".", "used " + tiling.Name + "'s, as Unity does");
            return reference;
        }

        private TextureWrap Wrap(UnityTextureProperty t, UnityTextureWrap? wrap)
        {
            switch (wrap)
            {
                case UnityTextureWrap.Clamp: return TextureWrap.Clamp;
                case UnityTextureWrap.Mirror: return TextureWrap.Mirror;
                case UnityTextureWrap.MirrorOnce:
                    Diagnostics.Add(Severity.Approximated, UnityInterpretationCodes.WrapMirrorOnce, t.Location,
                        t.Name + " '" + Describe(t) + "' wraps with Mirror Once (mirror once, then clamp).", "mirrored");
                    return TextureWrap.Mirror;
                default:
                    return TextureWrap.Repeat;
            }
        }

        /// <summary>
        /// colour x map (the map in the usual colour-map space), always explicit: an absent colour is the shader's default
        /// white, which Octane's defaults (albedo 0.7) do not share. The colour stays beside the map (white adds no node), so a
        /// map whose file is missing falls back to it. Colour constants are linear.
        /// </summary>
        public SurfaceInput ColorTimesMap(string colorName, float[]? color, UnityTextureProperty? map, string? tilingFrom)
        {
            var colorProperty = ColorProperty(colorName);
            var constant = color == null ? new[] { 1f, 1f, 1f } : new[] { color[0], color[1], color[2] };
            var origin = colorProperty != null ? colorName : colorName + " (shader default white)";
            if (map == null) return SurfaceInput.Color(constant[0], constant[1], constant[2], new ValueOrigin(origin, colorProperty?.Location ?? Material.Location));
            var texture = Texture(map, ColorSpace.Srgb, TextureChannel.Default, tilingFrom);
            var white = constant[0] == 1 && constant[1] == 1 && constant[2] == 1;
            return SurfaceInput.Product(constant, texture, new ValueOrigin(white ? map.Name : colorName + " x " + map.Name, map.Location));
        }

        /// <summary>
        /// roughness = 1 - smoothness. From a map's channel: smoothness = lerp(min, max, channel) (Standard and URP: min 0, max the
        /// scale; HDRP: _SmoothnessRemapMin/Max), so roughness = (1 - min) + (min - max) x channel, written exactly as an affine
        /// input (texture math nodes; the image's own invert when it is 1 - channel). A map whose file is missing leaves the value at
        /// a white texel, as Unity's "white" default texture gives.
        /// </summary>
        public SurfaceInput Roughness(UnityTextureProperty? map, TextureChannel channel, float min, float max, string scaleName, float constantSmoothness, string constantName, string? tilingFrom)
        {
            if (map == null)
            {
                var p = FloatProperty(constantName);
                return SurfaceInput.Scalar(ValueMath.Clamp01(1 - constantSmoothness), new ValueOrigin("1 - " + constantName, p?.Location ?? Material.Location));
            }
            var at = map.Location;
            var channelName = map.Name + "." + channel.ToString().Substring(0, 1).ToLowerInvariant();
            if (min == max)
                return SurfaceInput.Scalar(ValueMath.Clamp01(1 - min), new ValueOrigin("1 - " + scaleName + " " + F(min) + " (the map cannot change it)", FloatProperty(scaleName)?.Location ?? at));
            var texture = Texture(map, ColorSpace.Linear, channel, tilingFrom);
            var smoothness = min == 0 && max == 1 ? channelName
                : min == 0 ? scaleName + " " + F(max) + " x " + channelName
                : "lerp(" + F(min) + ", " + F(max) + ", " + channelName + ")";
            return SurfaceInput.Affine(1 - min, min - max, texture, new ValueOrigin("1 - " + smoothness, FloatProperty(scaleName)?.Location ?? at),
                min == 0 && max == 1 ? null : "exact: offset + scale x map with texture math nodes");
        }

        /// <summary>
        /// lerp(min, max, channel) of a mask map (HDRP's metallic remap) as an affine input: exact, and a missing map leaves max
        /// (Unity's white default texture).
        /// </summary>
        public SurfaceInput Remapped(UnityTextureProperty map, TextureChannel channel, float min, float max, string minName, string maxName, string? tilingFrom)
        {
            var texture = Texture(map, ColorSpace.Linear, channel, tilingFrom);
            var channelName = map.Name + "." + channel.ToString().Substring(0, 1).ToLowerInvariant();
            var exact = min == 0 && max == 1;
            return SurfaceInput.Affine(min, max - min, texture, new ValueOrigin(exact ? channelName : "lerp(" + minName + ", " + maxName + ", " + channelName + ")",
                FloatProperty(maxName)?.Location ?? map.Location), exact ? null : "exact: offset + scale x map with texture math nodes");
        }

        /// <summary>
        /// A tangent-space normal map: Unity's convention is OpenGL (Y+), and its importer's flipGreenChannel marks a DirectX
        /// file it flips on import; scale is the strength. A file imported with Create from Grayscale is a height map that
        /// Unity turns into normals: it becomes the surface's bump instead, and null is returned.
        /// </summary>
        public NormalMapInput? Normal(UnityTextureProperty? map, string scaleName, string? tilingFrom)
        {
            if (map == null) return null;
            if (map.ConvertToNormalMap == true)
            {
                HeightAsBump(map, scaleName, tilingFrom);
                return null;
            }
            return new NormalMapInput(Texture(map, ColorSpace.Linear, TextureChannel.Default, tilingFrom), Float(scaleName, 1),
                map.FlipGreenChannel == true ? NormalConvention.DirectX : NormalConvention.OpenGl, new ValueOrigin(map.Name, map.Location),
                map.FlipGreenChannel.HasValue);
        }

        /// <summary>
        /// Unity derives the normals from the height's slope per texel, scaled by the importer's Bumpiness (heightmapScale,
        /// default 0.25) and the material's normal scale; Octane's bump height is in metres. Bumpiness 0.25 and scale 1 are
        /// Octane's default bump height, and each scales it in proportion; the texel size Unity's slope depends on is unknown.
        /// </summary>
        private void HeightAsBump(UnityTextureProperty map, string scaleName, string? tilingFrom)
        {
            const double unityDefaultBumpiness = 0.25;
            var bumpiness = map.HeightmapScale ?? unityDefaultBumpiness;
            var scale = Float(scaleName, 1);
            var height = (float)(HeightScales.Bump * bumpiness / unityDefaultBumpiness * scale);
            Surface.Bump = new BumpInput(Texture(map, ColorSpace.Linear, TextureChannel.Default, tilingFrom), height,
                new ValueOrigin(map.Name + " (Create from Grayscale, Bumpiness " + F((float)bumpiness) + ") x " + scaleName, map.Location));
            Diagnostics.Add(Severity.Approximated, UnityInterpretationCodes.HeightInNormalSlot, map.Location,
                map.Name + " '" + Describe(map) + "' is a height map that Unity turns into normals at import (Create from Grayscale" + (map.HeightmapScale == null ? "" : ", Bumpiness " + F((float)bumpiness)) + ").",
                "used it as a bump map of height " + F(height) + " m (Octane's default bump height x Bumpiness / 0.25 x " + scaleName + " " + F(scale) + "); Unity's slope is per texel, so compare the strength in a render");
        }

        /// <summary>Occlusion maps darken ambient light only: Octane traces it, and neither target has an input for a baked one.</summary>
        public void OcclusionLost(UnityTextureProperty? map, string strengthName, string channel)
        {
            if (map == null) return;
            Diagnostics.Add(Severity.Info, UnityInterpretationCodes.OcclusionLost, map.Location,
                map.Name + " '" + Describe(map) + "' (" + channel + ", " + strengthName + " " + F(Float(strengthName, 1)) + ") darkens ambient light only. Neither Octane target "
                + "(Universal, Standard surface) has an ambient-occlusion input, and Octane traces occlusion itself.", "not used");
        }

        /// <summary>Emission colour x map; a colour brighter than 1 is split into a colour at most 1 and the strength.</summary>
        public void Emission(string colorName, UnityTextureProperty? map, string? tilingFrom, float[]? tint = null, string? tintName = null)
        {
            var color = Linear(colorName);
            if (color == null || (color[0] <= 0 && color[1] <= 0 && color[2] <= 0)) return;
            if (tint != null) color = new[] { color[0] * tint[0], color[1] * tint[1], color[2] * tint[2], color[3] };
            var peak = Math.Max(color[0], Math.Max(color[1], color[2]));
            var strength = peak > 1 ? peak : 1;
            var normalised = new[] { color[0] / strength, color[1] / strength, color[2] / strength };
            var property = ColorProperty(colorName)!;
            var name = tintName != null ? colorName + " x " + tintName : colorName;
            Surface.EmissionColor = map == null
                ? SurfaceInput.Color(normalised[0], normalised[1], normalised[2], new ValueOrigin(name, property.Location))
                : SurfaceInput.Product(normalised, Texture(map, ColorSpace.Srgb, TextureChannel.Default, tilingFrom), new ValueOrigin(name + " x " + map.Name, map.Location));
            Surface.EmissionStrength = SurfaceInput.Scalar(strength, new ValueOrigin(strength > 1 ? "peak of " + colorName + " (HDR)" : colorName, property.Location));
        }

        /// <summary>A colour input with its constant part scaled by <paramref name="factor"/> (a mapped colour keeps its map).</summary>
        public static SurfaceInput Scaled(SurfaceInput color, float factor)
        {
            var c = color.Constant ?? new[] { 1f, 1f, 1f };
            var scaled = new[] { c[0] * factor, c[c.Length > 1 ? 1 : 0] * factor, c[c.Length > 2 ? 2 : 0] * factor };
            return color.Texture != null ? SurfaceInput.Product(scaled, color.Texture, color.Origin, color.Note)
                : SurfaceInput.Color(scaled[0], scaled[1], scaled[2], color.Origin, color.Note);
        }

        public static string Describe(UnityTextureProperty t) => t.AssetPath ?? "guid " + t.Guid;

        public static string F(double v) => v.ToString("0.####", CultureInfo.InvariantCulture);
    }
}

using System;
using System.Collections.Generic;
using System.Globalization;
using System.Text.RegularExpressions;
using MaterialConverter.Model;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Source;
using MaterialConverter.Model.Surface;

namespace MaterialConverter.Interpretation.Fbx
{
    /// <summary>
    /// One FBX material seen through a flavour's property prefix ("Maya|", "3dsMax|Parameters|", or none for classic
    /// Phong): typed getters, texture lookups that remember which slots were used (so the rest can be reported), and
    /// the FBX texture rules every flavour shares (placement, UV set names, layered textures, normal maps in bump slots).
    /// </summary>
    internal sealed class FbxMaterialView
    {
        /// <summary>
        /// UV set naming of the exporters: 3ds Max "UVChannel_1" and Maya "map1" count from 1, the FBX SDK's "UVSet0" from 0,
        /// Blender names its first map "UVMap" and the next "UVMap.001".
        /// </summary>
        private static readonly Regex s_UvSetIndex = new Regex(@"^(UVChannel_|map|UVSet|UVMap\.)(\d+)$", RegexOptions.CultureInvariant | RegexOptions.IgnoreCase);

        private readonly HashSet<SourceTexture> m_Used = new HashSet<SourceTexture>();
        private readonly HashSet<SourceTexture> m_Explained = new HashSet<SourceTexture>();

        public FbxMaterialView(SourceMaterial material, SurfaceDescription surface, string prefix, FbxExporter exporter)
        {
            Material = material;
            Surface = surface;
            Prefix = prefix;
            Exporter = exporter;
        }

        public SourceMaterial Material { get; }
        public SurfaceDescription Surface { get; }
        public DiagnosticBag Diagnostics => Surface.Diagnostics;
        /// <summary>The property-name prefix of the flavour's parameters.</summary>
        public string Prefix { get; }
        public FbxExporter Exporter { get; }

        public SourceProperty? Prop(string name) => Material.Find(Prefix + name);

        /// <summary>The property when the material states it (not a template default), else null.</summary>
        public SourceProperty? Stated(string name)
        {
            var p = Prop(name);
            return p != null && !p.IsDefault ? p : null;
        }

        public float? Scalar(string name)
        {
            var p = Prop(name);
            if (p == null || !p.Value.IsNumeric || p.Value.Numbers!.Length == 0) return null;
            var v = p.Value.Numbers[0];
            return double.IsNaN(v) || double.IsInfinity(v) ? (float?)null : (float)v;
        }

        /// <summary>
        /// Where the first of these properties that exists was read, else the material itself: a diagnostic must never
        /// depend on a property a damaged file may lack.
        /// </summary>
        public SourceLocation LocationOf(params string[] names)
        {
            foreach (var name in names)
            {
                var p = Prop(name);
                if (p != null) return p.Location;
            }
            return Material.Location;
        }

        /// <summary>The first three components (a scalar is widened to grey), or null.</summary>
        public float[]? Color(string name)
        {
            var p = Prop(name);
            var n = p?.Value.Numbers;
            if (n == null || n.Length == 0) return null;
            return n.Length < 3 ? new[] { (float)n[0], (float)n[0], (float)n[0] } : new[] { (float)n[0], (float)n[1], (float)n[2] };
        }

        public bool? Flag(string name)
        {
            var v = Scalar(name);
            return v == null ? (bool?)null : v.Value != 0;
        }

        /// <summary>The texture on a slot (prefix + name, then the bare name), remembering that it was used.</summary>
        public SourceTexture? Map(string slot)
        {
            var t = Material.FindTexture(Prefix + slot);
            if (t != null) m_Used.Add(t);
            return t;
        }

        /// <summary>Whether a slot has a texture, without counting it as used.</summary>
        public bool HasMap(string slot) => Material.FindTexture(Prefix + slot) != null;

        /// <summary>
        /// The texture on <paramref name="slot"/> unless the material's switch for it (Stingray use_*_map, Physical *_map_on)
        /// is off; a switched-off map is reported and not used.
        /// </summary>
        public SourceTexture? MapIfOn(string slot, string switchName)
        {
            var t = Map(slot);
            if (t == null) return null;
            if (Flag(switchName) != false) return t;
            Diagnostics.Add(Severity.Info, FbxInterpretationCodes.MapSwitchedOff, t.Location,
                t.Slot + " '" + t.PathAsWritten + "' is connected, but " + Prefix + switchName + " is off.", "not used, as in the source application");
            return null;
        }

        /// <summary>Maps of a lobe the material leaves off (its weight is 0): named once, not used, not reported as lost.</summary>
        public void Inactive(string reason, params string[] slots)
        {
            foreach (var slot in slots)
            {
                var t = Material.FindTexture(Prefix + slot);
                if (t == null || m_Used.Contains(t)) continue;
                m_Used.Add(t);
                Diagnostics.Add(Severity.Info, FbxInterpretationCodes.MapSwitchedOff, t.Location,
                    t.Slot + " '" + t.PathAsWritten + "' is connected, but " + reason + ".", "not used");
            }
        }

        /// <summary>
        /// Textures on slots that only repeat the flavour's own (3ds Max writes each map again as mapM# and on a classic Phong
        /// fallback slot): handled without using them twice, and listed in one diagnostic.
        /// </summary>
        public void Skip(Func<string, bool> slot, string why)
        {
            var skipped = new List<string>();
            foreach (var t in Material.Textures)
            {
                if (!slot(t.Slot) || m_Used.Contains(t)) continue;
                m_Used.Add(t);
                skipped.Add(t.Slot);
            }
            if (skipped.Count > 0)
                Diagnostics.Add(Severity.Info, FbxInterpretationCodes.DuplicateSlotsSkipped, Material.Location,
                    skipped.Count + " texture binding(s) " + why + ": " + string.Join(", ", skipped) + ".", "used the flavour's own slots instead");
        }

        public ValueOrigin Origin(SourceProperty p) => new ValueOrigin(p.Name + (p.IsDefault ? " (template default)" : ""), p.Location);

        public static ValueOrigin Origin(SourceTexture t) => new ValueOrigin(t.Slot + " '" + t.PathAsWritten + "'", t.Location);

        /// <summary>A scalar property, clamped to [<paramref name="min"/>, <paramref name="max"/>], or null when absent.</summary>
        public SurfaceInput? ScalarInput(string name, float min = 0, float max = 1)
        {
            var v = Scalar(name);
            if (v == null) return null;
            var clamped = Clamp(v.Value, min, max);
            if (clamped != v.Value)
                Diagnostics.Add(Severity.Approximated, FbxInterpretationCodes.ValueClamped, Prop(name)!.Location,
                    Prefix + name + " " + Format(v.Value) + " is outside " + Format(min) + ".." + (max == float.MaxValue ? "" : Format(max)) + ".", "used " + Format(clamped));
            return SurfaceInput.Scalar(clamped, Origin(Prop(name)!));
        }

        /// <summary>A colour property (linear, as FBX stores it), or null when absent.</summary>
        public SurfaceInput? ColorInput(string name)
        {
            var c = Color(name);
            return c == null ? null : SurfaceInput.Color(c[0], c[1], c[2], Origin(Prop(name)!));
        }

        /// <summary>
        /// The value with its map: the map alone where the source lets a connected map replace the value (Maya, 3ds Max), or
        /// value x map where the source multiplies (glTF factors); the value alone without a map.
        /// </summary>
        public SurfaceInput? WithMap(SurfaceInput? value, SourceTexture? map, ColorSpace colorSpace, bool multiply, TextureChannel? channel = null)
        {
            if (map == null) return value;
            var texture = Reference(map, colorSpace, channel);
            if (multiply && value?.Constant != null && !ValueMath.IsOne(value.Constant))
                return SurfaceInput.Product(value.Constant, texture, new ValueOrigin(value.Origin.Source + " x " + map.Slot, map.Location));
            return SurfaceInput.FromTexture(texture, Origin(map));
        }

        /// <summary>
        /// A scalar channel of a PBR flavour: the property (clamped) with its map, looked up as <paramref name="map"/> and,
        /// when <paramref name="mapSwitch"/> is given, only while that switch is on.
        /// </summary>
        public SurfaceInput? ScalarChannel(string value, string? map, string? mapSwitch, bool multiply, float min = 0, float max = 1, TextureChannel? channel = null)
        {
            var texture = map == null ? null : mapSwitch != null ? MapIfOn(map, mapSwitch) : Map(map);
            return WithMap(ScalarInput(value, min, max), texture, ColorSpace.Linear, multiply, channel);
        }

        /// <summary>A colour channel of a PBR flavour, as <see cref="ScalarChannel"/>.</summary>
        public SurfaceInput? ColorChannel(string value, string? map, string? mapSwitch, bool multiply, ColorSpace colorSpace = ColorSpace.Srgb)
        {
            var texture = map == null ? null : mapSwitch != null ? MapIfOn(map, mapSwitch) : Map(map);
            return WithMap(ColorInput(value), texture, colorSpace, multiply);
        }

        /// <summary>
        /// Emission colour x a weight map: Octane's emission power is a constant, so the map multiplies the colour when the colour
        /// is a constant; with two maps the weight map is reported and dropped.
        /// </summary>
        public SurfaceInput? EmissionWithWeightMap(SurfaceInput? color, SourceTexture? weightMap)
        {
            if (weightMap == null) return color;
            if (color?.Constant != null && color.Texture == null && IsZero(color.Constant))
            {
                Diagnostics.Add(Severity.Info, FbxInterpretationCodes.MapSwitchedOff, weightMap.Location,
                    weightMap.Slot + " '" + weightMap.PathAsWritten + "' weights a black emission colour.", "no emission");
                return null;
            }
            if (color == null || color.Texture == null)
            {
                var tint = color?.Constant ?? new[] { 1f, 1f, 1f };
                return SurfaceInput.Product(tint, Reference(weightMap, ColorSpace.Linear), new ValueOrigin((color?.Origin.Source ?? "white") + " x " + weightMap.Slot, weightMap.Location));
            }
            Diagnostics.Add(Severity.Lost, FbxInterpretationCodes.TextureUnused, weightMap.Location,
                weightMap.Slot + " '" + weightMap.PathAsWritten + "' weights an emission colour that is itself a map; one image per channel is kept.", "used the colour map; the weight map is dropped");
            return color;
        }

        /// <summary>
        /// SourceTexture -> TextureReference with the FBX placement as a texture-coordinate transform, the UV set guessed from
        /// its name, and the layered-texture loss reported once per texture.
        /// </summary>
        public TextureReference Reference(SourceTexture t, ColorSpace colorSpace, TextureChannel? channel = null)
        {
            var reference = TextureReferences.From(t, colorSpace, channel);
            reference.Transform = Placement(t);
            reference.UvSet = UvSet(t);
            if (m_Explained.Add(t)) Layers(t);
            return reference;
        }

        /// <summary>
        /// FBX places a texture with T x Rp x R x Rp^-1 x Sp x S x Sp^-1 (texture to UV space; ufbx ufbxi_get_texture_transform),
        /// so a texture coordinate is the inverse applied to the UV: S^-1 R^-1 (uv - c). Our transform is scale, rotate, offset:
        /// scale 1/S, rotation -R, offset -S^-1 R^-1 c, exact when the scale is uniform or there is no rotation.
        /// </summary>
        private UvTransform Placement(SourceTexture t)
        {
            var tx = At(t.UvOffset, 0, 0);
            var ty = At(t.UvOffset, 1, 0);
            var sx = At(t.UvScale, 0, 1);
            var sy = At(t.UvScale, 1, 1);
            var angle = double.IsNaN(t.UvRotation) ? 0 : t.UvRotation;
            var rp = Pair(t, "TextureRotationPivot");
            var sp = Pair(t, "TextureScalingPivot");
            if (tx == 0 && ty == 0 && sx == 1 && sy == 1 && angle == 0) return UvTransform.Identity;
            if (sx == 0 || sy == 0)
            {
                Diagnostics.Add(Severity.Approximated, FbxInterpretationCodes.UvTransformApproximated, t.Location,
                    t.Slot + " '" + t.PathAsWritten + "' has a texture scale of 0.", "used 1 for that axis");
                if (sx == 0) sx = 1;
                if (sy == 0) sy = 1;
            }
            var cos = Math.Cos(angle);
            var sin = Math.Sin(angle);
            // c = T + Rp - R Rp + R (Sp - S Sp)
            var qx = sp[0] - sx * sp[0];
            var qy = sp[1] - sy * sp[1];
            var cx = tx + rp[0] - (cos * rp[0] - sin * rp[1]) + (cos * qx - sin * qy);
            var cy = ty + rp[1] - (sin * rp[0] + cos * rp[1]) + (sin * qx + cos * qy);
            // -S^-1 R^-1 c
            var ox = -(cos * cx + sin * cy) / sx;
            var oy = -(-sin * cx + cos * cy) / sy;
            if (angle != 0 && Math.Abs(sx - sy) > 1e-6)
                Diagnostics.Add(Severity.Approximated, FbxInterpretationCodes.UvTransformApproximated, t.Location,
                    t.Slot + " '" + t.PathAsWritten + "' is rotated and scaled unevenly; a scale-rotate-offset transform cannot reproduce FBX's rotate-after-scale placement exactly.",
                    "kept the scale, rotation and offset; the tiling may shear slightly");
            if (Option(t, "UVSwap") == "1")
                Diagnostics.Add(Severity.Approximated, FbxInterpretationCodes.UvTransformApproximated, t.Location,
                    t.Slot + " '" + t.PathAsWritten + "' swaps U and V.", "not applied");
            return new UvTransform((float)(1 / sx), (float)(1 / sy), (float)ox, (float)oy, (float)(-angle * 180 / Math.PI));
        }

        private int UvSet(SourceTexture t)
        {
            var name = Option(t, "UVSet");
            if (name == null || name.Length == 0 || name == "default" || name == "UVMap") return 0;
            var m = s_UvSetIndex.Match(name);
            var index = 0;
            if (m.Success && int.TryParse(m.Groups[2].Value, NumberStyles.None, CultureInfo.InvariantCulture, out var n))
            {
                var prefix = m.Groups[1].Value.ToLowerInvariant();
                index = Math.Max(0, prefix == "uvchannel_" || prefix == "map" ? n - 1 : n);
            }
            if (index != 0 || !m.Success)
                Diagnostics.Add(Severity.Info, FbxInterpretationCodes.UvSetByName, t.Location,
                    t.Slot + " '" + t.PathAsWritten + "' uses the UV set named '" + name + "'; FBX links UV sets by name and the mesh is not read here.",
                    m.Success ? "used UV set " + (index + 1) + " (from the name)" : "used the first UV set");
            return index;
        }

        /// <summary>FBX blend modes (FbxLayeredTexture::EBlendMode) by number, for the report.</summary>
        private static readonly string[] s_BlendModes =
        {
            "Translucent", "Additive", "Modulate", "Modulate2", "Over", "Normal", "Dissolve", "Darken", "ColorBurn", "LinearBurn",
            "DarkerColor", "Lighten", "Screen", "ColorDodge", "LinearDodge", "LighterColor", "SoftLight", "HardLight", "VividLight",
            "LinearLight", "PinLight", "HardMix", "Difference", "Exclusion", "Subtract", "Divide", "Hue", "Saturation", "Color",
            "Luminosity", "Overlay",
        };

        private void Layers(SourceTexture t)
        {
            var count = Option(t, "Layers");
            if (count == null || !int.TryParse(count, NumberStyles.None, CultureInfo.InvariantCulture, out var layers) || layers <= 1) return;
            var modes = new List<string>();
            foreach (var mode in (Option(t, "BlendModes") ?? "").Split(new[] { ' ' }, StringSplitOptions.RemoveEmptyEntries))
                modes.Add(int.TryParse(mode, NumberStyles.Integer, CultureInfo.InvariantCulture, out var m) && m >= 0 && m < s_BlendModes.Length ? s_BlendModes[m] : mode);
            Diagnostics.Add(Severity.Lost, FbxInterpretationCodes.LayeredTextureFirstLayer, t.Location,
                t.Slot + " is the layered texture '" + Option(t, "LayeredTexture") + "' with " + layers + " layers (blend modes " + string.Join(", ", modes)
                + (Option(t, "Alphas") is string alphas && alphas.Length > 0 ? "; alphas " + alphas : "") + "); Octane gets one image per slot here.",
                "used the first layer '" + t.PathAsWritten + "' alone");
        }

        /// <summary>
        /// A displacement map switched on by <paramref name="on"/> (3ds Max's Physical and OpenPBR materials): its amount is in
        /// scene units, which the file does not relate to metres, so Octane's default amount is scaled by it (reported).
        /// </summary>
        public void Displacement(string map, string on, string amountName)
        {
            var displacement = MapIfOn(map, on);
            if (displacement == null) return;
            var amount = Scalar(amountName) ?? 1f;
            Surface.Displacement = new DisplacementInput(Reference(displacement, ColorSpace.Linear), HeightScales.Displacement * amount, 0,
                new ValueOrigin(displacement.Slot + " x " + amountName, displacement.Location));
            Diagnostics.Add(Severity.Approximated, FbxInterpretationCodes.DisplacementScaleAssumed, displacement.Location,
                amountName + " " + Format(amount) + " is in scene units.", "used " + Format(HeightScales.Displacement * amount) + " m (Octane's default amount x the value), mid level 0");
        }

        /// <summary>
        /// A bump-style slot: a normal map by name (<see cref="NormalMapNames"/>) goes to the normal pin, or is not used when
        /// the material has one already (both reported); anything else is a height map for bump with <paramref name="height"/>
        /// metres per unit.
        /// </summary>
        public void BumpOrNormal(SourceTexture map, float strength, float height, string amountSource)
        {
            var marker = NormalMapNames.MarkerWord(map.PathAsWritten);
            if (marker != null)
            {
                var reason = NormalMapNames.Reason(marker);
                if (Surface.Normal != null)
                {
                    NormalMapInBumpSlot.NotUsed(Diagnostics, FbxInterpretationCodes.NormalMapInBumpSlotUnused, map, reason, Surface.Normal.Origin.Source);
                    return;
                }
                Surface.Normal = new NormalMapInput(Reference(map, ColorSpace.Linear), strength, NormalConvention.OpenGl, Origin(map));
                NormalMapInBumpSlot.Connected(Diagnostics, FbxInterpretationCodes.NormalMapInBumpSlot, map, reason, strength);
                return;
            }
            Surface.Bump = new BumpInput(Reference(map, ColorSpace.Linear), height, new ValueOrigin(map.Slot + " x " + amountSource, map.Location));
        }

        /// <summary>Reports a parameter that has no place in the surface description, when it is set away from its neutral value.</summary>
        public void Lost(string name, double neutral, string what)
        {
            var p = Prop(name);
            if (p == null || !p.Value.IsNumeric) return;
            var n = p.Value.Numbers!;
            var differs = false;
            for (var i = 0; i < Math.Min(3, n.Length); i++)
                if (Math.Abs(n[i] - neutral) > 1e-6) differs = true;
            if (!differs) return;
            Diagnostics.Add(Severity.Lost, FbxInterpretationCodes.ParameterLost, p.Location,
                p.Name + " = " + p.Value + ": " + what + ".", "not converted");
        }

        /// <summary>Every texture no rule used is named, so a map is never dropped silently.</summary>
        public void ReportUnused()
        {
            foreach (var t in Material.Textures)
            {
                if (m_Used.Contains(t)) continue;
                Diagnostics.Add(Severity.Lost, FbxInterpretationCodes.TextureUnused, t.Location,
                    "The texture '" + t.PathAsWritten + "' is bound to " + (t.Slot.Length > 0 ? t.Slot : "no property") + ", which the " + Surface.Flavour + " interpreter does not use.", "not converted");
            }
        }

        public static string? Option(SourceTexture t, string name)
        {
            for (var i = t.Options.Count - 1; i >= 0; i--)
                if (t.Options[i].Key == name) return t.Options[i].Value;
            return null;
        }

        public static float Clamp(float v, float min, float max) => float.IsNaN(v) ? min : v < min ? min : v > max ? max : v;

        public static float Mean(float[] c) => (c[0] + c[1] + c[2]) / 3f;

        public static bool IsZero(float[] c)
        {
            foreach (var v in c)
                if (v != 0f) return false;
            return true;
        }

        public static string Format(double v) => v.ToString("0.####", CultureInfo.InvariantCulture);

        public static string Format(float[] c) => Format(c[0]) + " " + Format(c[1]) + " " + Format(c[2]);

        private static double At(double[] values, int index, double fallback)
            => values != null && values.Length > index && !double.IsNaN(values[index]) && !double.IsInfinity(values[index]) ? values[index] : fallback;

        private static double[] Pair(SourceTexture t, string option)
        {
            var text = Option(t, option);
            var result = new double[] { 0, 0 };
            if (text == null) return result;
            var parts = text.Split(' ');
            for (var i = 0; i < 2 && i < parts.Length; i++)
                if (double.TryParse(parts[i], NumberStyles.Float, CultureInfo.InvariantCulture, out var v)) result[i] = v;
            return result;
        }
    }
}

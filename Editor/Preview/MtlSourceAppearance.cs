using System;
using System.IO;
using MaterialConverter.Model.Options;
using MaterialConverter.Model.Source;
using MaterialConverter.Model.Surface;

namespace MaterialConverter.Preview
{
    /// <summary>
    /// MTL materials in their own terms. Classic materials are the MTL specification's illumination models: maps multiply
    /// their constants (map_Kd x Kd, map_Ks x Ks, map_Ns x Ns, map_d x d), dissolve d (else 1 - Tr) taken literally.
    /// Materials with PBR-extension statements are drawn as Blender's Principled BSDF reads them: maps replace constants,
    /// roughness Pr (else Blender's OBJ curve from Ns), metallic Pm, sheen Ps, coat Pc / Pcr, specular 2 x mean(Ks).
    /// </summary>
    internal sealed class MtlSourceAppearance : ISourceAppearanceReader
    {
        /// <summary>Blender's importers use 0.8 when Kd is missing; so does every swatch of an MTL without one.</summary>
        private const float k_DefaultDiffuse = 0.8f;
        /// <summary>Blender's Principled BSDF defaults for what the extension has no statement for: Coat Roughness 0.03, Sheen Roughness 0.5 (Blender 4).</summary>
        private const float k_CoatRoughness = 0.03f;
        private const float k_SheenRoughness = 0.5f;
        /// <summary>The bump height a map value of 1 stands for (Octane's default bumpHeight), scaled by -bm.</summary>
        private const float k_BumpHeight = 0.001f;

        public SourceAppearance? Read(SourceMaterial source)
        {
            if (!string.Equals(source.Format, "mtl", StringComparison.OrdinalIgnoreCase)) return null;
            return IsPbr(source) ? SourceAppearance.FromPbr(Principled(source), PbrShadingModel.Principled) : SourceAppearance.FromPhong(Phong(source));
        }

        private static bool IsPbr(SourceMaterial m)
        {
            foreach (var name in new[] { "Pr", "Pm", "Ps", "Pc", "Pcr", "aniso", "anisor" })
                if (m.Find(name) != null) return true;
            foreach (var slot in new[] { "map_Pr", "map_Pm", "map_Ps", "norm" })
                if (m.FindTexture(slot) != null) return true;
            return false;
        }

        private static PhongMaterial Phong(SourceMaterial m)
        {
            var illum = m.Find("illum");
            var material = new PhongMaterial(m.Name)
            {
                Illum = illum != null && illum.Value.IsNumeric ? (int)Math.Round(illum.Value.Scalar()) : m.Find("Ks") != null ? 2 : 1,
                Diffuse = Multiplied(m, "Kd", "map_Kd", ColorSpace.Srgb, new[] { k_DefaultDiffuse, k_DefaultDiffuse, k_DefaultDiffuse }),
                Specular = Multiplied(m, "Ks", "map_Ks", ColorSpace.Srgb, new[] { 0f, 0f, 0f }),
                Exponent = Multiplied(m, "Ns", "map_Ns", ColorSpace.Linear, new[] { 0f }),
                Emission = Multiplied(m, "Ke", "map_Ke", ColorSpace.Srgb, null),
                Filter = Constant(m, "Tf"),
                OpticalDensity = Constant(m, "Ni"),
                Bump = Bump(m),
            };
            var decal = m.FindTexture("decal");
            var mapKd = m.FindTexture("map_Kd");
            if (decal != null && mapKd != null)
                material.Diffuse = SurfaceInput.Decal(Color(m.Find("Kd")) ?? new[] { k_DefaultDiffuse, k_DefaultDiffuse, k_DefaultDiffuse },
                    Reference(mapKd, ColorSpace.Srgb), Reference(decal, ColorSpace.Linear), ValueOrigin.Default);
            material.Dissolve = Dissolve(m, false);
            return material;
        }

        private static SurfaceDescription Principled(SourceMaterial m)
        {
            var s = new SurfaceDescription(m.Name) { Flavour = "MTL PBR", Interpretation = "PBR" };
            s.BaseColor = Replaced(m, "Kd", "map_Kd", ColorSpace.Srgb) ?? SurfaceInput.Color(k_DefaultDiffuse, k_DefaultDiffuse, k_DefaultDiffuse, ValueOrigin.Default);
            s.SpecularRoughness = Replaced(m, "Pr", "map_Pr", ColorSpace.Linear);
            if (s.SpecularRoughness == null)
            {
                var ns = m.Find("Ns");
                s.SpecularRoughness = SurfaceInput.Scalar(ns != null ? (float)RoughnessCurves.BlenderObj(ns.Value.Scalar()) : 0.5f, ValueOrigin.Default);
            }
            s.Metalness = Replaced(m, "Pm", "map_Pm", ColorSpace.Linear);
            var ks = Color(m.Find("Ks"));
            if (ks != null) s.SpecularWeight = SurfaceInput.Scalar(Math.Min(1f, 2f * (ks[0] + ks[1] + ks[2]) / 3f), ValueOrigin.Default);
            var ni = m.Find("Ni");
            if (ni != null && ni.Value.Scalar() > 1) s.SpecularIor = SurfaceInput.Scalar((float)ni.Value.Scalar(), ValueOrigin.Default);
            s.SheenWeight = Replaced(m, "Ps", "map_Ps", ColorSpace.Linear);
            if (s.SheenWeight != null) s.SheenRoughness = SurfaceInput.Scalar(k_SheenRoughness, ValueOrigin.Default);
            s.CoatWeight = Replaced(m, "Pc", "map_Pc", ColorSpace.Linear);
            s.CoatRoughness = Replaced(m, "Pcr", "map_Pcr", ColorSpace.Linear) ?? (s.CoatWeight != null ? SurfaceInput.Scalar(k_CoatRoughness, ValueOrigin.Default) : null);
            s.EmissionColor = Replaced(m, "Ke", "map_Ke", ColorSpace.Srgb);
            s.Opacity = Dissolve(m, true);
            var illum = m.Find("illum");
            var glass = illum != null && Array.IndexOf(new[] { 4, 6, 7, 9 }, (int)Math.Round(illum.Value.Scalar())) >= 0;
            if (glass)
            {
                var d = s.Opacity?.ScalarOr(1) ?? 1;
                s.TransmissionWeight = SurfaceInput.Scalar(d < 1 ? 1 - d : 1, ValueOrigin.Default);
                s.TransmissionColor = Constant(m, "Tf");
                s.Opacity = null;
            }
            var norm = m.FindTexture("norm");
            if (norm != null) s.Normal = new NormalMapInput(Reference(norm, ColorSpace.Linear), (float)norm.Strength, NormalConvention.OpenGl, ValueOrigin.Default);
            s.Bump = Bump(m);
            return s;
        }

        /// <summary>Constant x map, as the MTL spec combines them; the map alone when there is no constant.</summary>
        private static SurfaceInput? Multiplied(SourceMaterial m, string name, string slot, ColorSpace space, float[]? fallback)
        {
            var constant = Numbers(m.Find(name)) ?? fallback;
            var map = m.FindTexture(slot);
            if (map == null) return constant == null ? null : Input(constant);
            var texture = Reference(map, space);
            return constant == null ? SurfaceInput.FromTexture(texture, ValueOrigin.Default) : SurfaceInput.Product(constant, texture, ValueOrigin.Default);
        }

        /// <summary>The map when there is one (the PBR extension's maps replace their constants in Blender), else the constant.</summary>
        private static SurfaceInput? Replaced(SourceMaterial m, string name, string slot, ColorSpace space)
        {
            var map = m.FindTexture(slot);
            if (map != null) return SurfaceInput.FromTexture(Reference(map, space), ValueOrigin.Default);
            var constant = Numbers(m.Find(name));
            return constant == null ? null : Input(constant);
        }

        /// <summary>d, else 1 - Tr, times map_d; null when the surface is opaque.</summary>
        private static SurfaceInput? Dissolve(SourceMaterial m, bool mapReplaces)
        {
            var d = m.Find("d");
            var tr = m.Find("Tr");
            float? value = d != null && d.Value.IsNumeric ? (float)d.Value.Scalar() : tr != null && tr.Value.IsNumeric ? 1 - (float)tr.Value.Scalar() : (float?)null;
            var map = m.FindTexture("map_d");
            if (map == null) return value.HasValue && value.Value < 1 ? SurfaceInput.Scalar(Math.Max(0, value.Value), ValueOrigin.Default) : null;
            var channel = map.Channel != TextureChannel.Default ? map.Channel : AlphaChannel(map.PathAsWritten);
            var texture = SourceTextures.Reference(map, ColorSpace.Linear, channel);
            return value.HasValue && !mapReplaces ? SurfaceInput.Product(new[] { value.Value }, texture, ValueOrigin.Default) : SurfaceInput.FromTexture(texture, ValueOrigin.Default);
        }

        /// <summary>Viewers read a dissolve map's alpha where the format has one, its brightness where it does not (JPEG, BMP).</summary>
        private static TextureChannel AlphaChannel(string path)
        {
            var ext = Path.GetExtension(path).ToLowerInvariant();
            return ext == ".jpg" || ext == ".jpeg" || ext == ".bmp" ? TextureChannel.Luminance : TextureChannel.Alpha;
        }

        private static BumpInput? Bump(SourceMaterial m)
        {
            var bump = m.FindTexture("bump");
            if (bump == null) return null;
            return new BumpInput(Reference(bump, ColorSpace.Linear), (float)(k_BumpHeight * bump.Strength), ValueOrigin.Default);
        }

        /// <summary>
        /// A map as the MTL specification reads it: -imfchan "specifies the channel used to create a scalar or bump texture",
        /// so a colour map (map_Kd, map_Ks, map_Ke, all sRGB) is read whole whatever channel it names.
        /// </summary>
        private static TextureReference Reference(SourceTexture map, ColorSpace space)
            => SourceTextures.Reference(map, space, space == ColorSpace.Srgb ? TextureChannel.Default : map.Channel);

        private static SurfaceInput? Constant(SourceMaterial m, string name)
        {
            var numbers = Numbers(m.Find(name));
            return numbers == null ? null : Input(numbers);
        }

        private static SurfaceInput Input(float[] c) => c.Length >= 3 ? SurfaceInput.Color(c[0], c[1], c[2], ValueOrigin.Default) : SurfaceInput.Scalar(c[0], ValueOrigin.Default);

        private static float[]? Color(SourceProperty? p)
        {
            var n = Numbers(p);
            if (n == null) return null;
            return n.Length >= 3 ? n : new[] { n[0], n[0], n[0] };
        }

        private static float[]? Numbers(SourceProperty? p)
        {
            var n = p?.Value.Numbers;
            if (n == null || n.Length == 0) return null;
            if (n.Length < 3) return new[] { (float)n[0] };
            return new[] { (float)n[0], (float)n[1], (float)n[2] };
        }
    }
}

using System;
using MaterialConverter.Model;
using MaterialConverter.Model.Source;
using MaterialConverter.Model.Surface;

namespace MaterialConverter.Preview
{
    /// <summary>
    /// FBX materials in their own applications' terms, read straight from the properties. The application model and the
    /// exporter are decided here (<see cref="FbxSourceModels"/>, <see cref="FbxSourceExporter"/>), apart from the converter's
    /// flavour detection, and every value is read afresh, so a wrong detection or interpretation shows up as a difference.
    /// Classic Lambert / Phong are drawn as Autodesk's FBX viewers draw them (fixed-function Blinn-Phong: Diffuse x
    /// DiffuseFactor, Specular x SpecularFactor, ShininessExponent, Opacity); Blender-written Phong as Blender's importer
    /// reads it back into a Principled BSDF; the PBR shaders through <see cref="FbxPbrSourceAppearance"/>.
    /// </summary>
    internal sealed class FbxSourceAppearance : ISourceAppearanceReader
    {
        /// <summary>
        /// Autodesk Standard Surface as Arnold renders it, and the materials built on it (3ds Max Physical and PBR Material,
        /// OpenPBR): energy-preserving GGX, specular colour kept; Lambert, since diffuse roughness 0 is Lambert and the swatch
        /// draws no other; the Standard Surface defaults base 0.8, specular roughness 0.2.
        /// </summary>
        public static readonly PbrShadingModel StandardSurface = new PbrShadingModel(
            "Autodesk Standard Surface (GGX energy preserving, Lambert)", DiffuseModel.Lambert, true, true, 0.8f, 0.2f, false);

        /// <summary>
        /// Stingray PBS / Autodesk Interactive, a real-time metal-rough shader: single-scatter GGX, Lambert, a fixed dielectric F0
        /// (no specular colour), and its masked variant cuts at mask_threshold.
        /// </summary>
        public static readonly PbrShadingModel Stingray = new PbrShadingModel(
            "Stingray PBS (GGX, Lambert)", DiffuseModel.Lambert, false, false, 1f, 0.5f, true);

        /// <summary>The FBX SDK's template DiffuseColor, the value every exporter omits.</summary>
        private const float k_DefaultDiffuse = 0.8f;
        /// <summary>The FBX SDK's template SpecularColor.</summary>
        private const float k_DefaultSpecular = 0.2f;
        /// <summary>The FBX SDK's and Blender's template ShininessExponent.</summary>
        private const float k_DefaultShininess = 20;
        /// <summary>The bump height a map value of 1 stands for (Octane's default bumpHeight), scaled by BumpFactor.</summary>
        internal const float BumpHeight = 0.001f;

        public SourceAppearance? Read(SourceMaterial source)
        {
            if (!string.Equals(source.Format, "fbx", StringComparison.OrdinalIgnoreCase)) return null;
            var model = FbxSourceModels.Detect(source);
            var exporter = FbxSourceExporter.Of(source.Exporter);
            switch (model)
            {
                case FbxSourceModel.Lambert:
                case FbxSourceModel.Phong:
                    return SourceAppearance.FromPhong(Classic(source, model == FbxSourceModel.Lambert, exporter));
                case FbxSourceModel.BlenderPrincipled:
                    return SourceAppearance.FromPbr(BlenderPrincipled(source), PbrShadingModel.Principled);
                case FbxSourceModel.StingrayPbs:
                    return SourceAppearance.FromPbr(FbxPbrSourceAppearance.Stingray(source), Stingray);
                case FbxSourceModel.MaxGltf:
                    return SourceAppearance.FromPbr(FbxPbrSourceAppearance.Gltf(source), PbrShadingModel.Gltf);
                default:
                    return SourceAppearance.FromPbr(FbxPbrSourceAppearance.StandardSurfaceFamily(source, model), StandardSurface);
            }
        }

        /// <summary>
        /// FbxSurfaceLambert / FbxSurfacePhong as the FBX SDK defines and its viewers draw them. A map on a colour replaces the
        /// colour and its factor still multiplies (Maya and 3ds Max replace a connected attribute; Unity's preprocessors tint
        /// the map white x DiffuseFactor, anchors-mission.md §1.4); a map on a factor multiplies the colour. Blender Internal
        /// files (add-on before 4.12) wrote Shininess = (hardness - 1) / 5.1 and SpecularFactor = intensity / 2: undone here.
        /// </summary>
        private static PhongMaterial Classic(SourceMaterial m, bool lambert, FbxSourceExporter exporter)
        {
            var v = new FbxSourceValues(m, "");
            var phong = new PhongMaterial(m.Name)
            {
                Illum = lambert ? 1 : 2,
                ModelLabel = lambert ? "FBX Lambert" : "FBX Phong",
                Diffuse = Diffuse(v),
                Emission = Emission(v),
                Dissolve = Dissolve(v, exporter),
            };
            if (!lambert)
            {
                var intensity = exporter.IsBlenderInternal ? 2f : 1f;
                phong.Specular = Factored(v, "SpecularColor", FbxSourceValues.Grey(k_DefaultSpecular), "SpecularFactor", intensity, v.Map("SpecularColor"), ColorSpace.Srgb);
                phong.Exponent = Exponent(v, exporter.IsBlenderInternal);
            }
            var factor = v.ScalarOr("BumpFactor", 1);
            var normal = v.Map("NormalMap");
            if (normal != null) phong.Normal = new NormalMapInput(FbxSourceValues.Texture(normal, ColorSpace.Linear), factor, NormalConvention.OpenGl, ValueOrigin.Default);
            var bump = v.Map("Bump") ?? v.Map("3dsMax|maps|texmap_bump");
            if (bump != null) phong.Bump = new BumpInput(FbxSourceValues.Texture(bump, ColorSpace.Linear), BumpHeight * factor, ValueOrigin.Default);
            return phong;
        }

        /// <summary>DiffuseColor x DiffuseFactor; without DiffuseColor the legacy Diffuse vector, which already holds the product.</summary>
        private static SurfaceInput Diffuse(FbxSourceValues v)
        {
            var map = v.Map("DiffuseColor") ?? v.Map("3dsMax|maps|texmap_diffuse") ?? v.Map("Diffuse");
            if (v.Color("DiffuseColor") == null && map == null && v.Color("Diffuse") is float[] legacy) return FbxSourceValues.Constant(legacy);
            return Factored(v, "DiffuseColor", FbxSourceValues.Grey(k_DefaultDiffuse), "DiffuseFactor", 1, map, ColorSpace.Srgb);
        }

        /// <summary>EmissiveColor x EmissiveFactor, null when black and unmapped (so the swatch adds nothing).</summary>
        private static SurfaceInput? Emission(FbxSourceValues v)
        {
            var map = v.Map("EmissiveColor") ?? v.Map("Emissive");
            var color = v.ColorOr("EmissiveColor", FbxSourceValues.Grey(0));
            if (map == null && v.Map("EmissiveFactor") == null && FbxSourceValues.Max(color) <= 0) return null;
            return Factored(v, "EmissiveColor", FbxSourceValues.Grey(0), "EmissiveFactor", 1, map, ColorSpace.Srgb);
        }

        /// <summary>colour x factor x <paramref name="scale"/>, where a colour map replaces the colour and a factor map multiplies it.</summary>
        private static SurfaceInput Factored(FbxSourceValues v, string colorName, float[] fallback, string factorName, float scale, SourceTexture? colorMap, ColorSpace colorSpace)
        {
            var factor = v.ScalarOr(factorName, 1) * scale;
            if (colorMap != null) return FbxSourceValues.MapTimes(FbxSourceValues.Grey(factor), colorMap, colorSpace);
            return FbxSourceValues.Multiplied(FbxSourceValues.Scaled(v.ColorOr(colorName, fallback), factor), v.Map(factorName), ColorSpace.Linear);
        }

        /// <summary>ShininessExponent (the FBX 7 name) when the material states it, else Shininess; a map scales it.</summary>
        private static SurfaceInput Exponent(FbxSourceValues v, bool blenderInternal)
        {
            var stated = Stated(v, "ShininessExponent") ?? Stated(v, "Shininess");
            var exponent = stated ?? v.Scalar("ShininessExponent") ?? v.Scalar("Shininess") ?? k_DefaultShininess;
            if (exponent < 0) exponent = k_DefaultShininess;
            if (blenderInternal) exponent = exponent * 5.1f + 1;
            return FbxSourceValues.Multiplied(new[] { exponent }, v.Map("ShininessExponent") ?? v.Map("Shininess"), ColorSpace.Linear);
        }

        /// <summary>
        /// The exporter's own Opacity when the material states it (Maya and 3ds Max write 1 - mean(TransparentColor x
        /// TransparencyFactor), Blender its alpha); else that product, the FBX SDK's definition of transparency, which reads
        /// Maya's colour-with-factor-1 and 3ds Max's white-with-amount alike. A transparency map is white = clear (FBX SDK,
        /// Maya); 3ds Max and Blender put an opacity map there (white = opaque). Null when opaque.
        /// </summary>
        private static SurfaceInput? Dissolve(FbxSourceValues v, FbxSourceExporter exporter)
        {
            var map = v.Map("TransparencyFactor") ?? v.Map("TransparentColor") ?? v.Map("Transparent");
            if (map != null)
            {
                var texture = FbxSourceValues.Texture(map, ColorSpace.Linear, TextureChannel.Luminance);
                if (!exporter.Is3dsMax && !exporter.IsBlender) texture.Invert = !texture.Invert;
                return SurfaceInput.FromTexture(texture, ValueOrigin.Default);
            }
            var opacity = Stated(v, "Opacity")
                ?? 1 - FbxSourceValues.Mean(v.ColorOr("TransparentColor", FbxSourceValues.Grey(0))) * v.ScalarOr("TransparencyFactor", 0);
            opacity = ValueMath.Clamp01(opacity);
            return opacity < 1 ? FbxSourceValues.Constant(opacity) : null;
        }

        /// <summary>
        /// Blender's FBX importer (import_fbx.py blen_read_material, anchors-mission.md §2.1), which is how Blender shows the
        /// Principled BSDF its exporter wrote as Phong: base DiffuseColor (DiffuseFactor not applied), Principled specular
        /// 2 x SpecularFactor, roughness 1 - sqrt(Shininess) / 10, metallic ReflectionFactor, alpha 1 - TransparencyFactor
        /// (when that is 0 or 1: the stated Opacity, else 1 - TransparentColor.r), emission EmissiveColor x EmissiveFactor,
        /// NormalMap or Bump as a normal map of strength BumpFactor; every linked map replaces its value.
        /// </summary>
        private static SurfaceDescription BlenderPrincipled(SourceMaterial m)
        {
            var v = new FbxSourceValues(m, "");
            var s = new SurfaceDescription(m.Name) { Flavour = "Blender Principled BSDF", Interpretation = "PBR" };
            s.BaseColor = FbxSourceValues.Replaced(v.ColorOr("DiffuseColor", FbxSourceValues.Grey(1)), v.Map("DiffuseColor") ?? v.Map("3dsMax|maps|texmap_diffuse"), ColorSpace.Srgb);
            // Principled specular 0.5 is the IOR's own Fresnel, which is specular weight 1 here.
            var specularMap = v.Map("SpecularFactor") ?? v.Map("SpecularColor");
            var specular = new[] { Math.Max(0, 4 * v.ScalarOr("SpecularFactor", 0.25f)) };
            s.SpecularWeight = specularMap != null ? FbxSourceValues.MapTimes(new[] { 2f }, specularMap, ColorSpace.Linear) : FbxSourceValues.Constant(specular);
            var shininess = Math.Max(0, v.Scalar("Shininess") ?? v.Scalar("ShininessExponent") ?? k_DefaultShininess);
            s.SpecularRoughness = FbxSourceValues.Replaced(new[] { ValueMath.Clamp01(1 - (float)Math.Sqrt(shininess) / 10) }, v.Map("ShininessExponent"), ColorSpace.Linear);
            s.Metalness = FbxSourceValues.Replaced(new[] { v.ScalarOr("ReflectionFactor", 0) },
                v.Map("ReflectionFactor") ?? v.Map("ReflectionColor") ?? v.Map("3dsMax|maps|texmap_reflection"), ColorSpace.Linear);

            var alphaMap = v.Map("TransparentColor") ?? v.Map("TransparencyFactor");
            var alpha = 1 - v.ScalarOr("TransparencyFactor", 0);
            if (alpha == 0 || alpha == 1) alpha = Stated(v, "Opacity") ?? 1 - v.ColorOr("TransparentColor", FbxSourceValues.Grey(0))[0];
            if (alphaMap != null) s.Opacity = SurfaceInput.FromTexture(FbxSourceValues.Texture(alphaMap, ColorSpace.Linear, TextureChannel.Luminance), ValueOrigin.Default);
            else if (alpha < 1) s.Opacity = FbxSourceValues.Constant(ValueMath.Clamp01(alpha));

            var emissionMap = v.Map("EmissiveColor");
            var emission = v.ColorOr("EmissiveColor", FbxSourceValues.Grey(0));
            if (emissionMap != null || FbxSourceValues.Max(emission) > 0)
            {
                s.EmissionColor = FbxSourceValues.Replaced(emission, emissionMap, ColorSpace.Srgb);
                s.EmissionStrength = FbxSourceValues.Constant(Math.Max(0, v.ScalarOr("EmissiveFactor", 1)));
            }
            var normal = v.Map("NormalMap") ?? v.Map("Bump") ?? v.Map("3dsMax|maps|texmap_bump");
            if (normal != null) s.Normal = new NormalMapInput(FbxSourceValues.Texture(normal, ColorSpace.Linear), v.ScalarOr("BumpFactor", 1), NormalConvention.OpenGl, ValueOrigin.Default);
            return s;
        }

        /// <summary>A value the material itself states, not one filled in from the file's template.</summary>
        private static float? Stated(FbxSourceValues v, string name)
        {
            var p = v.Prop(name);
            return p != null && !p.IsDefault ? v.Scalar(name) : null;
        }
    }
}

namespace MaterialConverter.Preview
{
    /// <summary>Which application model the FBX source swatch draws a material with (<see cref="FbxSourceModels.Detect"/>).</summary>
    public enum FbxSourceModel
    {
        /// <summary>FBX SDK Lambert: diffuse, emission, transparency, bump.</summary>
        Lambert,
        /// <summary>FBX SDK Phong, and every other classic shading model.</summary>
        Phong,
        /// <summary>Blender's Principled BSDF, written as Phong by Blender's FBX add-on 4.12 and later.</summary>
        BlenderPrincipled,
        /// <summary>Maya ShaderFX / Autodesk Interactive Stingray PBS.</summary>
        StingrayPbs,
        /// <summary>Arnold aiStandardSurface or Autodesk Standard Surface from Maya (camelCase names under "Maya|").</summary>
        StandardSurfaceMaya,
        /// <summary>Arnold Standard Surface from 3ds Max (snake_case names under a "3dsMax|" group).</summary>
        StandardSurfaceMax,
        /// <summary>3ds Max Physical Material.</summary>
        MaxPhysical,
        /// <summary>3ds Max PBR Material, metal / roughness.</summary>
        MaxPbrMetalRough,
        /// <summary>3ds Max PBR Material, specular / glossiness.</summary>
        MaxPbrSpecGloss,
        /// <summary>3ds Max glTF Material.</summary>
        MaxGltf,
        /// <summary>3ds Max OpenPBR Material.</summary>
        MaxOpenPbr,
    }
}


namespace MaterialConverter.Octane.Catalogue
{
    /// <summary>
    /// NodeType ids of the nodes the converter emits, so that code says <c>OctaneNodeTypes.RgbImage</c> instead of
    /// a bare 34. Every constant has an entry in <see cref="OctaneNodeCatalogue"/> (checked by OctaneNodeCatalogueTests).
    /// </summary>
    public static class OctaneNodeTypes
    {
        // Materials
        /// <summary>Universal material (NT_MAT_UNIVERSAL).</summary>
        public const int Universal = 130;
        /// <summary>Standard surface material (NT_MAT_STANDARD_SURFACE).</summary>
        public const int StandardSurface = 277;
        /// <summary>Glossy material (NT_MAT_GLOSSY).</summary>
        public const int Glossy = 16;
        /// <summary>Diffuse material (NT_MAT_DIFFUSE).</summary>
        public const int Diffuse = 17;
        /// <summary>Specular material (NT_MAT_SPECULAR).</summary>
        public const int Specular = 18;
        /// <summary>Metallic material (NT_MAT_METAL).</summary>
        public const int Metallic = 120;
        /// <summary>Mix material (NT_MAT_MIX).</summary>
        public const int MixMaterial = 19;
        /// <summary>Null material (NT_MAT_NULL).</summary>
        public const int NullMaterial = 159;

        // Value and constant nodes (what Octane writes inline in a value pin)
        /// <summary>RGB color (NT_TEX_RGB).</summary>
        public const int RgbColor = 33;
        /// <summary>Grayscale color (NT_TEX_FLOAT).</summary>
        public const int GrayscaleColor = 31;
        /// <summary>Float value (NT_FLOAT).</summary>
        public const int FloatValue = 6;
        /// <summary>Int value (NT_INT).</summary>
        public const int IntValue = 9;
        /// <summary>Bool value (NT_BOOL).</summary>
        public const int BoolValue = 11;
        /// <summary>Enum value (NT_ENUM).</summary>
        public const int EnumValue = 57;
        /// <summary>String value (NT_STRING).</summary>
        public const int StringValue = 84;

        // Image textures
        /// <summary>RGB image (NT_TEX_IMAGE).</summary>
        public const int RgbImage = 34;
        /// <summary>Alpha image (NT_TEX_ALPHAIMAGE).</summary>
        public const int AlphaImage = 35;
        /// <summary>Grayscale image (NT_TEX_FLOATIMAGE).</summary>
        public const int GrayscaleImage = 36;
        /// <summary>Image tiles (NT_TEX_IMAGE_TILES).</summary>
        public const int ImageTiles = 131;

        // Texture operators
        /// <summary>Multiply texture (NT_TEX_MULTIPLY).</summary>
        public const int Multiply = 39;
        /// <summary>Mix texture (NT_TEX_MIX).</summary>
        public const int MixTexture = 38;
        /// <summary>Comparison (NT_TEX_COMPARE): texture3 where texture1 (op) texture2 holds, else texture4.</summary>
        public const int Comparison = 107;
        /// <summary>Add texture (NT_TEX_ADD).</summary>
        public const int Add = 106;
        /// <summary>Subtract texture (NT_TEX_SUBTRACT).</summary>
        public const int Subtract = 108;
        /// <summary>Invert texture (NT_TEX_INVERT).</summary>
        public const int Invert = 46;
        /// <summary>Clamp texture (NT_TEX_CLAMP).</summary>
        public const int Clamp = 41;
        /// <summary>Color correction (NT_TEX_COLORCORRECTION).</summary>
        public const int ColorCorrection = 51;
        /// <summary>Channel picker (NT_TEX_CHANNEL_PICK).</summary>
        public const int ChannelPicker = 171;
        /// <summary>Channel inverter (NT_TEX_CHANNEL_INVERT).</summary>
        public const int ChannelInverter = 174;
        /// <summary>Falloff map (NT_TEX_FALLOFF).</summary>
        public const int Falloff = 50;
        /// <summary>Range (NT_TEX_RANGE): maps input from [inputMin, inputMax] onto [outputMin, outputMax] (2021.1).</summary>
        public const int Range = 334;

        // Transforms and projections
        /// <summary>Transform value (NT_TRANSFORM_VALUE).</summary>
        public const int TransformValue = 67;
        /// <summary>2D transformation (NT_TRANSFORM_2D).</summary>
        public const int Transform2D = 66;
        /// <summary>3D transformation (NT_TRANSFORM_3D).</summary>
        public const int Transform3D = 27;
        /// <summary>UV tiling and offset Transform (NT_TRANSFORM_2D_FROM_UV).</summary>
        public const int UvTilingOffset = 465;
        /// <summary>Mesh UV projection (NT_PROJ_UVW).</summary>
        public const int MeshUvProjection = 78;

        // Displacement
        /// <summary>Texture displacement (NT_DISPLACEMENT).</summary>
        public const int TextureDisplacement = 80;
        /// <summary>Vertex displacement (NT_VERTEX_DISPLACEMENT).</summary>
        public const int VertexDisplacement = 97;

        // Emission
        /// <summary>Texture emission (NT_EMIS_TEXTURE).</summary>
        public const int TextureEmission = 54;
        /// <summary>Black body emission (NT_EMIS_BLACKBODY).</summary>
        public const int BlackBody = 53;

        // Media
        /// <summary>Absorption medium (NT_MED_ABSORPTION): absorption colour x density per unit length, no scattering.</summary>
        public const int Absorption = 58;

        // Colour management
        /// <summary>OCIO color space (NT_OCIO_COLOR_SPACE).</summary>
        public const int OcioColorSpace = 163;

        // Graph output linkers (30000 + PinType)
        /// <summary>Texture output linker (NT_OUT_TEXTURE).</summary>
        public const int TextureOut = 30005;
        /// <summary>Material output linker (NT_OUT_MATERIAL).</summary>
        public const int MaterialOut = 30007;
    }
}

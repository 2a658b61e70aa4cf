// Generated file, do not edit: written by Tools~/generate-catalogue.py from
// ../shared/reference/octane-nodes.json (relative to the package root; sha256 9225e2eead137faf)
// and Tools~/octane-versions.json (sha256 235a318b2fd7b98b).
// To change it, change the JSON files or the generator and run `python3 Tools~/generate-catalogue.py`.
// OctaneNodeCatalogueTests checks every entry against both files.
using System;
using System.Collections.Generic;
using MaterialConverter.Octane.Graph;

namespace MaterialConverter.Octane.Catalogue
{
    public static partial class OctaneNodeCatalogue
    {
        /// <summary>The definitions of every node type the converter can emit, in a fixed order.</summary>
        private static IEnumerable<OctaneNodeDefinition> CreateDefinitions()
        {
            return new[]
            {
                // Materials
                CreateMatUniversal(),
                CreateMatStandardSurface(),
                CreateMatGlossy(),
                CreateMatDiffuse(),
                CreateMatSpecular(),
                CreateMatMetal(),
                CreateMatMix(),
                CreateMatNull(),

                // Value and constant nodes
                CreateTexRgb(),
                CreateTexFloat(),
                CreateFloat(),
                CreateInt(),
                CreateBool(),
                CreateEnum(),
                CreateString(),

                // Image textures
                CreateTexImage(),
                CreateTexAlphaimage(),
                CreateTexFloatimage(),
                CreateTexImageTiles(),

                // Texture operators
                CreateTexMultiply(),
                CreateTexMix(),
                CreateTexAdd(),
                CreateTexSubtract(),
                CreateTexInvert(),
                CreateTexClamp(),
                CreateTexColorcorrection(),
                CreateTexChannelPick(),
                CreateTexChannelInvert(),
                CreateTexFalloff(),
                CreateTexCompare(),
                CreateTexRange(),

                // Transforms and projections
                CreateTransformValue(),
                CreateTransform2d(),
                CreateTransform3d(),
                CreateTransform2dFromUv(),
                CreateProjUvw(),

                // Displacement
                CreateDisplacement(),
                CreateVertexDisplacement(),

                // Emission
                CreateEmisTexture(),
                CreateEmisBlackbody(),

                // Media
                CreateMedAbsorption(),

                // Colour management
                CreateOcioColorSpace(),

                // Graph output linkers
                CreateOutTexture(),
                CreateOutMaterial(),
            };
        }

        /// <summary>130 Universal material (NT_MAT_UNIVERSAL).</summary>
        private static OctaneNodeDefinition CreateMatUniversal() => new OctaneNodeDefinition(
            130, "Universal material", "NT_MAT_UNIVERSAL", OctanePinType.Material,
            new[]
            {
                new OctanePinDefinition("transmission", 245, OctanePinType.Texture, OctaneValueKind.Link, minVersion: 4000007),
                new OctanePinDefinition("transmissionType", 506, OctanePinType.Enum, OctaneValueKind.Enum, defaultText: "0", enumValues: TransmissionTypeValues(), minVersion: 6000006, defaultNodeType: 57),
                new OctanePinDefinition("albedo", 409, OctanePinType.Texture, OctaneValueKind.Rgb, defaultText: "0.7 0.7 0.7", min: 0.0, max: 1.0, minVersion: 4000004, defaultNodeType: 33),
                new OctanePinDefinition("diffuseBrdf", 888, OctanePinType.Enum, OctaneValueKind.Enum, defaultText: "1", enumValues: DiffuseBrdfValues(), minVersion: 13000000, defaultNodeType: 57),
                new OctanePinDefinition("metallic", 410, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "0", minVersion: 4000004, defaultNodeType: 31),
                new OctanePinDefinition("edgeTint", 732, OctanePinType.Texture, OctaneValueKind.Rgb, defaultText: "1 1 1", min: 0.0, max: 1.0, minVersion: 11000009, defaultNodeType: 33),
                new OctanePinDefinition("specular", 222, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "1", minVersion: 4000004, defaultNodeType: 31),
                new OctanePinDefinition("brdf", 357, OctanePinType.Enum, OctaneValueKind.Enum, defaultText: "0", enumValues: BrdfValues(), minVersion: 4000004, defaultNodeType: 57),
                new OctanePinDefinition("roughness", 204, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "0.0632", min: 0.0, max: 1.0, minVersion: 4000004, defaultNodeType: 31),
                new OctanePinDefinition("anisotropy", 358, OctanePinType.Float, OctaneValueKind.Float, defaultText: "0", min: -1.0, max: 1.0, minVersion: 4000004, defaultNodeType: 6),
                new OctanePinDefinition("rotation", 203, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "0", minVersion: 4000004, defaultNodeType: 31),
                new OctanePinDefinition("spread", 501, OctanePinType.Float, OctaneValueKind.Float, defaultText: "0.5", min: 0.0, max: 1.0, minVersion: 11000007, defaultNodeType: 6),
                new OctanePinDefinition("index4", 411, OctanePinType.Float, OctaneValueKind.Float, defaultText: "1.5", min: 1.0, max: 8.0, minVersion: 4000004, defaultNodeType: 6),
                new OctanePinDefinition("indexMap", 440, OctanePinType.Texture, OctaneValueKind.Link),
                new OctanePinDefinition("metallicMode", 376, OctanePinType.Enum, OctaneValueKind.Enum, defaultText: "0", enumValues: MetallicModeValues(), minVersion: 4000004, defaultNodeType: 57),
                new OctanePinDefinition("index", 80, OctanePinType.Float, OctaneValueKind.Float2, defaultText: "0 0", min: 0.0, max: 8.0, minVersion: 4000004, defaultNodeType: 6),
                new OctanePinDefinition("index2", 374, OctanePinType.Float, OctaneValueKind.Float2, defaultText: "0 0", min: 0.0, max: 8.0, minVersion: 4000004, defaultNodeType: 6),
                new OctanePinDefinition("index3", 375, OctanePinType.Float, OctaneValueKind.Float2, defaultText: "0 0", min: 0.0, max: 8.0, minVersion: 4000004, defaultNodeType: 6),
                new OctanePinDefinition("hasCaustics", 740, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "0", minVersion: 12000000, defaultNodeType: 11),
                new OctanePinDefinition("coating", 437, OctanePinType.Texture, OctaneValueKind.Rgb, defaultText: "0 0 0", min: 0.0, max: 1.0, defaultNodeType: 33),
                new OctanePinDefinition("coatingRoughness", 438, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "0.0632", min: 0.0, max: 1.0, defaultNodeType: 31),
                new OctanePinDefinition("coatingIndex", 439, OctanePinType.Float, OctaneValueKind.Float, defaultText: "1.5", min: 1.0, max: 8.0, defaultNodeType: 6),
                new OctanePinDefinition("coatingBump", 477, OctanePinType.Texture, OctaneValueKind.Link, minVersion: 4030000),
                new OctanePinDefinition("coatingNormal", 478, OctanePinType.Texture, OctaneValueKind.Link, minVersion: 4030000),
                new OctanePinDefinition("filmwidth", 49, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "0", minVersion: 4000004, defaultNodeType: 31),
                new OctanePinDefinition("filmindex", 48, OctanePinType.Float, OctaneValueKind.Float, defaultText: "1.45", min: 1.0, max: 8.0, minVersion: 4000004, defaultNodeType: 6),
                new OctanePinDefinition("sheen", 377, OctanePinType.Texture, OctaneValueKind.Rgb, defaultText: "0 0 0", min: 0.0, max: 1.0, minVersion: 4000004, defaultNodeType: 33),
                new OctanePinDefinition("sheenRoughness", 387, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "0.2", min: 0.0, max: 1.0, minVersion: 4000004, defaultNodeType: 31),
                new OctanePinDefinition("sheenBump", 483, OctanePinType.Texture, OctaneValueKind.Link, minVersion: 4030000),
                new OctanePinDefinition("sheenNormal", 484, OctanePinType.Texture, OctaneValueKind.Link, minVersion: 4030000),
                new OctanePinDefinition("dispersion_coefficient_B", 33, OctanePinType.Float, OctaneValueKind.Float, defaultText: "0", min: 0.0, max: 100.0, defaultNodeType: 6),
                new OctanePinDefinition("dispersionMode", 1024, OctanePinType.Enum, OctaneValueKind.Enum, defaultText: "1", enumValues: DispersionModeValues(), minVersion: 13000001, defaultNodeType: 57),
                new OctanePinDefinition("medium", 110, OctanePinType.Medium, OctaneValueKind.Link),
                new OctanePinDefinition("opacity", 125, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "1", min: 0.0, max: 1.0, minVersion: 4000004, defaultNodeType: 31),
                new OctanePinDefinition("fake_shadows", 46, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "0", defaultNodeType: 11),
                new OctanePinDefinition("refractionAlpha", 146, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "0", defaultNodeType: 11),
                new OctanePinDefinition("bump", 18, OctanePinType.Texture, OctaneValueKind.Link, minVersion: 4000004),
                new OctanePinDefinition("bumpHeight", 959, OctanePinType.Float, OctaneValueKind.Float, defaultText: "0.001", minVersion: 13000000, defaultNodeType: 6),
                new OctanePinDefinition("normal", 119, OctanePinType.Texture, OctaneValueKind.Link, minVersion: 4000004),
                new OctanePinDefinition("displacement", 34, OctanePinType.Displacement, OctaneValueKind.Link, minVersion: 4000004),
                new OctanePinDefinition("smooth", 218, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "1", minVersion: 4000004, defaultNodeType: 11),
                new OctanePinDefinition("smoothShadowTerminator", 731, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "0", minVersion: 11000008, defaultNodeType: 11),
                new OctanePinDefinition("roundEdges", 467, OctanePinType.RoundEdges, OctaneValueKind.Link, minVersion: 5100001, defaultNodeType: 137),
                new OctanePinDefinition("priority", 564, OctanePinType.Int, OctaneValueKind.Int, defaultText: "0", min: -100.0, max: 100.0, minVersion: 10020900, defaultNodeType: 9),
                new OctanePinDefinition("emission", 41, OctanePinType.Emission, OctaneValueKind.Link),
                new OctanePinDefinition("matte", 102, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "0", defaultNodeType: 11),
                new OctanePinDefinition("customAov", 632, OctanePinType.Enum, OctaneValueKind.Enum, defaultText: "4096", enumValues: CustomAovValues(), minVersion: 11000002, defaultNodeType: 57),
                new OctanePinDefinition("customAovChannel", 633, OctanePinType.Enum, OctaneValueKind.Enum, defaultText: "0", enumValues: CustomAovChannelValues(), minVersion: 11000002, defaultNodeType: 57),
                new OctanePinDefinition("layer", 474, OctanePinType.MaterialLayer, OctaneValueKind.Link, minVersion: 5100002, defaultNodeType: 144),
                new OctanePinDefinition("btdf", 481, OctanePinType.Enum, OctaneValueKind.Enum, defaultText: "0", enumValues: BtdfValues(), minVersion: 5100001, endVersion: 6000006, defaultNodeType: 57),
                new OctanePinDefinition("edgesRounding", 39, OctanePinType.Float, OctaneValueKind.Float, defaultText: "0", min: 0.0, max: 100.0, minVersion: 2000000, endVersion: 5100001, defaultNodeType: 6),
                new OctanePinDefinition("thinWall", 482, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "0", minVersion: 6000002, endVersion: 6000006, defaultNodeType: 11),
            },
            new[]
            {
                new OctaneAttributeDefinition("compatibilityVersion", 438, OctaneAttributeType.Int, "14000013", minVersion: 13000000),
            });

        /// <summary>277 Standard surface material (NT_MAT_STANDARD_SURFACE).</summary>
        private static OctaneNodeDefinition CreateMatStandardSurface() => new OctaneNodeDefinition(
            277, "Standard surface material", "NT_MAT_STANDARD_SURFACE", OctanePinType.Material,
            new[]
            {
                new OctanePinDefinition("base", 762, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "0.8", defaultNodeType: 31),
                new OctanePinDefinition("baseColor", 763, OctanePinType.Texture, OctaneValueKind.Rgb, defaultText: "1 1 1", min: 0.0, max: 1.0, defaultNodeType: 33),
                new OctanePinDefinition("diffuseRoughness", 768, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "0", min: 0.0, max: 1.0, defaultNodeType: 31),
                new OctanePinDefinition("diffuseBrdf", 888, OctanePinType.Enum, OctaneValueKind.Enum, defaultText: "2", enumValues: DiffuseBrdfValues(), minVersion: 13000000, defaultNodeType: 57),
                new OctanePinDefinition("metallic", 410, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "0", defaultNodeType: 31),
                new OctanePinDefinition("specular", 222, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "1", defaultNodeType: 31),
                new OctanePinDefinition("specularColor", 772, OctanePinType.Texture, OctaneValueKind.Rgb, defaultText: "1 1 1", min: 0.0, max: 1.0, defaultNodeType: 33),
                new OctanePinDefinition("roughness", 204, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "0.2", min: 0.0, max: 1.0, defaultNodeType: 31),
                new OctanePinDefinition("ior", 951, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "1.5", min: 1.0, max: 8.0, minVersion: 12000010, defaultNodeType: 31),
                new OctanePinDefinition("anisotropyTexture", 764, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "0", min: -1.0, max: 1.0, defaultNodeType: 31),
                new OctanePinDefinition("rotation", 203, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "0", defaultNodeType: 31),
                new OctanePinDefinition("transmission", 245, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "0", defaultNodeType: 31),
                new OctanePinDefinition("transmissionColor", 776, OctanePinType.Texture, OctaneValueKind.Rgb, defaultText: "1 1 1", min: 0.0, max: 1.0, defaultNodeType: 33),
                new OctanePinDefinition("transmissionDepth", 777, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "0", defaultNodeType: 31),
                new OctanePinDefinition("scattering", 211, OctanePinType.Texture, OctaneValueKind.Rgb, defaultText: "0 0 0", min: 0.0, max: 1.0, defaultNodeType: 33),
                new OctanePinDefinition("scatteringAnisotropy", 770, OctanePinType.Float, OctaneValueKind.Float, defaultText: "0", min: -1.0, max: 1.0, defaultNodeType: 6),
                new OctanePinDefinition("dispersion_coefficient_B", 33, OctanePinType.Float, OctaneValueKind.Float, defaultText: "0", min: 0.0, max: 100.0, defaultNodeType: 6),
                new OctanePinDefinition("dispersionMode", 1024, OctanePinType.Enum, OctaneValueKind.Enum, defaultText: "1", enumValues: DispersionModeValues(), minVersion: 13000001, defaultNodeType: 57),
                new OctanePinDefinition("roughnessExtra", 769, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "0", min: -1.0, max: 1.0, defaultNodeType: 31),
                new OctanePinDefinition("priority", 564, OctanePinType.Int, OctaneValueKind.Int, defaultText: "0", min: -100.0, max: 100.0, defaultNodeType: 9),
                new OctanePinDefinition("fake_shadows", 46, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "0", minVersion: 12000001, defaultNodeType: 11),
                new OctanePinDefinition("refractionAlpha", 146, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "0", minVersion: 12000001, defaultNodeType: 11),
                new OctanePinDefinition("hasCaustics", 740, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "0", defaultNodeType: 11),
                new OctanePinDefinition("subsurface", 773, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "0", defaultNodeType: 31),
                new OctanePinDefinition("subsurfaceColor", 775, OctanePinType.Texture, OctaneValueKind.Rgb, defaultText: "1 1 1", min: 0.0, max: 1.0, defaultNodeType: 33),
                new OctanePinDefinition("radius", 142, OctanePinType.Texture, OctaneValueKind.Rgb, defaultText: "1 1 1", min: 0.0, max: 1.0, defaultNodeType: 33),
                new OctanePinDefinition("scale", 209, OctanePinType.Float, OctaneValueKind.Float, defaultText: "1", min: 0.0, max: 1000.0, defaultNodeType: 6),
                new OctanePinDefinition("subsurfaceAnisotropy", 774, OctanePinType.Float, OctaneValueKind.Float, defaultText: "0", min: -1.0, max: 1.0, defaultNodeType: 6),
                new OctanePinDefinition("medium", 110, OctanePinType.Medium, OctaneValueKind.Link, minVersion: 13000001),
                new OctanePinDefinition("coating", 437, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "0", defaultNodeType: 31),
                new OctanePinDefinition("coatingColor", 766, OctanePinType.Texture, OctaneValueKind.Rgb, defaultText: "1 1 1", min: 0.0, max: 1.0, defaultNodeType: 33),
                new OctanePinDefinition("coatingRoughness", 438, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "0.1", min: 0.0, max: 1.0, defaultNodeType: 31),
                new OctanePinDefinition("coatingIor", 952, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "1.5", min: 1.0, max: 8.0, minVersion: 12000010, defaultNodeType: 31),
                new OctanePinDefinition("coatingAnisotropy", 765, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "0", min: -1.0, max: 1.0, defaultNodeType: 31),
                new OctanePinDefinition("coatingRotation", 767, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "0", defaultNodeType: 31),
                new OctanePinDefinition("coatingBump", 477, OctanePinType.Texture, OctaneValueKind.Link),
                new OctanePinDefinition("coatingNormal", 478, OctanePinType.Texture, OctaneValueKind.Link),
                new OctanePinDefinition("sheen", 377, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "0", defaultNodeType: 31),
                new OctanePinDefinition("sheenColor", 771, OctanePinType.Texture, OctaneValueKind.Rgb, defaultText: "1 1 1", min: 0.0, max: 1.0, defaultNodeType: 33),
                new OctanePinDefinition("sheenRoughness", 387, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "0.3", min: 0.0, max: 1.0, defaultNodeType: 31),
                new OctanePinDefinition("emissionWeight", 751, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "0", min: 0.0, minVersion: 12000004, defaultNodeType: 31),
                new OctanePinDefinition("emissionColor", 748, OctanePinType.Texture, OctaneValueKind.Rgb, defaultText: "1 1 1", min: 0.0, max: 1.0, defaultNodeType: 33),
                new OctanePinDefinition("emission", 41, OctanePinType.Emission, OctaneValueKind.Link),
                new OctanePinDefinition("filmwidth", 49, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "0", min: 0.0, max: 2000.0, defaultNodeType: 31),
                new OctanePinDefinition("filmIor", 953, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "1.45", min: 1.0, max: 8.0, minVersion: 12000010, defaultNodeType: 31),
                new OctanePinDefinition("thinWall", 482, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "0", defaultNodeType: 11),
                new OctanePinDefinition("bump", 18, OctanePinType.Texture, OctaneValueKind.Link),
                new OctanePinDefinition("bumpHeight", 959, OctanePinType.Float, OctaneValueKind.Float, defaultText: "0.001", minVersion: 13000000, defaultNodeType: 6),
                new OctanePinDefinition("normal", 119, OctanePinType.Texture, OctaneValueKind.Link),
                new OctanePinDefinition("displacement", 34, OctanePinType.Displacement, OctaneValueKind.Link),
                new OctanePinDefinition("smooth", 218, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "1", defaultNodeType: 11),
                new OctanePinDefinition("smoothShadowTerminator", 731, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "0", defaultNodeType: 11),
                new OctanePinDefinition("roundEdges", 467, OctanePinType.RoundEdges, OctaneValueKind.Link, defaultNodeType: 137),
                new OctanePinDefinition("opacity", 125, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "1", min: 0.0, max: 1.0, defaultNodeType: 31),
                new OctanePinDefinition("layer", 474, OctanePinType.MaterialLayer, OctaneValueKind.Link, defaultNodeType: 144),
                new OctanePinDefinition("indexMap", 440, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "1.5", min: 1.0, max: 8.0, minVersion: 12000000, endVersion: 12000010, defaultNodeType: 31),
                new OctanePinDefinition("coatingIndex", 439, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "1.5", min: 1.0, max: 8.0, minVersion: 12000000, endVersion: 12000010, defaultNodeType: 31),
                new OctanePinDefinition("filmindex", 48, OctanePinType.Float, OctaneValueKind.Float, defaultText: "1.45", min: 1.0, max: 8.0, minVersion: 12000000, endVersion: 12000010, defaultNodeType: 6),
            },
            new[]
            {
                new OctaneAttributeDefinition("compatibilityVersion", 438, OctaneAttributeType.Int, "14000013", minVersion: 13000000),
            }, minVersion: 12000000);

        /// <summary>16 Glossy material (NT_MAT_GLOSSY).</summary>
        private static OctaneNodeDefinition CreateMatGlossy() => new OctaneNodeDefinition(
            16, "Glossy material", "NT_MAT_GLOSSY", OctanePinType.Material,
            new[]
            {
                new OctanePinDefinition("diffuse", 30, OctanePinType.Texture, OctaneValueKind.Rgb, defaultText: "0.7 0.7 0.7", min: 0.0, max: 1.0, defaultNodeType: 33),
                new OctanePinDefinition("specular", 222, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "1", defaultNodeType: 31),
                new OctanePinDefinition("diffuseBrdf", 888, OctanePinType.Enum, OctaneValueKind.Enum, defaultText: "1", enumValues: DiffuseBrdfValues(), minVersion: 13000000, defaultNodeType: 57),
                new OctanePinDefinition("brdf", 357, OctanePinType.Enum, OctaneValueKind.Enum, defaultText: "0", enumValues: BrdfValues2(), minVersion: 3080000, defaultNodeType: 57),
                new OctanePinDefinition("roughness", 204, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "0.0632", min: 0.0, max: 1.0, defaultNodeType: 31),
                new OctanePinDefinition("anisotropy", 358, OctanePinType.Float, OctaneValueKind.Float, defaultText: "0", min: -1.0, max: 1.0, minVersion: 3080000, defaultNodeType: 6),
                new OctanePinDefinition("rotation", 203, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "0", minVersion: 3080000, defaultNodeType: 31),
                new OctanePinDefinition("spread", 501, OctanePinType.Float, OctaneValueKind.Float, defaultText: "0.5", min: 0.0, max: 1.0, minVersion: 11000007, defaultNodeType: 6),
                new OctanePinDefinition("filmwidth", 49, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "0", defaultNodeType: 31),
                new OctanePinDefinition("filmindex", 48, OctanePinType.Float, OctaneValueKind.Float, defaultText: "1.45", min: 1.0, max: 8.0, defaultNodeType: 6),
                new OctanePinDefinition("sheen", 377, OctanePinType.Texture, OctaneValueKind.Rgb, defaultText: "0 0 0", min: 0.0, max: 1.0, minVersion: 3080008, defaultNodeType: 33),
                new OctanePinDefinition("sheenRoughness", 387, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "0.2", min: 0.0, max: 1.0, minVersion: 3080013, defaultNodeType: 31),
                new OctanePinDefinition("index", 80, OctanePinType.Float, OctaneValueKind.Float, defaultText: "1.5", min: 1.0, max: 8.0, defaultNodeType: 6),
                new OctanePinDefinition("hasCaustics", 740, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "0", minVersion: 12000000, defaultNodeType: 11),
                new OctanePinDefinition("opacity", 125, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "1", min: 0.0, max: 1.0, defaultNodeType: 31),
                new OctanePinDefinition("bump", 18, OctanePinType.Texture, OctaneValueKind.Link),
                new OctanePinDefinition("bumpHeight", 959, OctanePinType.Float, OctaneValueKind.Float, defaultText: "0.001", minVersion: 13000000, defaultNodeType: 6),
                new OctanePinDefinition("normal", 119, OctanePinType.Texture, OctaneValueKind.Link),
                new OctanePinDefinition("displacement", 34, OctanePinType.Displacement, OctaneValueKind.Link, minVersion: 2000000),
                new OctanePinDefinition("smooth", 218, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "1", defaultNodeType: 11),
                new OctanePinDefinition("smoothShadowTerminator", 731, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "0", minVersion: 11000008, defaultNodeType: 11),
                new OctanePinDefinition("roundEdges", 467, OctanePinType.RoundEdges, OctaneValueKind.Link, minVersion: 5100001, defaultNodeType: 137),
                new OctanePinDefinition("priority", 564, OctanePinType.Int, OctaneValueKind.Int, defaultText: "0", min: -100.0, max: 100.0, minVersion: 10020900, defaultNodeType: 9),
                new OctanePinDefinition("customAov", 632, OctanePinType.Enum, OctaneValueKind.Enum, defaultText: "4096", enumValues: CustomAovValues(), minVersion: 11000002, defaultNodeType: 57),
                new OctanePinDefinition("customAovChannel", 633, OctanePinType.Enum, OctaneValueKind.Enum, defaultText: "0", enumValues: CustomAovChannelValues(), minVersion: 11000002, defaultNodeType: 57),
                new OctanePinDefinition("layer", 474, OctanePinType.MaterialLayer, OctaneValueKind.Link, minVersion: 5100002, defaultNodeType: 144),
                new OctanePinDefinition("edgesRounding", 39, OctanePinType.Float, OctaneValueKind.Float, defaultText: "0", min: 0.0, max: 100.0, minVersion: 2000000, endVersion: 5100001, defaultNodeType: 6),
            },
            new[]
            {
                new OctaneAttributeDefinition("compatibilityVersion", 438, OctaneAttributeType.Int, "14000013", minVersion: 13000000),
            });

        /// <summary>17 Diffuse material (NT_MAT_DIFFUSE).</summary>
        private static OctaneNodeDefinition CreateMatDiffuse() => new OctaneNodeDefinition(
            17, "Diffuse material", "NT_MAT_DIFFUSE", OctanePinType.Material,
            new[]
            {
                new OctanePinDefinition("diffuse", 30, OctanePinType.Texture, OctaneValueKind.Rgb, defaultText: "0.7 0.7 0.7", min: 0.0, max: 1.0, defaultNodeType: 33),
                new OctanePinDefinition("transmission", 245, OctanePinType.Texture, OctaneValueKind.Link),
                new OctanePinDefinition("diffuseBrdf", 888, OctanePinType.Enum, OctaneValueKind.Enum, defaultText: "0", enumValues: DiffuseBrdfValues(), minVersion: 13000000, defaultNodeType: 57),
                new OctanePinDefinition("roughness", 204, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "0", min: 0.0, max: 1.0, minVersion: 2140000, defaultNodeType: 31),
                new OctanePinDefinition("medium", 110, OctanePinType.Medium, OctaneValueKind.Link),
                new OctanePinDefinition("opacity", 125, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "1", min: 0.0, max: 1.0, defaultNodeType: 31),
                new OctanePinDefinition("bump", 18, OctanePinType.Texture, OctaneValueKind.Link),
                new OctanePinDefinition("bumpHeight", 959, OctanePinType.Float, OctaneValueKind.Float, defaultText: "0.001", minVersion: 13000000, defaultNodeType: 6),
                new OctanePinDefinition("normal", 119, OctanePinType.Texture, OctaneValueKind.Link),
                new OctanePinDefinition("displacement", 34, OctanePinType.Displacement, OctaneValueKind.Link, minVersion: 2000000),
                new OctanePinDefinition("smooth", 218, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "1", defaultNodeType: 11),
                new OctanePinDefinition("smoothShadowTerminator", 731, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "0", minVersion: 11000008, defaultNodeType: 11),
                new OctanePinDefinition("roundEdges", 467, OctanePinType.RoundEdges, OctaneValueKind.Link, minVersion: 5100001, defaultNodeType: 137),
                new OctanePinDefinition("priority", 564, OctanePinType.Int, OctaneValueKind.Int, defaultText: "0", min: -100.0, max: 100.0, minVersion: 10020900, defaultNodeType: 9),
                new OctanePinDefinition("emission", 41, OctanePinType.Emission, OctaneValueKind.Link),
                new OctanePinDefinition("matte", 102, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "0", defaultNodeType: 11),
                new OctanePinDefinition("customAov", 632, OctanePinType.Enum, OctaneValueKind.Enum, defaultText: "4096", enumValues: CustomAovValues(), minVersion: 11000002, defaultNodeType: 57),
                new OctanePinDefinition("customAovChannel", 633, OctanePinType.Enum, OctaneValueKind.Enum, defaultText: "0", enumValues: CustomAovChannelValues(), minVersion: 11000002, defaultNodeType: 57),
                new OctanePinDefinition("layer", 474, OctanePinType.MaterialLayer, OctaneValueKind.Link, minVersion: 5100002, defaultNodeType: 144),
                new OctanePinDefinition("edgesRounding", 39, OctanePinType.Float, OctaneValueKind.Float, defaultText: "0", min: 0.0, max: 100.0, minVersion: 2000000, endVersion: 5100001, defaultNodeType: 6),
            },
            new[]
            {
                new OctaneAttributeDefinition("compatibilityVersion", 438, OctaneAttributeType.Int, "14000013"),
            });

        /// <summary>18 Specular material (NT_MAT_SPECULAR).</summary>
        private static OctaneNodeDefinition CreateMatSpecular() => new OctaneNodeDefinition(
            18, "Specular material", "NT_MAT_SPECULAR", OctanePinType.Material,
            new[]
            {
                new OctanePinDefinition("reflection", 145, OctanePinType.Texture, OctaneValueKind.Rgb, defaultText: "1 1 1", min: 0.0, max: 1.0, defaultNodeType: 33),
                new OctanePinDefinition("transmission", 245, OctanePinType.Texture, OctaneValueKind.Rgb, defaultText: "1 1 1", min: 0.0, max: 1.0, defaultNodeType: 33),
                new OctanePinDefinition("brdf", 357, OctanePinType.Enum, OctaneValueKind.Enum, defaultText: "0", enumValues: BrdfValues(), minVersion: 3080000, defaultNodeType: 57),
                new OctanePinDefinition("roughness", 204, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "0", min: 0.0, max: 1.0, defaultNodeType: 31),
                new OctanePinDefinition("anisotropy", 358, OctanePinType.Float, OctaneValueKind.Float, defaultText: "0", min: -1.0, max: 1.0, minVersion: 3080000, defaultNodeType: 6),
                new OctanePinDefinition("rotation", 203, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "0", minVersion: 3080000, defaultNodeType: 31),
                new OctanePinDefinition("spread", 501, OctanePinType.Float, OctaneValueKind.Float, defaultText: "0.5", min: 0.0, max: 1.0, minVersion: 11000007, defaultNodeType: 6),
                new OctanePinDefinition("index", 80, OctanePinType.Float, OctaneValueKind.Float, defaultText: "1.5", min: 0.1, max: 8.0, defaultNodeType: 6),
                new OctanePinDefinition("hasCaustics", 740, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "0", minVersion: 12000000, defaultNodeType: 11),
                new OctanePinDefinition("filmwidth", 49, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "0", defaultNodeType: 31),
                new OctanePinDefinition("filmindex", 48, OctanePinType.Float, OctaneValueKind.Float, defaultText: "1.45", min: 1.0, max: 8.0, defaultNodeType: 6),
                new OctanePinDefinition("dispersion_coefficient_B", 33, OctanePinType.Float, OctaneValueKind.Float, defaultText: "0", min: 0.0, max: 100.0, defaultNodeType: 6),
                new OctanePinDefinition("dispersionMode", 1024, OctanePinType.Enum, OctaneValueKind.Enum, defaultText: "1", enumValues: DispersionModeValues2(), minVersion: 13000001, defaultNodeType: 57),
                new OctanePinDefinition("medium", 110, OctanePinType.Medium, OctaneValueKind.Link),
                new OctanePinDefinition("opacity", 125, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "1", min: 0.0, max: 1.0, defaultNodeType: 31),
                new OctanePinDefinition("fake_shadows", 46, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "0", defaultNodeType: 11),
                new OctanePinDefinition("refractionAlpha", 146, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "0", minVersion: 2200000, defaultNodeType: 11),
                new OctanePinDefinition("thinWall", 482, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "0", minVersion: 6000002, defaultNodeType: 11),
                new OctanePinDefinition("bump", 18, OctanePinType.Texture, OctaneValueKind.Link),
                new OctanePinDefinition("bumpHeight", 959, OctanePinType.Float, OctaneValueKind.Float, defaultText: "0.001", minVersion: 13000000, defaultNodeType: 6),
                new OctanePinDefinition("normal", 119, OctanePinType.Texture, OctaneValueKind.Link),
                new OctanePinDefinition("displacement", 34, OctanePinType.Displacement, OctaneValueKind.Link, minVersion: 2000000),
                new OctanePinDefinition("smooth", 218, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "1", defaultNodeType: 11),
                new OctanePinDefinition("smoothShadowTerminator", 731, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "0", minVersion: 11000008, defaultNodeType: 11),
                new OctanePinDefinition("roundEdges", 467, OctanePinType.RoundEdges, OctaneValueKind.Link, minVersion: 5100001, defaultNodeType: 137),
                new OctanePinDefinition("priority", 564, OctanePinType.Int, OctaneValueKind.Int, defaultText: "0", min: -100.0, max: 100.0, minVersion: 10020900, defaultNodeType: 9),
                new OctanePinDefinition("customAov", 632, OctanePinType.Enum, OctaneValueKind.Enum, defaultText: "4096", enumValues: CustomAovValues(), minVersion: 11000002, defaultNodeType: 57),
                new OctanePinDefinition("customAovChannel", 633, OctanePinType.Enum, OctaneValueKind.Enum, defaultText: "0", enumValues: CustomAovChannelValues(), minVersion: 11000002, defaultNodeType: 57),
                new OctanePinDefinition("layer", 474, OctanePinType.MaterialLayer, OctaneValueKind.Link, minVersion: 5100002, defaultNodeType: 144),
                new OctanePinDefinition("edgesRounding", 39, OctanePinType.Float, OctaneValueKind.Float, defaultText: "0", min: 0.0, max: 100.0, minVersion: 2000000, endVersion: 5100001, defaultNodeType: 6),
            },
            new[]
            {
                new OctaneAttributeDefinition("compatibilityVersion", 438, OctaneAttributeType.Int, "14000013"),
            });

        /// <summary>120 Metallic material (NT_MAT_METAL).</summary>
        private static OctaneNodeDefinition CreateMatMetal() => new OctaneNodeDefinition(
            120, "Metallic material", "NT_MAT_METAL", OctanePinType.Material,
            new[]
            {
                new OctanePinDefinition("diffuse", 30, OctanePinType.Texture, OctaneValueKind.Link),
                new OctanePinDefinition("specular", 222, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "1", defaultNodeType: 31),
                new OctanePinDefinition("edgeTint", 732, OctanePinType.Texture, OctaneValueKind.Rgb, defaultText: "1 1 1", min: 0.0, max: 1.0, minVersion: 11000009, defaultNodeType: 33),
                new OctanePinDefinition("specularMap", 363, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "1", defaultNodeType: 31),
                new OctanePinDefinition("brdf", 357, OctanePinType.Enum, OctaneValueKind.Enum, defaultText: "0", enumValues: BrdfValues2(), minVersion: 3080000, defaultNodeType: 57),
                new OctanePinDefinition("roughness", 204, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "0.0632", min: 0.0, max: 1.0, defaultNodeType: 31),
                new OctanePinDefinition("anisotropy", 358, OctanePinType.Float, OctaneValueKind.Float, defaultText: "0", min: -1.0, max: 1.0, minVersion: 3080000, defaultNodeType: 6),
                new OctanePinDefinition("rotation", 203, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "0", minVersion: 3080000, defaultNodeType: 31),
                new OctanePinDefinition("spread", 501, OctanePinType.Float, OctaneValueKind.Float, defaultText: "0.5", min: 0.0, max: 1.0, minVersion: 11000007, defaultNodeType: 6),
                new OctanePinDefinition("metallicMode", 376, OctanePinType.Enum, OctaneValueKind.Enum, defaultText: "0", enumValues: MetallicModeValues(), minVersion: 3080000, defaultNodeType: 57),
                new OctanePinDefinition("index", 80, OctanePinType.Float, OctaneValueKind.Float2, defaultText: "0 0", min: 0.0, max: 8.0, defaultNodeType: 6),
                new OctanePinDefinition("index2", 374, OctanePinType.Float, OctaneValueKind.Float2, defaultText: "0 0", min: 0.0, max: 8.0, defaultNodeType: 6),
                new OctanePinDefinition("index3", 375, OctanePinType.Float, OctaneValueKind.Float2, defaultText: "0 0", min: 0.0, max: 8.0, defaultNodeType: 6),
                new OctanePinDefinition("hasCaustics", 740, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "0", minVersion: 12000000, defaultNodeType: 11),
                new OctanePinDefinition("sheen", 377, OctanePinType.Texture, OctaneValueKind.Rgb, defaultText: "0 0 0", min: 0.0, max: 1.0, minVersion: 3080008, defaultNodeType: 33),
                new OctanePinDefinition("sheenRoughness", 387, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "0.2", min: 0.0, max: 1.0, minVersion: 3080013, defaultNodeType: 31),
                new OctanePinDefinition("filmwidth", 49, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "0", defaultNodeType: 31),
                new OctanePinDefinition("filmindex", 48, OctanePinType.Float, OctaneValueKind.Float, defaultText: "1.45", min: 1.0, max: 8.0, defaultNodeType: 6),
                new OctanePinDefinition("opacity", 125, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "1", min: 0.0, max: 1.0, defaultNodeType: 31),
                new OctanePinDefinition("bump", 18, OctanePinType.Texture, OctaneValueKind.Link),
                new OctanePinDefinition("bumpHeight", 959, OctanePinType.Float, OctaneValueKind.Float, defaultText: "0.001", minVersion: 13000000, defaultNodeType: 6),
                new OctanePinDefinition("normal", 119, OctanePinType.Texture, OctaneValueKind.Link),
                new OctanePinDefinition("displacement", 34, OctanePinType.Displacement, OctaneValueKind.Link, minVersion: 2000000),
                new OctanePinDefinition("smooth", 218, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "1", defaultNodeType: 11),
                new OctanePinDefinition("smoothShadowTerminator", 731, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "0", minVersion: 11000008, defaultNodeType: 11),
                new OctanePinDefinition("roundEdges", 467, OctanePinType.RoundEdges, OctaneValueKind.Link, minVersion: 5100001, defaultNodeType: 137),
                new OctanePinDefinition("priority", 564, OctanePinType.Int, OctaneValueKind.Int, defaultText: "0", min: -100.0, max: 100.0, minVersion: 10020900, defaultNodeType: 9),
                new OctanePinDefinition("customAov", 632, OctanePinType.Enum, OctaneValueKind.Enum, defaultText: "4096", enumValues: CustomAovValues(), minVersion: 11000002, defaultNodeType: 57),
                new OctanePinDefinition("customAovChannel", 633, OctanePinType.Enum, OctaneValueKind.Enum, defaultText: "0", enumValues: CustomAovChannelValues(), minVersion: 11000002, defaultNodeType: 57),
                new OctanePinDefinition("layer", 474, OctanePinType.MaterialLayer, OctaneValueKind.Link, minVersion: 5100002, defaultNodeType: 144),
                new OctanePinDefinition("edgesRounding", 39, OctanePinType.Float, OctaneValueKind.Float, defaultText: "0", min: 0.0, max: 100.0, minVersion: 2000000, endVersion: 5100001, defaultNodeType: 6),
            },
            new[]
            {
                new OctaneAttributeDefinition("compatibilityVersion", 438, OctaneAttributeType.Int, "14000013"),
            });

        /// <summary>19 Mix material (NT_MAT_MIX).</summary>
        private static OctaneNodeDefinition CreateMatMix() => new OctaneNodeDefinition(
            19, "Mix material", "NT_MAT_MIX", OctanePinType.Material,
            new[]
            {
                new OctanePinDefinition("amount", 6, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "0.5", min: 0.0, max: 1.0, defaultNodeType: 31),
                new OctanePinDefinition("material1", 100, OctanePinType.Material, OctaneValueKind.Link, defaultNodeType: 17),
                new OctanePinDefinition("material2", 101, OctanePinType.Material, OctaneValueKind.Link, defaultNodeType: 17),
                new OctanePinDefinition("displacement", 34, OctanePinType.Displacement, OctaneValueKind.Link, minVersion: 2000000),
                new OctanePinDefinition("customAov", 632, OctanePinType.Enum, OctaneValueKind.Enum, defaultText: "4096", enumValues: CustomAovValues(), minVersion: 11000002, defaultNodeType: 57),
                new OctanePinDefinition("customAovChannel", 633, OctanePinType.Enum, OctaneValueKind.Enum, defaultText: "0", enumValues: CustomAovChannelValues(), minVersion: 11000002, defaultNodeType: 57),
            },
            Array.Empty<OctaneAttributeDefinition>());

        /// <summary>159 Null material (NT_MAT_NULL).</summary>
        private static OctaneNodeDefinition CreateMatNull() => new OctaneNodeDefinition(
            159, "Null material", "NT_MAT_NULL", OctanePinType.Material,
            new[]
            {
                new OctanePinDefinition("medium", 110, OctanePinType.Medium, OctaneValueKind.Link),
                new OctanePinDefinition("opacity", 125, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "1", min: 0.0, max: 1.0, defaultNodeType: 31),
                new OctanePinDefinition("refractionAlpha", 146, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "0", defaultNodeType: 11),
                new OctanePinDefinition("displacement", 34, OctanePinType.Displacement, OctaneValueKind.Link),
                new OctanePinDefinition("smooth", 218, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "1", minVersion: 10020200, defaultNodeType: 11),
                new OctanePinDefinition("smoothShadowTerminator", 731, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "0", minVersion: 11000008, defaultNodeType: 11),
                new OctanePinDefinition("roundEdges", 467, OctanePinType.RoundEdges, OctaneValueKind.Link, defaultNodeType: 137),
                new OctanePinDefinition("priority", 564, OctanePinType.Int, OctaneValueKind.Int, defaultText: "0", min: -100.0, max: 100.0, minVersion: 10021300, defaultNodeType: 9),
            },
            Array.Empty<OctaneAttributeDefinition>(), minVersion: 10020000);

        /// <summary>33 RGB color (NT_TEX_RGB).</summary>
        private static OctaneNodeDefinition CreateTexRgb() => new OctaneNodeDefinition(
            33, "RGB color", "NT_TEX_RGB", OctanePinType.Texture,
            Array.Empty<OctanePinDefinition>(),
            new[]
            {
                new OctaneAttributeDefinition("value", 185, OctaneAttributeType.Float3, "0.7 0.7 0.7"),
            });

        /// <summary>31 Grayscale color (NT_TEX_FLOAT).</summary>
        private static OctaneNodeDefinition CreateTexFloat() => new OctaneNodeDefinition(
            31, "Grayscale color", "NT_TEX_FLOAT", OctanePinType.Texture,
            Array.Empty<OctanePinDefinition>(),
            new[]
            {
                new OctaneAttributeDefinition("value", 185, OctaneAttributeType.Float, "0.7"),
            });

        /// <summary>6 Float value (NT_FLOAT).</summary>
        private static OctaneNodeDefinition CreateFloat() => new OctaneNodeDefinition(
            6, "Float value", "NT_FLOAT", OctanePinType.Float,
            Array.Empty<OctanePinDefinition>(),
            new[]
            {
                new OctaneAttributeDefinition("value", 185, OctaneAttributeType.Float3, "0 0 0"),
            });

        /// <summary>9 Int value (NT_INT).</summary>
        private static OctaneNodeDefinition CreateInt() => new OctaneNodeDefinition(
            9, "Int value", "NT_INT", OctanePinType.Int,
            Array.Empty<OctanePinDefinition>(),
            new[]
            {
                new OctaneAttributeDefinition("value", 185, OctaneAttributeType.Int3, "0 0 0"),
            });

        /// <summary>11 Bool value (NT_BOOL).</summary>
        private static OctaneNodeDefinition CreateBool() => new OctaneNodeDefinition(
            11, "Bool value", "NT_BOOL", OctanePinType.Bool,
            Array.Empty<OctanePinDefinition>(),
            new[]
            {
                new OctaneAttributeDefinition("value", 185, OctaneAttributeType.Bool, "0"),
            });

        /// <summary>57 Enum value (NT_ENUM).</summary>
        private static OctaneNodeDefinition CreateEnum() => new OctaneNodeDefinition(
            57, "Enum value", "NT_ENUM", OctanePinType.Enum,
            Array.Empty<OctanePinDefinition>(),
            new[]
            {
                new OctaneAttributeDefinition("value", 185, OctaneAttributeType.Int, "0"),
            });

        /// <summary>84 String value (NT_STRING).</summary>
        private static OctaneNodeDefinition CreateString() => new OctaneNodeDefinition(
            84, "String value", "NT_STRING", OctanePinType.String,
            Array.Empty<OctanePinDefinition>(),
            new[]
            {
                new OctaneAttributeDefinition("value", 185, OctaneAttributeType.String, ""),
            });

        /// <summary>34 RGB image (NT_TEX_IMAGE).</summary>
        private static OctaneNodeDefinition CreateTexImage() => new OctaneNodeDefinition(
            34, "RGB image", "NT_TEX_IMAGE", OctanePinType.Texture,
            new[]
            {
                new OctanePinDefinition("power", 138, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "1", defaultNodeType: 31),
                new OctanePinDefinition("colorSpace", 616, OctanePinType.OcioColorSpace, OctaneValueKind.Link, minVersion: 11000004, defaultNodeType: 163),
                new OctanePinDefinition("gamma", 57, OctanePinType.Float, OctaneValueKind.Float, defaultText: "1", min: 0.1, max: 8.0, defaultNodeType: 6),
                new OctanePinDefinition("invert", 83, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "0", defaultNodeType: 11),
                new OctanePinDefinition("linearSpaceInvert", 466, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "1", minVersion: 4020000, defaultNodeType: 11),
                new OctanePinDefinition("transform", 243, OctanePinType.Transform, OctaneValueKind.Link, minVersion: 1210000, defaultNodeType: 27),
                new OctanePinDefinition("projection", 141, OctanePinType.Projection, OctaneValueKind.Link, minVersion: 1210000, defaultNodeType: 78),
                new OctanePinDefinition("borderModeU", 779, OctanePinType.Enum, OctaneValueKind.Enum, defaultText: "0", enumValues: BorderModeUValues(), minVersion: 12000001, defaultNodeType: 57),
                new OctanePinDefinition("borderModeV", 780, OctanePinType.Enum, OctaneValueKind.Enum, defaultText: "0", enumValues: BorderModeUValues(), minVersion: 12000001, defaultNodeType: 57),
                new OctanePinDefinition("scale", 209, OctanePinType.Float, OctaneValueKind.Float2, defaultText: "1 0", min: 0.001, max: 1000.0, endVersion: 1210000, defaultNodeType: 6),
                new OctanePinDefinition("borderMode", 15, OctanePinType.Enum, OctaneValueKind.Enum, defaultText: "0", enumValues: BorderModeValues(), minVersion: 1210000, endVersion: 12000001, defaultNodeType: 57),
            },
            new[]
            {
                new OctaneAttributeDefinition("package", 112, OctaneAttributeType.FileName),
                new OctaneAttributeDefinition("filename", 34, OctaneAttributeType.FileName, ""),
                new OctaneAttributeDefinition("reload", 124, OctaneAttributeType.Bool, "0"),
                new OctaneAttributeDefinition("initialColorSpaceSelected", 434, OctaneAttributeType.Bool, "0", minVersion: 11000004),
                new OctaneAttributeDefinition("buffer", 13, OctaneAttributeType.Byte),
                new OctaneAttributeDefinition("size", 147, OctaneAttributeType.Int2, "0 0"),
                new OctaneAttributeDefinition("type", 173, OctaneAttributeType.Int, "0"),
                new OctaneAttributeDefinition("imageFileType", 315, OctaneAttributeType.Int, "0"),
                new OctaneAttributeDefinition("canWrapX", 25, OctaneAttributeType.Bool, "0"),
                new OctaneAttributeDefinition("canWrapY", 26, OctaneAttributeType.Bool, "0"),
                new OctaneAttributeDefinition("imageFlip", 316, OctaneAttributeType.Bool, "0"),
                new OctaneAttributeDefinition("sourceInfo", 149, OctaneAttributeType.String, ""),
                new OctaneAttributeDefinition("imageLayerNames", 319, OctaneAttributeType.String, ""),
                new OctaneAttributeDefinition("channelFormat", 290, OctaneAttributeType.Int),
                new OctaneAttributeDefinition("imageChosenLayerName", 318, OctaneAttributeType.String, ""),
                new OctaneAttributeDefinition("iesPhotometryMode", 415, OctaneAttributeType.Int),
                new OctaneAttributeDefinition("legacyPngGamma", 430, OctaneAttributeType.Bool, "0"),
            });

        /// <summary>35 Alpha image (NT_TEX_ALPHAIMAGE).</summary>
        private static OctaneNodeDefinition CreateTexAlphaimage() => new OctaneNodeDefinition(
            35, "Alpha image", "NT_TEX_ALPHAIMAGE", OctanePinType.Texture,
            new[]
            {
                new OctanePinDefinition("power", 138, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "1", defaultNodeType: 31),
                new OctanePinDefinition("colorSpace", 616, OctanePinType.OcioColorSpace, OctaneValueKind.Link, minVersion: 11000004, defaultNodeType: 163),
                new OctanePinDefinition("gamma", 57, OctanePinType.Float, OctaneValueKind.Float, defaultText: "1", min: 0.1, max: 8.0, defaultNodeType: 6),
                new OctanePinDefinition("invert", 83, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "0", defaultNodeType: 11),
                new OctanePinDefinition("linearSpaceInvert", 466, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "1", minVersion: 4020000, defaultNodeType: 11),
                new OctanePinDefinition("transform", 243, OctanePinType.Transform, OctaneValueKind.Link, minVersion: 1210000, defaultNodeType: 27),
                new OctanePinDefinition("projection", 141, OctanePinType.Projection, OctaneValueKind.Link, minVersion: 1210000, defaultNodeType: 78),
                new OctanePinDefinition("borderModeU", 779, OctanePinType.Enum, OctaneValueKind.Enum, defaultText: "0", enumValues: BorderModeUValues(), minVersion: 12000001, defaultNodeType: 57),
                new OctanePinDefinition("borderModeV", 780, OctanePinType.Enum, OctaneValueKind.Enum, defaultText: "0", enumValues: BorderModeUValues(), minVersion: 12000001, defaultNodeType: 57),
                new OctanePinDefinition("scale", 209, OctanePinType.Float, OctaneValueKind.Float2, defaultText: "1 0", min: 0.001, max: 1000.0, endVersion: 1210000, defaultNodeType: 6),
                new OctanePinDefinition("borderMode", 15, OctanePinType.Enum, OctaneValueKind.Enum, defaultText: "0", enumValues: BorderModeValues(), minVersion: 1210000, endVersion: 12000001, defaultNodeType: 57),
            },
            new[]
            {
                new OctaneAttributeDefinition("package", 112, OctaneAttributeType.FileName),
                new OctaneAttributeDefinition("filename", 34, OctaneAttributeType.FileName, ""),
                new OctaneAttributeDefinition("reload", 124, OctaneAttributeType.Bool, "0"),
                new OctaneAttributeDefinition("initialColorSpaceSelected", 434, OctaneAttributeType.Bool, "0", minVersion: 11000004),
                new OctaneAttributeDefinition("buffer", 13, OctaneAttributeType.Byte),
                new OctaneAttributeDefinition("size", 147, OctaneAttributeType.Int2, "0 0"),
                new OctaneAttributeDefinition("type", 173, OctaneAttributeType.Int, "0"),
                new OctaneAttributeDefinition("imageFileType", 315, OctaneAttributeType.Int, "0"),
                new OctaneAttributeDefinition("canWrapX", 25, OctaneAttributeType.Bool, "0"),
                new OctaneAttributeDefinition("canWrapY", 26, OctaneAttributeType.Bool, "0"),
                new OctaneAttributeDefinition("imageFlip", 316, OctaneAttributeType.Bool, "0"),
                new OctaneAttributeDefinition("sourceInfo", 149, OctaneAttributeType.String, ""),
                new OctaneAttributeDefinition("imageLayerNames", 319, OctaneAttributeType.String, ""),
                new OctaneAttributeDefinition("channelFormat", 290, OctaneAttributeType.Int),
                new OctaneAttributeDefinition("imageChosenLayerName", 318, OctaneAttributeType.String, ""),
                new OctaneAttributeDefinition("iesPhotometryMode", 415, OctaneAttributeType.Int),
                new OctaneAttributeDefinition("legacyPngGamma", 430, OctaneAttributeType.Bool, "0"),
            });

        /// <summary>36 Grayscale image (NT_TEX_FLOATIMAGE).</summary>
        private static OctaneNodeDefinition CreateTexFloatimage() => new OctaneNodeDefinition(
            36, "Grayscale image", "NT_TEX_FLOATIMAGE", OctanePinType.Texture,
            new[]
            {
                new OctanePinDefinition("power", 138, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "1", defaultNodeType: 31),
                new OctanePinDefinition("colorSpace", 616, OctanePinType.OcioColorSpace, OctaneValueKind.Link, minVersion: 11000004, defaultNodeType: 163),
                new OctanePinDefinition("gamma", 57, OctanePinType.Float, OctaneValueKind.Float, defaultText: "1", min: 0.1, max: 8.0, defaultNodeType: 6),
                new OctanePinDefinition("invert", 83, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "0", defaultNodeType: 11),
                new OctanePinDefinition("linearSpaceInvert", 466, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "1", minVersion: 4020000, defaultNodeType: 11),
                new OctanePinDefinition("transform", 243, OctanePinType.Transform, OctaneValueKind.Link, minVersion: 1210000, defaultNodeType: 27),
                new OctanePinDefinition("projection", 141, OctanePinType.Projection, OctaneValueKind.Link, minVersion: 1210000, defaultNodeType: 78),
                new OctanePinDefinition("borderModeU", 779, OctanePinType.Enum, OctaneValueKind.Enum, defaultText: "0", enumValues: BorderModeUValues(), minVersion: 12000001, defaultNodeType: 57),
                new OctanePinDefinition("borderModeV", 780, OctanePinType.Enum, OctaneValueKind.Enum, defaultText: "0", enumValues: BorderModeUValues(), minVersion: 12000001, defaultNodeType: 57),
                new OctanePinDefinition("scale", 209, OctanePinType.Float, OctaneValueKind.Float2, defaultText: "1 0", min: 0.001, max: 1000.0, endVersion: 1210000, defaultNodeType: 6),
                new OctanePinDefinition("borderMode", 15, OctanePinType.Enum, OctaneValueKind.Enum, defaultText: "0", enumValues: BorderModeValues(), minVersion: 1210000, endVersion: 12000001, defaultNodeType: 57),
            },
            new[]
            {
                new OctaneAttributeDefinition("package", 112, OctaneAttributeType.FileName),
                new OctaneAttributeDefinition("filename", 34, OctaneAttributeType.FileName, ""),
                new OctaneAttributeDefinition("reload", 124, OctaneAttributeType.Bool, "0"),
                new OctaneAttributeDefinition("initialColorSpaceSelected", 434, OctaneAttributeType.Bool, "0", minVersion: 11000004),
                new OctaneAttributeDefinition("buffer", 13, OctaneAttributeType.Byte),
                new OctaneAttributeDefinition("size", 147, OctaneAttributeType.Int2, "0 0"),
                new OctaneAttributeDefinition("type", 173, OctaneAttributeType.Int, "0"),
                new OctaneAttributeDefinition("imageFileType", 315, OctaneAttributeType.Int, "0"),
                new OctaneAttributeDefinition("canWrapX", 25, OctaneAttributeType.Bool, "0"),
                new OctaneAttributeDefinition("canWrapY", 26, OctaneAttributeType.Bool, "0"),
                new OctaneAttributeDefinition("imageFlip", 316, OctaneAttributeType.Bool, "0"),
                new OctaneAttributeDefinition("sourceInfo", 149, OctaneAttributeType.String, ""),
                new OctaneAttributeDefinition("imageLayerNames", 319, OctaneAttributeType.String, ""),
                new OctaneAttributeDefinition("channelFormat", 290, OctaneAttributeType.Int),
                new OctaneAttributeDefinition("imageChosenLayerName", 318, OctaneAttributeType.String, ""),
                new OctaneAttributeDefinition("iesPhotometryMode", 415, OctaneAttributeType.Int),
                new OctaneAttributeDefinition("legacyPngGamma", 430, OctaneAttributeType.Bool, "0"),
            });

        /// <summary>131 Image tiles (NT_TEX_IMAGE_TILES).</summary>
        private static OctaneNodeDefinition CreateTexImageTiles() => new OctaneNodeDefinition(
            131, "Image tiles", "NT_TEX_IMAGE_TILES", OctanePinType.Texture,
            new[]
            {
                new OctanePinDefinition("power", 138, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "1", defaultNodeType: 31),
                new OctanePinDefinition("colorSpace", 616, OctanePinType.OcioColorSpace, OctaneValueKind.Link, minVersion: 11000005, defaultNodeType: 163),
                new OctanePinDefinition("gamma", 57, OctanePinType.Float, OctaneValueKind.Float, defaultText: "1", min: 0.1, max: 8.0, defaultNodeType: 6),
                new OctanePinDefinition("invert", 83, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "0", defaultNodeType: 11),
                new OctanePinDefinition("linearSpaceInvert", 466, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "1", minVersion: 4020000, defaultNodeType: 11),
                new OctanePinDefinition("transform", 243, OctanePinType.Transform, OctaneValueKind.Link, minVersion: 1210000, defaultNodeType: 27),
                new OctanePinDefinition("projection", 141, OctanePinType.Projection, OctaneValueKind.Link, minVersion: 1210000, defaultNodeType: 78),
                new OctanePinDefinition("emptyTileColor", 441, OctanePinType.Float, OctaneValueKind.Rgb, defaultText: "0 0 0", minVersion: 4000011, defaultNodeType: 6),
            },
            new[]
            {
                new OctaneAttributeDefinition("package", 112, OctaneAttributeType.FileName),
                new OctaneAttributeDefinition("filename", 34, OctaneAttributeType.FileName, ""),
                new OctaneAttributeDefinition("imageColorFormat", 317, OctaneAttributeType.Int, "0"),
                new OctaneAttributeDefinition("gridSize", 313, OctaneAttributeType.Int2, "1 1"),
                new OctaneAttributeDefinition("reload", 124, OctaneAttributeType.Bool, "0"),
                new OctaneAttributeDefinition("channelFormat", 290, OctaneAttributeType.Int),
                new OctaneAttributeDefinition("imageChosenLayerName", 318, OctaneAttributeType.String, ""),
                new OctaneAttributeDefinition("iesPhotometryMode", 415, OctaneAttributeType.Int),
                new OctaneAttributeDefinition("legacyPngGamma", 430, OctaneAttributeType.Bool, "0"),
            });

        /// <summary>39 Multiply texture (NT_TEX_MULTIPLY).</summary>
        private static OctaneNodeDefinition CreateTexMultiply() => new OctaneNodeDefinition(
            39, "Multiply texture", "NT_TEX_MULTIPLY", OctanePinType.Texture,
            new[]
            {
                new OctanePinDefinition("texture1", 238, OctanePinType.Texture, OctaneValueKind.Link),
                new OctanePinDefinition("texture2", 239, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "1", defaultNodeType: 31),
            },
            Array.Empty<OctaneAttributeDefinition>());

        /// <summary>38 Mix texture (NT_TEX_MIX).</summary>
        private static OctaneNodeDefinition CreateTexMix() => new OctaneNodeDefinition(
            38, "Mix texture", "NT_TEX_MIX", OctanePinType.Texture,
            new[]
            {
                new OctanePinDefinition("amount", 6, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "0.5", defaultNodeType: 31),
                new OctanePinDefinition("texture1", 238, OctanePinType.Texture, OctaneValueKind.Link),
                new OctanePinDefinition("texture2", 239, OctanePinType.Texture, OctaneValueKind.Link),
            },
            Array.Empty<OctaneAttributeDefinition>());

        /// <summary>106 Add texture (NT_TEX_ADD).</summary>
        private static OctaneNodeDefinition CreateTexAdd() => new OctaneNodeDefinition(
            106, "Add texture", "NT_TEX_ADD", OctanePinType.Texture,
            new[]
            {
                new OctanePinDefinition("texture1", 238, OctanePinType.Texture, OctaneValueKind.Link),
                new OctanePinDefinition("texture2", 239, OctanePinType.Texture, OctaneValueKind.Link),
            },
            Array.Empty<OctaneAttributeDefinition>());

        /// <summary>108 Subtract texture (NT_TEX_SUBTRACT).</summary>
        private static OctaneNodeDefinition CreateTexSubtract() => new OctaneNodeDefinition(
            108, "Subtract texture", "NT_TEX_SUBTRACT", OctanePinType.Texture,
            new[]
            {
                new OctanePinDefinition("texture1", 238, OctanePinType.Texture, OctaneValueKind.Link),
                new OctanePinDefinition("texture2", 239, OctanePinType.Texture, OctaneValueKind.Link),
            },
            Array.Empty<OctaneAttributeDefinition>());

        /// <summary>46 Invert texture (NT_TEX_INVERT).</summary>
        private static OctaneNodeDefinition CreateTexInvert() => new OctaneNodeDefinition(
            46, "Invert texture", "NT_TEX_INVERT", OctanePinType.Texture,
            new[]
            {
                new OctanePinDefinition("texture", 240, OctanePinType.Texture, OctaneValueKind.Link),
            },
            Array.Empty<OctaneAttributeDefinition>());

        /// <summary>41 Clamp texture (NT_TEX_CLAMP).</summary>
        private static OctaneNodeDefinition CreateTexClamp() => new OctaneNodeDefinition(
            41, "Clamp texture", "NT_TEX_CLAMP", OctanePinType.Texture,
            new[]
            {
                new OctanePinDefinition("input", 82, OctanePinType.Texture, OctaneValueKind.Link),
                new OctanePinDefinition("min", 113, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "0", defaultNodeType: 31),
                new OctanePinDefinition("max", 106, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "1", defaultNodeType: 31),
            },
            Array.Empty<OctaneAttributeDefinition>());

        /// <summary>51 Color correction (NT_TEX_COLORCORRECTION).</summary>
        private static OctaneNodeDefinition CreateTexColorcorrection() => new OctaneNodeDefinition(
            51, "Color correction", "NT_TEX_COLORCORRECTION", OctanePinType.Texture,
            new[]
            {
                new OctanePinDefinition("texture", 240, OctanePinType.Texture, OctaneValueKind.Link),
                new OctanePinDefinition("brightness", 16, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "1", defaultNodeType: 31),
                new OctanePinDefinition("invert", 83, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "0", defaultNodeType: 11),
                new OctanePinDefinition("hue", 76, OctanePinType.Float, OctaneValueKind.Float, defaultText: "0", minVersion: 2110000, defaultNodeType: 6),
                new OctanePinDefinition("saturation", 208, OctanePinType.Float, OctaneValueKind.Float, defaultText: "1", min: 0.0, minVersion: 2110000, defaultNodeType: 6),
                new OctanePinDefinition("gamma", 57, OctanePinType.Float, OctaneValueKind.Float, defaultText: "1", min: 0.01, max: 100.0, defaultNodeType: 6),
                new OctanePinDefinition("contrast", 26, OctanePinType.Float, OctaneValueKind.Float, defaultText: "0", min: 0.0, max: 1000.0, minVersion: 2110000, defaultNodeType: 6),
                new OctanePinDefinition("gain", 568, OctanePinType.Float, OctaneValueKind.Float, defaultText: "1", min: 0.0, minVersion: 10020400, defaultNodeType: 6),
                new OctanePinDefinition("exposure", 45, OctanePinType.Float, OctaneValueKind.Float, defaultText: "0", min: -10.0, max: 10.0, minVersion: 10020400, defaultNodeType: 6),
                new OctanePinDefinition("mask", 614, OctanePinType.Float, OctaneValueKind.Float, defaultText: "1", min: 0.0, max: 1.0, minVersion: 10020400, defaultNodeType: 6),
                new OctanePinDefinition("brightness_scale", 17, OctanePinType.Float, OctaneValueKind.Float, defaultText: "1", min: 0.05, max: 20.0, endVersion: 2110000, defaultNodeType: 6),
                new OctanePinDefinition("black_level", 13, OctanePinType.Float, OctaneValueKind.Float, defaultText: "0", min: -1.0, max: 1.0, endVersion: 2110000, defaultNodeType: 6),
            },
            Array.Empty<OctaneAttributeDefinition>());

        /// <summary>171 Channel picker (NT_TEX_CHANNEL_PICK).</summary>
        private static OctaneNodeDefinition CreateTexChannelPick() => new OctaneNodeDefinition(
            171, "Channel picker", "NT_TEX_CHANNEL_PICK", OctanePinType.Texture,
            new[]
            {
                new OctanePinDefinition("texture", 240, OctanePinType.Texture, OctaneValueKind.Link),
                new OctanePinDefinition("colorSpaceConversion", 874, OctanePinType.Enum, OctaneValueKind.Enum, defaultText: "0", enumValues: ColorSpaceConversionValues(), minVersion: 12000005, defaultNodeType: 57),
                new OctanePinDefinition("colorChannel", 618, OctanePinType.Enum, OctaneValueKind.Enum, defaultText: "0", enumValues: ColorChannelValues(), defaultNodeType: 57),
            },
            Array.Empty<OctaneAttributeDefinition>(), minVersion: 10020000);

        /// <summary>174 Channel inverter (NT_TEX_CHANNEL_INVERT).</summary>
        private static OctaneNodeDefinition CreateTexChannelInvert() => new OctaneNodeDefinition(
            174, "Channel inverter", "NT_TEX_CHANNEL_INVERT", OctanePinType.Texture,
            new[]
            {
                new OctanePinDefinition("texture", 240, OctanePinType.Texture, OctaneValueKind.Link),
                new OctanePinDefinition("invert", 83, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "0", defaultNodeType: 11),
                new OctanePinDefinition("invert1", 620, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "0", defaultNodeType: 11),
                new OctanePinDefinition("invert2", 621, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "0", defaultNodeType: 11),
            },
            Array.Empty<OctaneAttributeDefinition>(), minVersion: 10020000);

        /// <summary>50 Falloff map (NT_TEX_FALLOFF).</summary>
        private static OctaneNodeDefinition CreateTexFalloff() => new OctaneNodeDefinition(
            50, "Falloff map", "NT_TEX_FALLOFF", OctanePinType.Texture,
            new[]
            {
                new OctanePinDefinition("mode", 324, OctanePinType.Enum, OctaneValueKind.Enum, defaultText: "0", enumValues: ModeValues(), minVersion: 3030005, defaultNodeType: 57),
                new OctanePinDefinition("applyBump", 2577, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "1", minVersion: 13000200, defaultNodeType: 11),
                new OctanePinDefinition("normal", 119, OctanePinType.Float, OctaneValueKind.Float, defaultText: "0", min: 0.0, max: 1.0, defaultNodeType: 6),
                new OctanePinDefinition("grazing", 68, OctanePinType.Float, OctaneValueKind.Float, defaultText: "1", min: 0.0, max: 1.0, defaultNodeType: 6),
                new OctanePinDefinition("falloff index", 47, OctanePinType.Float, OctaneValueKind.Float, defaultText: "6", min: 0.1, max: 15.0, defaultNodeType: 6),
                new OctanePinDefinition("direction", 327, OctanePinType.Float, OctaneValueKind.Float3, defaultText: "0 1 0", min: -1.0, max: 1.0, minVersion: 3030005, defaultNodeType: 6),
            },
            Array.Empty<OctaneAttributeDefinition>());

        /// <summary>107 Comparison (NT_TEX_COMPARE).</summary>
        private static OctaneNodeDefinition CreateTexCompare() => new OctaneNodeDefinition(
            107, "Comparison", "NT_TEX_COMPARE", OctanePinType.Texture,
            new[]
            {
                new OctanePinDefinition("texture1", 238, OctanePinType.Texture, OctaneValueKind.Link),
                new OctanePinDefinition("texture2", 239, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "0.5", defaultNodeType: 31),
                new OctanePinDefinition("operationType", 613, OctanePinType.Enum, OctaneValueKind.Enum, defaultText: "0", enumValues: OperationTypeValues(), minVersion: 11000004, defaultNodeType: 57),
                new OctanePinDefinition("texture3", 337, OctanePinType.Texture, OctaneValueKind.Rgb, defaultText: "1 1 1", min: 0.0, max: 1.0, defaultNodeType: 33),
                new OctanePinDefinition("texture4", 338, OctanePinType.Texture, OctaneValueKind.Rgb, defaultText: "0 0 0", min: 0.0, max: 1.0, defaultNodeType: 33),
            },
            Array.Empty<OctaneAttributeDefinition>());

        /// <summary>334 Range (NT_TEX_RANGE).</summary>
        private static OctaneNodeDefinition CreateTexRange() => new OctaneNodeDefinition(
            334, "Range", "NT_TEX_RANGE", OctanePinType.Texture,
            new[]
            {
                new OctanePinDefinition("input", 82, OctanePinType.Texture, OctaneValueKind.Link),
                new OctanePinDefinition("interpolationType", 661, OctanePinType.Enum, OctaneValueKind.Enum, defaultText: "0", enumValues: InterpolationTypeValues(), defaultNodeType: 57),
                new OctanePinDefinition("inputMin", 662, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "0", defaultNodeType: 31),
                new OctanePinDefinition("inputMax", 663, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "1", defaultNodeType: 31),
                new OctanePinDefinition("outputMin", 664, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "0", defaultNodeType: 31),
                new OctanePinDefinition("outputMax", 665, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "1", defaultNodeType: 31),
                new OctanePinDefinition("interpolationSteps", 666, OctanePinType.Int, OctaneValueKind.Int, defaultText: "8", min: 1.0, max: 2147483647.0, defaultNodeType: 9),
                new OctanePinDefinition("clamp", 628, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "1", defaultNodeType: 11),
            },
            new[]
            {
                new OctaneAttributeDefinition("compatibilityVersion", 438, OctaneAttributeType.Int, "14000013"),
            }, minVersion: 11000000);

        /// <summary>67 Transform value (NT_TRANSFORM_VALUE).</summary>
        private static OctaneNodeDefinition CreateTransformValue() => new OctaneNodeDefinition(
            67, "Transform value", "NT_TRANSFORM_VALUE", OctanePinType.Transform,
            Array.Empty<OctanePinDefinition>(),
            new[]
            {
                new OctaneAttributeDefinition("rotationOrder", 136, OctaneAttributeType.Int, "2"),
                new OctaneAttributeDefinition("rotation", 137, OctaneAttributeType.Float3, "0 0 0"),
                new OctaneAttributeDefinition("scale", 139, OctaneAttributeType.Float3, "1 1 1"),
                new OctaneAttributeDefinition("translation", 172, OctaneAttributeType.Float3, "0 0 0"),
                new OctaneAttributeDefinition("transform", 171, OctaneAttributeType.Matrix),
            });

        /// <summary>66 2D transformation (NT_TRANSFORM_2D).</summary>
        private static OctaneNodeDefinition CreateTransform2d() => new OctaneNodeDefinition(
            66, "2D transformation", "NT_TRANSFORM_2D", OctanePinType.Transform,
            new[]
            {
                new OctanePinDefinition("rotation", 203, OctanePinType.Float, OctaneValueKind.Float, defaultText: "0", defaultNodeType: 6),
                new OctanePinDefinition("scale", 209, OctanePinType.Float, OctaneValueKind.Float2, defaultText: "1 1", defaultNodeType: 6),
                new OctanePinDefinition("translation", 244, OctanePinType.Float, OctaneValueKind.Float2, defaultText: "0 0", defaultNodeType: 6),
            },
            new[]
            {
                new OctaneAttributeDefinition("transform", 171, OctaneAttributeType.Matrix),
            });

        /// <summary>27 3D transformation (NT_TRANSFORM_3D).</summary>
        private static OctaneNodeDefinition CreateTransform3d() => new OctaneNodeDefinition(
            27, "3D transformation", "NT_TRANSFORM_3D", OctanePinType.Transform,
            new[]
            {
                new OctanePinDefinition("rotationOrder", 202, OctanePinType.Enum, OctaneValueKind.Enum, defaultText: "2", enumValues: RotationOrderValues(), minVersion: 1210000, defaultNodeType: 57),
                new OctanePinDefinition("rotation", 203, OctanePinType.Float, OctaneValueKind.Float3, defaultText: "0 0 0", defaultNodeType: 6),
                new OctanePinDefinition("scale", 209, OctanePinType.Float, OctaneValueKind.Float3, defaultText: "1 1 1", defaultNodeType: 6),
                new OctanePinDefinition("translation", 244, OctanePinType.Float, OctaneValueKind.Float3, defaultText: "0 0 0", defaultNodeType: 6),
            },
            new[]
            {
                new OctaneAttributeDefinition("transform", 171, OctaneAttributeType.Matrix),
            });

        /// <summary>465 UV tiling and offset Transform (NT_TRANSFORM_2D_FROM_UV).</summary>
        private static OctaneNodeDefinition CreateTransform2dFromUv() => new OctaneNodeDefinition(
            465, "UV tiling and offset Transform", "NT_TRANSFORM_2D_FROM_UV", OctanePinType.Transform,
            new[]
            {
                new OctanePinDefinition("uvTiling", 2578, OctanePinType.Float, OctaneValueKind.Float2, defaultText: "1 1", defaultNodeType: 6),
                new OctanePinDefinition("uvOffset", 2579, OctanePinType.Float, OctaneValueKind.Float2, defaultText: "0 0", defaultNodeType: 6),
            },
            new[]
            {
                new OctaneAttributeDefinition("transform", 171, OctaneAttributeType.Matrix),
            }, minVersion: 14000003);

        /// <summary>78 Mesh UV projection (NT_PROJ_UVW).</summary>
        private static OctaneNodeDefinition CreateProjUvw() => new OctaneNodeDefinition(
            78, "Mesh UV projection", "NT_PROJ_UVW", OctanePinType.Projection,
            new[]
            {
                new OctanePinDefinition("uvSet", 249, OctanePinType.Int, OctaneValueKind.Int, defaultText: "1", min: 1.0, max: 3.0, minVersion: 2200000, defaultNodeType: 9),
            },
            Array.Empty<OctaneAttributeDefinition>());

        /// <summary>80 Texture displacement (NT_DISPLACEMENT).</summary>
        private static OctaneNodeDefinition CreateDisplacement() => new OctaneNodeDefinition(
            80, "Texture displacement", "NT_DISPLACEMENT", OctanePinType.Displacement,
            new[]
            {
                new OctanePinDefinition("texture", 240, OctanePinType.Texture, OctaneValueKind.Link),
                new OctanePinDefinition("black_level", 13, OctanePinType.Float, OctaneValueKind.Float, defaultText: "0", minVersion: 3000000, defaultNodeType: 6),
                new OctanePinDefinition("levelOfDetail", 96, OctanePinType.Enum, OctaneValueKind.Enum, defaultText: "10", enumValues: LevelOfDetailValues(), defaultNodeType: 57),
                new OctanePinDefinition("amount", 6, OctanePinType.Float, OctaneValueKind.Float, defaultText: "0.001", min: 0.0, defaultNodeType: 6),
                new OctanePinDefinition("displacementDirection", 371, OctanePinType.Enum, OctaneValueKind.Enum, defaultText: "1", enumValues: DisplacementDirectionValues(), minVersion: 3080008, defaultNodeType: 57),
                new OctanePinDefinition("filterType", 336, OctanePinType.Enum, OctaneValueKind.Enum, defaultText: "0", enumValues: FilterTypeValues(), minVersion: 3060000, defaultNodeType: 57),
                new OctanePinDefinition("filtersize", 50, OctanePinType.Int, OctaneValueKind.Int, defaultText: "2", min: 1.0, max: 20.0, minVersion: 3060000, defaultNodeType: 9),
                new OctanePinDefinition("shift", 214, OctanePinType.Float, OctaneValueKind.Float, defaultText: "0", endVersion: 3000000, defaultNodeType: 6),
            },
            Array.Empty<OctaneAttributeDefinition>());

        /// <summary>97 Vertex displacement (NT_VERTEX_DISPLACEMENT).</summary>
        private static OctaneNodeDefinition CreateVertexDisplacement() => new OctaneNodeDefinition(
            97, "Vertex displacement", "NT_VERTEX_DISPLACEMENT", OctanePinType.Displacement,
            new[]
            {
                new OctanePinDefinition("texture", 240, OctanePinType.Texture, OctaneValueKind.Link),
                new OctanePinDefinition("amount", 6, OctanePinType.Float, OctaneValueKind.Float, defaultText: "1", min: 0.0, defaultNodeType: 6),
                new OctanePinDefinition("black_level", 13, OctanePinType.Float, OctaneValueKind.Float, defaultText: "0", defaultNodeType: 6),
                new OctanePinDefinition("displacementMapType", 468, OctanePinType.Enum, OctaneValueKind.Enum, defaultText: "1", enumValues: DisplacementMapTypeValues(), defaultNodeType: 57),
                new OctanePinDefinition("textureSpace", 469, OctanePinType.Enum, OctaneValueKind.Enum, defaultText: "0", enumValues: TextureSpaceValues(), defaultNodeType: 57),
                new OctanePinDefinition("inputAxes", 831, OctanePinType.Enum, OctaneValueKind.Enum, defaultText: "0", enumValues: InputAxesValues(), minVersion: 11000500, defaultNodeType: 57),
                new OctanePinDefinition("bump", 18, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "0", minVersion: 5100002, defaultNodeType: 11),
                new OctanePinDefinition("subdLevel", 479, OctanePinType.Int, OctaneValueKind.Int, defaultText: "0", min: 0.0, max: 10.0, defaultNodeType: 9),
            },
            new[]
            {
                new OctaneAttributeDefinition("compatibilityVersion", 438, OctaneAttributeType.Int, "14000013"),
            });

        /// <summary>54 Texture emission (NT_EMIS_TEXTURE).</summary>
        private static OctaneNodeDefinition CreateEmisTexture() => new OctaneNodeDefinition(
            54, "Texture emission", "NT_EMIS_TEXTURE", OctanePinType.Emission,
            new[]
            {
                new OctanePinDefinition("efficiency or texture", 237, OctanePinType.Texture, OctaneValueKind.Rgb, defaultText: "0.025 0.025 0.025", min: 0.0, max: 1.0, defaultNodeType: 33),
                new OctanePinDefinition("power", 138, OctanePinType.Float, OctaneValueKind.Float, defaultText: "100", min: 0.0, max: 100000000.0, defaultNodeType: 6),
                new OctanePinDefinition("surfaceBrightness", 234, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "0", minVersion: 2150000, defaultNodeType: 11),
                new OctanePinDefinition("keepInstancePower", 436, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "0", minVersion: 4000009, defaultNodeType: 11),
                new OctanePinDefinition("doubleSided", 359, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "0", minVersion: 3070000, defaultNodeType: 11),
                new OctanePinDefinition("distribution", 37, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "1", defaultNodeType: 31),
                new OctanePinDefinition("sampling_rate", 206, OctanePinType.Float, OctaneValueKind.Float, defaultText: "1", min: 0.0, defaultNodeType: 6),
                new OctanePinDefinition("lightPassId", 97, OctanePinType.Int, OctaneValueKind.Int, defaultText: "1", min: 1.0, max: 20.0, minVersion: 2210000, defaultNodeType: 9),
                new OctanePinDefinition("illumination", 77, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "1", minVersion: 2150000, defaultNodeType: 11),
                new OctanePinDefinition("visibleOnSpecular", 360, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "1", minVersion: 3070001, defaultNodeType: 11),
                new OctanePinDefinition("visibleOnScatteringVolumes", 657, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "1", minVersion: 11000002, defaultNodeType: 11),
                new OctanePinDefinition("transparentEmission", 314, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "1", minVersion: 3070000, defaultNodeType: 11),
                new OctanePinDefinition("castShadows", 361, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "1", minVersion: 3070001, defaultNodeType: 11),
                new OctanePinDefinition("orientation", 126, OctanePinType.Float, OctaneValueKind.Float3, defaultText: "0 0 0", endVersion: 1210000, defaultNodeType: 6),
            },
            Array.Empty<OctaneAttributeDefinition>());

        /// <summary>53 Black body emission (NT_EMIS_BLACKBODY).</summary>
        private static OctaneNodeDefinition CreateEmisBlackbody() => new OctaneNodeDefinition(
            53, "Black body emission", "NT_EMIS_BLACKBODY", OctanePinType.Emission,
            new[]
            {
                new OctanePinDefinition("efficiency or texture", 237, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "0.025", defaultNodeType: 31),
                new OctanePinDefinition("power", 138, OctanePinType.Float, OctaneValueKind.Float, defaultText: "100", min: 0.0, max: 100000000.0, defaultNodeType: 6),
                new OctanePinDefinition("surfaceBrightness", 234, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "0", minVersion: 2150000, defaultNodeType: 11),
                new OctanePinDefinition("keepInstancePower", 436, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "0", minVersion: 4000009, defaultNodeType: 11),
                new OctanePinDefinition("doubleSided", 359, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "0", minVersion: 3070001, defaultNodeType: 11),
                new OctanePinDefinition("temperature", 236, OctanePinType.Float, OctaneValueKind.Float, defaultText: "6500", min: 500.0, max: 25000.0, defaultNodeType: 6),
                new OctanePinDefinition("normalize", 118, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "1", defaultNodeType: 11),
                new OctanePinDefinition("distribution", 37, OctanePinType.Texture, OctaneValueKind.Float, defaultText: "1", defaultNodeType: 31),
                new OctanePinDefinition("sampling_rate", 206, OctanePinType.Float, OctaneValueKind.Float, defaultText: "1", min: 0.0, defaultNodeType: 6),
                new OctanePinDefinition("lightPassId", 97, OctanePinType.Int, OctaneValueKind.Int, defaultText: "1", min: 1.0, max: 20.0, minVersion: 2210000, defaultNodeType: 9),
                new OctanePinDefinition("illumination", 77, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "1", minVersion: 2150000, defaultNodeType: 11),
                new OctanePinDefinition("visibleOnSpecular", 360, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "1", minVersion: 3070001, defaultNodeType: 11),
                new OctanePinDefinition("visibleOnScatteringVolumes", 657, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "1", minVersion: 11000002, defaultNodeType: 11),
                new OctanePinDefinition("transparentEmission", 314, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "1", minVersion: 3070000, defaultNodeType: 11),
                new OctanePinDefinition("castShadows", 361, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "1", minVersion: 3070001, defaultNodeType: 11),
                new OctanePinDefinition("orientation", 126, OctanePinType.Float, OctaneValueKind.Float3, defaultText: "0 0 0", endVersion: 1210000, defaultNodeType: 6),
            },
            Array.Empty<OctaneAttributeDefinition>());

        /// <summary>58 Absorption (NT_MED_ABSORPTION).</summary>
        private static OctaneNodeDefinition CreateMedAbsorption() => new OctaneNodeDefinition(
            58, "Absorption", "NT_MED_ABSORPTION", OctanePinType.Medium,
            new[]
            {
                new OctanePinDefinition("scale", 209, OctanePinType.Float, OctaneValueKind.Float, defaultText: "100", min: 0.0001, max: 10000.0, defaultNodeType: 6),
                new OctanePinDefinition("rayMarchStepPercent", 1034, OctanePinType.Float, OctaneValueKind.Float, defaultText: "1", min: 0.0001, max: 10000.0, minVersion: 14000000, defaultNodeType: 6),
                new OctanePinDefinition("shadowRayMarchStepPercent", 1035, OctanePinType.Float, OctaneValueKind.Float, defaultText: "1", min: 0.0001, max: 10000.0, minVersion: 14000000, defaultNodeType: 6),
                new OctanePinDefinition("useRayStepLengthForShadowRays", 515, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "1", minVersion: 8000005, defaultNodeType: 11),
                new OctanePinDefinition("displacement", 34, OctanePinType.Texture, OctaneValueKind.Link, minVersion: 7000000),
                new OctanePinDefinition("volumePadding", 1055, OctanePinType.Float, OctaneValueKind.Float, defaultText: "0", min: 0.0, max: 10000.0, minVersion: 14000000, defaultNodeType: 6),
                new OctanePinDefinition("absorption", 1, OctanePinType.Texture, OctaneValueKind.Rgb, defaultText: "0.5 0.5 0.5", min: 0.0, max: 1.0, defaultNodeType: 33),
                new OctanePinDefinition("invertAbsorption", 302, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "1", minVersion: 3000005, defaultNodeType: 11),
                new OctanePinDefinition("lockStepLength", 500, OctanePinType.Bool, OctaneValueKind.Bool, defaultText: "1", minVersion: 7000000, endVersion: 8000005, defaultNodeType: 11),
                new OctanePinDefinition("rayMarchStepLength", 274, OctanePinType.Float, OctaneValueKind.Float, defaultText: "4", min: 1e-05, max: 1000000.0, minVersion: 3030001, endVersion: 14000000, defaultNodeType: 6),
                new OctanePinDefinition("shadowRayMarchStepLength", 496, OctanePinType.Float, OctaneValueKind.Float, defaultText: "4", min: 1e-05, max: 1000000.0, minVersion: 7000000, endVersion: 14000000, defaultNodeType: 6),
            },
            new[]
            {
                new OctaneAttributeDefinition("compatibilityVersion", 438, OctaneAttributeType.Int, "14000013"),
                new OctaneAttributeDefinition("volumeUsePercentageStep", 482, OctaneAttributeType.Bool, "1"),
            });

        /// <summary>163 OCIO color space (NT_OCIO_COLOR_SPACE).</summary>
        private static OctaneNodeDefinition CreateOcioColorSpace() => new OctaneNodeDefinition(
            163, "OCIO color space", "NT_OCIO_COLOR_SPACE", OctanePinType.OcioColorSpace,
            Array.Empty<OctanePinDefinition>(),
            new[]
            {
                new OctaneAttributeDefinition("colorSpace", 406, OctaneAttributeType.Int, "0"),
                new OctaneAttributeDefinition("ocioColorSpaceName", 407, OctaneAttributeType.String, ""),
            }, minVersion: 10020000);

        /// <summary>30005 Texture output linker (NT_OUT_TEXTURE).</summary>
        private static OctaneNodeDefinition CreateOutTexture() => new OctaneNodeDefinition(
            30005, "Texture output linker", "NT_OUT_TEXTURE", OctanePinType.Texture,
            new[]
            {
                new OctanePinDefinition("input", 0, OctanePinType.Texture, OctaneValueKind.Link),
            },
            new[]
            {
                new OctaneAttributeDefinition("group", 0, OctaneAttributeType.String, ""),
                new OctaneAttributeDefinition("description", 0, OctaneAttributeType.String, ""),
            });

        /// <summary>30007 Material output linker (NT_OUT_MATERIAL).</summary>
        private static OctaneNodeDefinition CreateOutMaterial() => new OctaneNodeDefinition(
            30007, "Material output linker", "NT_OUT_MATERIAL", OctanePinType.Material,
            new[]
            {
                new OctanePinDefinition("input", 0, OctanePinType.Material, OctaneValueKind.Link),
            },
            new[]
            {
                new OctaneAttributeDefinition("group", 0, OctaneAttributeType.String, ""),
                new OctaneAttributeDefinition("description", 0, OctaneAttributeType.String, ""),
            });

        // Enum items, one method per distinct list, named after the first pin that uses it. Each call
        // returns a new array so that no two pin definitions share a mutable list.

        /// <summary>Enum items of 130.transmissionType (node type.pin name).</summary>
        private static OctaneEnumValue[] TransmissionTypeValues() => new[]
        {
            new OctaneEnumValue(0, "Specular"),
            new OctaneEnumValue(1, "Diffuse"),
            new OctaneEnumValue(2, "Thin wall"),
            new OctaneEnumValue(3, "Thin wall (diffuse)", 11000100),
        };

        /// <summary>Enum items of 130.diffuseBrdf, 277.diffuseBrdf, 16.diffuseBrdf, 17.diffuseBrdf (node type.pin name).</summary>
        private static OctaneEnumValue[] DiffuseBrdfValues() => new[]
        {
            new OctaneEnumValue(0, "Octane"),
            new OctaneEnumValue(1, "Lambertian"),
            new OctaneEnumValue(2, "Oren-Nayar"),
        };

        /// <summary>Enum items of 130.brdf, 18.brdf (node type.pin name).</summary>
        private static OctaneEnumValue[] BrdfValues() => new[]
        {
            new OctaneEnumValue(0, "Octane"),
            new OctaneEnumValue(1, "Beckmann"),
            new OctaneEnumValue(2, "GGX"),
            new OctaneEnumValue(6, "GGX (energy preserving)", 11000000),
            new OctaneEnumValue(7, "STD", 11000000),
        };

        /// <summary>Enum items of 130.metallicMode, 120.metallicMode (node type.pin name).</summary>
        private static OctaneEnumValue[] MetallicModeValues() => new[]
        {
            new OctaneEnumValue(0, "Artistic"),
            new OctaneEnumValue(1, "IOR + color"),
            new OctaneEnumValue(2, "RGB IOR"),
        };

        /// <summary>Enum items of 130.dispersionMode, 277.dispersionMode (node type.pin name).</summary>
        private static OctaneEnumValue[] DispersionModeValues() => new[]
        {
            new OctaneEnumValue(1, "Abbe number", 13000001),
            new OctaneEnumValue(2, "Cauchy formula"),
        };

        /// <summary>Enum items of 130.customAov, 16.customAov, 17.customAov, 18.customAov, 120.customAov, 19.customAov (node type.pin name).</summary>
        private static OctaneEnumValue[] CustomAovValues() => new[]
        {
            new OctaneEnumValue(4096, "None"),
            new OctaneEnumValue(0, "Custom AOV 1"),
            new OctaneEnumValue(1, "Custom AOV 2"),
            new OctaneEnumValue(2, "Custom AOV 3"),
            new OctaneEnumValue(3, "Custom AOV 4"),
            new OctaneEnumValue(4, "Custom AOV 5"),
            new OctaneEnumValue(5, "Custom AOV 6"),
            new OctaneEnumValue(6, "Custom AOV 7"),
            new OctaneEnumValue(7, "Custom AOV 8"),
            new OctaneEnumValue(8, "Custom AOV 9"),
            new OctaneEnumValue(9, "Custom AOV 10"),
            new OctaneEnumValue(10, "Custom AOV 11"),
            new OctaneEnumValue(11, "Custom AOV 12"),
            new OctaneEnumValue(12, "Custom AOV 13"),
            new OctaneEnumValue(13, "Custom AOV 14"),
            new OctaneEnumValue(14, "Custom AOV 15"),
            new OctaneEnumValue(15, "Custom AOV 16"),
            new OctaneEnumValue(16, "Custom AOV 17"),
            new OctaneEnumValue(17, "Custom AOV 18"),
            new OctaneEnumValue(18, "Custom AOV 19"),
            new OctaneEnumValue(19, "Custom AOV 20"),
        };

        /// <summary>Enum items of 130.customAovChannel, 16.customAovChannel, 17.customAovChannel, 18.customAovChannel, 120.customAovChannel, 19.customAovChannel (node type.pin name).</summary>
        private static OctaneEnumValue[] CustomAovChannelValues() => new[]
        {
            new OctaneEnumValue(0, "All"),
            new OctaneEnumValue(1, "Red"),
            new OctaneEnumValue(2, "Green"),
            new OctaneEnumValue(3, "Blue"),
        };

        /// <summary>Enum items of 130.btdf (node type.pin name).</summary>
        private static OctaneEnumValue[] BtdfValues() => new[]
        {
            new OctaneEnumValue(0, "Octane"),
            new OctaneEnumValue(1, "Beckmann"),
            new OctaneEnumValue(2, "GGX"),
            new OctaneEnumValue(5, "Lambertian"),
        };

        /// <summary>Enum items of 16.brdf, 120.brdf (node type.pin name).</summary>
        private static OctaneEnumValue[] BrdfValues2() => new[]
        {
            new OctaneEnumValue(0, "Octane"),
            new OctaneEnumValue(1, "Beckmann"),
            new OctaneEnumValue(2, "GGX"),
            new OctaneEnumValue(6, "GGX (energy preserving)", 11000000),
            new OctaneEnumValue(7, "STD", 11000000),
            new OctaneEnumValue(3, "Ward"),
        };

        /// <summary>Enum items of 18.dispersionMode (node type.pin name).</summary>
        private static OctaneEnumValue[] DispersionModeValues2() => new[]
        {
            new OctaneEnumValue(1, "Abbe number"),
            new OctaneEnumValue(2, "Cauchy formula"),
        };

        /// <summary>Enum items of 34.borderModeU, 34.borderModeV, 35.borderModeU, 35.borderModeV, 36.borderModeU, 36.borderModeV (node type.pin name).</summary>
        private static OctaneEnumValue[] BorderModeUValues() => new[]
        {
            new OctaneEnumValue(0, "Wrap around"),
            new OctaneEnumValue(4, "Mirror", 12000001),
            new OctaneEnumValue(3, "Clamp value", 12000001),
            new OctaneEnumValue(1, "Black color"),
            new OctaneEnumValue(2, "White color"),
        };

        /// <summary>Enum items of 34.borderMode, 35.borderMode, 36.borderMode (node type.pin name).</summary>
        private static OctaneEnumValue[] BorderModeValues() => new[]
        {
            new OctaneEnumValue(0, "Wrap around"),
            new OctaneEnumValue(4, "Mirror"),
            new OctaneEnumValue(3, "Clamp value"),
            new OctaneEnumValue(1, "Black color"),
            new OctaneEnumValue(2, "White color"),
        };

        /// <summary>Enum items of 171.colorSpaceConversion (node type.pin name).</summary>
        private static OctaneEnumValue[] ColorSpaceConversionValues() => new[]
        {
            new OctaneEnumValue(0, "No conversion"),
            new OctaneEnumValue(3, "HSL|RGB to HSL"),
            new OctaneEnumValue(4, "HSL|HSL to RGB"),
            new OctaneEnumValue(1, "HSV|RGB to HSV"),
            new OctaneEnumValue(2, "HSV|HSV to RGB"),
            new OctaneEnumValue(5, "sRGB|Linear sRGB to sRGB"),
            new OctaneEnumValue(6, "sRGB|sRGB to linear sRGB"),
            new OctaneEnumValue(7, "xyY|RGB to xyY"),
            new OctaneEnumValue(8, "xyY|xyY to RGB"),
            new OctaneEnumValue(9, "XYZ|RGB to XYZ"),
            new OctaneEnumValue(10, "XYZ|XYZ to RGB"),
        };

        /// <summary>Enum items of 171.colorChannel (node type.pin name).</summary>
        private static OctaneEnumValue[] ColorChannelValues() => new[]
        {
            new OctaneEnumValue(0, "1", 10020000),
            new OctaneEnumValue(1, "2", 10020000),
            new OctaneEnumValue(2, "3", 10020000),
        };

        /// <summary>Enum items of 50.mode (node type.pin name).</summary>
        private static OctaneEnumValue[] ModeValues() => new[]
        {
            new OctaneEnumValue(0, "Normal vs. eye ray"),
            new OctaneEnumValue(1, "Normal vs. vector 90deg"),
            new OctaneEnumValue(2, "Normal vs. vector 180deg"),
        };

        /// <summary>Enum items of 107.operationType (node type.pin name).</summary>
        private static OctaneEnumValue[] OperationTypeValues() => new[]
        {
            new OctaneEnumValue(0, "Less (A < B)"),
            new OctaneEnumValue(1, "Greater (A > B)"),
            new OctaneEnumValue(2, "Equal (A == B)"),
            new OctaneEnumValue(3, "Not equal (A != B)"),
            new OctaneEnumValue(4, "Less or equal (A <= B)"),
            new OctaneEnumValue(5, "Greater or equal (A >= B)", 11000004),
        };

        /// <summary>Enum items of 334.interpolationType (node type.pin name).</summary>
        private static OctaneEnumValue[] InterpolationTypeValues() => new[]
        {
            new OctaneEnumValue(0, "Linear"),
            new OctaneEnumValue(2, "Smoothstep"),
            new OctaneEnumValue(3, "Smootherstep"),
            new OctaneEnumValue(1, "Steps"),
            new OctaneEnumValue(4, "Posterize"),
        };

        /// <summary>Enum items of 27.rotationOrder (node type.pin name).</summary>
        private static OctaneEnumValue[] RotationOrderValues() => new[]
        {
            new OctaneEnumValue(0, "XYZ"),
            new OctaneEnumValue(1, "XZY"),
            new OctaneEnumValue(2, "YXZ"),
            new OctaneEnumValue(3, "YZX"),
            new OctaneEnumValue(4, "ZXY"),
            new OctaneEnumValue(5, "ZYX"),
        };

        /// <summary>Enum items of 80.levelOfDetail (node type.pin name).</summary>
        private static OctaneEnumValue[] LevelOfDetailValues() => new[]
        {
            new OctaneEnumValue(8, "256x256"),
            new OctaneEnumValue(9, "512x512"),
            new OctaneEnumValue(10, "1024x1024"),
            new OctaneEnumValue(11, "2048x2048"),
            new OctaneEnumValue(12, "4096x4096"),
            new OctaneEnumValue(13, "8192x8192"),
        };

        /// <summary>Enum items of 80.displacementDirection (node type.pin name).</summary>
        private static OctaneEnumValue[] DisplacementDirectionValues() => new[]
        {
            new OctaneEnumValue(2, "Follow geometric normal"),
            new OctaneEnumValue(1, "Follow vertex normal"),
            new OctaneEnumValue(3, "Follow smoothed normal"),
        };

        /// <summary>Enum items of 80.filterType (node type.pin name).</summary>
        private static OctaneEnumValue[] FilterTypeValues() => new[]
        {
            new OctaneEnumValue(0, "None"),
            new OctaneEnumValue(1, "Box"),
            new OctaneEnumValue(2, "Gaussian"),
        };

        /// <summary>Enum items of 97.displacementMapType (node type.pin name).</summary>
        private static OctaneEnumValue[] DisplacementMapTypeValues() => new[]
        {
            new OctaneEnumValue(0, "Vector"),
            new OctaneEnumValue(1, "Height"),
        };

        /// <summary>Enum items of 97.textureSpace (node type.pin name).</summary>
        private static OctaneEnumValue[] TextureSpaceValues() => new[]
        {
            new OctaneEnumValue(0, "Object"),
            new OctaneEnumValue(1, "Tangent"),
        };

        /// <summary>Enum items of 97.inputAxes (node type.pin name).</summary>
        private static OctaneEnumValue[] InputAxesValues() => new[]
        {
            new OctaneEnumValue(0, "+X,+Y,+Z"),
            new OctaneEnumValue(1, "+X,+Z,+Y"),
            new OctaneEnumValue(2, "+X,+Y,-Z"),
        };
    }
}

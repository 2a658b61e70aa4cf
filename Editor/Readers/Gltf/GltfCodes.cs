
namespace MaterialConverter.Readers.Gltf
{
    /// <summary>
    /// Diagnostic codes of the glTF reader (Documentation~/diagnostics-gltf.md). Reader codes are GLTF0xx; the interpreter's
    /// are GLTF1xx (<see cref="MaterialConverter.Interpretation.Gltf.GltfInterpretationCodes"/>). A code never changes meaning.
    /// </summary>
    internal static class GltfCodes
    {
        /// <summary>The file could not be opened or read.</summary>
        public const string FileUnreadable = "GLTF001";
        /// <summary>The JSON is not well formed, nests deeper than the limit, or its root is not an object.</summary>
        public const string InvalidJson = "GLTF002";
        /// <summary>The file, its JSON chunk or an image is larger than the reader's limit.</summary>
        public const string TooLarge = "GLTF003";
        /// <summary>The GLB container is broken: bad header, version, total length, or a chunk running past the end.</summary>
        public const string InvalidGlb = "GLTF004";
        /// <summary>asset.version is missing or not 2.x (glTF 1.0 materials are techniques, not PBR).</summary>
        public const string UnsupportedVersion = "GLTF005";
        /// <summary>A member has the wrong JSON type or shape (a string for a number, three components for four); it is ignored.</summary>
        public const string WrongType = "GLTF006";
        /// <summary>An index (texture, image, sampler, bufferView, buffer, material) points outside its array; the reference is dropped.</summary>
        public const string BadIndex = "GLTF007";
        /// <summary>A material or texture uses an extension this reader does not know; it is ignored.</summary>
        public const string UnknownExtension = "GLTF008";
        /// <summary>Approximated: extensionsRequired names a material extension this reader does not implement; materials are converted without it.</summary>
        public const string RequiredExtension = "GLTF009";
        /// <summary>An external image was not found where its URI points.</summary>
        public const string ImageNotFound = "GLTF010";
        /// <summary>Info: an image URI is remote (http, https, ...); it is never fetched (the graph builder reports the texture missing, OCB001).</summary>
        public const string RemoteImage = "GLTF011";
        /// <summary>An embedded image (data: URI or bufferView) was not extracted because no folder was given.</summary>
        public const string EmbeddedNotExtracted = "GLTF012";
        /// <summary>An embedded image was written to the extraction folder (or an identical file there was reused).</summary>
        public const string ImageExtracted = "GLTF013";
        /// <summary>An embedded image cannot be read: a malformed data: URI, a bufferView outside its buffer, a missing buffer.</summary>
        public const string ImageInvalid = "GLTF014";
        /// <summary>An image is in a format Octane does not load (KTX2 / Basis Universal, DDS).</summary>
        public const string ImageFormat = "GLTF015";
        /// <summary>A material has no name; one was made from its index.</summary>
        public const string UnnamedMaterial = "GLTF016";
        /// <summary>The file defines material variants (KHR_materials_variants); they are listed.</summary>
        public const string Variants = "GLTF017";
        /// <summary>The JSON starts with a byte-order mark, which glTF forbids; it was skipped.</summary>
        public const string ByteOrderMark = "GLTF018";
        /// <summary>The file defines no materials: its meshes use the glTF default material.</summary>
        public const string NoMaterials = "GLTF019";
        /// <summary>An extracted image could not be written (our own output failed).</summary>
        public const string ExtractionFailed = "GLTF020";
        /// <summary>Info: extensionsRequired names an image-format extension (KTX2, WebP, AVIF, DDS); each image only in that format is a GLTF015.</summary>
        public const string RequiredImageFormat = "GLTF030";
    }
}


namespace MaterialConverter.Octane.Building
{
    /// <summary>Diagnostic codes of the Octane graph builder (Documentation~/diagnostics.md).</summary>
    internal static class OctaneBuildCodes
    {
        /// <summary>A texture the source names was not found on disk; the channel keeps its constant part.</summary>
        public const string MissingTexture = "OCB001";
        /// <summary>The target material has no pin for a channel (e.g. specular colour on Universal); the channel is dropped.</summary>
        public const string NoPinForChannel = "OCB002";
        /// <summary>A value was outside what the Octane pin accepts and was clamped.</summary>
        public const string ValueClamped = "OCB003";
        /// <summary>A pin takes constants only (PT_FLOAT) but the source gave a texture; the constant part is used.</summary>
        public const string TextureOnConstantPin = "OCB004";
        /// <summary>A DirectX (Y-) normal map: its green channel is flipped with a Channel inverter node.</summary>
        public const string NormalGreenFlipped = "OCB006";
        /// <summary>The material name holds characters XML cannot carry; they were replaced.</summary>
        public const string NameSanitised = "OCB007";
        /// <summary>Double-sidedness is a geometry property in Octane; nothing is written for it.</summary>
        public const string DoubleSidedIgnored = "OCB008";
        // OCB009 (normal strength ignored) is retired: the strength is written as the normal image's power.
        /// <summary>
        /// Approximated: the target Octane version lacks a node type, pin or enum value the graph would use, and what was
        /// written instead changes the look; the message names both.
        /// </summary>
        public const string NotInTargetVersion = "OCB010";
        /// <summary>A rotated, unevenly scaled UV transform: Octane's placement cannot undo scale-then-rotate exactly.</summary>
        public const string UvTransformApproximated = "OCB011";
        /// <summary>Info: the target Octane version lacks a node type, pin or enum value, and the graph says the same thing without it (split from OCB010).</summary>
        public const string ExactInTargetVersion = "OCB020";
    }
}

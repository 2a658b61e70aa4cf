
namespace MaterialConverter.Readers.UnityMaterial
{
    /// <summary>What an object reference of a serialized material (a PPtr) holds, as the editor sees it.</summary>
    public enum UnityReferenceState
    {
        /// <summary>Nothing (fileID 0): an empty slot, or no shader.</summary>
        None,
        /// <summary>An object Unity loaded.</summary>
        Loaded,
        /// <summary>A reference to an object Unity cannot load (the Inspector's "Missing"): its asset was deleted or never imported.</summary>
        Missing,
    }
}

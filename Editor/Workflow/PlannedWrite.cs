using System;
using System.Globalization;
using MaterialConverter.Model.Options;
using MaterialConverter.Pipeline;

namespace MaterialConverter.Workflow
{
    /// <summary>
    /// One file Apply will create, update or leave: the <c>.ocs</c> graph (whose bytes the plan already holds, so its hash
    /// is known in advance) or a Unity material (which Unity serialises, so its hash is only known once written).
    /// </summary>
    public sealed class PlannedWrite
    {
        public PlannedWrite(ScannedItem item, OutputKind kind, string path, WriteAction action, byte[]? bytes, MaterialOverrides options)
        {
            Item = item;
            Kind = kind;
            Path = path;
            Action = action;
            Bytes = bytes;
            Options = options;
        }

        public ScannedItem Item { get; }
        public OutputKind Kind { get; }
        /// <summary>Project-relative path.</summary>
        public string Path { get; }
        public WriteAction Action { get; }
        /// <summary>The file's content for an <c>.ocs</c>; null for a Unity material.</summary>
        public byte[]? Bytes { get; }
        /// <summary>The options the material was converted with, every member set, for the manifest.</summary>
        public MaterialOverrides Options { get; }

        /// <summary>True when Apply writes the file (create, update, or replace after a backup).</summary>
        public bool Writes => Action == WriteAction.Create || Action == WriteAction.Update || Action == WriteAction.OverwriteAfterBackup;
        /// <summary>True when the file exists after Apply: written now, or already there (unchanged, or an edited copy left alone).</summary>
        public bool ExistsAfterApply => Writes || Action == WriteAction.Unchanged || Action == WriteAction.SkipEdited;

        /// <summary>The manifest's record of this file once Apply has written it, with the hash of the bytes now on disk.</summary>
        public ManifestEntry Written(string hash, DateTime writtenUtc, string? graphHash = null) => new ManifestEntry
        {
            Path = Path,
            Kind = Kind,
            Item = Item.Key,
            Source = Item.SourceAssetPath,
            Material = Item.MaterialName,
            Options = Options,
            Hash = hash,
            GraphHash = graphHash,
            WrittenUtc = writtenUtc.ToUniversalTime().ToString("o", CultureInfo.InvariantCulture),
        };

        public override string ToString() => Action + " " + Path;
    }
}

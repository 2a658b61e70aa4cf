using System;
using System.Collections.Generic;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.IO;
using MaterialConverter.Readers.Fbx;

namespace MaterialConverter.Pipeline
{
    /// <summary>
    /// The package's own FBX reader (<see cref="FbxReader"/>) behind <see cref="IFbxMaterialReader"/>: streamed from disk on
    /// the physical file system, read whole through any other <see cref="IFileSystem"/> (tests, in-memory projects).
    /// </summary>
    internal sealed class BuiltInFbxMaterialReader : IFbxMaterialReader
    {
        private static readonly string[] s_NothingUnread = new string[0];
        private readonly IFileSystem m_FileSystem;

        public BuiltInFbxMaterialReader(IFileSystem? fileSystem = null)
        {
            m_FileSystem = fileSystem ?? PhysicalFileSystem.Instance;
        }

        public string Name => "built-in reader";

        public IReadOnlyCollection<string> TextureOptionsNotRead => s_NothingUnread;

        public FbxReadResult Read(string path, FbxReaderOptions options)
        {
            if (m_FileSystem is PhysicalFileSystem) return FbxReader.ReadFile(path, options);
            byte[] bytes;
            try
            {
                bytes = m_FileSystem.ReadAllBytes(path);
            }
            catch (Exception e) when (FileErrors.IsFileSystemError(e))
            {
                var failed = new FbxReadResult(path);
                failed.Diagnostics.Add(Severity.Error, FbxCodes.IoError, new SourceLocation(path), "The file could not be read: " + e.Message, "nothing read");
                return failed;
            }
            return FbxReader.Read(bytes, path, options);
        }
    }
}

using System.IO;
using System.Text;
using MaterialConverter.Model.IO;
using MaterialConverter.Pipeline;
using MaterialConverter.Workflow;

namespace MaterialConverter.Editor.Integration
{
    /// <summary>
    /// Where the project's <see cref="ConversionManifest"/> lives: <c>ProjectSettings/OctaneMaterialConverterManifest.json</c>,
    /// beside the settings and outside Assets (Unity imports nothing there). Saved through a temporary file, so a crash
    /// never leaves half a manifest, which would make every output look like the user's.
    /// </summary>
    public static class ManifestStore
    {
        public const string RelativePath = "ProjectSettings/OctaneMaterialConverterManifest.json";

        public static string FullPath => Path.Combine(UnityProject.Root, RelativePath);

        public static ConversionManifest Load()
        {
            var path = FullPath;
            return ConversionManifest.FromJson(File.Exists(path) ? File.ReadAllText(path) : null);
        }

        public static void Save(ConversionManifest manifest)
        {
            var path = FullPath;
            AtomicFile.Write(path, new UTF8Encoding(false).GetBytes(manifest.ToJson()));
        }
    }
}

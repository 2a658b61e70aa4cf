using System;
using System.IO;

namespace MaterialConverter.Model.IO
{
    /// <summary>
    /// The one way outputs reach disk: the bytes go to a hidden, uniquely named temporary file beside the target, which then
    /// replaces the target in one rename. A reader never sees a partial file, and a failure leaves any old file unchanged
    /// (the temporary file is removed). I/O errors are the caller's to report.
    /// </summary>
    public static class AtomicFile
    {
        /// <param name="durable">
        /// True to flush the bytes to the disk before the rename, so a power cut cannot leave the new name on an empty file:
        /// for what a user keeps (graphs, materials, the manifest that vouches for them). False for what a run draws again
        /// (report pages, swatches), where the flush would be most of the cost of writing thousands of small files.
        /// </param>
        public static void Write(string path, byte[] bytes, bool durable = true)
        {
            var target = Path.GetFullPath(path);
            var folder = Path.GetDirectoryName(target) ?? ".";
            var temporary = Path.Combine(folder, "." + Path.GetFileName(target) + "." + Guid.NewGuid().ToString("N") + ".tmp");
            try
            {
                using (var stream = new FileStream(temporary, FileMode.CreateNew, FileAccess.Write, FileShare.None))
                {
                    stream.Write(bytes, 0, bytes.Length);
                    stream.Flush(durable);
                }
                if (File.Exists(target)) File.Replace(temporary, target, null);
                else File.Move(temporary, target);
            }
            finally
            {
                TryDelete(temporary);
            }
        }

        private static void TryDelete(string path)
        {
            try
            {
                if (File.Exists(path)) File.Delete(path);
            }
            catch (Exception e) when (e is IOException || e is UnauthorizedAccessException)
            {
                // Hidden and uniquely named: leaving it behind is harmless.
            }
        }
    }
}

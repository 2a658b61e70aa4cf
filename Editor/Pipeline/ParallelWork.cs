using System;
using System.Collections.Concurrent;
using System.Collections.Generic;
using System.Threading.Tasks;

namespace MaterialConverter.Pipeline
{
    /// <summary>
    /// How the core spreads its work over threads, for the command line and the editor window alike: each item (a file, a
    /// material) is taken by the next free thread, one at a time, so long and short items even out; results are kept by
    /// index, so their order is the input's whatever the timing; with one job everything runs on the caller's thread, in
    /// order. The work itself must touch only its own item and thread-safe shared state (never a Unity API): an item that
    /// cannot (a file the editor's Unity material reader reads) is named by <c>onAnyThread</c> and done on the caller's thread.
    /// </summary>
    public static class ParallelWork
    {
        /// <summary>The jobs a run uses when the user names none: every core.</summary>
        public static int DefaultJobs => Environment.ProcessorCount;

        /// <summary>
        /// <paramref name="work"/> for 0 .. <paramref name="count"/> - 1 on up to <paramref name="jobs"/> threads; the results by
        /// index. Items <paramref name="onAnyThread"/> says no to are done afterwards on the caller's thread, in order.
        /// </summary>
        public static T[] Map<T>(int count, int jobs, Func<int, T> work, Func<int, bool>? onAnyThread = null)
        {
            var results = new T[count];
            if (jobs <= 1 || count <= 1)
            {
                for (var i = 0; i < count; i++) results[i] = work(i);
                return results;
            }
            var here = new List<int>();
            var anywhere = new List<int>(count);
            for (var i = 0; i < count; i++) (onAnyThread == null || onAnyThread(i) ? anywhere : here).Add(i);
            Parallel.ForEach(Partitioner.Create(anywhere, EnumerablePartitionerOptions.NoBuffering), Options(jobs), i => results[i] = work(i));
            foreach (var i in here) results[i] = work(i);
            return results;
        }

        /// <summary><paramref name="work"/> for every item on up to <paramref name="jobs"/> threads.</summary>
        public static void ForEach<T>(IList<T> items, int jobs, Action<T> work)
        {
            if (jobs <= 1 || items.Count <= 1)
            {
                foreach (var item in items) work(item);
                return;
            }
            Parallel.ForEach(Partitioner.Create(items, EnumerablePartitionerOptions.NoBuffering), Options(jobs), work);
        }

        private static ParallelOptions Options(int jobs) => new ParallelOptions { MaxDegreeOfParallelism = jobs };
    }
}

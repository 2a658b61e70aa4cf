using System;
using System.Collections.Generic;

namespace MaterialConverter.Preview
{
    /// <summary>
    /// Remembers images (and every failure) by path, so a texture shared by many materials, and by the source and converted
    /// swatch of each, is decoded once, however many threads ask for it at the same time (the others wait for the one
    /// decoding). Images are reduced to the texels a swatch needs as they come in, and kept within a memory budget counted
    /// from what each image really holds (pixels, texel levels, slope maps), least recently used first out; an evicted
    /// image is decoded again when asked for again. Thread-safe: one per run.
    /// </summary>
    public sealed class CachingTextureSource : ITextureSource
    {
        /// <summary>
        /// The default budget: some 500 maps of 512 pixels or more, each reduced for a 128-pixel swatch to 256 x 256 bytes
        /// (256 KB, sampled as they are; a tiled map's coarser float levels a third as much again).
        /// </summary>
        public const long DefaultBudgetBytes = 128L << 20;

        private readonly ITextureSource m_Inner;
        private readonly long m_Budget;
        private readonly int m_TexelsNeeded;
        private readonly object m_Lock = new object();
        private readonly Dictionary<string, Entry> m_Entries = new Dictionary<string, Entry>(StringComparer.Ordinal);
        /// <summary>Decoded images, most recently used first; failures are not in it and never evicted.</summary>
        private readonly LinkedList<Entry> m_Recent = new LinkedList<Entry>();
        /// <summary>The sum of <see cref="Entry.Counted"/> over <see cref="m_Recent"/>.</summary>
        private long m_Kept;

        /// <param name="texelsNeeded">The texels each side of an image keeps (<see cref="SwatchOptions.TexelsNeeded"/>); 0 keeps what the source gives.</param>
        public CachingTextureSource(ITextureSource inner, long budgetBytes = DefaultBudgetBytes, int texelsNeeded = 0)
        {
            m_Inner = inner;
            m_Budget = Math.Max(0, budgetBytes);
            m_TexelsNeeded = texelsNeeded;
        }

        public TextureImage? Load(string path, out string? problem)
        {
            Entry entry;
            lock (m_Lock)
            {
                if (!m_Entries.TryGetValue(path, out entry!))
                {
                    entry = new Entry(path);
                    m_Entries[path] = entry;
                }
                else if (entry.Node.List != null)
                {
                    m_Recent.Remove(entry.Node);
                    m_Recent.AddFirst(entry.Node);
                }
            }
            var image = entry.Get(m_Inner, m_TexelsNeeded, out problem);
            if (image != null) Keep(entry);
            return image;
        }

        /// <summary>Puts a decoded image in front of the queue and evicts from the back while the cache is over budget.</summary>
        private void Keep(Entry entry)
        {
            lock (m_Lock)
            {
                if (entry.Node.List == null)
                {
                    if (!m_Entries.TryGetValue(entry.Path, out var current) || current != entry) return;
                    m_Recent.AddFirst(entry.Node);
                }
                // An image grows as its levels and slope maps are built: what it holds is counted again each time it is asked for.
                var bytes = entry.Bytes;
                m_Kept += bytes - entry.Counted;
                entry.Counted = bytes;
                while (m_Kept > m_Budget && m_Recent.Count > 1)
                {
                    var oldest = m_Recent.Last!.Value;
                    m_Kept -= oldest.Counted;
                    m_Recent.RemoveLast();
                    m_Entries.Remove(oldest.Path);
                }
            }
        }

        /// <summary>One path: decoded at most once, by the first caller; later callers wait for it and share the outcome.</summary>
        private sealed class Entry
        {
            private bool m_Done;
            private TextureImage? m_Image;
            private string? m_Problem;

            public Entry(string path)
            {
                Path = path;
                Node = new LinkedListNode<Entry>(this);
            }

            public string Path { get; }
            public LinkedListNode<Entry> Node { get; }
            public long Bytes => m_Image?.Bytes ?? 0;
            /// <summary>What the cache counted for this image when it was last asked for (guarded by the cache's lock).</summary>
            public long Counted { get; set; }

            public TextureImage? Get(ITextureSource inner, int texelsNeeded, out string? problem)
            {
                lock (this)
                {
                    if (!m_Done)
                    {
                        var image = inner.Load(Path, out var why);
                        m_Image = texelsNeeded > 0 ? image?.Reduced(texelsNeeded) : image;
                        m_Problem = image == null ? why ?? "it could not be read" : null;
                        m_Done = true;
                    }
                    problem = m_Problem;
                    return m_Image;
                }
            }
        }
    }
}

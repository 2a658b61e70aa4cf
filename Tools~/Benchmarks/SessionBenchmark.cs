using System;
using System.IO;
using BenchmarkDotNet.Attributes;
using MaterialConverter.Pipeline;
using MaterialConverter.Workflow;

namespace MaterialConverter.Benchmarks
{
    /// <summary>
    /// The converter window's view model (<see cref="ConverterSession"/>) over 5,000 materials: 50 MTL libraries of 100
    /// materials each in a project on disk, with the textures they name. What the window does: a scan (read, convert,
    /// build the rows), the output layout after it (no file hashed: the manifest is empty), and per keystroke in the search
    /// field a filter and sort of the rows in memory. Targets: a keystroke well under a frame (16 ms); a scan of 5,000
    /// materials within a second.
    /// </summary>
    [MemoryDiagnoser]
    public class SessionBenchmark
    {
        public const int Libraries = 50;
        public const int MaterialsPerLibrary = 100;

        private string m_Root = "";
        private ConverterSession m_Session = null!;
        private readonly ConversionManifest m_Manifest = new ConversionManifest();
        private readonly PlanContext m_Context = new PlanContext();
        private int m_Keystroke;

        private static readonly string[] s_Typed = { "m", "ma", "mat", "mate", "mater", "materi", "materia", "material", "material_", "material_4", "material_42", "lib_3 material_42" };

        [GlobalSetup]
        public void Setup()
        {
            m_Root = Path.Combine(Path.GetTempPath(), "matconv-session-bench-" + Guid.NewGuid().ToString("N"));
            var models = Path.Combine(m_Root, "Assets", "Models");
            var textures = Path.Combine(models, "textures");
            Directory.CreateDirectory(textures);
            for (var i = 0; i < 13; i++) File.WriteAllBytes(Path.Combine(textures, "albedo_" + i + ".png"), new byte[] { 0x89, 0x50, 0x4E, 0x47 });
            foreach (var name in new[] { "height", "mask", "glow", "rough", "normal" }) File.WriteAllBytes(Path.Combine(textures, name + ".png"), new byte[] { 0x89, 0x50, 0x4E, 0x47 });
            var library = SyntheticMtl.Make(MaterialsPerLibrary);
            for (var i = 0; i < Libraries; i++) File.WriteAllText(Path.Combine(models, "lib_" + i + ".mtl"), library);
            m_Session = new ConverterSession(new RunnerSourceConverter(), m_Root.Replace('\\', '/'));
            m_Session.AddInputs(new[] { "Assets/Models" });
            m_Session.Scan();
            if (m_Session.Items.Count != Libraries * MaterialsPerLibrary) throw new InvalidOperationException(m_Session.Items.Count + " items scanned");
            m_Session.RefreshOutputs(m_Manifest, m_Context);
        }

        [GlobalCleanup]
        public void Cleanup() => Directory.Delete(m_Root, true);

        [Benchmark(Description = "scan 5,000 materials (50 MTL files): read, convert, rows")]
        public int Scan()
        {
            m_Session.Scan();
            return m_Session.Items.Count;
        }

        [Benchmark(Description = "output layout of 5,000 rows after a scan (nothing hashed)")]
        public int Layout()
        {
            m_Session.RefreshOutputs(m_Manifest, m_Context);
            return m_Session.Items.Count;
        }

        [Benchmark(Description = "one search keystroke: filter + sort 5,000 rows in memory")]
        public int Keystroke()
        {
            m_Session.Filter.Search = s_Typed[m_Keystroke++ % s_Typed.Length];
            return m_Session.Visible().Count;
        }

        [Benchmark(Description = "sort 5,000 rows by material name, no filter")]
        public int SortByMaterial()
        {
            m_Session.Filter.Search = "";
            m_Session.Sort = SortColumn.Material;
            var count = m_Session.Visible().Count;
            m_Session.Sort = SortColumn.Source;
            return count;
        }
    }
}

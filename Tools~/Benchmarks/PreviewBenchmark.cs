using System.Collections.Generic;
using System.Linq;
using System.Text;
using BenchmarkDotNet.Attributes;
using BenchmarkDotNet.Engines;
using MaterialConverter.Interpretation.Mtl;
using MaterialConverter.Model.Options;
using MaterialConverter.Pipeline;
using MaterialConverter.Preview;
using MaterialConverter.Readers.Mtl;
using MaterialConverter.Report;

namespace MaterialConverter.Benchmarks
{
    /// <summary>
    /// One 128 x 128 swatch pair with textures (target: at most 5 ms on one core): a classic MTL material with map_Kd,
    /// map_Ks, map_d and bump drawn as Blinn-Phong, and its conversion drawn as Universal from the built graph, plus the CIEDE2000 comparison.
    /// Textures are 512 x 512 procedural images, already decoded (decoding is once per file per run, not per swatch).
    /// </summary>
    [MemoryDiagnoser]
    public class SwatchPairBenchmark
    {
        private MaterialResult m_Result = null!;
        private readonly ITextureSource m_Textures = new CachingTextureSource(new BenchTextures());
        private readonly PreviewSettings m_Settings = new PreviewSettings();

        [GlobalSetup]
        public void Setup()
        {
            const string mtl = "newmtl textured\nKd 1 1 1\nKs 0.5 0.5 0.5\nNs 120\nd 0.9\nillum 2\n"
                + "map_Kd -s 2 2 1 albedo.png\nmap_Ks spec.png\nmap_d -imfchan m mask.png\nbump -bm 0.5 height.png\n";
            var source = MtlReader.Read(mtl, "bench.mtl").Materials[0];
            foreach (var texture in source.Textures) texture.ResolvedPath = "/bench/" + texture.PathAsWritten;
            m_Result = MaterialConversion.Convert(source, EffectiveOptions.Defaults, MtlInterpreter.Interpret);
            m_Result.AddPreview(m_Textures, m_Settings);
        }

        [Benchmark(Description = "128x128 pair with 4 textures: source + converted swatch")]
        public int RenderPair()
        {
            var source = SourceSwatchRenderer.Default.Render(m_Result.Source, m_Textures, m_Settings.Swatch)!;
            var converted = SwatchRenderer.Render(m_Result.Build.Graph, m_Textures, m_Settings.Swatch);
            return source.Rgba[0] + converted.Rgba[0];
        }

        [Benchmark(Description = "the converted material read back from its built graph")]
        public int ReadGraph() => OctaneGraphAppearance.Read(m_Result.Build.Graph).Notes.Count;

        [Benchmark(Description = "128x128 pair with 4 textures + CIEDE2000 difference")]
        public double PreviewMaterial() => m_Result.AddPreview(m_Textures, m_Settings).Difference!.Mean;
    }

    /// <summary>
    /// The 1,000-material report (target: under 30 s): read the synthetic library, convert every material, preview it
    /// (both swatches and the difference, with textures) and build report.html's pages as strings, on one thread. What
    /// matconv does over a library on disk, on every core and with real decoding, is <see cref="ScaleBenchmark"/>'s.
    /// </summary>
    [MemoryDiagnoser]
    [SimpleJob(RunStrategy.Monitoring, launchCount: 1, warmupCount: 1, iterationCount: 3)]
    public class ThousandMaterialReportBenchmark
    {
        private byte[] m_Bytes = new byte[0];

        [GlobalSetup]
        public void Setup() => m_Bytes = Encoding.UTF8.GetBytes(SyntheticMtl.Make(MtlToOcsBenchmark.Materials));

        [Benchmark(Description = "read + convert + preview + report.html, 1,000 materials")]
        public int Report()
        {
            var library = MtlReader.Read(m_Bytes, "bench.mtl");
            var textures = new CachingTextureSource(new BenchTextures());
            var settings = new PreviewSettings();
            var file = new FileResult("bench.mtl", "mtl");
            foreach (var material in library.Materials)
            {
                foreach (var texture in material.Textures) texture.ResolvedPath = "/bench/" + texture.PathAsWritten;
                var result = MaterialConversion.Convert(material, EffectiveOptions.Defaults, MtlInterpreter.Interpret);
                result.AddPreview(textures, settings);
                file.Materials.Add(result);
            }
            var outputs = file.Materials.ToDictionary(m => m, m => "bench/" + m.Source.Name + ".ocs");
            var length = 0;
            var report = new HtmlReportWriter(HtmlReport.DefaultTitle, "report_files", (name, page) => length += page.Length);
            report.Add(file, outputs);
            return length + report.Finish().Length;
        }
    }
}

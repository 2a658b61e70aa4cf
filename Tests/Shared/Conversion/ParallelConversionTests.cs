using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Options;
using MaterialConverter.Pipeline;
using NUnit.Framework;

namespace MaterialConverter.Tests.Conversion
{
    /// <summary>The runner's parallel path and report.json written in pieces, against the one-thread path and the whole report.</summary>
    [TestFixture]
    public class ParallelConversionTests
    {
        private static InMemoryFileSystem Library(int files)
        {
            var fileSystem = new InMemoryFileSystem();
            for (var f = 0; f < files; f++)
            {
                var mtl = "";
                for (var m = 0; m < 5; m++)
                    mtl += "newmtl m" + m + "\nKd 0." + (f % 9 + 1) + " 0.2 0.3\nNs " + (f * 10 + m) + "\nmap_Kd tex" + m + ".png\n" + (m == 2 ? "d 0.5\nbogus 1 2\n" : "");
                fileSystem.AddFile("/lib/f" + f + "/model.mtl", mtl).AddFile("/lib/f" + f + "/model.obj", "mtllib model.mtl\nusemtl m1\nf 1 2 3\n");
                if (f % 2 == 0) fileSystem.AddFile("/lib/f" + f + "/tex1.png", new byte[] { 0x89, 0x50, 0x4E, 0x47 });
            }
            return fileSystem;
        }

        private static List<FileResult> Convert(int jobs, int files, out List<string> visited)
        {
            var runner = new ConversionRunner(new ConversionOptions(), Library(files));
            var plan = runner.Plan(new[] { "/lib" }, new DiagnosticBag());
            var seen = new System.Collections.Concurrent.ConcurrentBag<string>();
            var results = runner.ConvertAll(plan, jobs, (file, material) => seen.Add(file.DisplayPath + "#" + material.Source.Name)).ToList();
            visited = seen.OrderBy(s => s, StringComparer.Ordinal).ToList();
            return results;
        }

        private static string Text(List<FileResult> files)
        {
            var report = ConversionReport.ToText(ConversionReport.Build(files, new Dictionary<MaterialResult, string>(), TimeSpan.Zero));
            // Timings differ from run to run; everything else must not.
            return System.Text.RegularExpressions.Regex.Replace(report, "\"(\\w*Ms|ms)\": [0-9.E+-]+", "\"$1\": 0");
        }

        [Test]
        public void GivenManyFiles_WhenConvertedOnOneThreadAndOnFour_ThenTheResultsAndTheirOrderAreTheSame()
        {
            var one = Convert(1, 23, out var visitedOne);
            var four = Convert(4, 23, out var visitedFour);
            Assert.That(four.Select(f => f.DisplayPath), Is.EqualTo(one.Select(f => f.DisplayPath)));
            Assert.That(one.Select(f => f.DisplayPath).Take(3), Is.EqualTo(new[] { "f0/model.obj", "f1/model.obj", "f10/model.obj" }));
            Assert.That(Text(four), Is.EqualTo(Text(one)));
            Assert.That(visitedOne, Has.Count.EqualTo(23 * 5), "every material given to the per-material step once");
            Assert.That(visitedFour, Is.EqualTo(visitedOne));
        }

        [Test]
        public void GivenItemsBoundToTheCallersThread_WhenMappedOnFourJobs_ThenTheyRunOnItAndTheRestDoNotWait()
        {
            var caller = System.Threading.Thread.CurrentThread.ManagedThreadId;
            var threads = ParallelWork.Map(40, 4, i => System.Threading.Thread.CurrentThread.ManagedThreadId, i => i % 10 != 3);
            for (var i = 3; i < 40; i += 10) Assert.That(threads[i], Is.EqualTo(caller), "item " + i);
            Assert.That(ParallelWork.Map(40, 4, i => i * i, i => i % 2 == 0), Is.EqualTo(Enumerable.Range(0, 40).Select(i => i * i)));
        }

        [Test]
        public void GivenAThreadBoundUnityMaterialReader_WhenAPlanIsConvertedOnFourJobs_ThenItsFilesAreReadOnTheCallersThreadInPlanOrder()
        {
            var fileSystem = Library(6);
            for (var i = 0; i < 5; i++) fileSystem.AddFile("/lib/m" + i + ".mat", "%YAML 1.1");
            var reader = new ThreadBoundReader();
            var runner = new ConversionRunner(new ConversionOptions(), fileSystem) { UnityMaterials = reader };
            var plan = runner.Plan(new[] { "/lib" }, new DiagnosticBag());
            var files = runner.ConvertAll(plan, 4).ToList();
            Assert.That(files.Select(f => f.Path), Is.EqualTo(plan));
            Assert.That(reader.Threads, Has.Count.EqualTo(5));
            Assert.That(reader.Threads, Has.All.EqualTo(System.Threading.Thread.CurrentThread.ManagedThreadId));
        }

        private sealed class ThreadBoundReader : MaterialConverter.Readers.UnityMaterial.IUnityMaterialFileReader
        {
            public List<int> Threads { get; } = new List<int>();

            public bool ReadsOnAnyThread => false;

            public MaterialConverter.Readers.UnityMaterial.UnityMaterialFile Read(string path)
            {
                Threads.Add(System.Threading.Thread.CurrentThread.ManagedThreadId);
                return new MaterialConverter.Readers.UnityMaterial.UnityMaterialFile(path);
            }
        }

        [TestCase(7)]
        [TestCase(1)]
        [TestCase(0)]
        public void GivenAReport_WhenWrittenAFileAtATime_ThenItIsTheSameTextAsTheWholeReport(int count)
        {
            var files = Convert(2, count, out _);
            var outputs = new Dictionary<MaterialResult, string>();
            if (count > 1) outputs[files[1].Materials[2]] = "f1/m2.ocs";
            var total = TimeSpan.FromMilliseconds(1234.5);
            var whole = ConversionReport.ToText(ConversionReport.Build(files, outputs, total));
            var entries = new StringWriter();
            var writer = new ConversionReportWriter(entries);
            foreach (var file in files) writer.Add(file, outputs);
            var report = new StringWriter();
            writer.Finish(report, total, new StringReader(entries.ToString()));
            Assert.That(report.ToString(), Is.EqualTo(whole));
        }
    }
}

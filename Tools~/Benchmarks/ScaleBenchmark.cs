using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.Globalization;
using System.IO;
using System.Linq;

namespace MaterialConverter.Benchmarks
{
    /// <summary>
    /// matconv over generated asset libraries (<see cref="SyntheticLibrary"/>), each run a fresh process timed by
    /// <c>/usr/bin/time</c> for wall time and peak resident memory, as a user runs it. Issue 15's targets, on 2 cores:
    /// 1,000 materials over 200 shared textures with previews and report in at most 12 s; 200 materials with 1,000 distinct
    /// textures in at most 4 s; at most 600 MB at 1,000 materials and 800 MB at 10,000; a re-run over unchanged inputs
    /// (the cache) under 2 s; all cores at least 1.8x one (measured both as one core, <c>taskset -c 0</c>, and as one
    /// thread on every core, <c>--jobs 1</c>). Not a test: it prints figures, it asserts nothing.
    /// Usage: <c>scale DIR [--matconv PATH/matconv.dll] [--only NAME] [-- extra matconv arguments]</c>.
    /// </summary>
    public static class ScaleBenchmark
    {
        private sealed class Case
        {
            public Case(string name, string library, bool fresh, params string[] arguments)
            {
                Name = name;
                Library = library;
                Fresh = fresh;
                Arguments = arguments;
            }

            /// <summary>True to run the process on one core (<c>taskset -c 0</c>): the runtime's own threads share it too.</summary>
            public bool OneCore { get; set; }

            public string Name { get; }
            public string Library { get; }
            /// <summary>True to start from an empty output folder (and so an empty cache); false re-runs over the last output.</summary>
            public bool Fresh { get; }
            public string[] Arguments { get; }
        }

        public static int Run(string root, string[] args)
        {
            var matconv = Option(args, "--matconv") ?? FindMatconv();
            var only = Option(args, "--only");
            var split = Array.IndexOf(args, "--");
            var extra = split >= 0 ? args.Skip(split + 1).ToArray() : Array.Empty<string>();
            if (matconv == null || !File.Exists(matconv))
            {
                Console.Error.WriteLine("matconv.dll not found: build it (dotnet build Tools~/Cli -c Release) or pass --matconv PATH");
                return 2;
            }
            var libraries = new Dictionary<string, (int Materials, int Textures, int Files)>
            {
                ["lib-1000"] = (1000, 200, 10),
                ["lib-200x1000"] = (200, 1000, 2),
                ["lib-10000"] = (10000, 200, 100),
            };
            var cases = new List<Case>
            {
                new Case("1,000 materials, 200 textures, previews + report", "lib-1000", true, "--report", "report.html"),
                new Case("  the same, second run (unchanged inputs)", "lib-1000", false, "--report", "report.html"),
                new Case("  the same, one core (taskset -c 0)", "lib-1000", true, "--report", "report.html") { OneCore = true },
                new Case("  the same, one thread (--jobs 1)", "lib-1000", true, "--report", "report.html", "--jobs", "1"),
                new Case("  previews, no report", "lib-1000", true),
                new Case("  --no-preview", "lib-1000", true, "--no-preview"),
                new Case("200 materials, 1,000 distinct textures, previews + report", "lib-200x1000", true, "--report", "report.html"),
                new Case("  the same, one core (taskset -c 0)", "lib-200x1000", true, "--report", "report.html") { OneCore = true },
                new Case("  the same, one thread (--jobs 1)", "lib-200x1000", true, "--report", "report.html", "--jobs", "1"),
                new Case("10,000 materials, 200 textures, previews + report", "lib-10000", true, "--report", "report.html"),
            };
            Console.WriteLine("| case | wall s | peak MB | report.html MB |");
            Console.WriteLine("|---|---|---|---|");
            foreach (var c in cases)
            {
                if (only != null && c.Library != only) continue;
                var spec = libraries[c.Library];
                var library = Path.Combine(root, c.Library);
                SyntheticLibrary.Write(library, spec.Materials, spec.Textures, spec.Files);
                var output = Path.Combine(root, c.Library + "-out");
                if (c.Fresh && Directory.Exists(output)) Directory.Delete(output, true);
                var arguments = new List<string> { "-f", "%e %M" };
                if (c.OneCore) arguments.AddRange(new[] { "taskset", "-c", "0" });
                arguments.AddRange(new[] { "dotnet", matconv, "convert", library, "--out", output, "--quiet" });
                arguments.AddRange(c.Arguments);
                arguments.AddRange(extra);
                var start = new ProcessStartInfo("/usr/bin/time") { RedirectStandardError = true, RedirectStandardOutput = true };
                foreach (var a in arguments) start.ArgumentList.Add(a);
                using var process = Process.Start(start)!;
                process.StandardOutput.ReadToEnd();
                var errors = process.StandardError.ReadToEnd().TrimEnd().Split('\n');
                process.WaitForExit();
                var figures = errors[errors.Length - 1].Split(' ');
                var seconds = double.Parse(figures[0], CultureInfo.InvariantCulture);
                var peakMb = long.Parse(figures[1], CultureInfo.InvariantCulture) / 1024.0;
                var html = Path.Combine(output, "report.html");
                var htmlMb = c.Arguments.Contains("report.html") && File.Exists(html) ? (new FileInfo(html).Length / 1048576.0).ToString("0.0", CultureInfo.InvariantCulture) : "–";
                Console.WriteLine("| " + c.Name + " | " + seconds.ToString("0.00", CultureInfo.InvariantCulture) + " | " + peakMb.ToString("0", CultureInfo.InvariantCulture)
                    + " | " + htmlMb + " |");
                if (process.ExitCode > 1) Console.WriteLine("  (matconv exited " + process.ExitCode + ": " + string.Join(" / ", errors.Take(errors.Length - 1).Take(3)) + ")");
            }
            return 0;
        }

        private static string? Option(string[] args, string name)
        {
            var i = Array.IndexOf(args, name);
            return i >= 0 && i + 1 < args.Length ? args[i + 1] : null;
        }

        /// <summary>The Release build of the CLI beside this benchmark, in the repository's tree.</summary>
        private static string? FindMatconv()
        {
            var folder = AppContext.BaseDirectory;
            while (folder != null && !File.Exists(Path.Combine(folder, "package.json"))) folder = Path.GetDirectoryName(folder.TrimEnd(Path.DirectorySeparatorChar));
            return folder == null ? null : Path.Combine(folder, "Tools~", "Cli", "bin", "Release", "net10.0", "matconv.dll");
        }
    }
}

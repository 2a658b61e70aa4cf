using System;
using System.Collections.Generic;
using System.CommandLine;
using System.Diagnostics;
using System.IO;
using System.Linq;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Options;
using MaterialConverter.Octane.Io;
using MaterialConverter.Pipeline;
using MaterialConverter.Report;
using Newtonsoft.Json;

namespace MaterialConverter.Cli
{
    /// <summary>
    /// <c>matconv convert INPUT... --out DIR</c>: converts every material of the given files and folders to one <c>.ocs</c>
    /// per material (<c>DIR/&lt;source file&gt;/&lt;material&gt;.ocs</c>), writes <c>DIR/report.json</c> (with each material's
    /// preview difference) and, with <c>--report FILE.html</c>, the HTML report; then prints a summary. Files convert and
    /// preview on every core (<c>--jobs N</c> to choose), with the same output as on one; previews are cached between runs
    /// (<see cref="PreviewCache"/>: <c>--cache DIR</c>, <c>--no-cache</c>).
    /// Files it did not write are never overwritten without <c>--force</c> (see <see cref="OutputManifest"/>).
    /// Exit codes: 0 converted, 1 some material or output has an Error diagnostic, 2 usage or I/O error.
    /// </summary>
    public static class ConvertCommand
    {
        public const int Converted = 0;
        public const int HasErrors = 1;
        public const int UsageOrIoError = 2;
        public const string ReportFileName = "report.json";

        /// <summary>The inputs' help, naming every extension the runner reads so the list cannot fall behind it.</summary>
        public static string InputsDescription { get; } =
            "Wavefront OBJ/MTL, FBX (binary or ASCII), glTF 2.0 or Unity material files ("
            + string.Join(" ", new ConversionRunner(new ConversionOptions()).SupportedExtensions) + "), or folders (searched recursively).";

        public static Command Create(TextWriter output, TextWriter error)
        {
            var inputs = new Argument<string[]>("inputs") { Description = InputsDescription, Arity = ArgumentArity.OneOrMore };
            var outDir = new Option<string>("--out", "-o") { Description = "Output folder for the .ocs graphs and report.json.", Required = true };
            var optionsFile = new Option<string?>("--options") { Description = "Conversion options JSON (interpretation, roughness curve, target, per-material overrides)." };
            var force = new Option<bool>("--force") { Description = "Overwrite output files matconv did not write, or that were edited since." };
            var quiet = new Option<bool>("--quiet", "-q") { Description = "Print only the summary and errors." };
            var htmlReport = new Option<string?>("--report") { Description = "Also write an HTML report (swatches, graph diagrams) at this path inside --out, e.g. report.html; its swatch files and, past " + HtmlReport.MaterialsPerPage + " materials, its section pages go in a folder beside it (report_files)." };
            var noPreview = new Option<bool>("--no-preview") { Description = "Skip the preview swatches and appearance difference." };
            var project = new Option<string?>("--project") { Description = "Unity project (or package) folder whose .meta files resolve the texture GUIDs of .mat inputs; inferred from the Assets folder when absent." };
            var jobs = new Option<int?>("--jobs", "-j") { Description = "How many files and materials to convert and preview at once (default: every core). The output is the same for any number." };
            var cache = new Option<string?>("--cache") { Description = "Where previews are cached between runs (default: " + PreviewCache.DefaultFolder + " in the --out folder). A re-run over unchanged inputs and options draws nothing." };
            var noCache = new Option<bool>("--no-cache") { Description = "Neither read nor write the preview cache." };
            var octaneVersion = new Option<string?>("--octane-version") { Description = "The Octane the graphs are for: " + OctaneVersion.Names + " (default: the options file's, else " + OctaneVersion.Latest + "). Newer features get an equivalent, each reported." };
            var command = new Command("convert", "Convert source materials to Octane OCS graphs, with a report of every decision.");
            command.Add(inputs);
            command.Add(outDir);
            command.Add(optionsFile);
            command.Add(force);
            command.Add(quiet);
            command.Add(htmlReport);
            command.Add(noPreview);
            command.Add(project);
            command.Add(octaneVersion);
            command.Add(jobs);
            command.Add(cache);
            command.Add(noCache);
            command.SetAction(parsed => Run(parsed.GetValue(inputs) ?? new string[0], parsed.GetValue(outDir)!, parsed.GetValue(optionsFile),
                parsed.GetValue(force), parsed.GetValue(quiet), output, error, parsed.GetValue(htmlReport), !parsed.GetValue(noPreview), parsed.GetValue(project),
                parsed.GetValue(octaneVersion), parsed.GetValue(jobs), parsed.GetValue(noCache) ? null : parsed.GetValue(cache) ?? "", parsed.GetValue(noCache)));
            return command;
        }

        /// <param name="project">The Unity project whose .meta files resolve .mat texture GUIDs; null infers it per file.</param>
        /// <param name="octaneVersion">An Octane generation name ("2022.1") that replaces the options file's; null keeps it.</param>
        /// <param name="jobs">How many threads convert and preview; null for every core.</param>
        /// <param name="cacheFolder">Where the preview cache lives; "" or null for <see cref="PreviewCache.DefaultFolder"/> in the output folder.</param>
        /// <param name="noCache">True to run without the preview cache.</param>
        public static int Run(IReadOnlyList<string> inputs, string outDir, string? optionsPath, bool force, bool quiet, TextWriter output, TextWriter error,
            string? htmlReportPath = null, bool preview = true, string? project = null, string? octaneVersion = null, int? jobs = null,
            string? cacheFolder = null, bool noCache = false)
        {
            if (jobs.HasValue && jobs.Value < 1)
            {
                error.WriteLine("matconv: --jobs must be at least 1.");
                return UsageOrIoError;
            }
            var clock = Stopwatch.StartNew();
            ConversionOptions options;
            try
            {
                options = optionsPath == null ? new ConversionOptions() : ConversionOptions.FromJson(File.ReadAllText(optionsPath));
            }
            catch (Exception e) when (e is IOException || e is UnauthorizedAccessException || e is JsonException)
            {
                error.WriteLine("matconv: cannot use the options file '" + optionsPath + "': " + e.Message);
                return UsageOrIoError;
            }
            if (octaneVersion != null)
            {
                if (!OctaneVersion.TryParse(octaneVersion, out var version))
                {
                    error.WriteLine("matconv: --octane-version '" + octaneVersion + "' is not one of " + OctaneVersion.Names + ".");
                    return UsageOrIoError;
                }
                options.OctaneVersion = version;
            }

            var runDiagnostics = new DiagnosticBag();
            var runner = new ConversionRunner(options)
            {
                UnityMaterials = new MaterialConverter.UnityYaml.UnityYamlMaterialReader(project) { MaxFileBytes = options.Limits.MaxMaterialFileBytes },
            };
            var plan = runner.Plan(inputs, runDiagnostics);
            foreach (var d in runDiagnostics) error.WriteLine(d);
            if (plan.Count == 0)
            {
                error.WriteLine("matconv: nothing to convert.");
                return UsageOrIoError;
            }

            string root;
            OutputManifest manifest;
            try
            {
                root = Path.GetFullPath(outDir);
                Directory.CreateDirectory(root);
                manifest = OutputManifest.Load(root);
                if (manifest.ReadProblem != null) error.WriteLine("matconv: " + manifest.ReadProblem);
                // Embedded glTF images are extracted beside the graphs that use them (never over a file that differs).
                runner.ImageFolder = Path.Combine(root, "textures");
            }
            catch (Exception e) when (e is IOException || e is UnauthorizedAccessException || e is ArgumentException || e is NotSupportedException)
            {
                error.WriteLine("matconv: cannot use the output folder '" + outDir + "': " + e.Message);
                return UsageOrIoError;
            }

            Diagnostic? htmlProblem = null;
            var html = htmlReportPath != null ? HtmlReportOutput.Create(manifest, root, htmlReportPath, force, out htmlProblem) : null;
            var swatches = html?.Swatches;
            PreviewOutput? previews = null;
            if (preview || htmlReportPath != null)
            {
                var settings = PreviewOutput.SettingsFor(options);
                var cacheRoot = string.IsNullOrEmpty(cacheFolder) ? Path.Combine(root, PreviewCache.DefaultFolder) : Path.GetFullPath(cacheFolder!);
                previews = new PreviewOutput(settings, swatches, noCache ? null : new PreviewCache(cacheRoot, options, settings));
            }
            // Each file is written, reported and let go as it arrives, so memory does not grow with the library.
            var entries = Path.Combine(root, "." + ReportFileName + "." + Guid.NewGuid().ToString("N") + ".tmp");
            try
            {
                using var entryText = new StreamWriter(entries, false, new System.Text.UTF8Encoding(false), 1 << 16);
                var report = new ConversionReportWriter(entryText);
                var summary = new ConsoleSummary(quiet);
                var progress = new ProgressLine(error, plan.Count);
                var folders = new OutputNames();
                var outputErrors = 0;
                var fileErrors = false;
                var i = 0;
                foreach (var file in runner.ConvertAll(plan, jobs ?? ParallelWork.DefaultJobs, previews != null ? previews.Preview : null))
                {
                    progress.Show(i++, file.Path);
                    var outputs = new Dictionary<MaterialResult, string>();
                    outputErrors += WriteGraphs(file, folders, manifest, force, outputs);
                    report.Add(file, outputs);
                    html?.Add(file, outputs);
                    summary.Add(file, outputs);
                    fileErrors |= file.Diagnostics.HasErrors || file.Materials.Any(m => m.Diagnostics.HasErrors);
                }
                progress.Done();
                entryText.Flush();

                var elapsed = clock.Elapsed;
                var reportProblem = manifest.Write(ReportFileName, stream =>
                {
                    using var text = new StreamWriter(stream, new System.Text.UTF8Encoding(false), 1 << 16, true);
                    using var stored = new StreamReader(new FileStream(entries, FileMode.Open, FileAccess.Read, FileShare.ReadWrite), new System.Text.UTF8Encoding(false));
                    report.Finish(text, elapsed, stored);
                    text.Write('\n');
                }, force);
                htmlProblem ??= html?.Finish();
                var manifestProblem = manifest.Save();
                if (reportProblem != null) error.WriteLine(reportProblem);
                if (htmlProblem != null) error.WriteLine(htmlProblem);
                var swatchProblems = swatches?.Problems ?? new List<Diagnostic>();
                foreach (var problem in swatchProblems) error.WriteLine(problem);
                if (manifestProblem != null) error.WriteLine(manifestProblem);

                summary.Write(root, output);
                if (!quiet && previews?.Cache is PreviewCache used)
                    output.WriteLine("Previews: " + used.Misses + " drawn, " + used.Hits + " from the cache in " + used.Folder + ".");
                var anyErrors = runDiagnostics.HasErrors || outputErrors > 0 || reportProblem != null || htmlProblem != null || swatchProblems.Count > 0 || fileErrors;
                return manifestProblem != null ? UsageOrIoError : anyErrors ? HasErrors : Converted;
            }
            finally
            {
                if (File.Exists(entries)) File.Delete(entries);
            }
        }

        /// <summary>Writes one .ocs per material of <paramref name="file"/> into its folder, recording each in <paramref name="outputs"/>; returns how many failed.</summary>
        private static int WriteGraphs(FileResult file, OutputNames folders, OutputManifest manifest, bool force, Dictionary<MaterialResult, string> outputs)
        {
            var outputErrors = 0;
            var folder = folders.Claim(Path.GetFileNameWithoutExtension(file.Path), "");
            var names = new OutputNames();
            foreach (var material in file.Materials)
            {
                var fileName = names.Claim(material.Source.Name, ".ocs");
                var relative = folder + "/" + fileName;
                if (fileName != material.Source.Name + ".ocs")
                    material.Diagnostics.Add(Severity.Info, ConversionCodes.OutputRenamed, material.Source.Location,
                        "the material name '" + material.Source.Name + "' " + (OutputNames.Safe(material.Source.Name) == material.Source.Name ? "is taken by another material of this file" : "cannot be a file name as it is"),
                        "wrote " + relative);
                if (material.Diagnostics.HasErrors && material.Diagnostics.Any(d => d.Code.StartsWith("OCS", StringComparison.Ordinal)))
                {
                    outputErrors++;
                    continue;
                }
                var written = OcsWriter.Write(material.Build.Document, new OcsWriterOptions { SkipValidation = true });
                if (written.Bytes == null) { outputErrors++; continue; }
                var problem = manifest.Write(relative, written.Bytes, force, file.Path, material.Source.Name);
                if (problem != null)
                {
                    material.Diagnostics.Add(problem);
                    outputErrors++;
                    continue;
                }
                outputs[material] = relative;
            }
            return outputErrors;
        }
    }
}

using System;
using System.Diagnostics;
using System.IO;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Pipeline;
using MaterialConverter.Workflow;
using UnityEditor.SceneManagement;
using UnityEngine.SceneManagement;

namespace MaterialConverter.Editor.Integration
{
    /// <summary>
    /// The converter for scripts: what the window does, without the window. Either step by step (<see cref="NewSession"/>,
    /// scan, change the session, <see cref="AssetService.Prepare"/>, inspect the plan, <see cref="AssetService.Apply"/>) or in
    /// one call with <see cref="Run"/>, which is also what batch mode runs.
    /// </summary>
    public static class OctaneMaterialConverterApi
    {
        /// <summary>A session over this project with no inputs yet.</summary>
        public static ConverterSession NewSession() => UnityProject.NewSession();

        /// <summary>
        /// Scans <paramref name="arguments"/>'s inputs with its options, plans, and (unless a dry run) applies, then saves the open
        /// scenes whose renderers it reassigned (batch mode exits right after, which would lose them). Edited or foreign outputs
        /// are skipped unless <see cref="BatchArguments.OverwriteEdited"/>; an unresolved name collision blocks the Apply. Writes
        /// the report and returns its exit code (see <see cref="BatchReport"/>).
        /// </summary>
        public static int Run(BatchArguments arguments, Action<string> log)
        {
            var clock = Stopwatch.StartNew();
            var session = NewSession();
            if (arguments.OptionsFile != null)
            {
                var options = OptionsFile.Read(arguments.OptionsFile, out var problem);
                if (options == null)
                {
                    log(problem!);
                    return BatchReport.NotDone;
                }
                session.Options = options;
            }
            else
            {
                // Without an options file, the graphs are written for the Octane the project's plugin loads, as the window does.
                session.Options.OctaneVersion = OctaneVersionDefault.For(OctanePluginStorage.Find(out _)?.PluginVersion, out var why);
                log(why);
            }
            var state = session.SaveState();
            state.Output = arguments.Output.Clone();
            state.Reassign = arguments.Reassign.Clone();
            session.RestoreState(state);
            session.AddInputs(arguments.Inputs);
            session.Scan();
            foreach (var d in session.RunDiagnostics) log(d.ToString());
            foreach (var unknown in arguments.ApplyChoices(session)) log("-matconvChoose " + unknown + " names no scanned material; ignored");

            var prepared = AssetService.Prepare(session);
            if (arguments.OverwriteEdited)
            {
                foreach (var conflict in prepared.Plan.Conflicts)
                    if (conflict.Kind == ConflictKind.EditedSinceWritten || conflict.Kind == ConflictKind.NotWrittenByConverter) session.ConfirmOverwrite(conflict.Subject, true);
                prepared = AssetService.Prepare(session);
            }
            if (prepared.Manifest.ReadProblem != null) log(prepared.Manifest.ReadProblem);
            var graphStorage = GraphStorage(prepared);
            if (graphStorage != null) log(graphStorage);
            foreach (var refusal in prepared.GraphRefusals) log(refusal.Key + ": " + refusal.Value);
            log(prepared.Plan.Summary());
            foreach (var conflict in prepared.Plan.Conflicts) log(conflict.ToString());

            ApplyResult? result = null;
            if (!arguments.DryRun)
            {
                result = AssetService.Apply(session, prepared, (step, fraction) =>
                {
                    log(((int)(fraction * 100)).ToString(System.Globalization.CultureInfo.InvariantCulture) + "% " + step);
                    return false;
                });
                if (result.Status == ApplyStatus.Succeeded) SaveScenes(result);
                log(result.Summary());
                foreach (var d in result.Diagnostics) log(d.ToString());
            }

            var reportPath = Path.IsPathRooted(arguments.ReportFile) ? arguments.ReportFile : Path.Combine(UnityProject.Root, arguments.ReportFile);
            Directory.CreateDirectory(Path.GetDirectoryName(reportPath)!);
            File.WriteAllText(reportPath, BatchReport.Text(session, prepared.Plan, result, clock.Elapsed, graphStorage));
            log("report: " + reportPath);
            return BatchReport.ExitCode(session, prepared.Plan, result);
        }

        /// <summary>Where graphs go or why they cannot be stored, when the plan writes PBR Override materials; null when it writes none.</summary>
        private static string? GraphStorage(PreparedApply prepared)
        {
            var any = false;
            foreach (var write in prepared.Plan.Writes)
                if (write.Kind == OutputKind.OctaneMaterial && write.Writes) any = true;
            if (!any) return null;
            return prepared.GraphSink != null ? "graphs are stored in " + prepared.GraphSink.Description
                : "graphs are not stored in the PBR Override materials: " + prepared.GraphStorageProblem + "; " + OctaneGraphSinks.ManualPath;
        }

        private static void SaveScenes(ApplyResult result)
        {
            foreach (var path in result.ChangedScenes)
            {
                var where = new SourceLocation(path.Length > 0 ? path : "(untitled scene)");
                if (path.Length == 0)
                {
                    result.Diagnostics.Add(Severity.Error, WorkflowCodes.SceneNotSaved, where, "a changed scene was never saved, so it has no path to save to", "it was not saved; its reassignments are lost when the editor exits");
                    continue;
                }
                var saved = false;
                for (var i = 0; i < SceneManager.sceneCount; i++)
                {
                    var scene = SceneManager.GetSceneAt(i);
                    if (scene.path != path) continue;
                    saved = EditorSceneManager.SaveScene(scene);
                    break;
                }
                if (saved)
                {
                    result.SavedScenes.Add(path);
                    result.Diagnostics.Add(Severity.Info, WorkflowCodes.SceneSaved, where, "saved the scene, whose renderers this Apply reassigned");
                }
                else result.Diagnostics.Add(Severity.Error, WorkflowCodes.SceneNotSaved, where, "the scene could not be saved", "its reassignments are lost when the editor exits; save it and run again");
            }
        }
    }
}

using System;
using System.Collections.Generic;
using System.Linq;
using MaterialConverter.Editor.Integration;
using MaterialConverter.Model.Options;
using MaterialConverter.Pipeline;
using MaterialConverter.Workflow;
using UnityEditor;
using UnityEditor.UIElements;
using UnityEngine;
using UnityEngine.UIElements;

namespace MaterialConverter.Editor.Window
{
    /// <summary>
    /// Window &gt; Octane Material Converter: add model assets or folders, scan, review each material (source properties
    /// beside the proposed Octane graph and a preview), override per material, then Apply a plan you confirmed. The window
    /// only binds and forwards: the state and its rules are the <see cref="ConverterSession"/> (plain C#, unit-tested), and
    /// every change to the project goes through <see cref="AssetService"/>. The session's state is kept in a serialized
    /// field (so it survives script reloads) and in the project's <see cref="ConverterSettings"/> (so it survives closing).
    /// </summary>
    public sealed class ConverterWindow : EditorWindow
    {
        public const string MenuPath = "Window/Octane Material Converter";
        public const string Title = "Octane Material Converter";
        /// <summary>The layout, found by path because the package's name is fixed (as URP's converter windows find theirs).</summary>
        public const string UxmlPath = "Packages/com.materialconverter.octane/Editor/Window/ConverterWindow.uxml";

        private static readonly EnumChoices<SourceInterpretation> s_Interpretations = new EnumChoices<SourceInterpretation>();
        private static readonly EnumChoices<RoughnessCurveKind> s_Curves = new EnumChoices<RoughnessCurveKind>(RoughnessCurves.DisplayName);
        private static readonly EnumChoices<OctaneTarget> s_Targets = new EnumChoices<OctaneTarget>(t => t == OctaneTarget.StandardSurface ? "Standard surface" : "Universal material");
        private static readonly EnumChoices<OutputNaming> s_Naming = new EnumChoices<OutputNaming>(NamingLabel);
        private static readonly EnumChoices<UnityMaterialMode> s_Materials = new EnumChoices<UnityMaterialMode>(MaterialsLabel);
        private static readonly EnumChoices<ReassignScope> s_Prefabs = new EnumChoices<ReassignScope>(ScopeLabel);
        private static readonly EnumChoices<SceneScope> s_Scenes = new EnumChoices<SceneScope>(SceneLabel);
        private static readonly EnumChoices<ItemStatus> s_Statuses = new EnumChoices<ItemStatus>(StatusStyle.Text, "All statuses");
        private static readonly List<string> s_Formats = new List<string> { "All formats", "obj", "mtl", "fbx", "gltf", "glb", "unity" };

        [SerializeField]
        private string m_StateJson = "";

        private ConverterSession? m_Session;
        private RunnerSourceConverter? m_Converter;
        private Label? m_VersionNote;
        private MaterialList? m_List;
        private DetailPane? m_Detail;
        private PlanPanel? m_Plan;
        private VisualElement? m_Main;
        private VisualElement? m_PlanScroll;
        private VisualElement? m_CustomCurve;
        private Label? m_Inputs;
        private Label? m_Status;

        [MenuItem(MenuPath)]
        public static void Open()
        {
            var window = GetWindow<ConverterWindow>();
            window.titleContent = new GUIContent(Title);
        }

        public void CreateGUI()
        {
            var tree = AssetDatabase.LoadAssetAtPath<VisualTreeAsset>(UxmlPath);
            if (tree == null)
            {
                rootVisualElement.Add(new HelpBox("The window's layout is missing (" + UxmlPath + "); reinstall the package.", HelpBoxMessageType.Error));
                return;
            }
            tree.CloneTree(rootVisualElement);
            m_Converter = UnityProject.NewConverter();
            var session = UnityProject.NewSession(m_Converter);
            m_Session = session;
            var problem = Restore(session, out var fresh);
            // A project's first session writes graphs for the Octane its plugin loads; later the user's choice is kept.
            if (fresh) session.Options.OctaneVersion = OctaneVersionDefault.For(PluginVersion(), out _);
            var fbxProblem = UseFbxReader(session);

            m_Inputs = rootVisualElement.Q<Label>("inputsLabel");
            m_Status = rootVisualElement.Q<Label>("statusLabel");
            m_Main = rootVisualElement.Q<VisualElement>("mainSplit");
            m_PlanScroll = rootVisualElement.Q<VisualElement>("planScroll");
            m_Plan = new PlanPanel(rootVisualElement.Q<VisualElement>("planPanel"));
            BindToolbar(session);
            BindOptions(session);
            m_List = new MaterialList(rootVisualElement.Q<MultiColumnListView>("materialList"), session, ShowSelection, Persist);
            m_Detail = new DetailPane(rootVisualElement.Q<VisualElement>("detailContent"), session, ShowItems);
            var notices = rootVisualElement.Q<VisualElement>("notices");
            var octane = OctaneNotice();
            notices.Add(new HelpBox(octane.Key, octane.Value));
            if (problem != null) notices.Add(new HelpBox(problem, HelpBoxMessageType.Warning));
            if (fbxProblem != null) notices.Add(new HelpBox(fbxProblem, HelpBoxMessageType.Warning));

            if (session.Inputs.Count > 0) session.Scan();
            RefreshOutputs();
        }

        private void OnDisable()
        {
            Persist();
            m_Detail?.Dispose();
        }

        /// <summary>Restores the saved state; <paramref name="fresh"/> says nothing was saved yet (the project's first session).</summary>
        private string? Restore(ConverterSession session, out bool fresh)
        {
            var json = m_StateJson.Length > 0 ? m_StateJson : ConverterSettings.instance.StateJson;
            fresh = json.Length == 0;
            var state = Workflow.SessionState.FromJson(json, out var problem);
            session.RestoreState(state);
            return problem;
        }

        private void Persist()
        {
            if (m_Session == null) return;
            m_StateJson = m_Session.SaveState().ToJson();
            ConverterSettings.instance.Store(m_StateJson);
        }

        private void BindToolbar(ConverterSession session)
        {
            rootVisualElement.Q<Button>("addSelectionButton").clicked += () =>
            {
                var paths = new List<string>();
                foreach (var guid in Selection.assetGUIDs) paths.Add(AssetDatabase.GUIDToAssetPath(guid));
                if (session.AddInputs(paths) > 0) Rescan();
            };
            rootVisualElement.Q<Button>("addFolderButton").clicked += () =>
            {
                var folder = EditorUtility.OpenFolderPanel("Add a folder of models and materials", UnityProject.FullPath(ReassignScopes.AssetsFolder), "");
                if (folder.Length > 0 && session.AddInputs(new[] { UnityProject.AssetPath(folder) }) > 0) Rescan();
            };
            rootVisualElement.Q<Button>("clearInputsButton").clicked += () =>
            {
                session.ClearInputs();
                Rescan();
            };
            rootVisualElement.Q<Button>("scanButton").clicked += Rescan;
            rootVisualElement.Q<Button>("crossCheckButton").clicked += () => CrossCheckFbxReaders(session);
            rootVisualElement.Q<Button>("loadOptionsButton").clicked += () =>
            {
                var path = EditorUtility.OpenFilePanel("Load conversion options (matconv --options JSON)", UnityProject.Root, "json");
                if (path.Length == 0) return;
                var options = OptionsFile.Read(path, out var problem);
                if (options == null)
                {
                    EditorUtility.DisplayDialog(Title, problem, "OK");
                    return;
                }
                session.Options = options;
                RebindOptions(session);
                Rescan();
            };
            rootVisualElement.Q<Button>("applyButton").clicked += () => ShowPlan(session);

            var filters = rootVisualElement.Q<VisualElement>("filters");
            var format = Dropdowns.Create(null, s_Formats, FormatIndex(session.Filter.Format));
            format.tooltip = "Show only materials read from this format.";
            format.RegisterValueChangedCallback(e =>
            {
                session.Filter.Format = format.index <= 0 ? "" : s_Formats[format.index];
                ShowList();
            });
            filters.Add(format);
            var status = s_Statuses.Create(null, session.Filter.Status, value =>
            {
                session.Filter.Status = value;
                ShowList();
            });
            status.tooltip = "Show only materials with this status.";
            filters.Add(status);
            var review = new Toggle("Review suggested");
            review.SetValueWithoutNotify(session.Filter.ReviewOnly);
            review.RegisterValueChangedCallback(e =>
            {
                session.Filter.ReviewOnly = e.newValue;
                ShowList();
            });
            filters.Add(review);
            var search = rootVisualElement.Q<ToolbarSearchField>("searchField");
            search.SetValueWithoutNotify(session.Filter.Search);
            search.RegisterValueChangedCallback(e =>
            {
                session.Filter.Search = e.newValue ?? "";
                ShowList();
            });
        }

        private void BindOptions(ConverterSession session)
        {
            var conversion = rootVisualElement.Q<VisualElement>("conversionOptions");
            conversion.Add(s_Interpretations.Create("Interpretation", session.Options.Interpretation, value =>
            {
                session.Options.Interpretation = value ?? SourceInterpretation.Auto;
                Rescan();
            }));
            conversion.Add(s_Curves.Create("Roughness curve", session.Options.RoughnessCurve, value =>
            {
                session.Options.RoughnessCurve = value ?? RoughnessCurveKind.Physical;
                if (session.Options.RoughnessCurve == RoughnessCurveKind.Custom && session.Options.CustomCurve.Count < 2) session.Options.CustomCurve = OverridePanel.DefaultPoints();
                ShowCustomCurve(session);
                Rescan();
            }));
            m_CustomCurve = new VisualElement();
            conversion.Add(m_CustomCurve);
            ShowCustomCurve(session);
            conversion.Add(s_Targets.Create("Target", session.Options.Target, value =>
            {
                session.Options.Target = value ?? OctaneTarget.Universal;
                Rescan();
            }));
            var versions = Dropdowns.Create("Octane version", OctaneVersion.All.Select(v => v.Name), IndexOf(session.Options.OctaneVersion));
            versions.tooltip = "The Octane the graphs are written for: what it lacks is replaced by its best equivalent and reported (OCB010).";
            versions.RegisterValueChangedCallback(e =>
            {
                session.Options.OctaneVersion = OctaneVersion.All[Math.Max(0, versions.index)];
                ShowVersionNote(session);
                Rescan();
            });
            conversion.Add(versions);
            m_VersionNote = new Label();
            m_VersionNote.AddToClassList("options__note");
            conversion.Add(m_VersionNote);
            ShowVersionNote(session);
            var sdk = FbxMaterialReaders.FindSdk(out var sdkProblem);
            var readers = Dropdowns.Create("Read FBX with", new[] { "Built-in reader (default)", "Autodesk FBX SDK" }, (int)session.ReadFbxWith);
            readers.tooltip = sdk != null
                ? "The built-in reader is the default; the Autodesk FBX SDK reads the same materials through com.autodesk.fbx (see the manual's FBX chapter)."
                : "The Autodesk FBX SDK reader is not available: " + sdkProblem;
            readers.SetEnabled(sdk != null || session.ReadFbxWith == FbxReaderChoice.AutodeskFbxSdk);
            readers.RegisterValueChangedCallback(e =>
            {
                session.ReadFbxWith = (FbxReaderChoice)Math.Max(0, readers.index);
                UseFbxReader(session);
                Rescan();
            });
            conversion.Add(readers);

            var output = rootVisualElement.Q<VisualElement>("outputOptions");
            var folder = new TextField("Output folder") { isDelayed = true };
            folder.SetValueWithoutNotify(session.Output.Folder);
            folder.tooltip = "Project folder for the .ocs graphs and Unity materials (created when needed).";
            folder.RegisterValueChangedCallback(e =>
            {
                session.Output.Folder = (e.newValue ?? "").Replace('\\', '/').TrimEnd('/');
                RefreshOutputs();
            });
            output.Add(folder);
            output.Add(s_Naming.Create("Naming", session.Output.Naming, value =>
            {
                session.Output.Naming = value ?? OutputNaming.PerSourceFolder;
                RefreshOutputs();
            }));
            output.Add(s_Materials.Create("Unity materials", session.Output.UnityMaterials, value =>
            {
                session.Output.UnityMaterials = value ?? UnityMaterialMode.Automatic;
                RefreshOutputs();
            }));

            var reassign = rootVisualElement.Q<VisualElement>("reassignOptions");
            var remap = new Toggle("Remap models");
            remap.SetValueWithoutNotify(session.Reassign.RemapModels);
            remap.tooltip = "Point each scanned model's materials at the converted ones through its importer (survives reimport).";
            remap.RegisterValueChangedCallback(e =>
            {
                session.Reassign.RemapModels = e.newValue;
                Persist();
            });
            reassign.Add(remap);
            reassign.Add(s_Prefabs.Create("Prefabs", session.Reassign.Prefabs, value =>
            {
                session.Reassign.Prefabs = value ?? ReassignScope.None;
                Persist();
            }));
            reassign.Add(s_Scenes.Create("Scene objects", session.Reassign.Scenes, value =>
            {
                session.Reassign.Scenes = value ?? SceneScope.None;
                Persist();
            }));
        }

        private void RebindOptions(ConverterSession session)
        {
            foreach (var name in new[] { "conversionOptions", "outputOptions", "reassignOptions" }) rootVisualElement.Q<VisualElement>(name).Clear();
            BindOptions(session);
        }

        private void ShowCustomCurve(ConverterSession session)
        {
            if (m_CustomCurve == null) return;
            m_CustomCurve.Clear();
            if (session.Options.RoughnessCurve != RoughnessCurveKind.Custom) return;
            m_CustomCurve.Add(OverridePanel.CurveEditor("Custom points", session.Options.CustomCurve, points =>
            {
                session.Options.CustomCurve = points;
                Rescan();
            }));
        }

        private static int IndexOf(OctaneVersion version)
        {
            for (var i = 0; i < OctaneVersion.All.Count; i++)
                if (OctaneVersion.All[i].Equals(version)) return i;
            return OctaneVersion.All.Count - 1;
        }

        /// <summary>The version of the Octane for Unity plugin whose graph storage is found, or null without one.</summary>
        private static Version? PluginVersion() => OctanePluginStorage.Find(out _)?.PluginVersion;

        /// <summary>Which Octane the plugin loads, and a warning when the chosen version is newer than that.</summary>
        private void ShowVersionNote(ConverterSession session)
        {
            if (m_VersionNote == null) return;
            var plugin = PluginVersion();
            var loads = OctaneVersionDefault.For(plugin, out var why);
            m_VersionNote.text = plugin != null && session.Options.OctaneVersion.CompareTo(loads) > 0
                ? why + " Octane " + session.Options.OctaneVersion + " is chosen: its graphs may use features that plugin cannot load."
                : why;
        }

        /// <summary>Points the session's converter at the FBX reader it asks for; says why when the SDK reader is asked for but missing.</summary>
        private string? UseFbxReader(ConverterSession session)
        {
            if (m_Converter == null) return null;
            if (session.ReadFbxWith != FbxReaderChoice.AutodeskFbxSdk)
            {
                m_Converter.FbxReader = null;
                return null;
            }
            m_Converter.FbxReader = FbxMaterialReaders.FindSdk(out var reason);
            return m_Converter.FbxReader != null ? null : "FBX files are read with the built-in reader: the Autodesk FBX SDK chosen in the options is not available (" + reason + ").";
        }

        /// <summary>
        /// Reads the FBX files of the selected materials (or of every material) with both readers and shows every difference,
        /// one line each; the whole report also goes to the Console.
        /// </summary>
        private void CrossCheckFbxReaders(ConverterSession session)
        {
            var sdk = FbxMaterialReaders.FindSdk(out var reason);
            var notices = rootVisualElement.Q<VisualElement>("notices");
            if (sdk == null)
            {
                notices.Add(new HelpBox("The FBX readers cannot be cross-checked: " + reason + ".", HelpBoxMessageType.Warning));
                return;
            }
            var files = session.FbxFilesToCrossCheck();
            if (files.Count == 0)
            {
                notices.Add(new HelpBox("No FBX file to cross-check: scan or select FBX models first.", HelpBoxMessageType.Info));
                return;
            }
            var lines = new List<string>();
            var agree = 0;
            try
            {
                for (var i = 0; i < files.Count; i++)
                {
                    if (EditorUtility.DisplayCancelableProgressBar(Title, "Reading " + System.IO.Path.GetFileName(files[i]) + " with both FBX readers", (float)i / files.Count)) break;
                    var check = FbxReaderCrossCheck.Run(files[i], FbxMaterialReaders.BuiltIn, sdk);
                    if (check.Agree) agree++;
                    lines.Add(UnityProject.AssetPath(files[i]) + (check.Agree ? ": the readers agree" : ":"));
                    if (!check.Agree) lines.AddRange(check.ReportLines());
                }
            }
            finally
            {
                EditorUtility.ClearProgressBar();
            }
            var text = "FBX cross-check, built-in reader against " + sdk.Name + ": " + agree + " of " + files.Count + " file(s) agree.\n" + string.Join("\n", lines);
            Debug.Log(text);
            notices.Add(new HelpBox(text, agree == files.Count ? HelpBoxMessageType.Info : HelpBoxMessageType.Warning));
        }

        /// <summary>What the window says about Octane for Unity: absent, present without a usable graph storage (and why), or where graphs go.</summary>
        internal static KeyValuePair<string, HelpBoxMessageType> OctaneNotice()
        {
            if (!OctaneForUnity.IsInstalled)
                return new KeyValuePair<string, HelpBoxMessageType>("Octane for Unity is not installed: Apply writes the .ocs graphs and materials for the active pipeline with the converted PBR values.", HelpBoxMessageType.Info);
            var sink = OctaneGraphSinks.Current;
            if (sink == null)
                return new KeyValuePair<string, HelpBoxMessageType>("Octane for Unity is installed, but Apply cannot store graphs in its materials: " + OctaneGraphSinks.Unavailable
                    + ". The PBR Override materials are written without their graph; load each .ocs by hand (see the manual).", HelpBoxMessageType.Warning);
            return new KeyValuePair<string, HelpBoxMessageType>("Octane for Unity is installed: Apply stores each graph in " + sink.Description + ".", HelpBoxMessageType.Info);
        }

        private void Rescan()
        {
            m_Session?.Scan();
            RefreshOutputs();
        }

        /// <summary>Output paths and "edited since written" flags: reads the manifest and hashes every output, so only after a scan, an Apply or an output option change.</summary>
        private void RefreshOutputs()
        {
            if (m_Session == null) return;
            m_Session.RefreshOutputs(ManifestStore.Load(), AssetService.NewContext());
            ShowItems();
        }

        /// <summary>The list and the detail pane after the items changed (converted again, outputs refreshed); in memory only.</summary>
        private void ShowItems()
        {
            ShowList();
            ShowSelection();
        }

        /// <summary>
        /// The list as the filter and sort say, and the status line: in memory only (no manifest, no hash, no detail pane), so a
        /// keystroke in the search field costs a filter of the items. The filter itself is saved when the window closes.
        /// </summary>
        private void ShowList()
        {
            if (m_Session == null || m_List == null) return;
            m_List.Refresh();
            if (m_Inputs != null) m_Inputs.text = m_Session.Inputs.Count == 0 ? "No inputs: select models, MTL files or folders in the Project window and press Add Selection." : "Inputs: " + string.Join(", ", m_Session.Inputs);
            if (m_Status != null) m_Status.text = StatusLine(m_Session);
        }

        private void ShowSelection()
        {
            if (m_Session == null || m_Detail == null) return;
            m_Detail.Bind(m_Session.SelectedItems);
            Persist();
        }

        private void ShowPlan(ConverterSession session)
        {
            if (m_Plan == null || m_Main == null || m_PlanScroll == null) return;
            var prepared = AssetService.Prepare(session);
            m_Main.EnableInClassList("hidden", true);
            m_PlanScroll.EnableInClassList("hidden", false);
            m_Plan.Show(prepared, session, () => ShowPlan(session), p => Execute(session, p), BackToList);
        }

        private void Execute(ConverterSession session, PreparedApply prepared)
        {
            ApplyResult result;
            try
            {
                result = AssetService.Apply(session, prepared, (step, fraction) => EditorUtility.DisplayCancelableProgressBar(Title, step, fraction));
            }
            finally
            {
                EditorUtility.ClearProgressBar();
            }
            Rescan();
            m_Plan?.ShowResult(result, BackToList);
        }

        private void BackToList()
        {
            m_Main?.EnableInClassList("hidden", false);
            m_PlanScroll?.EnableInClassList("hidden", true);
            ShowItems();
        }

        private static string StatusLine(ConverterSession session)
        {
            int included = 0, review = 0, edited = 0;
            foreach (var item in session.Items)
            {
                if (item.Included) included++;
                if (item.ReviewSuggested) review++;
                if (item.EditedSinceWritten) edited++;
            }
            var text = session.Items.Count + " material(s) from " + session.Files.Count + " file(s): " + included + " included, " + review + " with review suggested";
            if (edited > 0) text += ", " + edited + " edited since written";
            foreach (var d in session.RunDiagnostics) text += "\n" + d;
            return text;
        }

        private static int FormatIndex(string format)
        {
            var index = s_Formats.IndexOf(format);
            return index < 0 ? 0 : index;
        }

        private static string NamingLabel(OutputNaming naming)
        {
            switch (naming)
            {
                case OutputNaming.MaterialName: return "Material name";
                case OutputNaming.SourceAndMaterial: return "Source name + material name";
                default: return "Folder per source";
            }
        }

        private static string MaterialsLabel(UnityMaterialMode mode)
        {
            switch (mode)
            {
                case UnityMaterialMode.OctaneAndPipeline: return "PBR Override + pipeline";
                case UnityMaterialMode.PipelineOnly: return "Pipeline only";
                case UnityMaterialMode.None: return "None (.ocs only)";
                default: return "Automatic";
            }
        }

        private static string ScopeLabel(ReassignScope scope)
        {
            switch (scope)
            {
                case ReassignScope.Local: return "Local";
                case ReassignScope.RecursiveUp: return "Recursive-Up";
                case ReassignScope.ProjectWide: return "Project-Wide";
                default: return "None";
            }
        }

        private static string SceneLabel(SceneScope scope)
        {
            switch (scope)
            {
                case SceneScope.Selection: return "Selection";
                case SceneScope.OpenScenes: return "Open scenes";
                default: return "None";
            }
        }
    }
}

using System.Collections.Generic;
using System.Linq;
using System.Text;
using MaterialConverter.Pipeline;
using MaterialConverter.Workflow;

namespace MaterialConverter.Tests.Workflow
{
    /// <summary>
    /// A small Unity project in memory (root "/proj") with two OBJ models and their MTL libraries, and a session over it.
    /// Both models define a material called "Material" (Blender's default name) with different colours: the name collision
    /// every real project meets. box.obj also has "Red" (its map_Kd is missing) and "Blue".
    /// </summary>
    public sealed class WorkflowFixture
    {
        public const string Root = "/proj";
        public const string Box = "Assets/Models/box.obj";
        public const string Crate = "Assets/Props/crate.obj";

        public const string BoxMtl = "newmtl Red\nKd 0.8 0.1 0.1\nKs 0.5 0.5 0.5\nNs 200\nillum 2\nmap_Kd red.png\n"
            + "newmtl Blue\nKd 0.1 0.1 0.8\nNs 50\nillum 2\n"
            + "newmtl Material\nKd 0.5 0.5 0.5\nNs 96\nillum 2\n";
        public const string CrateMtl = "newmtl Material\nKd 0.6 0.4 0.2\nNs 10\nillum 2\n";

        public WorkflowFixture()
        {
            FileSystem = new InMemoryFileSystem()
                .AddFile(Root + "/Assets/Models/box.obj", "mtllib box.mtl\nusemtl Red\nf 1 2 3\nusemtl Blue\nf 1 2 3\nusemtl Material\nf 1 2 3\n")
                .AddFile(Root + "/Assets/Models/box.mtl", BoxMtl)
                .AddFile(Root + "/Assets/Props/crate.obj", "mtllib crate.mtl\nusemtl Material\nf 1 2 3\n")
                .AddFile(Root + "/Assets/Props/crate.mtl", CrateMtl)
                .AddFile(Root + "/Assets/Textures/red_fixed.png", new byte[] { 0x89, 0x50, 0x4E, 0x47 });
            Session = new ConverterSession(new RunnerSourceConverter(FileSystem), Root);
        }

        public InMemoryFileSystem FileSystem { get; }
        public ConverterSession Session { get; }
        /// <summary>The project's files by project-relative path, as the plan context's hash look-up sees them.</summary>
        public Dictionary<string, byte[]> Project { get; } = new Dictionary<string, byte[]>();
        public ConversionManifest Manifest { get; private set; } = new ConversionManifest();

        public ConverterSession Scanned(params string[] inputs)
        {
            Session.AddInputs(inputs.Length == 0 ? new[] { "Assets" } : inputs);
            Session.Scan();
            return Session;
        }

        public ScannedItem Item(string source, string name) => Session.Items.Single(i => i.SourceAssetPath == source && i.MaterialName == name);

        public PlanContext Context(params MaterialSlot[] slots)
        {
            var context = new PlanContext { CurrentHash = path => Project.TryGetValue(path, out var bytes) ? ContentHash.Of(bytes) : null };
            context.Slots.AddRange(slots);
            return context;
        }

        public ApplyPlan Plan(params MaterialSlot[] slots) => Session.BuildPlan(Manifest, Context(slots));

        /// <summary>Does what the editor layer does after a successful Apply: puts the files in the project and records them.</summary>
        public void Execute(ApplyPlan plan)
        {
            foreach (var write in plan.Writes.Where(w => w.Writes))
            {
                var bytes = write.Bytes ?? Encoding.UTF8.GetBytes("%YAML material " + write.Path + "\n");
                Project[write.Path] = bytes;
                Manifest.Record(write.Written(ContentHash.Of(bytes), new System.DateTime(2025, 1, 2, 3, 4, 5, System.DateTimeKind.Utc)));
            }
            Manifest = ConversionManifest.FromJson(Manifest.ToJson());
            Session.ClearConfirmations();
        }
    }
}

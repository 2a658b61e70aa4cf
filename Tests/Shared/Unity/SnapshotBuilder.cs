using System.Globalization;
using System.Linq;
using System.Text;
using MaterialConverter.Interpretation.Unity;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Options;
using MaterialConverter.Model.Surface;
using MaterialConverter.Readers.UnityMaterial;

namespace MaterialConverter.Tests.Unity
{
    /// <summary>Small Unity material snapshots for the interpreter tests, written the way the editor layer fills them (by shader name).</summary>
    public sealed class SnapshotBuilder
    {
        private readonly UnityMaterialSnapshot m_Snapshot;

        public SnapshotBuilder(string shader, string name = "m")
        {
            m_Snapshot = new UnityMaterialSnapshot(name, new SourceLocation("test.mat")) { ShaderName = shader };
        }

        public UnityMaterialSnapshot Snapshot => m_Snapshot;

        public SnapshotBuilder F(string name, double value)
        {
            m_Snapshot.Floats.Add(new UnityFloatProperty(name, value, new SourceLocation("test.mat", path: name)));
            return this;
        }

        /// <summary>A colour as Unity stores it; <paramref name="space"/> Unknown lets the interpreter decide from the shader, as for .mat files.</summary>
        public SnapshotBuilder C(string name, double r, double g, double b, double a = 1, UnityColorSpace space = UnityColorSpace.Unknown)
        {
            m_Snapshot.Colors.Add(new UnityColorProperty(name, r, g, b, a, space, new SourceLocation("test.mat", path: name)));
            return this;
        }

        /// <summary>A bound texture at /t/&lt;file&gt; (present on disk unless <paramref name="missing"/>).</summary>
        public SnapshotBuilder T(string name, string file, double scaleU = 1, double scaleV = 1, double offsetU = 0, double offsetV = 0,
            bool? srgb = null, UnityTextureWrap? wrapU = null, UnityTextureWrap? wrapV = null, bool missing = false)
        {
            m_Snapshot.Textures.Add(new UnityTextureProperty(name, new SourceLocation("test.mat", path: name))
            {
                Guid = "0123456789abcdef0123456789abcdef",
                FileId = 2800000,
                AssetPath = "Assets/" + file,
                ResolvedPath = missing ? null : "/t/" + file,
                ScaleU = scaleU, ScaleV = scaleV, OffsetU = offsetU, OffsetV = offsetV,
                Srgb = srgb, WrapU = wrapU, WrapV = wrapV,
            });
            return this;
        }

        public SnapshotBuilder K(params string[] keywords)
        {
            m_Snapshot.Keywords.AddRange(keywords);
            return this;
        }

        /// <summary>Every field of a snapshot, one per line, so two snapshots compare by text with a readable failure.</summary>
        public static string Describe(UnityMaterialSnapshot s)
        {
            var b = new StringBuilder();
            void Line(string text) => b.Append(text).Append('\n');
            string N(double v) => v.ToString("R", CultureInfo.InvariantCulture);
            Line("name " + s.Name + " @ " + s.Location);
            Line("shader " + s.ShaderName + " | " + s.ShaderGuid + " | " + s.ShaderFileId + " @ " + s.ShaderLocation);
            Line("queue " + s.RenderQueue + "; keywords " + string.Join(" ", s.Keywords) + "; tags " + string.Join(", ", s.Tags.Select(t => t.Key + "=" + t.Value)));
            foreach (var f in s.Floats) Line("float " + f.Name + " " + N(f.Value) + " @ " + f.Location);
            foreach (var i in s.Ints) Line("int " + i.Name + " " + N(i.Value) + " @ " + i.Location);
            foreach (var c in s.Colors) Line("color " + c.Name + " " + N(c.R) + " " + N(c.G) + " " + N(c.B) + " " + N(c.A) + " " + c.Space + " @ " + c.Location);
            foreach (var t in s.Textures)
                Line("texture " + t.Name + " " + t.Guid + " " + t.FileId + " " + t.AssetPath + " " + t.ResolvedPath + " " + N(t.ScaleU) + " " + N(t.ScaleV) + " "
                     + N(t.OffsetU) + " " + N(t.OffsetV) + " srgb " + t.Srgb + " wrap " + t.WrapU + "/" + t.WrapV + " normal " + t.IsNormalMap + " flip green " + t.FlipGreenChannel + " from grayscale " + t.ConvertToNormalMap + " bumpiness " + t.HeightmapScale + " @ " + t.Location);
            return b.ToString();
        }

        public SurfaceDescription Interpret() => UnityInterpreter.Interpret(UnitySourceMaterial.From(m_Snapshot), EffectiveOptions.Defaults);
    }
}

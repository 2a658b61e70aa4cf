using System;
using System.Collections.Generic;
using System.Globalization;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Source;
using MaterialConverter.Model.Surface;
using MaterialConverter.Octane.Building;
using MaterialConverter.Octane.Catalogue;
using MaterialConverter.Preview;
using Newtonsoft.Json;
using Newtonsoft.Json.Linq;

namespace MaterialConverter.Pipeline
{
    /// <summary>
    /// The machine-readable account of a conversion run (<c>report.json</c>): per material the source values as read,
    /// the SurfaceDescription with each value's origin, a summary of the graph written, every diagnostic and the timings.
    /// The editor window and the HTML report read the same data.
    /// </summary>
    public static class ConversionReport
    {
        public const int SchemaVersion = 1;

        public static JObject Build(IReadOnlyList<FileResult> files, IReadOnlyDictionary<MaterialResult, string> outputs, TimeSpan total)
        {
            var fileArray = new JArray();
            foreach (var file in files) fileArray.Add(FileEntry(file, outputs));
            return new JObject
            {
                ["schema"] = SchemaVersion,
                ["tool"] = "matconv",
                ["summary"] = Summary(files, total),
                ["files"] = fileArray,
            };
        }

        public static string ToText(JObject report) => report.ToString(Formatting.Indented);

        private static JObject Summary(IReadOnlyList<FileResult> files, TimeSpan total)
        {
            var tally = new Tally();
            foreach (var file in files) tally.Add(file);
            return tally.ToJson(total);
        }

        /// <summary>What the summary counts, file by file.</summary>
        internal sealed class Tally
        {
            private readonly Dictionary<Severity, int> m_Counts = new Dictionary<Severity, int>();
            private int m_Files, m_Materials, m_Review;

            public void Add(FileResult file)
            {
                m_Files++;
                foreach (var material in file.Materials)
                {
                    m_Materials++;
                    if (ReviewRule.AsksForReview(material)) m_Review++;
                    foreach (var d in material.Diagnostics) m_Counts[d.Severity] = (m_Counts.TryGetValue(d.Severity, out var n) ? n : 0) + d.Count;
                }
                foreach (var d in file.Diagnostics) m_Counts[d.Severity] = (m_Counts.TryGetValue(d.Severity, out var n) ? n : 0) + d.Count;
            }

            public JObject ToJson(TimeSpan total) => new JObject
            {
                ["files"] = m_Files,
                ["materials"] = m_Materials,
                ["info"] = Count(m_Counts, Severity.Info),
                ["approximated"] = Count(m_Counts, Severity.Approximated),
                ["lost"] = Count(m_Counts, Severity.Lost),
                ["errors"] = Count(m_Counts, Severity.Error),
                ["reviewSuggested"] = m_Review,
                ["totalMs"] = Ms(total),
            };
        }

        /// <summary>A file's entry as <see cref="ToText"/> indents it inside the report's "files" array.</summary>
        internal static string FileEntryText(FileResult file, IReadOnlyDictionary<MaterialResult, string> outputs) => Indented(FileEntry(file, outputs), "    ");

        /// <summary><paramref name="token"/> as indented JSON with every line but the first moved right by <paramref name="indent"/>; strings hold no raw line breaks.</summary>
        internal static string Indented(JToken token, string indent)
            => token.ToString(Formatting.Indented).Replace(Environment.NewLine, Environment.NewLine + indent);

        private static JObject FileEntry(FileResult file, IReadOnlyDictionary<MaterialResult, string> outputs)
        {
            var materialArray = new JArray();
            foreach (var material in file.Materials)
                materialArray.Add(Material(material, outputs.TryGetValue(material, out var path) ? path : null));
            return new JObject
            {
                ["path"] = file.Path,
                ["format"] = file.Format,
                ["exporter"] = file.Exporter,
                ["readMs"] = Ms(file.ReadTime),
                ["diagnostics"] = DiagnosticsArray(file.Diagnostics),
                ["materials"] = materialArray,
            };
        }

        private static JObject Material(MaterialResult result, string? output)
        {
            var worst = result.WorstSeverity;
            return new JObject
            {
                ["name"] = result.Source.Name,
                ["status"] = worst == null ? "ok" : worst.Value.ToString().ToLowerInvariant(),
                ["used"] = result.IsUsed,
                ["output"] = output,
                ["source"] = Source(result.Source),
                ["surface"] = Surface(result.Surface),
                ["graph"] = Graph(result.Build),
                ["diagnostics"] = DiagnosticsArray(result.Diagnostics),
                ["reviewSuggested"] = ReviewRule.AsksForReview(result),
                ["reviewReasons"] = new JArray(ReviewRule.Reasons(result)),
                ["preview"] = result.Preview != null ? Preview(result.Preview) : null,
                ["timings"] = new JObject { ["interpretMs"] = Ms(result.InterpretTime), ["buildMs"] = Ms(result.BuildTime) },
            };
        }

        /// <summary>The appearance difference between the two (approximate) swatches; the swatches themselves are in report.html.</summary>
        private static JObject Preview(MaterialPreview preview)
        {
            var o = new JObject
            {
                ["approximation"] = Swatch.Caption,
                ["sourceModel"] = preview.Source?.Model,
                ["convertedModel"] = preview.Converted.Model,
                ["threshold"] = preview.Threshold,
                ["reviewSuggested"] = preview.ReviewSuggested,
                ["ms"] = Ms(preview.Time),
            };
            if (preview.Difference != null)
            {
                o["meanDeltaE"] = Math.Round(preview.Difference.Mean, 2);
                o["p95DeltaE"] = Math.Round(preview.Difference.P95, 2);
            }
            var notes = new JArray();
            foreach (var note in preview.Converted.Notes) notes.Add("converted: " + note);
            if (preview.Source != null) foreach (var note in preview.Source.Notes) notes.Add("source: " + note);
            if (notes.Count > 0) o["notes"] = notes;
            return o;
        }

        private static JObject Source(SourceMaterial source)
        {
            var properties = new JArray();
            foreach (var p in source.Properties)
                properties.Add(new JObject { ["name"] = p.Name, ["value"] = p.Value.ToString(), ["at"] = p.Location.ToString() });
            var textures = new JArray();
            foreach (var t in source.Textures)
            {
                var options = new JObject();
                foreach (var o in t.Options) options[o.Key] = o.Value;
                textures.Add(new JObject
                {
                    ["slot"] = t.Slot,
                    ["pathAsWritten"] = t.PathAsWritten,
                    ["resolvedPath"] = t.ResolvedPath,
                    ["resolvedHow"] = t.ResolvedHow,
                    ["channel"] = t.Channel.ToString(),
                    ["options"] = options,
                    ["at"] = t.Location.ToString(),
                });
            }
            return new JObject
            {
                ["format"] = source.Format,
                ["flavour"] = source.Flavour,
                ["exporter"] = source.Exporter,
                ["at"] = source.Location.ToString(),
                ["properties"] = properties,
                ["textures"] = textures,
            };
        }

        internal static JObject Surface(SurfaceDescription s)
        {
            var channels = new JObject();
            void Add(string name, SurfaceInput? input) { if (input != null) channels[name] = Input(input); }
            Add("baseWeight", s.BaseWeight);
            Add("baseColor", s.BaseColor);
            Add("metalness", s.Metalness);
            Add("specularWeight", s.SpecularWeight);
            Add("specularColor", s.SpecularColor);
            Add("specularRoughness", s.SpecularRoughness);
            Add("specularIor", s.SpecularIor);
            Add("specularAnisotropy", s.SpecularAnisotropy);
            Add("specularRotation", s.SpecularRotation);
            Add("transmissionWeight", s.TransmissionWeight);
            Add("transmissionColor", s.TransmissionColor);
            Add("transmissionDepth", s.TransmissionDepth);
            Add("transmissionDispersionAbbe", s.TransmissionDispersionAbbe);
            Add("subsurfaceWeight", s.SubsurfaceWeight);
            Add("subsurfaceColor", s.SubsurfaceColor);
            Add("subsurfaceRadius", s.SubsurfaceRadius);
            Add("coatWeight", s.CoatWeight);
            Add("coatColor", s.CoatColor);
            Add("coatRoughness", s.CoatRoughness);
            Add("coatIor", s.CoatIor);
            Add("sheenWeight", s.SheenWeight);
            Add("sheenColor", s.SheenColor);
            Add("sheenRoughness", s.SheenRoughness);
            Add("thinFilmThickness", s.ThinFilmThickness);
            Add("thinFilmIor", s.ThinFilmIor);
            Add("emissionColor", s.EmissionColor);
            Add("emissionStrength", s.EmissionStrength);
            Add("opacity", s.Opacity);
            if (s.OpacityCutoff.HasValue) channels["opacityCutoff"] = s.OpacityCutoff.Value;
            if (s.Normal != null)
                channels["normal"] = new JObject { ["texture"] = Texture(s.Normal.Texture), ["strength"] = s.Normal.Strength, ["convention"] = s.Normal.Convention.ToString(), ["origin"] = s.Normal.Origin.ToString() };
            if (s.CoatNormal != null)
                channels["coatNormal"] = new JObject { ["texture"] = Texture(s.CoatNormal.Texture), ["strength"] = s.CoatNormal.Strength, ["origin"] = s.CoatNormal.Origin.ToString() };
            if (s.Bump != null)
                channels["bump"] = new JObject { ["texture"] = Texture(s.Bump.Texture), ["height"] = s.Bump.Height, ["origin"] = s.Bump.Origin.ToString() };
            if (s.Displacement != null)
                channels["displacement"] = new JObject { ["texture"] = Texture(s.Displacement.Texture), ["amount"] = s.Displacement.Amount, ["midLevel"] = s.Displacement.MidLevel, ["origin"] = s.Displacement.Origin.ToString() };
            if (s.ThinWalled) channels["thinWalled"] = true;
            if (s.DoubleSided) channels["doubleSided"] = true;
            return new JObject
            {
                ["flavour"] = s.Flavour,
                ["interpretation"] = s.Interpretation,
                ["roughnessCurve"] = s.RoughnessCurve,
                ["channels"] = channels,
            };
        }

        private static JObject Input(SurfaceInput input)
        {
            var o = new JObject();
            if (input.Constant != null) o["constant"] = new JArray(Array.ConvertAll(input.Constant, c => (object)c));
            if (input.Texture != null) o["texture"] = Texture(input.Texture);
            if (input.Offset != 0) o["offset"] = input.Offset;
            if (input.DecalMask != null) o["decalMask"] = Texture(input.DecalMask);
            o["origin"] = input.Origin.ToString();
            if (input.Note != null) o["note"] = input.Note;
            return o;
        }

        private static JObject Texture(TextureReference t)
        {
            var o = new JObject { ["path"] = t.Path, ["colorSpace"] = t.ColorSpace.ToString(), ["channel"] = t.Channel.ToString() };
            if (t.IsMissing) o["missing"] = true;
            if (t.Invert) o["invert"] = true;
            if (!t.Transform.IsIdentity)
                o["uvTransform"] = new JObject
                {
                    ["scale"] = new JArray(t.Transform.ScaleU, t.Transform.ScaleV),
                    ["offset"] = new JArray(t.Transform.OffsetU, t.Transform.OffsetV),
                    ["rotationDegrees"] = t.Transform.RotationDegrees,
                };
            if (t.UvSet != 0) o["uvSet"] = t.UvSet;
            if (t.WrapU != TextureWrap.Repeat) o["wrapU"] = t.WrapU.ToString();
            if (t.WrapV != TextureWrap.Repeat) o["wrapV"] = t.WrapV.ToString();
            return o;
        }

        private static JObject Graph(OctaneBuildResult build)
        {
            var types = new SortedDictionary<string, int>(StringComparer.Ordinal);
            var nodes = 0;
            foreach (var node in build.Graph.Nodes)
            {
                nodes++;
                var name = OctaneNodeCatalogue.Find(node.Type)?.Name ?? node.Type.ToString(CultureInfo.InvariantCulture);
                types[name] = (types.TryGetValue(name, out var n) ? n : 0) + 1;
            }
            var pins = new JObject();
            foreach (var pin in build.Material.Pins)
            {
                var source = pin.Source;
                if (source == null) continue;
                pins[pin.Name] = pin.Inline != null && source.Attributes.Count == 1 && source.Pins.Count == 0
                    ? source.Attributes[0].Text
                    : "-> " + (OctaneNodeCatalogue.Find(source.Type)?.Name ?? source.Type.ToString(CultureInfo.InvariantCulture)) + (source.Name != null ? " '" + source.Name + "'" : "");
            }
            var typeCounts = new JObject();
            foreach (var pair in types) typeCounts[pair.Key] = pair.Value;
            return new JObject
            {
                ["material"] = OctaneNodeCatalogue.Find(build.Material.Type)?.Name,
                ["topLevelNodes"] = nodes,
                ["nodeTypes"] = typeCounts,
                ["pins"] = pins,
            };
        }

        private static JArray DiagnosticsArray(IEnumerable<Diagnostic> diagnostics)
        {
            var array = new JArray();
            foreach (var d in diagnostics)
            {
                var o = new JObject
                {
                    ["severity"] = d.Severity.ToString().ToLowerInvariant(),
                    ["code"] = d.Code,
                    ["at"] = d.Location.ToString(),
                    ["message"] = d.Message,
                };
                if (d.Action != null) o["action"] = d.Action;
                if (d.Count > 1) o["count"] = d.Count;
                array.Add(o);
            }
            return array;
        }

        private static int Count(Dictionary<Severity, int> counts, Severity s) => counts.TryGetValue(s, out var n) ? n : 0;

        private static double Ms(TimeSpan t) => Math.Round(t.TotalMilliseconds, 3);
    }
}

using System;
using System.Collections.Generic;
using System.Text;
using MaterialConverter.Model.Diagnostics;
using MaterialConverter.Model.Source;
using MaterialConverter.Model.Surface;
using MaterialConverter.Pipeline;
using MaterialConverter.Preview;

namespace MaterialConverter.Report
{
    /// <summary>
    /// The conversion report as HTML (<c>report.html</c>): inline CSS, graphs as inline SVG, no script and nothing fetched
    /// from elsewhere. A summary table of every material (its source file relative to the input, status, flags,
    /// appearance difference, counts of approximated and lost inputs) links to one section per material with its source
    /// properties, SurfaceDescription, Octane graph, both swatches and diagnostics. The same data as report.json, for people.
    /// Up to <see cref="MaterialsPerPage"/> materials it is one page; a larger run puts the sections on pages of that many
    /// in a folder beside it (<see cref="HtmlReportWriter"/>), so the summary page stays small at 10,000 materials. Swatches a store
    /// wrote as files (<see cref="Swatch.File"/>, relative to that folder) are linked and loaded lazily; others are inline data: PNGs.
    /// </summary>
    public static class HtmlReport
    {
        private const string k_Style = @"
:root{--bg:#f6f6f4;--card:#fff;--ink:#1d1d1f;--muted:#6b6b70;--line:#dcdcd8;--ok:#2e7d32;--info:#1565c0;--approx:#b26a00;--lost:#c62828;--error:#8e0000;--flag:#6a1b9a}
*{box-sizing:border-box}body{margin:0;padding:24px 32px;background:var(--bg);color:var(--ink);font:14px/1.45 system-ui,-apple-system,'Segoe UI',Roboto,'DejaVu Sans',sans-serif}
h1{font-size:22px;margin:0 0 4px}h2{font-size:18px;margin:0 0 10px}h3{font-size:14px;margin:18px 0 6px;text-transform:uppercase;letter-spacing:.04em;color:var(--muted)}
.meta{color:var(--muted);margin:0 0 6px}.approx{color:var(--muted);font-style:italic;margin:4px 0 14px}
table{border-collapse:collapse;width:100%;background:var(--card)}th,td{border-bottom:1px solid var(--line);padding:5px 8px;text-align:left;vertical-align:top}
th{font-size:12px;color:var(--muted);font-weight:600;background:#fafaf8}td.num{text-align:right;font-variant-numeric:tabular-nums}
.summary td a{color:var(--ink);font-weight:600;text-decoration:none}.summary td a:hover{text-decoration:underline}
.chip{display:inline-block;width:16px;height:16px;border-radius:50%;border:1px solid rgba(0,0,0,.25);vertical-align:middle;margin-right:3px}
.status{display:inline-block;padding:1px 8px;border-radius:10px;font-size:12px;font-weight:600;color:#fff}
.status.ok{background:var(--ok)}.status.info{background:var(--info)}.status.approximated{background:var(--approx)}.status.lost{background:var(--lost)}.status.error{background:var(--error)}
.flag{display:inline-block;padding:1px 6px;border-radius:4px;font-size:11px;margin:0 3px 2px 0;border:1px solid var(--line);color:var(--muted)}
.flag.review{border-color:var(--flag);color:#fff;background:var(--flag);font-weight:600}
section.material{background:var(--card);border:1px solid var(--line);border-radius:8px;padding:16px 18px;margin:22px 0}
.headline{display:flex;gap:28px;align-items:flex-start;flex-wrap:wrap}
.swatches{display:flex;gap:14px;align-items:flex-start}figure{margin:0;text-align:center}
figure img{display:block;width:160px;height:160px;image-rendering:auto;border-radius:4px;border:1px solid var(--line)}
figcaption{font-size:12px;color:var(--muted);max-width:170px;margin-top:4px}
.difference{font-size:13px;margin-top:6px}.difference b{font-size:16px}
.facts{flex:1;min-width:260px}.facts dt{font-size:12px;color:var(--muted)}.facts dd{margin:0 0 6px}
.notes{font-size:12px;color:var(--approx);margin:6px 0 0;padding-left:18px}
.review-reasons{margin:0;padding-left:18px}
.graph-wrap{overflow-x:auto;border:1px solid var(--line);border-radius:6px;background:#2b2d31;padding:4px}
svg.graph{display:block;max-width:100%;height:auto}svg.graph .link{fill:none;stroke:#e0b040;stroke-width:2}svg.graph .box{fill:#3a3d43;stroke:#15161a}svg.graph .header{fill:#4b5363}
svg.graph .material .header{fill:#5a4a80}svg.graph .image .header{fill:#2f6a5a}svg.graph .output .header{fill:#7a3f3f}
svg.graph text{font:11px 'DejaVu Sans',system-ui,sans-serif;fill:#e6e6e6}svg.graph .title{font-weight:700;font-size:12px}svg.graph .name,svg.graph .file{fill:#b8bcc6}
svg.graph .pin-value{fill:#f0d080}svg.graph .socket{fill:#e0b040;stroke:#15161a}
.found{color:var(--muted)}.sev{font-weight:600}.sev.info{color:var(--info)}.sev.approximated{color:var(--approx)}.sev.lost{color:var(--lost)}.sev.error{color:var(--error)}
code,.mono{font-family:'DejaVu Sans Mono',ui-monospace,monospace;font-size:12px}
details>summary{cursor:pointer;color:var(--muted);font-size:12px;text-transform:uppercase;letter-spacing:.04em;margin:18px 0 6px;font-weight:600}
";

        public const string DefaultTitle = "Octane Material Converter report";
        /// <summary>How many material sections one page holds; a run with more puts them on pages of their own.</summary>
        public const int MaterialsPerPage = 100;

        /// <summary>
        /// The whole report as one page, every section on it; <paramref name="outputs"/> maps written materials to their .ocs
        /// path. Swatches stored as files are linked below <paramref name="filesFolder"/> (relative to the page).
        /// </summary>
        public static string Write(IReadOnlyList<FileResult> files, IReadOnlyDictionary<MaterialResult, string> outputs, string title = DefaultTitle, string filesFolder = "")
        {
            var writer = new HtmlReportWriter(title, filesFolder, null);
            foreach (var file in files) writer.Add(file, outputs);
            return writer.Finish();
        }

        /// <summary>The folder beside a report page that holds its swatch files and section pages: "report_files" for report.html.</summary>
        public static string FilesFolder(string mainPage)
        {
            var name = mainPage.Replace('\\', '/');
            var cut = name.LastIndexOf('/');
            var stem = System.IO.Path.GetFileNameWithoutExtension(name.Substring(cut + 1));
            return name.Substring(0, cut + 1) + stem + "_files";
        }

        internal static string PartName(int part) => "part-" + (part + 1).ToString("0000", System.Globalization.CultureInfo.InvariantCulture) + ".html";

        internal static void Head(StringBuilder html, string title)
            => html.Append("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>")
                .Append(HtmlText.Escape(title)).Append("</title>\n<style>").Append(k_Style).Append("</style>\n</head>\n<body>\n");

        internal static void Header(StringBuilder html, string title, int materials, int files, int review, double? threshold)
        {
            html.Append("<header>\n<h1>").Append(HtmlText.Escape(title)).Append("</h1>\n<p class=\"meta\">").Append(materials).Append(" material(s) from ")
                .Append(files).Append(" file(s)");
            html.Append(" \u00B7 <span id=\"review-count\">").Append(review).Append("</span> flagged \u201Creview suggested\u201D (a judgement call to confirm")
                .Append(threshold.HasValue ? ", or mean \u0394E00 above " + HtmlText.Number(threshold.Value, "0.#") : "").Append(')');
            html.Append("</p>\n<p class=\"approx\">").Append(HtmlText.Escape(Swatch.Caption))
                .Append(": each material is drawn twice on a sphere in one fixed studio \u2014 as its source application shades it, and as the proposed Octane material would. ")
                .Append("\u0394E00 is the CIEDE2000 colour difference between the two over the sphere (about 1 is just noticeable).</p>\n</header>\n");
        }

        internal static void SummaryStart(StringBuilder html)
            => html.Append("<section id=\"summary\">\n<h2>Summary</h2>\n<table class=\"summary\">\n<thead><tr><th>Material</th><th>File</th><th>Status</th><th>Flags</th>")
                .Append("<th>Look</th><th class=\"num\">\u0394E00 mean</th><th class=\"num\">\u0394E00 p95</th><th class=\"num\">Approximated</th><th class=\"num\">Lost</th></tr></thead>\n<tbody>\n");

        internal static void SummaryEnd(StringBuilder html) => html.Append("</tbody>\n</table>\n</section>\n");

        /// <summary>A summary row after its link: the name's cell closed, then file, status, flags, look and counts.</summary>
        internal static string RowAfterLink(FileResult file, MaterialResult m, string? output)
        {
            var html = new StringBuilder(512);
            var preview = m.Preview;
            html.Append(HtmlText.Escape(m.Source.Name)).Append("</a></td><td class=\"mono\">").Append(HtmlText.Escape(file.DisplayPath))
                .Append("</td><td>").Append(Status(m)).Append("</td><td>").Append(Flags(m, output != null)).Append("</td><td>");
            if (preview?.Source != null) Chip(html, preview.Source, "source");
            if (preview != null) Chip(html, preview.Converted, "converted");
            html.Append("</td><td class=\"num\">").Append(preview?.Difference != null ? HtmlText.Number(preview.Difference.Mean, "0.0") : "\u2013")
                .Append("</td><td class=\"num\">").Append(preview?.Difference != null ? HtmlText.Number(preview.Difference.P95, "0.0") : "\u2013")
                .Append("</td><td class=\"num\">").Append(m.Diagnostics.CountOf(Severity.Approximated))
                .Append("</td><td class=\"num\">").Append(m.Diagnostics.CountOf(Severity.Lost)).Append("</td></tr>\n");
            return html.ToString();
        }

        /// <summary>A summary row's opening up to its link target.</summary>
        internal static void RowStart(StringBuilder html, string name) => html.Append("<tr data-material=\"").Append(HtmlText.Escape(name)).Append("\"><td><a href=\"");

        internal static void Material(StringBuilder html, int index, FileResult file, MaterialResult m, string? output, string swatchPrefix)
        {
            var preview = m.Preview;
            html.Append("<section class=\"material\" id=\"m").Append(index + 1).Append("\" data-material=\"").Append(HtmlText.Escape(m.Source.Name)).Append("\">\n<h2>")
                .Append(HtmlText.Escape(m.Source.Name)).Append(' ').Append(Status(m)).Append(' ').Append(Flags(m, output != null)).Append("</h2>\n<div class=\"headline\">\n");
            if (preview != null)
            {
                html.Append("<div class=\"preview\"><div class=\"swatches\">");
                if (preview.Source != null) Figure(html, preview.Source, "source", "Source", swatchPrefix);
                Figure(html, preview.Converted, "converted", "Octane", swatchPrefix);
                html.Append("</div>\n<div class=\"difference\">");
                if (preview.Difference != null)
                    html.Append("\u0394E00 mean <b>").Append(HtmlText.Number(preview.Difference.Mean, "0.0")).Append("</b> \u00B7 p95 <b>")
                        .Append(HtmlText.Number(preview.Difference.P95, "0.0")).Append("</b>")
                        .Append(preview.ReviewSuggested ? " \u00B7 above the review threshold " + HtmlText.Number(preview.Threshold, "0.#") : "");
                else html.Append("No source preview for this format: no difference measured.");
                html.Append("</div>\n<p class=\"approx\">").Append(HtmlText.Escape(Swatch.Caption)).Append("</p>");
                var notes = new List<string>();
                if (preview.Source != null) foreach (var n in preview.Source.Notes) notes.Add("source: " + n);
                foreach (var n in preview.Converted.Notes) notes.Add("Octane: " + n);
                if (notes.Count > 0)
                {
                    html.Append("<ul class=\"notes\">");
                    foreach (var n in notes) html.Append("<li>").Append(HtmlText.Escape(n)).Append("</li>");
                    html.Append("</ul>");
                }
                html.Append("</div>\n");
            }
            html.Append("<dl class=\"facts\"><dt>Source</dt><dd class=\"mono\">").Append(HtmlText.Escape(m.Source.Location.ToString().Length > 0 ? m.Source.Location.ToString() : file.Path))
                .Append("</dd><dt>Flavour / interpretation</dt><dd>").Append(HtmlText.Escape(m.Surface.Flavour)).Append(" \u00B7 ").Append(HtmlText.Escape(m.Surface.Interpretation));
            if (m.Surface.RoughnessCurve != null) html.Append(" \u00B7 roughness curve: ").Append(HtmlText.Escape(m.Surface.RoughnessCurve));
            html.Append("</dd>");
            if (m.Source.Exporter != null || file.Exporter != null)
                html.Append("<dt>Exporter</dt><dd>").Append(HtmlText.Escape(m.Source.Exporter ?? file.Exporter)).Append("</dd>");
            var folder = FolderOf(m.Source.Location.File ?? file.Path);
            var reasons = ReviewRule.Reasons(m);
            if (reasons.Count > 0)
            {
                html.Append("<dt>Review suggested</dt><dd><ul class=\"review-reasons\">");
                foreach (var reason in reasons) html.Append("<li>").Append(HtmlText.Escape(Shorten(reason, folder))).Append("</li>");
                html.Append("</ul></dd>");
            }
            html.Append("<dt>Output</dt><dd class=\"mono\">").Append(output != null ? HtmlText.Escape(output) : "not written").Append("</dd></dl>\n</div>\n");

            SourceProperties(html, m, folder);
            Surface(html, m, folder);
            html.Append("<h3>Proposed Octane graph</h3>\n<div class=\"graph-wrap\">").Append(GraphDiagram.ToSvg(m.Build.Graph)).Append("</div>\n");
            html.Append("<h3>Diagnostics</h3>\n");
            DiagnosticsTable(html, m.Diagnostics, folder);
            html.Append("</section>\n");
        }

        private static void SourceProperties(StringBuilder html, MaterialResult m, string folder)
        {
            html.Append("<h3>Source properties</h3>\n<table class=\"source-properties\"><thead><tr><th>Property</th><th>Value</th><th>Where</th></tr></thead><tbody>");
            foreach (var p in m.Source.Properties)
            {
                // A map statement is both a property and a texture: list it once, as the texture, which says whether it was found.
                if (IsTextureStatement(m, p)) continue;
                html.Append("<tr><td class=\"mono\">").Append(HtmlText.Escape(p.Name)).Append("</td><td class=\"mono\">").Append(HtmlText.Escape(p.Value.ToString()))
                    .Append("</td>");
                Where(html, p.Location, folder);
                html.Append("</tr>");
            }
            foreach (var t in m.Source.Textures)
            {
                html.Append("<tr><td class=\"mono\">").Append(HtmlText.Escape(t.Slot)).Append("</td><td class=\"mono\">").Append(HtmlText.Escape(t.PathAsWritten));
                if (t.ResolvedPath == null) html.Append(" <span class=\"sev lost\">(missing)</span>");
                else if (t.ResolvedHow != null && t.ResolvedHow != "as written")
                    html.Append(" <span class=\"found\" title=\"").Append(HtmlText.Escape(t.ResolvedPath)).Append("\">(found ").Append(HtmlText.Escape(Shorten(t.ResolvedHow, folder))).Append(")</span>");
                html.Append("</td>");
                Where(html, t.Location, folder);
                html.Append("</tr>");
            }
            html.Append("</tbody></table>\n");
        }

        private static bool IsTextureStatement(MaterialResult m, SourceProperty p)
        {
            if (p.Location.Line <= 0) return false;
            foreach (var t in m.Source.Textures)
                if (t.Slot == p.Name && t.Location.Line == p.Location.Line && t.Location.File == p.Location.File) return true;
            return false;
        }

        /// <summary>A location cell: relative to the material's folder (the full path in the tooltip), so rows stay readable.</summary>
        private static void Where(StringBuilder html, SourceLocation location, string folder)
        {
            var full = location.ToString();
            html.Append("<td class=\"mono\" title=\"").Append(HtmlText.Escape(full)).Append("\">").Append(HtmlText.Escape(Shorten(full, folder))).Append("</td>");
        }

        /// <summary><paramref name="text"/> with the material's folder left out of every path in it.</summary>
        private static string Shorten(string text, string folder)
        {
            if (folder.Length == 0) return text;
            return text.Replace(folder + "/", "").Replace(folder + "\\", "");
        }

        /// <summary>The folder of a source file, which its locations are shown relative to ("" when the path names none).</summary>
        private static string FolderOf(string path)
        {
            var cut = Math.Max(path.LastIndexOf('/'), path.LastIndexOf('\\'));
            return cut > 0 ? path.Substring(0, cut) : "";
        }

        private static void Surface(StringBuilder html, MaterialResult m, string folder)
        {
            html.Append("<h3>Surface description</h3>\n<table class=\"surface\"><thead><tr><th>Channel</th><th>Value</th><th>From</th><th>Note</th></tr></thead><tbody>");
            foreach (var row in SurfaceRows.Of(m.Surface))
                html.Append("<tr><td>").Append(HtmlText.Escape(row[0])).Append("</td><td class=\"mono\">").Append(HtmlText.Escape(row[1])).Append("</td><td class=\"mono\">")
                    .Append(HtmlText.Escape(Shorten(row[2], folder))).Append("</td><td>").Append(HtmlText.Escape(row[3])).Append("</td></tr>");
            html.Append("</tbody></table>\n");
        }

        private static void DiagnosticsTable(StringBuilder html, IEnumerable<Diagnostic> diagnostics, string folder)
        {
            var any = false;
            foreach (var d in diagnostics)
            {
                if (!any)
                {
                    html.Append("<table class=\"diagnostics\"><thead><tr><th>Severity</th><th>Code</th><th>Where</th><th>What</th><th>What we did</th></tr></thead><tbody>");
                    any = true;
                }
                var severity = d.Severity.ToString().ToLowerInvariant();
                html.Append("<tr class=\"").Append(severity).Append("\"><td class=\"sev ").Append(severity).Append("\">").Append(severity).Append("</td><td class=\"mono\">")
                    .Append(HtmlText.Escape(d.Code)).Append("</td>");
                Where(html, d.Location, folder);
                html.Append("<td>").Append(HtmlText.Escape(Shorten(d.Message, folder))).Append(d.Count > 1 ? " (\u00D7" + d.Count + ")" : "").Append("</td><td>").Append(HtmlText.Escape(d.Action)).Append("</td></tr>");
            }
            html.Append(any ? "</tbody></table>\n" : "<p class=\"meta\">None.</p>\n");
        }

        /// <summary>The diagnostics of the files that have some, by path.</summary>
        internal static void FileDiagnostics(StringBuilder html, IReadOnlyList<KeyValuePair<string, DiagnosticBag>> files)
        {
            if (files.Count == 0) return;
            html.Append("<section class=\"material\" id=\"files\">\n<h2>File diagnostics</h2>\n");
            foreach (var f in files)
            {
                html.Append("<h3 class=\"mono\">").Append(HtmlText.Escape(f.Key)).Append("</h3>\n");
                DiagnosticsTable(html, f.Value, FolderOf(f.Key));
            }
            html.Append("</section>\n");
        }

        private static void Figure(StringBuilder html, Swatch swatch, string cls, string label, string swatchPrefix)
        {
            html.Append("<figure class=\"swatch ").Append(cls).Append("\"><img src=\"");
            if (swatch.File != null) html.Append(HtmlText.Escape(swatchPrefix + swatch.File)).Append("\" loading=\"lazy");
            else if (swatch.HasPixels) html.Append("data:image/png;base64,").Append(Convert.ToBase64String(SwatchPng.Encode(swatch)));
            html.Append("\" width=\"").Append(swatch.Width).Append("\" height=\"").Append(swatch.Height).Append("\" alt=\"").Append(label).Append(" swatch (approximate): ")
                .Append(HtmlText.Escape(swatch.Model)).Append("\"><figcaption><b>").Append(label).Append("</b> \u2014 ").Append(HtmlText.Escape(swatch.Model))
                .Append(swatch.HasPlaceholder ? "; hatched corner: a placeholder tint stands in for an image" : "").Append("</figcaption></figure>");
        }

        /// <summary>The sphere's mean displayed colour as a small dot, so the summary shows each material's look without repeating the images.</summary>
        private static void Chip(StringBuilder html, Swatch swatch, string side)
        {
            var mean = swatch.MeanColor;
            if (mean == null) return;
            html.Append("<span class=\"chip ").Append(side).Append("\" title=\"").Append(side).Append("\" style=\"background:rgb(")
                .Append(mean[0]).Append(',').Append(mean[1]).Append(',').Append(mean[2]).Append(")\"></span>");
        }

        private static string Status(MaterialResult m)
        {
            var worst = m.WorstSeverity;
            var status = worst == null ? "ok" : worst.Value.ToString().ToLowerInvariant();
            return "<span class=\"status " + status + "\">" + status + "</span>";
        }

        private static string Flags(MaterialResult m, bool written)
        {
            var flags = new StringBuilder();
            if (ReviewRule.AsksForReview(m))
                flags.Append("<span class=\"flag review\" title=\"").Append(HtmlText.Escape(string.Join("\n", ReviewRule.Reasons(m)))).Append("\">review suggested</span>");
            if (m.IsUsed == false) flags.Append("<span class=\"flag\">unused</span>");
            if (!written) flags.Append("<span class=\"flag\">not written</span>");
            if (m.Preview != null && (m.Preview.Converted.HasPlaceholder || m.Preview.Source?.HasPlaceholder == true)) flags.Append("<span class=\"flag\">placeholder texture</span>");
            return flags.ToString();
        }
    }
}

# Per format family, from a matconv report.json: materials by status, then diagnostics by severity (a folded diagnostic
# counts as often as it occurred). Usage: jq -r -f Tools~/severity-counts.jq OUT/report.json
def family: {"obj": "MTL", "mtl": "MTL", "fbx": "FBX", "gltf": "glTF", "glb": "glTF", "unity": "Unity"}[.];
def diagnostics: [.diagnostics[], .materials[].diagnostics[]];
. as $report
| "| format | materials | status lost | approximated | info or ok | lost diagnostics | approximated | info |",
  "|---|---|---|---|---|---|---|---|",
  (["MTL", "FBX", "glTF", "Unity"][] as $f
   | [$report.files[] | select((.format | family) == $f)] as $files
   | [$files[].materials[].status] as $status
   | [$files[] | diagnostics[] | {s: .severity, n: (.count // 1)}] as $d
   | def sev($s): [$d[] | select(.s == $s) | .n] | add // 0;
   "| \($f) | \($status | length) | \([$status[] | select(. == "lost")] | length) | \([$status[] | select(. == "approximated")] | length) | \([$status[] | select(. == "info" or . == "ok")] | length) | \(sev("lost")) | \(sev("approximated")) | \(sev("info")) |")

#!/usr/bin/env bash
# flowcave's tracer against VTK's vtkStreamTracer on the same tornado field, seeds and step,
# measured in one run: plain streamlines (flowcave --frame none vs VTK without vorticity) and
# with the ribbon frame (flowcave --frame linearized vs VTK's default, which computes vorticity
# and the ribbon rotation). Prints every JSON line, then one with the ratios of vertices/s.
# Needs python3-vtk9 (scripts/install-deps.sh --peers) and a built flowcave.
set -euo pipefail
cd "$(dirname "$0")/../.."
dims=${DIMS:-128} seeds=${SEEDS:-10000} steps=${MAX_STEPS:-500} runs=${RUNS:-5}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fc=build/master/flowcave
args=(--field tornado --dims "$dims" --seeds "$seeds" --max-steps "$steps")
$fc trace "${args[@]}" -q --out "$tmp/lines.vtk" --write-field "$tmp/field.vti" --write-seeds "$tmp/seeds.txt" >/dev/null
peer=(/usr/bin/python3 bench/peers/vtk_stream_tracer.py --field "$tmp/field.vti" --seeds "$tmp/seeds.txt"
      --step 0.25 --step-unit cell --max-steps "$steps" --runs "$runs")
ours=$($fc bench trace "${args[@]}" --runs "$runs" --frame none)
ours_frame=$($fc bench trace "${args[@]}" --runs "$runs" --frame linearized)
vtk_plain=$("${peer[@]}" --no-vorticity)
vtk_frame=$("${peer[@]}")
printf '%s\n' "$ours" "$ours_frame" "$vtk_plain" "$vtk_frame"
/usr/bin/python3 - "$ours" "$ours_frame" "$vtk_plain" "$vtk_frame" <<'PY'
import json, sys
a, b, p, q = (json.loads(x) for x in sys.argv[1:5])
print(json.dumps({"bench": "trace_vs_vtkStreamTracer",
                  "ratio_plain": a["vertices_per_s"] / p["vertices_per_s"],
                  "ratio_with_frame": b["vertices_per_s"] / q["vertices_per_s"],
                  "flowcave_threads": a["threads"], "vtk_threads": 1}))
PY

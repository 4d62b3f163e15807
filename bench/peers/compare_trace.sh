#!/usr/bin/env bash
# flowcave's tracer against VTK's vtkStreamTracer on the same tornado field, seeds and step,
# measured in one run. Prints both JSON lines and one with the ratio of vertices per second.
# Needs python3-vtk9 (scripts/install-deps.sh --peers) and a built flowcave.
set -euo pipefail
cd "$(dirname "$0")/../.."
dims=${DIMS:-128} seeds=${SEEDS:-10000} steps=${MAX_STEPS:-500} runs=${RUNS:-5}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fc=build/master/flowcave
$fc trace --field tornado --dims "$dims" --seeds "$seeds" --max-steps "$steps" -q \
  --out "$tmp/lines.vtk" --write-field "$tmp/field.vti" --write-seeds "$tmp/seeds.txt" >/dev/null
ours=$($fc bench trace --field tornado --dims "$dims" --seeds "$seeds" --max-steps "$steps" --runs "$runs")
ours_noframe=$($fc bench trace --field tornado --dims "$dims" --seeds "$seeds" --max-steps "$steps" --runs "$runs" --no-frame)
peer=$(/usr/bin/python3 bench/peers/vtk_stream_tracer.py --field "$tmp/field.vti" --seeds "$tmp/seeds.txt" \
  --step 0.25 --step-unit cell --max-steps "$steps" --runs "$runs")
echo "$ours"
echo "$ours_noframe"
echo "$peer"
/usr/bin/python3 - "$ours" "$ours_noframe" "$peer" <<'PY'
import json, sys
a, b, p = (json.loads(x) for x in sys.argv[1:4])
print(json.dumps({"bench": "trace_vs_vtkStreamTracer",
                  "ratio_vertices_per_s": a["vertices_per_s"] / p["vertices_per_s"],
                  "ratio_vertices_per_s_no_frame": b["vertices_per_s"] / p["vertices_per_s"],
                  "flowcave_threads": a["threads"], "vtk_threads": 1}))
PY

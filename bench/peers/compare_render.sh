#!/usr/bin/env bash
# flowcave's frame times (opaque, MBOIT-4, blended) against VTK's (opaque, depth peeling) on
# the same tornado tube mesh at 1920x1080, on the same machine, in one run; the last line has
# the ratios issue 19 sets goals for. ONLY=1 times just flowcave's opaque and mboit4 rows. VTK needs a display:
# it runs under xvfb-run. Needs python3-vtk9 (scripts/install-deps.sh --peers).
set -euo pipefail
cd "$(dirname "$0")/../.."
runs=${RUNS:-5}
opacity=()
if [ -n "${ALPHA:-}" ]; then opacity=(--alpha "$ALPHA"); fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
if [ -n "${ONLY:-}" ]; then
  ours=$(for mode in opaque mboit4; do build/master/flowcave bench render --runs "$runs" --only "$mode" "${opacity[@]}" --write-mesh "$tmp/mesh.vtk"; done)
else
  ours=$(build/master/flowcave bench render --runs "$runs" "${opacity[@]}" --write-mesh "$tmp/mesh.vtk")
fi
peer=$(xvfb-run -a -s "-screen 0 1920x1080x24" /usr/bin/python3 bench/peers/vtk_render.py "$tmp/mesh.vtk" --runs "$runs")
echo "$ours"
echo "$peer"
/usr/bin/python3 - "$ours" "$peer" <<'PY'
import json, sys
ours = {d["mode"]: d for d in map(json.loads, sys.argv[1].splitlines())}
peer = {d["mode"]: d for d in map(json.loads, sys.argv[2].splitlines())}
print(json.dumps({"bench": "render_vs_vtk",
                  # issue 19's goals: <= 0.8, <= 1.6 and >= 6
                  "opaque_over_vtk_opaque": ours["opaque"]["median_ms"] / peer["opaque"]["median_ms"],
                  "mboit4_over_our_opaque": ours["mboit4"]["median_ms"] / ours["opaque"]["median_ms"],
                  "vtk_depth_peeling_over_mboit4": peer["depth_peeling"]["median_ms"] / ours["mboit4"]["median_ms"],
                  "mboit4_over_vtk_opaque": ours["mboit4"]["median_ms"] / peer["opaque"]["median_ms"]}))
PY

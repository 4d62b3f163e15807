#!/usr/bin/env bash
# Re-renders the papers' figures (docs/figures.md) headless, each from its shipped scene in
# config/scenes, into docs/figures/NAME.png (or the folder given as the first argument).
#   scripts/figures.sh            build, then write docs/figures/*.png
#   scripts/figures.sh /tmp/figs  the same into another folder
# Every figure is one frame of `flowcave render --window no` at 640 x 360 with the scene's
# legend, from the default framing view; no geometry cache, so each is built from scratch.
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-docs/figures}"
scripts/install-deps.sh
scripts/build.sh >/dev/null
mkdir -p "$out"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# figure NAME SCENE [flowcave render options...]
figure() {
  local name="$1" scene="$2"
  shift 2
  echo "figures: $name ($scene)"
  if ! build/master/flowcave render --scene "$scene" --window no --width 640 --height 360 --cache none \
    --out "$work/$name" "$@" >"$work/$name.log" 2>&1; then
    cat "$work/$name.log" >&2
    exit 1
  fi
  cp "$work/$name/frame_0000.png" "$out/$name.png"
}

# A shipped scene with a JSON merge patch on top, written to the work folder.
patched_scene() {
  python3 - "$1" "$2" "$3" <<'PY'
import json, sys
def merge(a, b):
    for k, v in b.items():
        if v is None: a.pop(k, None)
        elif isinstance(v, dict) and isinstance(a.get(k), dict): merge(a[k], v)
        else: a[k] = v
    return a
scene = json.load(open(sys.argv[1]))
json.dump(merge(scene, json.loads(sys.argv[2])), open(sys.argv[3], "w"))
PY
}

s=config/scenes
# Geometric flow visualization (controllable shape and volumetric appearance).
figure gf_fig01_pipeline "$s/tornado_demo.json"
figure gf_fig07_volumetric "$s/tornado_volumetric.json"
figure gf_fig07_constant_opacity "$s/constant_opacity.json"
figure gf_fig09_ribbons "$s/tornado_ribbons.json"
figure gf_fig10_curvature_ribbons "$s/curvature_ribbons.json"
# Dense integral lines: halos and ambient occlusion.
figure dl_fig04_halos_ao "$s/dense_lines.json"
figure dl_fig06_vortex_cores "$s/vortex_cores.json"
figure dl_fig07_turbulence "$s/turbulence.json"
patched_scene "$s/turbulence.json" '{"render": {"lines": {"color_attribute": "not_turbulence", "opacity_attribute": "not_turbulence"}}}' "$work/inverse.json"
figure dl_fig07_turbulence_inverse "$work/inverse.json"
# Animated illuminated lines: stair and dash pulses.
figure ail_stairs "$s/pulse_stairs.json"
figure ail_dashes "$s/pulse_dashes.json"
# Rendering implicit flow volumes.
figure ifv_fig01a_tornado_box "$s/tornado_implicit_box.json"
figure ifv_fig04b_painted "$s/uniform_painted.json"
figure ifv_fig05_06_dual_texture "$s/dual_texture.json"
figure ifv_fig08_09_stream_surfaces "$s/stream_surfaces.json"
echo "figures: wrote $(ls "$out"/*.png | wc -l) images to $out"

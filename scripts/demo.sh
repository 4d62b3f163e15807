#!/usr/bin/env bash
# The main job: installs dependencies, builds, and runs the built-in tornado demo: trace the
# tornado (RK4, curve attributes), extrude glyphs (circle-to-ribbon morph, ramp kernel) and
# render them headless with EGL to out/frame_0000.png and .exr; the traced lines also go to
# out/tornado_lines.vtk for ParaView. (A window where there is a display comes with the
# display issues; until then the demo renders headless everywhere.)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
mkdir -p out
build/master/flowcave trace --field tornado --dims 64 --seeds 353 --max-steps 400 \
  --direction both --frame linearized --out out/tornado_lines.vtk
build/master/flowcave render --field tornado --dims 64 --seeds 353 --max-steps 300 \
  --scene config/scenes/tornado_ribbons.json --width 1280 --height 960 --out out "$@"

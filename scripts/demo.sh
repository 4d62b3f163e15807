#!/usr/bin/env bash
# The main job: installs dependencies, builds, and runs the built-in tornado demo: trace the
# tornado (RK4, curve attributes), compute line ambient occlusion (128^3 voxels, r = 20, two
# subdivisions), extrude tubes (ramp kernel), and render them: the longest lines opaque with
# silhouettes (focus), the rest volumetric and transparent with MBOIT (context), AO darkening
# both. In a window where there is a display (Escape closes it), else headless with EGL;
# either way the last frame goes to out/frame_0000.png and .exr. The traced lines also go to
# out/tornado_lines.vtk for ParaView. Extra arguments go to `flowcave render`.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
mkdir -p out
build/master/flowcave trace --field tornado --dims 64 --seeds 353 --max-steps 400 \
  --direction both --frame linearized --out out/tornado_lines.vtk
build/master/flowcave render --field tornado --dims 64 --seeds 353 --max-steps 300 \
  --scene config/scenes/tornado_demo.json --width 1280 --height 960 --out out "$@"

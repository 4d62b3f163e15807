#!/usr/bin/env bash
# The main job: installs dependencies, builds, and runs the built-in tornado demo.
# Today the demo traces the tornado (RK4, two-particle frames, curve attributes) and writes the
# lines to out/tornado_lines.vtk (open it in ParaView); rendering joins in later issues.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
mkdir -p out
build/master/flowcave trace --field tornado --dims 64 --seeds 353 --max-steps 400 \
  --direction both --frame linearized --out out/tornado_lines.vtk "$@"

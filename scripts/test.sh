#!/usr/bin/env bash
# Installs dependencies, builds, and runs the whole test suite (ctest).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh -DFLOWCAVE_BUILD_TESTS=ON
cd build
ctest --output-on-failure --parallel "$(nproc)"

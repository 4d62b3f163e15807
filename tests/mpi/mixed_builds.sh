#!/usr/bin/env bash
# Ranks of different flowcave builds refuse to start together, with a message naming the rank.
# Usage: mixed_builds.sh FLOWCAVE DISPLAY
set -uo pipefail
fc=$1 display=$2
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
args=(run --display "$display" --window no --dims 16 --seeds 5 --max-steps 10 --cache none --out /tmp/flowcave-mixed-builds)
timeout 60 mpirun --oversubscribe -np 1 "$fc" "${args[@]}" : -np 1 env FLOWCAVE_BUILD_TAG=other "$fc" "${args[@]}" 2>&1
echo "exit $?"

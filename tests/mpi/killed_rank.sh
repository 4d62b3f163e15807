#!/usr/bin/env bash
# Killing one rank (a renderer, or the master: rank 0) ends the whole job within seconds, with a
# message naming the rank (no hang). Usage: killed_rank.sh FLOWCAVE DISPLAY SCRATCH RANK
set -uo pipefail
fc=$1 display=$2 out=$3 rank=${4:-1}
. "$(dirname "$0")/rank_rendering.sh"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
rm -rf "$out" && mkdir -p "$out"
timeout 60 mpirun --oversubscribe -np 3 "$fc" run --display "$display" --window no --dims 24 --seeds 20 --max-steps 40 \
  --frames 1000000 --cache none --out "$out/frames" > "$out/log" 2>&1 &
job=$!
victim=$(rank_rendering "$out" "$rank")
[ -n "$victim" ] || { echo "rank $rank never started"; cat "$out/log"; exit 1; }
start=$(date +%s%N)
kill -9 "$victim"
wait "$job"
seconds=$(( ($(date +%s%N) - start) / 1000000000 ))
grep -i "rank $rank" "$out/log" | head -3
if [ "$seconds" -gt 10 ]; then echo "the job took $seconds s to end"; exit 1; fi
grep -q "rank $rank" "$out/log" || { echo "no message names rank $rank"; exit 1; }
echo "job ended ${seconds} s after rank $rank was killed"

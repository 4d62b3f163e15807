#!/usr/bin/env bash
# Stopping one rank (SIGSTOP: a hung renderer, a stuck driver, a frozen node; or the master,
# rank 0) ends the whole job within a few seconds of the display's "frame_timeout", with a
# message naming the stopped rank and its node. Usage: hung_rank.sh FLOWCAVE DISPLAY SCRATCH RANK
set -uo pipefail
fc=$1 display=$2 out=$3 rank=${4:-1}
. "$(dirname "$0")/rank_rendering.sh"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
rm -rf "$out" && mkdir -p "$out"
# The display with a 2-second frame timeout.
sed '0,/{/s//{"frame_timeout": 2,/' "$display" > "$out/display.json"
timeout 90 mpirun --oversubscribe -np 3 "$fc" run --display "$out/display.json" --window no --dims 24 --seeds 20 --max-steps 40 \
  --frames 1000000 --cache none --out "$out/frames" > "$out/log" 2>&1 &
job=$!
victim=$(rank_rendering "$out" "$rank")
[ -n "$victim" ] || { echo "rank $rank never started"; cat "$out/log"; kill $job; exit 1; }
start=$(date +%s%N)
kill -STOP "$victim"
wait "$job"
code=$?
seconds=$(( ($(date +%s%N) - start) / 1000000000 ))
kill -9 "$victim" 2>/dev/null
grep "rank $rank\|no word from the master" "$out/log" | head -3
if [ "$code" -eq 124 ]; then echo "the job hung: timeout killed it"; exit 1; fi
if [ "$seconds" -gt 20 ]; then echo "the job took $seconds s to end"; exit 1; fi
if [ "$rank" -eq 0 ]; then
  grep -q "no word from the master (rank 0, node $(hostname)" "$out/log" || { echo "no message names the master"; cat "$out/log"; exit 1; }
else
  grep -q "rank $rank (node $(hostname)) did not reach the barrier of frame" "$out/log" || { echo "no message names rank $rank"; cat "$out/log"; exit 1; }
fi
echo "job ended ${seconds} s after rank $rank was stopped"

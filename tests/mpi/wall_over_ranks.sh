#!/usr/bin/env bash
# A 3-tile wall driven by 3 MPI ranks, headless, equals the same wall rendered by one process,
# tile for tile (flowcave compare: at most 1/255 per channel); every rank swaps the same frames
# with the same phase, scene and style version, and a style edit at frame 1 (another colormap,
# from an edits file) reaches every rank before the frame that uses it. Usage: wall_over_ranks.sh FLOWCAVE DISPLAY SCRATCH
set -euo pipefail
fc=$1 display=$2 out=$3
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
rm -rf "$out" && mkdir -p "$out"
echo '{"frame": 1, "patch": {"render": {"colormap": "magma"}}}' > "$out/edits.jsonl"
scene=(--dims 24 --seeds 40 --max-steps 80 --sigma 40 --focus "length>=0.3" --outlines --cache none --window no --frames 3 --edits "$out/edits.jsonl")
timeout 120 mpirun --oversubscribe -np 3 "$fc" run --display "$display" "${scene[@]}" --out "$out/mpi" --swap-log "$out/swaps.jsonl"
# As between machines: chunked MPI_Bcast with LZ4, no shared-memory window.
FLOWCAVE_MPI_SHARED_MEMORY=0 timeout 120 mpirun --oversubscribe -x FLOWCAVE_MPI_SHARED_MEMORY -np 3 "$fc" run --display "$display" \
  "${scene[@]}" --compress --out "$out/mpi_lz4"
"$fc" run --display "$display" "${scene[@]}" --out "$out/single"
for f in "$out"/single/*.png; do
  for run in mpi mpi_lz4; do
    "$fc" compare "$f" "$out/$run/$(basename "$f")" > /dev/null || { echo "$run differs: $(basename "$f")"; exit 1; }
  done
done
for r in 0 1 2; do
  log="$out/swaps.jsonl.rank$r"
  [ "$(wc -l < "$log")" -eq 3 ] || { echo "rank $r swapped $(wc -l < "$log") times, not 3"; exit 1; }
  grep -q '"frame":0,"phase":0.0,"scene_version":1,"style_version":1' "$log" || { echo "rank $r: frame 0 not on scene 1, style 1"; exit 1; }
  for f in 1 2; do
    grep -q "\"frame\":$f,.*\"scene_version\":1,\"style_version\":2" "$log" || { echo "rank $r: frame $f not on scene 1, style 2"; exit 1; }
  done
done
echo "3 ranks (shared memory, and chunked LZ4 broadcasts): every tile matches the single-process wall; every rank swapped frames 0-2 on the same scene and style versions"

#!/usr/bin/env bash
# Live edits on the 3 x 2 wall, with renderer threads in one process and over 3 MPI ranks: an
# edits file with a render-only edit at frame 5, a filter edit at 10 and a glyph edit at 20.
# Checked: every window of every rank swaps each frame on the same scene and style versions;
# the style switches at frame 5 (no upload), the scenes after the geometry edits (one upload
# each, on every window at once); the images before and after each edit differ; and the last
# frame equals a fresh session started with the patched spec (two ways, one answer).
# Usage: live_edits.sh FLOWCAVE DISPLAY SCRATCH
set -euo pipefail
fc=$1 display=$2 out=$3
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
rm -rf "$out" && mkdir -p "$out"
cat > "$out/edits.jsonl" <<'EDITS'
{"frame": 5, "patch": {"render": {"colormap": "magma", "background": [0.3, 0.3, 0.35, 1]}}}
{"frame": 10, "patch": {"filters": ["length>=1.2"]}}
{"frame": 20, "patch": {"extrusion": {"radius": 0.02, "glyphs": {"stops": [{"value": 0, "glyph": {"shape": "star", "vertices": 8}}]}}}}
EDITS
scene=(--dims 24 --seeds 60 --max-steps 80 --direction both --outlines)
view=(--display "$display" --scale 0.05 --cache none --window no --frames 24)
# Each frame waits for the rebuild in flight: the scenes switch on the edits' own frames, however
# slow the machine (a sanitizer build beside other tests took more than three frames to rebuild).
"$fc" run "${view[@]}" "${scene[@]}" --edits "$out/edits.jsonl" --wait-for-rebuilds --out "$out/threads" --swap-log "$out/threads.jsonl" > /dev/null
timeout 120 mpirun --oversubscribe -np 3 "$fc" run "${view[@]}" "${scene[@]}" --edits "$out/edits.jsonl" --wait-for-rebuilds --out "$out/mpi" \
  --swap-log "$out/mpi.jsonl" > /dev/null
"$fc" scene --print "${scene[@]}" --edits "$out/edits.jsonl" -o "$out/patched.json" 2> /dev/null
"$fc" run "${view[@]}" --scene "$out/patched.json" --out "$out/fresh" > /dev/null
# The swap logs: per frame one scene and style version for all six windows; versions and
# uploads as the edits say. Prints "frame scene style" per frame.
check_log() {
  /usr/bin/python3 - "$@" <<'PY'
import json, sys
swaps = [json.loads(l) for f in sys.argv[1:] for l in open(f)]
by_frame = {}
for s in swaps: by_frame.setdefault(s["frame"], []).append(s)
assert sorted(by_frame) == list(range(24)), sorted(by_frame)
first_scene = {}
for f in range(24):
    w = by_frame[f]
    assert len(w) == 6, f"frame {f}: {len(w)} windows swapped"
    versions = {(s["scene_version"], s["style_version"]) for s in w}
    assert len(versions) == 1, f"frame {f}: windows disagree: {versions}"
    scene, style = versions.pop()
    assert len({s["uploads"] for s in w}) == 1, f"frame {f}: uploads differ between windows"
    first_scene.setdefault(scene, f)
    assert all(s["uploads"] == scene for s in w), f"frame {f}: {w[0]['uploads']} uploads for scene version {scene}"
    print(f, scene, style)
assert by_frame[4][0]["style_version"] == 1 and by_frame[5][0]["style_version"] == 2, "the render-only edit is not drawn at frame 5"
assert by_frame[9][0]["scene_version"] == 1, "a scene changed before the filter edit"
assert sorted(first_scene) == [1, 2, 3], f"scene versions {sorted(first_scene)}"
assert first_scene[2] == 10 and first_scene[3] == 20, f"scenes first drawn at {first_scene}, not at the edits' frames"
PY
}
check_log "$out/threads.jsonl" > "$out/threads.versions"
check_log "$out"/mpi.jsonl.rank* > "$out/mpi.versions"
differ() { ! "$fc" compare --tolerance 0 "$1" "$2" > /dev/null; }
frame_of() { awk -v s="$2" '$2 == s { print $1; exit }' "$1"; }
for run in threads mpi; do
  filtered=$(frame_of "$out/$run.versions" 2) starred=$(frame_of "$out/$run.versions" 3)
  for tile in "$out/fresh"/*_frame_0023.png; do
    name=$(basename "$tile" _frame_0023.png)
    at() { printf '%s/%s/%s_frame_%04d.png' "$out" "$run" "$name" "$1"; }
    # A tile showing lines changes with every edit; an empty one (above the lines) only with
    # the background.
    differ "$(at 4)" "$(at 5)" || { echo "$run $name: the render-only edit changed nothing"; exit 1; }
    "$fc" compare "$(at 23)" "$tile" > /dev/null || { echo "$run $name: the last frame differs from a fresh session with the patched spec"; exit 1; }
  done
  changed=0
  for tile in "$out/fresh"/*_frame_0023.png; do
    name=$(basename "$tile" _frame_0023.png)
    at() { printf '%s/%s/%s_frame_%04d.png' "$out" "$run" "$name" "$1"; }
    differ "$(at $((filtered - 1)))" "$(at "$filtered")" && differ "$(at $((starred - 1)))" "$(at "$starred")" && changed=$((changed + 1))
  done
  [ "$changed" -gt 0 ] || { echo "$run: no tile changed with the filter and glyph edits"; exit 1; }
done
echo "live edits on the 3 x 2 wall, threads and 3 MPI ranks: all windows switch style at frame 5 and scenes at the same frames; each edit changes the tiles; the last frame equals a fresh session with the patched spec"

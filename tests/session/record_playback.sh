#!/usr/bin/env bash
# Edits are recorded with the input and played back frame for frame: a session with an edits
# file (render-only, filter and glyph edits) recorded, then played back without it, swaps the
# same scene and style versions on the same frames and writes the same images.
# Usage: record_playback.sh FLOWCAVE SCRATCH
set -euo pipefail
fc=$1 out=$2
rm -rf "$out" && mkdir -p "$out"
cat > "$out/edits.jsonl" <<'EDITS'
{"frame": 2, "patch": {"render": {"colormap": "coolwarm"}}}
{"frame": 4, "patch": {"filters": ["length>=1.2"]}}
{"frame": 6, "patch": {"extrusion": {"radius": 0.015}}}
{"frame": 6, "patch": {"render": {"transparency": "mboit", "alpha": 0.6}}}
EDITS
# 30 frames: the rebuilds of the edits at frames 4 and 6 finish whenever they finish (a frame
# waits at most a quarter of a frame), and under a sanitizer beside other tests that took more
# than the four frames after the last edit that a 10-frame run left them.
run=(run --display config/displays/desktop.json --scale 0.2 --cache none --window no --frames 30 --dims 24 --seeds 80 --max-steps 80 --direction both)
"$fc" "${run[@]}" --edits "$out/edits.jsonl" --record "$out/session.jsonl" --out "$out/live" --swap-log "$out/live_swaps.jsonl" > /dev/null
grep -q '"source":"edit"' "$out/session.jsonl" || { echo "no edit recorded"; exit 1; }
grep -q '"source":"rebuilt"' "$out/session.jsonl" || { echo "no rebuilt scene recorded"; exit 1; }
"$fc" "${run[@]}" --playback "$out/session.jsonl" --out "$out/played" --swap-log "$out/played_swaps.jsonl" > /dev/null
diff "$out/live_swaps.jsonl" "$out/played_swaps.jsonl" || { echo "the playback swapped other versions"; exit 1; }
for f in "$out"/live/*.png; do
  "$fc" compare --tolerance 0 "$f" "$out/played/$(basename "$f")" > /dev/null || { echo "played back, $(basename "$f") differs"; exit 1; }
done
echo "recorded edits played back frame for frame: $(wc -l < "$out/live_swaps.jsonl") swaps on the same versions, every image the same"

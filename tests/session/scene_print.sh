#!/usr/bin/env bash
# flowcave scene --print writes the effective spec of a command line as a scene file: read
# back (--scene), it prints the same file, and draws the same image as the command line.
# Usage: scene_print.sh FLOWCAVE SCRATCH
set -euo pipefail
fc=$1 out=$2
rm -rf "$out" && mkdir -p "$out"
opts=(--scene config/scenes/tornado_demo.json --dims 24 --seeds 50 --max-steps 60 --colormap magma --filter "length>=0.2" --transparency blended)
"$fc" scene --print "${opts[@]}" > "$out/printed.json"
"$fc" scene --print --scene "$out/printed.json" > "$out/again.json"
cmp "$out/printed.json" "$out/again.json" || { echo "the printed scene does not print back the same"; exit 1; }
grep -q '"colormap": "magma"' "$out/printed.json" || { echo "the command line's colormap is not in the scene"; exit 1; }
render=(render --window no --width 96 --height 64 --cache none)
"$fc" "${render[@]}" "${opts[@]}" --out "$out/from_options" > /dev/null
"$fc" "${render[@]}" --scene "$out/printed.json" --out "$out/from_file" > /dev/null
"$fc" compare --tolerance 0 "$out/from_options/frame_0000.png" "$out/from_file/frame_0000.png" > /dev/null || { echo "the printed scene draws another image"; exit 1; }
echo "scene --print: printed, read back and printed again the same; the same image from the options and from the file"

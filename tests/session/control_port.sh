#!/usr/bin/env bash
# The README's control port example: a running session takes an edit from nc and answers each
# line (applied, then an error for a line that is not JSON), and goes on running.
# Usage: control_port.sh FLOWCAVE SCRATCH
set -euo pipefail
fc=$1 out=$2
rm -rf "$out" && mkdir -p "$out"
"$fc" run --display config/displays/desktop.json --window no --frames 1000000 --scale 0.05 --cache none --dims 16 --seeds 20 --max-steps 40 \
  --control 0 --out "$out/frames" 2> "$out/session.log" &
pid=$!
trap 'kill $pid 2> /dev/null || true' EXIT
port=""
for _ in $(seq 200); do
  port=$(grep -o 'listening on 127.0.0.1:[0-9]*' "$out/session.log" | grep -o '[0-9]*$' || true)
  [ -n "$port" ] && break
  sleep 0.05
done
[ -n "$port" ] || { echo "the session did not open its control port"; cat "$out/session.log"; exit 1; }
printf '{"render":{"colormap":"magma"}}\nnot json\n' | timeout 10 nc -q 1 127.0.0.1 "$port" > "$out/replies.jsonl"
sed -n 1p "$out/replies.jsonl" | grep -q '"status":"applied"' || { echo "no applied reply:"; cat "$out/replies.jsonl"; exit 1; }
sed -n 2p "$out/replies.jsonl" | grep -q '"status":"error"' || { echo "no error reply:"; cat "$out/replies.jsonl"; exit 1; }
kill -0 $pid || { echo "the session ended"; exit 1; }
echo "control port: an edit applied and a bad line answered over nc; the session goes on"

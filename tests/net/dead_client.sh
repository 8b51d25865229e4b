#!/usr/bin/env bash
# A remote team that dies or never comes, end to end (docs/NETWORK.md, "Silent teams"):
# 1. `vsss play` killed early in a lockstep game of 300 s: its robots stop after --command-timeout
#    and the game runs to full time at once (before, every remaining tick waited --frame-timeout:
#    hours); 2. nobody ever connects: after --give-up the game is abandoned,
#    exit 2. 127.0.0.1 only. Usage: dead_client.sh VSSS
set -euo pipefail
vsss=$1
here=$(cd "$(dirname "$0")" && pwd)
py=python3
[ -x /usr/bin/python3 ] && py=/usr/bin/python3
read -r cmd place vision referee < <("$py" "$here/free_ports.py" 4)
tmp=$(mktemp -d)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  rm -rf "$tmp"
}
trap cleanup EXIT
ports=(--commands "127.0.0.1:$cmd" --placements "127.0.0.1:$place"
       --blue-vision "127.0.0.1:$vision" --blue-referee "127.0.0.1:$referee")
status=0

start=$(date +%s)
"$vsss" serve --blue remote --yellow fsm --seed 5 --duration 300 "${ports[@]}" \
  --command-timeout 1 --give-up 0 > "$tmp/serve.txt" 2> "$tmp/serve.err" &
server=$!; pids+=($server)
"$vsss" play --team blue --policy bt --vision "127.0.0.1:$vision" --referee "127.0.0.1:$referee" \
  --commands "127.0.0.1:$cmd" --placements "127.0.0.1:$place" > "$tmp/play.txt" 2>&1 &
client=$!; pids+=($client)
# Once the game is under way (the team bound, some frames played), the client dies.
for _ in $(seq 100); do grep -q 'the blue team is' "$tmp/serve.err" && break; sleep 0.1; done
sleep 0.3
kill "$client"
wait "$server"
took=$(( $(date +%s) - start ))
cat "$tmp/serve.txt"; tail -3 "$tmp/serve.err"
grep -q 'full time' "$tmp/serve.txt" || { echo "the game did not reach full time"; status=1; }
grep -q '(1 stops)' "$tmp/serve.txt" || { echo "the dead team was not stopped once"; status=1; }
[ "$took" -lt 60 ] || { echo "the game took $took s after the client died"; status=1; }

start=$(date +%s)
rc=0
"$vsss" serve --blue remote --yellow fsm --seed 5 --duration 20 "${ports[@]}" \
  --connect-timeout 0.5 --command-timeout 0.5 --give-up 2 > "$tmp/serve2.txt" \
  2> "$tmp/serve2.err" || rc=$?
took=$(( $(date +%s) - start ))
cat "$tmp/serve2.txt"; tail -3 "$tmp/serve2.err"
[ "$rc" -eq 2 ] || { echo "exit $rc, not 2, for an abandoned game"; status=1; }
grep -q '^abandoned: the blue team sent nothing' "$tmp/serve2.txt" ||
  { echo "no 'abandoned' line"; status=1; }
grep -q 'peer none (never heard)' "$tmp/serve2.txt" || { echo "no peer line"; status=1; }
[ "$took" -lt 30 ] || { echo "giving up took $took s"; status=1; }
exit $status

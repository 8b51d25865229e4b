#!/usr/bin/env bash
# The Python example client (examples/wheel_client.py) drives the blue team through a short
# lockstep game of vsss serve against fsm, as a team's own software would. 127.0.0.1 only.
# Usage: python_client.sh VSSS PYTHON CLIENT PROTO_DIR
set -euo pipefail
vsss=$1
python=$2
client=$3
proto=$4
here=$(cd "$(dirname "$0")" && pwd)
read -r cmd place vision referee < <("$python" "$here/free_ports.py" 4)
tmp=$(mktemp -d)
server=""
cleanup() {
  if [ -n "$server" ]; then kill "$server" 2>/dev/null || true; fi
  rm -rf "$tmp"
}
trap cleanup EXIT

"$vsss" serve --blue remote --yellow fsm --seed 2 --duration 20 \
  --commands "127.0.0.1:$cmd" --placements "127.0.0.1:$place" \
  --blue-vision "127.0.0.1:$vision" --blue-referee "127.0.0.1:$referee" \
  --frame-timeout 5 --placement-timeout 5 > "$tmp/serve.txt" 2> "$tmp/serve.err" &
server=$!
"$python" "$client" --team blue --proto "$proto" --vision "127.0.0.1:$vision" \
  --referee "127.0.0.1:$referee" --commands "127.0.0.1:$cmd" --placements "127.0.0.1:$place" \
  --idle-exit 30 > "$tmp/client.txt"
wait "$server"
server=""
cat "$tmp/serve.txt" "$tmp/client.txt"
status=0
grep -q 'full time' "$tmp/serve.txt" || { echo "the game did not reach full time"; status=1; }
grep -q ' 0 frame timeouts' "$tmp/serve.txt" || { echo "lockstep frames timed out"; status=1; }
# It really played: it answered (nearly) every frame and its robots moved.
packets=$(sed -n 's/.*blue: \([0-9]*\) command packets.*/\1/p' "$tmp/serve.txt")
frames=$(sed -n 's/^network: \([0-9]*\) frames.*/\1/p' "$tmp/serve.txt")
[ "$packets" -ge $((frames * 9 / 10)) ] || { echo "only $packets packets for $frames frames"; status=1; }
metres=$(sed -n 's/.*travelled \([0-9.]*\) m.*/\1/p' "$tmp/client.txt")
awk -v m="$metres" 'BEGIN { exit !(m > 2.0) }' || { echo "robots travelled only $metres m"; status=1; }
exit $status

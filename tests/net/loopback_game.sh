#!/usr/bin/env bash
# The headline check of docs/NETWORK.md: a lockstep game of `vsss serve --blue remote` against
# `vsss play --team blue --policy bt` ends with the same score, restarts and final state hash as
# `vsss match --blue bt` with the same seed and options. 127.0.0.1 only.
# Usage: loopback_game.sh VSSS SEED [options for both match and serve...]
set -euo pipefail
vsss=$1
seed=$2
shift 2
here=$(cd "$(dirname "$0")" && pwd)
py=python3
[ -x /usr/bin/python3 ] && py=/usr/bin/python3  # a pyenv shim on PATH costs seconds
read -r cmd place vision referee < <("$py" "$here/free_ports.py" 4)
tmp=$(mktemp -d)
server=""
cleanup() {
  if [ -n "$server" ]; then kill "$server" 2>/dev/null || true; fi
  rm -rf "$tmp"
}
trap cleanup EXIT

"$vsss" match --blue bt --yellow fsm --seed "$seed" "$@" > "$tmp/match.txt"

"$vsss" serve --blue remote --yellow fsm --seed "$seed" "$@" \
  --commands "127.0.0.1:$cmd" --placements "127.0.0.1:$place" \
  --blue-vision "127.0.0.1:$vision" --blue-referee "127.0.0.1:$referee" \
  --frame-timeout 20 --placement-timeout 20 --command-timeout 20 > "$tmp/serve.txt" 2> "$tmp/serve.err" &
server=$!
"$vsss" play --team blue --policy bt --vision "127.0.0.1:$vision" --referee "127.0.0.1:$referee" \
  --commands "127.0.0.1:$cmd" --placements "127.0.0.1:$place" --idle-exit 60 \
  > "$tmp/play.txt" 2> "$tmp/play.err"
wait "$server"
server=""

echo "--- vsss match"; cat "$tmp/match.txt"
echo "--- vsss serve"; cat "$tmp/serve.txt"
echo "--- vsss play"; cat "$tmp/play.txt"
status=0
# The summary lines that tell the game, with the policy's name in place of "remote".
for pattern in '^blue [a-z]+ [0-9]+ - ' '^  goal' '^restarts:' '^counters:' '^state hash:'; do
  a=$(grep -E "$pattern" "$tmp/match.txt" | sed 's/(.*wall)//' || true)
  b=$(grep -E "$pattern" "$tmp/serve.txt" | sed 's/blue remote/blue bt/; s/(.*wall)//' || true)
  if [ "$a" != "$b" ]; then
    echo "MISMATCH in '$pattern':"; echo "  match: $a"; echo "  serve: $b"; status=1
  fi
done
grep -q ' 0 frame timeouts' "$tmp/serve.txt" || { echo "a lockstep frame timed out"; status=1; }
grep -q ' 0 inexact headings' "$tmp/serve.txt" || { echo "inexact headings"; status=1; }
grep -q 'game over' "$tmp/play.txt" || { echo "vsss play did not see the end"; status=1; }
[ $status -eq 0 ] && echo "identical: score, goals, restarts, counters and state hash"
exit $status

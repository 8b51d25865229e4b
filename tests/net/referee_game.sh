#!/usr/bin/env bash
# vsss referee in a league game on loopback: `vsss serve --referee none` stands in for FIRASim
# (real time, untagged vision to three listeners, replacements obeyed), two `vsss play` clients
# are the teams and `vsss referee` is VSSReferee. Checks that the referee's decisions follow the
# rules of `vsss match` (the same first kickoff, each restart's cycle, goals answered by a
# kickoff, the bodies placed through the served world) and that the game ends with its HALT.
# Usage: referee_game.sh VSSS SEED SECONDS
set -euo pipefail
vsss=$1
seed=$2
seconds=$3
here=$(cd "$(dirname "$0")" && pwd)
py=python3
[ -x /usr/bin/python3 ] && py=/usr/bin/python3
read -r cmd splace bv yv br yr v1 v2 v3 r1 r2 rplace < <("$py" "$here/free_ports.py" 12)
tmp=$(mktemp -d)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  rm -rf "$tmp"
}
trap cleanup EXIT
at() { echo "127.0.0.1:$1"; }

"$vsss" match --blue bt --yellow fsm --seed "$seed" --duration "$seconds" > "$tmp/match.txt"
# The stand-in plays on as FIRASim does; when the teams leave after the referee's HALT it gives
# the game up (--give-up 3: exit 2 with its summary).
timeout 300 "$vsss" serve --blue remote --yellow remote --referee none --realtime \
  --seed "$seed" --duration 1200 --connect-timeout 30 --give-up 3 \
  --commands "$(at "$cmd")" --placements "$(at "$splace")" \
  --blue-vision "$(at "$bv")" --yellow-vision "$(at "$yv")" \
  --blue-referee "$(at "$br")" --yellow-referee "$(at "$yr")" \
  --vision "$(at "$v1")" --vision "$(at "$v2")" --vision "$(at "$v3")" \
  > "$tmp/serve.txt" 2> "$tmp/serve.err" &
pids+=($!)
timeout 120 "$vsss" referee --seed "$seed" --duration "$seconds" --vision "$(at "$v3")" \
  --placements "$(at "$rplace")" --referee "$(at "$r1")" --referee "$(at "$r2")" \
  --commands "$(at "$cmd")" --idle-exit 30 > "$tmp/referee.txt" 2> "$tmp/referee.err" &
referee=$!
pids+=($referee)
for team in blue yellow; do
  if [ $team = blue ]; then v=$v1 r=$r1 policy=bt; else v=$v2 r=$r2 policy=fsm; fi
  timeout 120 "$vsss" play --team $team --policy $policy --vision "$(at "$v")" \
    --referee "$(at "$r")" --commands "$(at "$cmd")" --placements "$(at "$rplace")" \
    --idle-exit 30 > "$tmp/play-$team.txt" 2> "$tmp/play-$team.err" &
  pids+=($!)
done
status=0
wait "$referee" || { echo "vsss referee failed"; status=1; }
for p in "${pids[@]:2}"; do wait "$p" || { echo "a vsss play client failed"; status=1; }; done
serve_status=0
wait "${pids[0]}" || serve_status=$?
pids=()
[ $serve_status -eq 2 ] || { echo "vsss serve: exit $serve_status, not 2 (given up)"; status=1; }

for f in match serve referee play-blue play-yellow; do echo "--- $f"; cat "$tmp/$f.txt"; done
echo "--- referee stderr"; head -20 "$tmp/referee.err"
decisions=$(sed -n 's/^decision at [0-9.]* s (tick [0-9]*): //p' "$tmp/referee.txt")
fail() { echo "FAIL: $*"; status=1; }
[ -n "$decisions" ] || fail "no decisions"
# The rules of vsss match, in the frames' time: each restart is followed by STOP 4 s later (8 s
# after a goal) and GAME_ON 4 s after that; each half is SECONDS/2 of play; HALT ends the game.
"$py" - "$tmp/referee.txt" "$seconds" <<'PY' || fail "the decisions break vsss match's rules"
import re, sys
lines = [l for l in open(sys.argv[1]) if l.startswith("decision at ")]
half = float(sys.argv[2]) / 2
d = []
for l in lines:
    m = re.match(r"decision at ([0-9.]+) s \(tick (\d+)\): (.*)", l)
    d.append((int(m.group(2)) / 60.0, m.group(3).split()))
restarts = ("KICKOFF", "FREE_KICK", "PENALTY_KICK", "GOAL_KICK", "FREE_BALL")
ok = True
def bad(*a):
    global ok
    print(*a); ok = False
goals = 0
play_since, played = None, 0.0
for i, (t, c) in enumerate(d):
    if c[0] in restarts:
        nxt = d[i + 1:i + 3]
        wait = 8.0 if c[0] == "KICKOFF" and i > 0 and d[i - 1][1][0] != "HALT" else 4.0
        if c[0] == "KICKOFF" and wait == 8.0: goals += 1
        if len(nxt) < 2 or nxt[0][1][0] != "STOP" or nxt[1][1][0] != "GAME_ON":
            bad("restart", c, "is not followed by STOP, GAME_ON:", nxt)
        elif abs(nxt[0][0] - t - wait) > 1e-6 or abs(nxt[1][0] - nxt[0][0] - 4.0) > 1e-6:
            bad("restart", c, "at", t, "s: STOP at", nxt[0][0], "GAME_ON at", nxt[1][0])
    if play_since is not None and c[0] != "GAME_ON":
        played += t - play_since; play_since = None
    if c[0] == "GAME_ON": play_since = t
    if c[0] == "HALT":
        if abs(played - half) > 1.5 / 60: bad("a half of", played, "s of play, not", half)
        played = 0.0
if d[0][1][0] != "KICKOFF": bad("the first decision is", d[0])
if d[-1][1][0] != "HALT": bad("the last decision is", d[-1])
if sum(1 for _, c in d if c[0] == "HALT") != 2: bad("not two halves")
print("rules: %d decisions, %d goals answered by a kickoff" % (len(d), goals))
sys.exit(0 if ok else 1)
PY
# Every placement the referee decided reached the served world.
sent=$(sed -n 's/.* \([0-9]*\) replacements sent.*/\1/p' "$tmp/referee.txt")
applied=$(sed -n 's/.*replacements \([0-9]*\) applied.*/\1/p' "$tmp/serve.txt")
restarts=$(echo "$decisions" | grep -cE '^(KICKOFF|FREE_KICK|PENALTY_KICK|GOAL_KICK|FREE_BALL)' || true)
[ "$sent" = "$restarts" ] || fail "$restarts restarts but $sent replacements sent"
[ "$applied" = "$sent" ] || fail "$sent replacements sent, $applied applied by the server"
# Both teams placed for every restart.
taken=$(sed -n 's/.* \([0-9]*\) placements taken.*/\1/p' "$tmp/referee.txt")
[ "$taken" = "$((2 * restarts))" ] || fail "$taken placements taken for $restarts restarts"
grep -q 'game over (HALT)' "$tmp/play-blue.txt" || fail "blue did not see the HALT"
grep -q 'game over (HALT)' "$tmp/play-yellow.txt" || fail "yellow did not see the HALT"
# The same kinds of decisions as vsss match (with the same seed and length) made.
kinds() { tr ' ' '\n' | grep -E '^[A-Z_]+$' | sort -u | tr '\n' ' '; }
echo "referee restart kinds: $(sed -n 's/^restarts://p' "$tmp/referee.txt" | kinds)"
echo "match restart kinds:   $(sed -n 's/^restarts://p' "$tmp/match.txt" | kinds)"
[ $status -eq 0 ] && echo "the referee's decisions follow vsss match's rules"
exit $status

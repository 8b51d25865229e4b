#!/bin/sh
# cli_outputs_check.sh VSSS CASE: the "nothing lost" and "reports stay inside" cases of
# docs/INPUT.md, each a short script over real runs. Runs from the source root; exits 1 with the
# reason on the first failed check.
vsss=$1 case=$2
cd "$(dirname "$0")/../.." || exit 1
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
tourn() { timeout 300 "$vsss" tournament --blue bt --yellow fsm --duration "${dur:-20}" "$@"; }

case $case in
tournament-refuses-another-run)
  tourn --games 2 --seed 1 --out "$tmp/t" 2>/dev/null || fail "first run"
  cp "$tmp/t/games.jsonl" "$tmp/old.jsonl"
  tourn --games 2 --seed 2 --out "$tmp/t" 2>"$tmp/err"
  [ $? -eq 2 ] || fail "another tournament into the same --out must exit 2"
  grep -q "already holds another run's files (games.jsonl, goal_difference.png" "$tmp/err" ||
    fail "the refusal must say what is there: $(cat "$tmp/err")"
  cmp -s "$tmp/t/games.jsonl" "$tmp/old.jsonl" || fail "the old games.jsonl was changed"
  tourn --games 2 --seed 2 --out "$tmp/t" --force 2>/dev/null || fail "--force must replace it"
  cmp -s "$tmp/t/games.jsonl" "$tmp/old.jsonl" && fail "--force kept the old games"
  [ -z "$(find "$tmp/t" -name '.partial-*')" ] || fail "a staging directory was left behind"
  ;;
tournament-interrupt-resumes)
  # One job; SIGINT once the first game is done: the game in hand finishes, the rest are not
  # played, and a rerun plays exactly what is missing, giving the uninterrupted run's files.
  # Games of 200 s of play (a fraction of a second each) leave time to interrupt.
  dur=200
  tourn --games 4 --seed 3 --jobs 1 --out "$tmp/full" 2>/dev/null || fail "uninterrupted run"
  # Started directly (not through tourn's subshell) so that the signal reaches vsss itself.
  "$vsss" tournament --blue bt --yellow fsm --duration $dur --games 4 --seed 3 --jobs 1 \
    --out "$tmp/t" >/dev/null 2>"$tmp/err" &
  pid=$!
  for _ in $(seq 600); do
    grep -q "1/4 games" "$tmp/err" 2>/dev/null && break
    sleep 0.1
  done
  kill -INT $pid
  wait $pid
  code=$?
  [ $code -eq 130 ] || fail "an interrupted tournament exits 130, got $code: $(cat "$tmp/err")"
  grep -q "interrupted: saved [1-3] of 4 games in $tmp/t; run the same command again" "$tmp/err" ||
    fail "it must say what it saved: $(cat "$tmp/err")"
  saved=$(wc -l <"$tmp/t/games.jsonl")
  grep -q "\"games_here\": $saved" "$tmp/t/tournament.json" || fail "manifest and games disagree"
  "$vsss" merge "$tmp/t" --out "$tmp/m" 2>"$tmp/merr"
  [ $? -eq 2 ] || fail "merging an interrupted shard must exit 2"
  grep -q "an interrupted run, $saved of 4 games; rerun" "$tmp/merr" || fail "$(cat "$tmp/merr")"
  tourn --games 4 --seed 3 --jobs 1 --out "$tmp/t" 2>"$tmp/err2" || fail "the rerun failed"
  grep -q "resuming $tmp/t: $saved of 4 games already played" "$tmp/err2" || fail "no resume note"
  cmp -s "$tmp/t/games.jsonl" "$tmp/full/games.jsonl" || fail "resumed games differ"
  cmp -s "$tmp/t/report.md" "$tmp/full/report.md" || fail "resumed report differs"
  ;;
merge-refuses-another-run)
  tourn --games 2 --seed 4 --shard 0/2 --out "$tmp/s0" 2>/dev/null || fail "shard 0"
  tourn --games 2 --seed 4 --shard 1/2 --out "$tmp/s1" 2>/dev/null || fail "shard 1"
  tourn --games 2 --seed 5 --out "$tmp/other" 2>/dev/null || fail "another tournament"
  cp "$tmp/other/games.jsonl" "$tmp/old.jsonl"
  "$vsss" merge "$tmp/s0" "$tmp/s1" --out "$tmp/other" 2>"$tmp/err"
  [ $? -eq 2 ] || fail "merge into another run's directory must exit 2"
  cmp -s "$tmp/other/games.jsonl" "$tmp/old.jsonl" || fail "merge overwrote another run"
  "$vsss" merge "$tmp/s0" "$tmp/s1" --out "$tmp/other" --force >/dev/null || fail "--force"
  ;;
render-refuses-and-force-clears)
  timeout 120 "$vsss" match --blue chaser --yellow idle --duration 2 --record "$tmp/g.rec" \
    >/dev/null || fail "match"
  "$vsss" render "$tmp/g.rec" --from 0 --to 0.2 --size 64x64 --out "$tmp/f" >/dev/null || fail "1"
  [ -f "$tmp/f/frame_000012.png" ] || fail "13 frames expected"
  "$vsss" render "$tmp/g.rec" --from 0 --to 0.05 --size 64x64 --out "$tmp/f" 2>"$tmp/err"
  [ $? -eq 2 ] || fail "render into another run's frames must exit 2"
  grep -q "already holds another run's files (contact_sheet.png, frame_000000.png" "$tmp/err" ||
    fail "$(cat "$tmp/err")"
  "$vsss" render "$tmp/g.rec" --from 0 --to 0.05 --size 64x64 --out "$tmp/f" --force \
    >/dev/null || fail "--force"
  [ -f "$tmp/f/frame_000012.png" ] && fail "the old run's later frames were left beside the new"
  [ -f "$tmp/f/frame_000003.png" ] || fail "the new frames are missing"
  ;;
record-checked-before-the-game)
  # A 600 s game would take many seconds; an unwritable --record must fail at once.
  timeout 5 "$vsss" match --blue bt --yellow fsm --record /nonexistent-dir/g.rec 2>"$tmp/err"
  [ $? -eq 2 ] || fail "expected exit 2 before the game: $(cat "$tmp/err")"
  grep -q -- "--record /nonexistent-dir/g.rec: cannot create a file there" "$tmp/err" ||
    fail "$(cat "$tmp/err")"
  ;;
reports-stay-inside)
  mkdir -p "$tmp/a" "$tmp/b" "$tmp/reports"
  for d in a b; do
    sed 's|^name: .*|name: ../../escaped|' tests/scenario/failing/idle_never_scores.yaml \
      >"$tmp/$d/same.yaml"
  done
  timeout 300 "$vsss" scenario "$tmp/a/same.yaml" "$tmp/b/same.yaml" --report "$tmp/reports" \
    >"$tmp/out" 2>&1
  [ $? -eq 1 ] || fail "expected the scenarios to fail (exit 1): $(cat "$tmp/out")"
  [ -e "$tmp/escaped" ] || [ -e "$tmp/../escaped" ] && fail "a report escaped --report"
  [ -f "$tmp/reports/same--escaped/index.html" ] || fail "first report missing: $(ls "$tmp/reports")"
  [ -f "$tmp/reports/same--escaped-2/index.html" ] || fail "second report overwrote the first"
  [ "$(ls "$tmp/reports" | wc -l)" -eq 2 ] || fail "unexpected entries: $(ls -a "$tmp/reports")"
  ;;
tournament-kill9-keeps-finished-games)
  # Results are appended game by game: kill -9 after the first game keeps it, and the rerun
  # resumes there and ends with the uninterrupted run's files.
  dur=200
  tourn --games 4 --seed 3 --jobs 1 --out "$tmp/full" 2>/dev/null || fail "uninterrupted run"
  "$vsss" tournament --blue bt --yellow fsm --duration $dur --games 4 --seed 3 --jobs 1 \
    --out "$tmp/t" >/dev/null 2>"$tmp/err" &
  pid=$!
  for _ in $(seq 600); do
    grep -q "1/4 games" "$tmp/err" 2>/dev/null && break
    sleep 0.1
  done
  kill -KILL $pid
  wait $pid
  kept=$(wc -l <"$tmp/t/games.jsonl")
  [ "$kept" -ge 1 ] || fail "kill -9 lost the finished games: $(ls -a "$tmp/t")"
  tourn --games 4 --seed 3 --jobs 1 --out "$tmp/t" >"$tmp/out2" 2>"$tmp/err2" ||
    fail "the rerun failed: $(cat "$tmp/err2")"
  grep -q "resuming $tmp/t: $kept of 4 games already played" "$tmp/err2" ||
    fail "no resume note: $(cat "$tmp/err2")"
  grep -q "$((4 - kept)) games played ($kept resumed)" "$tmp/out2" ||
    fail "the rate must count this run's games: $(cat "$tmp/out2")"
  cmp -s "$tmp/t/games.jsonl" "$tmp/full/games.jsonl" || fail "resumed games differ"
  [ -e "$tmp/t/.vsss-lock" ] && fail "the lock file was left behind"
  ;;
tournament-repeated-signal)
  # timeout(1) signals the child and then its process group: the copy must not abort the save.
  dur=200
  "$vsss" tournament --blue bt --yellow fsm --duration $dur --games 4 --seed 3 --jobs 1 \
    --out "$tmp/t" >/dev/null 2>"$tmp/err" &
  pid=$!
  for _ in $(seq 600); do
    grep -q "1/4 games" "$tmp/err" 2>/dev/null && break
    sleep 0.1
  done
  kill -TERM $pid
  kill -TERM $pid
  wait $pid
  code=$?
  [ $code -eq 130 ] || fail "two SIGTERMs at once must still save and exit 130, got $code"
  grep -q "interrupted: saved [1-3] of 4 games" "$tmp/err" || fail "$(cat "$tmp/err")"
  ;;
tournament-locks-out)
  dur=200
  "$vsss" tournament --blue bt --yellow fsm --duration $dur --games 2 --seed 3 --jobs 1 \
    --out "$tmp/t" >/dev/null 2>"$tmp/err" &
  pid=$!
  for _ in $(seq 600); do
    [ -s "$tmp/t/.vsss-lock" ] && break
    sleep 0.05
  done
  tourn --games 2 --seed 3 --out "$tmp/t" 2>"$tmp/err2"
  code=$?
  wait $pid || fail "the first run failed: $(cat "$tmp/err")"
  [ $code -eq 2 ] || fail "a second run into the same --out must exit 2, got $code"
  grep -q -- "--out $tmp/t is being written by another vsss run (pid $pid)" "$tmp/err2" ||
    fail "the refusal must name the other run: $(cat "$tmp/err2")"
  ;;
tournament-extends-and-reruns)
  tourn --games 4 --seed 6 --out "$tmp/full" 2>/dev/null || fail "4 games"
  tourn --games 2 --seed 6 --out "$tmp/t" 2>/dev/null || fail "2 games"
  tourn --games 2 --seed 6 --out "$tmp/t" >"$tmp/out" 2>/dev/null || fail "rerun"
  grep -q "nothing to play: all 2 games were already in $tmp/t" "$tmp/out" ||
    fail "a finished rerun must say so, not a rate: $(cat "$tmp/out")"
  tourn --games 4 --seed 6 --out "$tmp/t" 2>"$tmp/err" >/dev/null || fail "extend: $(cat "$tmp/err")"
  grep -q "resuming $tmp/t: 2 of 4 games already played" "$tmp/err" || fail "$(cat "$tmp/err")"
  cmp -s "$tmp/t/games.jsonl" "$tmp/full/games.jsonl" || fail "the extended run differs"
  tourn --games 3 --seed 6 --out "$tmp/t" 2>"$tmp/err"
  [ $? -eq 2 ] || fail "--games fewer than the run's must exit 2"
  grep -q "cannot shrink it" "$tmp/err" || fail "$(cat "$tmp/err")"
  ;;
tournament-damaged-run)
  tourn --games 4 --seed 7 --out "$tmp/full" 2>/dev/null || fail "full"
  mkdir "$tmp/t"
  cp "$tmp/full/tournament.json" "$tmp/t/"
  sed -n 1,2p "$tmp/full/games.jsonl" >"$tmp/t/games.jsonl"
  echo '{"not": "a game"}' >>"$tmp/t/games.jsonl"
  tourn --games 4 --seed 7 --out "$tmp/t" 2>"$tmp/err"
  [ $? -eq 2 ] || fail "a damaged run must exit 2"
  grep -q "a damaged interrupted run of this tournament: $tmp/t/games.jsonl:3: " "$tmp/err" ||
    fail "it must name the damaged line: $(cat "$tmp/err")"
  tourn --games 4 --seed 7 --out "$tmp/t" --force 2>"$tmp/err" >/dev/null || fail "--force"
  grep -q "resuming $tmp/t: 2 of 4 games already played" "$tmp/err" ||
    fail "--force must keep the valid prefix: $(cat "$tmp/err")"
  cmp -s "$tmp/t/games.jsonl" "$tmp/full/games.jsonl" || fail "the repaired run differs"
  ;;
tournament-reads-inputs-once)
  # The tree and the physics are read before the first game: editing or deleting them during
  # the run changes nothing, and a resume with other contents is refused naming both hashes.
  dur=200
  cp strategy/trees/coach.xml "$tmp/tree.xml"
  printf 'ball:\n  linear_drag: 0.01\n' >"$tmp/p.yaml"
  run() {
    "$vsss" tournament --blue "bt:$tmp/tree.xml" --yellow fsm --physics "$tmp/p.yaml" \
      --duration $dur --seed 8 --jobs 1 "$@"
  }
  run --games 3 --out "$tmp/full" >/dev/null 2>&1 || fail "reference run"
  run --games 3 --out "$tmp/t" >/dev/null 2>"$tmp/err" &
  pid=$!
  for _ in $(seq 600); do
    grep -q "1/3 games" "$tmp/err" 2>/dev/null && break
    sleep 0.1
  done
  echo '<root BTCPP_format="4"><BehaviorTree ID="x"><Broken/></BehaviorTree></root>' \
    >"$tmp/tree.xml"
  rm "$tmp/p.yaml"
  wait $pid || fail "the run must not notice: $(cat "$tmp/err")"
  cmp -s "$tmp/t/games.jsonl" "$tmp/full/games.jsonl" || fail "games changed with the files"
  cp strategy/trees/coach.xml "$tmp/tree.xml"
  printf 'ball:\n  linear_drag: 0.02\n' >"$tmp/p.yaml"
  run --games 4 --out "$tmp/t" 2>"$tmp/err"
  [ $? -eq 2 ] || fail "extending with other physics must exit 2"
  grep -q "physics p.yaml [0-9a-f]* against p.yaml [0-9a-f]*" "$tmp/err" ||
    fail "the refusal must give both hashes: $(cat "$tmp/err")"
  ;;
merge-refuses-other-physics)
  printf 'ball:\n  linear_drag: 0.01\n' >"$tmp/a.yaml"
  printf 'ball:\n  linear_drag: 0.02\n' >"$tmp/b.yaml"
  tourn --games 2 --seed 4 --shard 0/2 --physics "$tmp/a.yaml" --out "$tmp/s0" 2>/dev/null ||
    fail "shard 0"
  cp "$tmp/b.yaml" "$tmp/a.yaml"
  tourn --games 2 --seed 4 --shard 1/2 --physics "$tmp/a.yaml" --out "$tmp/s1" 2>/dev/null ||
    fail "shard 1"
  "$vsss" merge "$tmp/s0" "$tmp/s1" --out "$tmp/m" 2>"$tmp/err"
  [ $? -eq 2 ] || fail "shards of two worlds must not merge"
  grep -q "physics a.yaml [0-9a-f]* against a.yaml [0-9a-f]*" "$tmp/err" || fail "$(cat "$tmp/err")"
  ;;
render-video-refuses-and-stages)
  timeout 120 "$vsss" match --blue chaser --yellow idle --duration 2 --record "$tmp/g.rec" \
    >/dev/null || fail "match"
  cp "$tmp/g.rec" "$tmp/g.copy"
  "$vsss" render "$tmp/g.rec" --to 0.1 --size 64x64 --out "$tmp/f" --video "$tmp/g.rec" \
    2>"$tmp/err"
  [ $? -eq 2 ] || fail "--video onto the recording must exit 2"
  cmp -s "$tmp/g.rec" "$tmp/g.copy" || fail "the recording was overwritten"
  echo keep >"$tmp/v.mp4"
  "$vsss" render "$tmp/g.rec" --to 0.1 --size 64x64 --out "$tmp/f" --video "$tmp/v.mp4" \
    2>"$tmp/err"
  [ $? -eq 2 ] || fail "--video onto an existing file without --force must exit 2"
  grep -q "already exists; give --force" "$tmp/err" || fail "$(cat "$tmp/err")"
  [ "$(cat "$tmp/v.mp4")" = keep ] || fail "the existing file was replaced"
  "$vsss" render "$tmp/g.rec" --to 0.1 --size 64x64 --out "$tmp/f2" --video "$tmp/v.mp4" \
    --force >/dev/null 2>"$tmp/err" || fail "--force: $(cat "$tmp/err")"
  if command -v ffmpeg >/dev/null; then
    [ "$(cat "$tmp/v.mp4")" = keep ] && fail "--force did not replace the video"
  else  # no ffmpeg: the frames are the window, the file is left as it was, and the user is told
    grep -q "ffmpeg is not installed" "$tmp/err" || fail "no warning: $(cat "$tmp/err")"
    [ -f "$tmp/f2/contact_sheet.png" ] || fail "no frames without ffmpeg"
  fi
  [ -z "$(find "$tmp" -name '.partial-*')" ] || fail "a staged video was left behind"
  ;;
frames-lock-out)
  # render, replay and calibrate --write-replays refuse an --out that another run holds.
  timeout 120 "$vsss" match --blue chaser --yellow idle --duration 2 --record "$tmp/g.rec" \
    >/dev/null || fail "match"
  mkdir -p "$tmp/f" "$tmp/r"
  # Another run holds the lock: a process whose open file keeps the flock while it lives.
  (exec 9>"$tmp/f/.vsss-lock" && flock 9 && exec sleep 20) &
  holder=$!
  sleep 0.5
  "$vsss" render "$tmp/g.rec" --to 0.1 --size 64x64 --out "$tmp/f" 2>"$tmp/err"
  [ $? -eq 2 ] || fail "render into a held --out must exit 2"
  grep -q "is being written by another vsss run" "$tmp/err" || fail "$(cat "$tmp/err")"
  "$vsss" replay scenarios/bt/penalty_for.yaml --to 0.1 --out "$tmp/f" 2>"$tmp/err"
  [ $? -eq 2 ] || fail "replay into a held --out must exit 2"
  "$vsss" calibrate --write-replays "$tmp/f" tests/data/firasim/ball_roll_v0.5.csv \
    >/dev/null 2>"$tmp/err"
  [ $? -eq 2 ] || fail "calibrate --write-replays into a held folder must exit 2"
  grep -q "is being written by another vsss run" "$tmp/err" || fail "$(cat "$tmp/err")"
  kill "$holder" 2>/dev/null
  wait "$holder" 2>/dev/null
  "$vsss" render "$tmp/g.rec" --to 0.1 --size 64x64 --out "$tmp/f" >/dev/null ||
    fail "render once the lock is free"
  [ -e "$tmp/f/.vsss-lock" ] && fail "the lock file was left behind"
  ;;
bt-tree-inputs-bounded)
  mkfifo "$tmp/fifo.xml"
  timeout 20 "$vsss" tournament --blue "bt:$tmp/fifo.xml" --yellow fsm --out "$tmp/t" 2>"$tmp/err"
  [ $? -eq 2 ] || fail "a FIFO tree must exit 2 at once: $(cat "$tmp/err")"
  grep -q "fifo.xml: not a regular file" "$tmp/err" || fail "$(cat "$tmp/err")"
  truncate -s 100M "$tmp/big.xml"
  timeout 20 "$vsss" tournament --blue "bt:$tmp/big.xml" --yellow fsm --out "$tmp/t" 2>"$tmp/err"
  [ $? -eq 2 ] || fail "a 100 MB tree must exit 2: $(cat "$tmp/err")"
  grep -q "big.xml" "$tmp/err" || fail "$(cat "$tmp/err")"
  timeout 20 "$vsss" tournament --blue "bt:$tmp" --yellow fsm --out "$tmp/t" 2>"$tmp/err"
  [ $? -eq 2 ] || fail "a directory tree must exit 2: $(cat "$tmp/err")"
  ;;
*)
  fail "unknown case $case"
  ;;
esac
exit 0

#!/usr/bin/env bash
# bench-compare.sh [OLD_COMMIT=648fc0a] [what...]: builds OLD_COMMIT beside this tree and runs the
# benchmarks of both interleaved (old, new, old, new), so that both see the same machine load.
#   what: sim (bench_sim), match (bench_match), game (10-minute BT-vs-FSM games pinned to core 0),
#         tournament (`vsss tournament`, the README's 250-game BT-vs-FSM command with its report,
#         with 1 and 2 jobs), callgrind (instructions of one 200 s BT-vs-FSM game, needs
#         valgrind; minutes). Default: sim match game tournament.
# The old tree is exported with `git archive` into /tmp/vsss-bench-<commit> (no worktree is
# registered) and built there with the release preset; the new one is this tree's build/release.
# Environment: ROUNDS (default 2) interleaved repetitions; GAMES (default 250) tournament games;
# NEW_BUILD: a build directory to measure instead of this tree's build/release (not rebuilt).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
old=${1:-648fc0a}
shift || true
what=("$@")
[ ${#what[@]} -eq 0 ] && what=(sim match game tournament)
rounds=${ROUNDS:-2}
games=${GAMES:-250}
export CMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER:-ccache}
export CMAKE_C_COMPILER_LAUNCHER=${CMAKE_C_COMPILER_LAUNCHER:-ccache}

sha=$(git -C "$here" rev-parse --short "$old")
old_dir=/tmp/vsss-bench-$sha
targets=(vsss bench_sim bench_match)
if [ ! -x "$old_dir/build/release/app/vsss" ]; then
  echo "== building $sha in $old_dir"
  rm -rf "$old_dir" && mkdir -p "$old_dir"
  git -C "$here" archive "$sha" | tar -x -C "$old_dir"
  (cd "$old_dir" && cmake --preset release >/dev/null && cmake --build build/release -j2 --target "${targets[@]}" >/dev/null)
fi
new_build=${NEW_BUILD:-}
if [ -z "$new_build" ]; then
  echo "== building this tree ($(git -C "$here" rev-parse --short HEAD)$(git -C "$here" diff --quiet || echo +changes))"
  (cd "$here" && { [ -d build/release ] || cmake --preset release >/dev/null; } && cmake --build build/release -j2 --target "${targets[@]}" >/dev/null)
  new_build=$here/build/release
fi

load() { cut -d' ' -f1-3 /proc/loadavg; }
# Full 10-minute BT-vs-FSM games on one core (bench_match's own line: its games, no report).
game() {
  taskset -c 0 "$1" 2 | grep -m1 'bt *vs fsm' | sed 's/^ */    /'
}
tournament() {
  local vsss=$1 jobs=$2 out t0 t1
  out=$(mktemp -d)
  t0=$(date +%s.%N)
  "$vsss" tournament --blue bt --yellow fsm --games "$games" --jobs "$jobs" --seed 1 --out "$out" >/dev/null 2>&1
  t1=$(date +%s.%N)
  echo "    $games games, $jobs job(s): $(python3 -c "print(f'{$t1 - $t0:.1f}')") s, games.jsonl $(md5sum <"$out/games.jsonl" | cut -c1-12)"
  rm -rf "$out"
}
# Instructions of one 200 s BT-vs-FSM game (`vsss match`, start-up included: about 1 %).
callgrind() {
  local f
  f=$(mktemp)
  valgrind --tool=callgrind --callgrind-out-file="$f" "$1" match --blue bt --yellow fsm --seed 1 \
    --duration 200 >/dev/null 2>&1
  echo "    $(callgrind_annotate "$f" 2>/dev/null | grep -m1 'PROGRAM TOTALS')"
  rm -f "$f"
}

for r in $(seq "$rounds"); do
  for side in old new; do
    if [ $side = old ]; then b=$old_dir/build/release; else b=$new_build; fi
    for w in "${what[@]}"; do
      echo "== round $r, $side ($w), load $(load)"
      case $w in
        sim) "$b/bench/bench_sim" 600 | sed 's/^/    /' ;;
        match) "$b/bench/bench_match" 3 | sed 's/^/    /' ;;
        game) game "$b/bench/bench_match" ;;
        tournament) tournament "$b/app/vsss" 1; tournament "$b/app/vsss" 2 ;;
        callgrind) callgrind "$b/app/vsss" ;;
        *) echo "unknown benchmark '$w' (sim, match, game, tournament, callgrind)" >&2; exit 2 ;;
      esac
    done
  done
done

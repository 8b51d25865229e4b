#!/bin/sh
# plugin_check.sh VSSS PLUGIN: a game played with a BT leaf and a policy that only the example
# plugin (examples/plugin) defines; without --plugin the same command is refused.
vsss=$1 plugin=$2
cd "$(dirname "$0")/../.." || exit 1
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
fail() { echo "$1"; cat "$tmp/out"; exit 1; }
game="match --blue bt:examples/plugin/coach_with_plugin.xml --yellow spinner --duration 60 --seed 2"

# shellcheck disable=SC2086
"$vsss" $game >"$tmp/out" 2>&1
[ $? -eq 2 ] || fail "without --plugin the game was not refused:"
grep -qF "node ID 'BallInTheirThird' is declared in <TreeNodesModel> but not registered" "$tmp/out" ||
  fail "no message naming the plugin's node:"

# shellcheck disable=SC2086
"$vsss" $game --plugin "$plugin" --record "$tmp/game.rec" >"$tmp/out" 2>&1 ||
  fail "the game with --plugin failed:"
# The recording's notes hold the BT's transitions ("bt PATH: FROM -> TO"): the plugin's leaf was ticked, with both
# outcomes (the ball in their third and not).
grep -qaE "BallInTheirThird: [A-Z]+ -> SUCCESS" "$tmp/game.rec" || fail "the leaf never succeeded"
grep -qaE "BallInTheirThird: [A-Z]+ -> FAILURE" "$tmp/game.rec" || fail "the leaf never failed"

"$vsss" match --blue bt --yellow idle --duration 1 --plugin /nonexistent/lib.so >"$tmp/out" 2>&1
[ $? -eq 2 ] && grep -qF -- "--plugin /nonexistent/lib.so: " "$tmp/out" ||
  fail "a missing plugin is not a usage error naming it:"
libm=$(ldconfig -p | awk '/libm\.so\.6 /{print $NF; exit}')  # a library, but no plugin
if [ -n "$libm" ]; then
  "$vsss" match --blue bt --yellow idle --duration 1 --plugin "$libm" >"$tmp/out" 2>&1
  [ $? -eq 2 ] && grep -qF "no entry point vsss_plugin_register" "$tmp/out" ||
    fail "a library without the entry point is not refused:"
fi
exit 0

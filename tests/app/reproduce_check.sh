#!/bin/sh
# reproduce_check.sh VSSS: `vsss --version` names the build, every output file carries that
# string, and a tournament report's "Reproduce with" command, run as printed (into another
# --out), plays the same games.
vsss=$1
cd "$(dirname "$0")/../.." || exit 1
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
fail() { echo "$1"; exit 1; }

version=$("$vsss" --version) || fail "vsss --version failed"
echo "$version" | grep -q '^vsss [0-9][0-9.]* [^ ][^ ]* [A-Za-z][A-Za-z ]*$' ||
  fail "vsss --version prints '$version', not 'vsss VERSION COMMIT BUILD-TYPE'"
build=${version#vsss }

"$vsss" tournament --blue bt --yellow fsm --games 2 --duration 20 --seed 5 --jobs 1 \
  --out "$tmp/first" >/dev/null || fail "the tournament failed"
for f in tournament.json summary.json; do
  grep -qF "\"vsss\": \"$build\"" "$tmp/first/$f" || fail "$f lacks \"vsss\": \"$build\""
done
grep -qF "(vsss $build)" "$tmp/first/report.md" || fail "report.md does not name the build"

command=$(sed -n 's/.*Reproduce with `\([^`]*\)`.*/\1/p' "$tmp/first/report.md")
case $command in
  "vsss tournament "*" --out reproduced") ;;
  *) fail "the reproduce command is not complete: '$command'" ;;
esac
# Run as printed, from a scratch folder: it writes ./reproduced.
mkdir "$tmp/run" && cd "$tmp/run" || exit 1
# shellcheck disable=SC2086  # the printed command is split as a shell would
"$vsss" ${command#vsss } >/dev/null || fail "the reproduce command failed: $command"
cd - >/dev/null || exit 1
cmp -s "$tmp/first/games.jsonl" "$tmp/run/reproduced/games.jsonl" || fail "the reproduced games differ"

"$vsss" match --blue bt --yellow fsm --duration 4 --record "$tmp/game.rec" >/dev/null ||
  fail "the match failed"
grep -qaF "$build" "$tmp/game.rec" || fail "the recording does not carry the build"
exit 0

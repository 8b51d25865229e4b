#!/bin/sh
# calibrate_profile_check.sh VSSS: `vsss calibrate --fit --write-profile FILE` writes the fitted
# physics as a profile named after FILE (not into stdout), and the file plays as --physics FILE.
vsss=$1
cd "$(dirname "$0")/../.." || exit 1
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
trace=tests/data/firasim/ball_roll_v1.0.csv
fail() { echo "$1"; cat "$tmp/out"; exit 1; }

"$vsss" calibrate --write-profile "$tmp/x.yaml" "$trace" >"$tmp/out" 2>&1
[ $? -eq 2 ] && grep -qF -- "--write-profile needs --fit" "$tmp/out" || fail "--write-profile without --fit:"

"$vsss" calibrate --fit --free ball.rolling_deceleration --iterations 2 --write-profile "$tmp/my_fit.yaml" \
  "$trace" >"$tmp/out" 2>&1
[ $? -le 1 ] || fail "the fit failed:"
grep -q '^base:' "$tmp/out" && fail "stdout still carries the profile:"
grep -qF "profile 'my_fit' written to $tmp/my_fit.yaml" "$tmp/out" || fail "no line naming the profile:"
grep -q '^physics: my_fit [0-9a-f]\{16\}$' "$tmp/out" || fail "the comparison does not name the fitted profile:"
grep -q '^name: my_fit$' "$tmp/my_fit.yaml" || fail "the file does not name the profile:"
grep -q "^base: firasim$" "$tmp/my_fit.yaml" || fail "the file lacks its base profile:"
fitted=$(grep '^physics: ' "$tmp/out")

"$vsss" calibrate --physics "$tmp/my_fit.yaml" "$trace" >"$tmp/out" 2>&1
[ $? -le 1 ] || fail "the written profile does not load:"
grep -qxF "$fitted" "$tmp/out" || fail "the written profile is not the fitted physics ($fitted):"
exit 0

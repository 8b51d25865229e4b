#!/bin/sh
# cli_input_check.sh VSSS EXPECTED_EXIT STDERR_SUBSTRING ARGS...: runs VSSS ARGS from the source
# root with a 60 s limit (a hang fails the test), checks the exit code and that stderr contains
# STDERR_SUBSTRING ('-' for any). '@TMP@' in ARGS becomes a fresh scratch directory.
vsss=$1 expected_exit=$2 expected_err=$3
cd "$(dirname "$0")/../.." || exit 1
shift 3
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
for a in "$@"; do
  set -- "$@" "$(printf '%s' "$a" | sed "s|@TMP@|$tmp|g")"
  shift
done
timeout 60 "$vsss" "$@" >"$tmp/.out" 2>"$tmp/.err"
code=$?
if [ "$code" -ne "$expected_exit" ]; then
  echo "exit code $code, expected $expected_exit (124: timed out); stderr:"
  cat "$tmp/.err"
  exit 1
fi
if [ "$expected_err" != "-" ] && ! grep -qF -- "$expected_err" "$tmp/.err"; then
  echo "stderr does not contain: $expected_err"
  echo "stderr was:"
  cat "$tmp/.err"
  exit 1
fi
exit 0

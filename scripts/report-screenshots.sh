#!/bin/sh
# Regenerates the screenshots docs/RENDER.md shows: a scenario failure report and a tournament
# report, written by the vsss binary and photographed by headless Chromium (installed by
# scripts/install-deps.sh). Usage: scripts/report-screenshots.sh [path to vsss]
# (default build/release/app/vsss). Writes docs/images/failure_report.png and
# docs/images/tournament_report.png; takes about a minute (the tournament plays 60 games of 60 s).
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
vsss=${1:-$root/build/release/app/vsss}
command -v chromium >/dev/null 2>&1 || { echo "chromium is not installed" >&2; exit 2; }
[ -x "$vsss" ] || { echo "no vsss binary at $vsss (build it first)" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
out="$root/docs/images"
mkdir -p "$out"

shoot() {  # shoot PAGE PNG HEIGHT: a 1280 px wide screenshot of the page's top HEIGHT px
  timeout 240 chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync \
    --hide-scrollbars --window-size=1280,"$3" --user-data-dir="$tmp/profile" \
    --screenshot="$2" "file://$1" >"$tmp/chromium.log" 2>&1
}

# The scenario fails on purpose (exit 1); its report is what we want.
"$vsss" scenario "$root/tests/scenario/failing/idle_never_scores.yaml" --report "$tmp/reports" \
  >/dev/null || [ $? -eq 1 ]
shoot "$(ls "$tmp"/reports/*/index.html | head -n 1)" "$out/failure_report.png" 2600

"$vsss" tournament --blue bt --yellow fsm --games 60 --duration 60 --jobs 2 \
  --out "$tmp/tournament" >/dev/null
shoot "$tmp/tournament/report.html" "$out/tournament_report.png" 2900
echo "wrote $out/failure_report.png and $out/tournament_report.png"

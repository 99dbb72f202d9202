#!/usr/bin/env bash
# Writes the Babybot's shipped learned states from nothing, by the paper's phases (scenarios/babybot_development.yaml:
# C from 0, the eyes' saccade maps, then the neck's): models/heads/babybot/learned_paper.json (the paper preset) and
# models/heads/babybot/learned.json (best), both presets at once on two cores. Each file is what that run folder's
# learned.json holds; the shipped suite's runs of babybot_development(_best).yaml make the same files, and
# tests/sweep/test_shipped_suite.py checks that the shipped ones are theirs.
#   scripts/learn_babybot.sh [BUILD_DIR]     (default build/, the release build scripts/build.sh makes)
# With KEEP=DIR the two run folders are kept there (the report needs them: gazelab report DIR/NAME).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
if [[ -n ${KEEP:-} ]]; then
  work=$KEEP
  mkdir -p "$work"
else
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
fi
pids=()
for name in babybot_development babybot_development_best; do
  "$build/gazelab" run "scenarios/$name.yaml" --out "$work/$name" --no-report >"$work/$name.log" 2>&1 &
  pids+=($!)
done
for p in "${pids[@]}"; do
  wait "$p" || { cat "$work"/*.log >&2; exit 1; }
done
# Written beside, then renamed: a failed run leaves the shipped files as they were.
cp "$work/babybot_development/learned.json" models/heads/babybot/learned_paper.json.tmp
cp "$work/babybot_development_best/learned.json" models/heads/babybot/learned.json.tmp
mv models/heads/babybot/learned_paper.json.tmp models/heads/babybot/learned_paper.json
mv models/heads/babybot/learned.json.tmp models/heads/babybot/learned.json
echo "learn_babybot: wrote models/heads/babybot/learned_paper.json and learned.json"

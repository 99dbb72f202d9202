#!/usr/bin/env bash
# Line and branch coverage of gazelab's own code (src/ and include/) from the counters that the coverage preset's
# build (build-cov/) gathered while the suite ran: gcovr reads them and writes build-cov/coverage/ (index.html with
# every file's lines, files.txt, summary.json); scripts/coverage_modules.py prints one line per module and fails when
# a module's line coverage is under GAZELAB_COVERAGE_MIN (85%, the issue's bound).
#   cmake --preset coverage && cmake --build --preset coverage && ctest --preset coverage && scripts/coverage.sh
# Branches: gcovr counts the compiler's branches, less those of exception unwinding (every call that may throw has
# one) and those on lines without code, so the branch figure reads as "which ifs and loops took both ways".
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build-cov}
out="$build/coverage"
if ! compgen -G "$build/src/CMakeFiles/*/*/*.gcda" >/dev/null; then
  echo "coverage: no counters under $build/src: build the coverage preset and run ctest --preset coverage first" >&2
  exit 2
fi
rm -rf "$out"
mkdir -p "$out"
gcovr --root . --object-directory "$build" --filter 'src/' --filter 'include/' \
  --exclude-throw-branches --exclude-unreachable-branches -j 2 \
  --json-summary "$out/summary.json" --txt "$out/files.txt" --html-details "$out/index.html" --print-summary \
  "$build"  # only this build's counters (build/ and build-asan/ hold none, but another coverage build might)
/usr/bin/python3 scripts/coverage_modules.py "$out/summary.json" --min-line "${GAZELAB_COVERAGE_MIN:-85}"
echo "coverage: every file's lines in $out/index.html"

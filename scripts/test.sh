#!/usr/bin/env bash
# The whole test suite, as CI runs it (.ci/run runs exactly this):
#   1. scripts/setup.sh (packages), then the coverage preset (build-cov/: -O2, the test programs' own code -O1,
#      plus gcc's gcov counters) and every test on it: ctest --preset coverage; then scripts/coverage.sh prints
#      each module's line and branch coverage from those counters and fails when a module is under 85% of its lines;
#   2. the asan preset (clang-14, ASan + UBSan, libFuzzer instrumentation, build-asan/): the unit, hardware and
#      fuzz-replay suites under the sanitizers (ctest --preset asan), then each libFuzzer target searching for
#      GAZELAB_FUZZ_SECONDS (default 20) from its kept corpus (ctest --preset fuzz).
# The release build itself (scripts/build.sh, build/) is what users run; `scripts/build.sh && ctest --preset
# default` runs the same suite on it, without the counters.
# Stops at the first part that fails.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset coverage >/dev/null
cmake --build --preset coverage
find build-cov -name '*.gcda' -delete  # counts from this run only
ctest --preset coverage
scripts/coverage.sh build-cov
cmake --preset asan >/dev/null
cmake --build --preset asan
ctest --preset asan
ctest --preset fuzz

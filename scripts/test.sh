#!/usr/bin/env bash
# The whole test suite, as CI runs it (.ci/run runs exactly this):
#   1. scripts/build.sh (packages, release build in build/), then every test: ctest --preset default;
#   2. the asan preset (clang-14, ASan + UBSan, libFuzzer instrumentation, build-asan/): the unit, hardware and
#      fuzz-replay suites under the sanitizers (ctest --preset asan), then each libFuzzer target searching for
#      GAZELAB_FUZZ_SECONDS (default 20) from its kept corpus (ctest --preset fuzz).
# Stops at the first part that fails.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
ctest --preset default
cmake --preset asan >/dev/null
cmake --build --preset asan
ctest --preset asan
ctest --preset fuzz

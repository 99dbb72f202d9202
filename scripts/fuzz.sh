#!/usr/bin/env bash
# Searches with one libFuzzer target for SECONDS from its kept corpus:
#   scripts/fuzz.sh FUZZER CORPUS WORKDIR SECONDS
# New inputs go to WORKDIR/<target>/corpus (the kept corpus is read, never written); a crash, a leak, a sanitizer
# report or a slow input (over 10 s) fails, and the input lands in WORKDIR/artifacts/ to be kept as a regression
# input in CORPUS once it is fixed. Extra arguments go to libFuzzer (e.g. -jobs=2).
set -euo pipefail
fuzzer=$1 corpus=$2 work=$3 seconds=$4
shift 4
name=$(basename "$fuzzer")
mkdir -p "$work/$name/corpus" "$work/artifacts"
exec "$fuzzer" "$work/$name/corpus" "$corpus" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 \
  -print_final_stats=1 -artifact_prefix="$work/artifacts/$name-" "$@"

#!/usr/bin/env bash
# Every C++ file holds .clang-format (Google, 120 columns): clang-format-14 in dry-run mode, any difference fails.
# With --fix, formats them in place instead.
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t files < <(git ls-files '*.cpp' '*.hpp' '*.h' '*.cc')
if [[ "${1:-}" == "--fix" ]]; then
  clang-format-14 -i "${files[@]}"
  exit 0
fi
clang-format-14 --dry-run -Werror "${files[@]}"
echo "format: ${#files[@]} C++ files hold .clang-format"

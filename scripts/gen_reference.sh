#!/bin/sh
# Regenerates docs/scenario-reference.md from the registries (gazelab schema --markdown). A test (Cli.
# TheReferenceIsNotStale) fails when the file and the program disagree. Usage: scripts/gen_reference.sh [BUILD_DIR]
set -e
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
"$build/gazelab" schema --markdown > "$root/docs/scenario-reference.md.partial"
mv "$root/docs/scenario-reference.md.partial" "$root/docs/scenario-reference.md"
echo "wrote $root/docs/scenario-reference.md"

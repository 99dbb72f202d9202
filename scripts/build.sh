#!/usr/bin/env bash
# Installs what gazelab needs (scripts/setup.sh), then configures and builds the release preset into build/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset default >/dev/null
cmake --build --preset default

#!/usr/bin/env bash
# Installs what is missing (quietly), builds (Release) and runs the whole test suite.
# The README's test command; .ci/run calls it.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset release >/dev/null
cmake --build build --parallel "$(nproc)"
ctest --test-dir build --output-on-failure --parallel "$(nproc)" --no-tests=error

#!/usr/bin/env bash
# Installs what is missing, builds, and runs the main job headlessly on the default scene.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset release >/dev/null
cmake --build build --parallel "$(nproc)"
./build/app/cli/glissade-cli plan scenes/chairs.yaml --out out/plan --screenshot out/plan/screenshot.png
./build/app/cli/glissade-cli verify scenes/chairs.yaml out/plan/walk.csv

#!/usr/bin/env bash
# Installs the build to a temporary prefix and plans and renders the installed chairs scene
# from another folder with the installed programs; then builds the Debian package.
# .ci/run calls it after scripts/test.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
prefix=$(mktemp -d)
work=$(mktemp -d)
trap 'rm -rf "$prefix" "$work"' EXIT
cmake --install build --prefix "$prefix" > /dev/null
scene="$prefix/share/glissade/scenes/chairs.yaml"
(
  cd "$work"
  "$prefix/bin/glissade-cli" --version
  "$prefix/bin/glissade-cli" plan "$scene" --out chairs > /dev/null
  "$prefix/bin/glissade-cli" verify "$scene" chairs/walk.csv
  "$prefix/bin/glissade-cli" render "$scene" --trajectory chairs/walk.csv --time 5 --out chairs/still.png
)
(cd build && cpack -G DEB > /dev/null && ls glissade_*.deb)
echo "install check: planned, verified and rendered the installed chairs scene"

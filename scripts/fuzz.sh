#!/usr/bin/env bash
# libFuzzer runs of Glissade's loaders, built with clang-14 under ASan and UBSan.
#
#   scripts/fuzz.sh --list             the targets, one a line, with what each feeds
#   scripts/fuzz.sh TARGET SECONDS     installs what it needs, builds TARGET and fuzzes it
#
# Seeds come from tests/fuzz/seeds/TARGET.txt (the shipped files). The growing corpus stays in
# out/fuzz/TARGET/corpus between runs; a finding (crash-*, leak-*, timeout-*, oom-*) is written to
# out/fuzz/TARGET/: minimise it (fuzz_TARGET -minimize_crash=1 FILE), fix the code, and copy it
# into tests/fuzz/regressions/TARGET/, which ctest replays in the normal build.
set -euo pipefail
cd "$(dirname "$0")/.."

TARGETS=(scene profile urdf srdf mesh sliding_path_csv walk_csv image)

if [ "${1:-}" = "--list" ]; then
  for t in "${TARGETS[@]}"; do
    printf '%-17s %s\n' "$t" "$(head -1 "tests/fuzz/${t}_fuzz.cpp" | sed 's|^// *||')"
  done
  exit 0
fi
if [ $# -ne 2 ] || ! [[ " ${TARGETS[*]} " == *" $1 "* ]] || ! [[ "$2" =~ ^[0-9]+$ ]]; then
  echo "usage: scripts/fuzz.sh --list | TARGET SECONDS   (TARGET: ${TARGETS[*]})" >&2
  exit 2
fi
target=$1 seconds=$2

bash scripts/setup.sh
need=()
for p in clang-14 libfuzzer-14-dev libclang-rt-14-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || need+=("$p")
done
if [ ${#need[@]} -gt 0 ]; then
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  echo "fuzz: installing ${need[*]}" >&2
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${need[@]}" >/dev/null
fi

if [ ! -f build-fuzz/CMakeCache.txt ]; then
  cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_COMPILER=clang++-14 -DGLISSADE_FUZZ=ON -DGLISSADE_BUILD_GUI=OFF \
    -DCMAKE_CXX_FLAGS="-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=undefined -fno-omit-frame-pointer" \
    >/dev/null
fi
cmake --build build-fuzz --target "fuzz_$target"

out="out/fuzz/$target"
mkdir -p "$out/corpus" "$out/seeds"
while read -r seed; do
  [ -z "$seed" ] && continue
  if [ -d "$seed" ]; then cp -r "$seed"/. "$out/seeds/"; else cp "$seed" "$out/seeds/"; fi
done <"tests/fuzz/seeds/$target.txt"
cp -r "tests/fuzz/regressions/$target"/. "$out/seeds/"

export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizers/lsan.supp"
# Fork mode keeps fuzzing past a finding, so a run uses all its seconds and reports them all.
"build-fuzz/tests/fuzz/fuzz_$target" "$out/corpus" "$out/seeds" -max_total_time="$seconds" \
  -fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 -timeout=30 -rss_limit_mb=4096 \
  -max_len=65536 -artifact_prefix="$out/" >"$out/log.txt" 2>&1 || true
execs=$(grep -o '^#[0-9]*: cov' "$out/log.txt" | tail -1 | tr -dc 0-9)
findings=$(find "$out" -maxdepth 1 -type f \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' -o -name 'oom-*' \) | wc -l)
echo "fuzz $target: ${seconds} s, ${execs:-0} executions, $findings findings (log: $out/log.txt)"
[ "$findings" -eq 0 ]

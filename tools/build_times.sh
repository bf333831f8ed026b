#!/usr/bin/env bash
# Fresh builds of one target, file by file and in unity batches, one after
# the other, and their ratio (docs/build.md "Where compile time goes").
#   tools/build_times.sh [TARGET]       (default: strider, what a new user's first render builds)
# Each mode configures a new folder under ${TMPDIR:-/tmp}, builds TARGET with
# -j$(nproc), and is timed from before the configure to after the build.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
target="${1:-strider}"
jobs="$(nproc 2>/dev/null || echo 2)"
declare -A seconds
for mode in OFF ON; do
  dir="${TMPDIR:-/tmp}/strider-build-times-$mode"
  rm -rf "$dir"
  t0=$(date +%s.%N)
  cmake -S "$root" -B "$dir" -DCMAKE_BUILD_TYPE=Release -DSTRIDER_UNITY=$mode >"$dir.log" 2>&1 &&
    cmake --build "$dir" -j "$jobs" --target "$target" >>"$dir.log" 2>&1 ||
    { tail -n 20 "$dir.log" >&2; echo "build_times: the STRIDER_UNITY=$mode build failed (log: $dir.log)" >&2; exit 1; }
  seconds[$mode]=$(python3 -c "import sys; print(f'{float(sys.argv[2]) - float(sys.argv[1]):.1f}')" "$t0" "$(date +%s.%N)")
  echo "STRIDER_UNITY=$mode: $target in ${seconds[$mode]} s"
  rm -rf "$dir"
done
python3 -c "import sys; print(f'unity batches: {float(sys.argv[1]) / float(sys.argv[2]):.2f}x faster')" "${seconds[OFF]}" "${seconds[ON]}"

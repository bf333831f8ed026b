#!/usr/bin/env bash
# The whole unit suite built with AddressSanitizer + UndefinedBehaviorSanitizer
# (clang), in build-asan/ beside the fuzz targets (docs/reliability.md). It is
# slow: 84 minutes of tests (43 on 2 cores) when every library carried
# libFuzzer's coverage hooks. The arithmetic now goes without them
# (tests/fuzz/coverage_ignorelist.txt), 1.1-1.7x faster in two commands.
# CI runs it with --ci, which leaves out the test named in
# tools/sanitized_heavy_tests.txt (803 s here); the whole suite
# runs by hand. Tests may take 1,800 s in this build (tests/CMakeLists.txt).
#   tools/check_sanitized.sh [--ci] [ctest args]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${STRIDER_SANITIZE_BUILD_DIR:-$root/build-asan}"
# fuzz.sh installs clang and libFuzzer and configures build-asan.
STRIDER_FUZZ_BUILD_ONLY=1 "$root/tools/fuzz.sh" all 1
exclude=()
if [[ "${1:-}" == "--ci" ]]; then
  shift
  heavy="$(grep -v -e '^#' -e '^$' "$root/tools/sanitized_heavy_tests.txt" | sed 's/[.]/[.]/g' | paste -sd'|')"
  exclude=(-E "^($heavy)\$")
  echo "check_sanitized: leaving out what tools/sanitized_heavy_tests.txt names (it runs by hand)" >&2
fi
jobs="$(nproc 2>/dev/null || echo 2)"
echo "check_sanitized: building the unit suite with ASan + UBSan ..." >&2
cmake --build "$build" -j "$jobs" >"$build/build.log" 2>&1 ||
  { grep -E "error|Stop" "$build/build.log" | head -n 20 >&2 || true; echo "check_sanitized: build failed (log: $build/build.log)" >&2; exit 2; }
echo "check_sanitized: the unit suite under ASan + UBSan ..." >&2
# Leaks are findings; a UBSan report stops the test (-fno-sanitize-recover).
export ASAN_OPTIONS="detect_leaks=1" UBSAN_OPTIONS="print_stacktrace=1"
cd "$build"
ctest --output-on-failure -j "$jobs" "${exclude[@]}" "$@" 2>&1 | tee "$build/test.log" | grep -E "tests passed|tests failed|\*\*\*|Total Test time" || true
grep -q "100% tests passed" "$build/test.log" || { echo "check_sanitized: failures (log: $build/test.log)" >&2; exit 1; }

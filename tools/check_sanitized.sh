#!/usr/bin/env bash
# The sanitized checks CI runs (docs/reliability.md): the whole unit suite
# built with AddressSanitizer + UndefinedBehaviorSanitizer (clang), then
# every libFuzzer target for FUZZ_SECONDS each (default 20).
#   tools/check_sanitized.sh [FUZZ_SECONDS]
# The build lives in build-asan/ (STRIDER_SANITIZE_BUILD_DIR moves it).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${STRIDER_SANITIZE_BUILD_DIR:-$root/build-asan}"
seconds="${1:-20}"
# fuzz.sh installs clang and libFuzzer, configures build-asan and builds the
# targets; a zero-second run only builds.
"$root/tools/fuzz.sh" list >/dev/null
STRIDER_FUZZ_BUILD_ONLY=1 "$root/tools/fuzz.sh" all 1
jobs="$(nproc 2>/dev/null || echo 2)"
echo "check_sanitized: building the unit suite with ASan + UBSan ..." >&2
cmake --build "$build" -j "$jobs" >"$build/build.log" 2>&1 ||
  { grep -E "error" "$build/build.log" | head -n 20 >&2; echo "check_sanitized: build failed (log: $build/build.log)" >&2; exit 2; }
echo "check_sanitized: the unit suite under ASan + UBSan ..." >&2
# Leaks are findings; a UBSan report stops the test (-fno-sanitize-recover).
export ASAN_OPTIONS="detect_leaks=1:strict_string_checks=1:check_initialization_order=1"
export UBSAN_OPTIONS="print_stacktrace=1"
(cd "$build" && ctest --output-on-failure -j "$jobs" 2>&1 | tee "$build/test.log" | grep -E "tests passed|tests failed|\*\*\*|Failed|Timeout" || true)
grep -q "100% tests passed" "$build/test.log" || { echo "check_sanitized: the sanitized unit suite failed (log: $build/test.log)" >&2; exit 1; }
"$root/tools/fuzz.sh" all "$seconds"

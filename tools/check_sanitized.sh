#!/usr/bin/env bash
# The whole unit suite built with AddressSanitizer + UndefinedBehaviorSanitizer
# (clang), in build-asan/ beside the fuzz targets (docs/reliability.md); CI
# runs it whole. Its slowest tests start first: where ctest has no timings
# of its own yet (a fresh clone, as in CI), it takes them from
# tools/sanitized_test_costs.txt, so the two cores never end on one long
# test. Tests may take 1,800 s in this build (tests/CMakeLists.txt).
#   tools/check_sanitized.sh [ctest args]
# STRIDER_SANITIZE_BUILD_ONLY=1 builds and stops there.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${STRIDER_SANITIZE_BUILD_DIR:-$root/build-asan}"
# fuzz.sh installs clang and libFuzzer and configures build-asan.
STRIDER_FUZZ_BUILD_ONLY=1 "$root/tools/fuzz.sh" all 1
jobs="$(nproc 2>/dev/null || echo 2)"
echo "check_sanitized: building the unit suite with ASan + UBSan ..." >&2
cmake --build "$build" -j "$jobs" >"$build/build.log" 2>&1 ||
  { grep -E "error|Stop" "$build/build.log" | head -n 20 >&2 || true; echo "check_sanitized: build failed (log: $build/build.log)" >&2; exit 2; }
[[ -n "${STRIDER_SANITIZE_BUILD_ONLY:-}" ]] && exit 0  # .ci/run: build, fuzz, then test
echo "check_sanitized: the unit suite under ASan + UBSan ..." >&2
# Leaks are findings; a UBSan report stops the test (-fno-sanitize-recover).
export ASAN_OPTIONS="detect_leaks=1" UBSAN_OPTIONS="print_stacktrace=1"
cd "$build"
costs=Testing/Temporary/CTestCostData.txt
if [[ ! -s "$costs" ]]; then
  mkdir -p Testing/Temporary
  # ctest's own format: NAME RUNS SECONDS, then a line "---" before the failed tests.
  { grep -v -e '^#' -e '^$' "$root/tools/sanitized_test_costs.txt" | awk '{print $1, 1, $2}'; echo ---; } >"$costs"
fi
# A failed test runs once more: LeakSanitizer's tracer now and then crashes
# at a process's exit ("Tracer caught signal 11", a known sanitizer flake,
# not a leak), while a real report repeats on the same inputs. The log says
# which tests needed the second run.
ctest --output-on-failure -j "$jobs" --repeat until-pass:2 "$@" 2>&1 | tee "$build/test.log" |
  grep -E "tests passed|tests failed|\*\*\*|Total Test time" || true
retried=$(grep -E "Test +#[0-9]+: .*\*\*\*(Failed|Exception|Timeout)" "$build/test.log" | sed -E 's/.*#[0-9]+: ([^ ]+) .*/\1/' | sort -u || true)
if [[ -n "$retried" ]]; then
  echo "check_sanitized: failed once, then run again: $(echo $retried)" >&2
  echo "check_sanitized: LeakSanitizer tracer crashes in those runs: $(grep -c "LeakSanitizer has encountered a fatal error" "$build/test.log" || true)" >&2
fi
grep -q "100% tests passed" "$build/test.log" || { echo "check_sanitized: failures (log: $build/test.log)" >&2; exit 1; }

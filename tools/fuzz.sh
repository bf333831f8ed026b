#!/usr/bin/env bash
# Runs strider's libFuzzer targets (tests/fuzz/, docs/reliability.md).
#   tools/fuzz.sh TARGET SECONDS   fuzz one reader for SECONDS
#   tools/fuzz.sh all SECONDS      every target, SECONDS each, one after another
#   tools/fuzz.sh list             the targets
# It installs clang and libfuzzer-14-dev when missing (as root), configures
# the sanitized build (ASan + UBSan, build-asan/) and builds the target. The
# corpus grows in build-asan/fuzz/corpus/TARGET from tests/fuzz/seeds/TARGET;
# findings (crash-*, leak-*, timeout-*, oom-*) land in
# build-asan/fuzz/findings/TARGET/. Prints executions and findings per target;
# exits 1 when anything was found. For CI, STRIDER_FUZZ_RUNS=N and
# STRIDER_FUZZ_SEED=S make a run repeatable: N inputs from seed S, starting
# from the seeds and regressions alone (a fresh corpus), SECONDS a cap. A finding becomes a regression test: add
# the input to tests/fuzz/regressions/TARGET/ (tools/fuzz.sh replays those
# first, and the unit suite does too). STRIDER_FUZZ_TIMEOUT=S (default 10)
# is the seconds one input may take before it counts as a hang: libFuzzer
# measures wall time, so on a busy machine raise it, or reruns of the
# "timeout" inputs will show they were only waiting for a CPU.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${STRIDER_SANITIZE_BUILD_DIR:-$root/build-asan}"
targets=()
for f in "$root"/tests/fuzz/fuzz_*.cpp; do
  n="$(basename "$f" .cpp)"
  targets+=("${n#fuzz_}")
done

usage() {
  sed -n '2,18p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//' >&2
  exit 2
}
[[ $# -ge 1 ]] || usage
if [[ "$1" == list ]]; then
  printf '%s\n' "${targets[@]}"
  exit 0
fi
[[ $# -eq 2 && "$2" =~ ^[0-9]+$ && "$2" -gt 0 ]] || usage
if [[ "$1" == all ]]; then
  chosen=("${targets[@]}")
else
  [[ " ${targets[*]} " == *" $1 "* ]] || { echo "fuzz.sh: no target '$1' (tools/fuzz.sh list)" >&2; exit 2; }
  chosen=("$1")
fi
seconds="$2"

need=()
command -v clang++ >/dev/null || need+=(clang)
compgen -G "/usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a" >/dev/null || need+=(libfuzzer-14-dev)
if ((${#need[@]})); then
  [[ $(id -u) -eq 0 ]] || { echo "fuzz.sh: needs ${need[*]}: sudo apt-get install -y ${need[*]}" >&2; exit 2; }
  echo "fuzz.sh: installing ${need[*]} ..." >&2
  { apt-get update -q && DEBIAN_FRONTEND=noninteractive apt-get install -y -q "${need[@]}"; } >/dev/null
fi
"$root/tools/strider" deps  # the product's Debian packages
mkdir -p "$build"
if [[ ! -f "$build/CMakeCache.txt" ]]; then
  # For the x86-64-v2 baseline: the same build then runs the goldens with
  # that baseline's kernels (tools/check_isa_goldens.sh), no third build.
  CC=clang CXX=clang++ cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DSTRIDER_SANITIZE=ON -DSTRIDER_ARCH=x86-64-v2 \
    >"$build/configure.log" 2>&1 ||
    { tail -n 20 "$build/configure.log" >&2; exit 2; }
fi
jobs="$(nproc 2>/dev/null || echo 2)"
names=()
for t in "${chosen[@]}"; do names+=("fuzz_$t"); done
# Configure again first: a new tests/fuzz/fuzz_*.cpp is a new target.
{ cmake "$build" && cmake --build "$build" -j "$jobs" --target "${names[@]}"; } >"$build/fuzz-build.log" 2>&1 ||
  { grep -E "error|Stop" "$build/fuzz-build.log" | head -n 20 >&2 || true; echo "fuzz.sh: build failed (log: $build/fuzz-build.log)" >&2; exit 2; }

[[ -n "${STRIDER_FUZZ_BUILD_ONLY:-}" ]] && exit 0  # tools/check_sanitized.sh: build, fuzz later

status=0
for t in "${chosen[@]}"; do
  corpus="$build/fuzz/corpus/$t" findings="$build/fuzz/findings/$t" log="$build/fuzz/$t.log"
  repeatable=()
  if [[ -n "${STRIDER_FUZZ_RUNS:-}" ]]; then
    corpus="$build/fuzz/repeatable-corpus/$t"
    rm -rf "$corpus"
    repeatable=(-runs="$STRIDER_FUZZ_RUNS" -seed="${STRIDER_FUZZ_SEED:-1}")
  fi
  mkdir -p "$corpus" "$findings"
  regressions=()
  [[ -d "$root/tests/fuzz/regressions/$t" ]] && regressions=("$root/tests/fuzz/regressions/$t")
  before=$(find "$findings" -type f | wc -l)
  # -timeout: one input taking 10 s is a hang; -malloc_limit_mb: one
  # allocation past 1 GB from a file is runaway memory (issue 13).
  (cd "$build/fuzz" && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    "$build/tests/fuzz/fuzz_$t" "$corpus" "$root/tests/fuzz/seeds/$t" "${regressions[@]}" \
    -max_total_time="$seconds" -timeout="${STRIDER_FUZZ_TIMEOUT:-10}" -rss_limit_mb=2048 -malloc_limit_mb=1024 -close_fd_mask=1 \
    -artifact_prefix="$findings/" -print_final_stats=1 "${repeatable[@]}") >"$log" 2>&1 || true
  found=$(($(find "$findings" -type f | wc -l) - before))
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -n 1)
  size=$(find "$corpus" -type f | wc -l)
  took=$(sed -n 's/^Done [0-9]* runs in \([0-9]*\) second.*/\1/p' "$log" | tail -n 1)
  took="${took:-$seconds}"
  if ((took == 0)); then took="<1" rate="${runs:-0}+"; fi  # libFuzzer counts whole seconds
  printf '%-12s %10s executions in %s s (%s/s), corpus %s, findings %d\n' "$t" "${runs:-0}" "$took" "${rate:-0}" "$size" "$found"
  if ((found)) || [[ -z "$runs" ]]; then
    status=1
    grep -E "ERROR|SUMMARY|terminate|what\(\)|runtime error" "$log" | head -n 8 | sed 's/^/    /'
    echo "    log: $log; inputs: $findings/"
  fi
done
exit $status

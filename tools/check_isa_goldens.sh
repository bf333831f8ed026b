#!/usr/bin/env bash
# The goldens hold across instruction sets (issue 17): builds strider for a
# portable baseline other than the default x86-64-v3 and runs the golden
# tests on it, with the matrix products dispatched as usual (AVX-512 where
# this CPU has it) and forced to the build's own baseline.
#   tools/check_isa_goldens.sh [x86-64-v2|x86-64-v4 ...]   (default: both)
# Each build goes to build-isa-ARCH/ (about 10 minutes on 2 cores);
# STRIDER_ISA_BUILD_DIR=DIR uses a build for that one baseline that exists
# already (CI: the sanitized build-asan/, made for x86-64-v2), and
# STRIDER_ISA_PASSES=baseline runs only the forced-baseline pass (CI: the
# unit suite has just run the dispatched one in that same build). Exit 1
# when a golden fails; the report is BUILD/tests/golden_report/.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
archs=("$@")
[[ ${#archs[@]} -gt 0 ]] || archs=(x86-64-v2 x86-64-v4)
jobs="$(nproc 2>/dev/null || echo 2)"
# The golden tests, as ctest names them: run two at a time, one process each.
tests='^(Golden|GoldenShots|NeutralBody)\.|^Gemm'
passes=(${STRIDER_ISA_PASSES:-dispatched baseline})
status=0
for arch in "${archs[@]}"; do
  case "$arch" in x86-64-v2 | x86-64-v3 | x86-64-v4) ;; *) echo "check_isa_goldens: unknown arch '$arch' (expected x86-64-v2, -v3 or -v4)" >&2; exit 2 ;; esac
  if [[ -n "${STRIDER_ISA_BUILD_DIR:-}" ]]; then
    # A build that exists already (CI: the sanitized one), for this baseline.
    build="$(cd "$STRIDER_ISA_BUILD_DIR" && pwd)"
    grep -qx "STRIDER_ARCH:STRING=$arch" "$build/CMakeCache.txt" 2>/dev/null && ! grep -qx "STRIDER_NATIVE:BOOL=ON" "$build/CMakeCache.txt" ||
      { echo "check_isa_goldens: $build is not a portable build for $arch" >&2; exit 2; }
    echo "== $arch: the build in $build"
  else
    build="$root/build-isa-${arch#x86-64-}"
    echo "== $arch: building into $build"
    mkdir -p "$build"
    cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DSTRIDER_NATIVE=OFF -DSTRIDER_ARCH="$arch" >"$build/configure.log" 2>&1 ||
      { tail -n 20 "$build/configure.log" >&2; exit 2; }
  fi
  cmake --build "$build" -j "$jobs" --target strider strider_tests >"$build/isa-build.log" 2>&1 ||
    { grep -E "error" "$build/isa-build.log" | head -n 20 >&2; exit 2; }
  # The AVX-512 kernels must share no inline symbol with the rest: the linker
  # keeps one body per weak symbol, and an AVX-512 one would run everywhere.
  obj="$build/CMakeFiles/strider_nn.dir/src/nn/gemm_kernels_avx512.cpp.o"
  shared="$(nm -C "$obj" | awk '$2 == "W" || $2 == "u"' | grep -v -e 'EigenAvx512::' -e 'strider::nn::avx512::' || true)"
  if [[ -n "$shared" ]]; then
    echo "check_isa_goldens: $obj has weak symbols outside its own namespaces:" >&2
    echo "$shared" | head -n 10 >&2
    status=1
  fi
  for isa in "${passes[@]}"; do
    [[ $isa == dispatched || $isa == baseline ]] || { echo "check_isa_goldens: unknown pass '$isa' (dispatched, baseline)" >&2; exit 2; }
    echo "== $arch, matrix products $isa"
    if [[ $isa == baseline ]]; then export STRIDER_GEMM_ISA=baseline; else unset STRIDER_GEMM_ISA; fi
    if (cd "$build" && ctest -R "$tests" --no-tests=error -j "$jobs" --output-on-failure >"$build/goldens-$isa.log" 2>&1); then
      grep -E "tests passed" "$build/goldens-$isa.log"
    else
      grep -E "\*\*\*|FAILED|failing" "$build/goldens-$isa.log" | head -n 10
      echo "check_isa_goldens: $arch ($isa) failed (log: $build/goldens-$isa.log)" >&2
      status=1
    fi
  done
done
unset STRIDER_GEMM_ISA
exit $status

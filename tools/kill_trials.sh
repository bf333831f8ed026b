#!/usr/bin/env bash
# Kill trials (issue 13, docs/reliability.md "Faults"): kills a render or a
# batch with SIGKILL at random moments, reruns it into the same folder and
# checks that the rerun's files are byte for byte those of an uninterrupted
# run (shot.json compared without its timings), that nothing else is left
# in the folder, and that no ffmpeg outlived the killed strider.
#   tools/kill_trials.sh [TRIALS] [render|batch] [SHOT]
#   (default: 20 render tests/faults/kill_trial.toml)
# Prints one line per trial and a summary; exits 1 on any failure.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
trials="${1:-20}" mode="${2:-render}" shot="${3:-$root/tests/faults/kill_trial.toml}"
[[ "$trials" =~ ^[0-9]+$ && ( "$mode" == render || "$mode" == batch ) ]] || { sed -n '2,9p' "$0" >&2; exit 2; }
[[ -f "$shot" ]] || { echo "kill_trials.sh: no shot file $shot" >&2; exit 2; }
shot="$(cd "$(dirname "$shot")" && pwd)/$(basename "$shot")"
# STRIDER_BINARY (ctest sets it) skips the launcher, which builds when needed.
if [[ -z "${STRIDER_BINARY:-}" ]]; then
  "$root/tools/strider" --help >/dev/null
fi
strider="${STRIDER_BINARY:-${STRIDER_BUILD_DIR:-$root/build}/strider}"
work="$(pwd)/kill-trials-$mode"
[[ -n "${STRIDER_BINARY:-}" ]] || work="${STRIDER_BUILD_DIR:-$root/build}/kill-trials-$mode"
rm -rf "$work" && mkdir -p "$work"
cp "$shot" "$work/shot.toml"
printf 'out = "batch"\n[[shot]]\nfile = "shot.toml"\n' >"$work/batch.toml"
cd "$work"
if [[ $mode == render ]]; then
  args=(-q render shot.toml --models "$root/models" -o)
else
  args=(-q batch batch.toml --models "$root/models" --force --out)
fi
run() { "$strider" "${args[@]}" "$1"; }  # into folder $1
digest() { "$root/tools/output_digest.sh" "$1"; }  # every file, timings left out
t0=$(date +%s.%N)
run "$work/ref"
t1=$(date +%s.%N)
digest ref >ref.sum
span=$(python3 -c "print(max(0.2, $t1 - $t0))")
echo "uninterrupted $mode: $(wc -l <ref.sum) files in $(printf '%.1f' "$span") s"
failed=0
# Trial 0 kills strider while "ffmpeg" encodes: a stand-in on PATH that
# takes 30 s (the real one finishes these frames too soon to catch), found by
# its arguments, which hold the output folder's absolute path.
mkdir -p "$work/slow-ffmpeg"
printf '#!/bin/sh\n[ "$1" = -version ] && { echo "ffmpeg version slow stand-in"; exit 0; }\nwhile :; do sleep 0.1; done\n' >"$work/slow-ffmpeg/ffmpeg"
chmod +x "$work/slow-ffmpeg/ffmpeg"
PATH="$work/slow-ffmpeg:$PATH" "$strider" "${args[@]}" "$work/out" >/dev/null 2>&1 &
pid=$!
while kill -0 "$pid" 2>/dev/null; do  # as long as strider runs (a sanitized build takes a minute to get there)
  pgrep -f "ffmpeg.*$work/out" >/dev/null && break
  sleep 0.02
done
if pgrep -f "ffmpeg.*$work/out" >/dev/null; then
  kill -KILL "$pid"
  wait "$pid" 2>/dev/null || true
  sleep 0.5
  if pgrep -f "ffmpeg.*$work/out" >/dev/null; then
    echo "trial 0: killed while ffmpeg encoded: ffmpeg outlived strider"
    pkill -f "ffmpeg.*$work/out" || true
    failed=$((failed + 1))
  else
    echo "trial 0: killed while ffmpeg encoded: ffmpeg died with it"
  fi
else
  echo "trial 0: ffmpeg was never seen running"
  failed=$((failed + 1))
  kill -KILL "$pid" 2>/dev/null || true
  wait "$pid" 2>/dev/null || true
fi
for ((i = 1; i <= trials; i++)); do
  at=$(python3 -c "import random; random.seed($i); print(round(random.uniform(0.05, 1.1) * $span, 2))")
  "$strider" "${args[@]}" "$work/out" >/dev/null 2>&1 &
  pid=$!  # strider itself: only it is killed, so an ffmpeg left running would be an orphan
  sleep "$at"
  kill -KILL "$pid" 2>/dev/null && killed=yes || killed="no (it had finished)"
  wait "$pid" 2>/dev/null || true
  sleep 0.2
  orphans=$(pgrep -f "ffmpeg.*$work/out" || true)
  run "$work/out" >/dev/null 2>&1 || { echo "trial $i: the rerun failed"; failed=$((failed + 1)); continue; }
  digest out >out.sum
  if [[ -n "$orphans" ]]; then
    echo "trial $i: killed at $at s: ffmpeg outlived strider (pid $orphans)"
    failed=$((failed + 1))
  elif ! diff -q ref.sum out.sum >/dev/null; then
    echo "trial $i: killed at $at s: the rerun differs:"
    diff ref.sum out.sum | head -n 6 | sed 's/^/    /'
    failed=$((failed + 1))
  else
    echo "trial $i: killed at $at s ($killed): rerun identical, nothing left over"
  fi
done
echo "$mode kill trials: $((trials + 1 - failed)) of $((trials + 1)) passed (trial 0 and $trials at random moments)"
((failed == 0))

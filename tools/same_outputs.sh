#!/usr/bin/env bash
# Runs every kind of image strider writes (frames, strip, sequence still, MP4,
# GIF, EXR with AOVs, metrics, a control plot, view with and without the
# body) with two strider binaries, small and quick, and compares the files
# byte for byte (tools/output_digest.sh), every file but shot.json, whose
# paths name each run's own folder. For a change that must not move a pixel:
# build the old binary from a worktree of the commit before.
#   tools/same_outputs.sh OLD_STRIDER NEW_STRIDER [WORK_DIR]
# Exits 0 when both wrote the same files, 1 otherwise (the differing files listed).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
[[ $# -ge 2 && -x "$1" && -x "$2" ]] || { sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
work="${3:-$(mktemp -d)}"
mkdir -p "$work"
write_all() {  # write_all BINARY OUT
  local bin="$1" out="$2"
  rm -rf "$out" && mkdir -p "$out/in"
  # The demo shot with every output on: mp4 and gif, EXR AOVs, metrics.
  sed -e 's/^video = .*/video = ["mp4", "gif"]\nexr = true\nmetrics = true/' -e 's/^name = "demo"/name = "every_output"/' \
    "$root/scenes/demo.toml" >"$out/in/every_output.toml"
  cd "$root"
  "$bin" -q render "$out/in/every_output.toml" --models models --seconds 1 --size 96x54 --spp 1 --fps 10 -o "$out/render"
  "$bin" -q control scenes/demo.toml --plot "$out/control.png" --model ""
  "$bin" -q synth scenes/demo.toml --models models -o "$out/in/demo.npz"
  "$bin" -q view "$out/in/demo.npz" --size 96x54 --spp 1 --strip 3 -o "$out/view"
  "$bin" -q view "$out/in/demo.npz" --body-file smpl/strider_neutral.npz --size 96x54 --spp 1 --strip 2 --strip-only -o "$out/view_body"
  rm -rf "$out/in"
}
write_all "$1" "$work/old"
write_all "$2" "$work/new"
(cd "$work/old" && "$root/tools/output_digest.sh" .) >"$work/old.sum"
(cd "$work/new" && "$root/tools/output_digest.sh" .) >"$work/new.sum"
n=$(wc -l <"$work/old.sum")
if diff <(awk '{print $2}' "$work/old.sum") <(awk '{print $2}' "$work/new.sum") >/dev/null &&
  diff <(grep -v shot.json "$work/old.sum") <(grep -v shot.json "$work/new.sum") >/dev/null; then
  echo "same_outputs: the same $n files, byte for byte (shot.json apart)"
else
  echo "same_outputs: the two binaries wrote different files:" >&2
  diff "$work/old.sum" "$work/new.sum" | grep -v shot.json | head -n 20 >&2
  exit 1
fi

#!/usr/bin/env bash
# tools/batch_slurm.sh on a real single-node Slurm (tools/slurm_local.sh):
# scenes/batches/shipped.toml as an array job of 3 shards, one task killed
# mid-run and requeued (scontrol requeue), and the results compared byte for
# byte (tools/output_digest.sh) with the same batch unsharded. Small renders
# (--seconds, --size, --spp below) keep it to a few minutes.
#   tools/slurm_check.sh         (as root; installs slurm-wlm and munge when missing)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
tools/strider --help >/dev/null  # builds when needed, before any task does
eval "$(tools/slurm_local.sh start)"
# The daemons stop with this check (STRIDER_SLURM_KEEP=1 leaves them up).
[[ -n "${STRIDER_SLURM_KEEP:-}" ]] || trap 'tools/slurm_local.sh stop' EXIT
work="$root/build/slurm-check"
rm -rf "$work" && mkdir -p "$work"
quick=(--seconds 1 --size 64x36 --spp 1 --fps 10)
t0=$(date +%s)
tools/strider -q batch scenes/batches/shipped.toml --out "$work/unsharded" --force "${quick[@]}"
echo "unsharded batch: $(($(date +%s) - t0)) s"
t0=$(date +%s)
job=$(sbatch --parsable --array=0-2 --cpus-per-task=1 --mem=2G --requeue --output="$work/task-%A_%a.log" \
  tools/batch_slurm.sh scenes/batches/shipped.toml "$work/sharded" "${quick[@]}")
echo "submitted array job $job (3 shards)"
# Kill task 1 while it runs: requeue stops it and queues it again.
requeued=no
for ((i = 0; i < 3000; i++)); do
  state=$(squeue -h -j "${job}_1" -o %T 2>/dev/null || true)
  if [[ "$state" == RUNNING ]]; then
    sleep 2
    scontrol requeue "${job}_1" && requeued=yes
    break
  fi
  [[ -z "$state" ]] && break
  sleep 0.1
done
echo "task 1 killed and requeued while running: $requeued"
for ((i = 0; i < 1800; i++)); do
  [[ -z "$(squeue -h -j "$job" 2>/dev/null)" ]] && break
  sleep 1
done
echo "array job finished: $(($(date +%s) - t0)) s"
tools/output_digest.sh "$work/unsharded" >"$work/unsharded.sum"
tools/output_digest.sh "$work/sharded" >"$work/sharded.sum"
if [[ "$requeued" == yes ]] && diff -q "$work/unsharded.sum" "$work/sharded.sum" >/dev/null; then
  echo "slurm check: $(wc -l <"$work/sharded.sum") files byte-identical to the unsharded batch"
else
  diff "$work/unsharded.sum" "$work/sharded.sum" | head -n 8
  tail -n 5 "$work"/task-*.log
  echo "slurm check: FAILED (requeued: $requeued)"
  exit 1
fi

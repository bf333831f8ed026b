#!/usr/bin/env bash
# Prints the SHA-256 of every file under a render or batch folder, sorted by
# path, with what legitimately varies between two runs of the same inputs
# left out: shot.json's timings_s, the times in a batch's index.csv and
# index.html. Two folders with equal digests hold the same outputs.
#   tools/output_digest.sh DIR
set -euo pipefail
cd "${1:?usage: tools/output_digest.sh DIR}"
find . -type f | LC_ALL=C sort | while read -r f; do
  case "$(basename "$f")" in
    shot.json)
      sum=$(python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); d.pop("timings_s",None); print(json.dumps(d,sort_keys=True))' "$f" | sha256sum) ;;
    index.csv) sum=$(cut -d, -f1-4,13 "$f" | sha256sum) ;;  # shot, file, frames, panels, input hash
    index.html) sum=$(sed -E 's/ [0-9]+ s<\/p>/ s<\/p>/' "$f" | sha256sum) ;;
    *) sum=$(sha256sum <"$f") ;;
  esac
  printf '%s  %s\n' "${sum%% *}" "$f"
done

#!/usr/bin/env bash
# The last line of `tools/strider test`: how many tests skipped, which, and
# why, from ctest's summary (TEST_LOG) and each test's own output (LAST_LOG).
# A gtest skip prints its reason on the line after "Skipped"; a script test
# that exits 77 prints it as its last line.
#   tools/skipped_tests.sh build/test.log build/Testing/Temporary/LastTest.log
set -uo pipefail
summary=$1 last=${2:-}
names=$(grep -E '^ *[0-9]+/[0-9]+ Test +#[0-9]+: .*\*\*\*Skipped' "$summary" | sed -E 's/.*Test +#[0-9]+: ([^ ]+) .*/\1/')
if [[ -z $names ]]; then
  echo "strider test: no test skipped"
  exit 0
fi
items=()
while read -r name; do
  why=""
  if [[ -f $last ]]; then
    block=$(awk -v t="$name" '$0 ~ "^[0-9]+/[0-9]+ Test: " t "$" {on=1; next} on && /^[0-9]+\/[0-9]+ Test: / {exit} on' "$last")
    why=$(grep -A1 -E ': Skipped$' <<<"$block" | tail -n 1)
    [[ -z $why || $why == *": Skipped" ]] && why=$(grep -vE '^(-+|Output:|<end of output>|Test time =.*|Test Skipped.*|"[^"]*" end time:.*|)$' <<<"$block" | tail -n 1)
  fi
  items+=("$name (${why:-no reason printed})")
done <<<"$names"
count=${#items[@]}
line="strider test: $count test$([[ $count == 1 ]] || echo s) skipped:"
for i in "${items[@]}"; do line+=" $i;"; done
echo "${line%;}"

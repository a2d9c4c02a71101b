#!/bin/bash
# sweep.resume: `catenary-cli sweep --resume` after an interrupted run gives the tables of an
# uninterrupted one (wall times aside), runs only the cases without a valid record, and refuses a
# folder of a different study. The interruption is simulated (case folders and records removed or
# damaged) and real (the process killed with SIGKILL while it runs).
set -euo pipefail
cli="$1"
study="$2"   # a random study of 5 samples whose model path is relative to the study file
out="$3"
rm -rf "$out"
mkdir -p "$out"
fail() { echo "sweep.resume: $*"; exit 1; }

source "$(dirname "${BASH_SOURCE[0]}")/compare-tables.sh"

"$cli" sweep "$study" --out "$out/whole" --jobs 2 --quiet >/dev/null

# Simulated interruption: case 2 never started, case 4 finished its results but not its record,
# case 3 left a half-written record; the summary files were never written.
cp -r "$out/whole" "$out/part"
rm -rf "$out/part/case-002" "$out/part/case-004/case-result.json" "$out/part"/sweep.* "$out/part"/distribution.*
printf '{"format": "catenary-studio-case-res' > "$out/part/case-003/case-result.json"
log=$("$cli" sweep "$study" --out "$out/part" --jobs 2 --resume 2>&1)
echo "$log" | grep -q "2 of 5 cases taken from the records" || { echo "$log"; fail "expected 2 cases taken"; }
ran=$(echo "$log" | grep -c '^case [0-9]*/5' || true)
[ "$ran" -eq 3 ] || { echo "$log"; fail "expected 3 cases run, got $ran"; }
echo "$log" | grep -q "case 2 runs again: no result record" || { echo "$log"; fail "no reason for case 2"; }
echo "$log" | grep -q "case 3 runs again: its record is not valid JSON" || { echo "$log"; fail "no reason for case 3"; }
same_tables "$out/whole" "$out/part"

# Resuming a complete folder runs nothing.
log=$("$cli" sweep "$study" --out "$out/part" --jobs 2 --resume 2>&1)
echo "$log" | grep -q "5 of 5 cases taken from the records in .*, 0 to run" || { echo "$log"; fail "a complete folder ran again"; }
same_tables "$out/whole" "$out/part"

# Criteria given later judge the taken cases from their records: nothing runs again.
cp -r "$out/part" "$out/judged"
log=$("$cli" sweep "$study" --out "$out/judged" --jobs 2 --resume --criteria en50367-design 2>&1)
echo "$log" | grep -q "5 of 5 cases taken from the records in .*, 0 to run" || { echo "$log"; fail "criteria made cases run again"; }
grep -q "^design_verdict\|,design_verdict," "$out/judged/sweep.csv" && [ -s "$out/judged/distribution_criteria.csv" ] ||
  fail "the taken cases were not judged"

# A different study (another seed) in the same folder is refused with exit code 1.
sed -e "s|\"seed\": *[0-9]*|\"seed\": 4711|" -e "s|\"model\": *\"|\"model\": \"$(dirname "$study")/|" "$study" > "$out/other.json"
set +e
log=$("$cli" sweep "$out/other.json" --out "$out/part" --resume 2>&1)
code=$?
set -e
[ "$code" -eq 1 ] || { echo "$log"; fail "a different study gave exit code $code, not 1"; }
echo "$log" | grep -q "holds the results of a different study" || { echo "$log"; fail "no clear message"; }

# A real interruption: a 30-sample study killed while it runs, then resumed.
sed -e "s|\"samples\": *[0-9]*|\"samples\": 30|" -e "s|\"model\": *\"|\"model\": \"$(dirname "$study")/|" "$study" > "$out/thirty.json"
"$cli" sweep "$out/thirty.json" --out "$out/thirty-whole" --jobs 1 --quiet >/dev/null
"$cli" sweep "$out/thirty.json" --out "$out/thirty-killed" --jobs 1 > "$out/killed.log" 2>&1 &
pid=$!
for _ in $(seq 1 500); do # until a few cases finished, at most 5 s
  [ "$(grep -c '^case ' "$out/killed.log" || true)" -ge 3 ] && break
  sleep 0.01
done
kill -KILL "$pid" 2>/dev/null || true
wait "$pid" 2>/dev/null || true
log=$("$cli" sweep "$out/thirty.json" --out "$out/thirty-killed" --jobs 1 --resume 2>&1)
taken=$(echo "$log" | sed -n 's/.*: \([0-9]*\) of 30 cases taken.*/\1/p')
same_tables "$out/thirty-whole" "$out/thirty-killed"
# A record beside a model.json written by another run since is not taken.
cp "$out/part/case-002/model.json" "$out/part/case-001/model.json"
log=$("$cli" sweep "$study" --out "$out/part" --jobs 2 --resume 2>&1)
echo "$log" | grep -q "case 1 runs again: its folder's model.json is not the case's model" || { echo "$log"; fail "a rewritten folder was taken"; }
same_tables "$out/whole" "$out/part"

# Without --resume, the 5 samples in the folder of the 30 (the same study, more samples) remove
# the 25 case folders they do not rewrite, and say so; a different study replaces the folder's.
log=$("$cli" sweep "$out/thirty.json" --out "$out/fewer" --jobs 2 --quiet 2>&1)
log=$("$cli" sweep "$study" --out "$out/fewer" --jobs 2 2>&1)
echo "$log" | grep -q "removing 25 case folders of an earlier run with more cases from .*fewer (case-006 ... case-030)" || { echo "$log"; fail "no word of the extra cases"; }
[ ! -e "$out/fewer/case-006" ] && [ -e "$out/fewer/case-005/summary.json" ] || fail "the extra case folders are left"
same_tables "$out/whole" "$out/fewer"
log=$("$cli" sweep "$out/other.json" --out "$out/fewer" --jobs 2 2>&1)
echo "$log" | grep -q "fewer held another study (.*tiny-deviations-model.json, mode random, 5 cases); this study replaces it" || { echo "$log"; fail "no word of the other study"; }

echo "sweep.resume: simulated interruption resumed (2 taken, 3 run); killed run resumed with $taken of 30 taken; tables equal"

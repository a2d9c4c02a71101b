#!/bin/bash
# sweep.mpirun: the tiny study on 2 MPI processes; sweep.csv must hold one "ok" row per case.
set -euo pipefail
cli="$1"
study="$2"
out="$3"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
rm -rf "$out"
mpirun -n 2 --oversubscribe "$cli" sweep "$study" --out "$out" --jobs 1 --quiet
csv="$out/sweep.csv"
test -f "$csv" || { echo "missing $csv"; exit 1; }
rows=$(tail -n +2 "$csv" | wc -l)
ok=$(tail -n +2 "$csv" | grep -c ',ok$' || true)
if [ "$rows" -ne 3 ] || [ "$ok" -ne 3 ]; then
  echo "expected 3 rows, all ok; got $rows rows, $ok ok:"; cat "$csv"; exit 1
fi
for c in 180 200 220; do
  grep -q "^[0-9]*,$c," "$csv" || { echo "no row for $c km/h"; cat "$csv"; exit 1; }
done
for d in case-001 case-002 case-003; do
  test -f "$out/$d/summary.json" || { echo "missing $out/$d/summary.json"; exit 1; }
done
echo "sweep.mpirun: 3 cases ok"

#!/usr/bin/env bash
# ahcsim_bench writes one CSV for two benchmarks with different counters (BM_VesselMotion_Stepper:
# none; BM_SweepThroughput: cases_per_s, cpu_s_per_case, busy_cores) and exits 0; the table has
# one header with the union of the counters and every run's row.
#   csv_union_test.sh <ahcsim_bench> <out.csv>
set -euo pipefail
bench=$1
out=$2
rm -f "$out"
"$bench" --benchmark_filter='BM_VesselMotion_Stepper|BM_SweepThroughput/crane:0/jobs:1' \
  --benchmark_min_time=0.01 --benchmark_out="$out" --benchmark_out_format=csv >/dev/null
header=$(grep '^name,' "$out")
for column in '"busy_cores"' '"cases_per_s"' '"cpu_s_per_case"'; do
  [[ $header == *"$column"* ]] || { echo "no column $column in: $header"; exit 1; }
done
grep -q '^"BM_VesselMotion_Stepper",' "$out" || { echo "no BM_VesselMotion_Stepper row"; exit 1; }
grep -q '^"BM_SweepThroughput/crane:0/jobs:1' "$out" || { echo "no BM_SweepThroughput row"; exit 1; }
# Every row has as many cells as the header (no quoted commas in these names and labels).
awk -F, -v n="$(awk -F, '/^name,/{print NF}' "$out")" \
  '/^"BM_/ && NF != n {print "row with " NF " cells, header " n ": " $0; bad = 1} END {exit bad}' "$out"
echo "ok: $(grep -c '^"BM_' "$out") rows, header: $header"

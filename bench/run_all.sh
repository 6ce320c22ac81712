#!/usr/bin/env bash
# Reproduces bench/results/<machine>/{step,run,motion,lsoda}.csv and prints the README tables
# (bench/README.md). Run from the source tree after building ahcsim and ahcsim_bench:
#   bench/run_all.sh [machine]        # default machine name: ci-2core
# The render benchmark has its own command (bench/README.md), the sweep benchmark too.
set -euo pipefail
cd "$(dirname "$0")/.."
machine=${1:-ci-2core}
out=bench/results/$machine
mkdir -p "$out"
bench=./build/bin/ahcsim_bench
common=(--benchmark_repetitions=5 --benchmark_enable_random_interleaving=true
        --benchmark_report_aggregates_only=true --benchmark_out_format=csv)
uptime
"$bench" --benchmark_filter='BM_StepCost' "${common[@]}" --benchmark_out="$out/step.csv"
"$bench" --benchmark_filter='BM_Run' "${common[@]}" --benchmark_out="$out/run.csv"
"$bench" --benchmark_filter='BM_VesselMotion|BM_PayloadWaves' "${common[@]}" \
  --benchmark_out="$out/motion.csv"
/usr/bin/python3 bench/lsoda_reference.py --machine "$machine"
uptime
/usr/bin/python3 bench/summarise.py "$out/step.csv" "$out/run.csv" "$out/motion.csv"

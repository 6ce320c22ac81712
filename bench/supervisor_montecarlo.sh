#!/usr/bin/env bash
# The fault supervisor over the Monte Carlo uncertainty sets (docs/faults.md §7.1, issue 17
# part 4). Two studies, each on the shipped sets' distributions and design seeds:
#   1. false alarms: every scenarios/montecarlo_*.toml with every supervised controller type
#      (pid, dob_ancc, dob_ancc_plus), fault-free; prints the alarmed samples (must be none);
#   2. detection: a stuck spool and a supply loss (1 s ramp) at a sampled time (uniform
#      FAULT_MIN..FAULT_MAX s) in the sampled plants of the 1-DOF and crane sine sets, every
#      controller type; prints the detection-latency percentiles and the worst case.
# Run from the source tree after building ahcsim:
#   bench/supervisor_montecarlo.sh                       # COUNT=30 samples, DURATION=60 s
#   COUNT=200 DURATION=120 bench/supervisor_montecarlo.sh
#   STUDY=faults COUNT=40 bench/supervisor_montecarlo.sh # only the detection study
set -euo pipefail
cd "$(dirname "$0")/.."
src=$(pwd)
out=${OUT:-renders/supervisor_montecarlo}
jobs=${JOBS:-2}
count=${COUNT:-30}
duration=${DURATION:-60}
study=${STUDY:-both}
fault_min=${FAULT_MIN:-5}
fault_max=${FAULT_MAX:-25}
bin=${AHCSIM:-./build/bin/ahcsim}
mkdir -p "$out"

# write_sweep SET CONTROLLER FILE [SET-LINES] [SAMPLE-LINES]
write_sweep() {
  sed -e "s#^base = \"\(.*\)\"#base = \"$src/scenarios/\1\"#" \
      -e "s#^count = .*#count = $count#" \
      -e "s#^cdf = .*##" \
      -e "s#^\[set\]#[set]\ncontroller.type = \"$2\"\n$4#" \
      -e "s#^\[sample.keys\]#[sample.keys]\n$5#" \
      "scenarios/$1.toml" > "$3"
}

uptime
if [ "$study" != faults ]; then
  for f in scenarios/montecarlo_*.toml; do
    set_name=$(basename "$f" .toml)
    for ctrl in pid dob_ancc dob_ancc_plus; do
      name="${set_name}_$ctrl"
      write_sweep "$set_name" "$ctrl" "$out/$name.toml" "run.duration_s = $duration\nmetrics.settle_s = 1.0" ""
      start=$(date +%s.%N)
      "$bin" sweep "$out/$name.toml" -j "$jobs" -q -o "$out/$name"
      end=$(date +%s.%N)
      /usr/bin/python3 - "$out/$name" "$start" "$end" <<'PY'
import csv, json, os, sys
d, a, b = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
rows = list(csv.DictReader(open(os.path.join(d, "results.csv"))))
ok = [r for r in rows if r["status"] == "ok"]
alarmed = [r for r in ok if float(r["fault_detected_events"] or 0) > 0]
print(f"{os.path.basename(d)}: {len(ok)} of {len(rows)} ok, {len(alarmed)} alarmed, wall {b - a:.1f} s")
for r in alarmed:
    s = json.load(open(os.path.join(d, "cases", r["case_id"] + ".json")))["summary"]
    for e in s["events"]:
        if e["type"] == "fault_detected":
            print(f"  {r['case_id']} t = {e['time_s']}: {e['detail'][:150]}")
PY
    done
  done
fi

if [ "$study" != alarms ]; then
  for set_name in montecarlo_realistic_sine montecarlo_crane_realistic_sine; do
    for fault in valve_stuck supply_loss; do
      for ctrl in pid dob_ancc dob_ancc_plus; do
        name="${set_name}_${fault}_$ctrl"
        write_sweep "$set_name" "$ctrl" "$out/$name.toml" \
          "run.duration_s = $((fault_max + 8))\nmetrics.settle_s = 1.0" \
          "faults.$fault.start_s = { dist = \"uniform\", min = $fault_min, max = $fault_max }"
        "$bin" sweep "$out/$name.toml" -j "$jobs" -q -o "$out/$name"
        /usr/bin/python3 - "$out/$name" <<'PY'
import json, os, sys
import numpy as np
d = sys.argv[1]
lat, missed, detectors, early = [], 0, {}, 0
for case in json.load(open(os.path.join(d, "sweep.json")))["cases"]:
    start = float([v for k, v in case["params"].items() if k.startswith("faults.")][0])
    s = json.load(open(os.path.join(d, "cases", case["id"] + ".json")))["summary"]
    alarms = [e for e in s["events"] if e["type"] == "fault_detected"]
    early += sum(1 for e in alarms if e["time_s"] < start)
    after = [e for e in alarms if e["time_s"] >= start]
    if not after:
        missed += 1
        continue
    lat.append(after[0]["time_s"] - start)
    name = after[0]["detail"].split(":")[0]
    detectors[name] = detectors.get(name, 0) + 1
v = np.array(lat)
p = np.percentile(v, [50, 90, 95]) if v.size else [float("nan")] * 3
print(f"{os.path.basename(d)}: {v.size} detected, {missed} missed, {early} alarms before the fault; "
      f"latency P50 {p[0]:.3f} P90 {p[1]:.3f} P95 {p[2]:.3f} max {v.max() if v.size else float('nan'):.3f} s; {detectors}")
PY
      done
    done
  done
fi
uptime

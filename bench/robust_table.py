#!/usr/bin/env python3
# Percentile table of a Monte Carlo set (docs/robustness.md, "With the valve identification"):
# max error and σ-efficiency percentiles (Hyndman-Fan type 7), the distribution-free 95 %
# interval of P95 (P5) from binomial order statistics, alarms, flow margin, end stops, and
# Spearman ρ of the max error with |deviation from nominal| of k_v, P_s and the MRU latency.
# Then the limited samples (docs/robustness.md, "Full crane: what the tail is made of"):
# capacity-limited (flow margin < 0: the valve could not deliver the demand under the load at
# some instant, from the sample's own k_v, P_s and areas), stroke-limited (a stroke_limited
# event after the settle time: the demand left the usable stroke and the set-point was shaped),
# and the percentiles over the samples that are neither.
# Usage: /usr/bin/python3 bench/robust_table.py SWEEP_DIR...
import csv, glob, json, sys
import numpy as np
from scipy.stats import spearmanr
def load(d):
    return [r for r in csv.DictReader(open(d + "/results.csv")) if r["status"] == "ok"]
def stroke_limited_s(d, case_id):
    # Time spent stroke-limited after the settle time, from the case's summary.json copy.
    j = json.load(open(glob.glob(f"{d}/cases/{case_id}.json")[0]))["summary"]
    settle = j.get("metrics_settle_s", 0.0)
    return sum(1 for e in j.get("events", []) if e.get("type") == "stroke_limited"
               and e.get("end_s", e.get("time_s", 0.0)) >= settle), j.get("stroke_limited", {}).get("total_s", 0.0)
for d in sys.argv[1:]:
    ok = load(d)
    e = np.array([float(r["max_tracking_error_m"]) for r in ok]) * 1000
    s = np.array([float(r["compensation_efficiency_rms"]) for r in ok])
    n = len(e)
    es = np.sort(e); ss = np.sort(s)
    # distribution-free 95 % CI for P95 (upper) and P5 (lower): binomial order statistics
    sd = np.sqrt(n * 0.95 * 0.05)
    lo, hi = int(np.floor(0.95 * n - 1.96 * sd)), int(np.ceil(0.95 * n + 1.96 * sd))
    lo5, hi5 = int(np.floor(0.05 * n - 1.96 * sd)), int(np.ceil(0.05 * n + 1.96 * sd))
    al = sum(float(r["fault_detected_events"] or 0) > 0 for r in ok)
    fm = np.array([float(r["flow_margin"]) for r in ok])
    es_ = sum(float(r["end_stop_events_after_settle"] or 0) > 0 for r in ok)
    print(d.split('/')[-1], f"n={n} alarms={al} err P5/P50/P95/max = {np.percentile(e,5):.1f} / {np.percentile(e,50):.1f} / {np.percentile(e,95):.1f} / {e.max():.1f} mm, P95 CI [{es[lo-1]:.1f}, {es[min(hi,n)-1]:.1f}]; "
          f"sig-eff P5/P50/P95/min = {np.percentile(s,5):.4f} / {np.percentile(s,50):.4f} / {np.percentile(s,95):.4f} / {s.min():.4f}, P5 CI [{ss[max(lo5,1)-1]:.4f}, {ss[hi5-1]:.4f}]; flow<0 {int((fm<0).sum())} (min {fm.min():+.3f}); endstop {es_}")
    keys = ["plant.k_v","plant.P_s_Pa","sensors.mru.delay_s"]
    nom = {"plant.k_v":7.3e-6,"plant.P_s_Pa":21e6,"sensors.mru.delay_s":0.02}
    print("  rho |dev|:", {k: round(spearmanr([abs(float(r[k])-nom[k]) for r in ok], e)[0],2) for k in keys})
    cap = fm < 0
    sl = np.array([stroke_limited_s(d, r["case_id"])[0] > 0 for r in ok])
    free = ~cap & ~sl
    print(f"  capacity-limited (flow margin < 0): {int(cap.sum())}; stroke-limited after settle: "
          f"{int(sl.sum())} ({int((sl & cap).sum())} of them also capacity-limited); neither: {int(free.sum())}")
    if free.sum():
        print(f"  neither: err P50/P95/max = {np.percentile(e[free],50):.1f} / {np.percentile(e[free],95):.1f} / {e[free].max():.1f} mm; "
              f"sig-eff P5/min = {np.percentile(s[free],5):.4f} / {s[free].min():.4f}")
    if cap.sum():
        print(f"  capacity-limited: err min/P50/max = {e[cap].min():.1f} / {np.percentile(e[cap],50):.1f} / {e[cap].max():.1f} mm, "
              f"valve saturated {min(float(r['valve_saturation_fraction']) for r, c in zip(ok, cap) if c):.3f}-"
              f"{max(float(r['valve_saturation_fraction']) for r, c in zip(ok, cap) if c):.3f} of the window")
    print("  rho (signed):", {k: round(spearmanr([float(r[k]) for r in ok], e)[0], 2)
                              for k in ["plant.payload_mass_kg", "plant.beta_Pa", "sensors.mru.delay_s"]})

#!/usr/bin/env python3
"""Graceful degradation on the 3 m sine set (docs/robustness.md, "Capacity-limited samples").

For each capacity-limited sample (flow margin < 0) of a sine Monte Carlo sweep, the error a pure
flow-saturated compensator would have from the sample's own shortfall, from its time series:
    de_sat/dt = |v_d| − v_avail while behind or saturated, e_sat >= 0                 (G2)
with v_d the heave rate (the demanded piston speed) and v_avail the loaded speed limit (F1)/(F2)
at the delivered force F_hydraulic_N, over the metrics window. Prints end-stop and relief
events and how many samples keep their max error within e_sat + the controller's own
allowance (OWN_ERROR_M, default the 2.5 m set's 50 mm worst-sample target).
Usage: capacity_shortfall.py SWEEP_DIR TIMESERIES_ROOT [OWN_ERROR_M]
  SWEEP_DIR: the sweep's output (results.csv, sweep.json);
  TIMESERIES_ROOT: a folder holding <case_id>/timeseries.csv for the limited samples (the same
  sweep with timeseries = true, or one `--case` run per sample into TIMESERIES_ROOT/..._<id>).
"""
import csv
import glob
import json
import math
import os
import sys

A_I, A_O, P_T = 0.01113, 0.0056, 0.0  # plant defaults (plugins/hydraulic/README.md)


def loaded_speed_limit(k_v, P_s, F_h, extending):
    rhs = A_I * P_s - A_O * P_T - F_h if extending else F_h + A_O * P_s - A_I * P_T
    return k_v * math.sqrt(max(rhs, 0.0) / (A_I ** 3 + A_O ** 3))


def shortfall_error_m(timeseries, k_v, P_s, settle_s):
    e = e_max = 0.0
    prev = None
    for row in csv.DictReader(open(timeseries)):
        t = float(row["time"])
        if prev is not None and t >= settle_s:
            v_d = float(row["v_h_m_per_s"])
            v_avail = loaded_speed_limit(k_v, P_s, float(row["F_hydraulic_N"]), v_d > 0.0)
            e = max(0.0, e + (abs(v_d) - v_avail) * (t - prev))
            e_max = max(e_max, e)
        prev = t
    return e_max


def main():
    d, ts_root = sys.argv[1], sys.argv[2]
    own_m = float(sys.argv[3]) if len(sys.argv) > 3 else 0.050
    params = {c["id"]: c["params"] for c in json.load(open(os.path.join(d, "sweep.json")))["cases"]}
    rows = [r for r in csv.DictReader(open(os.path.join(d, "results.csv"))) if r["status"] == "ok"]
    limited = [r for r in rows if float(r["flow_margin"]) < 0.0]
    stops = [r["case_id"] for r in rows if float(r["end_stop_events"] or 0) > 0]
    reliefs = [r["case_id"] for r in rows if float(r["relief_events_after_settle"] or 0) > 0]
    alarms = [r["case_id"] for r in rows if float(r["fault_detected_events"] or 0) > 0]
    print(f"{len(rows)} samples, {len(limited)} with flow margin < 0; end stop: {len(stops)} {stops}; "
          f"relief after the settle time: {len(reliefs)} {reliefs}; alarmed: {len(alarms)} {alarms}")
    within, ratios, worst = 0, [], []
    for r in limited:
        cid = r["case_id"]
        found = glob.glob(os.path.join(ts_root, "**", cid, "timeseries.csv"), recursive=True)
        if not found:
            print(f"  {cid}: no time series")
            continue
        p = params[cid]
        summary = json.load(open(os.path.join(d, "cases", cid + ".json")))["summary"]
        b = shortfall_error_m(found[0], float(p["plant.k_v"]), float(p["plant.P_s_Pa"]),
                              summary["metrics_settle_s"])
        e = float(r["max_tracking_error_m"])
        ok = e <= b + own_m and cid not in stops and cid not in reliefs and cid not in alarms
        within += ok
        ratios.append(e / b if b > 0 else float("inf"))
        worst.append((e - b, cid, e, b, float(r["flow_margin"])))
    print(f"  capacity-limited samples meeting the bound (no stop, no relief, no alarm, "
          f"max error <= e_sat + {own_m * 1e3:.0f} mm): {within} of {len(limited)}")
    for excess, cid, e, b, m in sorted(worst, reverse=True)[:6]:
        print(f"  {cid}: max error {e * 1e3:.1f} mm, e_sat {b * 1e3:.1f} mm, excess "
              f"{excess * 1e3:.1f} mm, margin {m:+.4f}")


if __name__ == "__main__":
    main()

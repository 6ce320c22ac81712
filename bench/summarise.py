#!/usr/bin/python3
"""Prints the bench/README.md result tables from the Google Benchmark CSVs of step_bench.cc and
motion_bench.cc (the *_median rows of runs with --benchmark_repetitions).

    /usr/bin/python3 bench/summarise.py bench/results/ci-2core/{step,run,motion}.csv
"""

import csv
import sys

MODELS = {"0": "1-DOF (paper_sine_dob_ancc)", "1": "crane, massless line (crane_sea_state4)",
          "2": "crane, 20-segment line (crane_sea_state4)"}
RUNS = {"0": "paper_sine_dob_ancc (120 s)", "1": "crane_sea_state4 (60 s)",
        "2": "crane_sea_state4, 20-segment line (60 s)"}


def rows(path):
    with open(path) as f:
        lines = f.readlines()
    start = next(i for i, line in enumerate(lines) if line.startswith("name,"))
    return list(csv.DictReader(lines[start:]))


def num(row, key):
    value = row.get(key, "")
    return float(value) if value not in ("", None) else float("nan")


def table(header, medians, wanted, cells):
    """A Markdown table: the header's cells, then cells(name, row) for each median row whose name
    wanted(name) accepts."""
    print("| " + " | ".join(header) + " |")
    print("|" + " --- |" * len(header))
    for name, r in medians.items():
        if wanted(name):
            print("| " + " | ".join(cells(name, r)) + " |")


def step_cells(name, r):
    model = name.split("model:")[1].split("/")[0]
    coupled = num(r, "coupled_us")
    return [MODELS[model], f"{num(r, 'bare_mjcf_us'):.2f}", f"{num(r, 'bare_us'):.2f}",
            f"{num(r, 'prescribed_us'):.2f}", "—" if coupled != coupled else f"{coupled:.2f}",
            f"{num(r, 'cosim_us'):.2f}", f"{num(r, 'record_us'):.2f}",
            f"{100 * num(r, 'pcs_overhead'):.0f} %", f"{num(r, 'cosim_over_bare'):.2f}",
            f"{num(r, 'record_x'):.0f}"]


def run_cells(name, r):
    run = name.split("scenario:")[1].split("/")[0]
    return [RUNS[run], f"{num(r, 'realtime_x'):.0f}×", f"{num(r, 'e2e_x'):.0f}×",
            f"{num(r, 'cpu_x'):.0f}×"]


def kinematics_cells(name, r):
    return [name.replace("_median", ""), f"{num(r, 'real_time'):.0f}", f"{num(r, 'cpu_time'):.0f}"]


def main():
    data = [r for path in sys.argv[1:] for r in rows(path)]
    medians = {r["name"]: r for r in data if r["name"].endswith("_median")}
    table(["model", "bare, as written µs", "bare µs", "prescribed µs", "coupled µs", "cosim µs",
           "record µs", "plugin+ctrl+sensors / bare", "cosim / bare", "record ×real time"],
          medians, lambda name: name.startswith("BM_StepCost/model:"), step_cells)
    print()
    table(["run (`ahcsim run`, CSV at 100 Hz, summary, plots)", "realtime_factor (loop, wall)",
           "whole command, wall", "whole command, CPU"],
          medians, lambda name: name.startswith("BM_Run/scenario:"), run_cells)
    print()
    table(["kinematics per step", "wall ns", "CPU ns"], medians,
          lambda name: name.startswith(("BM_VesselMotion", "BM_PayloadWaves")), kinematics_cells)


if __name__ == "__main__":
    main()

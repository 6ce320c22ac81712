#!/usr/bin/python3
"""Reference ODE solver side by side with ahcsim (bench/README.md).

The AHC-1DOF benchmark's 4-state ODE (docs/benchmark.md: x_p, v_p, P_i, P_o) solved by SciPy's LSODA
(scipy.integrate.solve_ivp, the ODEPACK solver with automatic stiff/non-stiff switching), sampled
at 100 Hz like ahcsim's CSV, for the two benchmark scenarios; then `ahcsim run` on the same
scenarios. For the spool sine also LSODA with the command sampled and held at 1 kHz, as
ahcsim's controller applies it. Prints and writes (CSV) the real-time factor of each and the RMS
difference between the two solutions relative to each signal's range (for the spool sine against
the 1 kHz-held LSODA solution, the input ahcsim integrates).

    /usr/bin/python3 bench/lsoda_reference.py [--machine ci-2core] [--repeats 5]

Needs Debian's python3-scipy (and python3-numpy). The parameters are restated here on purpose,
independent of the plugin (as tests/plugins/hydraulic/reference_rk4_test.cc does).
"""

import argparse
import csv
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np
import scipy
from scipy.integrate import solve_ivp

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# docs/benchmark.md §3 parameters.
M, A_I, A_O, L = 50000.0, 1.113e-2, 5.6e-3, 7.0
V_I0, V_O0, BETA, C_IP = 1.15e-2, 0.57e-3, 1.4e9, 2.5e-12
P_S, P_T, K_V = 21e6, 0.0, 7.3e-6
B1, F_C, F_S, V_S, V_EPS = 5000.0, 2000.0, 3000.0, 0.05, 1e-3
B2, D_R = 0.5 * 1025 * 16 * 1.2, 0.0


def sroot(x):
    return math.copysign(math.sqrt(abs(x)), x)


def make_rhs(spool, heave_v, heave_a):
    """(t, [x_p, v_p, P_i, P_o]) => derivative; docs/benchmark.md (B3)-(B8)."""

    def rhs(t, s):
        x, v, p_i, p_o = s
        xv = spool(t)
        if xv >= 0:
            q_i = K_V * xv * sroot(P_S - p_i)
            q_o = K_V * xv * sroot(p_o - P_T)
        else:
            q_i = K_V * xv * sroot(p_i - P_T)
            q_o = K_V * xv * sroot(P_S - p_o)
        v_i = V_I0 + A_I * (L / 2 + x)
        v_o = V_O0 + A_O * (L / 2 - x)
        leak = C_IP * (p_i - p_o)
        vl = heave_v(t) - v
        ff = (F_C + (F_S - F_C) * math.exp(-((v / V_S) ** 2))) * math.tanh(v / V_EPS)
        force = (A_I * p_i - A_O * p_o - B1 * v - ff + B2 * vl * abs(vl) + D_R * vl
                 + M * heave_a(t))
        return [v, force / M, BETA / v_i * (q_i - A_I * v - leak),
                BETA / v_o * (-q_o + A_O * v + leak)]

    return rhs


W_LOCKED = 2 * math.pi * 0.1
CASES = {
    # scenario: (duration, spool, heave velocity, heave acceleration)
    "bench_spool_sine": (
        10.0,
        lambda t: 0.1 * math.sin(2 * math.pi * 0.25 * t) if t < 8.0 else 0.0,
        lambda t: 0.0,
        lambda t: 0.0,
    ),
    "bench_locked_valve": (
        20.0,
        lambda t: 0.0,
        lambda t: W_LOCKED * math.sin(W_LOCKED * t),  # x_h = −cos(ωt)
        lambda t: W_LOCKED ** 2 * math.cos(W_LOCKED * t),
    ),
}


def solve_lsoda(name, rtol, atol):
    duration, spool, hv, ha = CASES[name]
    p_o0 = 0.3 * P_S
    y0 = [0.0, 0.0, A_O / A_I * p_o0, p_o0]
    t_eval = np.linspace(0.0, duration, int(round(duration * 100)) + 1)
    # The spool sine switches off at 8 s: split there so the solver does not step across it.
    breaks = [0.0, 8.0, duration] if name == "bench_spool_sine" else [0.0, duration]
    rhs = make_rhs(spool, hv, ha)
    start = time.perf_counter()
    pieces, nfev, y = [], 0, y0
    for i, (a, b) in enumerate(zip(breaks[:-1], breaks[1:])):
        # Samples in (a, b], and t = 0 in the first piece; b itself is a sample.
        sel = t_eval[((t_eval > a) | (i == 0)) & (t_eval <= b)]
        sol = solve_ivp(rhs, (a, b), y, method="LSODA", t_eval=sel, rtol=rtol, atol=atol)
        if not sol.success:
            sys.exit(f"LSODA failed on {name}: {sol.message}")
        nfev += sol.nfev
        y = sol.y[:, -1]
        pieces.append(sol.y)
    wall = time.perf_counter() - start
    return wall, np.hstack(pieces), nfev


def solve_lsoda_sampled(name, rtol, atol, rate_hz=1000.0):
    """The spool command sampled and held at the controller rate, as ahcsim's open-loop
    controller does (rate_hz = 1000): LSODA (scipy.integrate.ode) integrates from one sample to
    the next with the held command, continuing its own step history across the jumps."""
    from scipy.integrate import ode

    duration, spool, hv, ha = CASES[name]
    held = [0.0]
    rhs = make_rhs(lambda t: held[0], hv, ha)
    p_o0 = 0.3 * P_S
    solver = ode(rhs).set_integrator("lsoda", rtol=rtol, atol=atol, nsteps=100000)
    start = time.perf_counter()
    solver.set_initial_value([0.0, 0.0, A_O / A_I * p_o0, p_o0], 0.0)
    n = int(round(duration * rate_hz))
    samples = [solver.y.copy()]
    per_output = int(round(rate_hz / 100))
    for k in range(n):
        held[0] = spool(k / rate_hz)
        solver.integrate((k + 1) / rate_hz)
        if not solver.successful():
            sys.exit(f"LSODA (sampled) failed on {name}")
        if (k + 1) % per_output == 0:
            samples.append(solver.y.copy())
    wall = time.perf_counter() - start
    return wall, np.array(samples).T


def run_ahcsim(name, out_dir):
    binary = os.path.join(ROOT, "build", "bin", "ahcsim")
    scenario = os.path.join(ROOT, "scenarios", name + ".toml")
    start = time.perf_counter()
    subprocess.run([binary, "run", scenario, "-q", "-o", out_dir, "--set", "output.plots=false"],
                   check=True)
    wall = time.perf_counter() - start
    with open(os.path.join(out_dir, "summary.json")) as f:
        summary = json.load(f)
    with open(os.path.join(out_dir, "timeseries.csv")) as f:
        rows = list(csv.DictReader(f))
    cols = ["x_p_m", "v_p_m_per_s", "P_i_Pa", "P_o_Pa"]
    y = np.array([[float(r[c]) for r in rows] for c in cols])
    return wall, summary["realtime_factor"], y


def relative_rms(ref, other):
    n = min(ref.shape[1], other.shape[1])
    out = []
    for i in range(4):
        rng = ref[i, :n].max() - ref[i, :n].min()
        out.append(float(np.sqrt(np.mean((other[i, :n] - ref[i, :n]) ** 2)) / rng))
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--machine", default="ci-2core")
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--rtol", type=float, default=1e-8)
    args = parser.parse_args()
    # Absolute tolerances per state: 1 µm, 1 µm/s, 1 Pa, 1 Pa.
    atol = [1e-6, 1e-6, 1.0, 1.0]
    results = []
    for name, (duration, *_) in CASES.items():
        lsoda = [solve_lsoda(name, args.rtol, atol) for _ in range(args.repeats)]
        lsoda_wall = statistics.median(w for w, _, _ in lsoda)
        y_ref, nfev = lsoda[0][1], lsoda[0][2]
        with tempfile.TemporaryDirectory() as tmp:
            runs = [run_ahcsim(name, tmp) for _ in range(args.repeats)]
        ahc_wall = statistics.median(w for w, _, _ in runs)
        ahc_loop_x = statistics.median(x for _, x, _ in runs)
        diff = relative_rms(y_ref, runs[0][2])
        sampled_wall = math.nan
        if name == "bench_spool_sine":
            sampled = [solve_lsoda_sampled(name, args.rtol, atol) for _ in range(args.repeats)]
            sampled_wall = statistics.median(w for w, _ in sampled)
            diff = relative_rms(sampled[0][1], runs[0][2])  # the input ahcsim really applies
        results.append({
            "scenario": name, "duration_s": duration,
            "lsoda_wall_s": lsoda_wall, "lsoda_realtime_x": duration / lsoda_wall,
            "lsoda_rhs_evaluations": nfev,
            "lsoda_1khz_hold_realtime_x": duration / sampled_wall,
            "ahcsim_process_wall_s": ahc_wall, "ahcsim_process_realtime_x": duration / ahc_wall,
            "ahcsim_loop_realtime_x": ahc_loop_x,
            "rms_diff_x_p": diff[0], "rms_diff_P_i": diff[2], "rms_diff_P_o": diff[3],
        })
        r = results[-1]
        print(f"{name}: LSODA {r['lsoda_realtime_x']:.0f}x real time ({nfev} RHS calls), "
              f"with the 1 kHz held command {r['lsoda_1khz_hold_realtime_x']:.0f}x, "
              f"ahcsim loop {ahc_loop_x:.0f}x, whole process {r['ahcsim_process_realtime_x']:.0f}x; "
              f"RMS difference / range: x_p {diff[0]:.2e}, P_i {diff[2]:.2e}, P_o {diff[3]:.2e}")
    out_dir = os.path.join(ROOT, "bench", "results", args.machine)
    os.makedirs(out_dir, exist_ok=True)
    path = os.path.join(out_dir, "lsoda.csv")
    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(results[0].keys()))
        writer.writeheader()
        writer.writerows(results)
    print(f"SciPy {scipy.__version__}, NumPy {np.__version__}, Python "
          f"{sys.version.split()[0]}, {args.repeats} repeats (medians) -> {path}")


if __name__ == "__main__":
    main()

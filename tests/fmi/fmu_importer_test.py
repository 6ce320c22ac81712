#!/usr/bin/python3
"""Loads an ahcsim FMU the way an FMI 2.0 co-simulation master does (docs/fmi.md, issue 21).

The FMI declarations below are written from the FMI 2.0 standard's text with ctypes, without
ahcsim's src/fmi/fmi2_abi.h, so an ABI mismatch between the two cannot hide. The test exports
scenarios/crane_sine.toml cut to DURATION_S, runs the same scenario with `ahcsim run`, unzips the
FMU, parses modelDescription.xml, dlopens binaries/linux64/<modelIdentifier>.so and checks:
  - the exported symbols are exactly the FMI 2.0 co-simulation set, and every library the FMU
    loads belongs to a Debian package;
  - modelDescription.xml is well-formed with the FMI 2.0 structure;
  - the payload trajectory equals `ahcsim run`'s time series bit for bit (RAO-driven vessel) for
    communication steps of dt and of 10 ms;
  - driven through its vessel inputs by another instance's vessel outputs, the payload stays
    within stated tolerances of `ahcsim run` (dt and 10 ms steps);
  - the external MRU fed with the internal MRU's readings gives ahcsim run's trajectory (bit for
    bit at h = dt, within a band at 10 ms), and a heave bias shifts the payload down by it;
  - the heave set-point raises the payload by it, the winch payout speed lengthens the line by
    v·t, ahc_mode 0 locks the stroke and the payload follows the crane tip;
  - get/set FMU state and serialize/deserialize roll back exactly;
  - bad calls return fmi2Error with a logged message;
  - two instances stepping side by side give what one alone gives.
Usage: fmu_importer_test.py AHCSIM_BINARY (run from the repository root).
"""
import csv
import ctypes as C
import math
import os
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
import zipfile

DURATION_S = 2.0
SCENARIO = "scenarios/crane_sine.toml"
SETS = [f"run.duration_s={DURATION_S}"]

# FMI 2.0 status values (standard §2.1.3) and fmi2Type (§2.1.5).
OK, WARNING, DISCARD, ERROR, FATAL, PENDING = range(6)
MODEL_EXCHANGE, CO_SIMULATION = 0, 1
LAST_SUCCESSFUL_TIME, TERMINATED = 2, 3

COSIM_FUNCTIONS = {
    "fmi2GetTypesPlatform", "fmi2GetVersion", "fmi2SetDebugLogging", "fmi2Instantiate",
    "fmi2FreeInstance", "fmi2SetupExperiment", "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode", "fmi2Terminate", "fmi2Reset", "fmi2GetReal",
    "fmi2GetInteger", "fmi2GetBoolean", "fmi2GetString", "fmi2SetReal", "fmi2SetInteger",
    "fmi2SetBoolean", "fmi2SetString", "fmi2GetFMUstate", "fmi2SetFMUstate",
    "fmi2FreeFMUstate", "fmi2SerializedFMUstateSize", "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate", "fmi2GetDirectionalDerivative", "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives", "fmi2DoStep", "fmi2CancelStep", "fmi2GetStatus",
    "fmi2GetRealStatus", "fmi2GetIntegerStatus", "fmi2GetBooleanStatus", "fmi2GetStringStatus",
}

LOGGER = C.CFUNCTYPE(None, C.c_void_p, C.c_char_p, C.c_int, C.c_char_p, C.c_char_p)
ALLOCATE = C.CFUNCTYPE(C.c_void_p, C.c_size_t, C.c_size_t)
FREE = C.CFUNCTYPE(None, C.c_void_p)
STEP_FINISHED = C.CFUNCTYPE(None, C.c_void_p, C.c_int)


class CallbackFunctions(C.Structure):
    _fields_ = [("logger", LOGGER), ("allocateMemory", ALLOCATE), ("freeMemory", FREE),
                ("stepFinished", STEP_FINISHED), ("componentEnvironment", C.c_void_p)]


failures = []


def check(condition, what):
    if not condition:
        failures.append(what)
        print("FAIL:", what)


log = []  # (instance, status, category, message)


@LOGGER
def logger(env, instance, status, category, message):
    # The FMU passes printf text without arguments: "%%" is a literal "%".
    log.append((instance.decode(), status, category.decode(),
                message.decode().replace("%%", "%")))


_libc = C.CDLL(None)
_libc.calloc.restype = C.c_void_p
_libc.calloc.argtypes = [C.c_size_t, C.c_size_t]
_libc.free.argtypes = [C.c_void_p]
allocate = ALLOCATE(lambda n, size: _libc.calloc(n, size))
free = FREE(lambda p: _libc.free(p))
CALLBACKS = CallbackFunctions(logger, allocate, free, STEP_FINISHED(), None)


def declare(lib):
    comp, vr_p, st = C.c_void_p, C.POINTER(C.c_uint), C.c_size_t
    sig = {
        "fmi2GetTypesPlatform": (C.c_char_p, []),
        "fmi2GetVersion": (C.c_char_p, []),
        "fmi2SetDebugLogging": (C.c_int, [comp, C.c_int, st, C.POINTER(C.c_char_p)]),
        "fmi2Instantiate": (comp, [C.c_char_p, C.c_int, C.c_char_p, C.c_char_p,
                                   C.POINTER(CallbackFunctions), C.c_int, C.c_int]),
        "fmi2FreeInstance": (None, [comp]),
        "fmi2SetupExperiment": (C.c_int, [comp, C.c_int, C.c_double, C.c_double, C.c_int,
                                          C.c_double]),
        "fmi2EnterInitializationMode": (C.c_int, [comp]),
        "fmi2ExitInitializationMode": (C.c_int, [comp]),
        "fmi2Terminate": (C.c_int, [comp]),
        "fmi2Reset": (C.c_int, [comp]),
        "fmi2GetReal": (C.c_int, [comp, vr_p, st, C.POINTER(C.c_double)]),
        "fmi2GetInteger": (C.c_int, [comp, vr_p, st, C.POINTER(C.c_int)]),
        "fmi2GetBoolean": (C.c_int, [comp, vr_p, st, C.POINTER(C.c_int)]),
        "fmi2GetString": (C.c_int, [comp, vr_p, st, C.POINTER(C.c_char_p)]),
        "fmi2SetReal": (C.c_int, [comp, vr_p, st, C.POINTER(C.c_double)]),
        "fmi2SetInteger": (C.c_int, [comp, vr_p, st, C.POINTER(C.c_int)]),
        "fmi2SetBoolean": (C.c_int, [comp, vr_p, st, C.POINTER(C.c_int)]),
        "fmi2SetString": (C.c_int, [comp, vr_p, st, C.POINTER(C.c_char_p)]),
        "fmi2GetFMUstate": (C.c_int, [comp, C.POINTER(C.c_void_p)]),
        "fmi2SetFMUstate": (C.c_int, [comp, C.c_void_p]),
        "fmi2FreeFMUstate": (C.c_int, [comp, C.POINTER(C.c_void_p)]),
        "fmi2SerializedFMUstateSize": (C.c_int, [comp, C.c_void_p, C.POINTER(C.c_size_t)]),
        "fmi2SerializeFMUstate": (C.c_int, [comp, C.c_void_p, C.c_char_p, st]),
        "fmi2DeSerializeFMUstate": (C.c_int, [comp, C.c_char_p, st, C.POINTER(C.c_void_p)]),
        "fmi2GetDirectionalDerivative": (C.c_int, [comp, vr_p, st, vr_p, st,
                                                   C.POINTER(C.c_double),
                                                   C.POINTER(C.c_double)]),
        "fmi2SetRealInputDerivatives": (C.c_int, [comp, vr_p, st, C.POINTER(C.c_int),
                                                  C.POINTER(C.c_double)]),
        "fmi2GetRealOutputDerivatives": (C.c_int, [comp, vr_p, st, C.POINTER(C.c_int),
                                                   C.POINTER(C.c_double)]),
        "fmi2DoStep": (C.c_int, [comp, C.c_double, C.c_double, C.c_int]),
        "fmi2CancelStep": (C.c_int, [comp]),
        "fmi2GetStatus": (C.c_int, [comp, C.c_int, C.POINTER(C.c_int)]),
        "fmi2GetRealStatus": (C.c_int, [comp, C.c_int, C.POINTER(C.c_double)]),
        "fmi2GetIntegerStatus": (C.c_int, [comp, C.c_int, C.POINTER(C.c_int)]),
        "fmi2GetBooleanStatus": (C.c_int, [comp, C.c_int, C.POINTER(C.c_int)]),
        "fmi2GetStringStatus": (C.c_int, [comp, C.c_int, C.POINTER(C.c_char_p)]),
    }
    for name, (res, args) in sig.items():
        f = getattr(lib, name)
        f.restype, f.argtypes = res, args


def vrs(refs):
    return (C.c_uint * len(refs))(*refs)


class Slave:
    """One instance, driven in the standard's order (FMI 2.0 §4.2.4)."""

    def __init__(self, lib, md, name, params=None, booleans=None, integers=None,
                 stop=DURATION_S):
        self.lib, self.md = lib, md
        self.c = lib.fmi2Instantiate(name.encode(), CO_SIMULATION, md["guid"].encode(),
                                     md["resources_uri"].encode(), C.byref(CALLBACKS), 0, 0)
        assert self.c, f"fmi2Instantiate {name} failed: {log[-3:]}"
        assert lib.fmi2SetupExperiment(self.c, 0, 0.0, 0.0, 1, stop) == OK
        assert lib.fmi2EnterInitializationMode(self.c) == OK
        for vr, value in (params or {}).items():
            assert self.set_real([vr], [value]) == OK
        for vr, value in (booleans or {}).items():
            v = (C.c_int * 1)(value)
            assert lib.fmi2SetBoolean(self.c, vrs([vr]), 1, v) == OK
        for vr, value in (integers or {}).items():
            assert self.set_integer([vr], [value]) == OK
        assert lib.fmi2ExitInitializationMode(self.c) == OK
        self.t = 0.0

    def set_integer(self, refs, values):
        return self.lib.fmi2SetInteger(self.c, vrs(refs), len(refs),
                                       (C.c_int * len(values))(*values))

    def get_real(self, refs):
        out = (C.c_double * len(refs))()
        status = self.lib.fmi2GetReal(self.c, vrs(refs), len(refs), out)
        assert status == OK, f"fmi2GetReal {refs}: {status} {log[-1:]}"
        return list(out)

    def set_real(self, refs, values):
        return self.lib.fmi2SetReal(self.c, vrs(refs), len(refs),
                                    (C.c_double * len(values))(*values))

    def step(self, h):
        status = self.lib.fmi2DoStep(self.c, self.t, h, 1)
        assert status == OK, f"fmi2DoStep at {self.t}: {status} {log[-1:]}"
        self.t += h

    def free(self):
        self.lib.fmi2Terminate(self.c)
        self.lib.fmi2FreeInstance(self.c)


def parse_model_description(root_dir):
    tree = ET.parse(os.path.join(root_dir, "modelDescription.xml"))  # raises if ill-formed
    md = tree.getroot()
    check(md.tag == "fmiModelDescription" and md.get("fmiVersion") == "2.0",
          "root element fmiModelDescription with fmiVersion 2.0")
    for attr in ("modelName", "guid"):
        check(md.get(attr), f"fmiModelDescription has {attr}")
    check(md.find("ModelExchange") is None, "no ModelExchange element (co-simulation only)")
    cs = md.find("CoSimulation")
    check(cs is not None and cs.get("modelIdentifier"), "CoSimulation with modelIdentifier")
    flags = {k: cs.get(k) for k in ("canGetAndSetFMUstate", "canSerializeFMUstate",
                                     "canInterpolateInputs", "providesDirectionalDerivative",
                                     "maxOutputDerivativeOrder", "canRunAsynchronuously")}
    check(flags == {"canGetAndSetFMUstate": "true", "canSerializeFMUstate": "true",
                    "canInterpolateInputs": "false", "providesDirectionalDerivative": "false",
                    "maxOutputDerivativeOrder": "0", "canRunAsynchronuously": "false"},
          f"capability flags match what the library does: {flags}")
    # The element order of the schema's fmiModelDescription sequence.
    order = ["UnitDefinitions", "TypeDefinitions", "LogCategories", "DefaultExperiment",
             "VendorAnnotations", "ModelVariables", "ModelStructure"]
    seen = [e.tag for e in md if e.tag in order]
    check(seen == sorted(seen, key=order.index), f"child elements in schema order: {seen}")
    units = {u.get("name") for u in md.find("UnitDefinitions")}
    variables, refs = {}, set()
    svs = list(md.find("ModelVariables"))
    for i, sv in enumerate(svs, start=1):
        check(sv.tag == "ScalarVariable", "ModelVariables holds ScalarVariable only")
        name, vr = sv.get("name"), int(sv.get("valueReference"))
        typ = [e for e in sv if e.tag in ("Real", "Integer", "Boolean", "String", "Enumeration")]
        check(len(typ) == 1, f"{name}: exactly one type element")
        causality = sv.get("causality", "local")
        variability = sv.get("variability", "continuous")
        check(causality in ("parameter", "calculatedParameter", "input", "output", "local",
                            "independent"), f"{name}: causality {causality}")
        check(variability in ("constant", "fixed", "tunable", "discrete", "continuous"),
              f"{name}: variability {variability}")
        if causality in ("input", "parameter"):
            check(typ[0].get("start") is not None, f"{name}: {causality} has a start value")
        if causality == "parameter":
            check(variability in ("fixed", "tunable"), f"{name}: parameter fixed or tunable")
        unit = typ[0].get("unit")
        check(unit is None or unit in units, f"{name}: unit {unit} is defined")
        check((typ[0].tag, vr) not in refs, f"{name}: value reference {vr} unique per type")
        refs.add((typ[0].tag, vr))
        variables[name] = dict(vr=vr, type=typ[0].tag, causality=causality,
                               variability=variability, unit=unit, start=typ[0].get("start"),
                               index=i)
    outputs = [int(u.get("index")) for u in md.find("ModelStructure").find("Outputs")]
    expected = [v["index"] for v in variables.values() if v["causality"] == "output"]
    check(outputs == expected, "ModelStructure/Outputs lists every output by index")
    return dict(guid=md.get("guid"), model_identifier=cs.get("modelIdentifier"),
                variables=variables, step=float(md.find("DefaultExperiment").get("stepSize")))


def read_run_timeseries(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return [float(r["time"]) for r in rows], [float(r["payload_z_m"]) for r in rows]


MRU_CHANNELS = ("heave", "heave_rate", "heave_acceleration", "roll", "pitch", "roll_rate",
                "pitch_rate", "roll_acceleration", "pitch_acceleration")


def check_mru_inputs(lib, md, run_z, mru, n_steps, every):
    """External MRU: the internal MRU's own readings give ahcsim run's trajectory; a bias shifts
    the payload by minus the bias (the controller pays out line for a tip it sees higher)."""
    v = md["variables"]
    dt = md["step"]
    z_ref = v["payload.position.z"]["vr"]
    mru_in = [v[f"mru_in.{c}"]["vr"] for c in MRU_CHANNELS]
    mru_out = [v[f"mru_out.{c}"]["vr"] for c in MRU_CHANNELS]
    check(all(v[f"mru_in.{c}"]["causality"] == "input" for c in MRU_CHANNELS) and
          v["external_mru"]["variability"] == "fixed" and v["mru_in.heave"]["unit"] == "m",
          "mru_in.* are inputs with units, external_mru a fixed parameter")
    ext = {v["external_mru"]["vr"]: 1}
    e = Slave(lib, md, "mru_dt", booleans=ext)
    z = []
    for k in range(n_steps):
        assert e.set_real(mru_in, mru[k]) == OK
        z.append(e.get_real([z_ref])[0])
        e.step(dt)
    e.free()
    check(z == run_z[:n_steps], "external MRU = internal MRU, h = dt: payload z bit-identical "
          f"to ahcsim run (max diff {max(abs(a - b) for a, b in zip(z, run_z)):.3e} m)")
    # h = 10 ms over LONG_S: the internal run's MRU readings at the communication points.
    n_long = round(LONG_S / dt)
    internal = Slave(lib, md, "mru_internal", stop=LONG_S)
    rows = []
    for k in range(0, n_long, every):
        rows.append(internal.get_real([z_ref] + mru_out))
        internal.step(every * dt)
    internal.free()
    bias, bias_from = 0.05, round(0.5 / dt)

    def external(label, offset):
        e = Slave(lib, md, label, booleans=ext, stop=LONG_S)
        z = []
        for k, row in zip(range(0, n_long, every), rows):
            reading = list(row[1:])
            if k >= bias_from:
                reading[0] += offset
            assert e.set_real(mru_in, reading) == OK
            z.append(e.get_real([z_ref])[0])
            e.step(every * dt)
        e.free()
        return z

    same = external("mru_10ms", 0.0)
    worst = max(abs(a - r[0]) for a, r in zip(same, rows))
    print(f"external MRU = internal: max |z - z_internal| = {worst:.3e} m (h = 10 ms, {LONG_S} s)")
    # Held for 10 ms, the MRU reading lags the truth by up to |heave rate|·h = 1.9 cm at the end
    # of a step; the controller follows the lagging reference. Measured 8.8e-3 m over 6 s on
    # 2026-12-22; the band is five times that.
    check(worst < MRU_TOL_10MS_M, f"external MRU, h = 10 ms: {worst:.3e} m < {MRU_TOL_10MS_M} m")
    # A heave bias from t = 0.5 s on (a bias present at t = 0 becomes the controller's heave
    # origin): the payload settles `bias` lower.
    shift = external("mru_biased", bias)[-1] - same[-1]
    print(f"MRU heave bias {bias} m from 0.5 s: payload shift at {LONG_S} s = {shift:.5f} m")
    check(abs(shift + bias) < SHIFT_TOL * bias,
          f"a biased MRU shifts the payload by -{bias} m: {shift:.5f} m")


def check_setpoint_payout_mode(lib, md):
    """The heave set-point, the winch payout speed and ahc_mode, each against a baseline run of
    LONG_S at 10 ms communication steps."""
    v = md["variables"]
    dt = md["step"]
    vr = lambda name: v[name]["vr"]
    refs = [vr(n) for n in ("payload.position.z", "cylinder.stroke", "crane_tip.heave",
                            "line.length")]
    for name, causality, unit in (("heave_setpoint", "input", "m"),
                                  ("winch.payout_speed", "input", "m/s"),
                                  ("ahc_mode", "input", None)):
        check(v[name]["causality"] == causality and v[name]["unit"] == unit,
              f"{name}: {causality}, unit {unit}")
    check(v["ahc_mode"]["type"] == "Integer" and v["ahc_mode"]["start"] == "1" and
          v["ahc_mode"]["variability"] == "discrete",
          "ahc_mode is a discrete Integer starting at 1 (active)")
    every = round(0.01 / dt)
    points = round(LONG_S / dt) // every

    def trajectory(name, reals=None, at=None):
        s = Slave(lib, md, name, stop=LONG_S)
        if reals:
            assert s.set_real(list(reals), list(reals.values())) == OK
        rows = []
        for j in range(points):
            if at and j == at[0]:
                at[1](s)
            rows.append(s.get_real(refs))
            s.step(every * dt)
        rows.append(s.get_real(refs))
        s.free()
        return rows

    base = trajectory("base")
    # Set-point from t = 0: the payload rises by the offset once the controller has tracked it.
    # From the still start (docs/crane.md "Equilibrium start") the step rings: the rise
    # overshoots to 0.12 m at 1.7 s and swings about the offset with a 2.3 s period, ±11 mm at
    # 6 s, so one instant is no measure of the offset. The mean over the second half of the
    # run is (measured 0.1014 m, 2026-12-22), and the swing must decay: its peak-to-peak over
    # the last quarter is below that over the second quarter (measured 23 against 42 mm).
    offset = 0.1
    sp = trajectory("setpoint", reals={vr("heave_setpoint"): offset})
    rise = [a[0] - b[0] for a, b in zip(sp, base)]
    q = len(rise) // 4
    mean_rise = sum(rise[2 * q:]) / len(rise[2 * q:])
    swing = lambda part: max(part) - min(part)
    print(f"heave_setpoint {offset} m: payload rise over {LONG_S / 2}-{LONG_S} s = "
          f"{mean_rise:.5f} m (at {LONG_S} s {rise[-1]:.5f} m), swing "
          f"{swing(rise[q:2 * q]):.4f} -> {swing(rise[3 * q:]):.4f} m")
    check(abs(mean_rise - offset) < SHIFT_TOL * offset,
          f"set-point {offset} m raises the payload by it: {mean_rise:.5f} m")
    check(swing(rise[3 * q:]) < swing(rise[q:2 * q]),
          f"the set-point's swing decays: {swing(rise[q:2 * q]):.4f} -> {swing(rise[3 * q:]):.4f} m")
    # Payout: the line's unstretched length grows by v·t to rounding; the payload sinks by about
    # as much (measured 1.2013 m for 1.2 m; the rest is the line's stretch oscillation).
    speed = 0.2
    po = trajectory("payout", reals={vr("winch.payout_speed"): speed})
    grown = (po[-1][3] - po[0][3]) - (base[-1][3] - base[0][3])
    check(abs(grown - speed * LONG_S) < 1e-9,
          f"payout {speed} m/s for {LONG_S} s lengthens the line by v·t: {grown!r} m")
    sink = base[-1][0] - po[-1][0]
    print(f"payout {speed} m/s: line +{grown:.9f} m, payload sinks {sink:.5f} m")
    check(abs(sink - speed * LONG_S) < SHIFT_TOL * speed * LONG_S,
          f"the payload sinks by about v·t: {sink:.5f} m")
    # Locked from 2.5 s on (the tip at its crest, at rest: no locking shock): the stroke holds
    # and the payload follows the crane tip down; before the switch, the active run.
    j_lock = round(2.5 / (every * dt))
    n_log = []

    def lock(s):
        n_log.append(len(log))
        check(s.set_integer([vr("ahc_mode")], [2]) == ERROR and len(log) > n_log[0] and
              "ahc_mode" in log[-1][3], "ahc_mode 2 is refused with a logged message")
        assert s.set_integer([vr("ahc_mode")], [0]) == OK

    locked = trajectory("locked", at=(j_lock, lock))
    check(locked[:j_lock] == base[:j_lock], "before ahc_mode 0: the active run exactly")
    after = [r[1] for r in locked[j_lock:]]
    active = [r[1] for r in base[j_lock:]]
    tip = locked[-1][2] - locked[j_lock][2]
    follow = locked[-1][0] - locked[j_lock][0]
    print(f"ahc_mode 0 from 2.5 s: stroke range {max(after) - min(after):.4f} m (active "
          f"{max(active) - min(active):.4f} m), tip {tip:.4f} m, payload {follow:.4f} m")
    # The held stroke moves only by the oil's compression under the changing line load:
    # measured 0.078 m while the tip falls 4.76 m.
    check(max(after) - min(after) < LOCK_STROKE_TOL_M,
          f"locked: the stroke holds within {LOCK_STROKE_TOL_M} m")
    check(abs(follow - tip) < SHIFT_TOL * abs(tip),
          f"locked: the payload follows the tip ({follow:.4f} vs {tip:.4f} m)")


def main():
    ahcsim = os.path.abspath(sys.argv[1])
    tmp = tempfile.mkdtemp(prefix="ahcsim_fmu_test_")
    fmu = os.path.join(tmp, "crane.fmu")
    subprocess.run([ahcsim, "fmu", SCENARIO, "--set", *SETS, "-o", fmu, "-q"], check=True)
    # Bad input to the exporter: exit 2, one line naming the problem, nothing written.
    for args, needle in ((["-o", os.path.join(tmp, "9bad.fmu")], "C identifier"),
                         (["--set", "line.length_m=1", "-o", os.path.join(tmp, "x.fmu")],
                          "line.length_m")):
        r = subprocess.run([ahcsim, "fmu", SCENARIO, *args], capture_output=True, text=True)
        check(r.returncode == 2 and needle in r.stderr and len(r.stderr.splitlines()) == 1,
              f"ahcsim fmu {args}: exit 2 naming {needle} ({r.returncode}: {r.stderr})")
    check(sorted(os.listdir(tmp)) == ["crane.fmu"], f"nothing else written: {os.listdir(tmp)}")
    run_dir = os.path.join(tmp, "run")
    subprocess.run([ahcsim, "run", SCENARIO, "--set", *SETS, "output.rate_hz=1000",
                    "output.plots=false", "-o", run_dir, "-q"], check=True)
    run_t, run_z = read_run_timeseries(os.path.join(run_dir, "timeseries.csv"))

    unpacked = os.path.join(tmp, "unpacked")
    with zipfile.ZipFile(fmu) as z:
        names = z.namelist()
        z.extractall(unpacked)
    md = parse_model_description(unpacked)
    ident = md["model_identifier"]
    check(ident == "crane", f"model identifier from -o crane.fmu: {ident}")
    so = os.path.join(unpacked, "binaries", "linux64", ident + ".so")
    check(f"binaries/linux64/{ident}.so" in names, "library at binaries/linux64/<id>.so")
    check("resources/scenarios/crane_sine.toml" in names and
          "resources/models/crane_vessel.xml" in names and
          "resources/models/rao/heave_only.csv" in names,
          f"resources hold the scenario, its model and RAO file: {names}")
    check("documentation/runtime_dependencies.txt" in names, "documentation lists dependencies")

    # Exported symbols: exactly the FMI 2.0 co-simulation functions.
    nm = subprocess.run(["nm", "-D", "--defined-only", so], capture_output=True, text=True,
                        check=True).stdout.split("\n")
    symbols = {line.split()[-1] for line in nm if line.strip()}
    check(symbols == COSIM_FUNCTIONS,
          f"exported symbols: extra {sorted(symbols - COSIM_FUNCTIONS)}, "
          f"missing {sorted(COSIM_FUNCTIONS - symbols)}")
    # Every library the FMU loads (no LD_LIBRARY_PATH: CTest unsets it) is a Debian package's.
    ldd = subprocess.run(["ldd", so], capture_output=True, text=True, check=True).stdout
    check("not found" not in ldd, f"ldd resolves every library: {ldd}")
    paths = []
    for line in ldd.splitlines():
        parts = line.split("=>")[-1].split("(")[0].strip()
        if parts.startswith("/"):
            paths.append(os.path.realpath(parts))
    # dpkg knows a file by its package's path: /lib or /usr/lib on a merged-/usr system.
    candidates = paths + [p[4:] for p in paths if p.startswith("/usr/lib/")]
    dpkg = subprocess.run(["dpkg", "-S", *candidates], capture_output=True, text=True).stdout
    owned = {line.split(": ", 1)[1] for line in dpkg.splitlines() if ": " in line}
    unowned = [p for p in paths if p not in owned and p[4:] not in owned]
    check(paths and not unowned, f"every loaded library belongs to a Debian package: {unowned}")

    lib = C.CDLL(so)
    declare(lib)
    check(lib.fmi2GetVersion() == b"2.0", "fmi2GetVersion is 2.0")
    check(lib.fmi2GetTypesPlatform() == b"default", "fmi2GetTypesPlatform is default")
    md["resources_uri"] = "file://" + os.path.join(unpacked, "resources")
    v = md["variables"]
    dt = md["step"]
    vr = lambda name: v[name]["vr"]
    z_ref = vr("payload.position.z")
    check(v["payload.position.z"]["unit"] == "m" and v["line.tension"]["unit"] == "N",
          "outputs carry SI units")
    check(v["controller.dob_ancc.k11"]["variability"] == "tunable" and
          v["plant.payload_mass_kg"]["variability"] == "fixed" and
          v["plant.beta_Pa"]["variability"] == "fixed", "gains tunable, mass and beta fixed")
    n_steps = round(DURATION_S / dt)
    # ahcsim run writes a row per step and one for the final time.
    check(len(run_z) == n_steps + 1, f"ahcsim run wrote {len(run_z)} rows, expected {n_steps + 1}")

    # 1. RAO-driven vessel: bit-identical with ahcsim run, h = dt and h = 10 ms.
    a = Slave(lib, md, "rao_dt")
    vessel_names = [f"vessel_out.{q}.{d}" for q in ("position", "velocity", "acceleration")
                    for d in ("surge", "sway", "heave", "roll", "pitch", "yaw")]
    vessel_out = [vr(n) for n in vessel_names]
    mru_names = [f"mru_out.{c}" for c in MRU_CHANNELS]
    mru_out = [vr(n) for n in mru_names]
    z_dt, vessel, mru = [], [], []
    for k in range(n_steps):
        out = a.get_real([z_ref] + vessel_out + mru_out)
        z_dt.append(out[0])
        vessel.append(out[1:19])
        mru.append(out[19:])
        a.step(dt)
    a.free()
    mismatch = [k for k in range(n_steps) if z_dt[k] != run_z[k]]
    check(not mismatch, f"h = dt: payload z bit-identical to ahcsim run ({len(mismatch)} differ)")
    every = round(0.01 / dt)
    b = Slave(lib, md, "rao_10ms")
    z_10 = []
    for k in range(0, n_steps, every):
        z_10.append(b.get_real([z_ref])[0])
        b.step(every * dt)
    b.free()
    check(z_10 == run_z[:n_steps:every], "h = 10 ms: payload z bit-identical to ahcsim run")

    # 2. External vessel inputs, fed with instance a's vessel outputs at each communication point.
    vessel_in = [vr(n.replace("vessel_out", "vessel_in")) for n in vessel_names]
    ext = {vr("external_vessel_motion"): 1}
    worst = {}
    for label, h_steps in (("dt", 1), ("10ms", every)):
        e = Slave(lib, md, "external_" + label, booleans=ext)
        errs = []
        for k in range(0, n_steps, h_steps):
            assert e.set_real(vessel_in, vessel[k]) == OK
            errs.append(abs(e.get_real([z_ref])[0] - run_z[k]))
            e.step(h_steps * dt)
        e.free()
        worst[label] = max(errs)
    print(f"external vessel inputs: max |z - z_run| = {worst['dt']:.3e} m (h = dt), "
          f"{worst['10ms']:.3e} m (h = 10 ms)")
    # Held inputs with constant acceleration: over h the vessel pose errs by about jerk·h³/6 and
    # its velocity by jerk·h²/2 (jerk = A·ω³ = 0.74 m/s³ here: 1.2e-7 m, 3.7e-5 m/s at 10 ms);
    # at h = dt the step's velocity change uses a(t) instead of the mean over the step. The
    # controller integrates the MRU rate error (signed for half a wave period), which makes the
    # payload error grow with h²: measured 1.1e-6 m (dt) and 6.0e-4 m (10 ms) on 2026-12-21 on the
    # rigid crane; on the flexible crane (crane_sine's default since issue 16) 6.0e-6 m (dt) and
    # 5.9e-4 m (10 ms): the boom's lightly damped bending mode (2.3 Hz, 1 % damping) rings on
    # the per-step acceleration error that the rigid crane's servo-held boom did not feel. The
    # bands are five times the flexible values.
    check(worst["dt"] < EXT_TOL_DT_M, f"external, h = dt: {worst['dt']} m < {EXT_TOL_DT_M} m")
    check(worst["10ms"] < EXT_TOL_10MS_M,
          f"external, h = 10 ms: {worst['10ms']} m < {EXT_TOL_10MS_M} m")

    check_mru_inputs(lib, md, run_z, mru, n_steps, every)
    check_setpoint_payout_mode(lib, md)

    # 3. Get/set state and serialize/deserialize roll back exactly.
    s = Slave(lib, md, "rollback")
    half = n_steps // 2
    for _ in range(half):
        s.step(dt)
    state = C.c_void_p()
    check(lib.fmi2GetFMUstate(s.c, C.byref(state)) == OK, "fmi2GetFMUstate")
    size = C.c_size_t()
    check(lib.fmi2SerializedFMUstateSize(s.c, state, C.byref(size)) == OK, "state size")
    buf = C.create_string_buffer(size.value)
    check(lib.fmi2SerializeFMUstate(s.c, state, buf, size) == OK, "fmi2SerializeFMUstate")
    watched = [z_ref, vr("cylinder.P_i"), vr("line.tension")]

    def record(slave, steps=200):
        """The watched reals at each of `steps` steps of `slave`."""
        out = []
        for _ in range(steps):
            out.append(slave.get_real(watched))
            slave.step(dt)
        return out

    first = record(s)
    check(lib.fmi2SetFMUstate(s.c, state) == OK, "fmi2SetFMUstate")
    s.t = half * dt
    again = record(s)
    check(first == again, "fmi2SetFMUstate rolls back exactly")
    check([f[0] for f in first] == run_z[half:half + 200], "rolled-back run matches ahcsim run")
    restored = C.c_void_p()
    fresh = Slave(lib, md, "deserialized")
    check(lib.fmi2DeSerializeFMUstate(fresh.c, buf, size, C.byref(restored)) == OK,
          "fmi2DeSerializeFMUstate")
    check(lib.fmi2SetFMUstate(fresh.c, restored) == OK, "set a deserialized state")
    fresh.t = half * dt
    from_bytes = record(fresh)
    check(first == from_bytes, "a serialized state continues exactly in another instance")
    t_last = C.c_double()
    check(lib.fmi2GetRealStatus(fresh.c, LAST_SUCCESSFUL_TIME, C.byref(t_last)) == OK and
          abs(t_last.value - (half + 200) * dt) < 1e-9, "fmi2LastSuccessfulTime")
    lib.fmi2FreeFMUstate(s.c, C.byref(state))
    lib.fmi2FreeFMUstate(fresh.c, C.byref(restored))
    check(not state.value and not restored.value, "fmi2FreeFMUstate clears the pointer")
    s.free()
    fresh.free()

    # 4. Bad calls: fmi2Error and a logged message, never a crash.
    def expect_error(status, what):
        n = len(log)
        check(status == ERROR, f"{what}: fmi2Error (got {status})")
        check(len(log) > 0 and log[-1][1] == ERROR and log[-1][3], f"{what}: logged message")
        return log[-1][3] if log else ""

    c = lib.fmi2Instantiate(b"bad", CO_SIMULATION, md["guid"].encode(),
                            md["resources_uri"].encode(), C.byref(CALLBACKS), 0, 0)
    expect_error(lib.fmi2DoStep(c, 0.0, dt, 1), "fmi2DoStep before initialization")
    expect_error(lib.fmi2ExitInitializationMode(c), "fmi2ExitInitializationMode first")
    lib.fmi2EnterInitializationMode(c)
    lib.fmi2ExitInitializationMode(c)
    nan = (C.c_double * 1)(math.nan)
    expect_error(lib.fmi2SetReal(c, vrs([vessel_in[2]]), 1, nan), "NaN input")
    out = (C.c_double * 1)()
    msg = expect_error(lib.fmi2GetReal(c, vrs([987654]), 1, out), "unknown value reference")
    check("987654" in msg, "the message names the value reference")
    expect_error(lib.fmi2SetReal(c, vrs([z_ref]), 1, (C.c_double * 1)(1.0)), "set an output")
    expect_error(lib.fmi2SetReal(c, vrs([vr("plant.payload_mass_kg")]), 1,
                                 (C.c_double * 1)(1e4)), "fixed parameter in step mode")
    msg = expect_error(lib.fmi2DoStep(c, 0.0, 1.5 * dt, 1), "step not a multiple of dt")
    check("multiple" in msg, "the message says why")
    expect_error(lib.fmi2DoStep(c, 0.5, dt, 1), "wrong communication point")
    expect_error(lib.fmi2SetRealInputDerivatives(c, vrs([vessel_in[2]]), 1,
                                                 (C.c_int * 1)(1), (C.c_double * 1)(0.0)),
                 "input derivatives (canInterpolateInputs false)")
    expect_error(lib.fmi2GetDirectionalDerivative(c, vrs([z_ref]), 1, vrs([vessel_in[2]]), 1,
                                                  (C.c_double * 1)(1.0), out),
                 "directional derivative")
    expect_error(lib.fmi2CancelStep(c), "fmi2CancelStep")
    check(lib.fmi2DoStep(c, 0.0, dt, 1) == OK, "a good step still works after refusals")
    check(lib.fmi2GetString(c, vrs([]), 0, (C.c_char_p * 1)()) == OK, "empty fmi2GetString")
    # Bad parameter value before initialization: refused with the key's range.
    check(lib.fmi2Reset(c) == OK, "fmi2Reset")
    msg = expect_error(lib.fmi2SetReal(c, vrs([vr("line.length_m")]), 1,
                                       (C.c_double * 1)(1.0)), "line.length_m out of range")
    check("line.length_m" in msg, "the message names the key")
    lib.fmi2FreeInstance(c)
    bad_guid = lib.fmi2Instantiate(b"guid", CO_SIMULATION, b"{wrong}",
                                   md["resources_uri"].encode(), C.byref(CALLBACKS), 0, 0)
    check(not bad_guid and "fmuGUID" in log[-1][3], "a wrong GUID is refused and logged")

    # 5. Two instances side by side equal one alone (a tunable gain differs in the second).
    gain = vr("controller.dob_ancc.k11")
    p = Slave(lib, md, "side_a")
    q = Slave(lib, md, "side_b", params={gain: 3.0})
    zp, zq = [], []
    for _ in range(500):
        zp.append(p.get_real([z_ref, vr("cylinder.stroke")]))
        zq.append(q.get_real([z_ref, vr("cylinder.stroke")]))
        p.step(dt)
        q.step(dt)
    p.free()
    q.free()
    alone = Slave(lib, md, "alone_b", params={gain: 3.0})
    za = []
    for _ in range(500):
        za.append(alone.get_real([z_ref, vr("cylinder.stroke")]))
        alone.step(dt)
    alone.free()
    check([x[0] for x in zp] == run_z[:500], "instance a beside b equals ahcsim run")
    check(zq == za, "instance b beside a equals b alone")
    check(zq != zp, "the two instances really differ (k11 = 3 vs 2)")
    # A tunable gain changed while stepping takes effect and keeps the state.
    t1 = Slave(lib, md, "tuned")
    for _ in range(100):
        t1.step(dt)
    before = t1.get_real([z_ref])
    check(t1.set_real([gain], [3.0]) == OK, "set a tunable gain in step mode")
    check(t1.get_real([z_ref]) == before, "retuning keeps the state at the communication point")
    t1.free()

    print(f"{len(failures)} failures; {len(log)} log messages")
    if not failures:
        shutil.rmtree(tmp)
    return 1 if failures else 0


LONG_S = 6.0  # the set-point, payout, lock and MRU-bias checks: long enough to settle
MRU_TOL_10MS_M = 0.044
SHIFT_TOL = 0.03  # of the expected shift; the measured departures are 0.1 % to 0.4 %
LOCK_STROKE_TOL_M = 0.2  # measured 0.138 m on the flexible crane (0.077 rigid): the locked oil column
# yields under the boom's ringing; 4.84 m when active
EXT_TOL_DT_M = 3e-5  # flexible crane: the boom bending mode rings on the per-step acceleration error
EXT_TOL_10MS_M = 3e-3

if __name__ == "__main__":
    sys.exit(main())

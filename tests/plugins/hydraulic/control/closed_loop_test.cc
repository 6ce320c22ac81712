// Closed-loop tests of the DOB-ANCC and PID controllers on an independent model of the AHC-1DOF
// benchmark (docs/benchmark.md, eqs. (B1)–(B8)), integrated here with fixed-step RK4.
// The plant below shares no code with the plugin's plant; the controllers see only
// Measurements built (ideally) from its state.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <memory>
#include <numbers>
#include <vector>

#include "io/splitmix64.h"
#include "plugins/hydraulic/control/dob_ancc.h"
#include "plugins/hydraulic/control/pid.h"
#include "tests/plugins/hydraulic/reference_plant.h"

namespace ahcsim {
namespace {

using Plant = reference::BenchmarkPlant;

// Vessel heave as a sum of sines (analytic rate and acceleration, as an ideal MRU reports).
struct HeaveSample {
  double x_m, v_m_per_s, a_m_per_s2;
};
struct Heave {
  struct Component {
    double amplitude_m, omega_rad_per_s, phase_rad;
  };
  std::vector<Component> components;
  HeaveSample operator()(double t) const {
    HeaveSample h{0.0, 0.0, 0.0};
    for (const auto& c : components) {
      const double sin_wt = std::sin(c.omega_rad_per_s * t + c.phase_rad);
      const double cos_wt = std::cos(c.omega_rad_per_s * t + c.phase_rad);
      h.x_m += c.amplitude_m * sin_wt;
      h.v_m_per_s += c.amplitude_m * c.omega_rad_per_s * cos_wt;
      h.a_m_per_s2 -= c.amplitude_m * c.omega_rad_per_s * c.omega_rad_per_s * sin_wt;
    }
    return h;
  }
};

// The paper's case: x_h = A sin(2π f t), 3 m at 0.1 Hz by default.
Heave Sine(double amplitude_m = 3.0, double frequency_hz = 0.1) {
  return Heave{{{amplitude_m, 2.0 * std::numbers::pi * frequency_hz, 0.0}}};
}

// splitmix64: a fixed, portable pseudo-random sequence for the irregular sea's phases.
double UnitFromSplitmix(std::uint64_t& x) {
  const std::uint64_t z = SplitMix64(x);
  x += 0x9e3779b97f4a7c15ULL;  // splitmix64's sequence: the state advances by its increment
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

// An irregular heave for the level-4 sea of the study: ITTC two-parameter spectrum
// S(ω) = 173 Hs² / (T1⁴ ω⁵) exp(-691 / (T1⁴ ω⁴)), Hs = 2.5 m, T1 = 8.8 s, 60 bands on
// 0.25..2 rad/s, one jittered frequency per band, amplitude √(2 S Δω), seeded random phases.
Heave Irregular(std::uint64_t seed = 1) {
  constexpr double kHs = 2.5, kT1 = 8.8, kW0 = 0.25, kW1 = 2.0;
  constexpr int kBands = 60;
  const double dw = (kW1 - kW0) / kBands;
  const double t1_4 = std::pow(kT1, 4);
  Heave h;
  for (int i = 0; i < kBands; ++i) {
    const double w = kW0 + (i + UnitFromSplitmix(seed)) * dw;
    const double phase = 2.0 * std::numbers::pi * UnitFromSplitmix(seed);
    const double S =
        173.0 * kHs * kHs / (t1_4 * std::pow(w, 5)) * std::exp(-691.0 / (t1_4 * std::pow(w, 4)));
    h.components.push_back({std::sqrt(2.0 * S * dw), w, phase});
  }
  return h;
}

using State = reference::PlantState;

State Rk4(const Plant& p, const Heave& h, double t, const State& s, double x_v, double dt) {
  return reference::Rk4Step(s, t, dt, [&](double t_s, const State& at) {
    const HeaveSample hs = h(t_s);
    return reference::PlantDerivative(p, at, x_v, {hs.v_m_per_s, hs.a_m_per_s2});
  });
}

Measurements Measure(const Heave& h, double t, const State& s) {
  const HeaveSample hs = h(t);
  Measurements y;
  y.time_s = t;
  y.heave_m = hs.x_m;
  y.heave_rate_m_per_s = hs.v_m_per_s;
  y.heave_accel_m_per_s2 = hs.a_m_per_s2;
  y.stroke_m = s[0];
  y.stroke_rate_m_per_s = s[1];
  y.P_i_Pa = s[2];
  y.P_o_Pa = s[3];
  return y;
}

struct RunResult {
  double max_error_m = 0.0;  // max |x_p - x_d| after settle
  double rms_error_m = 0.0;
  double efficiency = 0.0;  // 1 - p2p(x_h - x_p) / p2p(x_h) after settle
  double min_pressure_Pa = 1e300, max_pressure_Pa = -1e300;  // after settle
  std::vector<double> diagnostics_end;                       // controller diagnostics at the end
  // Controller diagnostics after settle: mean, min and max.
  std::vector<double> diagnostics_mean, diagnostics_min, diagnostics_max;
  bool finite = true;
};

struct RunOptions {
  double duration_s = 120.0;
  double settle_s = 20.0;
  double controller_dt_s = 1e-3;
  // Plant RK4 steps per controller period: 10 (0.1 ms). Results agree to 4 digits for 5..40.
  int substeps = 10;
  // docs/benchmark.md §4: payload at rest in the world at t = 0, i.e. ẋ_p(0) = ẋ_h(0). false:
  // cylinder at rest.
  bool payload_at_rest = true;
  // Called at each controller sample with (t, measurements, command, diagnostics).
  std::function<void(double, const Measurements&, double, std::span<const double>)> observe;
};

RunResult Simulate(const Plant& p, const Heave& h, const Controller& ctrl,
                   const RunOptions& o = {}) {
  State s{0.0, o.payload_at_rest ? h(0.0).v_m_per_s : 0.0, 0.0, 0.3 * p.P_s_Pa};
  s[2] = p.A_o_m2 / p.A_i_m2 * s[3];
  std::vector<double> state(static_cast<std::size_t>(ctrl.state_size()));
  std::vector<double> diag(ctrl.DiagnosticNames().size());
  const double x_p0 = s[0], x_h0 = h(0.0).x_m;
  ctrl.Reset(Measure(h, 0.0, s), state);

  RunResult r;
  r.diagnostics_mean.assign(diag.size(), 0.0);
  r.diagnostics_min.assign(diag.size(), 1e300);
  r.diagnostics_max.assign(diag.size(), -1e300);
  double xl_min = 1e300, xl_max = -1e300, xh_min = 1e300, xh_max = -1e300, sum_e2 = 0.0;
  long n = 0;
  const long steps = std::lround(o.duration_s / o.controller_dt_s);
  const double dt = o.controller_dt_s / o.substeps;
  for (long k = 0; k < steps; ++k) {
    const double t = static_cast<double>(k) * o.controller_dt_s;
    const Measurements y = Measure(h, t, s);
    const double x_v = ctrl.Command(y, state, o.controller_dt_s);
    ctrl.Diagnostics(state, diag);
    if (o.observe) o.observe(t, y, x_v, diag);
    if (t >= o.settle_s) {
      const double x_h = y.heave_m;  // ideal MRU: the true heave
      const double e = s[0] - (x_p0 + x_h - x_h0);
      r.max_error_m = std::max(r.max_error_m, std::abs(e));
      sum_e2 += e * e;
      ++n;
      const double x_l = x_h - s[0];
      xl_min = std::min(xl_min, x_l);
      xl_max = std::max(xl_max, x_l);
      xh_min = std::min(xh_min, x_h);
      xh_max = std::max(xh_max, x_h);
      for (std::size_t i = 0; i < diag.size(); ++i) {
        r.diagnostics_mean[i] += diag[i];
        r.diagnostics_min[i] = std::min(r.diagnostics_min[i], diag[i]);
        r.diagnostics_max[i] = std::max(r.diagnostics_max[i], diag[i]);
      }
      r.min_pressure_Pa = std::min({r.min_pressure_Pa, s[2], s[3]});
      r.max_pressure_Pa = std::max({r.max_pressure_Pa, s[2], s[3]});
    }
    for (int j = 0; j < o.substeps; ++j) s = Rk4(p, h, t + j * dt, s, x_v, dt);
    if (!std::all_of(s.begin(), s.end(), [](double v) { return std::isfinite(v); })) {
      r.finite = false;
      return r;
    }
  }
  r.rms_error_m = n > 0 ? std::sqrt(sum_e2 / static_cast<double>(n)) : 0.0;
  for (double& m : r.diagnostics_mean) m /= static_cast<double>(std::max(n, 1L));
  r.efficiency = 1.0 - (xl_max - xl_min) / (xh_max - xh_min);
  ctrl.Diagnostics(state, diag);
  r.diagnostics_end = diag;
  return r;
}

void Print(const char* label, const RunResult& r) {
  std::printf("[%s] max|e| = %.4f m, rms e = %.4f m, efficiency = %.4f, P in [%.3g, %.3g] Pa\n",
              label, r.max_error_m, r.rms_error_m, r.efficiency, r.min_pressure_Pa,
              r.max_pressure_Pa);
}

TEST(ClosedLoop, DobAnccMeetsPaperTargetsOnSine) {
  const auto ctrl = MakeDobAncc({});
  const RunResult r = Simulate(Plant{}, Sine(), *ctrl);
  Print("DOB-ANCC sine", r);
  ASSERT_TRUE(r.finite);
  EXPECT_LE(r.max_error_m, 0.035);
  EXPECT_GE(r.efficiency, 0.95);
  EXPECT_GT(r.min_pressure_Pa, 0.0);
  EXPECT_LT(r.max_pressure_Pa, Plant{}.P_s_Pa);
}

// The controller must also meet the target at the slowest supported rate.
TEST(ClosedLoop, DobAnccAt100HzMeetsPaperTargetsOnSine) {
  const auto ctrl = MakeDobAncc({});
  RunOptions o;
  o.controller_dt_s = 0.01;
  o.substeps = 100;
  const RunResult r = Simulate(Plant{}, Sine(), *ctrl, o);
  Print("DOB-ANCC sine 100 Hz", r);
  ASSERT_TRUE(r.finite);
  EXPECT_LE(r.max_error_m, 0.035);
  EXPECT_GE(r.efficiency, 0.95);
}

TEST(ClosedLoop, PidErrorIsAtLeastTwiceDobAncc) {
  const RunResult dob = Simulate(Plant{}, Sine(), *MakeDobAncc({}));
  const RunResult pid = Simulate(Plant{}, Sine(), *MakePid({}));
  Print("PID sine", pid);
  ASSERT_TRUE(pid.finite);
  EXPECT_GE(pid.max_error_m, 2.0 * dob.max_error_m);
  // Both anti-windup schemes agree when the output stays inside ±10 V after the settle time.
  PidConfig back_calculation;
  back_calculation.anti_windup = "back_calculation";
  const RunResult pid_bc = Simulate(Plant{}, Sine(), *MakePid(back_calculation));
  Print("PID sine, back-calculation", pid_bc);
  EXPECT_NEAR(pid_bc.max_error_m, pid.max_error_m, 0.01);
}

// ---- Adaptation (eqs. 15-16 corrected) --------------------------------------------------------

// With the study's gains (η1 = 4e9) the adaptation is fast (time constant m/(√η1·|ẋ_p|) ≈ 0.4 s
// at 2 m/s), so b̂1 swings within each wave cycle. We compare its mean over the 10 wave periods
// after settle.
double B1Mean(const RunResult& r) {
  return r.diagnostics_mean[0];
}
double B2Mean(const RunResult& r) {
  return r.diagnostics_mean[1];
}

TEST(Adaptation, B1EstimateMovesTowardTruthFromBothSides) {
  const Plant plant;  // b1 = 5000 N·s/m
  for (double b1_initial : {0.0, 20000.0}) {
    DobAnccConfig c;
    c.b1_initial_N_s_per_m = b1_initial;
    const RunResult r = Simulate(plant, Sine(), *MakeDobAncc(c));
    std::printf("[adaptation] b1: %.0f -> mean %.0f, range [%.0f, %.0f] (true %.0f)\n", b1_initial,
                B1Mean(r), r.diagnostics_min[0], r.diagnostics_max[0], plant.b1_N_s_per_m);
    EXPECT_LT(std::abs(B1Mean(r) - plant.b1_N_s_per_m),
              0.6 * std::abs(b1_initial - plant.b1_N_s_per_m));
  }
}

// Without the observer, the gradient law is the only force estimator, and it must settle where
// ⟨x2·z2⟩ = 0. For v = V cos ωt the viscous part of the true force is b1·v, and the Coulomb part
// F_c·sign(v) projects onto v as 4 F_c / (π V) (the Stribeck bump adds < 1 N·s/m). So the
// estimate should settle near b1 + 4 F_c / (π V) = 5000 + 1351 N·s/m from either side.
TEST(Adaptation, B1WithoutObserverSettlesAtViscousPlusCoulombEquivalent) {
  const Plant plant;
  const double V = 3.0 * 2.0 * std::numbers::pi * 0.1;
  const double expected = plant.b1_N_s_per_m + 4.0 * plant.F_c_N / (std::numbers::pi * V);
  for (double b1_initial : {0.0, 20000.0}) {
    DobAnccConfig c;
    c.observer_enabled = false;
    c.b1_initial_N_s_per_m = b1_initial;
    const RunResult r = Simulate(plant, Sine(), *MakeDobAncc(c));
    std::printf("[adaptation, no observer] b1: %.0f -> mean %.0f (expected %.0f)\n", b1_initial,
                B1Mean(r), expected);
    EXPECT_NEAR(B1Mean(r), expected, 0.05 * expected);
  }
}

// The drag regressor is g1 = v_l|v_l| with v_l = ẋ_h - ẋ_p = -(ẋ_p - ẋ_d): a function of the
// tracking error itself, zero when tracking is good. With the payload at rest at t = 0 nothing
// excites it and b̂2 stays where it starts; only a start transient (the cylinder at rest while
// the vessel moves at 1.9 m/s) moves it. So these runs start with the cylinder at rest.
TEST(Adaptation, B2EstimateMovesTowardTruthFromBothSides) {
  RunOptions o;
  o.payload_at_rest = false;
  struct Case {
    double initial_kg_per_m, true_kg_per_m;
  };
  for (const Case& k : {Case{49200.0, 9840.0}, Case{0.0, 29520.0}}) {
    Plant plant;
    plant.b2_kg_per_m = k.true_kg_per_m;
    DobAnccConfig c;
    c.b2_initial_kg_per_m = k.initial_kg_per_m;
    const RunResult r = Simulate(plant, Sine(), *MakeDobAncc(c), o);
    std::printf("[adaptation] b2: %.0f -> %.0f (true %.0f); max|e| %.4f m\n", k.initial_kg_per_m,
                B2Mean(r), k.true_kg_per_m, r.max_error_m);
    EXPECT_LT(std::abs(B2Mean(r) - k.true_kg_per_m),
              std::abs(k.initial_kg_per_m - k.true_kg_per_m));
    EXPECT_LE(r.max_error_m, 0.035);
  }
}

// ...but b2 is not identifiable: with a payload in air (b2 = 0) the same transient drives b̂2
// up from 0, away from the truth. This pins down the limitation stated in docs/dob-ancc.md.
TEST(Adaptation, B2IsNotIdentifiable) {
  Plant plant;
  plant.b2_kg_per_m = 0.0;
  DobAnccConfig c;
  c.b2_initial_kg_per_m = 0.0;
  RunOptions o;
  o.payload_at_rest = false;
  const RunResult r = Simulate(plant, Sine(), *MakeDobAncc(c), o);
  std::printf("[adaptation] b2: 0 -> %.0f with true b2 = 0\n", B2Mean(r));
  EXPECT_GT(B2Mean(r), 500.0);
}

// ---- Observer (eqs. 18, 22 corrected) ---------------------------------------------------------

// With the adaptive laws off, the observer alone must carry the viscous and Stribeck friction.
TEST(Observer, SwitchingItOffWorsensTrackingWithoutAdaptation) {
  DobAnccConfig on;
  on.adaptation_enabled = false;
  DobAnccConfig off = on;
  off.observer_enabled = false;
  const RunResult r_on = Simulate(Plant{}, Sine(), *MakeDobAncc(on));
  const RunResult r_off = Simulate(Plant{}, Sine(), *MakeDobAncc(off));
  Print("sine, no adaptation, observer on", r_on);
  Print("sine, no adaptation, observer off", r_off);
  EXPECT_GE(r_off.max_error_m, 3.0 * r_on.max_error_m);
  EXPECT_GE(r_off.rms_error_m, 3.0 * r_on.rms_error_m);
}

// Full controller on an irregular sea: a viscous law cannot stand in for Coulomb friction when
// the velocity amplitude keeps changing, so the observer is needed.
TEST(Observer, SwitchingItOffWorsensTrackingOnIrregularHeave) {
  DobAnccConfig off;
  off.observer_enabled = false;
  const RunResult r_on = Simulate(Plant{}, Irregular(), *MakeDobAncc({}));
  const RunResult r_off = Simulate(Plant{}, Irregular(), *MakeDobAncc(off));
  Print("irregular, observer on", r_on);
  Print("irregular, observer off", r_off);
  // Measured over seeds 1-4: the max error grows 1.6-1.9x and the RMS error 1.9-2.1x.
  EXPECT_GE(r_off.max_error_m, 1.3 * r_on.max_error_m);
  EXPECT_GE(r_off.rms_error_m, 1.5 * r_on.rms_error_m);
  EXPECT_GE(r_on.efficiency, 0.90);
}

// ---- No ground truth --------------------------------------------------------------------------

// Two plants that differ only in true payload mass. The controller interface takes Measurements
// and its own state only, so the controller of either plant, fed the same measurement sequence,
// must give the same commands bit for bit. (True by construction; kept as a guard.)
TEST(NoGroundTruth, PayloadMassReachesTheControllerOnlyThroughMeasurements) {
  Plant light, heavy;
  heavy.m_kg = 60000.0;
  const DobAnccConfig c;
  std::vector<Measurements> seq_light, seq_heavy;
  std::vector<double> cmd_light, cmd_heavy;
  RunOptions o;
  o.duration_s = 5.0;
  o.observe = [&](double, const Measurements& y, double x_v, std::span<const double>) {
    seq_light.push_back(y);
    cmd_light.push_back(x_v);
  };
  Simulate(light, Sine(), *MakeDobAncc(c), o);
  o.observe = [&](double, const Measurements& y, double x_v, std::span<const double>) {
    seq_heavy.push_back(y);
    cmd_heavy.push_back(x_v);
  };
  Simulate(heavy, Sine(), *MakeDobAncc(c), o);
  ASSERT_EQ(seq_light.size(), seq_heavy.size());

  // Replay the light plant's measurements into the heavy plant's controller.
  const auto ctrl_of_heavy = MakeDobAncc(c);
  std::vector<double> state(static_cast<std::size_t>(ctrl_of_heavy->state_size()));
  ctrl_of_heavy->Reset(seq_light.front(), state);
  double max_difference = 0.0;
  for (std::size_t k = 0; k < seq_light.size(); ++k) {
    const double x_v = ctrl_of_heavy->Command(seq_light[k], state, 1e-3);
    max_difference = std::max(max_difference, std::abs(x_v - cmd_light[k]));
  }
  EXPECT_EQ(max_difference, 0.0);
  // The plants do differ, and the difference reaches the commands through the measurements.
  double plant_difference = 0.0;
  for (std::size_t k = 0; k < cmd_light.size(); ++k)
    plant_difference = std::max(plant_difference, std::abs(cmd_heavy[k] - cmd_light[k]));
  EXPECT_GT(plant_difference, 1e-6);
}

}  // namespace
}  // namespace ahcsim

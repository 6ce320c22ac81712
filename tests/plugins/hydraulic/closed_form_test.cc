// Closed-form checks of the hydraulic.cylinder plugin inside the MuJoCo co-simulation (issue 2,
// "Closed form"). Every expected value below is derived in docs/hydraulics.md ("Closed-form
// results", §C1–§C6) from the benchmark equations, written here independently of the plugin's
// code. Each test states its tolerance and why that tolerance is the right one.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iterator>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "app/build.h"
#include "cosim/simulation.h"
#include "plugins/hydraulic/control/open_loop.h"
#include "plugins/hydraulic/cylinder_plugin.h"
#include "sea/heave_signal.h"

namespace ahcsim {
namespace {

// Benchmark parameters, docs/benchmark.md §3 (also the plugin's and models/ahc_1dof.xml's
// defaults).
constexpr double kA_i_m2 = 1.113e-2;
constexpr double kA_o_m2 = 5.6e-3;
constexpr double kAlpha = kA_o_m2 / kA_i_m2;  // area ratio α = A_o/A_i = 0.503
constexpr double kStroke_m = 7.0;
constexpr double kV_i_dead_m3 = 1.15e-2;
constexpr double kV_o_dead_m3 = 0.57e-3;
constexpr double kBeta_Pa = 1.4e9;
constexpr double kC_ip_m3_per_s_Pa = 2.5e-12;
constexpr double kP_s_Pa = 21e6;
constexpr double kK_v = 7.3e-6;              // m³/(s·√Pa)
constexpr double kLaminarDp_Pa = 1e4;        // valve_laminar_dp_Pa default
constexpr double kPayloadMass_kg = 50000.0;  // models/ahc_1dof.xml
constexpr double kDisplacedVolume_m3 = 6.4;  // models/ahc_1dof.xml <custom>
constexpr double kRhoWater_kg_per_m3 = 1025.0;
constexpr double kGravity_m_per_s2 = 9.81;  // models/ahc_1dof.xml <option gravity>
constexpr double kGasArea_m2 = 0.05;
constexpr double kGasVolume_m3 = 1.0;
constexpr double kGasExponent = 1.4;

double PistonVolume_m3(double x_m) {
  return kV_i_dead_m3 + kA_i_m2 * (0.5 * kStroke_m + x_m);
}
double RodVolume_m3(double x_m) {
  return kV_o_dead_m3 + kA_o_m2 * (0.5 * kStroke_m - x_m);
}
// k_h = β (A_i²/V_i + A_o²/V_o), docs/hydraulics.md eq. (C2.2).
double HydraulicStiffness_N_per_m(double x_m) {
  return kBeta_Pa *
         (kA_i_m2 * kA_i_m2 / PistonVolume_m3(x_m) + kA_o_m2 * kA_o_m2 / RodVolume_m3(x_m));
}
// The regularised orifice root of docs/hydraulics.md eq. (M4): Δ / (Δ² + δ²)^¼.
double Sroot(double dp_Pa) {
  return dp_Pa / std::pow(dp_Pa * dp_Pa + kLaminarDp_Pa * kLaminarDp_Pa, 0.25);
}
// Root of a function that is monotone on [lo, hi] with a sign change (bisection to ~1e-12 rel).
double Bisect(const std::function<double(double)>& f, double lo, double hi) {
  const bool rising = f(hi) > f(lo);
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    ((f(mid) > 0.0) == rising ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

// A number as override text that parses back to the same double.
std::string Text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// Plugin overrides that switch off every element a closed-form result leaves out; each test
// switches back on what it needs.
ConfigOverrides BareCylinder() {
  return {{"cylinder:friction_enabled", "0"}, {"cylinder:drag_enabled", "0"},
          {"cylinder:gas_enabled", "0"},      {"cylinder:end_stops_enabled", "0"},
          {"cylinder:leakage_enabled", "0"},  {"cylinder:relief_enabled", "0"},
          {"cylinder:anticav_enabled", "0"},  {"cylinder:spool_dynamics", "none"}};
}

SimulationConfig BaseConfig(ConfigOverrides overrides, std::shared_ptr<const Controller> ctrl) {
  SimulationConfig c;
  c.model_path = "models/ahc_1dof.xml";  // tests run from the repository root
  c.plugin_overrides = std::move(overrides);
  c.heave = std::make_shared<CalmHeave>();
  c.controller = std::move(ctrl);
  c.payload_weight = false;
  return c;
}

std::shared_ptr<const Controller> ConstantSpool(double x_v) {
  OpenLoopConfig c;
  c.mode = OpenLoopMode::kConstant;
  c.value = x_v;
  return MakeOpenLoop(c);
}

// Recorded plugin signals, one row per macro step (the state at the step's start).
struct Trace {
  std::vector<double> t_s;
  std::vector<std::vector<double>> rows;
  std::vector<double> Column(int index) const {
    std::vector<double> out;
    out.reserve(rows.size());
    for (const auto& r : rows) out.push_back(r[static_cast<std::size_t>(index)]);
    return out;
  }
};

// One simulation with its registry (the bound instances point into the registry's specs).
class Harness {
 public:
  explicit Harness(SimulationConfig config)
      : registry_(MakeDefaultRegistry()), sim_(registry_, std::move(config)), d_(sim_.MakeData()) {}
  ~Harness() { mj_deleteData(d_); }
  Harness(const Harness&) = delete;
  Harness& operator=(const Harness&) = delete;

  const Simulation& sim() const { return sim_; }
  mjData* data() { return d_; }
  mjtNum& State(int slot) { return d_->userdata[sim_.cylinder().state_adr + slot]; }
  mjtNum& StrokeRate() {
    const int joint = mj_name2id(sim_.model(), mjOBJ_JOINT, "stroke");
    return d_->qvel[sim_.model()->jnt_dofadr[joint]];
  }
  int Signal(const std::string& name) const { return sim_.signal_index(name); }
  // Steps for duration_s; every `every`-th step is recorded.
  Trace Run(double duration_s, int every = 1) {
    Trace tr;
    StepRecord rec;
    const auto n = static_cast<long>(std::lround(duration_s / sim_.timestep_s()));
    for (long k = 0; k < n; ++k) {
      sim_.Step(d_, &rec);
      if (k % every != 0) continue;
      tr.t_s.push_back(rec.time_s);
      tr.rows.push_back(rec.plugin_signals);
    }
    return tr;
  }

 private:
  PluginRegistry registry_;
  Simulation sim_;
  mjData* d_;
};

// Indices of the maxima of a ringing signal: samples that are the largest within ±half_window.
std::vector<std::size_t> Maxima(const std::vector<double>& v, std::size_t half_window) {
  std::vector<std::size_t> out;
  for (std::size_t k = half_window; k + half_window < v.size(); ++k) {
    const auto lo = v.begin() + static_cast<long>(k - half_window);
    const auto hi = v.begin() + static_cast<long>(k + half_window + 1);
    if (std::max_element(lo, hi) == v.begin() + static_cast<long>(k)) out.push_back(k);
  }
  return out;
}

// Times where v crosses zero, linearly interpolated between samples.
std::vector<double> ZeroCrossings(const std::vector<double>& t, const std::vector<double>& v) {
  std::vector<double> out;
  for (std::size_t k = 1; k < v.size(); ++k)
    if ((v[k - 1] < 0.0) != (v[k] < 0.0))
      out.push_back(t[k - 1] + (t[k] - t[k - 1]) * v[k - 1] / (v[k - 1] - v[k]));
  return out;
}

// ---------------------------------------------------------------------------------------------
// §C1. Steady piston velocity under a constant spool with no load (docs/hydraulics.md).
//   x_v > 0: v = k_v x_v √(P_s − α P_t) / (A_i √(1 + α³)),  P_i = α P_o,
//            P_o = P_t + (A_o v / (k_v x_v))²
//   x_v < 0: v = −k_v |x_v| √(α P_s − P_t) / (A_i √(1 + α³)),  P_o = P_i / α,
//            P_i = P_t + (A_i v / (k_v x_v))²
struct SteadyState {
  double v_m_per_s, P_i_Pa, P_o_Pa;
};

SteadyState SteadyNoLoad(double x_v, double P_t_Pa) {
  const double root = std::sqrt(1.0 + kAlpha * kAlpha * kAlpha);
  SteadyState s{};
  if (x_v >= 0.0) {
    s.v_m_per_s = kK_v * x_v * std::sqrt(kP_s_Pa - kAlpha * P_t_Pa) / (kA_i_m2 * root);
    const double g = kA_o_m2 * s.v_m_per_s / (kK_v * x_v);
    s.P_o_Pa = P_t_Pa + g * g;
    s.P_i_Pa = kAlpha * s.P_o_Pa;
  } else {
    s.v_m_per_s = kK_v * x_v * std::sqrt(kAlpha * kP_s_Pa - P_t_Pa) / (kA_i_m2 * root);
    const double g = kA_i_m2 * s.v_m_per_s / (kK_v * x_v);
    s.P_i_Pa = P_t_Pa + g * g;
    s.P_o_Pa = s.P_i_Pa / kAlpha;
  }
  return s;
}

struct SpoolCase {
  double x_v, P_t_Pa, x0_m, duration_s;
};

// Started on the derived steady trajectory (P_i, P_o, ẋ_p set in mjData), the co-simulation must
// stay on it: the derived state is an exact fixed point of the benchmark equations up to the
// laminar regularisation of sroot, whose relative flow error δ²/(4Δ²) is < 5e-6 here
// (δ = 1e4 Pa, every orifice Δp ≥ 2.3 MPa). Anything the integrator added would be a coupling
// error (e.g. a pressure update on v(t) instead of v(t+dt) leaves the swept volume one step out
// of phase with the displacement). Tolerance 1e-4 relative: 20× above that floor, 50× below the
// issue's 0.5%, and far below what a sign, area or branch error produces (≥ 30%).
TEST(ClosedForm, SteadyPistonVelocityIsAFixedPointOfTheCoSimulation) {
  const SpoolCase cases[] = {
      {0.1, 0.0, -3.0, 4.0}, {-0.1, 0.0, 3.0, 4.0}, {0.4, 1e6, -3.0, 1.5}, {-0.4, 1e6, 3.0, 1.5}};
  for (const auto& c : cases) {
    SCOPED_TRACE("x_v = " + std::to_string(c.x_v) + ", P_t = " + std::to_string(c.P_t_Pa));
    ConfigOverrides o = BareCylinder();
    o["cylinder:P_t_Pa"] = Text(c.P_t_Pa);
    SimulationConfig cfg = BaseConfig(o, ConstantSpool(c.x_v));
    cfg.initial_stroke_m = c.x0_m;
    Harness h(std::move(cfg));
    const SteadyState ss = SteadyNoLoad(c.x_v, c.P_t_Pa);
    h.State(hydraulic::kStatePi) = ss.P_i_Pa;
    h.State(hydraulic::kStatePo) = ss.P_o_Pa;
    h.StrokeRate() = ss.v_m_per_s;
    const Trace tr = h.Run(c.duration_s);
    double err_v = 0, err_Pi = 0, err_Po = 0;
    for (const auto& r : tr.rows) {
      err_v = std::max(err_v, std::abs(r[h.Signal("v_p_m_per_s")] / ss.v_m_per_s - 1.0));
      err_Pi = std::max(err_Pi, std::abs(r[h.Signal("P_i_Pa")] / ss.P_i_Pa - 1.0));
      err_Po = std::max(err_Po, std::abs(r[h.Signal("P_o_Pa")] / ss.P_o_Pa - 1.0));
    }
    const double travel = tr.rows.back()[h.Signal("x_p_m")] - c.x0_m;
    std::printf(
        "[C1 fixed point] x_v=%+.2f P_t=%.0e: v=%.6f m/s  max rel err v %.2e P_i %.2e "
        "P_o %.2e (travel %.2f m)\n",
        c.x_v, c.P_t_Pa, ss.v_m_per_s, err_v, err_Pi, err_Po, travel);
    EXPECT_LT(err_v, 1e-4);
    EXPECT_LT(err_Pi, 1e-4);
    EXPECT_LT(err_Po, 1e-4);
  }
}

// From the benchmark's initial state (at rest, P_o = 0.3 P_s, P_i = α P_o) the valve opens at
// t = 0; the piston overshoots and rings at ω_h, damped by the valve's flow-pressure slopes
// (β K_c/V ≈ 2.4 s⁻¹ on the piston side and 12 s⁻¹ on the rod side at x_v = 0.1, comparable
// with ω_h ≈ 10 rad/s, so ζ is a few tenths), and settles on the closed form. Checked over the
// last second of a run long enough for the ring to decay below 1e-6 of v: tolerance 1e-4
// relative, the fixed-point floor above, so the run must land on the derived state, not near it.
TEST(ClosedForm, SteadyPistonVelocityIsReachedFromTheBenchmarkInitialState) {
  const SpoolCase cases[] = {{0.1, 0.0, -3.0, 10.0}, {-0.1, 0.0, 3.0, 10.0}};
  for (const auto& c : cases) {
    SCOPED_TRACE("x_v = " + std::to_string(c.x_v));
    SimulationConfig cfg = BaseConfig(BareCylinder(), ConstantSpool(c.x_v));
    cfg.initial_stroke_m = c.x0_m;
    Harness h(std::move(cfg));
    const Trace tr = h.Run(c.duration_s);
    const std::vector<double> v = tr.Column(h.Signal("v_p_m_per_s"));
    const double expected = SteadyNoLoad(c.x_v, 0.0).v_m_per_s;
    // Envelope of |v/v_ss − 1| per second, for the record.
    std::printf("[C1 from rest] x_v=%+.2f, closed form %.6f m/s; max |v/v_ss - 1| per second:",
                c.x_v, expected);
    double err = 0.0;
    for (std::size_t k = 0; k < v.size(); ++k) {
      err = std::max(err, std::abs(v[k] / expected - 1.0));
      if ((k + 1) % 1000 == 0) {
        std::printf(" %.1e", err);
        if (k + 1 < v.size()) err = 0.0;
      }
    }
    std::printf("\n");
    EXPECT_LT(err, 1e-4);  // the last second
  }
}

// ---------------------------------------------------------------------------------------------
// §C2. Hydraulic natural frequency with the valve closed: ω_h = √(β(A_i²/V_i + A_o²/V_o)/m).
// A 1 mm free oscillation (ẋ_p(0) = 0.01 m/s from the balanced benchmark pressures), its period
// taken from the zero crossings of ẋ_p over 8 cycles. The issue asks for 2%; the expected error
// is far smaller: MuJoCo's semi-implicit Euler (with the pressure update on the same v(t+dt))
// is a symplectic map whose frequency error is (ω dt)²/24 ≈ 5e-6; the 1 mm amplitude changes V
// by < 1e-3, which moves ω only at second order; crossing interpolation adds < 1e-5. So the test
// also holds 0.1%, which catches a wrong dead volume or a missing half stroke (both ≥ 5%).
// The same run checks the coupling is conservative: the velocity amplitude of the last cycle
// equals the first within 1e-3 (sampling the peak costs (ω dt)²/8 ≈ 1.4e-5). A pressure update
// on v(t) instead of v(t+dt) acts as a damper of −k_h·dt ≈ −5.6 kN·s/m and grows the amplitude
// by exp(ω_h² dt t/2): +30% over these 8 cycles at mid-stroke.
TEST(ClosedForm, HydraulicNaturalFrequencyWithTheValveClosed) {
  ConfigOverrides o = BareCylinder();
  o["cylinder:valve_enabled"] = "0";
  for (const double x0 : {0.0, 2.0, -2.5}) {
    SCOPED_TRACE("x_p(0) = " + std::to_string(x0));
    SimulationConfig cfg = BaseConfig(o, MakePassive());
    cfg.initial_stroke_m = x0;
    Harness h(std::move(cfg));
    h.StrokeRate() = 0.01;
    const double omega = std::sqrt(HydraulicStiffness_N_per_m(x0) / kPayloadMass_kg);
    const double cycle_s = 2.0 * std::numbers::pi / omega;
    const Trace tr = h.Run(8.0 * cycle_s);
    const std::vector<double> v = tr.Column(h.Signal("v_p_m_per_s"));
    const std::vector<double> z = ZeroCrossings(tr.t_s, v);
    ASSERT_GE(z.size(), 10u);
    const double period = 2.0 * (z.back() - z.front()) / static_cast<double>(z.size() - 1);
    const double measured = 2.0 * std::numbers::pi / period;
    const double err = std::abs(measured / omega - 1.0);
    double first = 0.0, last = 0.0;
    for (std::size_t k = 0; k < v.size(); ++k) {
      if (tr.t_s[k] < cycle_s) first = std::max(first, std::abs(v[k]));
      if (tr.t_s[k] > tr.t_s.back() - cycle_s) last = std::max(last, std::abs(v[k]));
    }
    const double drift = last / first - 1.0;
    std::printf(
        "[C2] x_p=%+.1f m: ω measured %.5f, closed form %.5f rad/s, rel err %.2e; "
        "amplitude drift over 8 cycles %.1e\n",
        x0, measured, omega, err, drift);
    EXPECT_LT(err, 0.02);  // issue 2's acceptance figure
    EXPECT_LT(err, 1e-3);  // the numerical floor argued above, with margin
    EXPECT_LT(std::abs(drift), 1e-3);
  }
}

// ---------------------------------------------------------------------------------------------
// §C3. Leak-driven creep of a locked cylinder. With the valve closed, the load constant and the
// motion quasi-static (A_i Ṗ_i = A_o Ṗ_o), continuity gives
//   ẋ_p = C_ip (P_o − P_i) (A_i/V_i + A_o/V_o) / (A_i²/V_i + A_o²/V_o).
// The test starts at rest and releases; the piston rings about the creep (ω_h, undamped but for
// the leak), so the creep is the mean velocity over whole cycles (maxima of ẋ_p), compared with
// the closed form averaged over the same samples (P_o − P_i decays by 2.6%/s, so the formula is
// evaluated on the instantaneous pressures and volumes). Tolerance 0.2%: the quasi-static error
// is m ẍ_p/(A·Δp) < 1e-6; the ring (amplitude v/ω_h, damping ζ ≲ 0.01 from the leak itself)
// sits at x ≈ ζ·v/ω_h at each velocity maximum, so it biases a mean over a window T by at most
// ζ/(ω_h T) < 5e-4. A creep taken as Q_leak/A_i or Q_leak/A_o instead is off by 28–44%.
struct CreepCase {
  const char* name;
  bool payload_weight;
  double payload_mass_kg;  // 0: the model's 50 t
  double P_i_Pa;           // 0: the benchmark's initial pressures
  double x0_m;
};

TEST(ClosedForm, LeakDrivenCreepOfALockedCylinder) {
  const CreepCase cases[] = {
      // The benchmark's own balanced start: P_o = 0.3 P_s, P_i = α P_o, no external load.
      {"benchmark pressures, no load", false, 0.0, 0.0, 0.0},
      // A 5 t payload hanging in air (gas off): the rod chamber holds the weight.
      {"5 t payload weight", true, 5000.0, 3e6, 1.0},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    ConfigOverrides o = BareCylinder();
    o["cylinder:valve_enabled"] = "0";
    o["cylinder:leakage_enabled"] = "1";
    o["cylinder:displaced_volume_m3"] = "0";
    SimulationConfig cfg = BaseConfig(o, MakePassive());
    cfg.payload_weight = c.payload_weight;
    cfg.payload_mass_kg = c.payload_mass_kg;
    cfg.initial_stroke_m = c.x0_m;
    Harness h(std::move(cfg));
    const double mass = c.payload_mass_kg > 0 ? c.payload_mass_kg : kPayloadMass_kg;
    if (c.P_i_Pa > 0) {
      // Load balanced at t = 0: A_o P_o − A_i P_i = m g (extension pays line out, weight pulls).
      h.State(hydraulic::kStatePi) = c.P_i_Pa;
      h.State(hydraulic::kStatePo) = (mass * kGravity_m_per_s2 + kA_i_m2 * c.P_i_Pa) / kA_o_m2;
    }
    const double omega = std::sqrt(HydraulicStiffness_N_per_m(c.x0_m) / mass);
    const Trace tr = h.Run(4.0);
    const std::vector<double> x = tr.Column(h.Signal("x_p_m"));
    const std::vector<double> v = tr.Column(h.Signal("v_p_m_per_s"));
    const std::vector<double> P_i = tr.Column(h.Signal("P_i_Pa"));
    const std::vector<double> P_o = tr.Column(h.Signal("P_o_Pa"));
    const auto half = static_cast<std::size_t>(0.25 * 2.0 * std::numbers::pi / omega / 1e-3);
    const std::vector<std::size_t> peaks = Maxima(v, half);
    ASSERT_GE(peaks.size(), 4u);
    const std::size_t a = peaks[1], b = peaks.back();
    const double creep = (x[b] - x[a]) / (tr.t_s[b] - tr.t_s[a]);
    double formula = 0.0;
    for (std::size_t k = a; k < b; ++k) {
      const double V_i = PistonVolume_m3(x[k]), V_o = RodVolume_m3(x[k]);
      formula += kC_ip_m3_per_s_Pa * (P_o[k] - P_i[k]) * (kA_i_m2 / V_i + kA_o_m2 / V_o) /
                 (kA_i_m2 * kA_i_m2 / V_i + kA_o_m2 * kA_o_m2 / V_o);
    }
    formula /= static_cast<double>(b - a);
    const double err = std::abs(creep / formula - 1.0);
    std::printf("[C3] %s: creep %.6e m/s, closed form %.6e m/s, rel err %.2e (%zu cycles)\n",
                c.name, creep, formula, err, peaks.size() - 2);
    EXPECT_GT(creep, 0.0);  // the rod side is always the higher pressure: the leak extends
    EXPECT_LT(err, 2e-3);
  }
}

// ---------------------------------------------------------------------------------------------
// §C4. Gas-spring force law F = p0 A_g (V_g0/(V_g0 − A_g x))^n against the F_gas_N signal, and
// the auto-sizing p0 = (m − ρ_w V_disp) g / A_g. Both are evaluated in double precision by the
// same algebra in a different order: tolerance 1e-12 relative (a few thousand ulp).
double GasForce_N(double p0_Pa, double area_m2, double volume_m3, double n, double x_m) {
  return p0_Pa * area_m2 * std::pow(volume_m3 / (volume_m3 - area_m2 * x_m), n);
}

double GasSignalAt(ConfigOverrides o, double x0_m, bool payload_weight) {
  SimulationConfig cfg = BaseConfig(std::move(o), MakePassive());
  cfg.initial_stroke_m = x0_m;
  cfg.payload_weight = payload_weight;
  Harness h(std::move(cfg));
  const Trace tr = h.Run(1e-3);
  return tr.rows.front()[h.Signal("F_gas_N")];
}

TEST(ClosedForm, GasSpringForceLawAndAutoSizing) {
  const double strokes[] = {-3.5, -3.0, -1.5, 0.0, 0.7, 1.5, 3.0, 3.5};
  // Auto-sized (gas_precharge_Pa = 0) with the model's 50 t, 6.4 m³ module in sea water.
  const double p0_auto = (kPayloadMass_kg - kRhoWater_kg_per_m3 * kDisplacedVolume_m3) *
                         kGravity_m_per_s2 / kGasArea_m2;
  ConfigOverrides o = BareCylinder();
  o["cylinder:gas_enabled"] = "1";
  double worst = 0.0;
  for (const double x : strokes) {
    const double expected = GasForce_N(p0_auto, kGasArea_m2, kGasVolume_m3, kGasExponent, x);
    const double got = GasSignalAt(o, x, true);
    worst = std::max(worst, std::abs(got / expected - 1.0));
    EXPECT_NEAR(got / expected, 1.0, 1e-12) << "auto-sized, x_p = " << x;
  }
  std::printf("[C4] auto-sized p0 = %.6e Pa: max rel err %.1e over %zu strokes\n", p0_auto, worst,
              std::size(strokes));
  // At mid-stroke the auto-sized spring carries exactly the submerged weight.
  EXPECT_NEAR(
      GasSignalAt(o, 0.0, true) /
          ((kPayloadMass_kg - kRhoWater_kg_per_m3 * kDisplacedVolume_m3) * kGravity_m_per_s2),
      1.0, 1e-12);
  // Explicit pre-charge, other geometry, isothermal and intermediate exponents.
  for (const double n : {1.0, 1.25, 2.0}) {
    ConfigOverrides e = o;
    e["cylinder:gas_precharge_Pa"] = "6e6";
    e["cylinder:gas_area_m2"] = "0.08";
    e["cylinder:gas_volume_m3"] = "0.6";
    e["cylinder:gas_polytropic_n"] = Text(n);
    worst = 0.0;
    for (const double x : strokes) {
      const double expected = GasForce_N(6e6, 0.08, 0.6, n, x);
      const double got = GasSignalAt(e, x, false);
      worst = std::max(worst, std::abs(got / expected - 1.0));
      EXPECT_NEAR(got / expected, 1.0, 1e-12) << "n = " << n << ", x_p = " << x;
    }
    std::printf("[C4] p0 = 6e6 Pa, A_g 0.08, V_g0 0.6, n = %.2f: max rel err %.1e\n", n, worst);
  }
}

// With the payload weight on, the auto-sized gas support and the balanced benchmark pressures
// hold the payload at mid-stroke, valve closed, friction and drag on (leakage off: its creep is
// §C3). Net force at t = 0 is zero to rounding, so the drift must stay at rounding level.
// Tolerance 1e-6 m over 10 s: a sizing error of 0.01% of the 426 kN submerged weight (43 N)
// would already give a 7.6e-6 m static deflection against k_h + k_gas ≈ 5.6e6 N/m.
TEST(ClosedForm, AutoSizedGasSupportHoldsThePayloadAtMidStroke) {
  for (const double mass : {0.0, 40000.0}) {
    SCOPED_TRACE("payload_mass_kg = " + std::to_string(mass));
    ConfigOverrides o;  // model defaults: friction, drag, gas, stops, relief, anti-cav on
    o["cylinder:leakage_enabled"] = "0";
    SimulationConfig cfg = BaseConfig(o, MakePassive());
    cfg.payload_weight = true;
    cfg.payload_mass_kg = mass;
    Harness h(std::move(cfg));
    const Trace tr = h.Run(10.0);
    double drift = 0.0;
    for (const auto& r : tr.rows) drift = std::max(drift, std::abs(r[h.Signal("x_p_m")]));
    std::printf("[C4 equilibrium] m = %.0f kg: max |x_p| over 10 s = %.2e m\n",
                mass > 0 ? mass : kPayloadMass_kg, drift);
    EXPECT_LT(drift, 1e-6);
  }
  // Control: a pre-charge 2% above the auto-sized one over-supports by ΔF = 0.02 (m − ρ_w V) g
  // = 8.5 kN, and the payload settles where the hydraulic and gas springs take it up:
  //   x_p = −ΔF / (k_h(0) + n p0 A_g²/V_g0)   (≈ −1.5 mm).
  // Tolerance 1e-3 relative: the springs are linearised at x = 0 (the deflection changes V_i,
  // V_o and the gas volume by < 5e-4), friction has no static part (tanh(v/v_ε) → 0 at rest)
  // and damps the ring to < 1e-6 within 10 s; the pressures stay far from relief and
  // anti-cavitation (a sizing that forgot buoyancy entirely would overshoot P_o below the
  // anti-cavitation pressure and change the oil content, so it does not make a clean check).
  const double p0_auto = (kPayloadMass_kg - kRhoWater_kg_per_m3 * kDisplacedVolume_m3) *
                         kGravity_m_per_s2 / kGasArea_m2;
  const double p0 = 1.02 * p0_auto;
  ConfigOverrides o;
  o["cylinder:leakage_enabled"] = "0";
  o["cylinder:gas_precharge_Pa"] = Text(p0);
  SimulationConfig cfg = BaseConfig(o, MakePassive());
  cfg.payload_weight = true;
  Harness h(std::move(cfg));
  const Trace tr = h.Run(10.0);
  const double k_gas = kGasExponent * p0 * kGasArea_m2 * kGasArea_m2 / kGasVolume_m3;
  const double expected = -(p0 - p0_auto) * kGasArea_m2 / (HydraulicStiffness_N_per_m(0.0) + k_gas);
  const double got = tr.rows.back()[h.Signal("x_p_m")];
  std::printf(
      "[C4 control] p0 = 1.02 p0_auto: x_p(10 s) = %.5e m, closed form %.5e m, rel "
      "err %.2e\n",
      got, expected, std::abs(got / expected - 1.0));
  EXPECT_NEAR(got / expected, 1.0, 1e-3);
}

// ---------------------------------------------------------------------------------------------
// §C5. The pressure integration does not depend on the MuJoCo step: bench_spool_sine.toml at
// the default 1 ms step against 0.1 ms, compared at every 1 ms (the controller runs at 1 kHz in
// both, so both see the same spool samples). Tolerance 0.1% RMS of each signal's range: the
// issue allows 1% RMS between the 1 ms co-simulation and an independent reference, so the step
// size may use at most a tenth of it. Expected: semi-implicit Euler is first order, but the
// response here is the 0.25 Hz forced motion (ω dt = 1.6e-3) plus a ring at ω_h ≈ 10 rad/s that
// friction and the valve damp within ~1 s, so the difference is ~1e-4 of range or less.
// (scenario overrides, record every n-th step) => x_p, P_i, P_o columns, in that order.
std::vector<std::vector<double>> RunSpoolSine(const std::vector<std::string>& overrides,
                                              int record_every) {
  const Scenario s = LoadScenarioFile("scenarios/bench_spool_sine.toml", overrides);
  Harness h(BuildSimulationConfig(s));
  const Trace tr = h.Run(s.Number("run.duration_s"), record_every);
  return {tr.Column(h.Signal("x_p_m")), tr.Column(h.Signal("P_i_Pa")),
          tr.Column(h.Signal("P_o_Pa"))};
}

TEST(ClosedForm, OneMillisecondStepAgreesWithPointOneMillisecond) {
  const auto coarse = RunSpoolSine({}, 1);
  const auto fine = RunSpoolSine({"run.timestep_s=0.0001"}, 10);
  const char* names[] = {"x_p_m", "P_i_Pa", "P_o_Pa"};
  for (std::size_t i = 0; i < 3; ++i) {
    const std::vector<double>&a = coarse[i], &b = fine[i];
    ASSERT_EQ(a.size(), b.size());
    double sq = 0.0, max_diff = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k) {
      sq += (a[k] - b[k]) * (a[k] - b[k]);
      max_diff = std::max(max_diff, std::abs(a[k] - b[k]));
    }
    const double range =
        *std::max_element(b.begin(), b.end()) - *std::min_element(b.begin(), b.end());
    const double rms = std::sqrt(sq / static_cast<double>(a.size())) / range;
    std::printf("[C5] %-6s: RMS diff %.3e of range %.4g, max diff %.3e of range\n", names[i], rms,
                range, max_diff / range);
    EXPECT_LT(rms, 1e-3) << names[i];
  }
}

// ---------------------------------------------------------------------------------------------
// §C6. Relief and anti-cavitation are flows, not clamps. The valve is held at x_v = 0.3 with the
// piston against the extension end stop, relief at 12 MPa (gain g_r = 1e-8 m³/(s·Pa)), makeup at
// 0.3 MPa (g_a = 1e-7). In steady state the valve's supply flow into the piston chamber leaves
// through the relief, and the valve's flow out of the rod chamber to tank is made up by the
// anti-cavitation check (docs/hydraulics.md §C6):
//   k_v x_v sroot(P_s − P_i) = g_r (P_i − P_r),   k_v x_v sroot(P_o − P_t) = g_a (P_a − P_o).
// P_i sits above P_r by the override the relief flow needs: no clamp.
//
// A substep in which a pressure valve is open is integrated by linearly implicit Euler on the full
// pressure equations (cylinder_model.cc), whose fixed point is the continuous steady state; the
// test runs at three substep targets to show the steady state does not depend on the substep.
TEST(ClosedForm, ReliefAndAntiCavitationConserveMass) {
  constexpr double kXv = 0.3, kRelief_Pa = 12e6, kReliefGain = 1e-8;
  constexpr double kAnticav_Pa = 3e5, kAnticavGain = 1e-7;
  const double g = kK_v * kXv;
  const double P_i =
      Bisect([&](double p) { return g * Sroot(kP_s_Pa - p) - kReliefGain * (p - kRelief_Pa); },
             kRelief_Pa, kP_s_Pa);
  const double P_o = Bisect(
      [&](double p) { return g * Sroot(p) - kAnticavGain * (kAnticav_Pa - p); }, 0.0, kAnticav_Pa);
  const double Q_in = g * Sroot(kP_s_Pa - P_i), Q_out = g * Sroot(P_o);
  for (const double target : {0.5, 0.1, 0.02}) {
    SCOPED_TRACE("substep_stiffness_target = " + Text(target));
    ConfigOverrides o = BareCylinder();
    o["cylinder:end_stops_enabled"] = "1";
    o["cylinder:relief_enabled"] = "1";
    o["cylinder:relief_pressure_Pa"] = Text(kRelief_Pa);
    o["cylinder:relief_gain_m3_per_s_Pa"] = Text(kReliefGain);
    o["cylinder:anticav_enabled"] = "1";
    o["cylinder:anticav_pressure_Pa"] = Text(kAnticav_Pa);
    o["cylinder:anticav_gain_m3_per_s_Pa"] = Text(kAnticavGain);
    o["cylinder:substep_stiffness_target"] = Text(target);
    o["cylinder:max_substeps"] = "100000";
    SimulationConfig cfg = BaseConfig(o, ConstantSpool(kXv));
    cfg.initial_stroke_m = 3.0;
    Harness h(std::move(cfg));
    const Trace tr = h.Run(3.0);
    const auto& last = tr.rows.back();
    // Where P_i peaks, Ṗ_i = 0, so g_r (P_i − P_r) = Q_i − A_i ẋ_p there: the peak is bounded by
    // the largest inflow the chamber sees (valve flow plus the volume the stop rebound sweeps).
    double peak_P_i = 0.0, max_inflow = 0.0;
    for (const auto& r : tr.rows) {
      peak_P_i = std::max(peak_P_i, r[h.Signal("P_i_Pa")]);
      max_inflow =
          std::max(max_inflow, r[h.Signal("Q_i_m3_per_s")] - kA_i_m2 * r[h.Signal("v_p_m_per_s")]);
    }
    auto rel = [&](const char* signal, double expected) {
      return std::abs(last[h.Signal(signal)] / expected - 1.0);
    };
    const double err_P_i = std::abs(last[h.Signal("P_i_Pa")] - P_i) / (P_i - kRelief_Pa);
    const double err_P_o = std::abs(last[h.Signal("P_o_Pa")] - P_o) / (kAnticav_Pa - P_o);
    std::printf(
        "[C6] target %.2f (substeps %.0f): P_i %.6e Pa (closed form %.6e) override err %.1e; "
        "Q_relief err %.1e, Q_i err %.1e; P_o %.5e Pa (closed form %.5e) underpressure err "
        "%.1e; Q_anticav err %.1e, Q_o err %.1e; peak P_i %.5e Pa (inflow bound %.5e)\n",
        target, last[h.Signal("substeps")], last[h.Signal("P_i_Pa")], P_i, err_P_i,
        rel("Q_relief_m3_per_s", Q_in), rel("Q_i_m3_per_s", Q_in), last[h.Signal("P_o_Pa")], P_o,
        err_P_o, rel("Q_anticav_m3_per_s", Q_out), rel("Q_o_m3_per_s", Q_out), peak_P_i,
        kRelief_Pa + max_inflow / kReliefGain);
    // The linearly implicit valve substeps have the exact steady state f(P) = 0, so what is left
    // is the decayed start transient (τ ≤ 6 ms, 3 s run) and round-off: 1e-6 relative.
    const double tol = 1e-6;
    EXPECT_GT(last[h.Signal("x_p_m")], 0.5 * kStroke_m);  // on the stop
    EXPECT_GT(last[h.Signal("P_i_Pa")], kRelief_Pa);      // a flow needs an override: no clamp
    EXPECT_GT(last[h.Signal("Q_relief_m3_per_s")], 0.0);
    EXPECT_LT(err_P_i, tol);
    EXPECT_LT(rel("Q_relief_m3_per_s", Q_in), tol);
    EXPECT_LT(rel("Q_i_m3_per_s", Q_in), tol);
    EXPECT_LT(err_P_o, tol);
    EXPECT_LT(rel("Q_anticav_m3_per_s", Q_out), tol);
    EXPECT_LT(rel("Q_o_m3_per_s", Q_out), tol);
    // Whole run, stop impact included: the pressure is held by the relief flow, never beyond
    // the override its largest inflow demands (sampling can only miss the continuous peak, not
    // exceed it), and within 10% of the setting here.
    EXPECT_LE(peak_P_i, kRelief_Pa + max_inflow / kReliefGain);
    EXPECT_LT(peak_P_i, 1.1 * kRelief_Pa);
  }
}

}  // namespace
}  // namespace ahcsim

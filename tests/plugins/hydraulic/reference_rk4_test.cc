// Independent reference: a fixed-step RK4 of the 1-DOF ODE (docs/benchmark.md (B3)–(B8)), written
// here without any of the plugin's code, against the MuJoCo co-simulation on both benchmark
// scenarios.
//
// Tolerance: 1% RMS of each signal's range (issue 2). The co-simulation differs from the
// reference by MuJoCo's semi-implicit Euler step (1 ms, ω_h·dt ≈ 0.01–0.04, so phase error
// ≪ 1%), by the explicit friction force per step, and by the valve's laminar regularisation
// below 10 kPa (pressure drops here stay above 1 MPa, a relative effect below 1e-4).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <vector>

#include "app/build.h"

namespace {

// docs/benchmark.md §3 parameters, restated here on purpose (not read from the plugin).
struct Bench {
  double m = 50000, A_i = 1.113e-2, A_o = 5.6e-3, L = 7.0, V_i0 = 1.15e-2, V_o0 = 0.57e-3;
  double beta = 1.4e9, C_ip = 2.5e-12, P_s = 21e6, P_t = 0, k_v = 7.3e-6;
  double b1 = 5000, F_c = 2000, F_s = 3000, v_s = 0.05, v_eps = 1e-3;
  double b2 = 0.5 * 1025 * 16 * 1.2, d_r = 0;
};

using State = std::array<double, 4>;  // x_p, ẋ_p, P_i, P_o

double SignedRoot(double x) {
  return x >= 0 ? std::sqrt(x) : -std::sqrt(-x);
}

struct Inputs {
  std::function<double(double)> spool;    // x_v(t)
  std::function<double(double)> heave_v;  // ẋ_h(t)
  std::function<double(double)> heave_a;  // ẍ_h(t)
};

State Derivative(double t, const State& s, const Bench& p, const Inputs& in) {
  const double x = s[0], v = s[1], Pi = s[2], Po = s[3];
  const double xv = in.spool(t);
  double Qi, Qo;
  if (xv >= 0) {
    Qi = p.k_v * xv * SignedRoot(p.P_s - Pi);
    Qo = p.k_v * xv * SignedRoot(Po - p.P_t);
  } else {
    Qi = p.k_v * xv * SignedRoot(Pi - p.P_t);
    Qo = p.k_v * xv * SignedRoot(p.P_s - Po);
  }
  const double Vi = p.V_i0 + p.A_i * (p.L / 2 + x);
  const double Vo = p.V_o0 + p.A_o * (p.L / 2 - x);
  const double leak = p.C_ip * (Pi - Po);
  const double vl = in.heave_v(t) - v;
  const double Ff =
      (p.F_c + (p.F_s - p.F_c) * std::exp(-(v / p.v_s) * (v / p.v_s))) * std::tanh(v / p.v_eps);
  const double force = p.A_i * Pi - p.A_o * Po - p.b1 * v - Ff + p.b2 * vl * std::abs(vl) +
                       p.d_r * vl + p.m * in.heave_a(t);
  return {v, force / p.m, p.beta / Vi * (Qi - p.A_i * v - leak),
          p.beta / Vo * (-Qo + p.A_o * v + leak)};
}

// Fixed-step RK4 sampled every `sample_s`.
std::vector<State> Rk4(const Bench& p, const Inputs& in, State s, double duration_s, double h,
                       double sample_s) {
  std::vector<State> out{s};
  const auto per_sample = static_cast<long>(std::lround(sample_s / h));
  const auto n = static_cast<long>(std::lround(duration_s / h));
  for (long k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * h;
    auto add = [](const State& a, double c, const State& b) {
      return State{a[0] + c * b[0], a[1] + c * b[1], a[2] + c * b[2], a[3] + c * b[3]};
    };
    const State k1 = Derivative(t, s, p, in);
    const State k2 = Derivative(t + h / 2, add(s, h / 2, k1), p, in);
    const State k3 = Derivative(t + h / 2, add(s, h / 2, k2), p, in);
    const State k4 = Derivative(t + h, add(s, h, k3), p, in);
    for (int i = 0; i < 4; ++i) s[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    if ((k + 1) % per_sample == 0) out.push_back(s);
  }
  return out;
}

// Co-simulation sampled every `sample_s`, as (x_p, ẋ_p, P_i, P_o).
std::vector<State> CoSim(const std::string& scenario_path, double duration_s, double sample_s) {
  const ahcsim::Scenario sc = ahcsim::LoadScenarioFile(scenario_path, {});
  const ahcsim::PluginRegistry registry = ahcsim::MakeDefaultRegistry();
  ahcsim::Simulation sim(registry, ahcsim::BuildSimulationConfig(sc));
  mjData* d = sim.MakeData();
  ahcsim::StepRecord r;
  const int ix = sim.signal_index("x_p_m"), iv = sim.signal_index("v_p_m_per_s");
  const int ipi = sim.signal_index("P_i_Pa"), ipo = sim.signal_index("P_o_Pa");
  const auto per_sample = std::lround(sample_s / sim.timestep_s());
  const auto n = std::lround(duration_s / sim.timestep_s());
  std::vector<State> out;
  for (long k = 0; k <= n; ++k) {
    sim.Step(d, &r);
    if (k % per_sample == 0)
      out.push_back({r.plugin_signals[ix], r.plugin_signals[iv], r.plugin_signals[ipi],
                     r.plugin_signals[ipo]});
  }
  mj_deleteData(d);
  return out;
}

// RMS(co-sim − reference) / range(reference), per signal.
std::array<double, 4> RelativeRmsError(const std::vector<State>& ref,
                                       const std::vector<State>& sim) {
  std::array<double, 4> out{};
  const std::size_t n = std::min(ref.size(), sim.size());
  for (int i = 0; i < 4; ++i) {
    double lo = 1e300, hi = -1e300, sq = 0;
    for (std::size_t k = 0; k < n; ++k) {
      lo = std::min(lo, ref[k][i]);
      hi = std::max(hi, ref[k][i]);
      sq += (sim[k][i] - ref[k][i]) * (sim[k][i] - ref[k][i]);
    }
    out[i] = std::sqrt(sq / static_cast<double>(n)) / (hi - lo);
  }
  return out;
}

State InitialState(const Bench& p, double v0) {
  const double Po = 0.3 * p.P_s;
  return {0.0, v0, p.A_o / p.A_i * Po, Po};
}

TEST(ReferenceRk4, SpoolSineBenchmarkAgreesWithin1PercentRms) {
  const Bench p;
  Inputs in;
  in.spool = [](double t) { return t < 8.0 ? 0.1 * std::sin(2 * M_PI * 0.25 * t) : 0.0; };
  in.heave_v = [](double) { return 0.0; };
  in.heave_a = [](double) { return 0.0; };
  const auto ref = Rk4(p, in, InitialState(p, 0.0), 10.0, 1e-5, 0.01);
  const auto sim = CoSim("scenarios/bench_spool_sine.toml", 10.0, 0.01);
  ASSERT_EQ(ref.size(), sim.size());
  const auto err = RelativeRmsError(ref, sim);
  const char* names[] = {"x_p", "v_p", "P_i", "P_o"};
  for (int i : {0, 2, 3}) {
    EXPECT_LT(err[i], 0.01) << names[i];
    std::printf("spool sine: %s RMS error = %.3g%% of range\n", names[i], 100 * err[i]);
  }
}

TEST(ReferenceRk4, LockedValveBenchmarkAgreesWithin1PercentRms) {
  const Bench p;
  const double w = 2 * M_PI * 0.1;
  Inputs in;
  in.spool = [](double) { return 0.0; };
  in.heave_v = [w](double t) { return w * std::sin(w * t); };  // x_h = −cos(ωt)
  in.heave_a = [w](double t) { return w * w * std::cos(w * t); };
  const auto ref = Rk4(p, in, InitialState(p, 0.0), 20.0, 1e-5, 0.01);
  const auto sim = CoSim("scenarios/bench_locked_valve.toml", 20.0, 0.01);
  ASSERT_EQ(ref.size(), sim.size());
  const auto err = RelativeRmsError(ref, sim);
  const char* names[] = {"x_p", "v_p", "P_i", "P_o"};
  for (int i : {0, 2, 3}) {
    EXPECT_LT(err[i], 0.01) << names[i];
    std::printf("locked valve: %s RMS error = %.3g%% of range\n", names[i], 100 * err[i]);
  }
}

}  // namespace

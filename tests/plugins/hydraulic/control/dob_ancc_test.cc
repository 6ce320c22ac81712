// Unit tests of the DOB-ANCC controller: the scalar disturbance-observer example of Section 3.2 of
// the study, the valve-command branch and limits, state handling and config validation.
#include "plugins/hydraulic/control/dob_ancc.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/plugins/hydraulic/control/expect_refused.h"

namespace ahcsim {
namespace {

// ---- Section 3.2: ẋ = f(x) + u + Δ(t, x), u = -k x - f(x) - Δ̂ --------------------------------

double F(double x) {
  return std::atan(x + x * x);
}
double Disturbance(double t, double x) {
  double d = 0.0;
  for (int i = 1; i <= 5; ++i) d += std::sin(i * t) + std::sin(x) * std::sin(i * t);
  return d;
}
double Rho(double x) {
  return 15.0 * (x + x * x * x / 3.0);
}
double KCorrect(double x) {
  return 15.0 * (1.0 + x * x);
}  // ∂ρ/∂x
double KPrinted(double x) {
  return 20.0 * (1.0 + x * x);
}  // as printed in the study

struct ScalarRun {
  double max_error_after_transient = 0.0;  // max |Δ - Δ̂| for t >= t_transient
  double max_abs_x_after_transient = 0.0;
};

// Closed loop of the example with our NDO (NdoEstimate/NdoZetaRate), fixed-step RK4 on (x, ζ).
// observer=false: u = -k x - f(x) only (the "without observer" curve of Fig. 9).
ScalarRun SimulateScalar(const std::function<double(double)>& K, bool observer) {
  constexpr double kGain = 5.0, kDt = 1e-3, kEnd = 40.0, kTransient = 2.0;
  auto estimate = [&](double x, double zeta) { return observer ? NdoEstimate(zeta, Rho(x)) : 0.0; };
  auto rates = [&](double t, std::array<double, 2> s) {
    const double x = s[0], zeta = s[1];
    const double u = -kGain * x - F(x) - estimate(x, zeta);
    return std::array<double, 2>{F(x) + u + Disturbance(t, x),
                                 NdoZetaRate(zeta, Rho(x), K(x), F(x) + u)};
  };
  std::array<double, 2> s{1.0, 0.0};  // x(0) = 1, ζ(0) = 0
  ScalarRun r;
  const long steps = std::lround(kEnd / kDt);
  for (long k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) * kDt;
    if (t >= kTransient) {
      r.max_error_after_transient = std::max(r.max_error_after_transient,
                                             std::abs(Disturbance(t, s[0]) - estimate(s[0], s[1])));
      r.max_abs_x_after_transient = std::max(r.max_abs_x_after_transient, std::abs(s[0]));
    }
    const auto k1 = rates(t, s);
    const auto k2 = rates(t + kDt / 2, {s[0] + kDt / 2 * k1[0], s[1] + kDt / 2 * k1[1]});
    const auto k3 = rates(t + kDt / 2, {s[0] + kDt / 2 * k2[0], s[1] + kDt / 2 * k2[1]});
    const auto k4 = rates(t + kDt, {s[0] + kDt * k3[0], s[1] + kDt * k3[1]});
    for (int i = 0; i < 2; ++i) s[i] += kDt / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  }
  return r;
}

TEST(DisturbanceObserver, ScalarExampleOfSection32) {
  const ScalarRun with = SimulateScalar(KCorrect, true);
  const ScalarRun without = SimulateScalar(KCorrect, false);
  const ScalarRun printed_K = SimulateScalar(KPrinted, true);
  std::printf(
      "[NDO 3.2] max|Δ-Δ̂| after 2 s = %.4f; max|x| with NDO %.4f, without %.4f; "
      "with the printed K = 20(1+x²): max|Δ-Δ̂| = %.4f\n",
      with.max_error_after_transient, with.max_abs_x_after_transient,
      without.max_abs_x_after_transient, printed_K.max_error_after_transient);
  // With K = ∂ρ/∂x the error e = Δ - Δ̂ obeys ė = Δ̇ - K(x) e (a first-order high-pass of Δ with
  // K = 15(1 + x²) >= 15). Crude bound: sup|Δ̇| / inf K ≈ 30/15 = 2. Tighter: Δ is five sines of
  // amplitude (1 + sin x) at ω = i rad/s, each passed with gain i/√(i² + 15²), so with
  // max|x| ≈ 0.17, |e| <= (1 + sin 0.17) · Σ_{i=1..5} i/√(i² + 225) = 1.17 · 0.97 = 1.13 (the
  // slow modulation by sin x adds little). Measured: 1.066 over 2..40 s (the transient lasts
  // ~5/K = 0.3 s). We assert 1.2, about 12% of the disturbance's peak of 10.
  EXPECT_LT(with.max_error_after_transient, 1.2);
  // The observer shrinks the ball x converges to (Fig. 9): ẋ = -k x + e gives |x| <= max|e|/k.
  // Measured: 0.169 with the observer, 1.121 without.
  EXPECT_LT(with.max_abs_x_after_transient, 0.25);
  EXPECT_LT(with.max_abs_x_after_transient, 0.2 * without.max_abs_x_after_transient);
}

// ---- Controller behaviour at one sample -------------------------------------------------------

Measurements Equilibrium() {
  Measurements y;
  y.stroke_m = 0.0;
  y.P_o_Pa = 0.3 * 21e6;
  y.P_i_Pa = 5.6e-3 / 1.113e-2 * y.P_o_Pa;
  return y;
}

TEST(DobAncc, SpoolLimitHolds) {
  DobAnccConfig c;
  c.spool_limit = 0.5;
  const auto ctrl = MakeDobAncc(c);
  std::vector<double> s(static_cast<std::size_t>(ctrl->state_size()));
  for (double heave_m : {3.0, -3.0}) {
    Measurements y = Equilibrium();
    ctrl->Reset(y, s);
    y.heave_m = heave_m;  // a 3 m reference jump: the command saturates at ±spool_limit
    EXPECT_DOUBLE_EQ(ctrl->Command(y, s, 1e-3), std::copysign(0.5, heave_m));
  }
}

// x_v = N / g4(sign N) (eq. 25 corrected) with N affine in the reference offset δ when all
// velocities are zero. On each side of N = 0 the slope dx_v/dδ is b / g4±, so the ratio of the
// two slopes must equal g4- / g4+, computed here independently from eq. (9).
TEST(DobAncc, DemandSignSelectsFlowGainBranch) {
  const DobAnccConfig c;
  const NominalModel& n = c.nominal;
  const auto ctrl = MakeDobAncc(c);
  std::vector<double> s(static_cast<std::size_t>(ctrl->state_size()));
  Measurements base;
  base.P_i_Pa = 0.9 * n.P_s_Pa;  // extending gain (P_s - P_i) small, retracting gain large
  base.P_o_Pa = 0.5 * n.P_s_Pa;
  auto command = [&](double delta_m) {
    ctrl->Reset(base, s);
    Measurements y = base;
    y.heave_m = delta_m;
    return ctrl->Command(y, s, 1e-3);
  };
  const double up_slope = (command(2.0) - command(1.5)) / 0.5;
  const double down_slope = (command(-0.5) - command(-1.0)) / 0.5;
  ASSERT_GT(command(1.5), 0.0);
  ASSERT_LT(command(2.0), 1.0);
  ASSERT_LT(command(-0.5), 0.0);
  ASSERT_GT(command(-1.0), -1.0);
  const double h1 = n.beta_Pa / (n.V_i_dead_m3 + n.A_i_m2 * n.stroke_m / 2);
  const double h2 = n.beta_Pa / (n.V_o_dead_m3 + n.A_o_m2 * n.stroke_m / 2);
  const double ratio = n.A_o_m2 / n.A_i_m2;
  const double g4_up = h1 * std::sqrt(n.P_s_Pa - base.P_i_Pa) + ratio * h2 * std::sqrt(base.P_o_Pa);
  const double g4_down =
      h1 * std::sqrt(base.P_i_Pa) + ratio * h2 * std::sqrt(n.P_s_Pa - base.P_o_Pa);
  EXPECT_NEAR(up_slope / down_slope, g4_down / g4_up, 1e-9);
}

TEST(DobAncc, VanishingFlowGainGivesFiniteClampedCommand) {
  const auto ctrl = MakeDobAncc({});
  std::vector<double> s(static_cast<std::size_t>(ctrl->state_size()));
  Measurements y = Equilibrium();
  ctrl->Reset(y, s);
  // Piston chamber at supply pressure, rod chamber at tank pressure: the extending flow gain is 0.
  y.P_i_Pa = 21e6;
  y.P_o_Pa = 0.0;
  y.heave_m = 0.2;
  const double x_v = ctrl->Command(y, s, 1e-3);
  EXPECT_TRUE(std::isfinite(x_v));
  EXPECT_LE(std::abs(x_v), 1.0);
  for (double v : s) EXPECT_TRUE(std::isfinite(v));
}

TEST(DobAncc, StateCopyResumesExactly) {
  const auto ctrl = MakeDobAncc({});
  std::vector<double> a(static_cast<std::size_t>(ctrl->state_size()));
  Measurements y = Equilibrium();
  ctrl->Reset(y, a);
  auto sample = [](int k) {
    Measurements m = Equilibrium();
    const double t = 1e-3 * k;
    m.time_s = t;
    m.heave_m = std::sin(0.6 * t);
    m.heave_rate_m_per_s = 0.6 * std::cos(0.6 * t);
    m.heave_accel_m_per_s2 = -0.36 * std::sin(0.6 * t);
    m.stroke_m = 0.98 * m.heave_m;
    m.stroke_rate_m_per_s = 0.97 * m.heave_rate_m_per_s;
    m.P_i_Pa += 1e5 * std::sin(3.0 * t);
    return m;
  };
  for (int k = 0; k < 500; ++k) ctrl->Command(sample(k), a, 1e-3);
  std::vector<double> b = a;  // checkpoint, as mj_copyData copies userdata
  for (int k = 500; k < 1000; ++k) {
    EXPECT_EQ(ctrl->Command(sample(k), a, 1e-3), ctrl->Command(sample(k), b, 1e-3));
  }
  EXPECT_EQ(a, b);
}

TEST(DobAncc, DiagnosticsNamesAndValues) {
  const auto ctrl = MakeDobAncc({});
  const auto names = ctrl->DiagnosticNames();
  std::vector<std::string> list(names.begin(), names.end());
  for (const char* want :
       {"b1_hat_N_s_per_m", "b2_hat_kg_per_m", "Delta_hat_N", "x_d_m", "alpha2_Pa"}) {
    EXPECT_NE(std::find(list.begin(), list.end(), want), list.end()) << want;
  }
  std::vector<double> s(static_cast<std::size_t>(ctrl->state_size()));
  Measurements y = Equilibrium();
  y.stroke_m = 0.3;
  y.heave_m = 1.0;
  ctrl->Reset(y, s);
  y.heave_m = 1.1;
  ctrl->Command(y, s, 1e-3);
  std::vector<double> d(names.size());
  ctrl->Diagnostics(s, d);
  const auto at = [&](const char* name) {
    return d[static_cast<std::size_t>(std::find(list.begin(), list.end(), name) - list.begin())];
  };
  EXPECT_DOUBLE_EQ(at("x_d_m"), 0.3 + 0.1);         // stroke(0) + heave - heave(0)
  EXPECT_DOUBLE_EQ(at("b2_hat_kg_per_m"), 9840.0);  // ẋ_h = ẋ_p = 0: no drag regressor
  EXPECT_DOUBLE_EQ(at("Delta_hat_N"), 0.0);         // Δ̂(0) = 0 by the choice of ζ(0)
}

// ---- Validation -------------------------------------------------------------------------------

void ExpectRefused(const DobAnccConfig& c, const std::string& field) {
  ExpectRefusedNaming([&] { MakeDobAncc(c); }, field);
}

TEST(DobAncc, ConfigValidationNamesTheField) {
  EXPECT_NO_THROW(MakeDobAncc({}));
  const DobAnccConfig ok;
  auto with = [&](auto edit) {
    DobAnccConfig c = ok;
    edit(c);
    return c;
  };
  ExpectRefused(with([](auto& c) { c.k11 = 0.0; }), "k11");
  ExpectRefused(with([](auto& c) { c.k21 = -8.0; }), "k21");
  ExpectRefused(with([](auto& c) { c.k13 = 0.0; }), "k13");
  ExpectRefused(with([](auto& c) { c.k12 = NAN; }), "k12");
  ExpectRefused(with([](auto& c) { c.eta1 = 0.0; }), "eta1");
  ExpectRefused(with([](auto& c) { c.eta2 = -1.0; }), "eta2");
  ExpectRefused(with([](auto& c) { c.b1_initial_N_s_per_m = -1.0; }), "b1_initial_N_s_per_m");
  ExpectRefused(with([](auto& c) { c.b2_initial_kg_per_m = 2e6; }), "b2_initial_kg_per_m");
  ExpectRefused(with([](auto& c) { c.spool_limit = 1.5; }), "spool_limit");
  ExpectRefused(with([](auto& c) { c.spool_limit = 0.0; }), "spool_limit");
  ExpectRefused(with([](auto& c) { c.nominal.A_o_m2 = c.nominal.A_i_m2; }), "nominal.A_o_m2");
  ExpectRefused(with([](auto& c) { c.nominal.mass_kg = 0.0; }), "nominal.mass_kg");
  ExpectRefused(with([](auto& c) { c.nominal.beta_Pa = -1.0; }), "nominal.beta_Pa");
  ExpectRefused(with([](auto& c) { c.nominal.P_s_Pa = 0.0; }), "nominal.P_s_Pa");
  ExpectRefused(with([](auto& c) { c.nominal.k_v = 0.0; }), "nominal.k_v");
  ExpectRefused(with([](auto& c) { c.nominal.V_o_dead_m3 = 0.0; }), "nominal.V_o_dead_m3");
  ExpectRefused(with([](auto& c) { c.nominal.C_ip_m3_per_s_Pa = -1e-12; }),
                "nominal.C_ip_m3_per_s_Pa");
}

}  // namespace
}  // namespace ahcsim

// Unit tests of the PID controller of eq. (26) (corrected): the control law, the reference from
// measurements, both anti-windup schemes and config validation.
#include "plugins/hydraulic/control/pid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/plugins/hydraulic/control/expect_refused.h"

namespace ahcsim {
namespace {

struct PidHarness {
  std::unique_ptr<Controller> ctrl;
  std::vector<double> state;
  explicit PidHarness(const PidConfig& c, const Measurements& first = {})
      : ctrl(MakePid(c)), state(static_cast<std::size_t>(ctrl->state_size())) {
    ctrl->Reset(first, state);
  }
  double Integral() const {
    std::vector<double> d(ctrl->DiagnosticNames().size());
    ctrl->Diagnostics(state, d);
    return d[0];
  }
};

TEST(Pid, LawOnStrokeErrorWithMeasuredRates) {
  Measurements first;
  first.stroke_m = 0.4;
  first.heave_m = 1.0;
  PidHarness h(PidConfig{}, first);
  Measurements y = first;
  y.heave_m = 1.01;            // x_d = 0.4 + 0.01
  y.stroke_m = 0.405;          // e = 0.005 m
  y.heave_rate_m_per_s = 0.3;  // ė = 0.3 - 0.28 = 0.02 m/s
  y.stroke_rate_m_per_s = 0.28;
  const double u_V = 100.0 * 0.005 + 15.0 * 0.02;  // integral is zero at the first sample
  EXPECT_NEAR(h.ctrl->Command(y, h.state, 1e-3), 0.1 * u_V, 1e-12);
  EXPECT_NEAR(h.Integral(), 2.5 * 0.005 * 1e-3, 1e-15);  // explicit Euler
}

TEST(Pid, OutputClampedToTenVolts) {
  PidHarness h(PidConfig{});
  Measurements y;
  y.heave_m = 1.0;  // e = 1 m: Kp·e = 100 V
  EXPECT_DOUBLE_EQ(h.ctrl->Command(y, h.state, 1e-3), 1.0);
  y.heave_m = -1.0;
  EXPECT_DOUBLE_EQ(h.ctrl->Command(y, h.state, 1e-3), -1.0);
}

TEST(Pid, ConditionalIntegrationFreezesWhileSaturatedInTheErrorDirection) {
  PidHarness h(PidConfig{});
  Measurements y;
  y.heave_m = 0.5;  // saturated: Kp·e = 50 V
  for (int k = 0; k < 1000; ++k) h.ctrl->Command(y, h.state, 1e-3);
  EXPECT_EQ(h.Integral(), 0.0);
  // Small error, unsaturated: integrates Ki·e.
  y.heave_m = 0.01;
  for (int k = 0; k < 1000; ++k) h.ctrl->Command(y, h.state, 1e-3);
  EXPECT_NEAR(h.Integral(), 2.5 * 0.01 * 1.0, 1e-12);
}

TEST(Pid, BackCalculationBoundsTheIntegralWhileSaturated) {
  PidConfig c;
  c.anti_windup = "back_calculation";
  c.tracking_time_s = 0.5;
  PidHarness h(c);
  Measurements y;
  y.heave_m = 0.5;  // u_raw = 50 V + I, u = 10 V
  for (int k = 0; k < 20000; ++k) h.ctrl->Command(y, h.state, 1e-3);
  // Equilibrium of İ = Ki e + (u - u_raw)/T_t = 0: I = T_t Ki e + 10 - Kp e.
  const double expected = 0.5 * 2.5 * 0.5 + 10.0 - 100.0 * 0.5;
  EXPECT_NEAR(h.Integral(), expected, 1e-6);
}

void ExpectRefused(const PidConfig& c, const std::string& field) {
  ExpectRefusedNaming([&] { MakePid(c); }, field);
}

TEST(Pid, ConfigValidationNamesTheField) {
  EXPECT_NO_THROW(MakePid({}));
  PidConfig c;
  c.Kp_V_per_m = 0.0;
  ExpectRefused(c, "Kp_V_per_m");
  c = {};
  c.Ki_V_per_m_s = -1.0;
  ExpectRefused(c, "Ki_V_per_m_s");
  c = {};
  c.Kd_V_s_per_m = NAN;
  ExpectRefused(c, "Kd_V_s_per_m");
  c = {};
  c.u_limit_V = 0.0;
  ExpectRefused(c, "u_limit_V");
  c = {};
  c.k_x_per_V = 0.2;  // 0.2 /V · 10 V = 2 > full spool travel
  ExpectRefused(c, "k_x_per_V");
  c = {};
  c.anti_windup = "clamp";
  ExpectRefused(c, "anti_windup");
  c = {};
  c.tracking_time_s = 0.0;
  ExpectRefused(c, "tracking_time_s");
}

}  // namespace
}  // namespace ahcsim

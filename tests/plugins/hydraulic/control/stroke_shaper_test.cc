// Unit tests of the stroke shaper (docs/stroke-management.md): transparent inside the soft
// limits; a demand ramp that would overrun the stroke is braked to rest on the soft limit at the
// stated deceleration (eq. S3, exact in discrete time) and never passes it; an overrunning sine
// is bounded and rejoined; the measured stroke's stopping point also starts the braking.
#include "plugins/hydraulic/control/stroke_shaper.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace ahcsim {
namespace {

constexpr double kDt_s = 1e-3;

StrokeLimitConfig Config() {
  StrokeLimitConfig c;    // 7 m stroke
  c.soft_margin_m = 0.3;  // soft limits ±3.2 m
  c.max_decel_m_per_s2 = 1.0;
  return c;
}

struct Harness {
  StrokeShaper shaper;
  std::vector<double> state = std::vector<double>(StrokeShaper::kStateSize);
  explicit Harness(const StrokeLimitConfig& c, const StrokeSetPoint& first = {}) : shaper(c) {
    shaper.Reset(first, state);
  }
  // Perfect tracking: the measured stroke is the last set-point.
  StrokeSetPoint last{};
  StrokeSetPoint Step(const StrokeSetPoint& demand) {
    last = shaper.Shape(demand, last.x_m, last.v_m_per_s, state, kDt_s);
    return last;
  }
};

TEST(StrokeShaper, BrakingSpeedIsExactDiscreteConstantDeceleration) {
  // From v = BrakingSpeed(d), steps x += v·dt with v -= a·dt reach d = 0 with v = 0 exactly
  // when d = a·dt²·k(k+1)/2 for whole k (here k = 1000: 1 m/s at 1 m/s²).
  const double a = 1.0, k = 1000.0;
  double d = a * kDt_s * kDt_s * k * (k + 1.0) / 2.0;
  double v = StrokeShaper::BrakingSpeed_m_per_s(d, a, kDt_s);
  EXPECT_NEAR(v, k * a * kDt_s, 1e-9);
  for (int n = 0; n < 1000; ++n) {
    d -= v * kDt_s;
    const double v_next = StrokeShaper::BrakingSpeed_m_per_s(d, a, kDt_s);
    EXPECT_NEAR(v - v_next, a * kDt_s, 1e-9) << n;
    v = v_next;
  }
  EXPECT_NEAR(d, 0.0, 1e-9);
  EXPECT_NEAR(v, 0.0, 1e-9);
  // The continuous limit √(2 a d), within a·dt/2.
  EXPECT_NEAR(StrokeShaper::BrakingSpeed_m_per_s(1.0, a, kDt_s), std::sqrt(2.0), 0.5 * a * kDt_s);
  EXPECT_EQ(StrokeShaper::BrakingSpeed_m_per_s(-0.1, a, kDt_s), 0.0);
}

TEST(StrokeShaper, TransparentInsideTheSoftLimits) {
  // A 2 m, 10 s sine: its stopping point at 1 m/s² stays within ±3.2 m (2 + 1.26²/2 = 2.79).
  Harness h(Config());
  const double w = 2.0 * M_PI / 10.0;
  for (int n = 1; n <= 20000; ++n) {
    const double t = n * kDt_s;
    const StrokeSetPoint d{2.0 * std::sin(w * t), 2.0 * w * std::cos(w * t),
                           -2.0 * w * w * std::sin(w * t)};
    const StrokeSetPoint out = h.Step(d);
    ASSERT_EQ(out.x_m, d.x_m);  // bitwise: an unlimited run is unchanged by the shaper
    ASSERT_EQ(out.v_m_per_s, d.v_m_per_s);
    ASSERT_EQ(out.a_m_per_s2, d.a_m_per_s2);
    ASSERT_FALSE(StrokeShaper::Limited(h.state));
  }
}

TEST(StrokeShaper, RampIsBrakedToRestOnTheSoftLimitAtTheStatedDeceleration) {
  // Demand x_d = v0·t toward +3.5 m: braking must start where v0²/(2a) is left to the soft
  // limit 3.2 m (2.075 m), take v0/a = 1.5 s at 1 m/s², and end at rest on 3.2 m.
  const double v0 = 1.5, a = 1.0, hi = 3.2;
  Harness h(Config());
  double onset_x = NAN, onset_t = NAN, rest_t = NAN, v_prev = v0, max_x = -1e9;
  for (int n = 1; n <= 6000; ++n) {
    const double t = n * kDt_s;
    const StrokeSetPoint out = h.Step({v0 * t, v0, 0.0});
    max_x = std::max(max_x, out.x_m);
    if (std::isnan(onset_x) && StrokeShaper::Limited(h.state)) {
      onset_x = out.x_m;
      onset_t = t;
    }
    if (!std::isnan(onset_x)) {
      // Never harder than the stated deceleration (1e-9: rounding), never speeding up. The step
      // that lands on the limit moves the fractional rest f·a·dt² of eq. S3's last step: from
      // (1+f)·a·dt to f(1+f)/2·a·dt, at most 9/8 of a·dt (f = 1/2).
      const bool lands = out.x_m == hi && v_prev > 0.0 && out.v_m_per_s > 0.0;
      const double bound = lands ? 9.0 / 8.0 : 1.0;
      EXPECT_LE(v_prev - out.v_m_per_s, bound * a * kDt_s * (1.0 + 1e-9)) << t;
      EXPECT_GE(out.a_m_per_s2, -bound * a * (1.0 + 1e-9)) << t;
      EXPECT_LE(out.v_m_per_s, v_prev + 1e-12) << t;
      if (std::isnan(rest_t) && out.v_m_per_s == 0.0) rest_t = t;
    } else {
      EXPECT_EQ(out.x_m, v0 * t);  // transparent until then
    }
    v_prev = out.v_m_per_s;
  }
  ASSERT_FALSE(std::isnan(onset_x));
  ASSERT_FALSE(std::isnan(rest_t));
  EXPECT_NEAR(onset_x, hi - v0 * v0 / (2.0 * a), 2.0 * v0 * kDt_s);
  EXPECT_NEAR(rest_t - onset_t, v0 / a, 3.0 * kDt_s);
  EXPECT_LE(max_x, hi);  // never past the soft limit
  EXPECT_NEAR(h.last.x_m, hi, 1e-12);
  EXPECT_EQ(h.last.v_m_per_s, 0.0);
  EXPECT_TRUE(StrokeShaper::Limited(h.state));  // the demand is still beyond
}

TEST(StrokeShaper, OverrunningSineIsBoundedAndRejoined) {
  // A 4 m, 16 s sine against ±3.2 m: bounded on both sides, and back on the demand (not
  // limited) around each zero crossing, where its stopping point 4 sin θ + (1.57 cos θ)²/2 is
  // inside (limited from θ ≈ 38° to past the peak, twice a period).
  Harness h(Config());
  const double w = 2.0 * M_PI / 16.0, A = 4.0;
  int rejoins = 0, limited_intervals = 0;
  bool was_limited = false;
  double lo = 1e9, hi = -1e9;
  for (int n = 1; n <= 64000; ++n) {
    const double t = n * kDt_s;
    const StrokeSetPoint d{A * std::sin(w * t), A * w * std::cos(w * t),
                           -A * w * w * std::sin(w * t)};
    const StrokeSetPoint out = h.Step(d);
    lo = std::min(lo, out.x_m);
    hi = std::max(hi, out.x_m);
    const bool limited = StrokeShaper::Limited(h.state);
    if (limited && !was_limited) ++limited_intervals;
    if (!limited && was_limited) {
      ++rejoins;
      EXPECT_NEAR(out.x_m, d.x_m, 0.0) << t;
    }
    was_limited = limited;
  }
  EXPECT_GE(lo, -3.2);
  EXPECT_LE(hi, 3.2);
  EXPECT_LT(hi, 3.2 + 1e-12);
  EXPECT_GT(hi, 3.1);               // the stroke is used, not given away
  EXPECT_EQ(limited_intervals, 8);  // two per period over 4 periods
  EXPECT_GE(rejoins, 7);
}

TEST(StrokeShaper, MeasuredStrokeStoppingPointAlsoLimits) {
  // Demand at rest at 2.5 m (inside), but the cylinder measured at 2.6 m moving out at 1.5 m/s:
  // its stopping point 2.6 + 1.125 lies beyond 3.2 m.
  Harness h(Config(), {2.5, 0.0, 0.0});
  h.shaper.Shape({2.5, 0.0, 0.0}, 2.6, 1.5, h.state, kDt_s);
  EXPECT_TRUE(StrokeShaper::Limited(h.state));
  h.shaper.Shape({2.5, 0.0, 0.0}, 2.5, 0.0, h.state, kDt_s);
  EXPECT_FALSE(StrokeShaper::Limited(h.state));  // back inside and on the demand
}

TEST(StrokeShaper, DisabledPassesTheDemand) {
  StrokeLimitConfig c = Config();
  c.enabled = false;
  Harness h(c);
  const StrokeSetPoint out = h.Step({5.0, 2.0, 0.0});
  EXPECT_EQ(out.x_m, 5.0);
  EXPECT_FALSE(StrokeShaper::Limited(h.state));
}

TEST(StrokeShaper, RejectsAMarginOfHalfTheStroke) {
  StrokeLimitConfig c = Config();
  c.soft_margin_m = 3.5;
  EXPECT_THROW(StrokeShaper{c}, std::invalid_argument);
  c.soft_margin_m = 0.3;
  c.max_decel_m_per_s2 = 0.0;
  EXPECT_THROW(StrokeShaper{c}, std::invalid_argument);
}

}  // namespace
}  // namespace ahcsim

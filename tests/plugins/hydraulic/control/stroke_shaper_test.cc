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
  // Back inside and at rest: held for min_hold_s (0.3 s), then released onto the demand.
  int held = 1;
  while (StrokeShaper::Limited(h.state) && held < 5000) {
    h.shaper.Shape({2.5, 0.0, 0.0}, 2.5, 0.0, h.state, kDt_s);
    ++held;
  }
  EXPECT_FALSE(StrokeShaper::Limited(h.state));
  EXPECT_NEAR(held * kDt_s, Config().min_hold_s, 1.5 * kDt_s);
}

// The measured rate of a cylinder near the zone's edge is noisy and quantised: alternating
// every 3 samples between low and 1.56 m/s at 2.0 m, with the edge v_b(1.2 m) = 1.549 m/s
// (the sensor's 0.02 m/s steps and noise). Without hysteresis and hold (the shaper before
// issue 17 part 6) every flip starts and ends an interval; with the defaults there is one.
int LimitedIntervalsUnderRateChatter(const StrokeLimitConfig& c, double low_m_per_s) {
  Harness h(c, {2.0, 0.0, 0.0});
  int intervals = 0;
  bool was = false;
  for (int n = 0; n < 3000; ++n) {
    const double rate = (n / 3) % 2 == 0 ? low_m_per_s : 1.56;
    h.shaper.Shape({2.0, 0.0, 0.0}, 2.0, rate, h.state, kDt_s);
    const bool now = StrokeShaper::Limited(h.state);
    intervals += now && !was;
    was = now;
  }
  return intervals;
}

TEST(StrokeShaper, HysteresisAndHoldStopChatterAtTheZoneEdge) {
  ASSERT_LT(1.48, StrokeShaper::BrakingSpeed_m_per_s(1.2, 1.0, kDt_s));
  ASSERT_GT(1.56, StrokeShaper::BrakingSpeed_m_per_s(1.2, 1.0, kDt_s));
  StrokeLimitConfig bare = Config();
  bare.release_margin_m = 0.0;
  bare.min_hold_s = 0.0;
  EXPECT_EQ(LimitedIntervalsUnderRateChatter(bare, 1.48), 500);  // one per flip
  EXPECT_EQ(LimitedIntervalsUnderRateChatter(bare, 1.53), 500);
  // The hold alone: one interval per hold of 0.3 s plus the flip that ends it (0.3 s is
  // passed inside a 1.56 m/s stretch, released at the next 1.48 m/s sample, 0.306 s).
  EXPECT_LE(LimitedIntervalsUnderRateChatter(Config(), 1.48), 10);
  EXPECT_GE(LimitedIntervalsUnderRateChatter(Config(), 1.48), 8);
  // The release margin alone holds a flip inside it: 1.53 m/s still stops beyond
  // 3.2 − 0.05 m (v_b(1.15 m) = 1.516 m/s); 1.48 m/s does not, and the bare margin releases.
  StrokeLimitConfig margin_only = Config();
  margin_only.min_hold_s = 0.0;
  EXPECT_EQ(LimitedIntervalsUnderRateChatter(margin_only, 1.53), 1);
  EXPECT_EQ(LimitedIntervalsUnderRateChatter(margin_only, 1.48), 500);
}

TEST(StrokeShaper, ALaggingCylinderBrakesFromWhereItIs) {
  // Limited, the set-point at rest on 3.2 m; the cylinder lags at 2.9 m, catching up at
  // 1.2 m/s (its stopping point 3.62 m is beyond). The set-point is pulled back onto it and
  // leads it by at most the braking speed from 2.9 m: the controller brakes the cylinder
  // instead of driving it on toward the set-point 0.3 m ahead.
  Harness h(Config(), {3.2, 0.0, 0.0});
  h.shaper.Shape({3.4, 0.0, 0.0}, 3.2, 0.0, h.state, kDt_s);  // the demand is beyond: limited
  ASSERT_TRUE(StrokeShaper::Limited(h.state));
  const StrokeSetPoint out = h.shaper.Shape({3.4, 0.0, 0.0}, 2.9, 1.2, h.state, kDt_s);
  const double v_b = StrokeShaper::BrakingSpeed_m_per_s(0.3, 1.0, kDt_s);  // 0.774 m/s
  EXPECT_NEAR(out.v_m_per_s, v_b, 1e-12);
  EXPECT_NEAR(out.x_m, 2.9 + v_b * kDt_s, 1e-12);
  // A cylinder that lags but stops inside is left alone: the set-point goes on from where it
  // was and is not pulled back to it.
  const StrokeSetPoint held = h.shaper.Shape({3.4, 0.0, 0.0}, 2.0, 0.1, h.state, kDt_s);
  EXPECT_GT(held.x_m, out.x_m);
}

TEST(StrokeShaper, ALaggingCylinderKeepsItsSetPointWhileTheDemandStaysInside) {
  // The realistic crane sine's case (docs/stroke-management.md §3): the demand at 3.0 m moving
  // out at 0.8 m/s stops past 3.2 m at 1 m/s² (3.32 m), so the shaper is limited, but not at the
  // overrun deceleration of 2 m/s² (3.16 m): it does not truly overrun. A lagging cylinder at
  // 2.9 m, 1.2 m/s keeps the set-point ahead of it (and the controller its error); with the
  // overrun deceleration at 1 m/s² the set-point would be pulled back onto it.
  const auto first_step = [](double overrun_decel_m_per_s2) {
    StrokeLimitConfig c = Config();
    c.overrun_decel_m_per_s2 = overrun_decel_m_per_s2;
    Harness h(c, {3.0 - 0.8 * kDt_s, 0.8, 0.0});
    h.shaper.Shape({3.0, 0.8, 0.0}, 3.0, 0.8, h.state, kDt_s);
    EXPECT_TRUE(StrokeShaper::Limited(h.state));
    return h.shaper.Shape({3.0 + 0.8 * kDt_s, 0.8, 0.0}, 2.9, 1.2, h.state, kDt_s);
  };
  EXPECT_GT(first_step(2.0).x_m, 3.0);
  EXPECT_LT(first_step(1.0).x_m, 2.91);
}

TEST(StrokeShaper, ALeadingCylinderStopsOnTheSoftLimitNotPastIt) {
  // Limited, the set-point at 2.8 m; the cylinder leads it at 3.0 m, moving out at 0.9 m/s
  // (stopping point 3.405 m, beyond 3.2 m). Eq. S7: the set-point brakes to rest one lead
  // (3.0 − x0 ≈ 0.2 m) short of the soft limit, at the braking speed of the 0.2 m the cylinder
  // has left; without the lead the set-point would use all of its 0.4 m.
  Harness h(Config(), {2.8, 0.0, 0.0});
  h.shaper.Shape({3.6, 0.0, 0.0}, 2.8, 0.0, h.state, kDt_s);
  ASSERT_TRUE(StrokeShaper::Limited(h.state));
  const double x0 = h.state[0];
  const StrokeSetPoint out = h.shaper.Shape({3.6, 0.0, 0.0}, 3.0, 0.9, h.state, kDt_s);
  EXPECT_NEAR(out.v_m_per_s, StrokeShaper::BrakingSpeed_m_per_s(3.2 - 3.0, 1.0, kDt_s), 1e-12);
  EXPECT_LT(out.v_m_per_s, StrokeShaper::BrakingSpeed_m_per_s(3.2 - x0, 1.0, kDt_s) - 0.1);
}

// The limited intervals of a demand sampled every dt_s and tracked perfectly (the measured
// stroke is the last set-point): a 4 m, 16 s sine against ±3.2 m, two intervals per period.
struct Interval {
  double start_s, end_s;
};
std::vector<Interval> SineIntervals(double dt_s) {
  Harness h(Config(), {0.0, 2.0 * M_PI / 4.0, 0.0});
  const double w = 2.0 * M_PI / 16.0, A = 4.0;
  std::vector<Interval> intervals;
  double start_s = 0.0;
  bool was = false;
  const int steps = static_cast<int>(std::lround(30.0 / dt_s));
  for (int n = 1; n <= steps; ++n) {
    const double t = n * dt_s;
    const StrokeSetPoint d{A * std::sin(w * t), A * w * std::cos(w * t),
                           -A * w * w * std::sin(w * t)};
    h.last = h.shaper.Shape(d, h.last.x_m, h.last.v_m_per_s, h.state, dt_s);
    const bool now = StrokeShaper::Limited(h.state);
    if (now && !was) start_s = t;
    if (!now && was) intervals.push_back({start_s, t});
    was = now;
  }
  return intervals;
}

TEST(StrokeShaper, LimitedIntervalsDoNotDependOnTheSamplePeriod) {
  // docs/stroke-management.md "Independent of the sample period": the same demand sampled at
  // 4 kHz, 1 kHz and 500 Hz starts and ends the same intervals. Before the gap of eq. S5 was
  // taken at the same instant (eq. S4a) the first ended at 7.986, 7.687 and 7.460 s (0.23 s
  // earlier at 500 Hz than at 1 kHz: the 3-hour storm's 0.26 s per episode); now at 8.148,
  // 8.147 and 8.146 s. Tolerance: the onset is sampled (one coarse period); the end, where the
  // gap closes at k_r·tol = 2 mm/s, within 3 ms.
  const std::vector<Interval> fine = SineIntervals(2.5e-4);
  ASSERT_EQ(fine.size(), 3u);  // ending at about 8.15, 16.15 and 24.15 s
  for (const double dt_s : {1e-3, 2e-3}) {
    const std::vector<Interval> coarse = SineIntervals(dt_s);
    ASSERT_EQ(coarse.size(), fine.size()) << dt_s;
    for (size_t i = 0; i < fine.size(); ++i) {
      EXPECT_NEAR(coarse[i].start_s, fine[i].start_s, dt_s) << i << " " << dt_s;
      EXPECT_NEAR(coarse[i].end_s, fine[i].end_s, 3e-3) << i << " " << dt_s;
    }
  }
}

TEST(StrokeShaper, AnOverrunDoesNotHangOnTheSignOfARateAtRest) {
  // The shipped splash-zone lowering at 76 s (docs/stroke-management.md "Independent of the
  // sample period"): the demand 0.2 m beyond +3.2 m, the cylinder at rest 5 mm past the soft
  // limit and 15 mm ahead of its set-point. The braking from the measured stroke (S6, S7)
  // decides on its continuous stopping point, so the set-point is the same for a rate of
  // +1e-5 or -1e-5 m/s (the sensor's noise at rest). It was not: -1e-5 switched (S7) off.
  Harness h(Config(), {3.19, 0.0, 0.0});
  h.shaper.Shape({3.4, 0.0, 0.0}, 3.205, 0.0, h.state, kDt_s);
  ASSERT_TRUE(StrokeShaper::Limited(h.state));
  std::vector<double> other = h.state;
  const StrokeSetPoint up = h.shaper.Shape({3.4, 0.0, 0.0}, 3.205, 1e-5, h.state, kDt_s);
  const StrokeSetPoint down = h.shaper.Shape({3.4, 0.0, 0.0}, 3.205, -1e-5, other, kDt_s);
  EXPECT_EQ(up.x_m, down.x_m);
  EXPECT_EQ(up.v_m_per_s, down.v_m_per_s);
  EXPECT_LE(up.x_m, 3.19);  // held: the cylinder, not the set-point, is on the limit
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
  c.max_decel_m_per_s2 = 1.0;
  c.release_margin_m = 3.2;  // the inner limit would be at 0
  EXPECT_THROW(StrokeShaper{c}, std::invalid_argument);
  c.release_margin_m = 0.05;
  c.min_hold_s = -1.0;
  EXPECT_THROW(StrokeShaper{c}, std::invalid_argument);
  c.min_hold_s = 0.3;
  c.overrun_decel_m_per_s2 = 0.0;
  EXPECT_THROW(StrokeShaper{c}, std::invalid_argument);
}

}  // namespace
}  // namespace ahcsim

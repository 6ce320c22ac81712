// WaveKinematicsTracker against the direct evaluation WaveField::Elevation_m / ::Kinematics.
#include "sea/wave_kinematics_tracker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "sea/spectrum.h"

namespace ahcsim {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDt = 1e-3;

std::vector<WaveComponent> SeaState4(int n = 256) {
  DiscretisationOptions options;
  options.n_components = n;
  return DiscretiseIttc(2.5, 8.8, 1, options);
}

// A payload-like path: slow horizontal swing, heave of a few metres around 30 m depth, plus a
// lowering through the surface when `splash` (z from +3 m down at 1.5 m/s).
struct Point {
  double x, y, z;
};
Point PathAt(double t, bool splash) {
  const double z = splash ? 3.0 - 1.5 * t : -30.0 + 2.5 * std::sin(0.62 * t);
  return {-15.0 + 0.8 * std::sin(0.21 * t), -35.6 + 0.5 * std::cos(0.17 * t), z};
}

// Σ a ω^p: the largest magnitude of the p-th time derivative, the error scale.
double Scale(const WaveField& f, int p) {
  double s = 0;
  for (const auto& c : f.components()) s += c.amplitude_m * std::pow(c.omega_rad_per_s, p);
  return s;
}

struct Errors {
  double eta = 0, u = 0, a = 0;
};

Errors Track(const WaveField& field, double seconds, bool splash) {
  const WaveKinematicsTracker tracker(field);
  std::vector<double> state(static_cast<std::size_t>(tracker.state_size()), 0.0);
  const double s0 = Scale(field, 0), s1 = Scale(field, 1), s2 = Scale(field, 2);
  Errors e;
  const auto steps = std::lround(seconds / kDt);
  for (long k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) * kDt;
    const Point p = PathAt(t, splash);
    const double eta = tracker.Elevation_m(p.x, p.y, t, state);
    const WaveKinematics w = tracker.Kinematics(p.z, state);
    const WaveKinematics ref = field.Kinematics(p.x, p.y, p.z, t);
    e.eta = std::max(e.eta, std::abs(eta - field.Elevation_m(p.x, p.y, t)) / s0);
    e.eta = std::max(e.eta, std::abs(w.elevation_m - ref.elevation_m) / s0);
    for (int i = 0; i < 3; ++i) {
      e.u = std::max(e.u, std::abs(w.velocity_m_per_s[i] - ref.velocity_m_per_s[i]) / s1);
      e.a = std::max(e.a, std::abs(w.acceleration_m_per_s2[i] - ref.acceleration_m_per_s2[i]) / s2);
    }
  }
  return e;
}

// Tolerance 1e-12 of Σ a ω^p: within a 1 s resync period (1000 steps) each rotation and depth
// update by the Taylor factors (truncation < 6e-18) adds a few ulp, ≤ ~5e-13 after 1000 steps;
// the direct evaluation rounds θ to an ulp (< 1e-14 rad for t < 20 s).
TEST(WaveKinematicsTracker, MatchesDirectEvaluationAlongAMovingPoint) {
  struct Case {
    const char* name;
    double depth_m;
    AboveMeanLevel above;
    bool short_crested;
    bool splash;
  };
  const Case cases[] = {
      {"deep, long-crested", kInfiniteDepth_m, AboveMeanLevel::kConstant, false, false},
      {"80 m, short-crested", 80.0, AboveMeanLevel::kConstant, true, false},
      {"deep, splash zone", kInfiniteDepth_m, AboveMeanLevel::kConstant, false, true},
      {"60 m, Wheeler, splash zone", 60.0, AboveMeanLevel::kWheeler, true, true},
  };
  for (const Case& c : cases) {
    WaveFieldOptions options;
    options.depth_m = c.depth_m;
    options.above_mean_level = c.above;
    std::vector<WaveComponent> components = SeaState4();
    if (c.short_crested)
      for (std::size_t i = 0; i < components.size(); ++i)
        options.component_heading_rad.push_back(2.6 + 0.8 * std::sin(1.7 * static_cast<double>(i)));
    const WaveField field(components, 150.0 * kPi / 180.0, options);
    const Errors e = Track(field, 6.0, c.splash);
    std::printf("%s: max error / scale: eta %.2g, u %.2g, du/dt %.2g\n", c.name, e.eta, e.u, e.a);
    EXPECT_LT(e.eta, 1e-12) << c.name;
    EXPECT_LT(e.u, 1e-12) << c.name;
    EXPECT_LT(e.a, 1e-12) << c.name;
  }
}

// A jump beyond kMaxIncrement (a reset, a teleported query) falls back to the direct functions;
// the only difference left is the summation order (tolerance 1e-14 of the scale).
TEST(WaveKinematicsTracker, LargeJumpsEvaluateDirectly) {
  const WaveField field(SeaState4(64), 0.4);
  const WaveKinematicsTracker tracker(field);
  std::vector<double> state(static_cast<std::size_t>(tracker.state_size()), 0.0);
  tracker.Elevation_m(0.0, 0.0, 0.0, state);
  tracker.Kinematics(-10.0, state);
  const double eta = tracker.Elevation_m(40.0, -25.0, 0.5, state);  // k·δx ≫ 0.05
  const WaveKinematics w = tracker.Kinematics(-3.0, state);         // k·δz ≫ 0.05
  const WaveKinematics ref = field.Kinematics(40.0, -25.0, -3.0, 0.5);
  EXPECT_NEAR(eta, field.Elevation_m(40.0, -25.0, 0.5), 1e-14 * Scale(field, 0));
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(w.velocity_m_per_s[i], ref.velocity_m_per_s[i], 1e-14 * Scale(field, 1));
    EXPECT_NEAR(w.acceleration_m_per_s2[i], ref.acceleration_m_per_s2[i], 1e-14 * Scale(field, 2));
  }
}

// Same queries, same bits; a copied state continues identically.
TEST(WaveKinematicsTracker, DeterministicAndCopyable) {
  const WaveField field(SeaState4(32), 0.4);
  const WaveKinematicsTracker tracker(field);
  std::vector<double> a(static_cast<std::size_t>(tracker.state_size()), 0.0), b = a;
  for (int k = 0; k < 500; ++k) {
    const double t = k * kDt;
    const Point p = PathAt(t, false);
    EXPECT_EQ(tracker.Elevation_m(p.x, p.y, t, a), tracker.Elevation_m(p.x, p.y, t, b));
    EXPECT_EQ(tracker.Kinematics(p.z, a).velocity_m_per_s[2],
              tracker.Kinematics(p.z, b).velocity_m_per_s[2]);
  }
  std::vector<double> copy = a;
  const Point p = PathAt(0.5, false);
  tracker.Elevation_m(p.x, p.y, 0.5, a);
  tracker.Elevation_m(p.x, p.y, 0.5, copy);
  EXPECT_EQ(tracker.Kinematics(p.z, a).acceleration_m_per_s2[0],
            tracker.Kinematics(p.z, copy).acceleration_m_per_s2[0]);
  EXPECT_EQ(a, copy);
}

// Same queries through the SSE2 and the AVX2 kernel: the same bits (the same per-lane
// operations in the same order).
TEST(WaveKinematicsTracker, Sse2AndAvx2KernelsAgreeBitForBit) {
  __builtin_cpu_init();
  if (!__builtin_cpu_supports("avx2")) GTEST_SKIP() << "no AVX2 on this CPU";
  WaveFieldOptions options;
  options.depth_m = 70.0;  // finite depth: the e^{−k(z+2h)} branch too
  const WaveField field(SeaState4(37), 0.4, options);
  const WaveKinematicsTracker sse2(field, 0.25, WaveKinematicsTracker::Kernel::kSse2);
  const WaveKinematicsTracker avx2(field, 0.25, WaveKinematicsTracker::Kernel::kAvx2);
  std::vector<double> a(static_cast<std::size_t>(sse2.state_size()), 0.0), b = a;
  for (int k = 0; k < 700; ++k) {
    const double t = k * kDt;
    const Point p = PathAt(t, true);
    EXPECT_EQ(sse2.Elevation_m(p.x, p.y, t, a), avx2.Elevation_m(p.x, p.y, t, b));
    const WaveKinematics wa = sse2.Kinematics(p.z, a), wb = avx2.Kinematics(p.z, b);
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(wa.velocity_m_per_s[i], wb.velocity_m_per_s[i]);
      EXPECT_EQ(wa.acceleration_m_per_s2[i], wb.acceleration_m_per_s2[i]);
    }
  }
  EXPECT_EQ(a, b);
}

TEST(WaveKinematicsTracker, RefusesMisuse) {
  const WaveField field(SeaState4(8), 0.0);
  EXPECT_THROW(WaveKinematicsTracker(field, 0.0), std::invalid_argument);
  const WaveKinematicsTracker tracker(field);
  std::vector<double> state(static_cast<std::size_t>(tracker.state_size()), 0.0);
  EXPECT_THROW(tracker.Kinematics(-1.0, state), std::invalid_argument);  // before Elevation_m
  std::vector<double> wrong(2, 0.0);
  EXPECT_THROW(tracker.Elevation_m(0, 0, 0, wrong), std::invalid_argument);
}

}  // namespace
}  // namespace ahcsim

// Heave predictor of dob_ancc_plus (docs/dob-ancc-plus.md §3): delay cancellation, noise
// rejection, online frequency identification and the fixed-point smoother, on the study's sine
// and on sea state 4, with the issue-9 MRU (200 Hz, 20 ms latency, σ 5 mm, 5 mm/s, 5 mm/s²).
#include "plugins/hydraulic/control/heave_predictor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/splitmix64.h"
#include "sea/heave_signal.h"
#include "sea/spectrum.h"

namespace ahcsim {
namespace {

// Deterministic N(0, 1) for the test: splitmix64 + Box–Muller.
struct Normal {
  std::uint64_t state;
  std::uint64_t Next() {
    const std::uint64_t z = SplitMix64(state);
    state += 0x9e3779b97f4a7c15ULL;  // splitmix64's sequence: the state advances by its increment
    return z;
  }
  double operator()() {
    const double u1 = static_cast<double>((Next() >> 11) + 1) * 0x1.0p-53;
    const double u2 = static_cast<double>(Next() >> 11) * 0x1.0p-53;
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }
};

constexpr double kPeriod_s = 0.005;  // 200 Hz MRU and controller
constexpr double kDelay_s = 0.02;    // MRU latency
constexpr double kNoise = 0.005;     // σ of heave (m), rate (m/s), accel (m/s²)
constexpr double kLead_s = 0.0175;   // a typical actuation lead beyond the latency

struct Errors {
  double rms_x = 0, max_x = 0, rms_v = 0, rms_a = 0;  // prediction at t + lead − truth
  double raw_rms_x = 0;  // newest raw heave − truth at t + lead (no compensation)
  double h0_error = 0;   // smoothed heave(0) − truth(0) at the end
  double omega0 = 0, omega1 = 0;
};

// Runs the predictor on `truth` as the MRU sees it; errors after settle_s. The first sample's
// heave noise is `first_heave_error_m` (to show the smoother removing it).
Errors RunPredictor(const HeaveSignal& truth, const HeavePredictorConfig& c,
                    double first_heave_error_m = 0.0, double lead_s = kLead_s,
                    double duration_s = 120.0, double settle_s = 20.0) {
  const HeavePredictor p(c);
  std::vector<double> s(static_cast<std::size_t>(p.state_size()));
  Normal noise{7};
  auto measure = [&](double t, double* z) {
    const HeaveSample h = truth.At(std::max(0.0, t - kDelay_s));
    z[0] = h.x_m + kNoise * noise();
    z[1] = h.v_m_per_s + kNoise * noise();
    z[2] = h.a_m_per_s2 + kNoise * noise();
  };
  const HeaveSample first = truth.At(0.0);
  p.Reset(first.x_m + first_heave_error_m, first.v_m_per_s, first.a_m_per_s2, s);
  Errors e;
  int n = 0;
  double z[3];
  const long steps = std::lround(duration_s / kPeriod_s);
  for (long k = 1; k <= steps; ++k) {
    const double t = static_cast<double>(k) * kPeriod_s;
    measure(t, z);
    p.Update(t, z[0], z[1], z[2], s);
    if (t < settle_s) continue;
    const HeaveKinematics hat = p.Predict(s, t + lead_s);
    const HeaveSample tr = truth.At(t + lead_s);
    const double ex = hat.x_m - (tr.x_m - first.x_m);
    e.rms_x += ex * ex;
    e.max_x = std::max(e.max_x, std::abs(ex));
    e.rms_v += std::pow(hat.v_m_per_s - tr.v_m_per_s, 2);
    e.rms_a += std::pow(hat.a_m_per_s2 - tr.a_m_per_s2, 2);
    e.raw_rms_x += std::pow(z[0] - tr.x_m, 2);
    ++n;
  }
  e.rms_x = std::sqrt(e.rms_x / n);
  e.rms_v = std::sqrt(e.rms_v / n);
  e.rms_a = std::sqrt(e.rms_a / n);
  e.raw_rms_x = std::sqrt(e.raw_rms_x / n);
  e.h0_error = p.InitialHeave(s) - first.x_m;
  e.omega0 = p.Omega(s, 0);
  e.omega1 = c.modes > 1 ? p.Omega(s, 1) : 0.0;
  std::printf(
      "rms x %.5f max x %.5f rms v %.5f rms a %.5f | raw rms x %.5f | h0 error %.5f | omega %.4f "
      "%.4f\n",
      e.rms_x, e.max_x, e.rms_v, e.rms_a, e.raw_rms_x, e.h0_error, e.omega0, e.omega1);
  return e;
}

TEST(HeavePredictor, CancelsTheLatencyOnTheStudysSineAndIdentifiesItsFrequency) {
  const RegularHeave sine(3.0, 10.0, 0.0);
  const Errors e = RunPredictor(sine, HeavePredictorConfig{});
  // Uncompensated, 37.5 ms at up to 1.88 m/s: A ω τ/√2 = 50 mm RMS. Measured 0.49 mm; the bound
  // (1.5 mm) leaves room for a different noise draw, not for a lost delay compensation.
  EXPECT_GT(e.raw_rms_x, 0.045);
  EXPECT_LT(e.rms_x, 0.0015);
  EXPECT_LT(e.max_x, 0.005);
  EXPECT_LT(e.rms_v, 0.005);  // below the rate sensor's own σ
  // The sine's ω = 0.6283 rad/s to 0.1 %; the second mode has nothing to fit and goes to the
  // band edge (its amplitude stays at noise level).
  EXPECT_NEAR(e.omega0, 2.0 * M_PI / 10.0, 6e-4);
}

TEST(HeavePredictor, CancelsTheLatencyInSeaState4) {
  const IrregularHeave sea(DiscretiseIttc(2.5, 8.8, 1, {}));
  const Errors e = RunPredictor(sea, HeavePredictorConfig{});
  // Measured: 0.49 mm RMS, 1.8 mm max against 14.5 mm RMS raw.
  EXPECT_GT(e.raw_rms_x, 0.010);
  EXPECT_LT(e.rms_x, 0.0015);
  EXPECT_LT(e.max_x, 0.005);
  // Both modes are identified inside the spectrum's band (0.275–2.2 rad/s).
  EXPECT_GT(e.omega0, 0.275);
  EXPECT_LT(e.omega1, 2.2);
}

TEST(HeavePredictor, OneModeIsNotEnoughForABroadbandSea) {
  // The reason for the default of two modes: one mode fits the sine (as well as two) but not
  // sea state 4 (measured 4.2 mm RMS against 0.49 mm).
  const IrregularHeave sea(DiscretiseIttc(2.5, 8.8, 1, {}));
  HeavePredictorConfig one;
  one.modes = 1;
  const Errors e1 = RunPredictor(sea, one);
  const Errors e2 = RunPredictor(sea, HeavePredictorConfig{});
  EXPECT_GT(e1.rms_x, 3.0 * e2.rms_x);
}

TEST(HeavePredictor, SmootherRemovesTheErrorOfTheFirstSample) {
  // The reference origin heave(0) is not the first (noisy) sample: the fixed-point smoother
  // re-estimates it from everything that follows. A 20 mm error on the first sample ends below
  // 2 mm (measured 0.26 mm).
  const RegularHeave sine(3.0, 10.0, 0.0);
  const Errors e = RunPredictor(sine, HeavePredictorConfig{}, 0.020);
  EXPECT_LT(std::abs(e.h0_error), 0.002);
  EXPECT_LT(e.max_x, 0.005);
}

TEST(HeavePredictor, WithoutIdentificationKeepsTheInitialFrequencies) {
  const RegularHeave sine(3.0, 10.0, 0.0);
  HeavePredictorConfig c;
  c.identify = false;
  const Errors e = RunPredictor(sine, c);
  EXPECT_EQ(e.omega0, c.initial_omega_rad_per_s[0]);
  EXPECT_EQ(e.omega1, c.initial_omega_rad_per_s[1]);
}

TEST(HeavePredictor, IdentificationMattersForLongHorizons) {
  // At AHC's ~30 ms horizon a wrong frequency costs nothing measurable (the filter's process
  // noise absorbs it); 2 s ahead it does: measured 56 mm RMS with the initial 0.6/1.2 rad/s
  // against 26 mm with the identified 0.628 rad/s.
  const RegularHeave sine(3.0, 10.0, 0.0);
  HeavePredictorConfig fixed;
  fixed.identify = false;
  const Errors with = RunPredictor(sine, HeavePredictorConfig{}, 0.0, 2.0);
  const Errors without = RunPredictor(sine, fixed, 0.0, 2.0);
  EXPECT_LT(with.rms_x, 0.035);
  EXPECT_GT(without.rms_x, 1.5 * with.rms_x);
}

TEST(HeavePredictor, CopiedStateContinuesIdentically) {
  const RegularHeave sine(3.0, 10.0, 0.3);
  const HeavePredictor p{HeavePredictorConfig{}};
  std::vector<double> a(static_cast<std::size_t>(p.state_size()));
  const HeaveSample h0 = sine.At(0);
  p.Reset(h0.x_m, h0.v_m_per_s, h0.a_m_per_s2, a);
  std::vector<double> b;
  for (int k = 1; k <= 4000; ++k) {
    const double t = k * kPeriod_s;
    const HeaveSample h = sine.At(t - kDelay_s);
    if (k == 2000) b = a;
    p.Update(t, h.x_m, h.v_m_per_s, h.a_m_per_s2, a);
    if (k >= 2000) p.Update(t, h.x_m, h.v_m_per_s, h.a_m_per_s2, b);
  }
  EXPECT_EQ(a, b);
}

TEST(HeavePredictor, RefusesABadConfigurationByName) {
  auto message = [](const HeavePredictorConfig& c) {
    try {
      HeavePredictor p(c);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  HeavePredictorConfig c;
  c.modes = 3;
  EXPECT_NE(message(c).find("predictor.modes"), std::string::npos);
  c = {};
  c.heave_noise_std_m = 0.0;
  EXPECT_NE(message(c).find("predictor.heave_noise_std_m"), std::string::npos);
  c = {};
  c.id_period_s = 2.0;  // 2 s · 3 rad/s > π
  EXPECT_NE(message(c).find("predictor.id_period_s"), std::string::npos);
  c = {};
  c.initial_omega_rad_per_s = {5.0, 1.0};
  EXPECT_NE(message(c).find("predictor.initial_omega_rad_per_s[0]"), std::string::npos);
}

}  // namespace
}  // namespace ahcsim

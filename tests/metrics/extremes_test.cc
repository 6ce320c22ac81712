// Extreme-value statistics (src/metrics/peaks.h, src/metrics/extremes.h, docs/extremes.md): the
// peak definition, the Weibull maximum-likelihood fit against an independent reference, the
// 3-hour MPM of a narrow-band Gaussian process against its closed form, the delta-method
// confidence interval against a Monte Carlo spread, the minimum-peaks rule and determinism.
#include "metrics/extremes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "io/splitmix64.h"
#include "metrics/peaks.h"

namespace {

using ahcsim::EstimateExtremes;
using ahcsim::ExtremeEstimate;
using ahcsim::FitWeibull;
using ahcsim::PeakSet;
using ahcsim::TurningPointRecorder;

constexpr double kPi = 3.14159265358979323846;

// Counter-based uniform in (0, 1): splitmix64 of (seed, k), as the sea's draws (docs/sea.md).
double Uniform(std::uint64_t seed, std::uint64_t k) {
  using ahcsim::SplitMix64;
  return (static_cast<double>(SplitMix64(SplitMix64(seed) ^ k) >> 11) + 0.5) * 0x1.0p-53;
}

PeakSet PeaksOf(const std::vector<double>& x, double dt_s, double hysteresis = 1e-9) {
  TurningPointRecorder tp(hysteresis);
  for (const double v : x) tp.Add(v);
  return ahcsim::PeaksAboveMean(tp.TurningPoints(), tp.mean(), tp.sigma(),
                                static_cast<double>(x.size()) * dt_s);
}

// The definition on a hand-made record: turning points 0, 3, −1, 2, 1.5, 2.5, −2, 4, −1 with
// mean 0.5 (set by hand) up-cross at 0→3, −1→2, −2→4: whole cycles [3, −1] and [2, 1.5, 2.5, −2]
// give the peaks 3 and 2.5 (the second cycle's two maxima are one peak); the part after the
// last up-crossing is not a cycle.
TEST(Peaks, LargestValueBetweenSuccessiveUpCrossingsOfTheMean) {
  const std::vector<double> tp{0, 3, -1, 2, 1.5, 2.5, -2, 4, -1};
  const PeakSet p = ahcsim::PeaksAboveMean(tp, 0.5, 1.0, 10.0);
  EXPECT_EQ(p.up_crossings, 3);
  ASSERT_EQ(p.excursions.size(), 2u);
  EXPECT_DOUBLE_EQ(p.excursions[0], 2.5);
  EXPECT_DOUBLE_EQ(p.excursions[1], 2.0);
  // Troughs: down-crossings 3→−1, 2.5→−2, 4→−1: minima −1 (cycle 1, the 1.5 is not below the
  // mean) and −2, as excursions 1.5 and 2.5 below the mean.
  const PeakSet t = ahcsim::TroughsBelowMean(tp, 0.5, 1.0, 10.0);
  EXPECT_EQ(t.up_crossings, 3);
  ASSERT_EQ(t.excursions.size(), 2u);
  EXPECT_DOUBLE_EQ(t.excursions[0], 1.5);
  EXPECT_DOUBLE_EQ(t.excursions[1], 2.5);
}

// Ripple smaller than the hysteresis band is no turning point; a reversal of the band is.
TEST(Peaks, HysteresisDropsRippleBelowTheBand) {
  TurningPointRecorder tp(0.1);
  for (const double x : {0.0, 1.0, 0.95, 1.02, 0.5, 0.55, 0.0, 0.3}) tp.Add(x);
  const std::vector<double> points = tp.TurningPoints();
  // 0 (start), 1.02 (the 0.05 dip is ripple), 0.0 (the 0.05 bump is ripple), 0.3 (open).
  ASSERT_EQ(points.size(), 4u);
  EXPECT_DOUBLE_EQ(points[0], 0.0);
  EXPECT_DOUBLE_EQ(points[1], 1.02);
  EXPECT_DOUBLE_EQ(points[2], 0.0);
  EXPECT_DOUBLE_EQ(points[3], 0.3);
}

// Reference: the root of eq. 4 for these ten values by scipy.optimize.brentq (xtol 1e-15),
// β = 2.10706053714487, α = 1.3880273235470557 from eq. 3; scipy.stats.weibull_min.fit(floc=0),
// a general likelihood optimiser that does not use eq. 4, gives 2.10707596 and 1.38803525
// (its optimiser stops within about 1e-5).
TEST(WeibullFit, MatchesAnIndependentMaximumLikelihoodReference) {
  const std::vector<double> y{0.31, 0.52, 0.77, 0.94, 1.08, 1.21, 1.46, 1.63, 1.90, 2.45};
  std::string why;
  const auto fit = FitWeibull(y, &why);
  ASSERT_TRUE(fit) << why;
  EXPECT_NEAR(fit->shape, 2.10706053714487, 1e-10);  // bisection to 1e-16 of ln β
  EXPECT_NEAR(fit->scale, 1.3880273235470557, 1e-10);
  EXPECT_NEAR(fit->shape, 2.10707596, 3e-5);
  EXPECT_NEAR(fit->scale, 1.38803525, 3e-5);
}

TEST(WeibullFit, EqualPeaksHaveNoDistribution) {
  std::string why;
  EXPECT_FALSE(FitWeibull(std::vector<double>(50, 1.7), &why));
  EXPECT_NE(why.find("distinct"), std::string::npos) << why;
  // A sine's peaks, equal to 1e-9: the shape would exceed 1000.
  std::vector<double> y;
  for (int i = 0; i < 50; ++i) y.push_back(1.0 + 1e-9 * (i % 3));
  EXPECT_FALSE(FitWeibull(y, &why));
  EXPECT_NE(why.find("regular"), std::string::npos) << why;
}

// A narrow-band Gaussian process: 64 equal components, frequencies uniform in ω0 ± 3 %, random
// phases, σ = 1. Its peaks are Rayleigh, so the 3-hour MPM is σ√(2 ln N), N = 10800 s / T_z,
// T_z = 2π√(m0/m2) (docs/extremes.md eq. 9). Four 3-hour records (seeds) are pooled: ~4300
// peaks, for which eq. 7 gives a standard error of 1.2 % on the MPM; the band is 3 % (2.5
// standard errors). Sampling at 0.1 s lowers a 10 s peak by (ω dt)²/8 = 0.05 % at most.
// Measured: MPM 3.746 against 3.737 (+0.24 %), Rayleigh 3.730, shape 1.991.
TEST(Extremes, NarrowBandGaussianMpmMatchesTheRayleighClosedForm) {
  const double omega0 = 2 * kPi / 10.0, dt = 0.1;
  const int components = 64;
  const auto n_samples = static_cast<std::size_t>(10800.0 / dt);
  std::vector<PeakSet> records;
  double m2 = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    std::vector<double> w(components), phase(components);
    const double a = std::sqrt(2.0 / components);  // Σ a²/2 = 1
    for (int k = 0; k < components; ++k) {
      w[k] = omega0 * (0.97 + 0.06 * Uniform(seed, 2 * k));
      phase[k] = 2 * kPi * Uniform(seed, 2 * k + 1);
      if (seed == 1) m2 += a * a / 2 * w[k] * w[k];
    }
    std::vector<double> x(n_samples);
    for (std::size_t i = 0; i < n_samples; ++i) {
      const double t = dt * static_cast<double>(i);
      double s = 0;
      for (int k = 0; k < components; ++k) s += a * std::cos(w[k] * t + phase[k]);
      x[i] = s;
    }
    records.push_back(PeaksOf(x, dt));
  }
  const double tz = 2 * kPi * std::sqrt(1.0 / m2);
  const double closed_form = std::sqrt(2.0 * std::log(10800.0 / tz));
  const ExtremeEstimate e = EstimateExtremes(ahcsim::PoolPeaks(records), +1);
  ASSERT_EQ(e.status, "ok");
  ASSERT_TRUE(e.mpm && e.fit && e.rayleigh_mpm);
  std::printf(
      "closed form %.4f, Weibull MPM %.4f [%.4f, %.4f], Rayleigh %.4f, shape %.4f, "
      "T_z %.3f s (theory %.3f s), %lld peaks\n",
      closed_form, *e.mpm, *e.ci_low, *e.ci_high, *e.rayleigh_mpm, e.fit->shape,
      e.zero_crossing_period_s, tz, static_cast<long long>(e.peak_count));
  EXPECT_NEAR(*e.mpm / closed_form, 1.0, 0.03);
  EXPECT_NEAR(*e.rayleigh_mpm / closed_form, 1.0, 0.01);  // σ and T_z of the record only
  EXPECT_NEAR(e.fit->shape, 2.0, 0.1);                    // Rayleigh: β = 2 (eq. 6: sd 0.024)
  EXPECT_NEAR(e.zero_crossing_period_s / tz, 1.0, 0.01);
  // Tail check: for the Rayleigh record the fit's most probable largest of its own 4300 peaks
  // lies near the largest observed. The sample maximum scatters by (π/√6)σ/√(2 ln n) = 0.31σ,
  // 8 % of 4.1σ, at one standard deviation: band 25 %. Measured 0.891.
  ASSERT_TRUE(e.record_mpm);
  EXPECT_NEAR(*e.record_mpm / e.peak_max, 1.0, 0.25);
  EXPECT_LT(*e.ci_low, *e.mpm);
  EXPECT_GT(*e.ci_high, *e.mpm);
}

// Eq. 7 against the spread it predicts: 400 samples of 200 Weibull peaks (β = 2, α = √2),
// N = 1000. The sample standard deviation of ln(MPM excursion) over 400 fits carries 3.5 %
// sampling error (1/√(2·400)) and the MLE's small-sample bias ~1 %: band 12 %.
TEST(Extremes, DeltaMethodStandardErrorMatchesTheMonteCarloSpread) {
  const double beta = 2.0, alpha = std::sqrt(2.0), storm = 1000.0;
  const int n = 200, replicas = 400;
  double sum = 0, sq = 0;
  for (int r = 0; r < replicas; ++r) {
    std::vector<double> y(n);
    for (int i = 0; i < n; ++i)
      y[i] = alpha * std::pow(-std::log(Uniform(1000 + r, i)), 1.0 / beta);
    std::string why;
    const auto fit = FitWeibull(y, &why);
    ASSERT_TRUE(fit) << why;
    const double l = std::log(fit->scale) + std::log(std::log(storm)) / fit->shape;
    sum += l;
    sq += l * l;
  }
  const double sd = std::sqrt((sq - sum * sum / replicas) / (replicas - 1));
  const double predicted = ahcsim::LogMpmStandardError({beta, alpha}, n, storm);
  std::printf("sd of ln MPM: Monte Carlo %.5f, eq. 7 %.5f\n", sd, predicted);
  EXPECT_NEAR(sd / predicted, 1.0, 0.12);
}

TEST(Extremes, BelowTheMinimumNumberOfPeaksNoFitIsReported) {
  PeakSet p;
  for (int i = 0; i < ahcsim::kMinPeaksForFit - 1; ++i) p.excursions.push_back(1.0 + 0.1 * i);
  p.up_crossings = ahcsim::kMinPeaksForFit;
  p.record_s = 300;
  p.sigma = 0.7;
  const ExtremeEstimate e = EstimateExtremes(p, +1);
  EXPECT_FALSE(e.fit);
  EXPECT_FALSE(e.mpm);
  EXPECT_FALSE(e.ci_low);
  EXPECT_FALSE(e.rayleigh_mpm);
  EXPECT_NE(e.status.find("too few peaks"), std::string::npos) << e.status;
  EXPECT_EQ(e.peak_count, ahcsim::kMinPeaksForFit - 1);  // the peaks are still reported
  p.excursions.push_back(4.0);
  EXPECT_EQ(EstimateExtremes(p, +1).status, "ok");
}

// Troughs mirror peaks: the same excursions below the mean give the MPM and interval mirrored.
TEST(Extremes, TroughsMirrorPeaks) {
  PeakSet p;
  for (int i = 0; i < 100; ++i) p.excursions.push_back(std::sqrt(-2 * std::log(Uniform(5, i))));
  p.up_crossings = 101;
  p.record_s = 1010;
  p.mean = 3.0;
  p.sigma = 1.0;
  const ExtremeEstimate up = EstimateExtremes(p, +1), down = EstimateExtremes(p, -1);
  ASSERT_TRUE(up.mpm && down.mpm);
  EXPECT_DOUBLE_EQ(*up.mpm - 3.0, 3.0 - *down.mpm);
  EXPECT_DOUBLE_EQ(*up.ci_high - 3.0, 3.0 - *down.ci_low);
  EXPECT_DOUBLE_EQ(*up.ci_low - 3.0, 3.0 - *down.ci_high);
}

TEST(Extremes, DeterministicBitForBit) {
  std::vector<double> x(20000);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double t = 0.1 * static_cast<double>(i);
    x[i] = std::sin(0.7 * t) + 0.6 * std::sin(0.83 * t + Uniform(3, 0));
  }
  const ExtremeEstimate a = EstimateExtremes(PeaksOf(x, 0.1), +1);
  const ExtremeEstimate b = EstimateExtremes(PeaksOf(x, 0.1), +1);
  ASSERT_TRUE(a.mpm && b.mpm);
  EXPECT_EQ(*a.mpm, *b.mpm);
  EXPECT_EQ(*a.ci_low, *b.ci_low);
  EXPECT_EQ(*a.ci_high, *b.ci_high);
  EXPECT_EQ(a.fit->shape, b.fit->shape);
}

}  // namespace

// Spectral periods: closed forms, the PM limit of JONSWAP, and DNV-RP-C205's fitted ratios.
#include "sea/spectral_periods.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "sea/spectrum.h"

namespace ahcsim {
namespace {

// Moments of a spectrum by brute-force quadrature over ω (an independent check of the
// t-substitution): m_n = ∫ ω^n S(ω) dω on [0.05, 60] rad/s with n midpoints.
template <class S>
SpectralPeriods BruteForce(const S& spectrum, int n) {
  double m0 = 0, m1 = 0, m2 = 0, peak = 0, omega_peak = 0;
  const double lo = 0.05, hi = 60.0, h = (hi - lo) / n;
  for (int i = 0; i < n; ++i) {
    const double w = lo + (i + 0.5) * h;
    const double s = spectrum(w);
    m0 += s * h;
    m1 += w * s * h;
    m2 += w * w * s * h;
    if (s > peak) {
      peak = s;
      omega_peak = w;
    }
  }
  const double two_pi = 2 * std::numbers::pi;
  return {two_pi / omega_peak, two_pi * m0 / m1, two_pi * std::sqrt(m0 / m2)};
}

TEST(SpectralPeriods, IttcClosedFormMatchesQuadrature) {
  const SpectralPeriods p = IttcPeriods(8.8);
  // Closed forms of the header: Tz = 2π T1/(691π)^¼, Tp = 2π T1/(4·691/5)^¼.
  EXPECT_NEAR(p.Tz_s / 8.8, 0.92050, 1e-5);
  EXPECT_NEAR(p.Tp_s / 8.8, 1.29580, 1e-5);
  EXPECT_NEAR(p.T1_s / 8.8, 1.00006, 1e-5);
  const SpectralPeriods q =
      BruteForce([](double w) { return IttcSpectrum_m2s(w, 2.5, 8.8); }, 2000000);
  // Quadrature truncates the ω⁻⁵ tail above 60 rad/s (m2 loses ~1e-5 relative) and finds the
  // peak to within one 3e-5 rad/s bin.
  EXPECT_NEAR(q.Tz_s, p.Tz_s, 1e-4 * p.Tz_s);
  EXPECT_NEAR(q.T1_s, p.T1_s, 1e-5 * p.T1_s);
  EXPECT_NEAR(q.Tp_s, p.Tp_s, 1e-4 * p.Tp_s);
}

TEST(SpectralPeriods, JonswapWithGammaOneIsPiersonMoskowitz) {
  const SpectralPeriods p = JonswapPeriods(10.0, 1.0);
  // Tz/Tp = sqrt(0.2 / (¼ √(π/1.25))) exactly for PM; the ITTC form is PM too.
  EXPECT_NEAR(p.Tz_s / 10.0, std::sqrt(0.2 / (0.25 * std::sqrt(std::numbers::pi / 1.25))), 1e-9);
  const SpectralPeriods ittc = IttcPeriods(8.8);
  EXPECT_NEAR(p.Tz_s / p.Tp_s, ittc.Tz_s / ittc.Tp_s, 1e-6);
}

TEST(SpectralPeriods, JonswapMatchesQuadratureAndDnvFittedRatios) {
  for (const double gamma : {1.0, 2.0, 3.3, 5.0, 7.0}) {
    const SpectralPeriods p = JonswapPeriods(9.0, gamma);
    const double c = JonswapNormalisation(gamma);
    // 3e-4 rad/s bins resolve the γ peak (width about 0.05 rad/s at Tp = 9 s) far below 1e-4.
    const SpectralPeriods q =
        BruteForce([&](double w) { return JonswapSpectrum_m2s(w, 2.5, 9.0, gamma, c); }, 200000);
    EXPECT_NEAR(q.Tz_s, p.Tz_s, 1e-4 * p.Tz_s) << gamma;
    EXPECT_NEAR(q.T1_s, p.T1_s, 1e-4 * p.T1_s) << gamma;
    // DNV-RP-C205's fits (valid for 1 <= γ < 7): Tz/Tp = 0.6673 + 0.05037γ − 0.006230γ² +
    // 0.0003341γ³ and T1/Tp = 0.7303 + 0.04936γ − 0.006556γ² + 0.0003610γ³. Fitted curves,
    // so they agree to about 0.5 %.
    const double tz_fit =
        0.6673 + 0.05037 * gamma - 0.006230 * gamma * gamma + 0.0003341 * gamma * gamma * gamma;
    const double t1_fit =
        0.7303 + 0.04936 * gamma - 0.006556 * gamma * gamma + 0.0003610 * gamma * gamma * gamma;
    EXPECT_NEAR(p.Tz_s / 9.0, tz_fit, 0.005 * tz_fit) << gamma;
    EXPECT_NEAR(p.T1_s / 9.0, t1_fit, 0.005 * t1_fit) << gamma;
  }
}

TEST(SpectralPeriods, RefusesNonPositivePeriodsAndGammaOutOfRange) {
  EXPECT_THROW(IttcPeriods(0), std::invalid_argument);
  EXPECT_THROW(JonswapPeriods(-1, 3.3), std::invalid_argument);
  EXPECT_THROW(JonswapPeriods(9, 0.5), std::invalid_argument);
  EXPECT_THROW(JonswapPeriods(9, 21), std::invalid_argument);
}

}  // namespace
}  // namespace ahcsim

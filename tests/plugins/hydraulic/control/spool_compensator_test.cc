// Spool step of dob_ancc_plus (docs/dob-ancc-plus.md §6): the sampled spool model (eq. S2), the
// reference model it enforces (eq. S3) and its lag (eq. S4), against a finely integrated spool.
#include "plugins/hydraulic/control/spool_compensator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace ahcsim {
namespace {

constexpr double kT = 0.005;
const double kOmega = 2.0 * M_PI * 15.0;
constexpr double kZeta = 0.7;

// The plant's spool over `duration_s` with u held: RK4, 100 substeps per hold (error ~1e-12).
void AdvanceSpool(double u, double* x, double* w, double duration_s = kT) {
  const int n = static_cast<int>(std::lround(100 * duration_s / kT));
  const double h = duration_s / n;
  auto f = [&](double xs, double ws, double* dx, double* dw) {
    *dx = ws;
    *dw = kOmega * kOmega * (u - xs) - 2.0 * kZeta * kOmega * ws;
  };
  for (int i = 0; i < n; ++i) {
    double k1x, k1w, k2x, k2w, k3x, k3w, k4x, k4w;
    f(*x, *w, &k1x, &k1w);
    f(*x + 0.5 * h * k1x, *w + 0.5 * h * k1w, &k2x, &k2w);
    f(*x + 0.5 * h * k2x, *w + 0.5 * h * k2w, &k3x, &k3w);
    f(*x + h * k3x, *w + h * k3w, &k4x, &k4w);
    *x += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
    *w += h / 6.0 * (k1w + 2.0 * k2w + 2.0 * k3w + k4w);
  }
}

struct Response {
  double gain, delay_s;
};

// Spool position against α3 = 0.1 sin(2π f t), fundamental by correlation over 100 s.
Response Measure(const SpoolCompensator& sc, double f_Hz, bool compensate) {
  std::vector<double> s(SpoolCompensator::kStateSize);
  sc.Reset(0.0, s);
  double x = 0.0, w = 0.0;
  std::complex<double> in = 0.0, out = 0.0;
  const int n = 16000;  // 80 s; the second half (20 cycles at 0.5 Hz) is correlated
  for (int k = 0; k < n; ++k) {
    const double t = k * kT;
    const double a3 = 0.1 * std::sin(2 * M_PI * f_Hz * t);
    const double u = compensate ? sc.Command(a3, kT, s) : a3;
    // Sample the continuous spool at the hold's midpoint and end, against α3 at those times.
    double xm = x, wm = w;
    AdvanceSpool(u, &xm, &wm, 0.5 * kT);
    AdvanceSpool(u, &x, &w);
    if (k > n / 2) {
      for (const auto& [frac, xs] : {std::pair{0.5, xm}, std::pair{1.0, x}}) {
        const double tt = t + frac * kT;
        const std::complex<double> e = std::exp(std::complex<double>(0, -2 * M_PI * f_Hz * tt));
        in += 0.1 * std::sin(2 * M_PI * f_Hz * tt) * e;
        out += xs * e;
      }
    }
  }
  const std::complex<double> g = out / in;
  return {std::abs(g), -std::arg(g) / (2 * M_PI * f_Hz)};
}

SpoolCompensatorConfig Config(double pole) {
  SpoolCompensatorConfig c;
  c.spool_natural_frequency_rad_per_s = kOmega;
  c.spool_damping_ratio = kZeta;
  c.pole = pole;
  return c;
}

TEST(SpoolCompensator, SampledModelMatchesTheIntegratedSpool) {
  // With p = 0 the command is the deadbeat inverse that keeps the sampling zero: at the sample
  // instants the spool then equals (b1 α3[k−1] + b2 α3[k−2])/(b1 + b2), a weighted mean of the
  // last two demands. A constant demand is therefore reached exactly two samples later — a test
  // of a1, a2, b1, b2 (eq. S2) against the integrated spool.
  const SpoolCompensator sc(Config(0.0));
  std::vector<double> s(SpoolCompensator::kStateSize);
  sc.Reset(0.0, s);
  double x = 0.0, w = 0.0;
  for (int k = 0; k < 6; ++k) {
    AdvanceSpool(sc.Command(0.05, kT, s), &x, &w);
    if (k >= 1) {
      EXPECT_NEAR(x, 0.05, 1e-9) << "sample " << k + 1;
    }
  }
}

TEST(SpoolCompensator, LagMatchesEquationS4AndIsShorterThanTheSpoolsOwn) {
  const double uncompensated_s = 2.0 * kZeta / kOmega + 0.5 * kT;  // 17.35 ms
  for (const double p : {0.5, 0.3}) {
    const SpoolCompensator sc(Config(p));
    const Response r = Measure(sc, 0.5, true);
    EXPECT_NEAR(r.gain, 1.0, 2e-3) << p;
    EXPECT_NEAR(r.delay_s, sc.Lag_s(kT), 2e-4) << p;  // 0.2 ms: phase estimate resolution
  }
  const Response raw = Measure(SpoolCompensator(Config(0.3)), 0.5, false);
  EXPECT_NEAR(raw.delay_s, uncompensated_s, 3e-4);
  // p = 0.3: 11.5 ms against 17.35 ms uncompensated, for a Nyquist gain of 5.2.
  EXPECT_LT(SpoolCompensator(Config(0.3)).Lag_s(kT), 0.7 * uncompensated_s);
  EXPECT_NEAR(SpoolCompensator(Config(0.3)).NyquistGain(kT), 5.2, 0.1);
}

TEST(SpoolCompensator, CommandStaysWithinTheLimit) {
  SpoolCompensatorConfig c = Config(0.0);
  c.limit = 0.8;
  const SpoolCompensator sc(c);
  std::vector<double> s(SpoolCompensator::kStateSize);
  sc.Reset(0.0, s);
  for (int k = 0; k < 100; ++k) {
    const double u = sc.Command(k % 20 < 10 ? 0.8 : -0.8, kT, s);
    EXPECT_LE(std::abs(u), 0.8);
  }
}

TEST(SpoolCompensator, RefusesABadConfigurationByName) {
  SpoolCompensatorConfig c = Config(1.0);
  try {
    SpoolCompensator sc(c);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("spool_pole"), std::string::npos);
  }
}

}  // namespace
}  // namespace ahcsim

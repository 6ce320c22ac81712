// The datasheet spool in closed form (spool_response.h): one ZOH step against a fine
// integration of eq. S1, the steady state, and stepping in pieces equals one step.
#include "plugins/hydraulic/control/spool_response.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ahcsim {
namespace {

constexpr double kOmega = 2.0 * M_PI * 15.0;

// Eq. S1 integrated with RK4 at 1 µs from (x, v) with u held.
void Integrate(double zeta, double u, double t_s, double* x, double* v) {
  const double h = 1e-6;
  const auto f = [&](double xx, double vv, double* dx, double* dv) {
    *dx = vv;
    *dv = kOmega * kOmega * (u - xx) - 2.0 * zeta * kOmega * vv;
  };
  for (int k = 0; k < static_cast<int>(std::lround(t_s / h)); ++k) {
    double k1x, k1v, k2x, k2v, k3x, k3v, k4x, k4v;
    f(*x, *v, &k1x, &k1v);
    f(*x + 0.5 * h * k1x, *v + 0.5 * h * k1v, &k2x, &k2v);
    f(*x + 0.5 * h * k2x, *v + 0.5 * h * k2v, &k3x, &k3v);
    f(*x + h * k3x, *v + h * k3v, &k4x, &k4v);
    *x += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
    *v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
  }
}

TEST(SpoolResponse, ZohStepMatchesIntegrationForEveryDamping) {
  for (double zeta : {0.3, 0.7, 1.0, 2.0}) {
    double x = 0.2, v = -3.0, xr = 0.2, vr = -3.0;
    AdvanceSpool(kOmega, zeta, 0.6, 0.005, &x, &v);
    Integrate(zeta, 0.6, 0.005, &xr, &vr);
    // RK4 at 1 µs is exact to ~1e-12 here; the closed form to rounding.
    EXPECT_NEAR(x, xr, 1e-9) << zeta;
    EXPECT_NEAR(v, vr, 1e-7) << zeta;
  }
}

TEST(SpoolResponse, SettlesOnTheCommandAndStepsCompose) {
  double x = 0.0, v = 0.0;
  for (int k = 0; k < 1000; ++k) AdvanceSpool(kOmega, 0.7, -0.4, 1e-3, &x, &v);
  EXPECT_NEAR(x, -0.4, 1e-12);  // 1 s is 66 time constants of 1/(ζω)
  EXPECT_NEAR(v, 0.0, 1e-9);
  double a = 0.1, av = 0.0, b = 0.1, bv = 0.0;
  AdvanceSpool(kOmega, 0.7, 1.0, 0.01, &a, &av);
  for (int k = 0; k < 10; ++k) AdvanceSpool(kOmega, 0.7, 1.0, 0.001, &b, &bv);
  EXPECT_NEAR(a, b, 1e-12);  // exact discretisation: the semigroup property
  EXPECT_NEAR(av, bv, 1e-9);
}

}  // namespace
}  // namespace ahcsim

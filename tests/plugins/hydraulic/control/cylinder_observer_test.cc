// Extended-state observer of dob_ancc_plus (docs/dob-ancc-plus.md §4): pole placement of the
// current estimator and convergence on the quantised stroke.
#include "plugins/hydraulic/control/cylinder_observer.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

namespace ahcsim {
namespace {

// Characteristic polynomial of (I − L H) Φ evaluated at z, by the 3×3 determinant.
double CharPoly(double T, const double L[3], double z) {
  const double Phi[3][3] = {{1, T, 0.5 * T * T}, {0, 1, T}, {0, 0, 1}};
  double M[3][3];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) M[r][c] = (r == c ? z : 0.0) - (Phi[r][c] - L[r] * Phi[0][c]);
  return M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) -
         M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
         M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]);
}

TEST(CylinderObserver, AllThreeErrorPolesSitAtTheDesignedPole) {
  // det(zI − (I − LH)Φ) = (z − p)³ at any z; checked at four points, for 200 Hz and 1 kHz.
  for (const double T : {0.005, 0.001}) {
    const double p = std::exp(-15.0 * T);
    double L[3];
    CurrentEstimatorGains(T, p, L);
    for (const double z : {-1.0, 0.0, 0.5, 2.0})
      EXPECT_NEAR(CharPoly(T, L, z), std::pow(z - p, 3), 1e-12) << "T " << T << " z " << z;
  }
}

TEST(CylinderObserver, ConvergesToAnUnknownConstantForceFromTheQuantisedStroke) {
  // Plant: m ẍ = F_known + d with d = 5 kN unknown, F_known a slow sine the observer is told;
  // stroke quantised at 0.1 mm and sampled at 200 Hz.
  const double m = 55000.0, d = 5000.0, T = 0.005, q = 1e-4;
  const CylinderObserver obs(m, 15.0);
  std::vector<double> s(CylinderObserver::kStateSize);
  double x = 0.0, v = 0.5;
  obs.Reset(0.0, 0.0, s);
  double max_v_err = 0.0, max_d_err = 0.0;
  for (int k = 1; k <= 4000; ++k) {
    const double t = (k - 1) * T;
    const double F = 2e4 * std::sin(0.6 * t);
    obs.SetKnownForce(F, s);
    const double a = (F + d) / m;  // constant over the hold, exact integration
    x += v * T + 0.5 * a * T * T;
    v += a * T;
    const CylinderEstimate e = obs.Update(q * std::round(x / q), T, s);
    if (k * T > 10.0) {  // 150 time constants of 1/ω_o
      max_v_err = std::max(max_v_err, std::abs(e.v_m_per_s - v));
      max_d_err = std::max(max_d_err, std::abs(e.d_N - d));
    }
  }
  // Quantisation noise only (uniform, σ = q/√12 = 29 µm): measured 0.53 mm/s and 135 N. The
  // bounds (2 mm/s, 1 kN = 2 % of the weight) are what the controller needs, not the measured
  // values: a lost pole placement shows as errors of the size of the signals.
  std::printf("max |v error| %.5f m/s, max |d error| %.1f N\n", max_v_err, max_d_err);
  EXPECT_LT(max_v_err, 2e-3);
  EXPECT_LT(max_d_err, 1000.0);
}

TEST(CylinderObserver, RefusesANonPositiveBandwidth) {
  EXPECT_THROW(CylinderObserver(5e4, 0.0), std::invalid_argument);
  EXPECT_THROW(CylinderObserver(5e4, NAN), std::invalid_argument);
}

}  // namespace
}  // namespace ahcsim

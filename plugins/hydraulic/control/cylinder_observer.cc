#include "plugins/hydraulic/control/cylinder_observer.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace ahcsim {
namespace {

enum Slot : int { kX = 0, kV, kDelta, kKnownAccel };

}  // namespace

// Ackermann for the pair (Φ, HΦ): L = α(Φ) O⁻¹ e3 with O = [HΦ; HΦ²; HΦ³] and α(z) = (z − p)³.
// Φ = I + N with N nilpotent, so HΦ^k = [1, kT, k²T²/2] and α(Φ) = (1−p)³ I + 3(1−p)² N +
// 3(1−p) N².
void CurrentEstimatorGains(double T, double p, double L[3]) {
  // w = O⁻¹ e3, O rows [1, kT, k²T²/2], k = 1..3: solved by hand (Vandermonde-like).
  // O = [[1, T, T²/2], [1, 2T, 2T²], [1, 3T, 9T²/2]]; third column of O⁻¹:
  const double w0 = 1.0, w1 = -1.5 / T, w2 = 1.0 / (T * T);
  // check: row1·w = 1 − 1.5 + 0.5 = 0; row2·w = 1 − 3 + 2 = 0; row3·w = 1 − 4.5 + 4.5 = 1.
  const double a = 1.0 - p;
  const double a3 = a * a * a, a2 = 3.0 * a * a, a1 = 3.0 * a;
  // α(Φ) = a3 I + a2 N + a1 N², N = [[0, T, T²/2], [0, 0, T], [0, 0, 0]], N² = [[0, 0, T²], 0, 0].
  L[0] = a3 * w0 + a2 * (T * w1 + 0.5 * T * T * w2) + a1 * T * T * w2;
  L[1] = a3 * w1 + a2 * T * w2;
  L[2] = a3 * w2;
}

CylinderObserver::CylinderObserver(double mass_kg, double bandwidth_rad_per_s)
    : mass_kg_(mass_kg), bandwidth_rad_per_s_(bandwidth_rad_per_s) {
  if (!(std::isfinite(bandwidth_rad_per_s) && bandwidth_rad_per_s > 0.0))
    throw std::invalid_argument("observer_bandwidth_rad_per_s = " +
                                std::to_string(bandwidth_rad_per_s) + ": must be finite and > 0");
}

void CylinderObserver::Reset(double stroke_m, double rate_m_per_s, std::span<double> s) const {
  s[kX] = stroke_m;
  s[kV] = rate_m_per_s;
  s[kDelta] = 0.0;
  s[kKnownAccel] = 0.0;
}

void CylinderObserver::SetKnownForce(double force_N, std::span<double> s) const {
  s[kKnownAccel] = force_N / mass_kg_;
}

CylinderEstimate CylinderObserver::Update(double stroke_m, double T, std::span<double> s) const {
  // Predict over T with the known acceleration and the disturbance held (eq. O1 discretised).
  const double a = s[kKnownAccel] + s[kDelta];
  const double x = s[kX] + T * s[kV] + 0.5 * T * T * a;
  const double v = s[kV] + T * a;
  const double p = std::exp(-bandwidth_rad_per_s_ * T);
  double L[3];
  CurrentEstimatorGains(T, p, L);
  const double e = stroke_m - x;
  s[kX] = x + L[0] * e;
  s[kV] = v + L[1] * e;
  s[kDelta] += L[2] * e;
  return Estimate(s);
}

CylinderEstimate CylinderObserver::Estimate(std::span<const double> s) const {
  return {s[kX], s[kV], mass_kg_ * s[kDelta]};
}

}  // namespace ahcsim

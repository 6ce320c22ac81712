#include "plugins/hydraulic/control/spool_compensator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "plugins/hydraulic/control/spool_response.h"

namespace ahcsim {
namespace {

enum Slot : int { kU1 = 0, kU2, kAlpha1, kAlpha2 };

[[noreturn]] void Refuse(const char* field, double v, const char* rule) {
  throw std::invalid_argument(std::string(field) + " = " + std::to_string(v) + ": " + rule);
}

}  // namespace

SpoolCompensator::SpoolCompensator(const SpoolCompensatorConfig& c) : c_(c) {
  if (!(std::isfinite(c.spool_natural_frequency_rad_per_s) &&
        c.spool_natural_frequency_rad_per_s > 0.0))
    Refuse("spool_natural_frequency", c.spool_natural_frequency_rad_per_s, "must be > 0");
  if (!(std::isfinite(c.spool_damping_ratio) && c.spool_damping_ratio > 0.0))
    Refuse("spool_damping_ratio", c.spool_damping_ratio, "must be > 0");
  if (!(c.pole >= 0.0 && c.pole < 1.0)) Refuse("spool_pole", c.pole, "must lie in [0, 1)");
  if (!(c.limit > 0.0 && c.limit <= 1.0)) Refuse("spool_limit", c.limit, "must lie in (0, 1]");
}

// ZOH sampling of eq. S1: Φ = e^{AT}, Γ = ∫e^{As}B ds; G(z) = C (zI − Φ)⁻¹ Γ.
// With the step response (x_s, v_s) at T: Γ = (x_s, v_s); the columns of Φ follow from the
// free responses, Φ = [[1 − x_s + ..]] — computed here from A = [[0, 1], [−ω², −2ζω]]:
// Φ = I + A·M where M = ∫₀ᵀ e^{As} ds, and Γ = M B, B = (0, ω²), so M's second column is Γ/ω².
SpoolCompensator::Sampled SpoolCompensator::Discretise(double T) const {
  const double w = c_.spool_natural_frequency_rad_per_s, z = c_.spool_damping_ratio;
  double xs, vs;
  SpoolStepResponse(w, z, T, &xs, &vs);
  const double g0 = xs, g1 = vs;  // Γ
  // M e2 = Γ/ω²; A M = Φ − I. A e2-column: A (Γ/ω²) = (Φ − I) e2 => Φ e2 = e2 + A Γ/ω².
  const double m02 = g0 / (w * w), m12 = g1 / (w * w);
  const double phi01 = m12;                                       // row 0 of A = (0, 1)
  const double phi11 = 1.0 + (-w * w * m02 - 2.0 * z * w * m12);  // row 1 of A
  // Φ e1: the free response from (1, 0) = 1 − step response shifted: x(T) = 1 − x_s, and
  // v(T) = −v_s (the step response of the offset).
  const double phi00 = 1.0 - xs, phi10 = -vs;
  Sampled s;
  s.a1 = -(phi00 + phi11);
  s.a2 = phi00 * phi11 - phi01 * phi10;
  // G(z) = [Γ0 z + (phi01 Γ1 − phi11 Γ0)] / (z² + a1 z + a2)
  s.b1 = g0;
  s.b2 = phi01 * g1 - phi11 * g0;
  return s;
}

void SpoolCompensator::Reset(double alpha3, std::span<double> s) const {
  s[kU1] = s[kU2] = s[kAlpha1] = s[kAlpha2] = alpha3;
}

double SpoolCompensator::Command(double alpha3, double T, std::span<double> s) const {
  const Sampled g = Discretise(T);
  const double p = c_.pole;
  const double c = (1.0 - p) * (1.0 - p) / (1.0 + g.a1 + g.a2);
  const double u_raw =
      2.0 * p * s[kU1] - p * p * s[kU2] + c * (alpha3 + g.a1 * s[kAlpha1] + g.a2 * s[kAlpha2]);
  const double u = std::clamp(u_raw, -c_.limit, c_.limit);
  s[kU2] = s[kU1];
  s[kU1] = u;
  s[kAlpha2] = s[kAlpha1];
  s[kAlpha1] = alpha3;
  return u;
}

double SpoolCompensator::Lag_s(double T) const {
  const Sampled g = Discretise(T);
  return T * (2.0 / (1.0 - c_.pole) - g.b1 / (g.b1 + g.b2));
}

double SpoolCompensator::NyquistGain(double T) const {
  const Sampled g = Discretise(T);
  const double p = c_.pole;
  return (1.0 - g.a1 + g.a2) * (1.0 - p) * (1.0 - p) /
         ((1.0 + g.a1 + g.a2) * (1.0 + p) * (1.0 + p));
}

}  // namespace ahcsim

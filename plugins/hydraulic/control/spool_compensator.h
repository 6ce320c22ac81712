// Spool step of dob_ancc_plus (docs/dob-ancc-plus.md §6). The valve spool has second-order
// dynamics (eq. S1, the datasheet's ω_v, ζ_v):
//   ẍ_v = ω_v² (u − x_v) − 2 ζ_v ω_v ẋ_v
// held for one controller period T between commands. Sampled, the spool is exactly (ZOH)
//   G(z) = (b1 z + b2) / (z² + a1 z + a2)                                   (eq. S2)
// The pressure step asks for a spool position α3. This step chooses the command so that the
// spool follows a faster, critically damped reference model that keeps G's sampling zero (which
// lies near −1 and must not be inverted):
//   M(z) = (b1 z + b2)/(b1 + b2) · (1 − p)² / (z − p)²,   u = (M / G) α3      (eq. S3)
//   u[k] = 2p u[k−1] − p² u[k−2] + c (α3[k] + a1 α3[k−1] + a2 α3[k−2]),
//   c = (1 − p)² / (1 + a1 + a2)
// The recursion uses the command actually sent (after the limit), so a clamped command does
// not wind up. The spool then lags α3 by τ_M = T (2/(1 − p) − b1/(b1 + b2)) at low
// frequency (eq. S4), against 2ζ_v/ω_v + T/2 uncompensated. The price is the gain at the
// Nyquist frequency, (1 − a1 + a2)(1 − p)² / ((1 + a1 + a2)(1 + p)²), applied to the noise in
// α3. State in a span.
#pragma once

#include <span>

namespace ahcsim {

struct SpoolCompensatorConfig {
  double spool_natural_frequency_rad_per_s = 2.0 * 3.141592653589793 * 15.0;
  double spool_damping_ratio = 0.7;
  double pole = 0.5;  // p of the reference model, in [0, 1)
  double limit = 1.0;
};

class SpoolCompensator {
 public:
  static constexpr int kStateSize = 4;  // u[k−1], u[k−2], α3[k−1], α3[k−2]
  // Throws std::invalid_argument naming the field (spool_natural_frequency, spool_damping_ratio,
  // spool_pole, spool_limit) when invalid.
  explicit SpoolCompensator(const SpoolCompensatorConfig& config);
  void Reset(double alpha3, std::span<double> state) const;
  // (desired spool α3 at this sample, hold period T) => command u (eq. S3), clamped.
  double Command(double alpha3, double dt_s, std::span<double> state) const;
  // τ_M of eq. S4 for the hold period T.
  double Lag_s(double dt_s) const;
  // Gain of M/G at the Nyquist frequency.
  double NyquistGain(double dt_s) const;

 private:
  struct Sampled {
    double a1, a2, b1, b2;
  };
  Sampled Discretise(double dt_s) const;  // eq. S2
  SpoolCompensatorConfig c_;
};

}  // namespace ahcsim

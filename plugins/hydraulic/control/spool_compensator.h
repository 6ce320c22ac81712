// Spool step of dob_ancc_plus: chooses the command so that the second-order spool follows a
// faster, critically damped reference model, without inverting the sampling zero (eqs. S1–S4 of
// docs/dob-ancc-plus.md §6). The recursion uses the command actually sent, so a clamped command
// does not wind up. State in a span.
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

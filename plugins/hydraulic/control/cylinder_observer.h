// Extended-state observer of the cylinder mechanics for dob_ancc_plus (docs/dob-ancc-plus.md
// §4): from the quantised stroke alone it estimates the stroke, its rate and the lumped force the
// nominal model does not explain (eq. O1):
//   ẋ = v,  m v̇ = F_known + d,  ḋ = 0 (+ unknown),   y = x + quantisation/noise
// It replaces the study's velocity-based observer, whose input (the differentiated quantised
// stroke) is too noisy. Discrete current estimator (predict over the sample period with the
// held known force, correct with the new stroke), poles of the error dynamics all at
// z = exp(−ω_o T) (eq. O2). State in a span.
#pragma once

#include <span>

namespace ahcsim {

struct CylinderEstimate {
  double x_m, v_m_per_s, d_N;
};

// Gains L of the current estimator for the sample period T with all three poles of
// (I − L H) Φ at p (eq. O2), Φ = [[1, T, T²/2], [0, 1, T], [0, 0, 1]], H = [1, 0, 0], state
// (x, v, d/m).
void CurrentEstimatorGains(double T_s, double pole, double L[3]);

class CylinderObserver {
 public:
  static constexpr int kStateSize = 4;  // x̂, v̂, d̂/m, held known acceleration
  // Throws std::invalid_argument ("observer_bandwidth_rad_per_s") unless finite and > 0.
  CylinderObserver(double mass_kg, double bandwidth_rad_per_s);
  void Reset(double stroke_m, double rate_m_per_s, std::span<double> state) const;
  // (new stroke sample after dt_s) => corrected estimate (eq. O2).
  CylinderEstimate Update(double stroke_m, double dt_s, std::span<double> state) const;
  // Known force F_known held over the coming sample period (set after each Update).
  void SetKnownForce(double force_N, std::span<double> state) const;
  CylinderEstimate Estimate(std::span<const double> state) const;

 private:
  double mass_kg_, bandwidth_rad_per_s_;
};

}  // namespace ahcsim

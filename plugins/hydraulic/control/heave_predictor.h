// Heave predictor of dob_ancc_plus: a Kalman filter on a few dominant wave modes whose
// frequencies are identified online (eqs. P1–P4 of docs/dob-ancc-plus.md §3). It reads the MRU's
// delayed, noisy heave, heave rate and acceleration and returns the heave at any time ahead of
// its newest data. The object holds configuration only; the filter state lives in a span
// (mjData::userdata).
#pragma once

#include <array>
#include <span>

#include "config/param_table.h"

namespace ahcsim {

struct HeavePredictorConfig {
  int modes = 2;                                               // N dominant wave modes, 1 or 2
  std::array<double, 2> initial_omega_rad_per_s = {0.6, 1.2};  // before identification
  double omega_min_rad_per_s = 0.2;                            // identified ω are clamped here
  double omega_max_rad_per_s = 3.0;
  double mru_delay_s = 0.02;  // MRU latency τ_m (datasheet; the controller cannot measure it)
  // MRU noise (datasheet) and the N-mode model's acceleration mismatch r_a (broadband seas).
  double heave_noise_std_m = 0.005;
  double rate_noise_std_m_per_s = 0.005;
  double accel_noise_std_m_per_s2 = 0.005;
  double accel_model_std_m_per_s2 = 0.02;
  // Power spectral densities of the white accelerations w_i driving each mode and of the
  // random walk of the mean b.
  double mode_process_psd_m2_per_s3 = 1e-2;
  double bias_process_psd_m2_per_s = 1e-6;
  // Frequency identification: decimation period T, RLS forgetting factor per decimated sample,
  // and the number of decimated samples before the identified ω replace the initial ones.
  bool identify = true;
  double id_period_s = 0.5;
  double id_forgetting = 0.99;
  int id_warmup_samples = 20;
};

// controller.dob_ancc_plus.predictor.* (docs/parameters.md).
const ParamTable<HeavePredictorConfig>& HeavePredictorParams();

struct HeaveKinematics {
  double x_m = 0.0;        // heave relative to the heave at the controller's t = 0 (eq. P4)
  double v_m_per_s = 0.0;  // heave rate
  double a_m_per_s2 = 0.0;
  double j_m_per_s3 = 0.0;  // jerk
};

class HeavePredictor {
 public:
  // Throws std::invalid_argument naming the field ("predictor.modes", ...) and its range.
  explicit HeavePredictor(const HeavePredictorConfig& config);

  int state_size() const;
  // (first MRU sample at controller time 0) => filter state.
  void Reset(double heave_m, double rate_m_per_s, double accel_m_per_s2,
             std::span<double> state) const;
  // (MRU sample read at controller time t) => filter state at t − τ_m. Samples read before
  // t = τ_m would describe the time before the controller started, and are skipped.
  void Update(double t_s, double heave_m, double rate_m_per_s, double accel_m_per_s2,
              std::span<double> state) const;
  // (state) => heave kinematics at controller time t_target_s (≥ the filter time), from the
  // mode model (eq. P5).
  HeaveKinematics Predict(std::span<const double> state, double t_target_s) const;
  // Mode frequency in use, i < modes.
  double Omega(std::span<const double> state, int i) const;
  // Smoothed estimate of the heave at controller time 0 (eq. P4), absolute.
  double InitialHeave(std::span<const double> state) const;

 private:
  int n_;  // filter dimension: b, (x_i, v_i)·N, h0
  HeavePredictorConfig c_;
};

}  // namespace ahcsim

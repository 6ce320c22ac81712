// WaveField::Elevation_m and ::Kinematics at a point that moves a little every macro step (the
// payload), without a sin, cos and exp per wave component per step.
//
// Per component k the tracker keeps, in a caller-owned state span (mjData::userdata), the phasor
// P_k = e^{iθ_k} at the last query point and the depth factor E_k = e^{k_k z_e}. A new query
// (x, y, t) rotates each phasor by δθ_k = ω_k δt − (k_x,k δx + k_y,k δy) and a new evaluation
// depth multiplies E_k by e^{k_k δz}, with δθ, k δz ≤ kMaxIncrement so that short Taylor
// polynomials are exact to double precision (truncation below 6e-18, under a twentieth of an
// ulp of 1). Larger increments, the first query, and the first query in every resync period
// (resync_period_s of simulated time) evaluate the trigonometric and exponential functions
// directly, so rounding cannot accumulate beyond one period: about 1e3 steps at a 1 ms step,
// about 1e-13 of each component's amplitude (tests/sea/wave_kinematics_tracker_test.cc).
//
// The direct evaluation has its own phase error: θ = ωt − k·x + φ rounds to an ulp of θ, 4e-12
// rad at ωt = 2e4 (a 3 h record); within a period the tracker's increments do not lose that.
// Results are deterministic: the same queries in the same order give the same bits, and a state
// copied with the rest of mjData continues bit-identically.
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "sea/wave_field.h"

namespace ahcsim {

class WaveKinematicsTracker {
 public:
  static constexpr double kMaxIncrement = 0.05;  // rad for δθ, and k·δz

  // The sums run in four interleaved partial sums (blocks of four components), as two SSE2
  // halves or one AVX2 vector: the same operations in the same order, so both give the same
  // bits; kAuto picks AVX2 when the CPU has it.
  enum class Kernel { kAuto, kSse2, kAvx2 };

  // Copies what it needs from `field` (which need not outlive it). resync_period_s > 0; kAvx2
  // only on an AVX2 CPU.
  explicit WaveKinematicsTracker(const WaveField& field, double resync_period_s = 1.0,
                                 Kernel kernel = Kernel::kAuto);

  // Doubles of state; an all-zero state (mj_resetData) means "no previous query".
  int state_size() const;

  // (x, y, t, state) => η(x, y, t) as WaveField::Elevation_m; the state moves to (x, y, t).
  double Elevation_m(double x_m, double y_m, double t_s, std::span<double> state) const;

  // (z, state after Elevation_m at (x, y, t)) => WaveField::Kinematics(x, y, z, t), with the
  // same depth profile, mean-level rule (constant or Wheeler, from the η just computed) and
  // seabed clamp; the state's depth factors move to the evaluation depth.
  WaveKinematics Kinematics(double z_m, std::span<double> state) const;

  struct Blocks;  // per block of four components (the .cc)

 private:
  enum Header : int { kValid, kTime, kX, kY, kDepth, kEta, kEpoch, kDepthValid, kHeaderSize };
  double EvaluationDepth_m(double z_m, double eta_m) const;

  std::shared_ptr<const Blocks> data_;
  double omega_max_ = 0, k_max_ = 0;
  double depth_m_;
  AboveMeanLevel above_mean_level_;
  double resync_period_s_;
  bool avx2_ = false;
};

}  // namespace ahcsim

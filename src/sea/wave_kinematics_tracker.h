// WaveField::Elevation_m and ::Kinematics at a point that moves a little every macro step (the
// payload), by phasor and depth-factor increments through Taylor polynomials exact to double
// precision, with a direct evaluation on large increments and once per resync period
// (docs/performance.md "The sea"). State in a caller-owned span (mjData::userdata);
// deterministic, so a copied state continues bit-identically.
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

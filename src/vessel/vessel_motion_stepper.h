// VesselMotion on the macro-step grid t_k = k·dt through a PhasorSeries (sea/phasor_series.h):
// the pose at t_k and the velocity at t_{k+1} without a sin and cos per wave component per step,
// within ~1e-14 of VesselMotion::At (tests/vessel/vessel_motion_stepper_test.cc).
//
// With block_steps = N > 1 the series runs on the coarse grid T_b = b·N·dt only (position,
// velocity and acceleration of the six DOFs at both ends of each block) and the steps inside a
// block take the quintic Hermite interpolant of those six values per DOF (docs/performance.md
// "The vessel motion by blocks"): exact at the block ends, and within (ω_max·N·dt)⁶/46080 of the
// amplitude inside (ChooseBlockSteps keeps ω_max·N·dt ≤ 0.02, so below 1.4e-15).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "sea/phasor_series.h"
#include "vessel/vessel_motion.h"

namespace ahcsim {

class VesselMotionStepper {
 public:
  static constexpr int kMaxBlockSteps = 16;
  // The block length of the co-simulation: the largest N ≤ kMaxBlockSteps with
  // ω_max·N·dt ≤ kMaxBlockPhase_rad (1 when even N = 2 would exceed it).
  static constexpr double kMaxBlockPhase_rad = 0.02;
  static int ChooseBlockSteps(const VesselMotion& motion, double dt_s);

  // Copies the coefficients of `motion` (which need not outlive it). dt_s > 0, resync_steps >= 1
  // (with blocks: every max(1, resync_steps / N) blocks), 1 <= block_steps <= kMaxBlockSteps;
  // throws std::invalid_argument.
  VesselMotionStepper(const VesselMotion& motion, double dt_s,
                      int resync_steps = PhasorSeries::kDefaultResyncSteps, int block_steps = 1);

  // Doubles of state; an all-zero state (mj_resetData) means "nothing cached".
  int state_size() const;
  int block_steps() const { return block_steps_; }

  // (k, state) => pose at t_k = k·dt (as VesselMotion::At) and the velocity at t_{k+1};
  // the state moves to step k + 1.
  void Step(std::int64_t k, std::span<double> state, VesselPose* now,
            double next_velocity[kNumDof]) const;

 private:
  // Block header: [cached block + 1 | start: x, v, a ×6 | end: x, v, a ×6], then the series.
  static constexpr int kEnds = 3 * kNumDof;
  static constexpr int kBlockHeader = 1 + 2 * kEnds;
  // Per step j = 0..N of a block, the Hermite weights of (x₀, v₀, a₀, x₁, v₁, a₁) for x, v, a.
  struct Weights {
    double x[6], v[6], a[6];
  };
  void StepBlocks(std::int64_t k, std::span<double> state, VesselPose* now,
                  double next_velocity[kNumDof]) const;

  int block_steps_;
  PhasorSeries series_;
  std::vector<Weights> weights_;
};

}  // namespace ahcsim

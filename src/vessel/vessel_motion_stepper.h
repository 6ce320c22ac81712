// VesselMotion on the macro-step grid t_k = k·dt, without a sin and cos per wave component per
// step: the co-simulation needs the pose at t_k and the velocity at t_{k+1} every step.
//
// Each component's phasor z_k = e^{iω t_k} advances by the exact rotation R = e^{iω dt}
// (z_{k+1} = z_k·R), kept in a caller-owned state span (mjData::userdata) with the velocity at
// the cached step, so a step that follows its predecessor evaluates no trigonometric function
// and the velocity at t_{k+1} computed by step k is reused, bit for bit, as the velocity at t_k
// by step k + 1. Every resync_steps steps (and on the first step, or a step out of sequence) the
// phasors are recomputed directly as cos/sin(ω t), so rounding cannot accumulate beyond one
// interval: about 1e-13 of each amplitude after 1000 steps; without resync the drift over a 3 h
// record at 1 ms stays near 1e-9 (tests/vessel/vessel_motion_stepper_test.cc).
//
// Deterministic: the pose at step k depends only on k and the resync rule, so a state copied with
// the rest of mjData continues bit-identically.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "vessel/vessel_motion.h"

namespace ahcsim {

class VesselMotionStepper {
 public:
  static constexpr int kDefaultResyncSteps = 1000;

  // Copies the coefficients of `motion` (which need not outlive it). dt_s > 0, resync_steps >= 1.
  VesselMotionStepper(const VesselMotion& motion, double dt_s,
                      int resync_steps = kDefaultResyncSteps);

  // Doubles of state; an all-zero state (mj_resetData) means "nothing cached".
  int state_size() const;

  // (k, state) => pose at t_k = k·dt (as VesselMotion::At) and the velocity at t_{k+1};
  // the state moves to step k + 1.
  void Step(std::int64_t k, std::span<double> state, VesselPose* now,
            double next_velocity[kNumDof]) const;

  double dt_s() const { return dt_s_; }

 private:
  enum Header : int { kCachedStepPlusOne = 0, kCachedVelocity = 1, kHeaderSize = 1 + kNumDof };
  struct Blocks;  // per pair of components, in vector registers (the .cc)
  // Direct z = e^{iω t} at step k.
  void ExactPhasors(std::int64_t k, double* z) const;
  // Σ_k −ω_k Im(C_kj z_k) per DOF.
  void Velocity(const double* z, double v[kNumDof]) const;

  double dt_s_;
  int resync_steps_;
  int padded_ = 0;  // component count rounded up to pairs; the padding has C = 0
  std::shared_ptr<const Blocks> data_;
};

}  // namespace ahcsim

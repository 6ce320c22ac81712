// VesselMotion on the macro-step grid t_k = k·dt through a PhasorSeries (sea/phasor_series.h):
// the pose at t_k and the velocity at t_{k+1} without a sin and cos per wave component per step,
// within ~1e-14 of VesselMotion::At (tests/vessel/vessel_motion_stepper_test.cc).
#pragma once

#include <cstdint>
#include <span>

#include "sea/phasor_series.h"
#include "vessel/vessel_motion.h"

namespace ahcsim {

class VesselMotionStepper {
 public:
  // Copies the coefficients of `motion` (which need not outlive it). dt_s > 0, resync_steps >= 1.
  VesselMotionStepper(const VesselMotion& motion, double dt_s,
                      int resync_steps = PhasorSeries::kDefaultResyncSteps);

  // Doubles of state; an all-zero state (mj_resetData) means "nothing cached".
  int state_size() const { return series_.state_size(); }

  // (k, state) => pose at t_k = k·dt (as VesselMotion::At) and the velocity at t_{k+1};
  // the state moves to step k + 1.
  void Step(std::int64_t k, std::span<double> state, VesselPose* now,
            double next_velocity[kNumDof]) const;

 private:
  PhasorSeries series_;
};

}  // namespace ahcsim

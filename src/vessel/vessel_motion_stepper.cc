#include "vessel/vessel_motion_stepper.h"

#include <complex>
#include <vector>

namespace ahcsim {
namespace {

// ξ_j = Σ_k Re(C_kj e^{iω_k t}): the six DOFs are the series' channels.
PhasorSeries SeriesOf(const VesselMotion& motion, double dt_s, int resync_steps) {
  std::vector<double> omega;
  std::vector<std::complex<double>> coefficients;
  for (const auto& term : motion.terms()) {
    omega.push_back(term.omega_rad_per_s);
    for (int j = 0; j < kNumDof; ++j)
      coefficients.emplace_back(term.re[static_cast<std::size_t>(j)],
                                term.im[static_cast<std::size_t>(j)]);
  }
  return PhasorSeries(omega, coefficients, kNumDof, dt_s, resync_steps);
}

}  // namespace

VesselMotionStepper::VesselMotionStepper(const VesselMotion& motion, double dt_s, int resync_steps)
    : series_(SeriesOf(motion, dt_s, resync_steps)) {}

void VesselMotionStepper::Step(std::int64_t k, std::span<double> state, VesselPose* now,
                               double next_velocity[kNumDof]) const {
  double x[kNumDof];
  series_.Step(k, state, x, now->velocity, now->acceleration, next_velocity);
  for (int j = 0; j < 3; ++j) {
    now->position_m[j] = x[j];
    now->euler_rad[j] = x[j + 3];
  }
}

}  // namespace ahcsim

#include "vessel/vessel_motion_stepper.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>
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

int CheckedBlockSteps(int block_steps) {
  if (block_steps < 1 || block_steps > VesselMotionStepper::kMaxBlockSteps)
    throw std::invalid_argument("VesselMotionStepper: block_steps must lie in [1, 16]");
  return block_steps;
}

}  // namespace

int VesselMotionStepper::ChooseBlockSteps(const VesselMotion& motion, double dt_s) {
  double omega_max = 0.0;
  for (const auto& term : motion.terms()) omega_max = std::max(omega_max, term.omega_rad_per_s);
  if (!(omega_max > 0.0) || !(dt_s > 0.0)) return 1;
  const double n = std::floor(kMaxBlockPhase_rad / (omega_max * dt_s));
  return static_cast<int>(std::clamp(n, 1.0, static_cast<double>(kMaxBlockSteps)));
}

VesselMotionStepper::VesselMotionStepper(const VesselMotion& motion, double dt_s, int resync_steps,
                                         int block_steps)
    : block_steps_(CheckedBlockSteps(block_steps)),
      series_(
          SeriesOf(motion, dt_s * block_steps_,
                   block_steps_ == 1 ? resync_steps : std::max(1, resync_steps / block_steps_))) {
  if (block_steps_ == 1) return;
  // Quintic Hermite basis on s ∈ [0, 1] over a block of length H = N·dt, with the data
  // (x₀, H v₀, H² a₀, x₁, H v₁, H² a₁); its first and second derivatives divided by H and H².
  // The weights are integers at s = 0 and s = 1, so the block ends are reproduced exactly.
  const double H = dt_s * block_steps_;
  weights_.resize(static_cast<std::size_t>(block_steps_) + 1);
  for (int j = 0; j <= block_steps_; ++j) {
    const double s = static_cast<double>(j) / block_steps_;
    const double s2 = s * s, s3 = s2 * s, s4 = s3 * s, s5 = s4 * s;
    const double b[6] = {1 - 10 * s3 + 15 * s4 - 6 * s5,  s - 6 * s3 + 8 * s4 - 3 * s5,
                         (s2 - 3 * s3 + 3 * s4 - s5) / 2, 10 * s3 - 15 * s4 + 6 * s5,
                         -4 * s3 + 7 * s4 - 3 * s5,       (s3 - 2 * s4 + s5) / 2};
    const double d1[6] = {-30 * s2 + 60 * s3 - 30 * s4,
                          1 - 18 * s2 + 32 * s3 - 15 * s4,
                          (2 * s - 9 * s2 + 12 * s3 - 5 * s4) / 2,
                          30 * s2 - 60 * s3 + 30 * s4,
                          -12 * s2 + 28 * s3 - 15 * s4,
                          (3 * s2 - 8 * s3 + 5 * s4) / 2};
    const double d2[6] = {-60 * s + 180 * s2 - 120 * s3,        -36 * s + 96 * s2 - 60 * s3,
                          (2 - 18 * s + 36 * s2 - 20 * s3) / 2, 60 * s - 180 * s2 + 120 * s3,
                          -24 * s + 84 * s2 - 60 * s3,          (6 * s - 24 * s2 + 20 * s3) / 2};
    Weights& w = weights_[static_cast<std::size_t>(j)];
    for (int end = 0; end < 2; ++end) {
      const int i = 3 * end;
      w.x[i] = b[i];
      w.x[i + 1] = H * b[i + 1];
      w.x[i + 2] = H * H * b[i + 2];
      w.v[i] = d1[i] / H;
      w.v[i + 1] = d1[i + 1];
      w.v[i + 2] = H * d1[i + 2];
      w.a[i] = d2[i] / (H * H);
      w.a[i + 1] = d2[i + 1] / H;
      w.a[i + 2] = d2[i + 2];
    }
  }
}

int VesselMotionStepper::state_size() const {
  return series_.state_size() + (block_steps_ == 1 ? 0 : kBlockHeader);
}

void VesselMotionStepper::Step(std::int64_t k, std::span<double> state, VesselPose* now,
                               double next_velocity[kNumDof]) const {
  if (block_steps_ > 1) {
    StepBlocks(k, state, now, next_velocity);
    return;
  }
  double x[kNumDof];
  series_.Step(k, state, x, now->velocity, now->acceleration, next_velocity);
  for (int j = 0; j < 3; ++j) {
    now->position_m[j] = x[j];
    now->euler_rad[j] = x[j + 3];
  }
}

void VesselMotionStepper::StepBlocks(std::int64_t k, std::span<double> state, VesselPose* now,
                                     double next_velocity[kNumDof]) const {
  if (state.size() != static_cast<std::size_t>(state_size()))
    throw std::invalid_argument("VesselMotionStepper: state has the wrong size");
  const std::int64_t b = k / block_steps_;
  const int j = static_cast<int>(k - b * block_steps_);
  double* const start = state.data() + 1;
  double* const end = start + kEnds;
  const std::span<double> series_state = state.subspan(kBlockHeader);
  if (state[0] != static_cast<double>(b + 1)) {
    double unused[kNumDof];
    if (b >= 1 && state[0] == static_cast<double>(b))
      std::copy(end, end + kEnds, start);  // the last block's end
    else
      series_.Step(b, series_state, start, start + kNumDof, start + 2 * kNumDof, unused);
    series_.Step(b + 1, series_state, end, end + kNumDof, end + 2 * kNumDof, unused);
    state[0] = static_cast<double>(b + 1);
  }
  const Weights& w = weights_[static_cast<std::size_t>(j)];
  const Weights& w_next = weights_[static_cast<std::size_t>(j) + 1];
  double x[kNumDof];
  for (int c = 0; c < kNumDof; ++c) {
    const double data[6] = {start[c], start[kNumDof + c], start[2 * kNumDof + c],
                            end[c],   end[kNumDof + c],   end[2 * kNumDof + c]};
    double xs = 0, vs = 0, as = 0, vn = 0;
    for (int i = 0; i < 6; ++i) {
      xs += w.x[i] * data[i];
      vs += w.v[i] * data[i];
      as += w.a[i] * data[i];
      vn += w_next.v[i] * data[i];
    }
    x[c] = xs;
    now->velocity[c] = vs;
    now->acceleration[c] = as;
    next_velocity[c] = vn;
  }
  for (int c = 0; c < 3; ++c) {
    now->position_m[c] = x[c];
    now->euler_rad[c] = x[c + 3];
  }
}

}  // namespace ahcsim

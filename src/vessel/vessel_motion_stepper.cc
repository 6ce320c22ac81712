#include "vessel/vessel_motion_stepper.h"

#include <cmath>
#include <stdexcept>

namespace ahcsim {
namespace {

// Two components per SSE2 register (GCC/Clang vector extension): the sums over components run
// as two interleaved partial sums added in a fixed order, so the result does not depend on the
// compiler's choices or the instruction set.
using V2 = double __attribute__((vector_size(16)));

}  // namespace

struct VesselMotionStepper::Blocks {
  // Per pair of components: ω-weights, the exact rotation e^{iω dt}, and C_kj per DOF.
  struct Block {
    V2 minus_omega, minus_omega2, rot_re, rot_im, omega;
    V2 c_re[kNumDof], c_im[kNumDof];
  };
  std::vector<Block> blocks;
};

VesselMotionStepper::VesselMotionStepper(const VesselMotion& motion, double dt_s, int resync_steps)
    : dt_s_(dt_s), resync_steps_(resync_steps) {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s))
    throw std::invalid_argument("VesselMotionStepper: dt_s must lie in (0, inf)");
  if (resync_steps < 1) throw std::invalid_argument("VesselMotionStepper: resync_steps >= 1");
  const auto terms = motion.terms();
  const std::size_t n = terms.size();
  auto data = std::make_shared<Blocks>();
  data->blocks.assign((n + 1) / 2, Blocks::Block{});
  padded_ = static_cast<int>(2 * data->blocks.size());
  for (std::size_t i = 0; i < data->blocks.size() * 2; ++i) {
    Blocks::Block& b = data->blocks[i / 2];
    const int l = static_cast<int>(i % 2);
    if (i >= n) {  // padding: C = 0, no rotation
      b.rot_re[l] = 1.0;
      continue;
    }
    const auto& term = terms[i];
    const double w = term.omega_rad_per_s;
    b.omega[l] = w;
    b.minus_omega[l] = -w;
    b.minus_omega2[l] = -w * w;
    b.rot_re[l] = std::cos(w * dt_s);
    b.rot_im[l] = std::sin(w * dt_s);
    for (int j = 0; j < kNumDof; ++j) {
      b.c_re[j][l] = term.re[static_cast<std::size_t>(j)];
      b.c_im[j][l] = term.im[static_cast<std::size_t>(j)];
    }
  }
  data_ = std::move(data);
}

int VesselMotionStepper::state_size() const {
  return kHeaderSize + 2 * padded_;
}

// The phasors are stored in the state as [re, re, im, im] per pair of components.
void VesselMotionStepper::ExactPhasors(std::int64_t k, double* z) const {
  const double t_s = static_cast<double>(k) * dt_s_;
  for (std::size_t b = 0; b < data_->blocks.size(); ++b) {
    for (int l = 0; l < 2; ++l) {
      const double angle = data_->blocks[b].omega[l] * t_s;
      z[4 * b + static_cast<std::size_t>(l)] = std::cos(angle);
      z[4 * b + 2 + static_cast<std::size_t>(l)] = std::sin(angle);
    }
  }
}

// ξ̇_j = −Σ ω Im(C z), Im(C z) = C_r z_i + C_i z_r.
void VesselMotionStepper::Velocity(const double* z, double v[kNumDof]) const {
  V2 sum[kNumDof] = {};
  for (std::size_t b = 0; b < data_->blocks.size(); ++b) {
    const Blocks::Block& k = data_->blocks[b];
    V2 zr, zi;
    __builtin_memcpy(&zr, z + 4 * b, sizeof zr);
    __builtin_memcpy(&zi, z + 4 * b + 2, sizeof zi);
    for (int j = 0; j < kNumDof; ++j) sum[j] += k.minus_omega * (k.c_re[j] * zi + k.c_im[j] * zr);
  }
  for (int j = 0; j < kNumDof; ++j) v[j] = sum[j][0] + sum[j][1];
}

// (k, z_k and ξ̇(t_k) if cached) => ξ, ξ̇, ξ̈ at t_k and ξ̇ at t_{k+1}; the state holds z_{k+1}.
void VesselMotionStepper::Step(std::int64_t k, std::span<double> state, VesselPose* now,
                               double next_velocity[kNumDof]) const {
  if (state.size() != static_cast<std::size_t>(state_size()))
    throw std::invalid_argument("VesselMotionStepper: state has the wrong size");
  double* z = state.data() + kHeaderSize;
  double v[kNumDof];
  if (state[kCachedStepPlusOne] == static_cast<double>(k + 1)) {
    for (int j = 0; j < kNumDof; ++j) v[j] = state[kCachedVelocity + j];
  } else {
    ExactPhasors(k, z);
    Velocity(z, v);
  }
  // ξ_j = Σ Re(C z) and ξ̈_j = −Σ ω² Re(C z), Re(C z) = C_r z_r − C_i z_i.
  V2 xs[kNumDof] = {}, as[kNumDof] = {};
  for (std::size_t b = 0; b < data_->blocks.size(); ++b) {
    const Blocks::Block& c = data_->blocks[b];
    V2 zr, zi;
    __builtin_memcpy(&zr, z + 4 * b, sizeof zr);
    __builtin_memcpy(&zi, z + 4 * b + 2, sizeof zi);
    for (int j = 0; j < kNumDof; ++j) {
      const V2 re = c.c_re[j] * zr - c.c_im[j] * zi;
      xs[j] += re;
      as[j] += c.minus_omega2 * re;
    }
  }
  for (int j = 0; j < 3; ++j) {
    now->position_m[j] = xs[j][0] + xs[j][1];
    now->euler_rad[j] = xs[j + 3][0] + xs[j + 3][1];
  }
  for (int j = 0; j < kNumDof; ++j) {
    now->velocity[j] = v[j];
    now->acceleration[j] = as[j][0] + as[j][1];
  }

  if ((k + 1) % resync_steps_ == 0) {
    ExactPhasors(k + 1, z);
  } else {
    for (std::size_t b = 0; b < data_->blocks.size(); ++b) {
      const Blocks::Block& c = data_->blocks[b];
      V2 zr, zi;
      __builtin_memcpy(&zr, z + 4 * b, sizeof zr);
      __builtin_memcpy(&zi, z + 4 * b + 2, sizeof zi);
      const V2 r = zr * c.rot_re - zi * c.rot_im;
      zi = zr * c.rot_im + zi * c.rot_re;
      __builtin_memcpy(z + 4 * b, &r, sizeof r);
      __builtin_memcpy(z + 4 * b + 2, &zi, sizeof zi);
    }
  }
  Velocity(z, next_velocity);
  state[kCachedStepPlusOne] = static_cast<double>(k + 2);
  for (int j = 0; j < kNumDof; ++j) state[kCachedVelocity + j] = next_velocity[j];
}

}  // namespace ahcsim

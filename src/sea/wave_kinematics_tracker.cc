#include "sea/wave_kinematics_tracker.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ahcsim {
namespace {

// Two components per SSE2 register (GCC/Clang vector extension): the sums over components run
// as two interleaved partial sums added in a fixed order, so the result does not depend on the
// compiler's choices or the instruction set.
using V2 = double __attribute__((vector_size(16)));

V2 Load(const double* p) {
  V2 v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}
void Store(double* p, const V2& v) {
  __builtin_memcpy(p, &v, sizeof v);
}

}  // namespace

// Per pair of components, the constants of WaveField::Term (and a·ω, a·ω²).
struct WaveKinematicsTracker::Blocks {
  struct Block {
    V2 amplitude_m, omega, phase, kx, ky, k, cos_heading, sin_heading, exp_minus_2kh, profile_scale,
        a_omega, a_omega2;
  };
  std::vector<Block> blocks;
};

WaveKinematicsTracker::WaveKinematicsTracker(const WaveField& field, double resync_period_s)
    : depth_m_(field.depth_m()),
      above_mean_level_(field.above_mean_level()),
      resync_period_s_(resync_period_s) {
  if (!(resync_period_s > 0.0) || !std::isfinite(resync_period_s))
    throw std::invalid_argument("WaveKinematicsTracker: resync_period_s must lie in (0, inf)");
  const auto terms = field.terms();
  auto data = std::make_shared<Blocks>();
  data->blocks.assign((terms.size() + 1) / 2, Blocks::Block{});  // padding: a = 0, k = 0
  for (std::size_t i = 0; i < terms.size(); ++i) {
    const WaveField::Term& t = terms[i];
    Blocks::Block& b = data->blocks[i / 2];
    const int l = static_cast<int>(i % 2);
    b.amplitude_m[l] = t.amplitude_m;
    b.omega[l] = t.omega_rad_per_s;
    b.phase[l] = t.phase_rad;
    b.kx[l] = t.kx_rad_per_m;
    b.ky[l] = t.ky_rad_per_m;
    b.k[l] = t.k_rad_per_m;
    b.cos_heading[l] = t.cos_heading;
    b.sin_heading[l] = t.sin_heading;
    b.exp_minus_2kh[l] = t.exp_minus_2kh;
    b.profile_scale[l] = t.profile_scale;
    b.a_omega[l] = t.amplitude_m * t.omega_rad_per_s;
    b.a_omega2[l] = t.amplitude_m * t.omega_rad_per_s * t.omega_rad_per_s;
    omega_max_ = std::max(omega_max_, std::abs(t.omega_rad_per_s));
    k_max_ = std::max(k_max_, std::abs(t.k_rad_per_m));
  }
  data_ = std::move(data);
}

int WaveKinematicsTracker::state_size() const {
  return kHeaderSize + kPerBlock * static_cast<int>(data_->blocks.size());
}

// (x, y, t) => η; the phasors P = e^{iθ} move to (x, y, t) by the Taylor rotation or directly.
double WaveKinematicsTracker::Elevation_m(double x_m, double y_m, double t_s,
                                          std::span<double> state) const {
  if (state.size() != static_cast<std::size_t>(state_size()))
    throw std::invalid_argument("WaveKinematicsTracker: state has the wrong size");
  double* p = state.data() + kHeaderSize;  // per block: [Re P ×2, Im P ×2, E ×2]
  const double epoch = std::floor(t_s / resync_period_s_);
  const double dt = t_s - state[kTime], dx = x_m - state[kX], dy = y_m - state[kY];
  // |δθ_k| <= ω_max |δt| + k_max (|δx| + |δy|), since |k_x|, |k_y| <= k.
  const double bound = omega_max_ * std::abs(dt) + k_max_ * (std::abs(dx) + std::abs(dy));
  V2 eta = {0.0, 0.0};
  if (state[kValid] == 1.0 && state[kEpoch] == epoch && bound <= kMaxIncrement) {
    for (const Blocks::Block& b : data_->blocks) {
      // θ(x, y, t) − θ(x₀, y₀, t₀) = ω δt − (k_x δx + k_y δy); cos, sin by Taylor polynomials
      // (first omitted terms d^10/10!, d^9/9! < 6e-18 for |d| <= kMaxIncrement).
      const V2 d = b.omega * dt - (b.kx * dx + b.ky * dy);
      const V2 d2 = d * d;
      const V2 s = d * (1.0 + d2 * (-1.0 / 6.0 + d2 * (1.0 / 120.0 + d2 * (-1.0 / 5040.0))));
      const V2 c =
          1.0 + d2 * (-0.5 + d2 * (1.0 / 24.0 + d2 * (-1.0 / 720.0 + d2 * (1.0 / 40320.0))));
      const V2 re = Load(p), im = Load(p + 2);
      const V2 re_new = re * c - im * s;
      Store(p, re_new);
      Store(p + 2, re * s + im * c);
      eta += b.amplitude_m * re_new;
      p += kPerBlock;
    }
  } else {
    for (const Blocks::Block& b : data_->blocks) {
      for (int l = 0; l < 2; ++l) {
        const double theta = b.omega[l] * t_s - (b.kx[l] * x_m + b.ky[l] * y_m) + b.phase[l];
        p[l] = std::cos(theta);
        p[2 + l] = std::sin(theta);
      }
      eta += b.amplitude_m * Load(p);
      p += kPerBlock;
    }
    state[kValid] = 1.0;
    state[kEpoch] = epoch;
    state[kDepthValid] = 0.0;  // the depth factors resync with the phasors
  }
  state[kTime] = t_s;
  state[kX] = x_m;
  state[kY] = y_m;
  state[kEta] = eta[0] + eta[1];
  return state[kEta];
}

// As WaveField::Kinematics: Wheeler stretching or the constant rule above z = 0, then the clamp.
double WaveKinematicsTracker::EvaluationDepth_m(double z_m, double eta_m) const {
  double z_eval_m = z_m;
  if (above_mean_level_ == AboveMeanLevel::kWheeler) {
    if (std::isinf(depth_m_)) {
      z_eval_m = z_m - eta_m;
    } else {
      const double column_m = depth_m_ + eta_m;
      z_eval_m = column_m > 0.0 ? depth_m_ * (z_m - eta_m) / column_m : -depth_m_;
    }
  }
  return std::clamp(z_eval_m, -depth_m_, 0.0);
}

// (z, phasors at (x, y, t)) => (u, ∂u/∂t, η): the per-component terms of WaveField::Kinematics
// with cos θ, sin θ = Re P, Im P and e^{k z} = E.
WaveKinematics WaveKinematicsTracker::Kinematics(double z_m, std::span<double> state) const {
  if (state.size() != static_cast<std::size_t>(state_size()) || state[kValid] != 1.0)
    throw std::invalid_argument("WaveKinematicsTracker: Kinematics before Elevation_m");
  double* p = state.data() + kHeaderSize;
  const double z_eval_m = EvaluationDepth_m(z_m, state[kEta]);
  const double dz = z_eval_m - state[kDepth];
  if (state[kDepthValid] == 1.0 && k_max_ * std::abs(dz) <= kMaxIncrement) {
    for (const Blocks::Block& b : data_->blocks) {
      // e^{k δz} by Taylor to (k δz)^8; the first omitted term is below 6e-18.
      const V2 y = b.k * dz;
      const V2 e =
          1.0 +
          y * (1.0 +
               y * (1.0 / 2.0 +
                    y * (1.0 / 6.0 +
                         y * (1.0 / 24.0 +
                              y * (1.0 / 120.0 + y * (1.0 / 720.0 + y * (1.0 / 5040.0 +
                                                                         y * (1.0 / 40320.0))))))));
      Store(p + 4, Load(p + 4) * e);
      p += kPerBlock;
    }
  } else {
    for (const Blocks::Block& b : data_->blocks) {
      for (int l = 0; l < 2; ++l) p[4 + l] = std::exp(b.k[l] * z_eval_m);
      p += kPerBlock;
    }
    state[kDepthValid] = 1.0;
  }
  state[kDepth] = z_eval_m;

  const bool deep = std::isinf(depth_m_);
  V2 ux = {}, uy = {}, uz = {}, ax = {}, ay = {}, az = {};
  p = state.data() + kHeaderSize;
  for (const Blocks::Block& b : data_->blocks) {
    const V2 re = Load(p), im = Load(p + 2), e_up = Load(p + 4);
    V2 e_down = {0.0, 0.0};
    if (!deep) e_down = b.exp_minus_2kh > 0.0 ? b.exp_minus_2kh / e_up : e_down;
    const V2 profile_c = (e_up + e_down) * b.profile_scale;  // cosh k(z+h) / sinh kh
    const V2 profile_s = (e_up - e_down) * b.profile_scale;  // sinh k(z+h) / sinh kh
    const V2 u_h = b.a_omega * profile_c * re;
    const V2 du_h = -(b.a_omega2 * profile_c * im);
    ux += u_h * b.cos_heading;
    uy += u_h * b.sin_heading;
    uz -= b.a_omega * profile_s * im;
    ax += du_h * b.cos_heading;
    ay += du_h * b.sin_heading;
    az -= b.a_omega2 * profile_s * re;
    p += kPerBlock;
  }
  WaveKinematics out{};
  out.velocity_m_per_s[0] = ux[0] + ux[1];
  out.velocity_m_per_s[1] = uy[0] + uy[1];
  out.velocity_m_per_s[2] = uz[0] + uz[1];
  out.acceleration_m_per_s2[0] = ax[0] + ax[1];
  out.acceleration_m_per_s2[1] = ay[0] + ay[1];
  out.acceleration_m_per_s2[2] = az[0] + az[1];
  out.elevation_m = state[kEta];
  return out;
}

}  // namespace ahcsim

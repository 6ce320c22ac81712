#include "sea/wave_kinematics_tracker.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sea/simd_lanes.h"

namespace ahcsim {
using namespace simd;  // NOLINT: this file's kernels are written in its lanes

// Per block of four components, the constants of WaveField::Term (and a·ω, a·ω²). The state
// holds per block [Re P ×4, Im P ×4, E ×4].
struct WaveKinematicsTracker::Blocks {
  struct alignas(32) Block {
    double amplitude_m[kLanes], omega[kLanes], phase[kLanes], kx[kLanes], ky[kLanes], k[kLanes];
    double cos_heading[kLanes], sin_heading[kLanes], exp_minus_2kh[kLanes];
    double profile_scale[kLanes], a_omega[kLanes], a_omega2[kLanes];
  };
  std::vector<Block> blocks;
};

namespace {

using Block = WaveKinematicsTracker::Blocks::Block;
constexpr int kPerBlock = 3 * kLanes;

// Both kernels run the same per-lane operations in the same order (no fused multiply-add), so
// SSE2 and AVX2 give the same bits; V2 processes a block as two halves.

// Rotates every P by δθ = ω δt − (k_x δx + k_y δy) with Taylor cos and sin (first omitted terms
// d^10/10!, d^9/9! < 6e-18 for |d| <= kMaxIncrement) and returns η = Σ a Re P.
template <class V>
[[gnu::always_inline]] inline double RotateKernel(const Block* blocks, std::size_t n, double* p,
                                                  double dt, double dx, double dy) {
  constexpr int kParts = kLanes / kWidth<V>;
  V eta[kParts] = {};
  for (std::size_t b = 0; b < n; ++b, p += kPerBlock) {
    for (int part = 0; part < kParts; ++part) {
      const int o = part * kWidth<V>;
      V w, kx, ky, amp, re, im;
      Load(w, blocks[b].omega + o);
      Load(kx, blocks[b].kx + o);
      Load(ky, blocks[b].ky + o);
      Load(amp, blocks[b].amplitude_m + o);
      Load(re, p + o);
      Load(im, p + kLanes + o);
      const V d = w * dt - (kx * dx + ky * dy);
      const V d2 = d * d;
      const V s = d * (1.0 + d2 * (-1.0 / 6.0 + d2 * (1.0 / 120.0 + d2 * (-1.0 / 5040.0))));
      const V c =
          1.0 + d2 * (-0.5 + d2 * (1.0 / 24.0 + d2 * (-1.0 / 720.0 + d2 * (1.0 / 40320.0))));
      const V re_new = re * c - im * s;
      Store(p + o, re_new);
      Store(p + kLanes + o, re * s + im * c);
      eta[part] += amp * re_new;
    }
  }
  return Total<V>(eta);
}

// E ← E·e^{k δz}, Taylor to (k δz)^8 (first omitted term below 6e-18).
template <class V>
[[gnu::always_inline]] inline void DepthKernel(const Block* blocks, std::size_t n, double* p,
                                               double dz) {
  constexpr int kParts = kLanes / kWidth<V>;
  for (std::size_t b = 0; b < n; ++b, p += kPerBlock) {
    for (int part = 0; part < kParts; ++part) {
      const int o = part * kWidth<V>;
      V k, e_up;
      Load(k, blocks[b].k + o);
      Load(e_up, p + 2 * kLanes + o);
      const V y = k * dz;
      const V e =
          1.0 +
          y * (1.0 +
               y * (1.0 / 2.0 +
                    y * (1.0 / 6.0 +
                         y * (1.0 / 24.0 +
                              y * (1.0 / 120.0 + y * (1.0 / 720.0 + y * (1.0 / 5040.0 +
                                                                         y * (1.0 / 40320.0))))))));
      Store(p + 2 * kLanes + o, e_up * e);
    }
  }
}

// The per-component terms of WaveField::Kinematics with cos θ, sin θ = Re P, Im P and
// e^{k z} = E; out = (u_x, u_y, u_z, a_x, a_y, a_z).
template <class V>
[[gnu::always_inline]] inline void KinematicsKernel(const Block* blocks, std::size_t n,
                                                    const double* p, bool deep, double* out) {
  constexpr int kParts = kLanes / kWidth<V>;
  V ux[kParts] = {}, uy[kParts] = {}, uz[kParts] = {}, ax[kParts] = {}, ay[kParts] = {},
    az[kParts] = {};
  for (std::size_t b = 0; b < n; ++b, p += kPerBlock) {
    const Block& k = blocks[b];
    for (int part = 0; part < kParts; ++part) {
      const int o = part * kWidth<V>;
      V re, im, e_up, scale, a_omega, a_omega2, ch, sh;
      Load(re, p + o);
      Load(im, p + kLanes + o);
      Load(e_up, p + 2 * kLanes + o);
      Load(scale, k.profile_scale + o);
      Load(a_omega, k.a_omega + o);
      Load(a_omega2, k.a_omega2 + o);
      Load(ch, k.cos_heading + o);
      Load(sh, k.sin_heading + o);
      V e_down = e_up * 0.0;
      if (!deep) {
        V e2kh;
        Load(e2kh, k.exp_minus_2kh + o);
        e_down = e2kh > 0.0 ? e2kh / e_up : e_down;
      }
      const V profile_c = (e_up + e_down) * scale;  // cosh k(z+h) / sinh kh
      const V profile_s = (e_up - e_down) * scale;  // sinh k(z+h) / sinh kh
      const V u_h = a_omega * profile_c * re;
      const V du_h = -(a_omega2 * profile_c * im);
      ux[part] += u_h * ch;
      uy[part] += u_h * sh;
      uz[part] -= a_omega * profile_s * im;
      ax[part] += du_h * ch;
      ay[part] += du_h * sh;
      az[part] -= a_omega2 * profile_s * re;
    }
  }
  out[0] = Total<V>(ux);
  out[1] = Total<V>(uy);
  out[2] = Total<V>(uz);
  out[3] = Total<V>(ax);
  out[4] = Total<V>(ay);
  out[5] = Total<V>(az);
}

double RotateSse2(const Block* b, std::size_t n, double* p, double dt, double dx, double dy) {
  return RotateKernel<V2>(b, n, p, dt, dx, dy);
}
void DepthSse2(const Block* b, std::size_t n, double* p, double dz) {
  DepthKernel<V2>(b, n, p, dz);
}
void KinematicsSse2(const Block* b, std::size_t n, const double* p, bool deep, double* out) {
  KinematicsKernel<V2>(b, n, p, deep, out);
}
__attribute__((target("avx2"))) double RotateAvx2(const Block* b, std::size_t n, double* p,
                                                  double dt, double dx, double dy) {
  return RotateKernel<V4>(b, n, p, dt, dx, dy);
}
__attribute__((target("avx2"))) void DepthAvx2(const Block* b, std::size_t n, double* p,
                                               double dz) {
  DepthKernel<V4>(b, n, p, dz);
}
__attribute__((target("avx2"))) void KinematicsAvx2(const Block* b, std::size_t n, const double* p,
                                                    bool deep, double* out) {
  KinematicsKernel<V4>(b, n, p, deep, out);
}

}  // namespace

WaveKinematicsTracker::WaveKinematicsTracker(const WaveField& field, double resync_period_s,
                                             Kernel kernel)
    : depth_m_(field.depth_m()),
      above_mean_level_(field.above_mean_level()),
      resync_period_s_(resync_period_s) {
  if (!(resync_period_s > 0.0) || !std::isfinite(resync_period_s))
    throw std::invalid_argument("WaveKinematicsTracker: resync_period_s must lie in (0, inf)");
  avx2_ = simd::UseAvx2(kernel, "WaveKinematicsTracker");
  const auto terms = field.terms();
  auto data = std::make_shared<Blocks>();
  data->blocks.assign((terms.size() + kLanes - 1) / kLanes, Blocks::Block{});  // padding: a = 0
  for (std::size_t i = 0; i < terms.size(); ++i) {
    const WaveField::Term& t = terms[i];
    Blocks::Block& b = data->blocks[i / kLanes];
    const std::size_t l = i % kLanes;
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
  double* p = state.data() + kHeaderSize;
  const auto& blocks = data_->blocks;
  const double epoch = std::floor(t_s / resync_period_s_);
  const double dt = t_s - state[kTime], dx = x_m - state[kX], dy = y_m - state[kY];
  // |δθ_k| <= ω_max |δt| + k_max (|δx| + |δy|), since |k_x|, |k_y| <= k.
  const double bound = omega_max_ * std::abs(dt) + k_max_ * (std::abs(dx) + std::abs(dy));
  double eta = 0;
  if (state[kValid] == 1.0 && state[kEpoch] == epoch && bound <= kMaxIncrement) {
    eta = (avx2_ ? RotateAvx2 : RotateSse2)(blocks.data(), blocks.size(), p, dt, dx, dy);
  } else {
    double lanes[kLanes] = {};
    for (const Blocks::Block& b : blocks) {
      for (int l = 0; l < kLanes; ++l) {
        const double theta = b.omega[l] * t_s - (b.kx[l] * x_m + b.ky[l] * y_m) + b.phase[l];
        p[l] = std::cos(theta);
        p[kLanes + l] = std::sin(theta);
        lanes[l] += b.amplitude_m[l] * p[l];
      }
      p += kPerBlock;
    }
    eta = (lanes[0] + lanes[1]) + (lanes[2] + lanes[3]);
    state[kValid] = 1.0;
    state[kEpoch] = epoch;
    state[kDepthValid] = 0.0;  // the depth factors resync with the phasors
  }
  state[kTime] = t_s;
  state[kX] = x_m;
  state[kY] = y_m;
  state[kEta] = eta;
  return eta;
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

// (z, phasors at (x, y, t)) => (u, ∂u/∂t, η) at the evaluation depth.
WaveKinematics WaveKinematicsTracker::Kinematics(double z_m, std::span<double> state) const {
  if (state.size() != static_cast<std::size_t>(state_size()) || state[kValid] != 1.0)
    throw std::invalid_argument("WaveKinematicsTracker: Kinematics before Elevation_m");
  double* p = state.data() + kHeaderSize;
  const auto& blocks = data_->blocks;
  const double z_eval_m = EvaluationDepth_m(z_m, state[kEta]);
  const double dz = z_eval_m - state[kDepth];
  if (state[kDepthValid] == 1.0 && k_max_ * std::abs(dz) <= kMaxIncrement) {
    (avx2_ ? DepthAvx2 : DepthSse2)(blocks.data(), blocks.size(), p, dz);
  } else {
    double* q = p;
    for (const Blocks::Block& b : blocks) {
      for (int l = 0; l < kLanes; ++l) q[2 * kLanes + l] = std::exp(b.k[l] * z_eval_m);
      q += kPerBlock;
    }
    state[kDepthValid] = 1.0;
  }
  state[kDepth] = z_eval_m;
  double sums[6];
  (avx2_ ? KinematicsAvx2 : KinematicsSse2)(blocks.data(), blocks.size(), p, std::isinf(depth_m_),
                                            sums);
  WaveKinematics out{};
  for (int i = 0; i < 3; ++i) {
    out.velocity_m_per_s[i] = sums[i];
    out.acceleration_m_per_s2[i] = sums[3 + i];
  }
  out.elevation_m = state[kEta];
  return out;
}

}  // namespace ahcsim

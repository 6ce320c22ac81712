#include "sea/phasor_series.h"

#include <cmath>
#include <stdexcept>
#include <vector>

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

// Per pair of components: ω-weights, the exact rotation e^{iω dt}, and C_kc per channel. The
// phasors sit in the state as [Re z ×2, Im z ×2] per pair.
struct PhasorSeries::Blocks {
  struct Block {
    V2 omega, minus_omega, minus_omega2, rot_re, rot_im;
    V2 c_re[kMaxChannels], c_im[kMaxChannels];
  };
  std::vector<Block> blocks;
};

PhasorSeries::PhasorSeries(std::span<const double> omega,
                           std::span<const std::complex<double>> coefficients, int channels,
                           double dt_s, int resync_steps)
    : channels_(channels), dt_s_(dt_s), resync_steps_(resync_steps) {
  if (channels < 1 || channels > kMaxChannels)
    throw std::invalid_argument("PhasorSeries: channels must lie in [1, 6]");
  if (coefficients.size() != omega.size() * static_cast<std::size_t>(channels))
    throw std::invalid_argument("PhasorSeries: need one coefficient per component and channel");
  if (!(dt_s > 0.0) || !std::isfinite(dt_s))
    throw std::invalid_argument("PhasorSeries: dt_s must lie in (0, inf)");
  if (resync_steps < 1) throw std::invalid_argument("PhasorSeries: resync_steps must be >= 1");
  auto data = std::make_shared<Blocks>();
  data->blocks.assign((omega.size() + 1) / 2, Blocks::Block{});
  for (auto& b : data->blocks) b.rot_re = V2{1.0, 1.0};  // the padding does not rotate
  for (std::size_t i = 0; i < omega.size(); ++i) {
    const double w = omega[i];
    if (!std::isfinite(w) || w < 0.0)
      throw std::invalid_argument("PhasorSeries: omega must be finite and >= 0");
    Blocks::Block& b = data->blocks[i / 2];
    const int l = static_cast<int>(i % 2);
    b.omega[l] = w;
    b.minus_omega[l] = -w;
    b.minus_omega2[l] = -w * w;
    b.rot_re[l] = std::cos(w * dt_s);
    b.rot_im[l] = std::sin(w * dt_s);
    for (int c = 0; c < channels; ++c) {
      const std::complex<double> C =
          coefficients[i * static_cast<std::size_t>(channels) + static_cast<std::size_t>(c)];
      b.c_re[c][l] = C.real();
      b.c_im[c][l] = C.imag();
    }
  }
  data_ = std::move(data);
}

int PhasorSeries::state_size() const {
  return kHeaderSize + 4 * static_cast<int>(data_->blocks.size());
}

void PhasorSeries::ExactPhasors(std::int64_t k, double* z) const {
  const double t_s = static_cast<double>(k) * dt_s_;
  for (const Blocks::Block& b : data_->blocks) {
    for (int l = 0; l < 2; ++l) {
      z[l] = std::cos(b.omega[l] * t_s);
      z[2 + l] = std::sin(b.omega[l] * t_s);
    }
    z += 4;
  }
}

// ṡ_c = −Σ ω Im(C z), Im(C z) = C_r z_i + C_i z_r.
void PhasorSeries::Rate(const double* z, double* rate) const {
  V2 sum[kMaxChannels] = {};
  for (const Blocks::Block& b : data_->blocks) {
    const V2 zr = Load(z), zi = Load(z + 2);
    for (int c = 0; c < channels_; ++c) sum[c] += b.minus_omega * (b.c_re[c] * zi + b.c_im[c] * zr);
    z += 4;
  }
  for (int c = 0; c < channels_; ++c) rate[c] = sum[c][0] + sum[c][1];
}

// (k, z_k and ṡ(t_k) if cached) => s, ṡ, s̈ at t_k and ṡ at t_{k+1}; the state holds z_{k+1}.
void PhasorSeries::Step(std::int64_t k, std::span<double> state, double* value, double* rate,
                        double* accel, double* next_rate) const {
  if (state.size() != static_cast<std::size_t>(state_size()))
    throw std::invalid_argument("PhasorSeries: state has the wrong size");
  double* const z = state.data() + kHeaderSize;
  if (state[kCachedStepPlusOne] == static_cast<double>(k + 1)) {
    for (int c = 0; c < channels_; ++c) rate[c] = state[kCachedRate + c];
  } else {
    ExactPhasors(k, z);
    Rate(z, rate);
  }
  // s_c = Σ Re(C z) and s̈_c = −Σ ω² Re(C z), Re(C z) = C_r z_r − C_i z_i.
  V2 xs[kMaxChannels] = {}, as[kMaxChannels] = {};
  const double* p = z;
  for (const Blocks::Block& b : data_->blocks) {
    const V2 zr = Load(p), zi = Load(p + 2);
    for (int c = 0; c < channels_; ++c) {
      const V2 re = b.c_re[c] * zr - b.c_im[c] * zi;
      xs[c] += re;
      as[c] += b.minus_omega2 * re;
    }
    p += 4;
  }
  for (int c = 0; c < channels_; ++c) {
    value[c] = xs[c][0] + xs[c][1];
    accel[c] = as[c][0] + as[c][1];
  }

  if ((k + 1) % resync_steps_ == 0) {
    ExactPhasors(k + 1, z);
  } else {
    double* q = z;
    for (const Blocks::Block& b : data_->blocks) {
      const V2 zr = Load(q), zi = Load(q + 2);
      Store(q, zr * b.rot_re - zi * b.rot_im);
      Store(q + 2, zr * b.rot_im + zi * b.rot_re);
      q += 4;
    }
  }
  Rate(z, next_rate);
  state[kCachedStepPlusOne] = static_cast<double>(k + 2);
  for (int c = 0; c < channels_; ++c) state[kCachedRate + c] = next_rate[c];
}

}  // namespace ahcsim

#include "sea/phasor_series.h"

#include <cmath>
#include <stdexcept>
#include <vector>

#include "sea/simd_lanes.h"

namespace ahcsim {
using namespace simd;  // NOLINT: this file's kernels are written in its lanes

// Per block of four components: ω-weights, the exact rotation e^{iω dt}, and C_kc per channel.
// The phasors sit in the state as [Re z ×4, Im z ×4] per block.
struct PhasorSeries::Blocks {
  struct alignas(32) Block {
    double omega[kLanes], minus_omega[kLanes], minus_omega2[kLanes];
    double rot_re[kLanes], rot_im[kLanes];
    double c_re[kMaxChannels][kLanes], c_im[kMaxChannels][kLanes];
  };
  std::vector<Block> blocks;
};

namespace {

using Block = PhasorSeries::Blocks::Block;

// Both kernels run the same per-lane operations in the same order (no fused multiply-add), so
// SSE2 and AVX2 give the same bits; V2 processes a block as two halves.

// ṡ_c = −Σ ω Im(C z), Im(C z) = C_r z_i + C_i z_r.
template <class V>
[[gnu::always_inline]] inline void RateKernel(const Block* blocks, std::size_t n, int channels,
                                              const double* z, double* rate) {
  constexpr int kParts = kLanes / kWidth<V>;
  V sum[PhasorSeries::kMaxChannels][kParts] = {};
  for (std::size_t b = 0; b < n; ++b, z += 2 * kLanes) {
    for (int p = 0; p < kParts; ++p) {
      const int o = p * kWidth<V>;
      V zr, zi, w, cr, ci;
      Load(zr, z + o);
      Load(zi, z + kLanes + o);
      Load(w, blocks[b].minus_omega + o);
      for (int c = 0; c < channels; ++c) {
        Load(cr, blocks[b].c_re[c] + o);
        Load(ci, blocks[b].c_im[c] + o);
        sum[c][p] += w * (cr * zi + ci * zr);
      }
    }
  }
  for (int c = 0; c < channels; ++c) rate[c] = Total<V>(sum[c]);
}

// s_c = Σ Re(C z), s̈_c = −Σ ω² Re(C z) with Re(C z) = C_r z_r − C_i z_i; then z ← z·R.
template <class V>
[[gnu::always_inline]] inline void ValueKernel(const Block* blocks, std::size_t n, int channels,
                                               double* z, bool rotate, double* value,
                                               double* accel) {
  constexpr int kParts = kLanes / kWidth<V>;
  V xs[PhasorSeries::kMaxChannels][kParts] = {}, as[PhasorSeries::kMaxChannels][kParts] = {};
  for (std::size_t b = 0; b < n; ++b, z += 2 * kLanes) {
    const Block& k = blocks[b];
    for (int p = 0; p < kParts; ++p) {
      const int o = p * kWidth<V>;
      V zr, zi, w2, cr, ci;
      Load(zr, z + o);
      Load(zi, z + kLanes + o);
      Load(w2, k.minus_omega2 + o);
      for (int c = 0; c < channels; ++c) {
        Load(cr, k.c_re[c] + o);
        Load(ci, k.c_im[c] + o);
        const V re = cr * zr - ci * zi;
        xs[c][p] += re;
        as[c][p] += w2 * re;
      }
      if (rotate) {
        V rr, ri;
        Load(rr, k.rot_re + o);
        Load(ri, k.rot_im + o);
        Store<V>(z + o, zr * rr - zi * ri);
        Store<V>(z + kLanes + o, zr * ri + zi * rr);
      }
    }
  }
  for (int c = 0; c < channels; ++c) {
    value[c] = Total<V>(xs[c]);
    accel[c] = Total<V>(as[c]);
  }
}

void RateSse2(const Block* b, std::size_t n, int ch, const double* z, double* rate) {
  RateKernel<V2>(b, n, ch, z, rate);
}
void ValueSse2(const Block* b, std::size_t n, int ch, double* z, bool rotate, double* value,
               double* accel) {
  ValueKernel<V2>(b, n, ch, z, rotate, value, accel);
}
__attribute__((target("avx2"))) void RateAvx2(const Block* b, std::size_t n, int ch,
                                              const double* z, double* rate) {
  RateKernel<V4>(b, n, ch, z, rate);
}
__attribute__((target("avx2"))) void ValueAvx2(const Block* b, std::size_t n, int ch, double* z,
                                               bool rotate, double* value, double* accel) {
  ValueKernel<V4>(b, n, ch, z, rotate, value, accel);
}

}  // namespace

PhasorSeries::PhasorSeries(std::span<const double> omega,
                           std::span<const std::complex<double>> coefficients, int channels,
                           double dt_s, int resync_steps, Kernel kernel)
    : channels_(channels), dt_s_(dt_s), resync_steps_(resync_steps) {
  if (channels < 1 || channels > kMaxChannels)
    throw std::invalid_argument("PhasorSeries: channels must lie in [1, 6]");
  if (coefficients.size() != omega.size() * static_cast<std::size_t>(channels))
    throw std::invalid_argument("PhasorSeries: need one coefficient per component and channel");
  if (!(dt_s > 0.0) || !std::isfinite(dt_s))
    throw std::invalid_argument("PhasorSeries: dt_s must lie in (0, inf)");
  if (resync_steps < 1) throw std::invalid_argument("PhasorSeries: resync_steps must be >= 1");
  avx2_ = simd::UseAvx2(kernel, "PhasorSeries");
  auto data = std::make_shared<Blocks>();
  data->blocks.assign((omega.size() + kLanes - 1) / kLanes, Blocks::Block{});
  for (auto& b : data->blocks)
    for (double& r : b.rot_re) r = 1.0;  // the padding (C = 0) does not rotate
  for (std::size_t i = 0; i < omega.size(); ++i) {
    const double w = omega[i];
    if (!std::isfinite(w) || w < 0.0)
      throw std::invalid_argument("PhasorSeries: omega must be finite and >= 0");
    Blocks::Block& b = data->blocks[i / kLanes];
    const std::size_t l = i % kLanes;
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
  return kHeaderSize + 2 * kLanes * static_cast<int>(data_->blocks.size());
}

void PhasorSeries::ExactPhasors(std::int64_t k, double* z) const {
  const double t_s = static_cast<double>(k) * dt_s_;
  for (const Blocks::Block& b : data_->blocks) {
    for (int l = 0; l < kLanes; ++l) {
      z[l] = std::cos(b.omega[l] * t_s);
      z[kLanes + l] = std::sin(b.omega[l] * t_s);
    }
    z += 2 * kLanes;
  }
}

void PhasorSeries::Rate(const double* z, double* rate) const {
  const auto& b = data_->blocks;
  (avx2_ ? RateAvx2 : RateSse2)(b.data(), b.size(), channels_, z, rate);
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
  const bool resync = (k + 1) % resync_steps_ == 0;
  const auto& b = data_->blocks;
  (avx2_ ? ValueAvx2 : ValueSse2)(b.data(), b.size(), channels_, z, !resync, value, accel);
  if (resync) ExactPhasors(k + 1, z);
  Rate(z, next_rate);
  state[kCachedStepPlusOne] = static_cast<double>(k + 2);
  for (int c = 0; c < channels_; ++c) state[kCachedRate + c] = next_rate[c];
}

}  // namespace ahcsim

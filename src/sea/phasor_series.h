// Sums of harmonics s_c(t) = Σ_k Re(C_kc e^{iω_k t}) and their first two derivatives on the
// macro-step grid t_k = k·dt, advanced by exact phasor rotations instead of a sin and cos per
// component per step, with a periodic direct resync (docs/performance.md "The sea"). The
// phasors live in a caller-owned span (mjData::userdata); the result at step k depends only on
// k and the resync rule, so a copied state continues bit-identically.
#pragma once

#include <complex>
#include <cstdint>
#include <memory>
#include <span>

namespace ahcsim {

class PhasorSeries {
 public:
  static constexpr int kMaxChannels = 6;
  static constexpr int kDefaultResyncSteps = 1000;

  // The sums run in four interleaved partial sums (blocks of four components), as two SSE2
  // halves or one AVX2 vector: the same operations in the same order, so both give the same bits
  // (tests/sea/phasor_series_test.cc); kAuto picks AVX2 when the CPU has it.
  enum class Kernel { kAuto, kSse2, kAvx2 };

  // coefficients[k·channels + c] = C_kc for component k with frequency omega[k] >= 0.
  // 1 <= channels <= kMaxChannels, dt_s > 0, resync_steps >= 1, kAvx2 only on an AVX2 CPU;
  // throws std::invalid_argument.
  PhasorSeries(std::span<const double> omega_rad_per_s,
               std::span<const std::complex<double>> coefficients, int channels, double dt_s,
               int resync_steps = kDefaultResyncSteps, Kernel kernel = Kernel::kAuto);

  // Doubles of state; an all-zero state (mj_resetData) means "nothing cached".
  int state_size() const;
  int channels() const { return channels_; }

  // (k, state) => per channel s, ṡ, s̈ at t_k = k·dt and ṡ at t_{k+1}; the state moves to
  // step k + 1. Each output has channels() entries.
  void Step(std::int64_t k, std::span<double> state, double* value, double* rate, double* accel,
            double* next_rate) const;

  struct Blocks;  // per block of four components (the .cc)

 private:
  enum Header : int { kCachedStepPlusOne = 0, kCachedRate = 1, kHeaderSize = 1 + kMaxChannels };
  // Direct z = e^{iω t} at step k.
  void ExactPhasors(std::int64_t k, double* z) const;
  // Σ_k −ω_k Im(C_kc z_k) per channel.
  void Rate(const double* z, double* rate) const;

  int channels_;
  double dt_s_;
  int resync_steps_;
  bool avx2_ = false;
  std::shared_ptr<const Blocks> data_;
};

}  // namespace ahcsim

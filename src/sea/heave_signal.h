// Prescribed vertical motion x(t) with its first two derivatives, exact at any time.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "sea/heave_sample.h"

namespace ahcsim {

class HeaveSignal {
 public:
  virtual ~HeaveSignal() = default;
  virtual HeaveSample At(double t_s) const = 0;
};

// x = 0: a calm sea.
class CalmHeave final : public HeaveSignal {
 public:
  HeaveSample At(double) const override { return {}; }
};

// x = A sin(2π t / T + φ).
class RegularHeave final : public HeaveSignal {
 public:
  RegularHeave(double amplitude_m, double period_s, double phase_rad);
  HeaveSample At(double t_s) const override;

 private:
  double amplitude_m_, omega_rad_per_s_, phase_rad_;
};

// One harmonic of an irregular record: a cos(ω t + φ).
struct WaveComponent {
  double amplitude_m;
  double omega_rad_per_s;
  double phase_rad;
};

// Sum of harmonics, x = Σ a_k cos(ω_k t + φ_k).
class IrregularHeave final : public HeaveSignal {
 public:
  explicit IrregularHeave(std::vector<WaveComponent> components);
  HeaveSample At(double t_s) const override;
  const std::vector<WaveComponent>& components() const { return components_; }

 private:
  std::vector<WaveComponent> components_;
};

}  // namespace ahcsim

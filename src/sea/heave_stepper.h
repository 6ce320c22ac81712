// A HeaveSignal on the macro-step grid t_k = k·dt: the sample at t_k and the rate at t_{k+1}.
// An IrregularHeave (hundreds of components) goes through a PhasorSeries (sea/phasor_series.h),
// within ~1e-14 of IrregularHeave::At; any other signal is evaluated directly by At (exactly as
// before: At(k·dt) and At(k·dt + dt)).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>

#include "sea/heave_signal.h"
#include "sea/phasor_series.h"

namespace ahcsim {

class HeaveStepper {
 public:
  HeaveStepper(std::shared_ptr<const HeaveSignal> signal, double dt_s,
               int resync_steps = PhasorSeries::kDefaultResyncSteps);

  // Doubles of state (0 for a directly evaluated signal); all-zero means "nothing cached".
  int state_size() const { return series_ ? series_->state_size() : 0; }

  // (k, state) => x, ẋ, ẍ at t_k and ẋ at t_{k+1}; the state moves to step k + 1.
  void Step(std::int64_t k, std::span<double> state, HeaveSample* now,
            double* next_rate_m_per_s) const;

 private:
  std::shared_ptr<const HeaveSignal> signal_;
  double dt_s_;
  std::optional<PhasorSeries> series_;
};

}  // namespace ahcsim

#include "sea/heave_stepper.h"

#include <complex>
#include <vector>

namespace ahcsim {

HeaveStepper::HeaveStepper(std::shared_ptr<const HeaveSignal> signal, double dt_s, int resync_steps)
    : signal_(std::move(signal)), dt_s_(dt_s) {
  if (const auto* irregular = dynamic_cast<const IrregularHeave*>(signal_.get())) {
    // a cos(ωt + φ) = Re(a e^{iφ} e^{iωt})
    std::vector<double> omega;
    std::vector<std::complex<double>> coefficients;
    for (const WaveComponent& c : irregular->components()) {
      omega.push_back(c.omega_rad_per_s);
      coefficients.push_back(std::polar(c.amplitude_m, c.phase_rad));
    }
    series_.emplace(omega, coefficients, 1, dt_s, resync_steps);
  }
}

void HeaveStepper::Step(std::int64_t k, std::span<double> state, HeaveSample* now,
                        double* next_rate_m_per_s) const {
  if (series_) {
    series_->Step(k, state, &now->x_m, &now->v_m_per_s, &now->a_m_per_s2, next_rate_m_per_s);
    return;
  }
  const double t_s = static_cast<double>(k) * dt_s_;
  *now = signal_->At(t_s);
  *next_rate_m_per_s = signal_->At(t_s + dt_s_).v_m_per_s;
}

}  // namespace ahcsim

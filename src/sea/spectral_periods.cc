#include "sea/spectral_periods.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace ahcsim {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

void CheckPeriod(double T_s, const char* who, const char* name) {
  if (!(T_s > 0.0) || !std::isfinite(T_s))
    throw std::invalid_argument(std::string(who) + ": " + name + " = " + std::to_string(T_s) +
                                " must lie in (0, inf) s");
}

}  // namespace

SpectralPeriods IttcPeriods(double T1_s) {
  CheckPeriod(T1_s, "IttcPeriods", "T1_s");
  const double B = 691.0 / std::pow(T1_s, 4);
  const double omega_p = std::pow(4.0 * B / 5.0, 0.25);
  SpectralPeriods p;
  p.Tp_s = kTwoPi / omega_p;
  p.T1_s = kTwoPi / (std::pow(B, 0.25) * std::tgamma(0.75));
  p.Tz_s = kTwoPi / std::pow(std::numbers::pi * B, 0.25);
  return p;
}

SpectralPeriods JonswapPeriods(double Tp_s, double gamma) {
  CheckPeriod(Tp_s, "JonswapPeriods", "Tp_s");
  if (!(gamma >= 1.0 && gamma <= 20.0))
    throw std::invalid_argument("JonswapPeriods: gamma = " + std::to_string(gamma) +
                                " must lie in [1, 20]");
  // Composite Simpson on t ∈ [0, 4]: exp(−5/4 t⁴) < 1e-138 beyond. The γ peak at t = 1 has a
  // width of about 0.07 in t, so 2e-4 steps resolve it to better than 1e-9.
  constexpr int kIntervals = 20000;
  constexpr double kTMax = 4.0;
  const double h = kTMax / kIntervals;
  const double ln_gamma = std::log(gamma);
  double I0 = 0, I1 = 0, I2 = 0;           // I_n = ∫ t^(3−n) exp(−5/4 t⁴) γ^r dt
  for (int i = 1; i <= kIntervals; ++i) {  // t = 0 contributes 0 to every I_n (n <= 2)
    const double t = i * h;
    const double x = 1.0 / t;  // ω/ω_p
    const double sigma = x <= 1.0 ? 0.07 : 0.09;
    const double r = std::exp(-(x - 1.0) * (x - 1.0) / (2.0 * sigma * sigma));
    const double w = (i == kIntervals ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0)) * h / 3.0;
    const double f = w * t * std::exp(-1.25 * t * t * t * t + r * ln_gamma);
    I2 += f;
    I1 += f * t;
    I0 += f * t * t;
  }
  SpectralPeriods p;
  p.Tp_s = Tp_s;
  p.T1_s = Tp_s * I0 / I1;
  p.Tz_s = Tp_s * std::sqrt(I0 / I2);
  return p;
}

}  // namespace ahcsim

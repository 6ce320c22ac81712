// Characteristic periods of the sea spectra from their spectral moments m_n = ∫ ω^n S(ω) dω:
//   Tp = 2π/ω_p (peak),  T1 = 2π m0/m1 (mean),  Tz = 2π √(m0/m2) (mean zero-up-crossing).
// Scatter diagrams are tabulated in Tz; scenarios give the ITTC spectrum by T1 and JONSWAP by Tp,
// so an operability table converts with these (docs/sweep.md, "Periods").
#pragma once

namespace ahcsim {

struct SpectralPeriods {
  double Tp_s = 0;
  double T1_s = 0;
  double Tz_s = 0;
};

// ITTC two-parameter spectrum of parameter T1 (sea/spectrum.h), in closed form with
// S = A ω⁻⁵ exp(−B ω⁻⁴), B = 691/T1⁴: ω_p = (4B/5)^¼, m1/m0 = B^¼ Γ(3/4), m2/m0 = √(πB).
// So Tz = 2π T1 / (691 π)^¼ = 0.9205 T1 and Tp = 1.2958 T1. Throws std::invalid_argument unless
// T1 > 0.
SpectralPeriods IttcPeriods(double T1_s);

// JONSWAP(Tp, γ) (sea/spectrum.h) by quadrature in t = ω_p/ω, where the moments are smooth:
// m_n ∝ ω_pⁿ ∫₀^∞ t^(3−n) exp(−5/4 t⁴) γ^r(1/t) dt. γ = 1 (Pierson–Moskowitz) gives
// Tz = Tp √(0.2 / (¼ √(π/1.25))) = 0.7104 Tp. Throws std::invalid_argument unless Tp > 0 and
// 1 <= γ <= 20.
SpectralPeriods JonswapPeriods(double Tp_s, double gamma);

}  // namespace ahcsim

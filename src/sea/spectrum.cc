#include "sea/spectrum.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "io/splitmix64.h"

namespace ahcsim {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
// exp(−e) is below the smallest normal double for e > 708; the spectrum is 0 there, and
// skipping it avoids 0 · ∞ from ω⁻⁵ at tiny ω.
constexpr double kMaxExponent = 700.0;

// (seed, component, stream) => uniform in [0, 1), from the top 53 bits; counter-based, so
// component k's draws depend only on (seed, k) and not on n or on draw order.
double Uniform01(std::uint64_t seed, std::uint64_t component, std::uint64_t stream) {
  const std::uint64_t h = SplitMix64(SplitMix64(SplitMix64(seed) ^ component) ^ stream);
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

void CheckPositive(double value, const char* who, const char* name) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string(who) + ": " + name + " = " + std::to_string(value) +
                                " must lie in (0, inf)");
  }
}

void CheckHs(double Hs_m, const char* who) {
  if (!(Hs_m >= 0.0) || !std::isfinite(Hs_m)) {
    throw std::invalid_argument(std::string(who) + ": Hs_m = " + std::to_string(Hs_m) +
                                " must lie in [0, inf) m");
  }
}

// (spectrum, ω_p, seed, options) => components at a uniform random frequency inside each of n
// equal bins, amplitude √(2 S(ω_k) Δω), uniform random phase in [0, 2π).
template <class Spectrum>
std::vector<WaveComponent> Discretise(const Spectrum& spectrum_m2s, double omega_peak_rad_per_s,
                                      std::uint64_t seed, const DiscretisationOptions& options,
                                      const char* who) {
  if (options.n_components < 1 || options.n_components > 1000000) {
    throw std::invalid_argument(std::string(who) + ": n_components = " +
                                std::to_string(options.n_components) + " must lie in [1, 1000000]");
  }
  if (!(options.omega_min_rad_per_s >= 0.0) || !(options.omega_max_rad_per_s >= 0.0) ||
      !std::isfinite(options.omega_min_rad_per_s) || !std::isfinite(options.omega_max_rad_per_s)) {
    throw std::invalid_argument(std::string(who) +
                                ": omega_min_rad_per_s and omega_max_rad_per_s must lie in "
                                "[0, inf) rad/s (0: chosen from the spectrum)");
  }
  const double omega_min =
      options.omega_min_rad_per_s > 0.0 ? options.omega_min_rad_per_s : 0.5 * omega_peak_rad_per_s;
  const double omega_max =
      options.omega_max_rad_per_s > 0.0 ? options.omega_max_rad_per_s : 4.0 * omega_peak_rad_per_s;
  if (!(omega_max > omega_min)) {
    throw std::invalid_argument(std::string(who) +
                                ": omega_max_rad_per_s = " + std::to_string(omega_max) +
                                " must exceed omega_min_rad_per_s = " + std::to_string(omega_min));
  }
  const auto n = static_cast<std::size_t>(options.n_components);
  const double d_omega = (omega_max - omega_min) / static_cast<double>(n);
  std::vector<WaveComponent> components(n);
  for (std::size_t k = 0; k < n; ++k) {
    // Stream 0 jitters the frequency inside bin k, stream 1 draws the phase.
    const double omega = omega_min + (static_cast<double>(k) + Uniform01(seed, k, 0)) * d_omega;
    components[k].omega_rad_per_s = omega;
    components[k].amplitude_m = std::sqrt(2.0 * spectrum_m2s(omega) * d_omega);
    components[k].phase_rad = kTwoPi * Uniform01(seed, k, 1);
  }
  return components;
}

// x = ω/ω_p => JONSWAP peak-shape exponent r(x) with σ = 0.07 below the peak, 0.09 above.
double JonswapShapeExponent(double x) {
  const double sigma = x <= 1.0 ? 0.07 : 0.09;
  return std::exp(-(x - 1.0) * (x - 1.0) / (2.0 * sigma * sigma));
}

// (ω, Hs, ω_p, γ, C) => JONSWAP S(ω) with a precomputed normalisation C.
double JonswapWithNormalisation(double omega, double Hs_m, double omega_peak, double gamma,
                                double normalisation) {
  if (!(omega > 0.0)) return 0.0;
  const double ratio_4 = std::pow(omega_peak / omega, 4.0);
  const double exponent = 1.25 * ratio_4;
  if (exponent > kMaxExponent) return 0.0;
  // 5/16 Hs² ω_p⁴ ω⁻⁵ = 5/16 Hs² (ω_p/ω)⁴ / ω.
  const double pm = 5.0 / 16.0 * Hs_m * Hs_m * ratio_4 / omega * std::exp(-exponent);
  return normalisation * pm * std::pow(gamma, JonswapShapeExponent(omega / omega_peak));
}

void CheckGamma(double gamma, const char* who) {
  if (!(gamma >= 1.0 && gamma <= 20.0)) {
    throw std::invalid_argument(std::string(who) + ": gamma = " + std::to_string(gamma) +
                                " must lie in [1, 20]");
  }
}

}  // namespace

// (ω, Hs, T1) => S(ω) = 173 Hs² / (T1⁴ ω⁵) · exp(−691 / (T1⁴ ω⁴)); 0 for ω <= 0.
double IttcSpectrum_m2s(double omega_rad_per_s, double Hs_m, double T1_s) {
  CheckHs(Hs_m, "IttcSpectrum");
  CheckPositive(T1_s, "IttcSpectrum", "T1_s");
  if (!(omega_rad_per_s > 0.0)) return 0.0;
  const double T1_4 = T1_s * T1_s * T1_s * T1_s;
  const double omega_4 = omega_rad_per_s * omega_rad_per_s * omega_rad_per_s * omega_rad_per_s;
  const double exponent = 691.0 / (T1_4 * omega_4);
  if (exponent > kMaxExponent) return 0.0;
  return 173.0 * Hs_m * Hs_m / (T1_4 * omega_4 * omega_rad_per_s) * std::exp(-exponent);
}

std::vector<WaveComponent> DiscretiseIttc(double Hs_m, double T1_s, std::uint64_t seed,
                                          const DiscretisationOptions& options) {
  CheckHs(Hs_m, "DiscretiseIttc");
  CheckPositive(T1_s, "DiscretiseIttc", "T1_s");
  // dS/dω = 0 gives ω_p⁴ = (4/5)·691/T1⁴, i.e. ω_p = 4.849/T1 (the "4.85/T1" of the ITTC form).
  const double omega_peak = std::pow(4.0 * 691.0 / 5.0, 0.25) / T1_s;
  return Discretise([&](double w) { return IttcSpectrum_m2s(w, Hs_m, T1_s); }, omega_peak, seed,
                    options, "DiscretiseIttc");
}

// γ => C(γ) by the midpoint rule on u ∈ (0, 1), where the PM part becomes du and the integrand
// γ^r is bounded and smooth (second derivative jumps only at x = 1); 4096 points give < 1e-7.
double JonswapNormalisation(double gamma) {
  CheckGamma(gamma, "JonswapNormalisation");
  constexpr int kPoints = 4096;
  double sum = 0.0;
  for (int i = 0; i < kPoints; ++i) {
    const double u = (static_cast<double>(i) + 0.5) / kPoints;
    const double x = std::pow(1.25 / -std::log(u), 0.25);
    sum += std::pow(gamma, JonswapShapeExponent(x));
  }
  return kPoints / sum;
}

// (ω, Hs, Tp, γ) => JONSWAP S(ω), normalised so that ∫S dω = Hs²/16.
double JonswapSpectrum_m2s(double omega_rad_per_s, double Hs_m, double Tp_s, double gamma) {
  return JonswapSpectrum_m2s(omega_rad_per_s, Hs_m, Tp_s, gamma, JonswapNormalisation(gamma));
}

double JonswapSpectrum_m2s(double omega_rad_per_s, double Hs_m, double Tp_s, double gamma,
                           double normalisation) {
  CheckHs(Hs_m, "JonswapSpectrum");
  CheckPositive(Tp_s, "JonswapSpectrum", "Tp_s");
  CheckGamma(gamma, "JonswapSpectrum");
  CheckPositive(normalisation, "JonswapSpectrum", "normalisation");
  return JonswapWithNormalisation(omega_rad_per_s, Hs_m, kTwoPi / Tp_s, gamma, normalisation);
}

std::vector<WaveComponent> DiscretiseJonswap(double Hs_m, double Tp_s, double gamma,
                                             std::uint64_t seed,
                                             const DiscretisationOptions& options) {
  CheckHs(Hs_m, "DiscretiseJonswap");
  CheckPositive(Tp_s, "DiscretiseJonswap", "Tp_s");
  const double omega_peak = kTwoPi / Tp_s;
  const double normalisation = JonswapNormalisation(gamma);
  return Discretise(
      [&](double w) { return JonswapWithNormalisation(w, Hs_m, omega_peak, gamma, normalisation); },
      omega_peak, seed, options, "DiscretiseJonswap");
}

}  // namespace ahcsim

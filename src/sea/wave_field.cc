#include "sea/wave_field.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

namespace ahcsim {
namespace {

// Above this ω²h/g, tanh(kh) with kh >= ω²h/g differs from 1 by < 2e-17, below half an ulp of
// 1, so the deep-water root is exact in double precision.
constexpr double kDeepWaterArgument = 20.0;
constexpr int kMaxNewtonIterations = 60;

std::string Num(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

}  // namespace

// (ω, h, g) => k. Newton on F(y) = y tanh y − x with y = kh and x = ω²h/g; the start
// y₀ = x / √tanh x (Eckart 1952) is within 5% of the root for every x, and F is increasing, so
// Newton converges in a few steps.
double WaveNumber_rad_per_m(double omega_rad_per_s, double depth_m, double g) {
  if (!std::isfinite(omega_rad_per_s) || omega_rad_per_s < 0.0) {
    throw std::invalid_argument("WaveNumber_rad_per_m: omega_rad_per_s = " + Num(omega_rad_per_s) +
                                " must lie in [0, inf)");
  }
  if (!(depth_m > 0.0)) {
    throw std::invalid_argument("WaveNumber_rad_per_m: depth_m = " + Num(depth_m) +
                                " must lie in (0, inf]");
  }
  if (!(g > 0.0) || !std::isfinite(g)) {
    throw std::invalid_argument("WaveNumber_rad_per_m: g = " + Num(g) + " must lie in (0, inf)");
  }
  const double k_deep = omega_rad_per_s * omega_rad_per_s / g;
  if (std::isinf(depth_m)) return k_deep;
  const double x = k_deep * depth_m;
  if (x > kDeepWaterArgument || x == 0.0) return k_deep;
  double y = x / std::sqrt(std::tanh(x));
  for (int i = 0; i < kMaxNewtonIterations; ++i) {
    const double t = std::tanh(y);
    const double f = y * t - x;
    const double df = t + y * (1.0 - t * t);
    const double step = f / df;
    y -= step;
    if (std::abs(step) <= 4.0 * std::numeric_limits<double>::epsilon() * y) break;
  }
  return y / depth_m;
}

WaveField::WaveField(std::vector<WaveComponent> components, double heading_rad, double depth_m,
                     double g_m_per_s2)
    : WaveField(std::move(components), heading_rad,
                WaveFieldOptions{depth_m, g_m_per_s2, {}, AboveMeanLevel::kConstant}) {}

WaveField::WaveField(std::vector<WaveComponent> components, double mean_heading_rad,
                     const WaveFieldOptions& options)
    : components_(std::move(components)),
      mean_heading_rad_(mean_heading_rad),
      depth_m_(options.depth_m),
      g_m_per_s2_(options.g_m_per_s2),
      above_mean_level_(options.above_mean_level) {
  if (!std::isfinite(mean_heading_rad)) {
    throw std::invalid_argument("WaveField: heading_rad = " + Num(mean_heading_rad) +
                                " must be finite");
  }
  if (!(depth_m_ > 0.0)) {
    throw std::invalid_argument("WaveField: depth_m = " + Num(depth_m_) + " must lie in (0, inf]");
  }
  if (!(g_m_per_s2_ > 0.0) || !std::isfinite(g_m_per_s2_)) {
    throw std::invalid_argument("WaveField: g_m_per_s2 = " + Num(g_m_per_s2_) +
                                " must lie in (0, inf)");
  }
  const std::size_t n = components_.size();
  if (!options.component_heading_rad.empty() && options.component_heading_rad.size() != n) {
    throw std::invalid_argument("WaveField: component_heading_rad has " +
                                std::to_string(options.component_heading_rad.size()) +
                                " entries, expected one per component (" + std::to_string(n) + ")");
  }
  wave_number_rad_per_m_.resize(n);
  heading_rad_.resize(n);
  terms_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const WaveComponent& c = components_[i];
    if (!std::isfinite(c.amplitude_m) || !std::isfinite(c.omega_rad_per_s) ||
        !std::isfinite(c.phase_rad) || c.omega_rad_per_s < 0.0) {
      throw std::invalid_argument("WaveField: component " + std::to_string(i) +
                                  " needs finite amplitude and phase and omega in [0, inf)");
    }
    const double beta =
        options.component_heading_rad.empty() ? mean_heading_rad : options.component_heading_rad[i];
    if (!std::isfinite(beta)) {
      throw std::invalid_argument("WaveField: component_heading_rad[" + std::to_string(i) +
                                  "] must be finite");
    }
    const double k = WaveNumber_rad_per_m(c.omega_rad_per_s, depth_m_, g_m_per_s2_);
    wave_number_rad_per_m_[i] = k;
    heading_rad_[i] = beta;
    Term& p = terms_[i];
    p.amplitude_m = c.amplitude_m;
    p.omega_rad_per_s = c.omega_rad_per_s;
    p.phase_rad = c.phase_rad;
    p.k_rad_per_m = k;
    p.cos_heading = std::cos(beta);
    p.sin_heading = std::sin(beta);
    p.kx_rad_per_m = k * p.cos_heading;
    p.ky_rad_per_m = k * p.sin_heading;
    if (k == 0.0) {
      // ω = 0: a static offset a cos φ with no particle motion.
      p.exp_minus_2kh = 0.0;
      p.profile_scale = 0.0;
    } else {
      // cosh k(z+h)/sinh kh = (e^{kz} + e^{−2kh} e^{−kz}) / (1 − e^{−2kh}): no overflow for any
      // kh, and exactly e^{kz} for h = inf.
      p.exp_minus_2kh = std::exp(-2.0 * k * depth_m_);
      p.profile_scale = -1.0 / std::expm1(-2.0 * k * depth_m_);
    }
  }
}

WaveField WaveField::Regular(double amplitude_m, double period_s, double phase_rad,
                             double heading_rad, double depth_m, double g_m_per_s2) {
  if (!(period_s > 0.0) || !std::isfinite(period_s)) {
    throw std::invalid_argument("WaveField::Regular: period_s = " + Num(period_s) +
                                " must lie in (0, inf)");
  }
  const WaveComponent c{amplitude_m, 2.0 * std::numbers::pi / period_s,
                        phase_rad - 0.5 * std::numbers::pi};
  return WaveField({c}, heading_rad, depth_m, g_m_per_s2);
}

// (x, y, t) => η = Σ a cos(ωt − k·x + φ).
double WaveField::Elevation_m(double x_m, double y_m, double t_s) const {
  double eta_m = 0.0;
  for (const Term& p : terms_) {
    const double theta =
        p.omega_rad_per_s * t_s - (p.kx_rad_per_m * x_m + p.ky_rad_per_m * y_m) + p.phase_rad;
    eta_m += p.amplitude_m * std::cos(theta);
  }
  return eta_m;
}

// (x, y, z, t) => (u, ∂u/∂t, η), Airy theory (Faltinsen 1990 Table 2.1, with θ = ωt − k·x + φ).
WaveKinematics WaveField::Kinematics(double x_m, double y_m, double z_m, double t_s) const {
  WaveKinematics out{{0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, 0.0};
  double z_eval_m = z_m;
  if (above_mean_level_ == AboveMeanLevel::kWheeler) {
    // Wheeler (1970): the water column [−h, η] is mapped linearly onto [−h, 0].
    const double eta_m = Elevation_m(x_m, y_m, t_s);
    if (std::isinf(depth_m_)) {
      z_eval_m = z_m - eta_m;
    } else {
      const double column_m = depth_m_ + eta_m;
      z_eval_m = column_m > 0.0 ? depth_m_ * (z_m - eta_m) / column_m : -depth_m_;
    }
  }
  z_eval_m = std::clamp(z_eval_m, -depth_m_, 0.0);

  for (const Term& p : terms_) {
    const double theta =
        p.omega_rad_per_s * t_s - (p.kx_rad_per_m * x_m + p.ky_rad_per_m * y_m) + p.phase_rad;
    const double c = std::cos(theta);
    const double s = std::sin(theta);
    out.elevation_m += p.amplitude_m * c;
    const double e_up = std::exp(p.k_rad_per_m * z_eval_m);
    const double e_down = p.exp_minus_2kh > 0.0 ? p.exp_minus_2kh / e_up : 0.0;
    const double profile_c = (e_up + e_down) * p.profile_scale;  // cosh k(z+h) / sinh kh
    const double profile_s = (e_up - e_down) * p.profile_scale;  // sinh k(z+h) / sinh kh
    const double a_omega = p.amplitude_m * p.omega_rad_per_s;
    const double u_h = a_omega * profile_c * c;
    const double du_h = -a_omega * p.omega_rad_per_s * profile_c * s;
    out.velocity_m_per_s[0] += u_h * p.cos_heading;
    out.velocity_m_per_s[1] += u_h * p.sin_heading;
    out.velocity_m_per_s[2] -= a_omega * profile_s * s;
    out.acceleration_m_per_s2[0] += du_h * p.cos_heading;
    out.acceleration_m_per_s2[1] += du_h * p.sin_heading;
    out.acceleration_m_per_s2[2] -= a_omega * p.omega_rad_per_s * profile_s * c;
  }
  return out;
}

}  // namespace ahcsim

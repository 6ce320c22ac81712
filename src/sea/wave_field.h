// Linear (Airy) wave field: elevation and particle kinematics at any point and depth, built from
// the harmonic components of a discretised spectrum. Equations: Faltinsen (1990) "Sea Loads on
// Ships and Offshore Structures", Table 2.1; DNV-RP-C205 §3.2 (linear wave theory).
//
// Frame: world x–y horizontal, z up, z = 0 the mean free surface, the seabed at z = −h.
// Component k with amplitude a_k, frequency ω_k, phase φ_k, wave number k_k and heading β_k
// (the direction it travels TO, radians from +x towards +y) has the phase
//   θ_k(x, y, t) = ω_k t − k_k (x cos β_k + y sin β_k) + φ_k,   η = Σ a_k cos θ_k,
// so at x = y = 0 the elevation is exactly IrregularHeave's Σ a_k cos(ω_k t + φ_k).
#pragma once

#include <limits>
#include <span>
#include <vector>

#include "sea/heave_signal.h"

namespace ahcsim {

inline constexpr double kInfiniteDepth_m = std::numeric_limits<double>::infinity();
inline constexpr double kStandardGravity_m_per_s2 = 9.81;

// (ω, h, g) => k from the linear dispersion relation ω² = g k tanh(k h), solved by Newton from
// Eckart's (1952) approximation. h = +inf gives the deep-water root k = ω²/g; so does any finite
// h with ω² h / g > 20, where tanh(k h) rounds to 1 in double precision. ω = 0 gives 0.
// Throws std::invalid_argument for ω < 0, h <= 0, g <= 0 or a non-finite ω or g.
double WaveNumber_rad_per_m(double omega_rad_per_s, double depth_m,
                            double g = kStandardGravity_m_per_s2);

// What Kinematics returns above the mean level (z > 0), where linear theory is undefined.
enum class AboveMeanLevel {
  kConstant,  // the z = 0 values for any z > 0 (constant, "vertical" extrapolation)
  kWheeler,  // Wheeler (1970) stretching: evaluate at z' = h (z − η)/(h + η) (deep: z − η) <= 0
};

struct WaveFieldOptions {
  double depth_m = kInfiniteDepth_m;
  double g_m_per_s2 = kStandardGravity_m_per_s2;
  // Empty: long-crested, every component travels along the mean heading. Otherwise one heading
  // per component (short-crested sea), radians from +x.
  std::vector<double> component_heading_rad;
  AboveMeanLevel above_mean_level = AboveMeanLevel::kConstant;
};

// Particle velocity and local acceleration ∂u/∂t (linear theory: no convective term) in world
// axes, and the surface elevation η at the query's (x, y).
struct WaveKinematics {
  double velocity_m_per_s[3];
  double acceleration_m_per_s2[3];
  double elevation_m;
};

class WaveField {
 public:
  // Long-crested sea travelling to heading_rad. Throws std::invalid_argument naming the argument
  // for a non-finite heading, h <= 0, g <= 0, or a component with non-finite values or ω < 0.
  WaveField(std::vector<WaveComponent> components, double heading_rad,
            double depth_m = kInfiniteDepth_m, double g_m_per_s2 = kStandardGravity_m_per_s2);
  // As above with the options; options.component_heading_rad, if not empty, must have one
  // finite heading per component.
  WaveField(std::vector<WaveComponent> components, double mean_heading_rad,
            const WaveFieldOptions& options);

  // A regular wave with η(0, 0, t) = A sin(2π t / T + φ), the same signal as
  // RegularHeave(A, T, φ); stored as one component {A, 2π/T, φ − π/2}.
  static WaveField Regular(double amplitude_m, double period_s, double phase_rad,
                           double heading_rad, double depth_m = kInfiniteDepth_m,
                           double g_m_per_s2 = kStandardGravity_m_per_s2);

  // (x, y, t) => η = Σ a cos θ. Allocation-free.
  double Elevation_m(double x_m, double y_m, double t_s) const;

  // (x, y, z, t) => (u, ∂u/∂t, η). Per component, with the depth profiles
  //   C(z) = cosh k(z + h) / sinh kh,  S(z) = sinh k(z + h) / sinh kh  (deep water: both e^{kz}),
  //   u_h = a ω C cos θ along (cos β, sin β),   w = −a ω S sin θ,
  //   ∂u_h/∂t = −a ω² C sin θ,                  ∂w/∂t = −a ω² S cos θ.
  // z above 0 follows options.above_mean_level; z below the seabed is evaluated at z = −h.
  // Allocation-free.
  WaveKinematics Kinematics(double x_m, double y_m, double z_m, double t_s) const;

  std::span<const WaveComponent> components() const { return components_; }
  // k_k and β_k per component, in the order of components().
  std::span<const double> wave_numbers_rad_per_m() const { return wave_number_rad_per_m_; }
  std::span<const double> component_headings_rad() const { return heading_rad_; }
  double heading_rad() const { return mean_heading_rad_; }
  double depth_m() const { return depth_m_; }
  double g_m_per_s2() const { return g_m_per_s2_; }
  AboveMeanLevel above_mean_level() const { return above_mean_level_; }

  // Per-component constants for the inner loops (also used by WaveKinematicsTracker).
  struct Term {
    double amplitude_m, omega_rad_per_s, phase_rad, k_rad_per_m;
    double kx_rad_per_m, ky_rad_per_m;  // k cos β, k sin β
    double cos_heading, sin_heading;
    double exp_minus_2kh;  // e^{−2kh}; 0 in deep water
    double profile_scale;  // 1 / (1 − e^{−2kh}); 1 in deep water
  };
  std::span<const Term> terms() const { return terms_; }

 private:
  std::vector<WaveComponent> components_;
  std::vector<double> wave_number_rad_per_m_;
  std::vector<double> heading_rad_;
  std::vector<Term> terms_;
  double mean_heading_rad_;
  double depth_m_;
  double g_m_per_s2_;
  AboveMeanLevel above_mean_level_;
};

}  // namespace ahcsim

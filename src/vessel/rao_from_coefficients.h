// RAOs computed from hydrodynamic coefficients (docs/vessel.md, "RAOs from coefficients"):
// the 6-DOF frequency-domain equation of motion
//   [−ω² (M + A(ω)) + s iω (B(ω) + B_extra) + C] ξ = F(ω, β)                        (1)
// solved per frequency and heading, with s = +1 for a code whose time factor is e^{+iωt}
// (WAMIT) and s = −1 for e^{−iωt} (Capytaine). The result is returned in RaoTable's convention
// (e^{+iωt}, phase a lead on the wave at the reference point): ξ itself for s = +1, its
// complex conjugate for s = −1.
#pragma once

#include <array>
#include <complex>
#include <string>
#include <vector>

#include "vessel/rao.h"

namespace ahcsim {

using Matrix6 = std::array<std::array<double, kNumDof>, kNumDof>;  // [row][column], SI units

struct HydroCoefficients {
  int time_sign = +1;                    // s in (1)
  std::vector<double> omegas_rad_per_s;  // ascending, > 0
  std::vector<Matrix6> added_mass;       // A(ω) per frequency: kg, kg m, kg m²
  std::vector<Matrix6> damping;          // B(ω) per frequency: kg/s, kg m/s, kg m²/s
  Matrix6 stiffness{};                   // C: N/m, N, N m
  std::vector<double> headings_deg;      // ascending, [0, 360)
  // F per unit wave amplitude [i_omega][i_heading][dof]: N/m and N m/m, phase on the incident
  // wave elevation at the reference point, in the code's time convention.
  std::vector<std::vector<std::array<std::complex<double>, kNumDof>>> excitation;
  // The zero- and infinite-frequency added mass where the file gives them (WAMIT PER = 0, −1).
  bool has_zero_frequency = false, has_infinite_frequency = false;
  Matrix6 added_mass_zero_frequency{}, added_mass_infinite_frequency{};
};

// (1) at every node => the table. Throws ConfigError naming source_name for a singular system.
RaoTable SolveRaos(const HydroCoefficients& c, const Matrix6& mass,
                   double extra_roll_damping_N_m_s_per_rad, const std::string& source_name);

// A 6 × 6 rigid-body mass matrix about the reference point, in the vessel axes: six lines of six
// numbers (kg, kg m, kg m²), '#' comments. Throws ConfigError "<file>:<line>: ..." for a
// malformed line and "<file>: ..." unless symmetric (to 1e-9 of the largest entry) and
// positive definite.
Matrix6 LoadMassMatrix(const std::string& path);

struct WamitCoefficientOptions {
  double ulen_m = 1.0;
  int iperout = 1;  // 1: PER in s, 2: ω in rad/s
  double water_density_kg_per_m3 = 1025.0;
  double g_m_per_s2 = 9.81;
};

// WAMIT numeric files of one run, named by the .1 path: <stem>.1 (PER I J Ā B̄; the PER = 0 and
// PER = −1 rows carry only Ā, the zero- and infinite-frequency limits), <stem>.3 (PER BETA I
// MOD PHA RE IM, diffraction excitation) and <stem>.hst (I J C̄), dimensionalised as WAMIT
// defines them: A = Ā ρ L^k, B = B̄ ρ ω L^k with k = 3, 4, 5 for 0, 1, 2 rotational indices;
// X = X̄ ρ g A L^m with m = 2 (forces), 3 (moments); C = C̄ ρ g L^m with m = 2 + the number of
// rotational indices. Throws ConfigError naming the file and line.
HydroCoefficients ReadWamitCoefficients(const std::string& path_1,
                                        const WamitCoefficientOptions& options);

// Capytaine's NetCDF dataset (separate_complex_values layout; SI units; e^{−iωt}, so
// time_sign = −1; wave_direction in radians, the direction of propagation). Capytaine stores no
// rotation centre: the coefficients are taken about ahcsim's reference point. Throws
// ConfigError "<file>: <variable>: <problem>".
HydroCoefficients ReadCapytaineDataset(const std::string& path);

}  // namespace ahcsim

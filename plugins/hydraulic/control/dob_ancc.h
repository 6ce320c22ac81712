// DOB-ANCC: adaptive nonlinear cascade controller with a nonlinear disturbance observer, after
// Section 3 of the source study (J. Mar. Sci. Eng. 2023, 11(5), 1092), eqs. (11)-(25), in the
// corrected form derived in docs/dob-ancc.md (each correction is listed in docs/paper-errata.md).
//
// Outer loop: stroke x1 = x_p tracks x_d = stroke(0) + heave - heave(0) (virtual control α1,
// corrected eq. 19). Middle loop: the demanded load pressure α2 (corrected eq. 21) with adaptive
// estimates of the viscous coefficient b1 and the drag coefficient b2 (corrected eqs. 15-16) and
// a disturbance-force estimate Δ̂ (corrected eqs. 18, 22). Inner loop: the load pressure
// x̄3 = P_i - (A_o/A_i) P_o tracks α2 through the valve (corrected eq. 25).
#pragma once

#include <memory>

#include "config/param_table.h"
#include "control/controller.h"
#include "plugins/hydraulic/control/boom_deflection.h"
#include "plugins/hydraulic/control/nominal_model.h"
#include "plugins/hydraulic/control/stroke_shaper.h"

namespace ahcsim {

struct DobAnccConfig {
  NominalModel nominal;
  // Table 2 of the study. Error gains in 1/s; k12 is the observer bandwidth in rad/s.
  double k11 = 2.0;   // position error z1
  double k21 = 8.0;   // velocity error z2
  double k13 = 4.0;   // load-pressure error z3
  double k12 = 15.0;  // disturbance observer
  // Adaptation gains of eqs. (15)-(16): η1 in kg²/m², η2 in kg²·s²/m⁴ (so b̃²/η has the unit
  // of z2², m²/s²).
  double eta1 = 4e9;
  double eta2 = 5e9;
  // Initial estimates. b1: no prior knowledge of the viscous friction (the observer carries it
  // until the adaptive law has learnt it). b2: the nominal quadratic drag ½ ρ_w A_l C_d =
  // 0.5 · 1025 kg/m³ · 16 m² · 1.2 = 9840 kg/m of eq. (3) for the submerged 50 t payload. b2 is
  // not identifiable in closed loop (its regressor vanishes with the tracking error; see
  // docs/dob-ancc.md §7), so this value is, in practice, the one the controller keeps.
  double b1_initial_N_s_per_m = 0.0;
  double b2_initial_kg_per_m = 9840.0;
  // Projection bounds of the adaptive laws: each estimate stays in [0, max]. The laws are also
  // frozen while the spool command saturates.
  double b1_max_N_s_per_m = 1e6;
  double b2_max_kg_per_m = 1e6;
  bool observer_enabled = true;
  // Overload bound of the observer (docs/dob-ancc.md §11): Δ̂ within ratio·[−A_o, A_i]·(P_s − P_t)
  // of the nominal model, the cylinder's force range, and ζ does not wind up past it. 1: the
  // cylinder's capacity; 0 (the default): off. On by default it raised a false alarm and end-stop
  // hits in the beam-sea headings of the heading study (docs/dob-ancc.md §11).
  double disturbance_limit_capacity_ratio = 0.0;
  bool adaptation_enabled = true;
  double spool_limit = 1.0;        // |x_v| <= spool_limit <= 1
  StrokeLimitConfig stroke_limit;  // controller.stroke_limit.*: x_d shaped near the stroke ends
  NominalBoom boom;                // controller.nominal.*: boom-deflection compensation
};

// controller.dob_ancc.* (docs/parameters.md); the nominal model is NominalModelParams().
const ParamTable<DobAnccConfig>& DobAnccParams();

// Throws std::invalid_argument naming the offending field (e.g. "nominal.A_o_m2") when the
// configuration is invalid.
std::unique_ptr<Controller> MakeDobAncc(const DobAnccConfig& config);

// Nonlinear disturbance observer of eq. (18) for a scalar system ẏ = F + d, F known (model and
// input), d unknown: d̂ = ζ + ρ(y), ζ̇ = -K(y)·(ζ + ρ(y) + F), with K(y) = ∂ρ/∂y > 0. Along
// solutions d/dt d̂ = K(y)·(d - d̂), so the error obeys ė_d = ḋ - K e_d (eq. 18 corrected: K must
// be ∂ρ/∂y, see docs/paper-errata.md).
// (ζ, ρ(y)) => d̂
inline double NdoEstimate(double zeta, double rho) {
  return zeta + rho;
}
// (ζ, ρ(y), K(y), F) => ζ̇
inline double NdoZetaRate(double zeta, double rho, double K, double F_known) {
  return -K * (zeta + rho + F_known);
}

}  // namespace ahcsim

// Hydrostatic and hydrodynamic loads on a lifted subsea payload: buoyancy, per-axis drag (the
// study's eq. (3)), Froude–Krylov and added mass, scaled by the submerged fraction, with the
// two added-mass couplings. Equations, parameters and the m_a < m stability limit of the lagged
// coupling: docs/hydro.md. No integrated state: every call is a pure function of its inputs.
#pragma once

#include "config/param_table.h"

namespace ahcsim::hydro {

// The local water state the caller evaluates from its wave model (still water: η = 0, u = a = 0).
struct WaterState {
  double surface_z_m;               // wave surface elevation η above the payload's (x, y), world z
  double velocity_m_per_s[3];       // water particle velocity at the centre of buoyancy
  double acceleration_m_per_s2[3];  // water particle acceleration at the centre of buoyancy
  double density_kg_per_m3;
};

// World-frame kinematics of the payload's box centre (the geometric centre of the prism).
struct PayloadKinematics {
  double centre_m[3];
  double velocity_m_per_s[3];
};

enum class AddedMassCoupling {
  kLaggedAcceleration,  // caller uses ComputeWithLaggedAcceleration(); needs m_a < mass_kg
  kCallerAddsMass,      // caller uses Compute() and adds added_mass_kg to the body's mass
};

// Defaults: the 50 t module of the study as a solid 4 m × 4 m × 0.4 m steel box (docs/hydro.md).
struct PayloadHydroConfig {
  double mass_kg = 50000.0;                   // dry mass m; used for the lagged-coupling check only
  double displaced_volume_m3 = 6.4;           // V: 50 t of steel at 7850 kg/m³
  double height_m = 0.4;                      // h: A_wp = V/h = 16 m² = the study's A_l
  double projected_area_z_m2 = 16.0;          // A_z: heave-direction area, the study's A_l
  double projected_area_horizontal_m2 = 1.6;  // A_x = A_y: 4 m × 0.4 m side face
  double drag_coefficient_z = 1.2;            // C_d,z: the study's C_d
  double drag_coefficient_horizontal = 1.0;   // C_d,x = C_d,y: box edge-on, DNV-RP-C205 App. E
  double added_mass_coefficient_z = 5.54;     // C_a,z = A_33/(ρV): DNV-RP-N103 flat box, 4.6.3
  double added_mass_coefficient_horizontal = 0.18;   // C_a,x = C_a,y: DNV-RP-C205 Table D-1 strip
  double linear_damping_z_N_s_per_m = 0.0;           // d_z: the study's d_r (0 in the benchmark)
  double linear_damping_horizontal_N_s_per_m = 0.0;  // d_x = d_y
  double gravity_m_per_s2 = 9.81;
  AddedMassCoupling added_mass_coupling = AddedMassCoupling::kLaggedAcceleration;
  double max_water_density_kg_per_m3 = 1030.0;  // upper bound of WaterState density (m_a check)
};

// payload.* (docs/parameters.md): the heave-direction geometry a scenario may set.
const ParamTable<PayloadHydroConfig>& PayloadHydroParams();

struct HydroForces {
  double force_N[3];               // total: buoyancy + drag + inertia, world frame, at the CoB
  double added_mass_kg[3];         // m_a per world axis (x, y, z) = C_a,i ρ V s
  double submerged_fraction;       // s ∈ [0, 1]
  double buoyancy_N;               // ρ g V s, upwards (+z)
  double drag_N[3];                // quadratic + linear drag
  double inertia_N[3];             // Froude–Krylov + added mass (incl. −m_a a_body if lagged)
  double centre_of_buoyancy_m[3];  // centroid of the submerged part; all of force_N acts here
};

class PayloadHydro {
 public:
  // Validates the configuration; throws std::invalid_argument naming the offending field.
  explicit PayloadHydro(const PayloadHydroConfig& config);
  static PayloadHydro Create(const PayloadHydroConfig& config) { return PayloadHydro(config); }

  const PayloadHydroConfig& config() const { return config_; }
  double waterplane_area_m2() const { return config_.displaced_volume_m3 / config_.height_m; }

  // (centre z, surface z) => s = clamp((η − (z_c − h/2)) / h, 0, 1).
  double SubmergedFraction(double centre_z_m, double surface_z_m) const;

  // (centre, surface z) => centroid of the submerged part (the centre's x, y; z at the middle of
  // the wetted height). Evaluate the water kinematics there.
  void CentreOfBuoyancy(const double centre_m[3], double surface_z_m, double cob_m[3]) const;

  // (body kinematics, water) => loads without the −m_a·a_body term; the caller adds
  // added_mass_kg to its mass (per axis).
  HydroForces Compute(const PayloadKinematics& body, const WaterState& water) const;

  // (body kinematics, water, previous-step body acceleration) => loads including
  // −m_a·a_body,prev; stable for m_a < m (checked at construction for kLaggedAcceleration).
  HydroForces ComputeWithLaggedAcceleration(const PayloadKinematics& body, const WaterState& water,
                                            const double body_acceleration_m_per_s2[3]) const;

 private:
  HydroForces Evaluate(const PayloadKinematics& body, const WaterState& water,
                       const double* body_acceleration_m_per_s2) const;

  PayloadHydroConfig config_;
};

}  // namespace ahcsim::hydro

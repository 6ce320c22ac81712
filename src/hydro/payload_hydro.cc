#include "hydro/payload_hydro.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "io/config_checks.h"

namespace ahcsim::hydro {
namespace {

constexpr FieldChecker kCheck{"PayloadHydroConfig"};

}  // namespace

PayloadHydro::PayloadHydro(const PayloadHydroConfig& config) : config_(config) {
  const PayloadHydroConfig& c = config_;
  kCheck.Positive(c.mass_kg, "mass_kg");
  kCheck.Positive(c.displaced_volume_m3, "displaced_volume_m3");
  kCheck.Positive(c.height_m, "height_m");
  kCheck.NonNegative(c.projected_area_z_m2, "projected_area_z_m2");
  kCheck.NonNegative(c.projected_area_horizontal_m2, "projected_area_horizontal_m2");
  kCheck.NonNegative(c.drag_coefficient_z, "drag_coefficient_z");
  kCheck.NonNegative(c.drag_coefficient_horizontal, "drag_coefficient_horizontal");
  kCheck.NonNegative(c.added_mass_coefficient_z, "added_mass_coefficient_z");
  kCheck.NonNegative(c.added_mass_coefficient_horizontal, "added_mass_coefficient_horizontal");
  kCheck.NonNegative(c.linear_damping_z_N_s_per_m, "linear_damping_z_N_s_per_m");
  kCheck.NonNegative(c.linear_damping_horizontal_N_s_per_m, "linear_damping_horizontal_N_s_per_m");
  kCheck.NonNegative(c.gravity_m_per_s2, "gravity_m_per_s2");
  kCheck.Positive(c.max_water_density_kg_per_m3, "max_water_density_kg_per_m3");
  kCheck.Require(c.added_mass_coupling == AddedMassCoupling::kLaggedAcceleration ||
                     c.added_mass_coupling == AddedMassCoupling::kCallerAddsMass,
                 "added_mass_coupling", "must be kLaggedAcceleration or kCallerAddsMass");
  if (c.added_mass_coupling == AddedMassCoupling::kLaggedAcceleration) {
    // Lagged reaction: a_n = (F − m_a a_{n−1})/m, so an error decays as (−m_a/m)^n.
    const double rho_v = c.max_water_density_kg_per_m3 * c.displaced_volume_m3;
    const struct {
      double coefficient;
      const char* field;
    } axes[2] = {{c.added_mass_coefficient_z, "added_mass_coefficient_z"},
                 {c.added_mass_coefficient_horizontal, "added_mass_coefficient_horizontal"}};
    for (const auto& axis : axes) {
      const double added_mass_kg = axis.coefficient * rho_v;
      kCheck.Require(
          added_mass_kg < c.mass_kg, axis.field,
          "with added_mass_coupling = kLaggedAcceleration the full added mass C_a·ρ·V = " +
              std::to_string(added_mass_kg) + " kg (ρ = max_water_density_kg_per_m3) must " +
              "be below mass_kg = " + std::to_string(c.mass_kg) +
              " kg for stability; lower C_a or use kCallerAddsMass");
    }
  }
}

double PayloadHydro::SubmergedFraction(double centre_z_m, double surface_z_m) const {
  const double bottom_z_m = centre_z_m - 0.5 * config_.height_m;
  return std::clamp((surface_z_m - bottom_z_m) / config_.height_m, 0.0, 1.0);
}

void PayloadHydro::CentreOfBuoyancy(const double centre_m[3], double surface_z_m,
                                    double cob_m[3]) const {
  const double s = SubmergedFraction(centre_m[2], surface_z_m);
  cob_m[0] = centre_m[0];
  cob_m[1] = centre_m[1];
  cob_m[2] = centre_m[2] - 0.5 * config_.height_m + 0.5 * s * config_.height_m;
}

HydroForces PayloadHydro::Compute(const PayloadKinematics& body, const WaterState& water) const {
  return Evaluate(body, water, nullptr);
}

HydroForces PayloadHydro::ComputeWithLaggedAcceleration(
    const PayloadKinematics& body, const WaterState& water,
    const double body_acceleration_m_per_s2[3]) const {
  return Evaluate(body, water, body_acceleration_m_per_s2);
}

HydroForces PayloadHydro::Evaluate(const PayloadKinematics& body, const WaterState& water,
                                   const double* body_acceleration_m_per_s2) const {
  // (body centre and velocity, η, u_w, a_w, ρ, a_body or none) => buoyancy, drag, inertia.
  const PayloadHydroConfig& c = config_;
  HydroForces out{};
  const double s = SubmergedFraction(body.centre_m[2], water.surface_z_m);
  out.submerged_fraction = s;
  CentreOfBuoyancy(body.centre_m, water.surface_z_m, out.centre_of_buoyancy_m);

  const double rho = water.density_kg_per_m3;
  const double submerged_volume_m3 = c.displaced_volume_m3 * s;
  out.buoyancy_N = rho * c.gravity_m_per_s2 * submerged_volume_m3;

  const double area_m2[3] = {c.projected_area_horizontal_m2, c.projected_area_horizontal_m2,
                             c.projected_area_z_m2};
  const double drag_coefficient[3] = {c.drag_coefficient_horizontal, c.drag_coefficient_horizontal,
                                      c.drag_coefficient_z};
  const double linear_damping[3] = {c.linear_damping_horizontal_N_s_per_m,
                                    c.linear_damping_horizontal_N_s_per_m,
                                    c.linear_damping_z_N_s_per_m};
  const double added_mass_coefficient[3] = {c.added_mass_coefficient_horizontal,
                                            c.added_mass_coefficient_horizontal,
                                            c.added_mass_coefficient_z};
  for (int i = 0; i < 3; ++i) {
    // Eq. (3) per axis on the body's velocity relative to the water.
    const double u_r = body.velocity_m_per_s[i] - water.velocity_m_per_s[i];
    out.drag_N[i] = s * (-0.5 * rho * drag_coefficient[i] * area_m2[i] * std::abs(u_r) * u_r -
                         linear_damping[i] * u_r);
    out.added_mass_kg[i] = added_mass_coefficient[i] * rho * submerged_volume_m3;
    const double a_w = water.acceleration_m_per_s2[i];
    const double a_body = body_acceleration_m_per_s2 ? body_acceleration_m_per_s2[i] : 0.0;
    out.inertia_N[i] = rho * submerged_volume_m3 * a_w + out.added_mass_kg[i] * (a_w - a_body);
    out.force_N[i] = out.drag_N[i] + out.inertia_N[i];
  }
  out.force_N[2] += out.buoyancy_N;
  return out;
}

const ParamTable<PayloadHydroConfig>& PayloadHydroParams() {
  using C = PayloadHydroConfig;
  static const ParamTable<C> table(
      "PayloadHydroConfig",
      {
          Number("displaced_volume_m3", "m^3", &C::displaced_volume_m3, Positive(1e4),
                 "displaced volume"),
          Number("height_m", "m", &C::height_m, Positive(100),
                 "height (waterplane area = V/height)"),
          Number("projected_area_z_m2", "m^2", &C::projected_area_z_m2, Positive(1e4),
                 "heave-direction area A_l"),
          Number("drag_coefficient_z", "1", &C::drag_coefficient_z, Closed(0, 10),
                 "heave drag coefficient C_d"),
          Number("added_mass_coefficient_z", "1", &C::added_mass_coefficient_z, Closed(0, 50),
                 "heave added-mass coefficient on ρV (DNV-RP-N103 flat box)"),
      });
  return table;
}

}  // namespace ahcsim::hydro

#include "plugins/hydraulic/timestep_limit.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "io/number_format.h"

namespace ahcsim::hydraulic {

double OilSpringFrequency_rad_per_s(const CylinderParams& p, double x_p_m, double mass_kg) {
  const double V_i = PistonVolume_m3(x_p_m, p), V_o = RodVolume_m3(x_p_m, p);
  if (!(V_i > 0 && V_o > 0 && mass_kg > 0)) return std::numeric_limits<double>::infinity();
  const double K_h = p.beta_Pa * (p.A_i_m2 * p.A_i_m2 / V_i + p.A_o_m2 * p.A_o_m2 / V_o);
  return std::sqrt(K_h / mass_kg);
}

double FluidParameterEigenvalue_per_s(const CylinderParams& p, double x_p_m) {
  const double V_min = std::min(PistonVolume_m3(x_p_m, p), RodVolume_m3(x_p_m, p));
  double lambda = V_min > 0 ? p.beta_Pa * p.C_ip_m3_per_s_Pa / V_min : 0.0;
  // The same spool eigenvalue bounds as ChooseSubsteps.
  if (p.spool == SpoolDynamics::kFirstOrder)
    lambda = std::max(lambda, 1.0 / p.spool_time_constant_s);
  if (p.spool == SpoolDynamics::kSecondOrder) {
    const double w = p.spool_natural_frequency_rad_per_s, z = p.spool_damping_ratio;
    lambda = std::max(lambda, w * (z + std::sqrt(std::max(0.0, z * z - 1.0)) + 1.0));
  }
  return lambda;
}

double MaxStableTimestep_s(const CylinderParams& p, double x_p_m, double mass_kg) {
  const double by_spring = kMaxOilSpringPhase / OilSpringFrequency_rad_per_s(p, x_p_m, mass_kg);
  const double lambda = FluidParameterEigenvalue_per_s(p, x_p_m);
  const double by_substeps = lambda > 0 ? p.max_substeps * kMaxSubstepStiffness / lambda
                                        : std::numeric_limits<double>::infinity();
  return std::min(by_spring, by_substeps);
}

std::string TimestepProblem(const CylinderParams& p, double x_p_m, double mass_kg, double dt_s) {
  const std::string valid = " (valid: (0, " + FormatNumber(MaxStableTimestep_s(p, x_p_m, mass_kg)) +
                            "] s for these parameters)";
  const double omega = OilSpringFrequency_rad_per_s(p, x_p_m, mass_kg);
  if (!(omega * dt_s <= kMaxOilSpringPhase))
    return "the oil spring's ω_h·dt = " + FormatNumber(omega * dt_s) + " exceeds " +
           FormatNumber(kMaxOilSpringPhase) + " (ω_h = " + FormatNumber(omega) +
           " rad/s at x_p = " + FormatNumber(x_p_m) + " m on " + FormatNumber(mass_kg) + " kg)" +
           valid;
  const double lambda = FluidParameterEigenvalue_per_s(p, x_p_m);
  if (!(lambda * dt_s <= p.max_substeps * kMaxSubstepStiffness))
    return "the fluid eigenvalue " + FormatNumber(lambda) +
           " 1/s needs more than max_substeps = " + std::to_string(p.max_substeps) +
           " pressure substeps per step (λ·h ≤ " + FormatNumber(kMaxSubstepStiffness) + ")" + valid;
  return {};
}

std::string EndStopProblem(double k, double m_eff_kg, double dt_s) {
  const double phase = std::sqrt(k / m_eff_kg) * dt_s;
  if (phase <= kMaxEndStopPhase) return {};
  const double k_max = kMaxEndStopPhase * kMaxEndStopPhase * m_eff_kg / (dt_s * dt_s);
  const double dt_max = kMaxEndStopPhase / std::sqrt(k / m_eff_kg);
  return "the end stop's contact phase ω·dt = " + FormatNumber(phase) + " exceeds " +
         FormatNumber(kMaxEndStopPhase) + " (end_stop_stiffness_N_per_m = " + FormatNumber(k) +
         " N/m on the joint's effective inertia " + FormatNumber(m_eff_kg) +
         " kg) (valid: end_stop_stiffness_N_per_m in (0, " + FormatNumber(k_max) +
         "] N/m at this step, or run.timestep_s in (0, " + FormatNumber(dt_max) + "] s)";
}

}  // namespace ahcsim::hydraulic

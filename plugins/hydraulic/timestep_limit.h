// When is a macro step too coarse for the hydraulics? Two limits, both checked at load
// (docs/robustness.md "Time step"):
//  1. The oil spring against the joint's mass. Forces use the pressures at t and the pressures
//     are advanced with the piston moving at v(t + dt): a symplectic-Euler pairing, stable for
//     ω_h·dt < 2 (docs/cosim.md). ω_h·dt must stay at or below kMaxOilSpringPhase = 1, half the
//     stability limit, where the oscillator's discrete frequency is within 5 % of ω_h
//     (2·asin(ω_h·dt/2)/dt = 1.047 ω_h at ω_h·dt = 1).
//     ω_h = √(K_h/m), K_h = β (A_i²/V_i + A_o²/V_o)   (docs/hydraulics.md eq. C2.2),
//     at the stroke the run starts from; m is the joint's effective inertia 1/(M⁻¹)_jj.
//  2. The pressure substeps. The parameter-fixed eigenvalues of the fluid ODE (spool dynamics,
//     cross-piston leakage β·C_ip/V) must be resolved within max_substeps with λ·h ≤ 2.5, the
//     largest substep_stiffness_target and just under RK4's real-axis stability bound 2.785.
//     The valve's own conductance depends on the operating point; its substeps are chosen every
//     step (ChooseSubsteps), so it does not enter the load-time check.
#pragma once

#include <string>

#include "plugins/hydraulic/cylinder_model.h"

namespace ahcsim::hydraulic {

inline constexpr double kMaxOilSpringPhase = 1.0;    // ω_h·dt
inline constexpr double kMaxSubstepStiffness = 2.5;  // λ·h
// 3. The end stop (docs/hydraulics.md "End stops"): its spring is explicit (symplectic, no
//    numerical loss) and its damper implicit. The contact phase ω_s·dt, ω_s = √(k/m_eff) on the
//    joint's effective inertia, must stay ≤ 0.2 so that the contact is resolved by about 16
//    steps and the rebound speed is within 10 % of the design restitution at ζ ≤ 0.3 for any
//    entry phase. During a run, a stop whose inertia has fallen past ω_s·dt = 1.5 (explicit
//    spring's stability bound 2, less margin) is integrated implicitly for that step.
inline constexpr double kMaxEndStopPhase = 0.2;
inline constexpr double kMaxExplicitSpringPhase = 1.5;

// (stiffness, effective inertia, dt) => "" or why the stop cannot be resolved, naming the key,
// the value, and the largest stable stiffness and time step.
std::string EndStopProblem(double stiffness_N_per_m, double m_eff_kg, double dt_s);

// (parameters, stroke x_p, generalised mass) => ω_h in rad/s.
double OilSpringFrequency_rad_per_s(const CylinderParams& p, double x_p_m, double mass_kg);

// (parameters, stroke x_p) => the largest parameter-fixed eigenvalue of the fluid ODE in 1/s:
// spool dynamics and leakage (the valve's operating-point conductance excluded).
double FluidParameterEigenvalue_per_s(const CylinderParams& p, double x_p_m);

// The largest macro step both limits allow, in s.
double MaxStableTimestep_s(const CylinderParams& p, double x_p_m, double mass_kg);

// "" when dt is within both limits; otherwise which limit is crossed, with the valid range.
std::string TimestepProblem(const CylinderParams& p, double x_p_m, double mass_kg, double dt_s);

}  // namespace ahcsim::hydraulic

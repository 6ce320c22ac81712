// Fluid-power state of the asymmetric cylinder: chamber pressures and spool, integrated over one
// macro step with the piston motion held to the MuJoCo step (docs/hydraulics.md "Coupling to
// MuJoCo").
// Independent of MuJoCo so it can be tested on its own.
#pragma once

#include "plugins/hydraulic/valve.h"

namespace ahcsim::hydraulic {

enum class SpoolDynamics { kNone, kFirstOrder, kSecondOrder };

struct CylinderParams {
  double A_i_m2, A_o_m2, stroke_m;
  double V_i_dead_m3, V_o_dead_m3;
  double beta_Pa;  // the oil's own bulk modulus β_oil
  // Entrained air (docs/hydraulics.md "Effective bulk modulus"): its volume fraction at
  // atmospheric pressure, 0 = a constant β, and its polytropic exponent.
  double air_fraction = 0.0;
  double air_polytropic_n = 1.4;
  // A chamber never falls below the oil's vapour pressure: below it the oil boils (vapour
  // cavitation) and the pressure holds while a vapour cavity grows.
  double vapour_pressure_Pa = 2e3;
  // Substeps are also chosen so that no chamber pressure moves by more than this per substep at
  // the step's starting rate, piston flow included (|Ṗ|·h ≤ this).
  double substep_max_pressure_change_Pa = 1e6;
  double C_ip_m3_per_s_Pa;  // internal (cross-piston) laminar leakage, 0 when switched off
  ValveParams valve;
  bool valve_enabled;  // false: valve blocked (all ports closed)
  SpoolDynamics spool;
  double spool_time_constant_s;
  double spool_natural_frequency_rad_per_s;
  double spool_damping_ratio;
  double spool_limit;  // |x_v| ≤ spool_limit
  bool relief_enabled;
  double relief_pressure_Pa, relief_gain_m3_per_s_Pa;
  bool anticav_enabled;
  double anticav_pressure_Pa, anticav_gain_m3_per_s_Pa;
  int max_substeps;
  double substep_stiffness_target;  // substeps chosen so that λ_max·h ≤ this
  // Blocking (load-holding) valves between the servo valve and the cylinder ports, closed:
  // no valve flow whatever the spool does (the spool keeps moving). Relief and anti-cavitation
  // sit on the cylinder side and still act.
  bool ports_blocked = false;
};

struct FluidState {
  double P_i_Pa, P_o_Pa;
  double x_v;        // spool position, −1…1
  double v_v_per_s;  // spool velocity (second order only)
};

// Flows at one instant, for signals and metrics.
struct FluidFlows {
  ValveFlows valve;
  double Q_leak_m3_per_s;                             // i → o
  double Q_relief_i_m3_per_s, Q_relief_o_m3_per_s;    // chamber → tank
  double Q_anticav_i_m3_per_s, Q_anticav_o_m3_per_s;  // makeup line → chamber
};

// (P absolute, parameters) => effective bulk modulus of oil with entrained air in Pa:
//   β_e = [(1−X) + X·r] / [(1−X)/β_oil + X·r/(n·P)],  r = (P_atm/P)^(1/n)   (eq. H7)
// X the air fraction at P_atm; β_e = β_oil for X = 0, and β_e → n·P as P → 0.
double EffectiveBulkModulus_Pa(double P_Pa, const CylinderParams& p);

// The same β_e at P_Pa from r at a nearby anchor pressure (both floored at the vapour pressure):
// r(P) = r(P_a)·(1 + δ)^(−1/n), δ = P/P_a − 1, by its binomial series through δ⁸ while
// |δ| ≤ kAirSeriesMaxRelChange, else by `pow` (docs/performance.md "The bulk modulus"). For
// 1 ≤ n ≤ 2 every binomial coefficient is at most 1 in magnitude, so the truncation is below
// |δ|⁹/(1 − |δ|) ≤ 5.6e-17 of r; δ = 0 returns r(P_a) exactly.
struct AirRatio {
  double P_Pa = 0;  // the floored pressure r is for
  double r = 1;     // (P_atm/P)^(1/n)
};
constexpr double kAirSeriesMaxRelChange = 1.0 / 64;
AirRatio AirRatioAt(double P_Pa, const CylinderParams& p);
AirRatio AirRatioNear(double P_Pa, const AirRatio& anchor, const CylinderParams& p);
double BulkModulusNear_Pa(double P_Pa, const AirRatio& anchor, const CylinderParams& p);

// The extremes of both chamber pressures over every substep of one AdvanceFluid call.
struct PressureExtremes {
  double min_Pa, max_Pa;
};

// Energy through the fluid over AdvanceFluid calls, accumulated (docs/hydraulics.md "Energy
// balance"). source = P_s·Q_supply − P_t·Q_return − P_t·Q_relief + P_a·Q_makeup (the flow work
// of the supply, tank and makeup lines); each loss is its orifice's Δp·Q ≥ 0; compression is
// Σ P·(V/β_e)·Ṗ over both chambers; piston = (A_i P_i − A_o P_o)·ẋ_p. Integrated with the
// substep's own RK4 weights (or its end state on an implicit substep), so that source − losses
// − compression − piston vanishes to rounding: the continuity equations (M2) conserve energy.
struct FluidEnergy {
  double source_J = 0, source_abs_J = 0;
  double valve_loss_J = 0, leakage_loss_J = 0, relief_loss_J = 0, makeup_loss_J = 0;
  double compression_J = 0, piston_work_J = 0;
};

double PistonVolume_m3(double x_p_m, const CylinderParams& p);  // V_i = V_i,dead + A_i (L/2 + x_p)
double RodVolume_m3(double x_p_m, const CylinderParams& p);  // V_o = V_o,dead + A_o (L/2 − x_p)

// (x_p, ẋ_p, state, spool command) => d(state)/dt (docs/hydraulics.md (M2), study eq. 4).
FluidState FluidDerivative(double x_p_m, double v_p_m_per_s, const FluidState& s, double command,
                           const CylinderParams& p, FluidFlows* flows_out);

// The spool position the valve sees: the command itself with no spool dynamics, else the state.
double EffectiveSpool(const FluidState& s, double command, const CylinderParams& p);

// Number of RK4 substeps for one macro step of length dt, from the largest local eigenvalue.
// The piston's speed v_p adds the piston-driven pressure rate to the rule.
int ChooseSubsteps(double x_p_m, const FluidState& s, double command, double dt_s,
                   const CylinderParams& p, double v_p_m_per_s = 0.0);

// (state at t, piston moving from x_start at constant ẋ_p over dt) => state at t + dt.
// Returns the number of substeps used.
int AdvanceFluid(FluidState* s, double x_start_m, double v_p_m_per_s, double command, double dt_s,
                 const CylinderParams& p, PressureExtremes* extremes = nullptr,
                 FluidEnergy* energy = nullptr);

}  // namespace ahcsim::hydraulic

#include "plugins/hydraulic/cylinder_plugin.h"

#include <algorithm>
#include <cmath>

#include "plugin/joint_inertia.h"
#include "plugins/hydraulic/cylinder_model.h"
#include "plugins/hydraulic/friction.h"
#include "plugins/hydraulic/gas_spring.h"
#include "plugins/hydraulic/timestep_limit.h"

namespace ahcsim::hydraulic {

namespace {

// The model's slide joints, for messages: "stroke, vessel_heave".
std::string SlideJointNames(const mjModel* m) {
  std::string names;
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] != mjJNT_SLIDE) continue;
    const char* name = mj_id2name(m, mjOBJ_JOINT, j);
    if (name) names += (names.empty() ? "" : ", ") + std::string(name);
  }
  return names.empty() ? "the model has no slide joint" : "a slide joint: " + names;
}

NumericAttribute Positive(std::string key, std::string unit, double def, double max,
                          std::string description) {
  return {std::move(key), std::move(unit), def, 0.0, max, false, true, std::move(description)};
}
NumericAttribute NonNegative(std::string key, std::string unit, double def, double max,
                             std::string description) {
  return {std::move(key), std::move(unit), def, 0.0, max, true, true, std::move(description)};
}
NumericAttribute Switch(std::string key, double def, std::string description) {
  return {std::move(key), "0|1", def, 0.0, 1.0, true, true, std::move(description)};
}

// Indices of HydraulicCylinderSpec().signals that Signal reads directly.
enum SignalIndex : int { kSignalStroke = 0, kSignalStrokeRate = 1, kSignalPi = 2, kSignalPo = 3 };

// Forces along the joint axis (positive = extension = pays line out), in N.
struct AxialForces {
  double hydraulic_N = 0, friction_N = 0, drag_N = 0, buoyancy_N = 0, gas_N = 0, end_stop_N = 0;
  double total() const {
    return hydraulic_N - friction_N + drag_N + buoyancy_N - gas_N + end_stop_N;
  }
};

class CylinderInstance final : public PluginInstance {
 public:
  CylinderInstance(const mjModel* m, const InstanceConfig& c);
  void Reset(const mjModel* m, mjData* d, std::span<mjtNum> state) const override;
  void Compute(const mjModel* m, mjData* d, std::span<const mjtNum> state) const override;
  void Advance(const mjModel* m, const mjData* d, std::span<mjtNum> state,
               double dt_s) const override;
  void Signals(const mjModel* m, const mjData* d, std::span<const mjtNum> state,
               std::span<double> out) const override;
  double Signal(const mjModel* m, const mjData* d, std::span<const mjtNum> state,
                int index) const override;
  int InputIndex(const std::string& name) const override {
    if (name == "spool_command") return kStateCommand;
    if (name == "blocking_valve") return kStateBlocking;
    return -1;
  }
  std::string TimestepProblem(const mjModel* m, const mjData* d, double dt_s) const override;
  ImplicitDamping StiffDamping(const mjModel* m, const mjData* d,
                               std::span<const mjtNum> /*state*/) const override {
    return {dof_adr_, StiffSlope_N_s_per_m(EndStop(m, d), StrokeRate(d))};
  }
  bool Energy(const mjModel* m, const mjData* d, std::span<const mjtNum> state,
              EnergyLedger* out) const override;
  bool HoldStatically(const mjModel* m, const mjData* d, std::span<mjtNum> state,
                      double external_N) const override;

 private:
  AxialForces Forces(const mjModel* m, const mjData* d, std::span<const mjtNum> state) const;
  struct EndStopForce {
    double force_N = 0;
    double damping_N_s_per_m = 0;  // the slope integrated implicitly: damper, and spring·h
    double damper_N_s_per_m = 0;   // the damper alone
  };
  EndStopForce EndStop(const mjModel* m, const mjData* d) const {
    return EndStopAt(m, d, Stroke(d), StrokeRate(d));
  }
  EndStopForce EndStopAt(const mjModel* m, const mjData* d, double x_m, double v_m_per_s) const;
  double Penetration_m(double x_m) const;
  // The step just taken, on the energy account: the actuator's work on the joint and its
  // mechanical losses and stored energy (docs/hydraulics.md "Energy balance").
  void AccountMechanicalPort(const mjModel* m, const mjData* d, std::span<mjtNum> s,
                             double dt_s) const;
  double StiffSlope_N_s_per_m(const EndStopForce& stop, double v_m_per_s) const;
  FluidState Fluid(std::span<const mjtNum> s) const {
    return {s[kStatePi], s[kStatePo], s[kStateSpool], s[kStateSpoolRate]};
  }
  // The parameters in force at time t: the supply pressure after a supply loss, the valve
  // blocked by the blocking valves.
  CylinderParams ParamsAt(double t_s, std::span<const mjtNum> s) const;
  double Stroke(const mjData* d) const { return d->qpos[qpos_adr_]; }
  double StrokeRate(const mjData* d) const { return d->qvel[dof_adr_]; }

  std::string name_;
  int qpos_adr_, dof_adr_, joint_id_, payload_body_ = -1;
  CylinderParams cyl_{};
  bool friction_enabled_, drag_enabled_, gas_enabled_, end_stops_enabled_;
  FrictionParams friction_{};
  GasSpringParams gas_{};
  double rho_water_, drag_b2_kg_per_m_, drag_d_r_N_s_per_m_, displaced_volume_m3_;
  // The stop's damping: end_stop_damping_ (N·s/m) when positive, else 2ζ√(k·m_eff) on the
  // joint's effective inertia m_eff = 1/(M⁻¹)_jj of the step.
  double end_stop_stiffness_, end_stop_damping_, end_stop_damping_ratio_;

  double initial_P_o_fraction_;
  // Plant faults (faults.valve_stuck, faults.supply_loss); negative start: never.
  double valve_stuck_s_, supply_loss_s_, supply_loss_ramp_s_;
};

CylinderInstance::CylinderInstance(const mjModel* m, const InstanceConfig& c)
    : name_(c.instance_name()) {
  const std::string& joint = c.Text("joint");
  joint_id_ = mj_name2id(m, mjOBJ_JOINT, joint.c_str());
  if (joint_id_ < 0)
    throw PluginConfigError(
        name_, "joint",
        "no joint named '" + joint + "' in the model (valid: " + SlideJointNames(m) + ")");
  if (m->jnt_type[joint_id_] != mjJNT_SLIDE)
    throw PluginConfigError(
        name_, "joint",
        "joint '" + joint + "' must be a slide joint (valid: " + SlideJointNames(m) + ")");
  qpos_adr_ = m->jnt_qposadr[joint_id_];
  dof_adr_ = m->jnt_dofadr[joint_id_];
  const std::string& payload = c.Text("payload_body");
  if (payload != "none") {
    payload_body_ = mj_name2id(m, mjOBJ_BODY, payload.c_str());
    if (payload_body_ < 0)
      throw PluginConfigError(name_, "payload_body",
                              "no body named '" + payload +
                                  "' in the model (valid: a body name, "
                                  "or none)");
  }
  cyl_.A_i_m2 = c.Number("A_i_m2");
  cyl_.A_o_m2 = c.Number("A_o_m2");
  if (cyl_.A_o_m2 >= cyl_.A_i_m2)
    throw PluginConfigError(name_, "A_o_m2",
                            FormatNumber(cyl_.A_o_m2) +
                                " must be below A_i_m2 = " + FormatNumber(cyl_.A_i_m2) +
                                " (valid: (0, " + FormatNumber(cyl_.A_i_m2) + "))");
  cyl_.stroke_m = c.Number("stroke_m");
  cyl_.V_i_dead_m3 = c.Number("V_i_dead_m3");
  cyl_.V_o_dead_m3 = c.Number("V_o_dead_m3");
  cyl_.beta_Pa = c.Number("beta_Pa");
  cyl_.C_ip_m3_per_s_Pa = c.Number("leakage_enabled") > 0.5 ? c.Number("C_ip_m3_per_s_Pa") : 0.0;
  cyl_.valve = {c.Number("P_s_Pa"), c.Number("P_t_Pa"), c.Number("k_v"),
                c.Number("valve_laminar_dp_Pa")};
  if (cyl_.valve.P_t_Pa >= cyl_.valve.P_s_Pa)
    throw PluginConfigError(name_, "P_t_Pa",
                            FormatNumber(cyl_.valve.P_t_Pa) +
                                " must be below P_s_Pa = " + FormatNumber(cyl_.valve.P_s_Pa) +
                                " (valid: [0, " + FormatNumber(cyl_.valve.P_s_Pa) + "))");
  cyl_.valve_enabled = c.Number("valve_enabled") > 0.5;
  const std::string& spool = c.Text("spool_dynamics");
  cyl_.spool = spool == "none"          ? SpoolDynamics::kNone
               : spool == "first_order" ? SpoolDynamics::kFirstOrder
                                        : SpoolDynamics::kSecondOrder;
  cyl_.spool_time_constant_s = c.Number("spool_time_constant_s");
  cyl_.spool_natural_frequency_rad_per_s = 2.0 * M_PI * c.Number("spool_natural_frequency_Hz");
  cyl_.spool_damping_ratio = c.Number("spool_damping_ratio");
  cyl_.spool_limit = c.Number("spool_limit");
  cyl_.relief_enabled = c.Number("relief_enabled") > 0.5;
  cyl_.relief_pressure_Pa = c.Number("relief_pressure_Pa");
  cyl_.relief_gain_m3_per_s_Pa = c.Number("relief_gain_m3_per_s_Pa");
  cyl_.anticav_enabled = c.Number("anticav_enabled") > 0.5;
  cyl_.anticav_pressure_Pa = c.Number("anticav_pressure_Pa");
  cyl_.anticav_gain_m3_per_s_Pa = c.Number("anticav_gain_m3_per_s_Pa");
  cyl_.max_substeps = static_cast<int>(c.Number("max_substeps"));
  cyl_.substep_stiffness_target = c.Number("substep_stiffness_target");

  friction_enabled_ = c.Number("friction_enabled") > 0.5;
  friction_ = {c.Number("b1_N_s_per_m"), c.Number("F_c_N"), c.Number("F_s_N"),
               c.Number("v_s_m_per_s"), c.Number("v_eps_m_per_s")};
  drag_enabled_ = c.Number("drag_enabled") > 0.5;
  rho_water_ = c.Number("rho_water_kg_per_m3");
  // b2 = ½ ρ_w A_l C_d (study eq. 3)
  drag_b2_kg_per_m_ = 0.5 * rho_water_ * c.Number("drag_area_m2") * c.Number("drag_coefficient");
  drag_d_r_N_s_per_m_ = c.Number("d_r_N_s_per_m");
  displaced_volume_m3_ = c.Number("displaced_volume_m3");
  if ((drag_enabled_ || displaced_volume_m3_ > 0) && payload_body_ < 0)
    throw PluginConfigError(name_, "payload_body", "drag and buoyancy need a payload body");

  gas_enabled_ = c.Number("gas_enabled") > 0.5;
  gas_ = {c.Number("gas_precharge_Pa"), c.Number("gas_area_m2"), c.Number("gas_volume_m3"),
          c.Number("gas_polytropic_n")};
  if (gas_enabled_ && gas_.volume_m3 <= gas_.area_m2 * 0.5 * cyl_.stroke_m)
    throw PluginConfigError(name_, "gas_volume_m3",
                            FormatNumber(gas_.volume_m3) +
                                " must exceed gas_area_m2·stroke_m/2 = " +
                                FormatNumber(gas_.area_m2 * 0.5 * cyl_.stroke_m) + " (valid: (" +
                                FormatNumber(gas_.area_m2 * 0.5 * cyl_.stroke_m) + ", 1000])");
  if (gas_enabled_ && gas_.precharge_Pa == 0.0 && payload_body_ >= 0) {
    // Auto-size: carry the payload's submerged weight at mid-stroke, p0 = W_sub / A_g.
    const mjtNum* g = m->opt.gravity;
    const double g_norm = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
    const double submerged_kg = m->body_mass[payload_body_] - rho_water_ * displaced_volume_m3_;
    gas_.precharge_Pa = std::max(0.0, submerged_kg * g_norm / gas_.area_m2);
  }
  end_stops_enabled_ = c.Number("end_stops_enabled") > 0.5;
  end_stop_stiffness_ = c.Number("end_stop_stiffness_N_per_m");
  end_stop_damping_ = c.Number("end_stop_damping_N_s_per_m");
  end_stop_damping_ratio_ = c.Number("end_stop_damping_ratio");
  cyl_.air_fraction = c.Number("air_fraction");
  cyl_.air_polytropic_n = c.Number("air_polytropic_n");
  cyl_.vapour_pressure_Pa = c.Number("vapour_pressure_Pa");
  cyl_.substep_max_pressure_change_Pa = c.Number("substep_max_pressure_change_Pa");
  initial_P_o_fraction_ = c.Number("initial_P_o_fraction");
  valve_stuck_s_ = c.Number("fault_valve_stuck_s");
  supply_loss_s_ = c.Number("fault_supply_loss_s");
  supply_loss_ramp_s_ = c.Number("fault_supply_loss_ramp_s");
}

CylinderParams CylinderInstance::ParamsAt(double t_s, std::span<const mjtNum> s) const {
  CylinderParams p = cyl_;
  if (supply_loss_s_ >= 0.0 && t_s >= supply_loss_s_) {
    // P_s falls linearly to tank over the ramp: the pump stops and the accumulator empties.
    const double f = supply_loss_ramp_s_ > 0.0
                         ? std::min(1.0, (t_s - supply_loss_s_) / supply_loss_ramp_s_)
                         : 1.0;
    p.valve.P_s_Pa = cyl_.valve.P_s_Pa + f * (cyl_.valve.P_t_Pa - cyl_.valve.P_s_Pa);
  }
  p.ports_blocked = s[kStateBlocking] > 0.5;
  return p;
}

void CylinderInstance::Reset(const mjModel*, mjData* d, std::span<mjtNum> s) const {
  // Benchmark initial pressures: P_o = f·P_s, P_i = (A_o/A_i)·P_o (zero net hydraulic force).
  s[kStatePo] = initial_P_o_fraction_ * cyl_.valve.P_s_Pa;
  s[kStatePi] = cyl_.A_o_m2 / cyl_.A_i_m2 * s[kStatePo];
  s[kStateSpool] = 0.0;
  s[kStateSpoolRate] = 0.0;
  s[kStateCommand] = 0.0;
  s[kStateSubsteps] = 0.0;
  s[kStateBlocking] = 0.0;
  s[kStateStuck] = 0.0;
  s[kStateStuckAt] = 0.0;
  s[kStateMinP] = std::min(s[kStatePi], s[kStatePo]);
  s[kStateMaxP] = std::max(s[kStatePi], s[kStatePo]);
  for (int i = kStateSourceJ; i <= kStateEndStopStoredJ; ++i) s[i] = 0.0;
  s[kStatePrevStrokeRate] = StrokeRate(d);
}

// (the other generalised forces on the joint at t = 0) => P_i, P_o whose hydraulic force holds the
// rod in balance with them and with this instance's own gas, friction and stop forces ((S2) of
// docs/crane.md "Equilibrium start"): P_o keeps its benchmark value f·P_s and P_i = (F_h +
// A_o·P_o)/A_i; a P_i outside [P_t, P_s] is held at that bound and P_o solved instead.
bool CylinderInstance::HoldStatically(const mjModel* m, const mjData* d, std::span<mjtNum> s,
                                      double external_N) const {
  AxialForces own = Forces(m, d, s);
  own.hydraulic_N = 0.0;
  const double F_h = -(external_N + own.total());
  const double P_lo = cyl_.valve.P_t_Pa, P_hi = cyl_.valve.P_s_Pa;
  double P_o = initial_P_o_fraction_ * P_hi;
  double P_i = (F_h + cyl_.A_o_m2 * P_o) / cyl_.A_i_m2;
  if (P_i > P_hi || P_i < P_lo) {
    P_i = std::clamp(P_i, P_lo, P_hi);
    P_o = (cyl_.A_i_m2 * P_i - F_h) / cyl_.A_o_m2;
  }
  // A load past the cylinder's range (e.g. the gas support off) is held as far as it can be:
  // both pressures at their bounds, the rest left to accelerate the rod as before.
  P_o = std::clamp(P_o, P_lo, P_hi);
  s[kStatePi] = P_i;
  s[kStatePo] = P_o;
  s[kStateMinP] = std::min(P_i, P_o);
  s[kStateMaxP] = std::max(P_i, P_o);
  return true;
}

AxialForces CylinderInstance::Forces(const mjModel* m, const mjData* d,
                                     std::span<const mjtNum> s) const {
  const double x = Stroke(d), v = StrokeRate(d);
  AxialForces f;
  f.hydraulic_N = cyl_.A_i_m2 * s[kStatePi] - cyl_.A_o_m2 * s[kStatePo];
  if (friction_enabled_) f.friction_N = FrictionForce_N(v, friction_);
  if (payload_body_ >= 0) {
    const mjtNum* axis = d->xaxis + 3 * joint_id_;
    if (drag_enabled_) {
      mjtNum vel[6];
      mj_objectVelocity(m, d, mjOBJ_BODY, payload_body_, vel, 0);  // [ω; v] in world frame
      // Eq. (3) along the joint axis: F = −b2 v|v| − d_r v on the payload's velocity.
      const double v_ax = axis[0] * vel[3] + axis[1] * vel[4] + axis[2] * vel[5];
      f.drag_N = -drag_b2_kg_per_m_ * v_ax * std::abs(v_ax) - drag_d_r_N_s_per_m_ * v_ax;
    }
    const mjtNum* g = m->opt.gravity;
    f.buoyancy_N =
        -rho_water_ * displaced_volume_m3_ * (axis[0] * g[0] + axis[1] * g[1] + axis[2] * g[2]);
  }
  if (gas_enabled_) f.gas_N = GasSpringForce_N(x, gas_);
  f.end_stop_N = EndStop(m, d).force_N;
  return f;
}

// (x_p, ẋ_p, the step's mass matrix factor) => the end-stop force and the damping it carries.
double CylinderInstance::Penetration_m(double x) const {
  if (!end_stops_enabled_) return 0.0;
  const double half = 0.5 * cyl_.stroke_m;
  return x > half ? x - half : (x < -half ? x + half : 0.0);
}

CylinderInstance::EndStopForce CylinderInstance::EndStopAt(const mjModel* m, const mjData* d,
                                                           double x, double v) const {
  const double penetration_m = Penetration_m(x);
  if (penetration_m == 0.0) return {};
  // Kelvin–Voigt stop on the joint's effective inertia of this step (docs/hydraulics.md "End
  // stops"): the spring explicit, the damper implicit. It pushes, never pulls the piston back in
  // as it leaves.
  const double m_eff = 1.0 / JointInverseInertia(m, d, dof_adr_);
  const double c = end_stop_damping_ > 0.0
                       ? end_stop_damping_
                       : 2.0 * end_stop_damping_ratio_ * std::sqrt(end_stop_stiffness_ * m_eff);
  const double F = -end_stop_stiffness_ * penetration_m - c * v;
  EndStopForce stop;
  stop.force_N = x > 0 ? std::min(0.0, F) : std::max(0.0, F);
  if (stop.force_N == 0.0) return stop;
  stop.damping_N_s_per_m = c;
  stop.damper_N_s_per_m = c;
  // Should the inertia fall during the run below what the explicit spring can carry (ω·dt ≥ 2
  // is unstable), the spring goes implicit too for that step: −k·(δ + h·v⁺).
  const double h = m->opt.timestep;
  if (end_stop_stiffness_ * h * h / m_eff > kMaxExplicitSpringPhase * kMaxExplicitSpringPhase)
    stop.damping_N_s_per_m += end_stop_stiffness_ * h;
  return stop;
}

// (end stop, ẋ_p) => the slope −∂F/∂v that the master integrates implicitly.
double CylinderInstance::StiffSlope_N_s_per_m(const EndStopForce& stop, double v_m_per_s) const {
  const double friction = friction_enabled_ ? FrictionSlope_N_s_per_m(v_m_per_s, friction_) : 0.0;
  return friction + stop.damping_N_s_per_m;
}

// (stroke at t = 0, the joint's effective inertia 1/(M⁻¹)_jj, dt) => "" or why dt is too
// coarse: the oil spring and fluid eigenvalues, then the end stop's contact phase.
std::string CylinderInstance::TimestepProblem(const mjModel* m, const mjData* d,
                                              double dt_s) const {
  const double m_eff = 1.0 / JointInverseInertia(m, d, dof_adr_);
  std::string problem = hydraulic::TimestepProblem(cyl_, Stroke(d), m_eff, dt_s);
  if (!problem.empty() || !end_stops_enabled_) return problem;
  return EndStopProblem(end_stop_stiffness_, m_eff, dt_s);
}

// (qpos, qvel, P_i, P_o) => qfrc_applied along the cylinder joint.
void CylinderInstance::Compute(const mjModel* m, mjData* d, std::span<const mjtNum> s) const {
  d->qfrc_applied[dof_adr_] += Forces(m, d, s).total();
}

// (x_p, ẋ_p after mj_step2, fluid state at t) => fluid state at t + dt.
void CylinderInstance::Advance(const mjModel* m, const mjData* d, std::span<mjtNum> s,
                               double dt_s) const {
  // MuJoCo's Euler step set x(t+dt) = x(t) + dt·v(t+dt): the piston moved at v(t+dt) all step,
  // so the swept volume matches the mechanical displacement exactly.
  const double v = StrokeRate(d);
  const double x_start = Stroke(d) - dt_s * v;
  const double t_start = d->time - dt_s;
  AccountMechanicalPort(m, d, s, dt_s);
  CylinderParams p = ParamsAt(t_start, s);
  FluidState f = Fluid(s);
  // A stuck spool holds the position it had when the fault struck: the valve then sees that
  // position as an ideal spool (no dynamics) whatever the command. Half a step of slack: d->time
  // accumulates rounding.
  if (valve_stuck_s_ >= 0.0 && s[kStateStuck] == 0.0 && t_start >= valve_stuck_s_ - 0.5 * dt_s) {
    s[kStateStuck] = 1.0;
    s[kStateStuckAt] = EffectiveSpool(f, s[kStateCommand], cyl_);
  }
  double command = s[kStateCommand];
  if (s[kStateStuck] != 0.0) {
    p.spool = SpoolDynamics::kNone;
    command = s[kStateStuckAt];
  }
  PressureExtremes extremes{};
  FluidEnergy energy{s[kStateSourceJ],      s[kStateSourceAbsJ],  s[kStateValveLossJ],
                     s[kStateLeakageLossJ], s[kStateReliefLossJ], s[kStateMakeupLossJ],
                     s[kStateCompressionJ], s[kStatePistonOilJ]};
  s[kStateSubsteps] = AdvanceFluid(&f, x_start, v, command, dt_s, p, &extremes, &energy);
  s[kStateSourceJ] = energy.source_J;
  s[kStateSourceAbsJ] = energy.source_abs_J;
  s[kStateValveLossJ] = energy.valve_loss_J;
  s[kStateLeakageLossJ] = energy.leakage_loss_J;
  s[kStateReliefLossJ] = energy.relief_loss_J;
  s[kStateMakeupLossJ] = energy.makeup_loss_J;
  s[kStateCompressionJ] = energy.compression_J;
  s[kStatePistonOilJ] = energy.piston_work_J;
  s[kStateMinP] = extremes.min_Pa;
  s[kStateMaxP] = extremes.max_Pa;
  s[kStatePi] = f.P_i_Pa;
  s[kStatePo] = f.P_o_Pa;
  if (s[kStateStuck] != 0.0) {
    f.x_v = s[kStateStuckAt];
    f.v_v_per_s = 0.0;
  }
  s[kStateSpool] = f.x_v;
  s[kStateSpoolRate] = f.v_v_per_s;
}

// MuJoCo's Euler step moved the joint by Δx = h·v⁺ under the force Compute applied at (x, v) with
// the pressures of the step's start, plus the implicit part −D·(v⁺ − v) of the stiff slopes. The
// work that force did on the mechanism is F·h·(v + v⁺)/2: for a lone mass ½m(v⁺² − v²) exactly,
// so the semi-implicit step's own (symplectic) energy error is not booked as a residual, while
// the stores (gas, stop spring) are functions of the positions actually reached.
void CylinderInstance::AccountMechanicalPort(const mjModel* m, const mjData* d, std::span<mjtNum> s,
                                             double dt_s) const {
  const double v1 = StrokeRate(d), v0 = s[kStatePrevStrokeRate];
  const double x1 = Stroke(d), x0 = x1 - dt_s * v1;
  const double dx = 0.5 * dt_s * (v0 + v1);  // the displacement the kinetic energy sees
  const double F_hydraulic = cyl_.A_i_m2 * s[kStatePi] - cyl_.A_o_m2 * s[kStatePo];
  const double F_friction =
      friction_enabled_
          ? FrictionForce_N(v0, friction_) + FrictionSlope_N_s_per_m(v0, friction_) * (v1 - v0)
          : 0.0;
  const double F_gas = gas_enabled_ ? GasSpringForce_N(x0, gas_) : 0.0;
  const EndStopForce stop = EndStopAt(m, d, x0, v0);
  const double F_end_stop = stop.force_N - stop.damping_N_s_per_m * (v1 - v0);
  const double delivered = (F_hydraulic - F_friction - F_gas + F_end_stop) * dx;
  s[kStateDeliveredJ] += delivered;
  s[kStateDeliveredAbsJ] += std::abs(delivered);
  s[kStateFrictionLossJ] += F_friction * dx;
  s[kStateEndStopLossJ] += stop.damper_N_s_per_m * v1 * dx;
  if (gas_enabled_)
    s[kStateGasStoredJ] += GasSpringEnergy_J(x1, gas_) - GasSpringEnergy_J(x0, gas_);
  // The stop's spring holds ½k·δ² while the stop pushes. Should the rod leave faster than the
  // spring relaxes (−k·δ − c·v would pull), the stop lets go while still compressed: that
  // energy stays in the stop and is lost in its damper as it relaxes on its own.
  const double half_k = 0.5 * end_stop_stiffness_;
  const double d0 = Penetration_m(x0), d1 = Penetration_m(x1);
  const bool held0 = stop.force_N != 0.0;
  const bool held1 = d1 != 0.0 && EndStopAt(m, d, x1, v1).force_N != 0.0;
  s[kStateEndStopStoredJ] += (held1 ? half_k * d1 * d1 : 0.0) - (held0 ? half_k * d0 * d0 : 0.0);
  if (held0 && !held1) s[kStateEndStopLossJ] += half_k * d1 * d1;
  s[kStatePrevStrokeRate] = v1;
}

bool CylinderInstance::Energy(const mjModel*, const mjData*, std::span<const mjtNum> s,
                              EnergyLedger* out) const {
  out->source_J = s[kStateSourceJ];
  out->source_throughput_J = s[kStateSourceAbsJ];
  out->delivered_J = s[kStateDeliveredJ];
  out->delivered_throughput_J = s[kStateDeliveredAbsJ];
  out->dissipated = {
      {"valve_J", s[kStateValveLossJ]},       {"leakage_J", s[kStateLeakageLossJ]},
      {"relief_J", s[kStateReliefLossJ]},     {"makeup_J", s[kStateMakeupLossJ]},
      {"friction_J", s[kStateFrictionLossJ]}, {"end_stop_damper_J", s[kStateEndStopLossJ]}};
  out->stored_change = {{"oil_compression_J", s[kStateCompressionJ]},
                        {"gas_spring_J", s[kStateGasStoredJ]},
                        {"end_stop_spring_J", s[kStateEndStopStoredJ]}};
  return true;
}

void CylinderInstance::Signals(const mjModel* m, const mjData* d, std::span<const mjtNum> s,
                               std::span<double> out) const {
  const FluidState fluid = Fluid(s);
  CylinderParams p = ParamsAt(d->time, s);
  double command = s[kStateCommand];
  if (s[kStateStuck] != 0.0) {
    p.spool = SpoolDynamics::kNone;
    command = s[kStateStuckAt];
  }
  FluidFlows flows{};
  FluidDerivative(Stroke(d), StrokeRate(d), fluid, command, p, &flows);
  const AxialForces f = Forces(m, d, s);
  const double values[] = {
      Stroke(d),
      StrokeRate(d),
      s[kStatePi],
      s[kStatePo],
      EffectiveSpool(fluid, command, p),
      s[kStateCommand],
      flows.valve.Q_i_m3_per_s,
      flows.valve.Q_o_m3_per_s,
      flows.valve.Q_supply_m3_per_s,
      p.valve.P_s_Pa * flows.valve.Q_supply_m3_per_s,
      flows.Q_relief_i_m3_per_s + flows.Q_relief_o_m3_per_s,
      flows.Q_anticav_i_m3_per_s + flows.Q_anticav_o_m3_per_s,
      f.hydraulic_N,
      f.friction_N,
      f.drag_N,
      f.gas_N,
      f.end_stop_N,
      s[kStateSubsteps],
      p.valve.P_s_Pa,
      s[kStateBlocking],
      s[kStateMinP],
      s[kStateMaxP],
  };
  std::copy(std::begin(values), std::end(values), out.begin());
}

// The first four signals are joint and state values: read directly, without flows or forces.
double CylinderInstance::Signal(const mjModel* m, const mjData* d, std::span<const mjtNum> s,
                                int index) const {
  switch (index) {
    case kSignalStroke:
      return Stroke(d);
    case kSignalStrokeRate:
      return StrokeRate(d);
    case kSignalPi:
      return s[kStatePi];
    case kSignalPo:
      return s[kStatePo];
    default:
      return PluginInstance::Signal(m, d, s, index);
  }
}

std::unique_ptr<PluginInstance> Create(const mjModel* m, const InstanceConfig& c) {
  return std::make_unique<CylinderInstance>(m, c);
}

}  // namespace

PluginSpec HydraulicCylinderSpec() {
  PluginSpec s;
  s.name = "hydraulic.cylinder";
  s.description = "Asymmetric cylinder with 4/3 servo valve, leakage, friction, gas support";
  s.nstate = kCylinderStateSize;
  s.create = Create;
  s.text_attributes = {
      {"joint", "", {}, "slide joint along the stroke (qpos = x_p, extension pays line out)"},
      {"payload_body", "none", {}, "body whose velocity drives drag and buoyancy, or none"},
      {"spool_dynamics", "none", {"none", "first_order", "second_order"}, "spool model"},
  };
  s.numeric_attributes = {
      Positive("A_i_m2", "m^2", 1.113e-2, 10, "piston-side area A_i"),
      Positive("A_o_m2", "m^2", 5.6e-3, 10, "rod-side annulus area A_o (< A_i)"),
      Positive("stroke_m", "m", 7.0, 100, "full stroke L"),
      Positive("V_i_dead_m3", "m^3", 1.15e-2, 100, "piston-side dead volume"),
      Positive("V_o_dead_m3", "m^3", 0.57e-3, 100, "rod-side dead volume"),
      Positive("beta_Pa", "Pa", 1.4e9, 1e11, "the oil's bulk modulus (effective with no air)"),
      {"air_fraction", "1", 0.0, 0.0, 0.5, true, true,
       "entrained air volume fraction at atmospheric pressure; 0 = constant beta_Pa (eq. H7)"},
      {"air_polytropic_n", "1", 1.4, 1.0, 2.0, true, true, "entrained air's polytropic exponent"},
      Positive("vapour_pressure_Pa", "Pa", 2e3, 1e5,
               "oil vapour pressure: a chamber never falls below it (vapour cavitation)"),
      Switch("leakage_enabled", 1, "internal leakage on/off"),
      NonNegative("C_ip_m3_per_s_Pa", "m^3/(s*Pa)", 2.5e-12, 1e-6, "internal leakage coefficient"),
      Switch("valve_enabled", 1, "0 blocks every valve port"),
      Positive("P_s_Pa", "Pa", 21e6, 1e9, "supply pressure"),
      NonNegative("P_t_Pa", "Pa", 0.0, 1e8, "tank pressure"),
      NonNegative("k_v", "m^3/(s*Pa^0.5)", 7.3e-6, 1.0, "valve flow gain at x_v = 1"),
      NonNegative("valve_laminar_dp_Pa", "Pa", 1e4, 1e7,
                  "laminar regularisation of sroot near zero pressure drop; 0 = exact"),
      Positive("spool_time_constant_s", "s", 0.01, 10, "first-order spool time constant"),
      Positive("spool_natural_frequency_Hz", "Hz", 15, 1e4, "second-order spool bandwidth"),
      Positive("spool_damping_ratio", "1", 0.7, 10, "second-order spool damping ratio"),
      Positive("spool_limit", "1", 1.0, 1.0, "spool travel limit |x_v|"),
      Switch("friction_enabled", 1, "viscous + Stribeck friction on/off"),
      NonNegative("b1_N_s_per_m", "N*s/m", 5000, 1e9, "viscous coefficient b1"),
      NonNegative("F_c_N", "N", 2000, 1e8, "Coulomb friction"),
      NonNegative("F_s_N", "N", 3000, 1e8, "static friction"),
      Positive("v_s_m_per_s", "m/s", 0.05, 10, "Stribeck velocity"),
      Positive("v_eps_m_per_s", "m/s", 1e-3, 1, "tanh regularisation velocity"),
      Switch("drag_enabled", 1, "payload drag of eq. (3) on/off"),
      Positive("rho_water_kg_per_m3", "kg/m^3", 1025, 2000, "sea-water density"),
      NonNegative("drag_area_m2", "m^2", 16, 1e4, "payload projected area A_l"),
      NonNegative("drag_coefficient", "1", 1.2, 10, "payload drag coefficient C_d"),
      NonNegative("d_r_N_s_per_m", "N*s/m", 0, 1e9, "linear payload damping d_r"),
      NonNegative("displaced_volume_m3", "m^3", 0, 1e4, "payload displaced volume (buoyancy)"),
      Switch("gas_enabled", 1, "passive gas-spring support on/off"),
      NonNegative("gas_precharge_Pa", "Pa", 0, 1e9,
                  "gas pressure at mid-stroke; 0 = sized to carry the submerged weight"),
      Positive("gas_area_m2", "m^2", 0.05, 10, "gas piston area A_g"),
      Positive("gas_volume_m3", "m^3", 1.0, 1e3, "gas volume at mid-stroke V_g0"),
      {"gas_polytropic_n", "1", 1.4, 1.0, 2.0, true, true, "polytropic exponent"},
      Switch("relief_enabled", 1, "relief valves on both chambers on/off"),
      Positive("relief_pressure_Pa", "Pa", 25e6, 1e9, "relief cracking pressure"),
      Positive("relief_gain_m3_per_s_Pa", "m^3/(s*Pa)", 1e-8, 1e-3,
               "relief flow per Pa above cracking"),
      Switch("anticav_enabled", 1, "anti-cavitation check valves on/off"),
      NonNegative("anticav_pressure_Pa", "Pa", 3e5, 1e8,
                  "makeup pressure below which the check opens"),
      Positive("anticav_gain_m3_per_s_Pa", "m^3/(s*Pa)", 1e-7, 1e-3, "makeup flow per Pa below"),
      Switch("end_stops_enabled", 1, "end stops at both stroke ends on/off"),
      Positive("end_stop_stiffness_N_per_m", "N/m", 1e9, 1e12, "end-stop penalty stiffness"),
      NonNegative("end_stop_damping_N_s_per_m", "N*s/m", 0, 1e10,
                  "end-stop damping; 0 = from end_stop_damping_ratio on the effective inertia"),
      NonNegative("end_stop_damping_ratio", "1", 0.3, 10,
                  "end-stop damping ratio on the joint's effective inertia 1/(M^-1)_jj"),
      {"initial_P_o_fraction", "1", 0.3, 0.0, 1.0, true, true,
       "initial P_o / P_s; P_i = (A_o/A_i) P_o"},
      {"max_substeps", "1", 200, 1, 100000, true, true,
       "upper bound on pressure substeps per step"},
      Positive("substep_stiffness_target", "1", 0.5, 2.5, "target λ_max·h for the RK4 substeps"),
      Positive("substep_max_pressure_change_Pa", "Pa", 1e6, 1e9,
               "largest piston-driven pressure change per substep"),
      // Plant faults (set through the scenario's faults.valve_stuck and faults.supply_loss).
      {"fault_valve_stuck_s", "s", -1, -1, 1e9, true, true,
       "the spool sticks at its position from this time on; < 0: never"},
      {"fault_supply_loss_s", "s", -1, -1, 1e9, true, true,
       "supply pressure starts falling to P_t at this time; < 0: never"},
      NonNegative("fault_supply_loss_ramp_s", "s", 0, 1e6,
                  "time for the supply pressure to fall to P_t; 0: at once"),
  };
  s.signals = {
      {"x_p_m", "cylinder extension from mid-stroke"},
      {"v_p_m_per_s", "cylinder velocity"},
      {"P_i_Pa", "piston-chamber pressure"},
      {"P_o_Pa", "rod-chamber pressure"},
      {"x_v", "spool position"},
      {"x_v_cmd", "commanded spool"},
      {"Q_i_m3_per_s", "valve flow into the piston chamber"},
      {"Q_o_m3_per_s", "valve flow out of the rod chamber"},
      {"Q_supply_m3_per_s", "flow drawn from supply"},
      {"supply_power_W", "P_s * Q_supply"},
      {"Q_relief_m3_per_s", "relief flow, both chambers"},
      {"Q_anticav_m3_per_s", "anti-cavitation makeup flow, both chambers"},
      {"F_hydraulic_N", "A_i P_i - A_o P_o"},
      {"F_friction_N", "viscous + Stribeck friction"},
      {"F_drag_N", "payload drag along the stroke"},
      {"F_gas_N", "gas-spring support"},
      {"F_end_stop_N", "end-stop force"},
      {"substeps", "pressure substeps in the last step"},
      {"P_s_Pa", "supply pressure (falls to P_t after fault_supply_loss_s)"},
      {"blocking_valve", "1: blocking valves closed (fail-safe), 0: open"},
      {"P_min_substep_Pa", "lowest chamber pressure over the last step's substeps"},
      {"P_max_substep_Pa", "highest chamber pressure over the last step's substeps"},
  };
  return s;
}

void RegisterHydraulicPlugins(PluginRegistry& registry) {
  registry.Register(HydraulicCylinderSpec());
}

}  // namespace ahcsim::hydraulic

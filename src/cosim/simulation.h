// Co-simulation master: one macro step = vessel prescription, mj_step1, sensors, controller
// (at its own rate, zero-order hold), plugin compute, vessel computed torque, mj_step2, plugin
// advance. See docs/cosim.md. A Simulation is immutable after construction: every integrated
// quantity lives in mjData (qpos, qvel, userdata), so Step on a copy made with mj_copyData
// continues bit-identically, and two Simulations in two threads do not interact.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "control/controller.h"
#include "cosim/payload_coupling.h"
#include "cosim/step_record.h"
#include "io/errors.h"
#include "plugin/registry.h"
#include "sea/heave_signal.h"
#include "sea/heave_stepper.h"
#include "sensors/sensor_layer.h"
#include "vessel/prescribed_motion.h"
#include "vessel/vessel_motion.h"
#include "vessel/vessel_motion_stepper.h"

namespace ahcsim {

struct SimulationConfig {
  std::string model_path;
  // Step a copy of the model without its visual-only geoms, cameras and lights (same dynamics,
  // checked at load; cosim/model_loader.h). Renderers draw render_model().
  bool strip_visual_elements = true;
  ConfigOverrides plugin_overrides;  // "<instance>:<key>" => value text
  double timestep_s = 1e-3;
  double payload_mass_kg = 0.0;  // 0: keep the model's mass
  bool payload_weight = true;    // false: gravity off (the benchmark's exactly balanced weight)
  double initial_stroke_m = 0.0;
  std::string vessel_joint = "vessel_heave";
  std::string cylinder_instance = "cylinder";
  std::string cylinder_joint = "stroke";  // the joint the cylinder instance drives
  std::string payload_body = "payload";
  std::shared_ptr<const HeaveSignal> heave;  // 1-DOF: the vessel heave joint's motion
  // Full crane (null: the 1-DOF benchmark): six vessel joints from RAO motion, the payload on
  // the hoist line in the wave field. The crane-tip site's vertical motion is the "heave".
  struct Crane {
    std::shared_ptr<const VesselMotion> vessel_motion;
    PayloadCouplingConfig coupling;
    std::vector<std::string> vessel_joints = {"vessel_surge", "vessel_sway",  "vessel_heave",
                                              "vessel_roll",  "vessel_pitch", "vessel_yaw"};
    // Crane joints: held by their MJCF servo springs, or locked (prescribed at their initial
    // angle by the same computed torque as the vessel).
    std::vector<std::string> crane_joints = {"slew", "luff"};
    bool lock_crane_joints = false;
    double servo_stiffness_N_m_per_rad = 1e11;
    double servo_damping_N_m_s_per_rad = 1e9;
    // crane.structure = "flexible" (docs/crane.md "Flexible boom"): the boom's hinges, held by
    // their MJCF springs and dampers, checked at load for a stable ω·dt and started at their
    // static deflection. Empty: the rigid crane.
    std::vector<std::string> flexible_joints;
    // The joint whose parent body frame carries the rigid crane's tip (tip_deflection_m).
    std::string luff_joint = "luff";
    std::string tip_site = "boom_tip";
    std::string mru_site = "mru";
  };
  std::shared_ptr<const Crane> crane;
  SensorLayerConfig sensors;
  std::shared_ptr<const Controller> controller;
  double controller_rate_hz = 1000.0;
};

// What a co-simulation master may impose on one step instead of the scenario (the FMU,
// docs/fmi.md). Vessel motion: the vessel joints' positions (surge, sway, heave, roll, pitch,
// yaw of the vessel reference point), velocities and the velocity change over the step; the
// 1-DOF model reads index 2 (heave) only.
struct StepInputs {
  bool external_vessel = false;
  double q[6] = {}, qd[6] = {}, qacc[6] = {};
  bool compensation_enabled = true;  // false: the spool command is 0 (valve centred)
  bool lock_cylinder = false;  // true: spool command 0 and the blocking valves (if any) closed
  // The master's MRU reading: replaces the sensor layer's MRU channels (heave, its rate and
  // acceleration, roll, pitch, their rates and accelerations) in what the controller receives.
  bool external_mru = false;
  Measurements mru;
  // Payload height set-point above the compensated position (m, up): the controller's heave
  // reference is shifted by it after its start (docs/fmi.md "Heave set-point").
  double heave_setpoint_m = 0.0;
  double extra_payout_m_per_s = 0.0;  // added to the scenario's winch payout (full crane)
  // A force on the cylinder's rod along the stroke joint's axis (N, > 0 extends the cylinder):
  // the payload or line force of the "AHC cylinder" FMU (docs/fmi.md), held over the step.
  double rod_force_N = 0.0;
};

// Copies the MRU channels (heave, roll, pitch with their rates and accelerations) of `mru`
// into `meas`, leaving the stroke, pressure and load-cell channels.
void ReplaceMruChannels(const Measurements& mru, Measurements* meas);

class Simulation {
 public:
  Simulation(const PluginRegistry& registry, SimulationConfig config);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  const mjModel* model() const { return model_; }
  // The model as written, with every visual element: for renderers only (same qpos layout as
  // model(); never step it with this Simulation's mjData).
  const mjModel* render_model() const { return render_model_; }
  // A fresh mjData at t = 0 (caller owns it; free with mj_deleteData).
  mjData* MakeData() const;
  // Resets d to t = 0: initial stroke, vessel at x_h(0), plugin, sensor and controller state.
  void Reset(mjData* d) const;
  // Advances d by one macro step. `record` (optional) receives the state at the step's start:
  // the row for time t is written by the step that leaves t. Throws DivergenceError.
  void Step(mjData* d, StepRecord* record) const { Step(d, record, nullptr); }
  // The same with the master's inputs (null: the scenario's vessel motion, controller enabled).
  void Step(mjData* d, StepRecord* record, const StepInputs* inputs) const;
  // Everything a step reads from d and does not recompute first, as one flat vector: time,
  // qpos, qvel, act, ctrl, qacc, qacc_warmstart, applied forces, mocap, userdata (plugin,
  // sensor, controller and coupling state) and MuJoCo's warning counters. RestoreState into any
  // mjData of this model continues bit-identically; it throws ConfigError on a wrong size.
  std::vector<double> SaveState(const mjData* d) const;
  void RestoreState(const std::vector<double>& state, mjData* d) const;

  const std::vector<SignalSpec>& plugin_signal_specs() const;
  std::vector<std::string> controller_diagnostic_names() const;
  const BoundInstance& cylinder() const { return plugins_[cylinder_index_]; }
  // The cylinder's energy account since Reset (docs/hydraulics.md "Energy balance"), or false.
  bool CylinderEnergy(const mjData* d, EnergyLedger* out) const {
    return cylinder().impl->Energy(model_, d, cylinder().State(d), out);
  }
  // (t) => the prescribed vessel (and locked crane) joint positions and velocities in d; for
  // viewers that need the pose between steps. Changes nothing else.
  void PrescribeVessel(mjData* d, double t_s) const;
  int signal_index(const std::string& name) const;  // in plugin_signals, or throws
  double timestep_s() const { return config_.timestep_s; }
  const SimulationConfig& config() const { return config_; }
  std::int64_t StepIndex(const mjData* d) const;

 private:
  // The sea-driven motion at one instant: the full crane's vessel pose, or the 1-DOF heave.
  struct VesselState {
    VesselPose pose{};
    HeaveSample heave;
  };
  // Ground truth for the sensor layer: MRU (1-DOF: vessel heave) and plant signals.
  PlantTruth MruTruthWithPlant(const mjData* d, const VesselState& vessel) const;
  std::span<double> CouplingState(mjData* d) const {
    return {d->userdata + coupling_adr_, static_cast<std::size_t>(coupling_->state_size())};
  }
  // Vessel joint targets at t: positions, velocities, and the exact velocity change to t + dt.
  // `vessel` (may be null) receives the motion at t. Direct evaluation, any t.
  void VesselTargets(double t, double* q, double* qd, double* qacc, VesselState* vessel) const;
  // The same for macro step k of d, through the phasor recurrences cached in d's userdata.
  void StepVesselTargets(std::int64_t k, mjData* d, double* q, double* qd, double* qacc,
                         VesselState* vessel) const;
  // The master's vessel motion as joint targets and the VesselState the sensors read.
  void ExternalVesselTargets(const StepInputs& in, double* q, double* qd, double* qacc,
                             VesselState* vessel) const;
  // The joint targets of one step: the vessel's positions, velocities and velocity change.
  struct VesselTargetsOfStep {
    double q[PrescribedVessel::kMaxJoints], qd[PrescribedVessel::kMaxJoints],
        qacc[PrescribedVessel::kMaxJoints];
    VesselState vessel;  // evaluated once per step: the sum over wave components is the cost
  };
  // Step's parts, in order: the sensors' readings of step k (after mj_step1), the controller's
  // command on its sample steps (into userdata; the blocking valves too), the record, then the
  // plugins' forces and the integration to t + dt.
  Measurements MeasureStep(std::int64_t k, mjData* d, const VesselState& vessel,
                           const StepInputs* inputs) const;
  void SampleController(mjData* d, const Measurements& meas, const StepInputs* inputs) const;
  void FillRecord(double t, bool sampled, mjData* d, const VesselTargetsOfStep& targets,
                  const Measurements& meas, StepRecord* record) const;
  void ApplyForcesAndIntegrate(double t, mjData* d, const double* qacc, const StepInputs* inputs,
                               StepRecord* record) const;
  std::span<double> ControllerState(mjData* d) const;
  // True crane-tip heave (1-DOF: the vessel heave) after kinematics at t.
  HeaveSample TipHeave(const mjData* d, const VesselState& vessel) const;
  // Full crane: the rigid crane's tip height minus the true tip height (> 0: the boom sags),
  // the rigid tip being the tip at the model's reference pose carried by the luff joint's
  // parent body (the slewing pedestal). 0 without a luff joint.
  double TipDeflection_m(const mjData* d) const;
  // Flexible crane: puts the boom's hinges at their static deflection under gravity and the
  // payload's static line tension (after the vessel and stroke are set).
  void DeflectBoomStatically(mjData* d) const;
  // The crane's equilibrium start (docs/crane.md "Equilibrium start"): the rod end at rest in the
  // world, and the cylinder's pressures holding the rod against its load.
  void StartRodEndAtRest(mjData* d) const;
  void HoldRodStatically(mjData* d) const;
  // "" or why a crane joint's spring is too stiff for its effective inertia at dt.
  std::string CraneJointTimestepProblem(mjData* d) const;

  // The constructor's parts, in the order it calls them; each throws ConfigError.
  // The payload body; its mass and inertia scaled to config_.payload_mass_kg (when > 0).
  void ScalePayloadMass();
  void FindCylinderJoint();
  // Full crane: crane joints, flexible hinges, prescribed vessel, hoist line, sites. 1-DOF: the
  // vessel heave joint.
  void SetUpVesselMotion();
  // The userdata layout [controller | sensors | coupling | motion cache | plugins] and the
  // plugins bound into it.
  void LayOutUserdataAndBindPlugins(const PluginRegistry& registry);
  // The cylinder's signal indices and its spool_command (and blocking_valve) input slots.
  void BindCylinderSignalsAndInputs();
  // The rigid crane's tip at the reference pose, in the luff joint's parent body frame.
  void MeasureRigidTip();
  // At t = 0: the tip height (the tracking target's reference), then the crane's springs, every
  // plugin and the hoist line checked against run.timestep_s.
  void MeasureTipAndCheckTimestepAtStart();
  // controller.rate_hz => whole steps per controller sample.
  void SetControllerPeriod();

  // Throws DivergenceError at t_s (the step's end) for a state that cannot be continued.
  void CheckState(const mjData* d, double t_s) const;
  // (forces in d, the plugins' stiff damping) => model_->dof_damping raised for this step's
  // implicit Euler (M + h·D) a = f, and the vessel's computed torque solved with that same
  // matrix. Returns whether dof_damping was changed (RestoreDamping puts it back).
  bool ApplyVesselTorqueImplicit(mjData* d, const double* qacc) const;
  void RestoreDamping() const;

  SimulationConfig config_;
  mjModel* model_ = nullptr;         // physics (possibly stripped)
  mjModel* render_model_ = nullptr;  // as written; == model_ when nothing was stripped
  std::vector<BoundInstance> plugins_;
  std::size_t cylinder_index_ = 0;
  std::unique_ptr<PrescribedVessel> vessel_;
  std::unique_ptr<PayloadCoupling> coupling_;
  std::unique_ptr<VesselMotionStepper> vessel_stepper_;  // full crane
  std::unique_ptr<HeaveStepper> heave_stepper_;          // 1-DOF
  int coupling_adr_ = 0, tip_site_ = -1, mru_site_ = -1;
  // userdata: [controller | sensors | coupling | vessel motion cache | plugins]; the caches
  // (the tail of the coupling's span, the vessel motion cache) are not integrated state.
  int motion_cache_adr_ = 0, motion_cache_size_ = 0, plugins_adr_ = 0;
  double tip_z0_m_ = 0;
  // Crane joints with springs (servos and flexible-boom hinges): joint ids.
  std::vector<int> crane_spring_joints_;
  std::vector<int> flexible_joints_;
  int rigid_tip_body_ = -1;             // the luff joint's parent body
  double rigid_tip_in_body_m_[3] = {};  // the tip at the reference pose, in that body's frame
  int line_tension_adr_ = -1;           // userdata: the last step's top line tension (N)
  std::unique_ptr<SensorLayer> sensors_;
  int controller_adr_ = 0, sensor_adr_ = 0, payload_body_ = -1, cylinder_joint_ = -1;
  double x_h0_m_ = 0;  // x_h(0), for the tracking target
  int controller_period_steps_ = 1;
  int sig_x_p_ = 0, sig_v_p_ = 0, sig_P_i_ = 0, sig_P_o_ = 0;
  // The model's own dof_damping (MJCF and servo keys). Step raises it by the plugins' stiff
  // damping for mj_step2 and restores it before returning, so the model is the same between
  // steps; one Simulation must therefore not be stepped from two threads at once.
  std::vector<double> base_dof_damping_;
  bool any_base_damping_ = false;
  int command_adr_ = 0;    // userdata index of the cylinder's spool_command input
  int blocking_adr_ = -1;  // userdata index of its blocking_valve input, -1 if it has none
};

// Installs a MuJoCo error handler that throws instead of exiting the process, and a warning
// handler that keeps the last warning for messages (LastMujocoWarning) instead of printing it
// and appending to MUJOCO_LOG.TXT in the working folder. Idempotent.
void InstallMujocoErrorHandler();
// The text of the last MuJoCo warning raised on this thread, or "".
std::string LastMujocoWarning();
void ClearMujocoWarning();

}  // namespace ahcsim

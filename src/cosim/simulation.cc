#include "cosim/simulation.h"

#include <array>
#include <cmath>
#include <filesystem>
#include <mutex>

namespace ahcsim {

namespace {

constexpr std::size_t kMaxSignals = 32;
// A chamber pressure beyond this magnitude is not a physical state of any oil hydraulic system.
constexpr double kPressureBound_Pa = 1e9;

void ThrowMujocoError(const char* msg) {
  throw ConfigError(std::string("MuJoCo: ") + msg);
}

mjModel* LoadModel(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw ConfigError("run.model: " + path + ": no such model file");
  char error[1024] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
  if (!m) {
    // MuJoCo's message spans lines (element, line number); keep it on one line.
    std::string text = error[0] ? error : "cannot load model";
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    for (char& c : text)
      if (c == '\n') c = ' ';
    throw ConfigError("run.model: " + path + ": " + text);
  }
  return m;
}

int IndexOf(const std::vector<SignalSpec>& specs, const std::string& name) {
  for (std::size_t i = 0; i < specs.size(); ++i)
    if (specs[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace

void InstallMujocoErrorHandler() {
  static std::once_flag once;
  std::call_once(once, [] { mju_user_error = ThrowMujocoError; });
}

Simulation::Simulation(const PluginRegistry& registry, SimulationConfig config)
    : config_(std::move(config)) {
  InstallMujocoErrorHandler();
  if (!config_.heave && !config_.crane) throw ConfigError("simulation: no vessel motion");
  if (!config_.controller) throw ConfigError("simulation: no controller");
  model_ = LoadModel(config_.model_path);
  try {
    model_->opt.timestep = config_.timestep_s;
    if (!config_.payload_weight) mju_zero3(model_->opt.gravity);
    payload_body_ = mj_name2id(model_, mjOBJ_BODY, config_.payload_body.c_str());
    if (payload_body_ < 0)
      throw ConfigError(config_.model_path + ": no payload body named '" + config_.payload_body +
                        "'");
    if (config_.payload_mass_kg > 0) {
      // Scale mass and inertia together, so the body keeps its shape.
      const double scale = config_.payload_mass_kg / model_->body_mass[payload_body_];
      model_->body_mass[payload_body_] = config_.payload_mass_kg;
      for (int i = 0; i < 3; ++i) model_->body_inertia[3 * payload_body_ + i] *= scale;
      mjData* scratch = mj_makeData(model_);  // mj_setConst needs an mjData to work in
      mj_setConst(model_, scratch);
      mj_deleteData(scratch);
    }
    cylinder_joint_ = mj_name2id(model_, mjOBJ_JOINT, config_.cylinder_joint.c_str());
    if (cylinder_joint_ < 0)
      throw ConfigError(config_.model_path + ": no cylinder joint named '" +
                        config_.cylinder_joint + "'");
    if (config_.crane) {
      for (const auto& name : config_.crane->crane_joints) {
        const int j = mj_name2id(model_, mjOBJ_JOINT, name.c_str());
        if (j < 0) throw ConfigError(config_.model_path + ": no crane joint named '" + name + "'");
        model_->jnt_stiffness[j] = config_.crane->servo_stiffness_N_m_per_rad;
        model_->dof_damping[model_->jnt_dofadr[j]] = config_.crane->servo_damping_N_m_s_per_rad;
      }
      std::vector<std::string> prescribed = config_.crane->vessel_joints;
      if (config_.crane->lock_crane_joints)
        prescribed.insert(prescribed.end(), config_.crane->crane_joints.begin(),
                          config_.crane->crane_joints.end());
      vessel_ = std::make_unique<PrescribedVessel>(model_, prescribed);
      coupling_ = std::make_unique<PayloadCoupling>(model_, config_.crane->coupling);
      tip_site_ = mj_name2id(model_, mjOBJ_SITE, config_.crane->tip_site.c_str());
      mru_site_ = mj_name2id(model_, mjOBJ_SITE, config_.crane->mru_site.c_str());
      if (tip_site_ < 0 || mru_site_ < 0)
        throw ConfigError(config_.model_path + ": the crane model needs sites '" +
                          config_.crane->tip_site + "' and '" + config_.crane->mru_site + "'");
    } else {
      x_h0_m_ = config_.heave->At(0.0).x_m;
      vessel_ = std::make_unique<PrescribedVessel>(model_,
                                                   std::vector<std::string>{config_.vessel_joint});
    }
    sensors_ = std::make_unique<SensorLayer>(config_.sensors, config_.timestep_s);
    controller_adr_ = 0;
    sensor_adr_ = config_.controller->state_size();
    coupling_adr_ = sensor_adr_ + sensors_->state_size();
    plugins_ = BindPlugins(registry, model_, config_.plugin_overrides,
                           coupling_adr_ + (coupling_ ? coupling_->state_size() : 0));
    cylinder_index_ = plugins_.size();
    for (std::size_t i = 0; i < plugins_.size(); ++i)
      if (plugins_[i].name == config_.cylinder_instance) cylinder_index_ = i;
    if (cylinder_index_ == plugins_.size())
      throw ConfigError(config_.model_path + ": no plugin instance named '" +
                        config_.cylinder_instance + "'");
    const auto& specs = plugin_signal_specs();
    if (specs.size() > kMaxSignals) throw ConfigError("plugin publishes too many signals");
    sig_x_p_ = signal_index("x_p_m");
    sig_v_p_ = signal_index("v_p_m_per_s");
    sig_P_i_ = signal_index("P_i_Pa");
    sig_P_o_ = signal_index("P_o_Pa");
    if (coupling_) {
      // The tracking target is referred to the tip's height at t = 0.
      mjData* scratch = MakeData();
      tip_z0_m_ = scratch->site_xpos[3 * tip_site_ + 2];
      mj_deleteData(scratch);
    }
    const double steps_per_sample = 1.0 / (config_.controller_rate_hz * config_.timestep_s);
    controller_period_steps_ = static_cast<int>(std::lround(steps_per_sample));
    if (controller_period_steps_ < 1 ||
        std::abs(steps_per_sample - controller_period_steps_) > 1e-9)
      throw ConfigError("controller.rate_hz: " + FormatNumber(config_.controller_rate_hz) +
                        " Hz must divide the step rate " + FormatNumber(1.0 / config_.timestep_s) +
                        " Hz into a whole number of steps");
  } catch (...) {
    mj_deleteModel(model_);
    throw;
  }
}

Simulation::~Simulation() {
  mj_deleteModel(model_);
}

const std::vector<SignalSpec>& Simulation::plugin_signal_specs() const {
  return cylinder().spec->signals;
}

int Simulation::signal_index(const std::string& name) const {
  const int i = IndexOf(plugin_signal_specs(), name);
  if (i < 0) throw ConfigError("plugin " + cylinder().spec->name + " has no signal " + name);
  return i;
}

std::vector<std::string> Simulation::controller_diagnostic_names() const {
  std::vector<std::string> names;
  for (const char* n : config_.controller->DiagnosticNames()) names.emplace_back(n);
  return names;
}

std::int64_t Simulation::StepIndex(const mjData* d) const {
  return std::llround(d->time / config_.timestep_s);
}

mjData* Simulation::MakeData() const {
  mjData* d = mj_makeData(model_);
  Reset(d);
  return d;
}

void Simulation::Reset(mjData* d) const {
  mj_resetData(model_, d);
  for (const auto& p : plugins_) p.impl->Reset(model_, d, p.State(d));
  double q[PrescribedVessel::kMaxJoints], qd[PrescribedVessel::kMaxJoints],
      qacc[PrescribedVessel::kMaxJoints];
  VesselPose pose{};
  VesselTargets(0.0, q, qd, qacc, &pose);
  vessel_->SetState(d, q, qd);
  d->qpos[model_->jnt_qposadr[cylinder_joint_]] = config_.initial_stroke_m;
  if (coupling_) {
    mj_kinematics(model_, d);
    coupling_->Reset(model_, d, CouplingState(d));
  } else {
    // Start with the payload at rest in the world: ẋ_p(0) = ẋ_h(0).
    d->qvel[model_->jnt_dofadr[cylinder_joint_]] = qd[0];
  }
  mj_forward(model_, d);
  sensors_->Reset(MruTruthWithPlant(d, 0.0, pose),
                  {d->userdata + sensor_adr_, static_cast<std::size_t>(sensors_->state_size())});
}

void Simulation::VesselTargets(double t, double* q, double* qd, double* qacc,
                               VesselPose* pose) const {
  const double dt = config_.timestep_s;
  if (config_.crane) {
    const VesselPose now = config_.crane->vessel_motion->At(t);
    if (pose) *pose = now;
    const VesselPose next = config_.crane->vessel_motion->At(t + dt);
    for (int i = 0; i < 3; ++i) {
      q[i] = now.position_m[i];
      q[3 + i] = now.euler_rad[i];
    }
    for (int i = 0; i < 6; ++i) {
      qd[i] = now.velocity[i];
      qacc[i] = (next.velocity[i] - now.velocity[i]) / dt;
    }
    for (int i = 6; i < vessel_->size(); ++i) q[i] = qd[i] = qacc[i] = 0.0;  // locked crane
    return;
  }
  const HeaveSample now = config_.heave->At(t);
  const HeaveSample next = config_.heave->At(t + dt);
  q[0] = now.x_m;
  qd[0] = now.v_m_per_s;
  qacc[0] = (next.v_m_per_s - now.v_m_per_s) / dt;
}

void Simulation::PrescribeVessel(mjData* d, double t_s) const {
  double q[PrescribedVessel::kMaxJoints], qd[PrescribedVessel::kMaxJoints],
      qacc[PrescribedVessel::kMaxJoints];
  VesselTargets(t_s, q, qd, qacc, nullptr);
  vessel_->SetState(d, q, qd);
}

HeaveSample Simulation::TipHeave(const mjData* d, double t, const VesselPose& p) const {
  if (!config_.crane) return config_.heave->At(t);
  mjtNum v6[6];
  mj_objectVelocity(model_, d, mjOBJ_SITE, tip_site_, v6, 0);
  HeaveSample h;
  h.x_m = d->site_xpos[3 * tip_site_ + 2];
  h.v_m_per_s = v6[5];
  // First order in the attitude: z̈_tip ≈ z̈ + r_y φ̈ − r_x θ̈ about the vessel origin.
  const double* r = d->site_xpos + 3 * tip_site_;
  h.a_m_per_s2 = p.acceleration[2] + (r[1] - p.position_m[1]) * p.acceleration[3] -
                 (r[0] - p.position_m[0]) * p.acceleration[4];
  return h;
}

PlantTruth Simulation::MruTruthWithPlant(const mjData* d, double t, const VesselPose& p) const {
  PlantTruth truth;
  if (!config_.crane) {
    const HeaveSample h = config_.heave->At(t);
    truth.heave_m = h.x_m;
    truth.heave_rate_m_per_s = h.v_m_per_s;
    truth.heave_accel_m_per_s2 = h.a_m_per_s2;
  } else {
    // The MRU site: its world height and vertical velocity, and the vessel attitude.
    mjtNum v6[6];
    mj_objectVelocity(model_, d, mjOBJ_SITE, mru_site_, v6, 0);
    const double* r = d->site_xpos + 3 * mru_site_;
    truth.heave_m = r[2];
    truth.heave_rate_m_per_s = v6[5];
    truth.heave_accel_m_per_s2 = p.acceleration[2] + (r[1] - p.position_m[1]) * p.acceleration[3] -
                                 (r[0] - p.position_m[0]) * p.acceleration[4];
    truth.roll_rad = p.euler_rad[0];
    truth.pitch_rad = p.euler_rad[1];
    truth.roll_rate_rad_per_s = p.velocity[3];
    truth.pitch_rate_rad_per_s = p.velocity[4];
    truth.roll_accel_rad_per_s2 = p.acceleration[3];
    truth.pitch_accel_rad_per_s2 = p.acceleration[4];
  }
  std::array<double, kMaxSignals> sig{};
  const BoundInstance& cyl = cylinder();
  cyl.impl->Signals(model_, d, cyl.State(d), sig);
  truth.stroke_m = sig[sig_x_p_];
  truth.stroke_rate_m_per_s = sig[sig_v_p_];
  truth.P_i_Pa = sig[sig_P_i_];
  truth.P_o_Pa = sig[sig_P_o_];
  return truth;
}

void Simulation::Step(mjData* d, StepRecord* record) const {
  const double dt = config_.timestep_s;
  const std::int64_t k = StepIndex(d);
  const double t = static_cast<double>(k) * dt;  // exact; d->time accumulates rounding
  double q[PrescribedVessel::kMaxJoints], qd[PrescribedVessel::kMaxJoints],
      qacc[PrescribedVessel::kMaxJoints];
  VesselPose pose{};  // evaluated once per step: the sum over wave components is the cost
  VesselTargets(t, q, qd, qacc, &pose);
  vessel_->SetState(d, q, qd);
  mju_zero(d->qfrc_applied, model_->nv);
  mj_step1(model_, d);

  const BoundInstance& cyl = cylinder();
  const PlantTruth truth = MruTruthWithPlant(d, t, pose);
  std::span<double> sensor_state{d->userdata + sensor_adr_,
                                 static_cast<std::size_t>(sensors_->state_size())};
  const Measurements meas = sensors_->Measure(k, truth, sensor_state);
  std::span<double> ctrl_state{d->userdata + controller_adr_,
                               static_cast<std::size_t>(config_.controller->state_size())};
  mjtNum& command = d->userdata[cyl.state_adr + cyl.impl->InputIndex("spool_command")];
  if (k == 0) config_.controller->Reset(meas, ctrl_state);
  const bool sampled = k % controller_period_steps_ == 0;
  if (sampled) {
    command = config_.controller->Command(meas, ctrl_state, controller_period_steps_ * dt);
    // The controller's fail-safe output, where the plant has blocking valves.
    if (const int blocking = cyl.impl->InputIndex("blocking_valve"); blocking >= 0)
      d->userdata[cyl.state_adr + blocking] =
          config_.controller->BlockingValveClosed(ctrl_state) ? 1.0 : 0.0;
  }

  if (record) {
    const HeaveSample tip = TipHeave(d, t, pose);
    record->time_s = t;
    record->heave = tip;
    record->payload_z_m = d->xpos[3 * payload_body_ + 2];
    const double tip0 = config_.crane ? tip_z0_m_ : x_h0_m_;
    record->tracking_target_m = config_.initial_stroke_m + tip.x_m - tip0;
    record->measured = meas;
    record->command = command;
    record->plugin_signals.resize(plugin_signal_specs().size());
    cyl.impl->Signals(model_, d, cyl.State(d), record->plugin_signals);
    record->controller_diagnostics.resize(config_.controller->DiagnosticNames().size());
    config_.controller->Diagnostics(ctrl_state, record->controller_diagnostics);
    record->controller_events.clear();
    if (sampled) config_.controller->Events(ctrl_state, &record->controller_events);
  }

  for (const auto& p : plugins_) p.impl->Compute(model_, d, p.State(d));
  if (coupling_) {
    const CouplingReport rep = coupling_->Apply(model_, d, t, CouplingState(d));
    if (record) record->line = rep;
  }
  vessel_->ApplyComputedTorque(model_, d, qacc);
  mj_step2(model_, d);
  for (const auto& p : plugins_) p.impl->Advance(model_, d, p.State(d), dt);
  if (coupling_) coupling_->AfterStep(model_, d, CouplingState(d));
  CheckState(d);
}

void Simulation::CheckState(const mjData* d) const {
  for (int w : {mjWARN_BADQPOS, mjWARN_BADQVEL, mjWARN_BADQACC})
    if (d->warning[w].number > 0)
      throw DivergenceError(d->time, "MuJoCo reported a bad qpos/qvel/qacc and reset the state");
  for (int i = 0; i < model_->nq; ++i)
    if (!std::isfinite(d->qpos[i])) throw DivergenceError(d->time, "non-finite qpos");
  for (int i = 0; i < model_->nv; ++i)
    if (!std::isfinite(d->qvel[i])) throw DivergenceError(d->time, "non-finite qvel");
  for (int i = 0; i < model_->nuserdata; ++i)
    if (!std::isfinite(d->userdata[i]))
      throw DivergenceError(d->time, "non-finite plugin, sensor or controller state");
  const auto s = cylinder().State(d);
  for (int idx : {0, 1})
    if (std::abs(s[idx]) > kPressureBound_Pa)
      throw DivergenceError(d->time, std::string(idx == 0 ? "P_i" : "P_o") + " = " +
                                         FormatNumber(s[idx]) + " Pa is beyond 1e9 Pa");
}

}  // namespace ahcsim

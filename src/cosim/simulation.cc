#include "cosim/simulation.h"

#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <string_view>

#include "cosim/model_cache.h"
#include "cosim/model_loader.h"

namespace ahcsim {

namespace {

// A chamber pressure beyond this magnitude is not a physical state of any oil hydraulic system.
constexpr double kPressureBound_Pa = 1e9;

void ThrowMujocoError(const char* msg) {
  throw ConfigError(std::string("MuJoCo: ") + msg);
}

// mju_user_warning is one process-wide hook; the text is kept per thread, so runs in parallel
// threads never see each other's warnings.
thread_local std::string last_mujoco_warning;

void KeepMujocoWarning(const char* msg) {
  last_mujoco_warning = msg ? msg : "";
}

// MuJoCo's messages span lines (element, line number); keep them on one line.
std::string OneLine(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  for (char& c : text)
    if (c == '\n') c = ' ';
  return text;
}

// Refuses a model path that is not a readable file before MuJoCo sees it.
void CheckModelFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw ConfigError("run.model: " + path + ": is a folder, expected an MJCF (.xml) file");
  if (!std::filesystem::exists(path, ec))
    throw ConfigError("run.model: " + path + ": no such model file");
  if (!std::filesystem::is_regular_file(path, ec))
    throw ConfigError("run.model: " + path + ": not a regular file, expected an MJCF (.xml) file");
}

// The first line of an MJCF file with a NaN in an attribute value ("nan", "-NaN"), or 0.
int FirstNanLine(const std::string& path) {
  std::ifstream in(path);
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    for (auto& c : line) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    for (auto at = line.find("nan"); at != std::string::npos; at = line.find("nan", at + 1)) {
      const char before = at > 0 ? line[at - 1] : ' ';
      const char after = at + 3 < line.size() ? line[at + 3] : ' ';
      if (std::string_view("\" \t+-").find(before) != std::string_view::npos &&
          std::string_view("\" \t").find(after) != std::string_view::npos)
        return number;
    }
  }
  return 0;
}

// MuJoCo's compiler warns (and goes on) about e.g. "XML contains a 'NaN'": the model is not
// what was meant, so it is refused, once the plugin binding has had the chance to name the key.
void RefuseLoadWarning(const std::string& path, const std::string& warning) {
  if (warning.empty()) return;
  const int line = warning.find("NaN") != std::string::npos ? FirstNanLine(path) : 0;
  throw ConfigError("run.model: " + path + ": MuJoCo: " + OneLine(warning) +
                    (line > 0 ? " (line " + std::to_string(line) + ")" : ""));
}

// x − x is +0 (all bits clear) for every finite x and NaN for ±inf and NaN, so or-ing the bit
// patterns of x − x tests a whole array in one branch-free pass that the compiler vectorises
// (SSE2 has no 64-bit integer compare for an exponent test).
bool AllFinite(const double* x, int n) {
  std::uint64_t bad = 0;
  for (int i = 0; i < n; ++i) {
    const double zero_if_finite = x[i] - x[i];
    std::uint64_t bits;
    std::memcpy(&bits, &zero_if_finite, sizeof bits);
    bad |= bits;
  }
  return bad == 0;
}

int IndexOf(const std::vector<SignalSpec>& specs, const std::string& name) {
  for (std::size_t i = 0; i < specs.size(); ++i)
    if (specs[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace

void InstallMujocoErrorHandler() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = ThrowMujocoError;
    mju_user_warning = KeepMujocoWarning;
  });
}

std::string LastMujocoWarning() {
  return last_mujoco_warning;
}

void ClearMujocoWarning() {
  last_mujoco_warning.clear();
}

Simulation::Simulation(const PluginRegistry& registry, SimulationConfig config)
    : config_(std::move(config)) {
  InstallMujocoErrorHandler();
  if (!config_.heave && !config_.crane) throw ConfigError("simulation: no vessel motion");
  if (!config_.controller) throw ConfigError("simulation: no controller");
  CheckModelFile(config_.model_path);
  ClearMujocoWarning();
  const LoadedModels models = LoadModelsShared(config_.model_path, config_.strip_visual_elements);
  const std::string load_warning = LastMujocoWarning();
  model_ = models.physics;
  render_model_ = models.full;
  try {
    for (mjModel* m : {model_, render_model_}) {
      m->opt.timestep = config_.timestep_s;
      if (!config_.payload_weight) mju_zero3(m->opt.gravity);
    }
    ScalePayloadMass();
    FindCylinderJoint();
    SetUpVesselMotion();
    LayOutUserdataAndBindPlugins(registry);
    RefuseLoadWarning(config_.model_path, load_warning);
    BindCylinderSignalsAndInputs();
    base_dof_damping_.assign(model_->dof_damping, model_->dof_damping + model_->nv);
    for (double b : base_dof_damping_) any_base_damping_ = any_base_damping_ || b > 0.0;
    MeasureRigidTip();
    MeasureTipAndCheckTimestepAtStart();
    SetControllerPeriod();
  } catch (...) {
    if (render_model_ != model_) mj_deleteModel(render_model_);
    mj_deleteModel(model_);
    throw;
  }
}

void Simulation::ScalePayloadMass() {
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
}

void Simulation::FindCylinderJoint() {
  cylinder_joint_ = mj_name2id(model_, mjOBJ_JOINT, config_.cylinder_joint.c_str());
  if (cylinder_joint_ < 0)
    throw ConfigError(config_.model_path + ": no cylinder joint named '" + config_.cylinder_joint +
                      "'");
}

void Simulation::SetUpVesselMotion() {
  if (config_.crane) {
    for (const auto& name : config_.crane->crane_joints) {
      const int j = mj_name2id(model_, mjOBJ_JOINT, name.c_str());
      if (j < 0) throw ConfigError(config_.model_path + ": no crane joint named '" + name + "'");
      model_->jnt_stiffness[j] = config_.crane->servo_stiffness_N_m_per_rad;
      model_->dof_damping[model_->jnt_dofadr[j]] = config_.crane->servo_damping_N_m_s_per_rad;
      if (!config_.crane->lock_crane_joints) crane_spring_joints_.push_back(j);
    }
    for (const auto& name : config_.crane->flexible_joints) {
      const int j = mj_name2id(model_, mjOBJ_JOINT, name.c_str());
      if (j < 0 || model_->jnt_type[j] != mjJNT_HINGE || !(model_->jnt_stiffness[j] > 0))
        throw ConfigError(config_.model_path + ": crane.structure = \"flexible\" needs a " +
                          "hinge with a spring named '" + name +
                          "' (models/crane_vessel_flexible.xml)");
      flexible_joints_.push_back(j);
      crane_spring_joints_.push_back(j);
    }
    if (const int luff = mj_name2id(model_, mjOBJ_JOINT, config_.crane->luff_joint.c_str());
        luff >= 0)
      rigid_tip_body_ = model_->body_parentid[model_->jnt_bodyid[luff]];
    std::vector<std::string> prescribed = config_.crane->vessel_joints;
    if (config_.crane->lock_crane_joints)
      prescribed.insert(prescribed.end(), config_.crane->crane_joints.begin(),
                        config_.crane->crane_joints.end());
    vessel_ = std::make_unique<PrescribedVessel>(model_, prescribed);
    coupling_ = std::make_unique<PayloadCoupling>(model_, config_.crane->coupling);
    // The slow vessel motion by Hermite blocks of N steps (docs/performance.md).
    const VesselMotion& motion = *config_.crane->vessel_motion;
    vessel_stepper_ = std::make_unique<VesselMotionStepper>(
        motion, config_.timestep_s, PhasorSeries::kDefaultResyncSteps,
        VesselMotionStepper::ChooseBlockSteps(motion, config_.timestep_s));
    tip_site_ = mj_name2id(model_, mjOBJ_SITE, config_.crane->tip_site.c_str());
    mru_site_ = mj_name2id(model_, mjOBJ_SITE, config_.crane->mru_site.c_str());
    if (tip_site_ < 0 || mru_site_ < 0)
      throw ConfigError(config_.model_path + ": the crane model needs sites '" +
                        config_.crane->tip_site + "' and '" + config_.crane->mru_site + "'");
  } else {
    x_h0_m_ = config_.heave->At(0.0).x_m;
    heave_stepper_ = std::make_unique<HeaveStepper>(config_.heave, config_.timestep_s);
    vessel_ =
        std::make_unique<PrescribedVessel>(model_, std::vector<std::string>{config_.vessel_joint});
  }
}

void Simulation::LayOutUserdataAndBindPlugins(const PluginRegistry& registry) {
  try {
    sensors_ = std::make_unique<SensorLayer>(config_.sensors, config_.timestep_s);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(e.what());  // "sensors.<name>.<key> = <value>: must be ..."
  }
  controller_adr_ = 0;
  sensor_adr_ = config_.controller->state_size();
  coupling_adr_ = sensor_adr_ + sensors_->state_size();
  if (coupling_) line_tension_adr_ = coupling_adr_ + coupling_->state_size();
  motion_cache_adr_ = coupling_adr_ + (coupling_ ? coupling_->state_size() + 1 : 0);
  motion_cache_size_ =
      vessel_stepper_ ? vessel_stepper_->state_size() : heave_stepper_->state_size();
  plugins_adr_ = motion_cache_adr_ + motion_cache_size_;
  plugins_ = BindPlugins(registry, model_, config_.plugin_overrides, plugins_adr_);
  cylinder_index_ = plugins_.size();
  for (std::size_t i = 0; i < plugins_.size(); ++i)
    if (plugins_[i].name == config_.cylinder_instance) cylinder_index_ = i;
  if (cylinder_index_ == plugins_.size())
    throw ConfigError(config_.model_path + ": no plugin instance named '" +
                      config_.cylinder_instance + "'");
}

void Simulation::BindCylinderSignalsAndInputs() {
  const auto& specs = plugin_signal_specs();
  if (specs.size() > kMaxPluginSignals) throw ConfigError("plugin publishes too many signals");
  sig_x_p_ = signal_index("x_p_m");
  sig_v_p_ = signal_index("v_p_m_per_s");
  sig_P_i_ = signal_index("P_i_Pa");
  sig_P_o_ = signal_index("P_o_Pa");
  const int command_slot = cylinder().impl->InputIndex("spool_command");
  if (command_slot < 0)
    throw ConfigError("plugin " + cylinder().spec->name + " has no input spool_command");
  command_adr_ = cylinder().state_adr + command_slot;
  if (const int blocking = cylinder().impl->InputIndex("blocking_valve"); blocking >= 0)
    blocking_adr_ = cylinder().state_adr + blocking;
}

void Simulation::MeasureRigidTip() {
  if (rigid_tip_body_ >= 0) {
    // The tip at the reference pose (qpos0), in the luff joint's parent body frame.
    mjData* scratch = mj_makeData(model_);
    mj_kinematics(model_, scratch);
    const double* p = scratch->xpos + 3 * rigid_tip_body_;
    const double* R = scratch->xmat + 9 * rigid_tip_body_;
    const double* tip = scratch->site_xpos + 3 * tip_site_;
    for (int i = 0; i < 3; ++i)
      rigid_tip_in_body_m_[i] =
          R[i] * (tip[0] - p[0]) + R[3 + i] * (tip[1] - p[1]) + R[6 + i] * (tip[2] - p[2]);
    mj_deleteData(scratch);
  }
}

void Simulation::MeasureTipAndCheckTimestepAtStart() {
  mjData* scratch = MakeData();  // the state at t = 0 (one mjData: each clears its arena)
  // The tracking target is referred to the tip's height at t = 0.
  if (coupling_) tip_z0_m_ = scratch->site_xpos[3 * tip_site_ + 2];
  // The stroke and the joint inertia at t = 0.
  // The crane's springs first: a too-stiff boom hinge also unsettles the plugin's checks.
  std::string problem = CraneJointTimestepProblem(scratch);
  for (const auto& p : plugins_) {
    if (!problem.empty()) break;
    problem = p.impl->TimestepProblem(model_, scratch, config_.timestep_s);
    if (!problem.empty()) {
      problem = "run.timestep_s: " + FormatNumber(config_.timestep_s) + " s is too coarse for " +
                p.name + ": " + problem;
      break;
    }
  }
  if (problem.empty() && coupling_) {
    problem = coupling_->TimestepProblem(model_, scratch, config_.timestep_s);
    if (!problem.empty())
      problem = "run.timestep_s: " + FormatNumber(config_.timestep_s) +
                " s is too coarse for the hoist line: " + problem;
  }
  mj_deleteData(scratch);
  if (!problem.empty()) throw ConfigError(problem);
}

void Simulation::SetControllerPeriod() {
  const double steps_per_sample = 1.0 / (config_.controller_rate_hz * config_.timestep_s);
  controller_period_steps_ = static_cast<int>(std::lround(steps_per_sample));
  if (controller_period_steps_ < 1 || std::abs(steps_per_sample - controller_period_steps_) > 1e-9)
    throw ConfigError("controller.rate_hz: " + FormatNumber(config_.controller_rate_hz) +
                      " Hz must divide the step rate " + FormatNumber(1.0 / config_.timestep_s) +
                      " Hz into a whole number of steps (valid: " +
                      FormatNumber(1.0 / config_.timestep_s) + " Hz / n for a whole n >= 1)");
}

Simulation::~Simulation() {
  if (render_model_ != model_) mj_deleteModel(render_model_);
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
  double q[PrescribedVessel::kMaxJoints], qd[PrescribedVessel::kMaxJoints],
      qacc[PrescribedVessel::kMaxJoints];
  VesselState vessel;
  VesselTargets(0.0, q, qd, qacc, &vessel);
  vessel_->SetState(d, q, qd);
  d->qpos[model_->jnt_qposadr[cylinder_joint_]] = config_.initial_stroke_m;
  if (coupling_) {
    if (!flexible_joints_.empty()) DeflectBoomStatically(d);
    mj_kinematics(model_, d);
    StartRodEndAtRest(d);
    coupling_->Reset(model_, d, CouplingState(d));
    d->userdata[line_tension_adr_] = coupling_->StaticTension_N(model_, d);
  } else {
    // Start with the payload at rest in the world: ẋ_p(0) = ẋ_h(0).
    d->qvel[model_->jnt_dofadr[cylinder_joint_]] = qd[0];
  }
  // After the joints are set: an instance's state may start from them (the cylinder's energy
  // account from the initial stroke rate).
  for (const auto& p : plugins_) p.impl->Reset(model_, d, p.State(d));
  if (coupling_) HoldRodStatically(d);
  mj_forward(model_, d);
  sensors_->Reset(MruTruthWithPlant(d, vessel),
                  {d->userdata + sensor_adr_, static_cast<std::size_t>(sensors_->state_size())});
}

void Simulation::VesselTargets(double t, double* q, double* qd, double* qacc,
                               VesselState* vessel) const {
  const double dt = config_.timestep_s;
  if (config_.crane) {
    const VesselPose now = config_.crane->vessel_motion->At(t);
    if (vessel) vessel->pose = now;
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
  if (vessel) vessel->heave = now;
  q[0] = now.x_m;
  qd[0] = now.v_m_per_s;
  qacc[0] = (next.v_m_per_s - now.v_m_per_s) / dt;
}

void Simulation::StepVesselTargets(std::int64_t k, mjData* d, double* q, double* qd, double* qacc,
                                   VesselState* vessel) const {
  const std::span<double> cache{d->userdata + motion_cache_adr_,
                                static_cast<std::size_t>(motion_cache_size_)};
  const double dt = config_.timestep_s;
  if (!vessel_stepper_) {
    double next_rate_m_per_s = 0;
    heave_stepper_->Step(k, cache, &vessel->heave, &next_rate_m_per_s);
    q[0] = vessel->heave.x_m;
    qd[0] = vessel->heave.v_m_per_s;
    qacc[0] = (next_rate_m_per_s - vessel->heave.v_m_per_s) / dt;
    return;
  }
  VesselPose& pose = vessel->pose;
  double next_velocity[kNumDof];
  vessel_stepper_->Step(k, cache, &pose, next_velocity);
  for (int i = 0; i < 3; ++i) {
    q[i] = pose.position_m[i];
    q[3 + i] = pose.euler_rad[i];
  }
  for (int i = 0; i < kNumDof; ++i) {
    qd[i] = pose.velocity[i];
    qacc[i] = (next_velocity[i] - pose.velocity[i]) / dt;
  }
  for (int i = kNumDof; i < vessel_->size(); ++i) q[i] = qd[i] = qacc[i] = 0.0;  // locked crane
}

void Simulation::PrescribeVessel(mjData* d, double t_s) const {
  double q[PrescribedVessel::kMaxJoints], qd[PrescribedVessel::kMaxJoints],
      qacc[PrescribedVessel::kMaxJoints];
  VesselTargets(t_s, q, qd, qacc, nullptr);
  vessel_->SetState(d, q, qd);
}

HeaveSample Simulation::TipHeave(const mjData* d, const VesselState& vessel) const {
  if (!config_.crane) return vessel.heave;
  const VesselPose& p = vessel.pose;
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

double Simulation::TipDeflection_m(const mjData* d) const {
  if (rigid_tip_body_ < 0) return 0.0;
  const double* p = d->xpos + 3 * rigid_tip_body_;
  const double* R = d->xmat + 9 * rigid_tip_body_;
  const double* r = rigid_tip_in_body_m_;
  const double rigid_z = p[2] + R[6] * r[0] + R[7] * r[1] + R[8] * r[2];
  return rigid_z - d->site_xpos[3 * tip_site_ + 2];
}

void Simulation::DeflectBoomStatically(mjData* d) const {
  // Equilibrium of each hinge j: −k_j (q_j − q_ref,j) − b_j(q) − T·J_z,j(q) = 0, with b the
  // gravity forces (qfrc_bias at rest) and T the payload's static line tension pulling the rod
  // end down; fixed-point passes absorb the geometric nonlinearity (rotations ~1e-2 rad).
  const int nv = model_->nv;
  std::vector<mjtNum> qvel(d->qvel, d->qvel + nv), jacp(3 * nv), bias(nv);
  const int rod_site = mj_name2id(model_, mjOBJ_SITE, config_.crane->coupling.rod_site.c_str());
  mju_zero(d->qvel, nv);
  for (int pass = 0; pass < 6; ++pass) {
    mj_kinematics(model_, d);
    mj_comPos(model_, d);
    mj_comVel(model_, d);
    mj_rne(model_, d, 0, bias.data());
    mj_jacSite(model_, d, jacp.data(), nullptr, rod_site);
    const double tension = coupling_->StaticTension_N(model_, d);
    for (int j : flexible_joints_) {
      const int dof = model_->jnt_dofadr[j], adr = model_->jnt_qposadr[j];
      d->qpos[adr] = model_->qpos_spring[adr] -
                     (bias[dof] + tension * jacp[2 * nv + dof]) / model_->jnt_stiffness[j];
    }
  }
  mju_copy(d->qvel, qvel.data(), nv);
}

void Simulation::StartRodEndAtRest(mjData* d) const {
  // (S1) of docs/crane.md "Equilibrium start": the compensator starts compensating, ẋ_p(0) =
  // −v_z/J_z,p, so the rod end, the line and the payload are at rest in the world (the 1-DOF start
  // ẋ_p(0) = ẋ_h(0) on the crane). v_z: the rod end's vertical speed with the stroke still, J_z,p
  // its vertical Jacobian column of the stroke.
  const int nv = model_->nv, dof = model_->jnt_dofadr[cylinder_joint_];
  const int rod_site = mj_name2id(model_, mjOBJ_SITE, config_.crane->coupling.rod_site.c_str());
  std::vector<mjtNum> jacp(3 * nv);
  d->qvel[dof] = 0.0;
  mj_kinematics(model_, d);
  mj_comPos(model_, d);
  mj_jacSite(model_, d, jacp.data(), nullptr, rod_site);
  const mjtNum* jz = jacp.data() + 2 * nv;
  if (!(std::abs(jz[dof]) > 0.0)) return;  // a stroke that cannot move the rod end vertically
  d->qvel[dof] = -mju_dot(jz, d->qvel, nv) / jz[dof];
}

void Simulation::HoldRodStatically(mjData* d) const {
  // (S2) of docs/crane.md "Equilibrium start": the cylinder's pressures balance, on the stroke's
  // DOF, the gravity and velocity forces b (qfrc_bias of the start), the payload's static line
  // tension T pulling the rod end down, and its own gas, friction and stop forces.
  const int nv = model_->nv, dof = model_->jnt_dofadr[cylinder_joint_];
  const int rod_site = mj_name2id(model_, mjOBJ_SITE, config_.crane->coupling.rod_site.c_str());
  std::vector<mjtNum> jacp(3 * nv), bias(nv);
  mj_kinematics(model_, d);
  mj_comPos(model_, d);
  mj_comVel(model_, d);
  mj_rne(model_, d, 0, bias.data());
  mj_jacSite(model_, d, jacp.data(), nullptr, rod_site);
  const double tension_N = coupling_->StaticTension_N(model_, d);
  const double external_N = -bias[dof] - tension_N * jacp[2 * nv + dof];
  cylinder().impl->HoldStatically(model_, d, cylinder().State(d), external_N);
}

std::string Simulation::CraneJointTimestepProblem(mjData* d) const {
  // A joint spring is explicit in MuJoCo's Euler (its damping implicit): symplectic, stable for
  // ω·dt < 2. ω·dt ≤ 1 keeps the discrete frequency within 5 % (as the oil spring,
  // plugins/hydraulic/timestep_limit.h), with ω = √(k / m_eff), m_eff = 1/(M⁻¹)_jj at t = 0.
  constexpr double kMaxJointSpringPhase = 1.0;
  const double dt = config_.timestep_s;
  std::vector<mjtNum> unit(model_->nv, 0.0), column(model_->nv);
  for (int j : crane_spring_joints_) {
    const int dof = model_->jnt_dofadr[j];
    unit[dof] = 1.0;
    mj_solveM(model_, d, column.data(), unit.data(), 1);
    unit[dof] = 0.0;
    const double inertia = 1.0 / column[dof];
    const double omega = std::sqrt(model_->jnt_stiffness[j] / inertia);
    if (omega * dt <= kMaxJointSpringPhase) continue;
    return "run.timestep_s: " + FormatNumber(dt) + " s is too coarse for the crane joint '" +
           mj_id2name(model_, mjOBJ_JOINT, j) + "' (spring " +
           FormatNumber(model_->jnt_stiffness[j]) + " N*m/rad on " + FormatNumber(inertia) +
           " kg*m^2 effective): omega*dt = " + FormatNumber(omega * dt) + ", above " +
           FormatNumber(kMaxJointSpringPhase) + " (valid: run.timestep_s in (0, " +
           FormatNumber(kMaxJointSpringPhase / omega) + "] s, or crane.structure = \"rigid\")";
  }
  return {};
}

PlantTruth Simulation::MruTruthWithPlant(const mjData* d, const VesselState& vessel) const {
  PlantTruth truth;
  const VesselPose& p = vessel.pose;
  if (!config_.crane) {
    const HeaveSample& h = vessel.heave;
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
  if (line_tension_adr_ >= 0) truth.line_tension_N = d->userdata[line_tension_adr_];
  const BoundInstance& cyl = cylinder();
  const auto state = cyl.State(d);
  truth.stroke_m = cyl.impl->Signal(model_, d, state, sig_x_p_);
  truth.stroke_rate_m_per_s = cyl.impl->Signal(model_, d, state, sig_v_p_);
  truth.P_i_Pa = cyl.impl->Signal(model_, d, state, sig_P_i_);
  truth.P_o_Pa = cyl.impl->Signal(model_, d, state, sig_P_o_);
  return truth;
}

void ReplaceMruChannels(const Measurements& mru, Measurements* meas) {
  meas->heave_m = mru.heave_m;
  meas->heave_rate_m_per_s = mru.heave_rate_m_per_s;
  meas->heave_accel_m_per_s2 = mru.heave_accel_m_per_s2;
  meas->roll_rad = mru.roll_rad;
  meas->pitch_rad = mru.pitch_rad;
  meas->roll_rate_rad_per_s = mru.roll_rate_rad_per_s;
  meas->pitch_rate_rad_per_s = mru.pitch_rate_rad_per_s;
  meas->roll_accel_rad_per_s2 = mru.roll_accel_rad_per_s2;
  meas->pitch_accel_rad_per_s2 = mru.pitch_accel_rad_per_s2;
}

void Simulation::ExternalVesselTargets(const StepInputs& in, double* q, double* qd, double* qacc,
                                       VesselState* vessel) const {
  if (!config_.crane) {
    q[0] = vessel->heave.x_m = in.q[2];
    qd[0] = vessel->heave.v_m_per_s = in.qd[2];
    qacc[0] = vessel->heave.a_m_per_s2 = in.qacc[2];
    return;
  }
  VesselPose& pose = vessel->pose;
  for (int i = 0; i < 3; ++i) {
    q[i] = pose.position_m[i] = in.q[i];
    q[3 + i] = pose.euler_rad[i] = in.q[3 + i];
  }
  for (int i = 0; i < kNumDof; ++i) {
    qd[i] = pose.velocity[i] = in.qd[i];
    qacc[i] = pose.acceleration[i] = in.qacc[i];
  }
  for (int i = kNumDof; i < vessel_->size(); ++i) q[i] = qd[i] = qacc[i] = 0.0;  // locked crane
}

namespace {

// The mjData arrays SaveState keeps, with their lengths in model m.
std::vector<std::pair<mjtNum*, int>> StateArrays(const mjModel* m, mjData* d) {
  return {{d->qpos, m->nq},
          {d->qvel, m->nv},
          {d->act, m->na},
          {d->ctrl, m->nu},
          {d->qacc, m->nv},
          {d->qacc_warmstart, m->nv},
          {d->qfrc_applied, m->nv},
          {d->xfrc_applied, 6 * m->nbody},
          {d->mocap_pos, 3 * m->nmocap},
          {d->mocap_quat, 4 * m->nmocap},
          {d->userdata, m->nuserdata}};
}

}  // namespace

std::vector<double> Simulation::SaveState(const mjData* d) const {
  std::vector<double> state{d->time};
  for (const auto& [p, n] : StateArrays(model_, const_cast<mjData*>(d)))
    state.insert(state.end(), p, p + n);
  for (int w = 0; w < mjNWARNING; ++w) {
    state.push_back(d->warning[w].number);
    state.push_back(d->warning[w].lastinfo);
  }
  return state;
}

void Simulation::RestoreState(const std::vector<double>& state, mjData* d) const {
  std::size_t size = 1 + 2 * mjNWARNING;
  for (const auto& [p, n] : StateArrays(model_, d)) size += static_cast<std::size_t>(n);
  if (state.size() != size)
    throw ConfigError("simulation state: " + std::to_string(state.size()) +
                      " values, this model's state has " + std::to_string(size));
  const double* s = state.data();
  d->time = *s++;
  for (const auto& [p, n] : StateArrays(model_, d)) {
    mju_copy(p, s, n);
    s += n;
  }
  for (int w = 0; w < mjNWARNING; ++w) {
    d->warning[w].number = static_cast<int>(*s++);
    d->warning[w].lastinfo = static_cast<int>(*s++);
  }
}

std::span<double> Simulation::ControllerState(mjData* d) const {
  return {d->userdata + controller_adr_,
          static_cast<std::size_t>(config_.controller->state_size())};
}

Measurements Simulation::MeasureStep(std::int64_t k, mjData* d, const VesselState& vessel,
                                     const StepInputs* inputs) const {
  const PlantTruth truth = MruTruthWithPlant(d, vessel);
  std::span<double> sensor_state{d->userdata + sensor_adr_,
                                 static_cast<std::size_t>(sensors_->state_size())};
  Measurements meas = sensors_->Measure(k, truth, sensor_state);
  if (inputs && inputs->external_mru) ReplaceMruChannels(inputs->mru, &meas);
  return meas;
}

void Simulation::SampleController(mjData* d, const Measurements& meas,
                                  const StepInputs* inputs) const {
  const double dt = config_.timestep_s;
  const std::span<double> ctrl_state = ControllerState(d);
  mjtNum& command = d->userdata[command_adr_];
  Measurements reference = meas;
  // Stroke extension pays line out, and controllers track x_d = stroke0 + heave − heave0:
  // lowering the heave they see by the set-point raises the payload by it.
  if (inputs) reference.heave_m -= inputs->heave_setpoint_m;
  command = config_.controller->Command(reference, ctrl_state, controller_period_steps_ * dt);
  const bool locked = inputs && inputs->lock_cylinder;
  if (inputs && (!inputs->compensation_enabled || locked)) command = 0.0;
  // The controller's fail-safe output, where the plant has blocking valves.
  if (blocking_adr_ >= 0)
    d->userdata[blocking_adr_] =
        locked || config_.controller->BlockingValveClosed(ctrl_state) ? 1.0 : 0.0;
}

void Simulation::FillRecord(double t, bool sampled, mjData* d, const VesselTargetsOfStep& targets,
                            const Measurements& meas, StepRecord* record) const {
  const VesselState& vessel = targets.vessel;
  const std::span<double> ctrl_state = ControllerState(d);
  const HeaveSample tip = TipHeave(d, vessel);
  record->time_s = t;
  if (config_.crane) {
    for (int i = 0; i < kNumDof; ++i) {
      record->vessel_q[i] = targets.q[i];
      record->vessel_qd[i] = targets.qd[i];
      record->vessel_acceleration[i] = vessel.pose.acceleration[i];
    }
  } else {
    record->vessel_q[2] = targets.q[0];
    record->vessel_qd[2] = targets.qd[0];
    record->vessel_acceleration[2] = vessel.heave.a_m_per_s2;
  }
  record->heave = tip;
  record->payload_z_m = d->xpos[3 * payload_body_ + 2];
  mjtNum v6[6];
  mj_objectVelocity(model_, d, mjOBJ_BODY, payload_body_, v6, 0);
  for (int i = 0; i < 3; ++i) {
    record->payload_position_m[i] = d->xpos[3 * payload_body_ + i];
    record->payload_velocity_m_per_s[i] = v6[3 + i];
  }
  record->full_crane = config_.crane != nullptr;
  record->tip_deflection_m = config_.crane ? TipDeflection_m(d) : 0.0;
  const double tip0 = config_.crane ? tip_z0_m_ : x_h0_m_;
  record->tracking_target_m = config_.initial_stroke_m + tip.x_m - tip0;
  record->measured = meas;
  record->command = d->userdata[command_adr_];
  record->plugin_signals.resize(plugin_signal_specs().size());
  const BoundInstance& cyl = cylinder();
  cyl.impl->Signals(model_, d, cyl.State(d), record->plugin_signals);
  record->controller_diagnostics.resize(config_.controller->DiagnosticNames().size());
  config_.controller->Diagnostics(ctrl_state, record->controller_diagnostics);
  record->controller_events.clear();
  if (sampled) config_.controller->Events(ctrl_state, &record->controller_events);
}

void Simulation::ApplyForcesAndIntegrate(double t, mjData* d, const double* qacc,
                                         const StepInputs* inputs, StepRecord* record) const {
  const double dt = config_.timestep_s;
  for (const auto& p : plugins_) p.impl->Compute(model_, d, p.State(d));
  if (coupling_) {
    const CouplingReport rep = coupling_->Apply(model_, d, t, CouplingState(d),
                                                inputs ? inputs->extra_payout_m_per_s : 0.0);
    d->userdata[line_tension_adr_] = rep.tension_top_N;  // the load cell's truth next step
    if (record) record->line = rep;
  }
  const bool damping_raised = ApplyVesselTorqueImplicit(d, qacc);
  mj_step2(model_, d);
  if (damping_raised) RestoreDamping();
  for (const auto& p : plugins_) p.impl->Advance(model_, d, p.State(d), dt);
  if (coupling_) coupling_->AfterStep(model_, d, CouplingState(d));
}

void Simulation::Step(mjData* d, StepRecord* record, const StepInputs* inputs) const {
  const double dt = config_.timestep_s;
  const std::int64_t k = StepIndex(d);
  const double t = static_cast<double>(k) * dt;  // exact; d->time accumulates rounding
  VesselTargetsOfStep targets;
  if (inputs && inputs->external_vessel)
    ExternalVesselTargets(*inputs, targets.q, targets.qd, targets.qacc, &targets.vessel);
  else
    StepVesselTargets(k, d, targets.q, targets.qd, targets.qacc, &targets.vessel);
  vessel_->SetState(d, targets.q, targets.qd);
  mju_zero(d->qfrc_applied, model_->nv);
  if (inputs && inputs->rod_force_N != 0.0)
    d->qfrc_applied[model_->jnt_dofadr[cylinder_joint_]] = inputs->rod_force_N;
  mj_step1(model_, d);

  const Measurements meas = MeasureStep(k, d, targets.vessel, inputs);
  if (k == 0) config_.controller->Reset(meas, ControllerState(d));
  const bool sampled = k % controller_period_steps_ == 0;
  if (sampled) SampleController(d, meas, inputs);
  if (record) FillRecord(t, sampled, d, targets, meas, record);
  ApplyForcesAndIntegrate(t, d, targets.qacc, inputs, record);
  if (record)
    for (int w = 0; w < mjNWARNING; ++w) record->mujoco_warnings[w] = d->warning[w].number;
  CheckState(d, t + dt);
}

bool Simulation::ApplyVesselTorqueImplicit(mjData* d, const double* qacc) const {
  bool raised = false;
  for (const auto& p : plugins_) {
    const PluginInstance::ImplicitDamping s = p.impl->StiffDamping(model_, d, p.State(d));
    if (s.dof < 0 || !(s.D_N_s_per_m > 0.0)) continue;
    model_->dof_damping[s.dof] += s.D_N_s_per_m;
    raised = true;
  }
  if (!raised && !any_base_damping_) {
    vessel_->ApplyComputedTorque(model_, d, qacc);
    return false;
  }
  // MuJoCo's Euler integrates (M + h·D) a = f when any dof_damping is non-zero (mj_Euler,
  // MuJoCo 2.2.2). The prescribed vessel's torque must be solved with that matrix too, or the
  // vessel's in-step acceleration misses its target: factor M + h·D in place of M for the
  // solve, then put M's factor back (mj_step2 and mj_Euler use it).
  const int nv = model_->nv, nM = model_->nM;
  const double h = model_->opt.timestep;
  mjMARKSTACK;
  mjtNum* qM = mj_stackAlloc(d, nM);
  mjtNum* qLD = mj_stackAlloc(d, nM);
  mjtNum* qLDiagInv = mj_stackAlloc(d, nv);
  mjtNum* qLDiagSqrtInv = mj_stackAlloc(d, nv);
  mju_copy(qM, d->qM, nM);
  mju_copy(qLD, d->qLD, nM);
  mju_copy(qLDiagInv, d->qLDiagInv, nv);
  mju_copy(qLDiagSqrtInv, d->qLDiagSqrtInv, nv);
  for (int i = 0; i < nv; ++i) d->qM[model_->dof_Madr[i]] += h * model_->dof_damping[i];
  mj_factorM(model_, d);
  vessel_->ApplyComputedTorque(model_, d, qacc);
  mju_copy(d->qM, qM, nM);
  mju_copy(d->qLD, qLD, nM);
  mju_copy(d->qLDiagInv, qLDiagInv, nv);
  mju_copy(d->qLDiagSqrtInv, qLDiagSqrtInv, nv);
  mjFREESTACK;
  return raised;
}

void Simulation::RestoreDamping() const {
  mju_copy(model_->dof_damping, base_dof_damping_.data(), model_->nv);
}

void Simulation::CheckState(const mjData* d, double t_s) const {
  for (int w : {mjWARN_BADQPOS, mjWARN_BADQVEL, mjWARN_BADQACC})
    if (d->warning[w].number > 0) {
      const std::string text = LastMujocoWarning();
      throw DivergenceError(t_s, "MuJoCo reported a bad qpos/qvel/qacc and reset the state" +
                                     (text.empty() ? "" : " (" + OneLine(text) + ")"));
    }
  if (!AllFinite(d->qpos, model_->nq)) throw DivergenceError(t_s, "non-finite qpos");
  if (!AllFinite(d->qvel, model_->nv)) throw DivergenceError(t_s, "non-finite qvel");
  // Integrated state only: the caches follow from qpos and time (a bad one shows in qacc).
  const int integrated_end =
      coupling_ ? coupling_adr_ + coupling_->integrated_state_size() : coupling_adr_;
  if (!AllFinite(d->userdata, integrated_end) ||
      !AllFinite(d->userdata + plugins_adr_, model_->nuserdata - plugins_adr_))
    throw DivergenceError(t_s, "non-finite plugin, sensor or controller state");
  const BoundInstance& cyl = cylinder();
  for (const auto& [signal, name] : {std::pair{sig_P_i_, "P_i"}, std::pair{sig_P_o_, "P_o"}}) {
    const double p_Pa = cyl.impl->Signal(model_, d, cyl.State(d), signal);
    if (std::abs(p_Pa) > kPressureBound_Pa)
      throw DivergenceError(
          t_s, std::string(name) + " = " + FormatNumber(p_Pa) + " Pa is beyond 1e9 Pa");
  }
}

}  // namespace ahcsim

#include "cosim/payload_coupling.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "cosim/point_force.h"
#include "io/errors.h"

namespace ahcsim {

namespace {

int RequireId(const mjModel* m, mjtObj type, const std::string& name, const char* what) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw ConfigError(std::string("model: no ") + what + " named '" + name + "'");
  return id;
}

void SiteState(const mjModel* m, const mjData* d, int site, double pos[3], double vel[3]) {
  mjtNum v6[6];
  mj_objectVelocity(m, d, mjOBJ_SITE, site, v6, 0);  // [ω; v] in the world frame
  for (int i = 0; i < 3; ++i) {
    pos[i] = d->site_xpos[3 * site + i];
    vel[i] = v6[3 + i];
  }
}

// (line ends) => the rate at which the chord A → B lengthens, (v_B − v_A)·ê, ê = (B − A)/|B − A|.
double ChordRate_m_per_s(const LineEnds& e) {
  double d[3], rate = 0, length = 0;
  for (int i = 0; i < 3; ++i) {
    d[i] = e.b_pos_m[i] - e.a_pos_m[i];
    length += d[i] * d[i];
  }
  length = std::sqrt(length);
  if (!(length > 0.0)) return 0.0;
  for (int i = 0; i < 3; ++i) rate += (e.b_vel_m_per_s[i] - e.a_vel_m_per_s[i]) * d[i] / length;
  return rate;
}

}  // namespace

PayloadCoupling::PayloadCoupling(const mjModel* m, PayloadCouplingConfig config)
    : config_(std::move(config)), line_(config_.line), hydro_(config_.hydro) {
  rod_site_ = RequireId(m, mjOBJ_SITE, config_.rod_site, "line end site");
  lift_site_ = RequireId(m, mjOBJ_SITE, config_.lift_site, "payload lift site");
  payload_body_ = RequireId(m, mjOBJ_BODY, config_.payload_body, "payload body");
  rod_body_ = m->site_bodyid[rod_site_];
  const int jnt = m->body_jntadr[payload_body_];
  if (jnt < 0 || m->jnt_type[jnt] != mjJNT_FREE)
    throw ConfigError("model: payload body '" + config_.payload_body + "' needs a free joint");
  payload_qpos_ = m->jnt_qposadr[jnt];
  payload_dof_ = m->jnt_dofadr[jnt];
  if (config_.waves && config_.hydrodynamics) tracker_.emplace(*config_.waves);
}

PayloadCoupling::StaticHang PayloadCoupling::StaticHangBelowRod(const mjModel* m,
                                                                const mjData* d) const {
  // The payload hangs straight below the rod end: B = A − (L + ΔL) ẑ, with the static stretch
  // ΔL = T L / EA for the tension T = weight − buoyancy at that depth (two fixed-point passes).
  const double* a = d->site_xpos + 3 * rod_site_;
  const double lift_offset_z = m->site_pos[3 * lift_site_ + 2];  // lift point above the centre
  const double mass = m->body_mass[payload_body_];
  const double g = -m->opt.gravity[2];
  const double L = config_.line.unstretched_length_m;
  StaticHang h{a[2] - L - lift_offset_z, 0.0};
  for (int pass = 0; pass < 3; ++pass) {
    const double s = config_.hydrodynamics ? hydro_.SubmergedFraction(h.centre_z_m, 0.0) : 0.0;
    h.tension_N = std::max(
        0.0, (mass - config_.water_density_kg_per_m3 * config_.hydro.displaced_volume_m3 * s) * g);
    h.centre_z_m = a[2] - L * (1.0 + h.tension_N / config_.line.axial_stiffness_N) - lift_offset_z;
  }
  return h;
}

double PayloadCoupling::StaticTension_N(const mjModel* m, const mjData* d) const {
  return StaticHangBelowRod(m, d).tension_N;
}

void PayloadCoupling::Reset(const mjModel* m, mjData* d, std::span<double> state) const {
  const double* a = d->site_xpos + 3 * rod_site_;
  const double centre_z = StaticHangBelowRod(m, d).centre_z_m;
  double* q = d->qpos + payload_qpos_;
  q[0] = a[0];
  q[1] = a[1];
  q[2] = centre_z;
  q[3] = 1.0;
  q[4] = q[5] = q[6] = 0.0;
  for (int i = 0; i < 6; ++i) d->qvel[payload_dof_ + i] = 0.0;
  mj_kinematics(m, d);
  const double b[3] = {a[0], a[1], d->site_xpos[3 * lift_site_ + 2]};
  line_.Reset(a, b, state.first(line_.state_size()));
  for (int i = 0; i < kLagSlots + kKcSlots; ++i) state[line_.state_size() + i] = 0.0;
  for (double& c : Cache(state)) c = 0.0;  // no previous wave query
}

namespace {

// (site) => the vertical translational inertia a force at the site accelerates, 1/(J_z M⁻¹ J_zᵀ).
double SiteVerticalInertia_kg(const mjModel* m, mjData* d, int site) {
  std::vector<mjtNum> jacp(3 * m->nv), row(m->nv), minv_row(m->nv);
  mj_jacSite(m, d, jacp.data(), nullptr, site);
  for (int i = 0; i < m->nv; ++i) row[i] = jacp[2 * m->nv + i];
  mj_solveM(m, d, minv_row.data(), row.data(), 1);
  double inverse = 0;
  for (int i = 0; i < m->nv; ++i) inverse += row[i] * minv_row[i];
  return 1.0 / inverse;
}

// The winch's scheduled payout at t: payout_speed_m_per_s over [payout_start_s, payout_stop_s),
// ramped linearly over payout_ramp_s after the start and before the stop.
double ScheduledPayout_m_per_s(const PayloadCouplingConfig& c, double t) {
  if (t < c.payout_start_s || t >= c.payout_stop_s) return 0.0;
  const double ramp_s = c.payout_ramp_s;
  const double edge_s = std::min(t - c.payout_start_s, c.payout_stop_s - t);
  return c.payout_speed_m_per_s * (ramp_s > 0.0 ? std::clamp(edge_s / ramp_s, 0.0, 1.0) : 1.0);
}

// The line's part of the report (in air: the whole report).
CouplingReport LineReport(const LineStepResult& r, const LineEnds& ends, double axial_stiffness_N,
                          double payload_mass_kg, double g_z_m_per_s2) {
  CouplingReport rep;
  rep.tension_top_N = r.tension_top_N;
  rep.tension_bottom_N = r.tension_bottom_N;
  rep.max_tension_N = r.max_tension_N;
  rep.unstretched_length_m = r.unstretched_length_m;
  rep.slack = r.slack;
  rep.snap = r.snap;
  for (int i = 0; i < 3; ++i) rep.force_on_crane_N[i] = r.mean_force_on_a_N[i];
  rep.line_stiffness_N_per_m = axial_stiffness_N / r.unstretched_length_m;
  rep.stretch_rate_m_per_s = ChordRate_m_per_s(ends) - ends.payout_speed_m_per_s;
  rep.payload_mass_kg = payload_mass_kg;
  rep.static_submerged_weight_N = payload_mass_kg * -g_z_m_per_s2;
  return rep;
}

// The payload body's centre and world-frame linear velocity.
hydro::PayloadKinematics PayloadKinematicsOf(const mjModel* m, const mjData* d, int body) {
  hydro::PayloadKinematics k{};
  mjtNum v6[6];
  mj_objectVelocity(m, d, mjOBJ_BODY, body, v6, 0);
  for (int i = 0; i < 3; ++i) {
    k.centre_m[i] = d->xpos[3 * body + i];
    k.velocity_m_per_s[i] = v6[3 + i];
  }
  return k;
}

// Water at the centre of buoyancy of the wetted part, against the local surface (the centre of
// buoyancy has the centre's x, y); still water without a tracker.
hydro::WaterState WaterAtPayload(const hydro::PayloadHydro& hydro,
                                 const WaveKinematicsTracker* tracker, std::span<double> cache,
                                 double density_kg_per_m3, const double centre_m[3], double t) {
  hydro::WaterState water{};
  water.density_kg_per_m3 = density_kg_per_m3;
  double cob[3];
  if (!tracker) {
    hydro.CentreOfBuoyancy(centre_m, 0.0, cob);
    return water;
  }
  water.surface_z_m = tracker->Elevation_m(centre_m[0], centre_m[1], t, cache);
  hydro.CentreOfBuoyancy(centre_m, water.surface_z_m, cob);
  const WaveKinematics k = tracker->Kinematics(cob[2], cache);
  for (int i = 0; i < 3; ++i) {
    water.velocity_m_per_s[i] = k.velocity_m_per_s[i];
    water.acceleration_m_per_s2[i] = k.acceleration_m_per_s2[i];
  }
  return water;
}

// The water loads' part of the report; `lagged` the payload's lagged acceleration.
void AddWaterLoads(const hydro::HydroForces& h, bool in_mass_matrix, const double* lagged,
                   CouplingReport& rep) {
  rep.submerged_fraction = h.submerged_fraction;
  rep.slamming_N = h.slamming_N;
  rep.added_mass_z_kg = h.added_mass_kg[2];
  rep.drag_coefficient_z = h.drag_coefficient_z;
  rep.keulegan_carpenter_z = h.keulegan_carpenter_z;
  rep.hydrodynamic_z_N =
      h.force_N[2] - h.buoyancy_N - (in_mass_matrix ? h.added_mass_kg[2] * lagged[2] : 0.0);
  rep.static_submerged_weight_N -= h.buoyancy_N;
}

}  // namespace

std::string PayloadCoupling::TimestepProblem(const mjModel* m, mjData* d, double dt_s) const {
  constexpr double kMaxEndCouplingPhase = 1.0;  // half the explicit coupling's limit 2
  const struct {
    const char* end;
    double mass_kg;
  } ends[] = {{"the rod end", SiteVerticalInertia_kg(m, d, rod_site_)},
              {"the payload", m->body_mass[payload_body_]}};
  for (const auto& e : ends) {
    const double omega = line_.EndCouplingOmega_rad_per_s(e.mass_kg);
    if (omega * dt_s <= kMaxEndCouplingPhase) continue;
    return "its end segment on " + std::string(e.end) + " (" + FormatNumber(e.mass_kg) +
           " kg effective) has ω·dt = " + FormatNumber(omega * dt_s) + ", above " +
           FormatNumber(kMaxEndCouplingPhase) + " (valid: run.timestep_s in (0, " +
           FormatNumber(kMaxEndCouplingPhase / omega) + "] s, or a softer line.EA_N or fewer " +
           "line.segments)";
  }
  return {};
}

CouplingReport PayloadCoupling::Apply(const mjModel* m, mjData* d, double t,
                                      std::span<double> state, double extra_payout_m_per_s) const {
  LineEnds ends{};
  SiteState(m, d, rod_site_, ends.a_pos_m, ends.a_vel_m_per_s);
  SiteState(m, d, lift_site_, ends.b_pos_m, ends.b_vel_m_per_s);
  ends.payout_speed_m_per_s = ScheduledPayout_m_per_s(config_, t) + extra_payout_m_per_s;
  const LineStepResult r = line_.Advance(ends, m->opt.timestep, state.first(line_.state_size()));
  if (r.non_finite) throw ConfigError("hoist line: non-finite state");
  // The step-mean force: the impulse the line passed over the step, applied at each end
  // (ApplyPointForce: mj_applyFT's bits over the body's DOF chain only).
  ApplyPointForce(m, d, r.mean_force_on_a_N, ends.a_pos_m, rod_body_, d->qfrc_applied);
  ApplyPointForce(m, d, r.mean_force_on_b_N, ends.b_pos_m, payload_body_, d->qfrc_applied);
  CouplingReport rep = LineReport(r, ends, config_.line.axial_stiffness_N,
                                  m->body_mass[payload_body_], m->opt.gravity[2]);
  if (!config_.hydrodynamics) return rep;

  const hydro::PayloadKinematics body = PayloadKinematicsOf(m, d, payload_body_);
  const hydro::WaterState water = WaterAtPayload(hydro_, tracker_ ? &*tracker_ : nullptr,
                                                 tracker_ ? Cache(state) : std::span<double>{},
                                                 config_.water_density_kg_per_m3, body.centre_m, t);
  const double* lagged = state.data() + line_.state_size();
  const bool in_mass_matrix =
      config_.hydro.added_mass_coupling == hydro::AddedMassCoupling::kCallerAddsMass;
  // KC's velocity amplitude: u_a = √(2·mean u_r²) over a window of the sea's period.
  double heave_velocity_amplitude_m_per_s = 0.0;
  if (config_.hydro.drag_model == hydro::DragModel::kKeuleganCarpenter) {
    double& mean_square = state[static_cast<std::size_t>(line_.state_size() + kLagSlots)];
    mean_square = hydro::UpdateMeanSquareVelocity(
        mean_square, body.velocity_m_per_s[2] - water.velocity_m_per_s[2], m->opt.timestep,
        config_.hydro.kc_period_s);
    heave_velocity_amplitude_m_per_s = std::sqrt(2.0 * mean_square);
  }
  const hydro::HydroForces h = in_mass_matrix
                                   ? hydro_.Compute(body, water, heave_velocity_amplitude_m_per_s)
                                   : hydro_.ComputeWithLaggedAcceleration(
                                         body, water, lagged, heave_velocity_amplitude_m_per_s);
  ApplyPointForce(m, d, h.force_N, h.centre_of_buoyancy_m, payload_body_, d->qfrc_applied);
  if (in_mass_matrix) AddAddedMassToMassMatrix(m, d, h.added_mass_kg);
  AddWaterLoads(h, in_mass_matrix, lagged, rep);
  return rep;
}

void PayloadCoupling::AddAddedMassToMassMatrix(const mjModel* m, mjData* d,
                                               const double added_mass_kg[3]) const {
  // What dof_armature on the free joint's DOFs 0..2 would do in mj_crb (MuJoCo 2.2.2: those are
  // the body origin's world-frame translations), for this step's submergence: the mass matrix of
  // mj_step1 gains m_a,i on its diagonal and is refactored before mj_step2 solves with it.
  // Gravity (qfrc_bias, from body_mass) does not see the added mass.
  bool changed = false;
  for (int i = 0; i < 3; ++i) {
    if (!(added_mass_kg[i] > 0.0)) continue;
    d->qM[m->dof_Madr[payload_dof_ + i]] += added_mass_kg[i];
    changed = true;
  }
  if (changed) mj_factorM(m, d);
}

void PayloadCoupling::AfterStep(const mjModel*, const mjData* d, std::span<double> state) const {
  // Free-joint dofs 0..2 are the linear acceleration of the body origin in the world frame: the
  // lagged coupling's −m_a·a, and with the mass-matrix coupling only the reported force.
  for (int i = 0; i < kLagSlots; ++i) state[line_.state_size() + i] = d->qacc[payload_dof_ + i];
}

}  // namespace ahcsim

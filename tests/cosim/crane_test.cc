// The full crane co-simulation: the six prescribed vessel joints follow the RAO motion, the
// payload hangs on the line, and runs are deterministic.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "app/build.h"

namespace {

std::unique_ptr<ahcsim::Simulation> CraneSim(const ahcsim::PluginRegistry& registry,
                                             const std::vector<std::string>& sets) {
  const auto sc = ahcsim::LoadScenarioFile("scenarios/crane_sine.toml", sets);
  return std::make_unique<ahcsim::Simulation>(registry, ahcsim::BuildSimulationConfig(sc));
}

// Beam seas, ITTC sea state 4 on the generic vessel: all six DOFs move.
const std::vector<std::string> kBeamSea = {"vessel.rao_file=../models/rao/generic_100m_cv.csv",
                                           "sea.type=ittc", "sea.heading_deg=90", "seed=1"};

TEST(Crane, VesselFollowsThePrescribedMotionAfterEachStep) {
  // Tolerance: 1 mm and 0.01° (issue 4). The step integrates the computed-torque acceleration,
  // so after mj_step2 the joints sit at x + dt·v(t+dt) while the prescription is x(t+dt): the
  // difference is O(dt²·a) ≈ 1e-6 m here, far inside the tolerance; and the acceleration the
  // integrator applied, (v(t+dt) − v(t))/dt, must equal the target up to round-off, with the
  // line and the compensator loading the vessel. MuJoCo's Euler integrates the crane's servo
  // and stiff-element damping implicitly, (M + h·D) a = f, so this is not d->qacc (M⁻¹ f).
  const auto registry = ahcsim::MakeDefaultRegistry();
  const auto sim = CraneSim(registry, kBeamSea);
  const auto& crane = *sim->config().crane;
  mjData* d = sim->MakeData();
  const mjModel* m = sim->model();
  const double dt = sim->timestep_s();
  double worst_m = 0, worst_deg = 0, worst_acc = 0;
  for (int k = 0; k < 5000; ++k) {
    sim->Step(d, nullptr);
    const ahcsim::VesselPose next = crane.vessel_motion->At((k + 1) * dt);
    const ahcsim::VesselPose now = crane.vessel_motion->At(k * dt);
    for (int j = 0; j < 6; ++j) {
      const int jid = mj_name2id(m, mjOBJ_JOINT, crane.vessel_joints[j].c_str());
      const double q = d->qpos[m->jnt_qposadr[jid]];
      const double target = j < 3 ? next.position_m[j] : next.euler_rad[j - 3];
      const double acc_target = (next.velocity[j] - now.velocity[j]) / dt;
      const double acc_applied = (d->qvel[m->jnt_dofadr[jid]] - now.velocity[j]) / dt;
      worst_acc = std::max(worst_acc, std::abs(acc_applied - acc_target));
      if (j < 3)
        worst_m = std::max(worst_m, std::abs(q - target));
      else
        worst_deg = std::max(worst_deg, std::abs(q - target) * 180.0 / M_PI);
    }
  }
  EXPECT_LT(worst_m, 1e-3);
  EXPECT_LT(worst_deg, 0.01);
  EXPECT_LT(worst_acc, 1e-6);
  std::printf("vessel: worst position %.2e m, attitude %.2e deg, qacc %.2e\n", worst_m, worst_deg,
              worst_acc);
  mj_deleteData(d);
}

TEST(Crane, PayloadHangsOnTheLineAndRunsAreDeterministic) {
  const auto registry = ahcsim::MakeDefaultRegistry();
  const auto sim = CraneSim(registry, kBeamSea);
  mjData* a = sim->MakeData();
  mjData* b = sim->MakeData();
  ahcsim::StepRecord r;
  for (int k = 0; k < 3000; ++k) {
    sim->Step(a, &r);
    sim->Step(b, nullptr);
  }
  const mjModel* m = sim->model();
  EXPECT_EQ(std::memcmp(a->qpos, b->qpos, sizeof(mjtNum) * m->nq), 0);
  EXPECT_EQ(std::memcmp(a->userdata, b->userdata, sizeof(mjtNum) * m->nuserdata), 0);
  // The line carries the submerged weight (50 t − 1025·6.4 kg) within 20% while the payload
  // is held nearly still; it is taut and the payload is fully submerged.
  const double submerged_weight_N = (50000.0 - 1025.0 * 6.4) * 9.81;
  EXPECT_NEAR(r.line.tension_bottom_N, submerged_weight_N, 0.2 * submerged_weight_N);
  EXPECT_FALSE(r.line.slack);
  EXPECT_DOUBLE_EQ(r.line.submerged_fraction, 1.0);
  mj_deleteData(a);
  mj_deleteData(b);
}

}  // namespace

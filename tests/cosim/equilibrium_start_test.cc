// The full crane's equilibrium start (docs/crane.md "Equilibrium start"): at t = 0 the rod end, the
// line and the payload are at rest in the world, and the cylinder's pressures hold the rod against
// the line's static load, so nothing lurches in the first steps.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "app/build.h"

namespace {

constexpr double kG = 9.81;
constexpr double kPayloadKg = 50000.0, kDisplacedM3 = 6.4, kWaterKgPerM3 = 1025.0;
constexpr double kGasAreaM2 = 0.05;  // models/crane_vessel.xml

std::unique_ptr<ahcsim::Simulation> CraneSine(const ahcsim::PluginRegistry& registry,
                                              std::vector<std::string> sets) {
  sets.push_back("crane.structure=rigid");
  const auto sc = ahcsim::LoadScenarioFile("scenarios/crane_sine.toml", sets);
  return std::make_unique<ahcsim::Simulation>(registry, ahcsim::BuildSimulationConfig(sc));
}

double SiteVerticalSpeed_m_per_s(const mjModel* m, mjData* d, const char* site) {
  mjtNum v6[6];
  mj_objectVelocity(m, d, mjOBJ_SITE, mj_name2id(m, mjOBJ_SITE, site), v6, 0);
  return v6[5];
}

TEST(EquilibriumStart, RodEndLineAndPayloadStartAtRestInTheWorld) {
  // crane_sine heaves the vessel by 3 sin(2πt/10) m, so the tip moves at 2π·3/10 = 1.885 m/s at
  // t = 0. (S1): the stroke starts at that speed (the joint axis points down) and the rod end
  // is still. 1e-9 m/s: round-off of the Jacobian product. The stroke rate against the closed
  // form within 0.1 %: the heave-only RAO file's interpolation (measured 0.014 %).
  const auto registry = ahcsim::MakeDefaultRegistry();
  const auto sim = CraneSine(registry, {});
  const mjModel* m = sim->model();
  mjData* d = sim->MakeData();
  EXPECT_NEAR(SiteVerticalSpeed_m_per_s(m, d, "rod_end"), 0.0, 1e-9);
  const int payload = mj_name2id(m, mjOBJ_BODY, "payload");
  mjtNum v6[6];
  mj_objectVelocity(m, d, mjOBJ_BODY, payload, v6, 0);
  EXPECT_NEAR(v6[5], 0.0, 1e-12);
  const int dof = m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, "compensator")];
  EXPECT_NEAR(d->qvel[dof], 2.0 * M_PI * 3.0 / 10.0, 1e-3 * 1.885);
  mj_deleteData(d);
}

TEST(EquilibriumStart, PressuresHoldTheRodAgainstTheLineAndTheGas) {
  // (S2) in closed form, friction off and the gas precharge lowered to 8 MPa so that the
  // hydraulics carry a share: A_i·P_i − A_o·P_o = −(m_rod·g + T − p0·A_g) (positive extends:
  // the cylinder pulls the rod up), T = (M − ρ_w·V)·g the payload's submerged weight (the gas
  // at mid-stroke exerts p0·A_g exactly). 0.1 %: the
  // vessel's heave acceleration and velocity terms are not in the balance (heave only: no
  // Coriolis; measured < 1e-6).
  const auto registry = ahcsim::MakeDefaultRegistry();
  const auto sim = CraneSine(registry, {"plant.friction_enabled=0", "plant.gas_precharge_Pa=8e6"});
  const mjModel* m = sim->model();
  mjData* d = sim->MakeData();
  ahcsim::StepRecord r;
  sim->Step(d, &r);  // the record holds the state at t = 0
  const double rod_kg = m->body_mass[mj_name2id(m, mjOBJ_BODY, "compensator_rod")];
  const double tension_N = (kPayloadKg - kWaterKgPerM3 * kDisplacedM3) * kG;
  const double expected_N = -(rod_kg * kG + tension_N - 8e6 * kGasAreaM2);
  const double hydraulic_N = r.plugin_signals[sim->signal_index("F_hydraulic_N")];
  EXPECT_NEAR(hydraulic_N, expected_N, 1e-3 * std::abs(expected_N));
  EXPECT_GT(-expected_N, 40e3);  // the case tests a real load share (45.8 kN)
  mj_deleteData(d);
}

struct FirstSteps {
  double worst_rod_end_speed_m_per_s = 0, worst_tension_change = 0;
};

// (crane_sine with `sets`) => the largest rod-end speed in the world and line-tension change
// (fraction of the static tension) over the first 50 ms.
FirstSteps FirstFiftyMilliseconds(const std::vector<std::string>& sets) {
  const auto registry = ahcsim::MakeDefaultRegistry();
  const auto sc = ahcsim::LoadScenarioFile("scenarios/crane_sine.toml", sets);
  const auto sim =
      std::make_unique<ahcsim::Simulation>(registry, ahcsim::BuildSimulationConfig(sc));
  const mjModel* m = sim->model();
  mjData* d = sim->MakeData();
  ahcsim::StepRecord r;
  const double tension0_N = (kPayloadKg - kWaterKgPerM3 * kDisplacedM3) * kG;
  FirstSteps f;
  for (int k = 0; k < 50; ++k) {
    sim->Step(d, &r);
    f.worst_rod_end_speed_m_per_s = std::max(f.worst_rod_end_speed_m_per_s,
                                             std::abs(SiteVerticalSpeed_m_per_s(m, d, "rod_end")));
    f.worst_tension_change =
        std::max(f.worst_tension_change, std::abs(r.line.tension_top_N - tension0_N) / tension0_N);
  }
  mj_deleteData(d);
  std::printf("first 50 ms: rod end %.2e m/s, tension %.3f %% off static\n",
              f.worst_rod_end_speed_m_per_s, 100.0 * f.worst_tension_change);
  return f;
}

TEST(EquilibriumStart, NothingLurchesInTheFirstStepsUnderDobAncc) {
  // Before the equilibrium start the rod end moved with the vessel at 1.885 m/s against the
  // payload at rest, and the 2 t rod accelerated at 50–90 m/s² (the line tension 483 → 549 kN
  // in 10 ms, docs/dob-ancc.md §11). Now, over the first 50 ms, the rod end stays near rest and
  // the line near its static tension. What remains is DOB-ANCC's first spool command meeting
  // pressures set for force balance, not for flow balance (docs/crane.md "Equilibrium start"):
  // on the shipped flexible crane 9.0 mm/s and 0.6 % (bands 15 mm/s, 1 %); on the rigid crane,
  // whose stiffer tip lets the oil-column mode ring at once, 0.17 m/s and 5.5 % (bands 0.25 m/s,
  // 8 %: still under a seventh of the old 1.885 m/s).
  const FirstSteps flexible = FirstFiftyMilliseconds({});
  EXPECT_LT(flexible.worst_rod_end_speed_m_per_s, 15e-3);
  EXPECT_LT(flexible.worst_tension_change, 0.01);
  const FirstSteps rigid = FirstFiftyMilliseconds({"crane.structure=rigid"});
  EXPECT_LT(rigid.worst_rod_end_speed_m_per_s, 0.25);
  EXPECT_LT(rigid.worst_tension_change, 0.08);
}

TEST(EquilibriumStart, ALoadPastTheCylindersRangeIsHeldAsFarAsItCanBe) {
  // Without the gas (precharge 0) the hydraulics would have to carry the rod and the submerged
  // payload, 446 kN, past the force range the cylinder can pull up with, A_o·(P_s − P_t) =
  // 117.6 kN: the start then holds what it can, the rod chamber at supply and the piston
  // chamber at tank (to round-off), and the rest accelerates the rod as it did before.
  const auto registry = ahcsim::MakeDefaultRegistry();
  const auto sim = CraneSine(registry, {"plant.gas_precharge_Pa=0"});
  mjData* d = sim->MakeData();
  ahcsim::StepRecord r;
  sim->Step(d, &r);
  const double P_s = 21e6, P_t = 0.0;  // the crane model's supply and tank pressures
  EXPECT_NEAR(r.plugin_signals[sim->signal_index("P_o_Pa")], P_s, 1.0);
  EXPECT_NEAR(r.plugin_signals[sim->signal_index("P_i_Pa")], P_t, 1.0);
  mj_deleteData(d);
}

}  // namespace

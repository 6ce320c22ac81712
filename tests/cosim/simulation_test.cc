// Co-simulation state and determinism: all integrated state lives in mjData, so mj_copyData
// continues bit-identically, and simulations in two threads do not interfere.
#include "cosim/simulation.h"

#include <gtest/gtest.h>

#include <cstring>
#include <thread>

#include "app/build.h"

namespace {

std::unique_ptr<ahcsim::Simulation> MakeSim(const ahcsim::PluginRegistry& registry,
                                            const std::vector<std::string>& sets = {}) {
  const auto sc = ahcsim::LoadScenarioFile("scenarios/bench_spool_sine.toml", sets);
  return std::make_unique<ahcsim::Simulation>(registry, ahcsim::BuildSimulationConfig(sc));
}

// The bytes of the integrated state: qpos, qvel, userdata.
std::vector<double> StateOf(const mjModel* m, const mjData* d) {
  std::vector<double> s(d->qpos, d->qpos + m->nq);
  s.insert(s.end(), d->qvel, d->qvel + m->nv);
  s.insert(s.end(), d->userdata, d->userdata + m->nuserdata);
  return s;
}

bool BitIdentical(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

std::vector<double> RunSteps(const ahcsim::Simulation& sim, mjData* d, int n) {
  for (int k = 0; k < n; ++k) sim.Step(d, nullptr);
  return StateOf(sim.model(), d);
}

// A run of `warmup` steps copied with mj_copyData, then original and copy stepped `steps` more:
// the original's state at the end, and whether the copy's is bit-identical to it.
struct CopiedRun {
  std::vector<double> original;
  bool bit_identical = false;
};

CopiedRun RunOriginalAndCopy(const ahcsim::Simulation& sim, int warmup, int steps) {
  mjData* original = sim.MakeData();
  RunSteps(sim, original, warmup);
  mjData* copy = mj_makeData(sim.model());
  mj_copyData(copy, sim.model(), original);
  CopiedRun run;
  run.original = RunSteps(sim, original, steps);
  run.bit_identical = BitIdentical(run.original, RunSteps(sim, copy, steps));
  mj_deleteData(copy);
  mj_deleteData(original);
  return run;
}

TEST(SimulationState, PluginStateSurvivesCopyData) {
  const auto registry = ahcsim::MakeDefaultRegistry();
  // Spool dynamics and every element on, so spool state and all flows are exercised.
  const auto sim = MakeSim(registry, {"plant.spool_dynamics=second_order", "plant.gas_enabled=1",
                                      "plant.payload_weight=true"});
  const CopiedRun run = RunOriginalAndCopy(*sim, 1500, 2000);
  EXPECT_TRUE(run.bit_identical);
  // And the state really moved (the check can fail).
  EXPECT_NE(run.original[sim->model()->nq], 0.0);
}

// The motion caches in userdata (vessel phasors, payload wave phasors, the 1-DOF irregular
// heave's phasors) are copied with the rest: a copy taken between two resyncs continues
// bit-identically, across the next resyncs (every 1000 steps).
TEST(SimulationState, SeaStateCachesSurviveCopyData) {
  const auto registry = ahcsim::MakeDefaultRegistry();
  for (const char* scenario :
       {"scenarios/crane_sea_state4.toml", "scenarios/paper_random_dob_ancc.toml"}) {
    const auto sc = ahcsim::LoadScenarioFile(scenario, {});
    const ahcsim::Simulation sim(registry, ahcsim::BuildSimulationConfig(sc));
    EXPECT_TRUE(RunOriginalAndCopy(sim, 1500, 2000).bit_identical) << scenario;
  }
}

TEST(SimulationState, ResetRestoresTheInitialState) {
  const auto registry = ahcsim::MakeDefaultRegistry();
  const auto sim = MakeSim(registry);
  mjData* d = sim->MakeData();
  const auto initial = StateOf(sim->model(), d);
  RunSteps(*sim, d, 500);
  EXPECT_FALSE(BitIdentical(initial, StateOf(sim->model(), d)));
  sim->Reset(d);
  EXPECT_TRUE(BitIdentical(initial, StateOf(sim->model(), d)));
  mj_deleteData(d);
}

TEST(SimulationState, TwoThreadsDoNotInterfere) {
  const auto registry = ahcsim::MakeDefaultRegistry();
  // Serial reference of two different configurations.
  const auto sim_a = MakeSim(registry);
  const auto sim_b = MakeSim(registry, {"plant.beta_Pa=7e8", "controller.open_loop.amplitude=0.2"});
  mjData* da = sim_a->MakeData();
  mjData* db = sim_b->MakeData();
  const auto ref_a = RunSteps(*sim_a, da, 5000);
  const auto ref_b = RunSteps(*sim_b, db, 5000);
  sim_a->Reset(da);
  sim_b->Reset(db);
  std::vector<double> par_a, par_b;
  std::thread ta([&] { par_a = RunSteps(*sim_a, da, 5000); });
  std::thread tb([&] { par_b = RunSteps(*sim_b, db, 5000); });
  ta.join();
  tb.join();
  EXPECT_TRUE(BitIdentical(ref_a, par_a));
  EXPECT_TRUE(BitIdentical(ref_b, par_b));
  EXPECT_FALSE(BitIdentical(par_a, par_b));
  mj_deleteData(da);
  mj_deleteData(db);
}

TEST(SimulationState, DivergenceIsReportedNotContinued) {
  const auto registry = ahcsim::MakeDefaultRegistry();
  // The valve wide open on a huge flow gain, tiny dead volumes and no relief or makeup valves:
  // the step passes the load-time check at mid-stroke, but the piston is driven to the end of
  // its stroke, where the oil spring stiffens without bound and the pressures run away.
  const auto sim = MakeSim(
      registry, {"controller.open_loop.amplitude=1", "plant.k_v=1", "plant.V_o_dead_m3=1e-7",
                 "plant.V_i_dead_m3=1e-7", "plant.relief_enabled=0", "plant.anticav_enabled=0"});
  mjData* d = sim->MakeData();
  EXPECT_THROW(RunSteps(*sim, d, 1000), ahcsim::DivergenceError);
  mj_deleteData(d);
}

}  // namespace

// The hoist line's explicit end coupling is checked at load against the inertia it acts on
// (docs/hydraulics.md "Stiff elements"): the rod end's effective vertical inertia is the 2 t
// rod's, not the 52 t it carries, so a stiff enough line is refused with the end named.
#include <gtest/gtest.h>

#include <string>

#include "app/build.h"
#include "cosim/simulation.h"

namespace {

std::string LoadProblem(const std::vector<std::string>& sets) {
  const auto registry = ahcsim::MakeDefaultRegistry();
  const auto sc = ahcsim::LoadScenarioFile("scenarios/crane_sea_state4.toml", sets);
  try {
    ahcsim::Simulation sim(registry, ahcsim::BuildSimulationConfig(sc));
  } catch (const ahcsim::ConfigError& e) {
    return e.what();
  }
  return {};
}

TEST(LineCouplingCheck, TheDefaultLineIsAccepted) {
  // Massless 3e8 N line at its 10 m minimum length on the 2000 kg rod end: ω·dt = 0.12.
  EXPECT_EQ(LoadProblem({}), "");
}

TEST(LineCouplingCheck, AStiffLineOnTheLightRodEndIsRefusedNamingTheEnd) {
  // EA = 1e10 N: √(1e9/2000)·1e-3 = 0.71 — accepted; 1e11 N: 2.24 — refused (the same line on
  // the 50 t payload alone would be 0.45).
  EXPECT_EQ(LoadProblem({"line.EA_N=1e10"}), "");
  const std::string what = LoadProblem({"line.EA_N=1e11"});
  EXPECT_NE(what.find("too coarse for the hoist line: its end segment on the rod end ("),
            std::string::npos)
      << what;
  EXPECT_NE(what.find("kg effective) has ω·dt = 2.2"), std::string::npos) << what;
  EXPECT_NE(what.find("(valid: run.timestep_s in (0, 0.000447"), std::string::npos) << what;
}

}  // namespace

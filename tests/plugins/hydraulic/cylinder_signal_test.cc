// PluginInstance::Signal (one signal, the sensor truth's path) equals Signals (all of them, the
// record's path) for every signal of the cylinder, in a state with flows and forces.
#include <gtest/gtest.h>

#include <array>

#include "app/build.h"
#include "cosim/simulation.h"

namespace ahcsim {
namespace {

TEST(CylinderSignal, EachSignalEqualsTheFullEvaluation) {
  const PluginRegistry registry = MakeDefaultRegistry();
  const Simulation sim(
      registry, BuildSimulationConfig(LoadScenarioFile("scenarios/paper_sine_dob_ancc.toml", {})));
  mjData* d = sim.MakeData();
  for (int k = 0; k < 1500; ++k) sim.Step(d, nullptr);
  const BoundInstance& cyl = sim.cylinder();
  std::array<double, kMaxPluginSignals> all{};
  cyl.impl->Signals(sim.model(), d, cyl.State(d), all);
  const int n = static_cast<int>(sim.plugin_signal_specs().size());
  for (int i = 0; i < n; ++i)
    EXPECT_EQ(cyl.impl->Signal(sim.model(), d, cyl.State(d), i), all[static_cast<std::size_t>(i)])
        << sim.plugin_signal_specs()[static_cast<std::size_t>(i)].name;
  EXPECT_NE(all[static_cast<std::size_t>(sim.signal_index("v_p_m_per_s"))], 0.0);  // it moves
  mj_deleteData(d);
}

}  // namespace
}  // namespace ahcsim

// Plant faults in the hydraulic.cylinder plugin (faults.valve_stuck, faults.supply_loss) and its
// blocking-valve input, through the co-simulation on the open-loop benchmark (spool sine, calm
// sea), read back from the plugin's published signals.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "app/build.h"
#include "cosim/simulation.h"

namespace ahcsim {
namespace {

struct Trace {
  std::vector<double> t, x_v, x_v_cmd, P_s, Q_i, Q_o, blocking;
};

Trace RunBench(const std::vector<std::string>& sets, double t_end,
               std::shared_ptr<const Controller> controller = nullptr) {
  const PluginRegistry registry = MakeDefaultRegistry();
  SimulationConfig config =
      BuildSimulationConfig(LoadScenarioFile("scenarios/bench_spool_sine.toml", sets));
  if (controller) config.controller = std::move(controller);
  const Simulation sim(registry, config);
  mjData* d = sim.MakeData();
  StepRecord rec;
  Trace tr;
  const int x_v = sim.signal_index("x_v"), cmd = sim.signal_index("x_v_cmd"),
            P_s = sim.signal_index("P_s_Pa"), Q_i = sim.signal_index("Q_i_m3_per_s"),
            Q_o = sim.signal_index("Q_o_m3_per_s"), blocking = sim.signal_index("blocking_valve");
  const auto n = static_cast<int>(std::lround(t_end / sim.timestep_s()));
  for (int k = 0; k <= n; ++k) {
    sim.Step(d, &rec);
    const auto& s = rec.plugin_signals;
    tr.t.push_back(rec.time_s);
    tr.x_v.push_back(s[x_v]);
    tr.x_v_cmd.push_back(s[cmd]);
    tr.P_s.push_back(s[P_s]);
    tr.Q_i.push_back(s[Q_i]);
    tr.Q_o.push_back(s[Q_o]);
    tr.blocking.push_back(s[blocking]);
  }
  mj_deleteData(d);
  return tr;
}

TEST(PlantFaults, AStuckSpoolHoldsItsPositionWhateverTheCommand) {
  for (const char* spool : {"none", "second_order"}) {
    const Trace tr = RunBench(
        {"faults.valve_stuck.start_s=1.5", std::string("plant.spool_dynamics=") + spool}, 3.0);
    const std::size_t k_fault = 1500;
    const double stuck = tr.x_v[k_fault];
    EXPECT_GT(std::abs(stuck), 0.05) << spool;  // x_v = 0.1 sin(2π·0.25·1.5) = 0.071
    for (std::size_t k = k_fault; k < tr.t.size(); ++k) EXPECT_EQ(tr.x_v[k], stuck) << spool << k;
    // The command moved on (to 0.1 sin(2π·0.25·3) = −0.1), and before the fault the spool
    // followed it.
    EXPECT_LT(tr.x_v_cmd.back(), -0.09) << spool;
    EXPECT_NE(tr.x_v[k_fault - 100], tr.x_v[k_fault - 200]) << spool;
  }
}

TEST(PlantFaults, SupplyPressureFallsLinearlyToTankOverTheRamp) {
  const Trace tr = RunBench({"faults.supply_loss.start_s=1", "faults.supply_loss.ramp_s=2"}, 4.0);
  for (std::size_t k = 0; k < tr.t.size(); ++k) {
    const double t = tr.t[k];
    const double expected = t < 1.0 ? 21e6 : t < 3.0 ? 21e6 * (1.0 - (t - 1.0) / 2.0) : 0.0;
    // Tolerance: t = k·dt in doubles and the ramp evaluated from d->time (accumulated sum).
    EXPECT_NEAR(tr.P_s[k], expected, 21e6 * 1e-9) << t;
  }
}

// Commands a constant opening and closes the blocking valves from t = 1 s.
class CloseAtOneSecond final : public Controller {
 public:
  std::string name() const override { return "close_at_1s"; }
  int state_size() const override { return 1; }
  void Reset(const Measurements&, std::span<double> s) const override { s[0] = 0.0; }
  double Command(const Measurements& y, std::span<double> s, double) const override {
    s[0] = y.time_s >= 1.0 ? 1.0 : 0.0;
    return 0.1;
  }
  bool BlockingValveClosed(std::span<const double> s) const override { return s[0] != 0.0; }
};

TEST(PlantFaults, ClosedBlockingValvesStopTheFlowButNotTheSpool) {
  const Trace tr = RunBench({}, 2.0, std::make_shared<CloseAtOneSecond>());
  for (std::size_t k = 0; k < tr.t.size(); ++k) {
    const bool closed = tr.t[k] >= 1.0;
    EXPECT_EQ(tr.blocking[k], closed ? 1.0 : 0.0) << tr.t[k];
    EXPECT_EQ(tr.x_v[k], 0.1) << tr.t[k];  // ideal spool: it still follows the command
    if (closed) {
      EXPECT_EQ(tr.Q_i[k], 0.0) << tr.t[k];
      EXPECT_EQ(tr.Q_o[k], 0.0) << tr.t[k];
    } else if (tr.t[k] > 0.01) {
      EXPECT_GT(tr.Q_i[k], 0.0) << tr.t[k];
    }
  }
}

}  // namespace
}  // namespace ahcsim

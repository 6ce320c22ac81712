// Run events from step records (src/metrics/metrics.h): pressure bounds, MuJoCo warnings and
// end-stop impacts are logged once per onset with their simulation time.
#include <gtest/gtest.h>

#include <set>

#include "app/build.h"
#include "metrics/metrics.h"

namespace {

using ahcsim::StepRecord;

class RunEvents : public ::testing::Test {
 protected:
  RunEvents()
      : registry_(ahcsim::MakeDefaultRegistry()),
        sim_(registry_, ahcsim::BuildSimulationConfig(
                            ahcsim::LoadScenarioFile("scenarios/bench_spool_sine.toml", {}))),
        metrics_(sim_, 0.0, 1.0, 84e6) {}

  // A quiet record at t: mid-stroke, at rest, pressures at 5 MPa.
  StepRecord Quiet(double t_s) const {
    StepRecord r;
    r.time_s = t_s;
    r.plugin_signals.assign(sim_.plugin_signal_specs().size(), 0.0);
    r.plugin_signals[sim_.signal_index("P_i_Pa")] = 5e6;
    r.plugin_signals[sim_.signal_index("P_o_Pa")] = 5e6;
    return r;
  }
  std::vector<ahcsim::Event> OfType(const std::string& type) const {
    std::vector<ahcsim::Event> out;
    for (const auto& e : metrics_.events())
      if (e.type == type) out.push_back(e);
    return out;
  }

  ahcsim::PluginRegistry registry_;
  ahcsim::Simulation sim_;
  ahcsim::MetricsAccumulator metrics_;
};

TEST_F(RunEvents, PressureBelowVacuumOrAboveBurstIsOneEventPerExcursion) {
  metrics_.Add(Quiet(0.0));
  StepRecord r = Quiet(0.1);
  r.plugin_signals[sim_.signal_index("P_o_Pa")] = -2e5;  // absolute: oil in tension
  metrics_.Add(r);
  r.time_s = 0.2;  // still below: the same excursion
  metrics_.Add(r);
  metrics_.Add(Quiet(0.3));
  r = Quiet(0.4);
  r.plugin_signals[sim_.signal_index("P_i_Pa")] = 9e7;  // above the 84 MPa burst bound
  metrics_.Add(r);
  const auto events = OfType("pressure_bound");
  ASSERT_EQ(events.size(), 2u);
  EXPECT_DOUBLE_EQ(events[0].time_s, 0.1);
  EXPECT_NE(events[0].detail.find("P_o = -200000 Pa, below 0 Pa absolute"), std::string::npos)
      << events[0].detail;
  EXPECT_DOUBLE_EQ(events[1].time_s, 0.4);
  EXPECT_NE(events[1].detail.find("P_i = 9e7 Pa, above the burst bound 8.4e7 Pa"),
            std::string::npos)
      << events[1].detail;
  EXPECT_EQ(metrics_.event_count("pressure_bound"), 2);
}

TEST_F(RunEvents, MujocoWarningCounterRiseIsAnEventOncePerOnset) {
  StepRecord r = Quiet(0.0);
  metrics_.Add(r);
  r.time_s = 0.001;
  r.mujoco_warnings[mjWARN_CONTACTFULL] = 1;
  metrics_.Add(r);
  r.time_s = 0.002;
  r.mujoco_warnings[mjWARN_CONTACTFULL] = 2;  // rising step after step: the same event
  metrics_.Add(r);
  r.time_s = 0.003;  // counter unchanged: the warning has stopped
  metrics_.Add(r);
  r.time_s = 0.004;
  r.mujoco_warnings[mjWARN_CONTACTFULL] = 3;
  metrics_.Add(r);
  const auto events = OfType("mujoco_warning");
  ASSERT_EQ(events.size(), 2u);
  EXPECT_DOUBLE_EQ(events[0].time_s, 0.001);
  EXPECT_DOUBLE_EQ(events[1].time_s, 0.004);
  EXPECT_NE(events[0].detail.find("mjWARN_CONTACTFULL"), std::string::npos) << events[0].detail;
}

TEST_F(RunEvents, EndStopImpactCarriesTheImpactSpeed) {
  StepRecord r = Quiet(1.0);
  r.plugin_signals[sim_.signal_index("x_p_m")] = 3.51;
  r.plugin_signals[sim_.signal_index("v_p_m_per_s")] = 0.42;
  r.plugin_signals[sim_.signal_index("F_end_stop_N")] = -1e6;
  metrics_.Add(r);
  const auto events = OfType("end_stop");
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].detail, "extended stop hit at 0.42 m/s");
}

TEST(RunEventTypes, EveryTypeIsListedOnce) {
  const std::set<std::string> types(std::begin(ahcsim::MetricsAccumulator::kEventTypes),
                                    std::end(ahcsim::MetricsAccumulator::kEventTypes));
  EXPECT_EQ(types.size(), std::size(ahcsim::MetricsAccumulator::kEventTypes));
  for (const char* t : {"pressure_bound", "mujoco_warning", "divergence", "end_stop"})
    EXPECT_TRUE(types.count(t)) << t;
}

}  // namespace

// The one stepping loop of every run (RunSteps, src/app/run.h): what it hands its observer and
// when it stops, and the cylinder attributes the runs' metrics and flow margins read from the
// plugin (the spool limit among them).
#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "app/build.h"
#include "app/run.h"

namespace ahcsim {
namespace {

std::unique_ptr<Simulation> Make(const PluginRegistry& registry,
                                 const std::vector<std::string>& sets) {
  const Scenario scenario = LoadScenarioFile("scenarios/bench_spool_sine.toml", sets);
  std::string error;
  std::unique_ptr<Simulation> sim = MakeSimulationOrError(scenario, registry, &error);
  EXPECT_TRUE(sim) << error;
  return sim;
}

// Records the step indices it sees and the rows' times; asks to stop after step `stop_after`.
class RecordingObserver : public RunObserver {
 public:
  explicit RecordingObserver(std::int64_t stop_after) : stop_after_(stop_after) {}
  void BeforeStep(std::int64_t k, mjData*) override { before.push_back(k); }
  void AfterStep(std::int64_t k, const StepRecord& r, mjData*) override {
    after.push_back(k);
    last_time_s = r.time_s;
  }
  void Row(std::span<const double> row) override { row_times_s.push_back(row[0]); }
  bool StopRequested() override { return after.back() == stop_after_; }

  std::vector<std::int64_t> before, after;
  std::vector<double> row_times_s;
  double last_time_s = -1;

 private:
  std::int64_t stop_after_;
};

TEST(RunLoop, StepsZeroToNAndRowsEveryOutEveryth) {
  const PluginRegistry registry = MakeDefaultRegistry();
  const auto sim = Make(registry, {"run.duration_s=0.05"});
  ASSERT_TRUE(sim);
  mjData* d = sim->MakeData();
  RecordingObserver observer(-1);
  MetricsAccumulator metrics(*sim, 0.0, CylinderSpoolLimit(*sim));
  const RunLoopOutcome outcome = RunSteps(*sim, d, 50, 10, &metrics, &observer);
  mj_deleteData(d);
  EXPECT_EQ(outcome.steps, 51);  // k = 0 .. 50: the last record is t = duration
  EXPECT_FALSE(outcome.interrupted);
  EXPECT_TRUE(outcome.failure.empty());
  ASSERT_EQ(observer.before.size(), 51u);
  EXPECT_EQ(observer.before, observer.after);
  EXPECT_EQ(observer.before.front(), 0);
  EXPECT_EQ(observer.before.back(), 50);
  EXPECT_NEAR(observer.last_time_s, 0.05, 1e-12);
  EXPECT_EQ(observer.row_times_s.size(), 6u);  // k = 0, 10, .., 50
  EXPECT_NEAR(observer.row_times_s.back(), 0.05, 1e-12);
  EXPECT_TRUE(metrics.energy().has_value());
}

TEST(RunLoop, StopsAfterTheStepTheObserverEnds) {
  const PluginRegistry registry = MakeDefaultRegistry();
  const auto sim = Make(registry, {"run.duration_s=0.05"});
  ASSERT_TRUE(sim);
  mjData* d = sim->MakeData();
  RecordingObserver observer(7);
  // No metrics and no rows (out_every 0), as `ahcsim render --still` steps.
  const RunLoopOutcome outcome = RunSteps(*sim, d, 50, 0, nullptr, &observer);
  EXPECT_EQ(sim->StepIndex(d), 8);  // the state after step 7
  mj_deleteData(d);
  EXPECT_TRUE(outcome.interrupted);
  EXPECT_EQ(outcome.steps, 8);
  EXPECT_EQ(observer.after.back(), 7);
  EXPECT_TRUE(observer.row_times_s.empty());
}

TEST(RunLoop, CylinderAttributesAreTheOverrideTheModelOrThePluginDefault) {
  const PluginRegistry registry = MakeDefaultRegistry();
  const auto sim = Make(registry, {"plant.k_v=5e-6"});
  ASSERT_TRUE(sim);
  EXPECT_EQ(CylinderAttribute(*sim, "k_v"), 5e-6);         // the scenario's override
  EXPECT_EQ(CylinderAttribute(*sim, "spool_limit"), 1.0);  // the plugin's default
  EXPECT_EQ(CylinderSpoolLimit(*sim), 1.0);
  EXPECT_EQ(CylinderAttribute(*sim, "no_such_attribute"), std::nullopt);
  const auto plain = Make(registry, {});
  ASSERT_TRUE(plain);
  EXPECT_EQ(CylinderAttribute(*plain, "k_v"), 7.3e-6);  // no override: the plugin's default
}

}  // namespace
}  // namespace ahcsim

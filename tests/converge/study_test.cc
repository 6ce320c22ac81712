// The analysis of a convergence study on hand-written summary.json objects
// (src/converge/study.h): which keys are metrics, tolerances on the two finest levels, orders of
// integral metrics, event matching, and the verdict.
#include "converge/study.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ahcsim::converge {
namespace {

using Json = nlohmann::ordered_json;

// A summary whose RMS error is 0.01 + 0.5·dt (first order) and whose peak pressure is `peak_Pa`.
Json Summary(double dt_s, double peak_Pa, Json events = Json::array()) {
  Json j;
  j["scenario"] = "synthetic";
  j["seed"] = 3;
  j["complete"] = true;
  j["compensation_efficiency"] = 0.99;
  j["rms_tracking_error_m"] = 0.01 + 0.5 * dt_s;
  j["peak_pressure_Pa"] = peak_Pa;
  j["wall_time_s"] = 1.0 / dt_s;  // timing is not a metric
  j["events"] = events;
  j["event_counts"] = {{"end_stop", events.size()}, {"relief", 0}};
  return j;
}

std::vector<Level> Levels(double peak_dt_over_4_Pa, Json events_fine = Json::array()) {
  return {{1, 1e-3, Summary(1e-3, 20e6)},
          {2, 5e-4, Summary(5e-4, 20e6)},
          {4, 2.5e-4, Summary(2.5e-4, peak_dt_over_4_Pa, events_fine)}};
}

const MetricRow* Row(const Study& s, const std::string& name) {
  for (const MetricRow& r : s.metrics)
    if (r.tolerance.metric == name) return &r;
  return nullptr;
}

TEST(ConvergeStudy, MetricsAreTheResultKeysFlattenedWithoutIdentityOrTiming) {
  const auto metrics = SummaryMetrics(Summary(1e-3, 20e6));
  std::vector<std::string> names;
  for (const auto& [name, v] : metrics) names.push_back(name);
  EXPECT_EQ(names, (std::vector<std::string>{"compensation_efficiency", "rms_tracking_error_m",
                                             "peak_pressure_Pa", "event_counts.end_stop",
                                             "event_counts.relief"}));
}

TEST(ConvergeStudy, FirstOrderIntegralMetricGetsItsOrderAndRichardsonValue) {
  const Study s = AnalyseLevels(Levels(20e6));
  EXPECT_TRUE(s.converged()) << s.failures.front();
  const MetricRow* rms = Row(s, "rms_tracking_error_m");
  ASSERT_NE(rms, nullptr);
  ASSERT_EQ(rms->orders.size(), 1u);
  ASSERT_TRUE(rms->orders[0].order) << rms->orders[0].note;
  EXPECT_NEAR(*rms->orders[0].order, 1.0, 1e-6);
  EXPECT_NEAR(*rms->orders[0].extrapolated, 0.01, 1e-12);
  ASSERT_EQ(rms->changes.size(), 2u);
  EXPECT_NEAR(*rms->changes[1], -0.5 * 2.5e-4, 1e-15);
  // Extremes get no order.
  EXPECT_TRUE(Row(s, "peak_pressure_Pa")->orders.empty());
}

TEST(ConvergeStudy, AMetricBeyondItsToleranceBetweenTheFinestLevelsFails) {
  // 20 -> 21 MPa: 1 MPa against 2% of 21 MPa + 0.1 MPa = 0.52 MPa.
  const Study s = AnalyseLevels(Levels(21e6));
  ASSERT_FALSE(s.converged());
  ASSERT_EQ(s.failures.size(), 1u);
  EXPECT_NE(s.failures[0].find("peak_pressure_Pa: changes by 1e6 between dt/2 and dt/4"),
            std::string::npos)
      << s.failures[0];
  EXPECT_FALSE(Row(s, "peak_pressure_Pa")->within_tolerance);
  EXPECT_EQ(StudyJson(s)["verdict"], "not converged");
  // 20 -> 20.4 MPa is inside it.
  EXPECT_TRUE(AnalyseLevels(Levels(20.4e6)).converged());
}

TEST(ConvergeStudy, AnEventThatAppearsAtTheFinestLevelFailsAndIsNamed) {
  const Json stop = Json::array(
      {{{"time_s", 7.5}, {"type", "end_stop"}, {"detail", "extended stop hit at 0.3 m/s"}}});
  const Study s = AnalyseLevels(Levels(20e6, stop));
  ASSERT_FALSE(s.converged());
  bool named = false;
  for (const std::string& f : s.failures)
    named |= f.find("end_stop at t = 7.5 s") != std::string::npos &&
             f.find("has no match at dt/2") != std::string::npos;
  EXPECT_TRUE(named) << s.failures.front();
  // Its count moved too: event counts must be equal.
  EXPECT_FALSE(Row(s, "event_counts.end_stop")->within_tolerance);
  const Json j = StudyJson(s);
  EXPECT_EQ(j["events"]["pairs"][1]["unmatched_fine"].size(), 1u);
  EXPECT_TRUE(j["events"]["pairs"][0]["ok"].get<bool>());
}

TEST(ConvergeStudy, AMetricMissingAtTheFinestLevelFails) {
  std::vector<Level> levels = Levels(20e6);
  levels[2].summary.erase("compensation_efficiency");
  const Study s = AnalyseLevels(levels);
  ASSERT_FALSE(s.converged());
  EXPECT_EQ(s.failures[0], "compensation_efficiency: missing at dt/4");
}

TEST(ConvergeStudy, EveryToleranceRowStatesItsReason) {
  for (const MetricTolerance& t : MetricToleranceTable()) {
    EXPECT_GT(t.reason.size(), 20u) << t.metric;
    EXPECT_GE(t.abs_tol, 0) << t.metric;
    EXPECT_GE(t.rel_tol, 0) << t.metric;
  }
  for (const EventTolerance& t : EventToleranceTable()) {
    EXPECT_GT(t.reason.size(), 20u) << t.type;
    EXPECT_GT(t.time_window_s, 0) << t.type;
  }
  EXPECT_NE(ToleranceFor("a_new_metric").reason.find("not in the tolerance table"),
            std::string::npos);
  EXPECT_EQ(ToleranceFor("event_counts.snap_load").kind, MetricKind::kEventCount);
}

}  // namespace
}  // namespace ahcsim::converge

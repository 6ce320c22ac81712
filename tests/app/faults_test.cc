// Fault injection end to end (issue 7 part 4), through the CLI on the scenarios in
// scenarios/faults/: every injected fault is detected from the measurements, the safe state is
// reached within the stated time, the events reach summary.json with their times, and no
// detectable fault drives the cylinder into an end stop. Runs without faults detect nothing.
// The latency bounds are the measured values (docs/faults.md) plus a margin; they are
// regression bounds, not physics tolerances.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/app/cli_expect.h"
#include "tests/app/cli_util.h"

namespace {

namespace fs = std::filesystem;

struct RunOutput {
  int status = -1;
  std::string err;
  nlohmann::json summary;
  std::map<std::string, std::vector<double>> columns;
};

RunOutput RunCli(const std::string& scenario, const std::string& sets) {
  static int counter = 0;
  const fs::path dir = ahcsim::cli_test::FreshDir("faults", std::to_string(counter++));
  const ahcsim::cli_test::CliResult cli = ahcsim::cli_test::Ahcsim(
      "run " + scenario + " -q --set output.plots=false " + sets + " -o " + dir.string());
  RunOutput r;
  r.status = cli.status;
  r.err = cli.err;
  if (fs::exists(dir / "summary.json")) std::ifstream(dir / "summary.json") >> r.summary;
  r.columns = ahcsim::cli_test::ReadCsvColumns(dir / "timeseries.csv");
  fs::remove_all(dir);
  return r;
}

std::vector<nlohmann::json> EventsOfType(const RunOutput& r, const std::string& type) {
  std::vector<nlohmann::json> out;
  for (const auto& e : r.summary.at("events"))
    if (e.at("type") == type) out.push_back(e);
  return out;
}

struct FaultCase {
  std::string name;
  std::string scenario;  // under scenarios/faults/
  std::string sets;
  std::vector<std::string> detectors;  // any of these may be the first to trip
  double max_detection_s;              // after the fault's start
  double max_safe_state_s;             // after the fault's start
};

// CTest lists each case by its name, not its bytes.
void PrintTo(const FaultCase& c, std::ostream* out) {
  *out << c.name;
}

class FaultIsHandled : public ::testing::TestWithParam<FaultCase> {};

TEST_P(FaultIsHandled, DetectedSafeStateInTimeEventsRecordedNoEndStop) {
  const FaultCase& c = GetParam();
  const RunOutput r = RunCli("scenarios/faults/" + c.scenario + ".toml", c.sets);
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_EQ(r.summary.at("faults").size(), 1u);
  const auto& f = r.summary.at("faults")[0];
  const double start = f.at("start_s").get<double>();
  ASSERT_FALSE(f.at("detected_s").is_null()) << "not detected: " << r.summary.dump(1);
  ASSERT_FALSE(f.at("safe_state_s").is_null()) << "no safe state: " << r.summary.dump(1);
  const double detected = f.at("detected_s").get<double>();
  const double safe = f.at("safe_state_s").get<double>();
  const std::string detector = f.at("detector").get<std::string>();
  std::printf("%s: %s after %.3f s, safe state after %.3f s\n", c.name.c_str(), detector.c_str(),
              detected - start, safe - start);
  EXPECT_NE(std::find(c.detectors.begin(), c.detectors.end(), detector), c.detectors.end())
      << detector;
  EXPECT_GE(detected, start - 1e-9);
  EXPECT_LE(detected - start, c.max_detection_s);
  EXPECT_GE(safe, detected - 1e-9);
  EXPECT_LE(safe - start, c.max_safe_state_s);

  // The events carry the same times, and nothing was detected before the fault.
  const auto detections = EventsOfType(r, "fault_detected");
  ASSERT_FALSE(detections.empty());
  EXPECT_NEAR(detections.front().at("time_s").get<double>(), detected, 1e-12);
  EXPECT_EQ(detections.front().at("detail").get<std::string>().rfind(detector + ":", 0), 0u);
  const auto safe_events = EventsOfType(r, "safe_state");
  ASSERT_EQ(safe_events.size(), 1u);
  EXPECT_NEAR(safe_events.front().at("time_s").get<double>(), safe, 1e-12);
  EXPECT_EQ(r.summary.at("event_counts").at("end_stop").get<int>(), 0);

  // From the safe state on, in the record at 100 Hz: the blocking valves are closed, the spool
  // is commanded closed and no valve flow reaches the cylinder; the stroke stays off its stops
  // (3.5 m) by the end-stop margin that no end_stop event already implies.
  const auto& t = r.columns.at("time");
  int rows_after = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < safe + 0.01) continue;
    ++rows_after;
    EXPECT_EQ(r.columns.at("blocking_valve")[i], 1.0) << "t = " << t[i];
    EXPECT_EQ(r.columns.at("x_v_cmd")[i], 0.0) << "t = " << t[i];
    EXPECT_EQ(r.columns.at("Q_i_m3_per_s")[i], 0.0) << "t = " << t[i];
    EXPECT_EQ(r.columns.at("Q_o_m3_per_s")[i], 0.0) << "t = " << t[i];
    EXPECT_LT(std::abs(r.columns.at("x_p_m")[i]), 3.5) << "t = " << t[i];
  }
  EXPECT_GT(rows_after, 500);  // at least 5 s of safe state in the record
}

const std::vector<std::string> kMru = {"mru_stale", "mru_heave_rate_inconsistent"};
const std::vector<std::string> kStroke = {"stroke_stale", "stroke_rate_inconsistent",
                                          "valve_flow_mismatch", "valve_not_responding"};
const std::vector<std::string> kValve = {"valve_not_responding", "valve_flow_mismatch",
                                         "supply_lost"};

// Faults at the scenarios' t = 26.8 s (retracting at 0.8 m/s, 0.8 m from the stop) and, by
// --set, at t = 21 s (extending at 1.5 m/s toward the other stop) and t = 25 s (mid-stroke at
// the full 1.9 m/s).
INSTANTIATE_TEST_SUITE_P(
    Faults, FaultIsHandled,
    ::testing::Values(
        FaultCase{"mru_freeze", "mru_dropout", "", kMru, 0.3, 0.8},
        FaultCase{"mru_freeze_21", "mru_dropout", "--set faults.mru_dropout.start_s=21", kMru, 0.3,
                  0.8},
        FaultCase{"mru_nan",
                  "mru_dropout",
                  "--set faults.mru_dropout.mode=nan",
                  {"mru_nonfinite"},
                  0.0,
                  0.501},
        FaultCase{"mru_drift", "mru_bias_drift", "", {"mru_heave_rate_inconsistent"}, 1.5, 2.0},
        FaultCase{"mru_drift_21",
                  "mru_bias_drift",
                  "--set faults.mru_bias_drift.start_s=21",
                  {"mru_heave_rate_inconsistent"},
                  1.5,
                  2.0},
        FaultCase{"stroke_freeze", "stroke_sensor", "", kStroke, 0.3, 0.3},
        FaultCase{"stroke_freeze_25", "stroke_sensor", "--set faults.stroke_sensor.start_s=25",
                  kStroke, 0.3, 0.3},
        FaultCase{"stroke_nan",
                  "stroke_sensor",
                  "--set faults.stroke_sensor.mode=nan",
                  {"stroke_nonfinite"},
                  0.0,
                  0.0},
        FaultCase{"stroke_zero", "stroke_sensor", "--set faults.stroke_sensor.mode=zero", kStroke,
                  0.05, 0.05},
        FaultCase{"pressure_freeze", "pressure_transducer", "", {"pressure_stale"}, 0.25, 0.25},
        FaultCase{"pressure_zero_rod",
                  "pressure_transducer",
                  "--set faults.pressure_transducer.mode=zero "
                  "--set faults.pressure_transducer.chamber=o "
                  "--set faults.pressure_transducer.start_s=21",
                  {"pressure_stale"},
                  0.25,
                  0.25},
        FaultCase{"pressure_nan",
                  "pressure_transducer",
                  "--set faults.pressure_transducer.mode=nan",
                  {"pressure_nonfinite"},
                  0.0,
                  0.0},
        FaultCase{"valve_stuck", "valve_stuck", "", kValve, 1.2, 1.2},
        FaultCase{"valve_stuck_21", "valve_stuck", "--set faults.valve_stuck.start_s=21", kValve,
                  1.2, 1.2},
        FaultCase{"valve_stuck_25", "valve_stuck", "--set faults.valve_stuck.start_s=25", kValve,
                  1.5, 1.5},
        FaultCase{"supply_loss", "supply_loss", "", kValve, 3.0, 3.0},
        FaultCase{"supply_loss_at_once_21", "supply_loss",
                  "--set faults.supply_loss.start_s=21 --set faults.supply_loss.ramp_s=0", kValve,
                  1.0, 1.0},
        FaultCase{"crane_valve_stuck", "crane_valve_stuck", "", kValve, 1.0, 1.0}),
    [](const ::testing::TestParamInfo<FaultCase>& param_info) { return param_info.param.name; });

// No fault, no detection: the supervisor stays silent on the study's cases with realistic
// sensor noise and delay, and its pass-through leaves the run bit-identical.
TEST(FaultSupervisorCli, NoFaultNoDetectionWithNoisyDelayedSensors) {
  const std::string noise =
      "--set run.duration_s=40 --set sensors.mru.noise_std=0.01 "
      "--set sensors.mru.rate_noise_std=0.01 --set sensors.mru.accel_noise_std=0.05 "
      "--set sensors.mru.delay_s=0.01 --set sensors.stroke.noise_std=0.001 "
      "--set sensors.pressure.noise_std=5e4";
  for (const char* scenario : {"paper_sine_dob_ancc", "paper_random_pid"}) {
    const RunOutput r = RunCli(std::string("scenarios/") + scenario + ".toml", noise);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.summary.at("event_counts").at("fault_detected").get<int>(), 0) << scenario;
    EXPECT_EQ(r.summary.at("event_counts").at("safe_state").get<int>(), 0) << scenario;
    EXPECT_TRUE(r.summary.at("faults").empty());
    const auto& blocking = r.columns.at("blocking_valve");
    EXPECT_EQ(*std::max_element(blocking.begin(), blocking.end()), 0.0) << scenario;
  }
}

TEST(FaultSupervisorCli, PassThroughLeavesTheRunUnchanged) {
  const std::string sets = "--set run.duration_s=30";
  const RunOutput on = RunCli("scenarios/paper_sine_dob_ancc.toml", sets);
  const RunOutput off = RunCli("scenarios/paper_sine_dob_ancc.toml",
                               sets + " --set controller.supervisor.enabled=false");
  ASSERT_EQ(on.status, 0) << on.err;
  ASSERT_EQ(off.status, 0) << off.err;
  EXPECT_TRUE(on.columns.count("ctrl_sup_mode"));
  EXPECT_FALSE(off.columns.count("ctrl_sup_mode"));
  for (const char* col : {"x_p_m", "P_i_Pa", "P_o_Pa", "x_v", "payload_z_m"})
    EXPECT_EQ(on.columns.at(col), off.columns.at(col)) << col;
  EXPECT_EQ(on.summary.at("max_tracking_error_m"), off.summary.at("max_tracking_error_m"));
}

// Without the supervisor the same fault goes unnoticed, and the stuck valve drives the cylinder
// into its stop: the check above can fail.
TEST(FaultSupervisorCli, WithoutItAStuckValveRunsIntoTheStop) {
  const RunOutput r =
      RunCli("scenarios/faults/valve_stuck.toml", "--set controller.supervisor.enabled=false");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.summary.at("faults")[0].at("detected_s").is_null());
  EXPECT_GT(r.summary.at("event_counts").at("end_stop").get<int>(), 0);
}

TEST(FaultSupervisorCli, AFaultTableWithoutStartIsRefused) {
  const RunOutput r =
      RunCli("scenarios/paper_sine_dob_ancc.toml", "--set faults.stroke_sensor.mode=nan");
  ahcsim::cli_test::ExpectOneLineExit(r, 2, "faults.stroke_sensor.start_s");
}

TEST(FaultSupervisorCli, AnMruDropoutHasNoZeroMode) {
  const RunOutput r =
      RunCli("scenarios/faults/mru_dropout.toml", "--set faults.mru_dropout.mode=zero");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("faults.mru_dropout.mode"), std::string::npos) << r.err;
}

}  // namespace

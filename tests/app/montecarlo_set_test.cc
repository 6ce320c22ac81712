// The shipped Monte Carlo uncertainty set (scenarios/montecarlo_realistic_sine.toml,
// docs/robustness.md "Monte Carlo uncertainty sets") cut down for CI: the same distributions
// and design seed, 20 samples instead of 200, 40 s runs (metrics over the last 20 s, two sine
// periods) instead of 120 s. About 8 CPU-seconds. It pins what the study measures, so a change
// to the controller, the plant or the sampling that moves the tail shows here.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/app/cli_util.h"

namespace {

namespace fs = std::filesystem;

const fs::path kSource = fs::path(AHCSIM_TESTDATA_DIR).parent_path().parent_path();

std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void Replace(std::string* text, const std::string& from, const std::string& to) {
  const auto at = text->find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text->replace(at, from.size(), to);
}

// The shipped file with the base as an absolute path, 20 samples and 40 s runs.
fs::path CutDownSweep(const fs::path& dir) {
  std::string text = Slurp(kSource / "scenarios/montecarlo_realistic_sine.toml");
  Replace(&text, "base = \"realistic_sine.toml\"",
          "base = \"" + (kSource / "scenarios/realistic_sine.toml").string() + "\"");
  Replace(&text, "count = 200", "count = 20");
  Replace(&text, "[set]\n", "[set]\nrun.duration_s = 40.0\n");
  fs::create_directories(dir);
  const fs::path file = dir / "montecarlo_ci.toml";
  std::ofstream(file) << text;
  return file;
}

int Ahcsim(const std::string& args) {
  const std::string cmd = std::string(AHCSIM_BINARY) + " " + args + " 2>/dev/null";
  const int raw = std::system(cmd.c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

std::map<std::string, double> Row(const fs::path& percentiles, const std::string& column) {
  std::ifstream in(percentiles);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  {
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) header.push_back(cell);
  }
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    if (cells.size() < 2 || cells[1] != column) continue;
    std::map<std::string, double> out;
    for (std::size_t i = 2; i < cells.size() && i < header.size(); ++i)
      out[header[i]] = cells[i].empty() ? -1 : std::stod(cells[i]);
    return out;
  }
  ADD_FAILURE() << "no row for " << column;
  return {};
}

TEST(MonteCarloSet, CutDownRealisticSineHoldsItsMeasuredPercentiles) {
  const fs::path dir = fs::temp_directory_path() / ("ahcsim_mcset_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const fs::path sweep = CutDownSweep(dir);
  ASSERT_EQ(Ahcsim("sweep " + sweep.string() + " -j 2 -q -o " + (dir / "out").string()), 0);
  const fs::path table = dir / "out" / "percentiles.csv";
  ASSERT_TRUE(fs::exists(table));
  const auto err = Row(table, "max_tracking_error_m");
  const auto eff = Row(table, "compensation_efficiency_rms");
  const auto margin = Row(table, "flow_margin");
  EXPECT_EQ(err.at("ok_cases"), 20);
  // Measured on this cut-down set (docs/robustness.md, "CI"), with the valve identification of
  // docs/dob-ancc-plus.md §10 on: max error P50 17.8 mm, P95 30.2 mm; σ-efficiency P5 0.9942
  // (without it: 30.5 mm, 71.1 mm, 0.9774). Bands ±10 % on the errors and ±0.002 on the
  // efficiency: the runs are deterministic, the bands leave room for another compiler's
  // rounding, and a change that moves the tail by more shows (identification off fails all
  // three). The full 200-sample, 120 s study's P95 is 32.0 mm.
  EXPECT_NEAR(err.at("p50"), 0.0178, 0.0018);
  EXPECT_NEAR(err.at("p95"), 0.0302, 0.0030);
  EXPECT_NEAR(eff.at("p5"), 0.9942, 0.002);
  // No supervisor alarm on this fault-free set (nor on the 200-sample set: docs/robustness.md).
  EXPECT_EQ(Row(table, "fault_detected_events").at("max"), 0);
  // At 2.5 m every sample is within the valve's loaded capacity (flow margin > 0), the claim
  // the 2.5 m amplitude rests on (docs/robustness.md, "Flow margin").
  EXPECT_GT(margin.at("min"), 0.0);
  // One sample again from its id: the same result (determinism of ids and values).
  const auto j = nlohmann::json::parse(Slurp(dir / "out" / "sweep.json"));
  const std::string id = j["cases"][7]["id"];
  ASSERT_EQ(
      Ahcsim("sweep " + sweep.string() + " -q --case " + id + " -o " + (dir / "one").string()), 0);
  auto a = nlohmann::json::parse(Slurp(dir / "out" / "cases" / (id + ".json")));
  auto b = nlohmann::json::parse(Slurp(dir / "one" / "cases" / (id + ".json")));
  for (auto* r : {&a, &b}) {  // wall-clock figures differ run to run
    (*r)["summary"].erase("wall_time_s");
    (*r)["summary"].erase("realtime_factor");
  }
  EXPECT_EQ(a, b);
  EXPECT_FALSE(a["flow"].is_null());
  fs::remove_all(dir);
}

// ---------------------------------------------------------------------------------------------
// The fault supervisor over the shipped Monte Carlo uncertainty sets (issue 17 part 4,
// docs/faults.md §7.1), cut down for CI: the shipped distributions and design seeds, fewer and
// shorter samples. Two sides of one trade:
//   - fault-free samples raise no alarm, for every supervised controller type;
//   - a stuck spool and a lost supply, injected at a sampled time into a sampled plant, are
//     detected within the docs/faults.md latency bounds.
// The full-size studies are bench/supervisor_montecarlo.sh; their numbers are in docs/faults.md.

struct CutDown {
  std::string set;   // scenarios/<set>.toml
  std::string base;  // its base scenario
  int count;
  std::string extra_set;     // lines added to [set]
  std::string extra_sample;  // lines added to [sample.keys]
};

// The shipped set with an absolute base, `count` samples and the extra lines.
fs::path WriteSweep(const fs::path& dir, const CutDown& c) {
  std::string text = Slurp(kSource / "scenarios" / (c.set + ".toml"));
  Replace(&text, "base = \"" + c.base + ".toml\"",
          "base = \"" + (kSource / "scenarios" / (c.base + ".toml")).string() + "\"");
  Replace(&text, "count = 200", "count = " + std::to_string(c.count));
  Replace(&text, "[set]\n", "[set]\n" + c.extra_set);
  Replace(&text, "[sample.keys]\n", "[sample.keys]\n" + c.extra_sample);
  fs::create_directories(dir);
  const fs::path file = dir / (c.set + ".toml");
  std::ofstream(file) << text;
  return file;
}

struct SweepCase {
  nlohmann::json params;   // the case's parameters (sweep.json), values as text
  nlohmann::json summary;  // its summary.json
};

// Runs the sweep; returns every case (empty on failure).
std::vector<SweepCase> RunSweep(const fs::path& dir, const CutDown& c) {
  const fs::path sweep = WriteSweep(dir, c);
  const fs::path out = dir / "out";
  const std::string cmd = std::string(AHCSIM_BINARY) + " sweep " + sweep.string() + " -j 2 -q -o " +
                          out.string() + " 2>/dev/null";
  const int raw = std::system(cmd.c_str());
  EXPECT_EQ(WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, 0) << cmd;
  std::vector<SweepCase> cases;
  if (!fs::exists(out / "sweep.json")) return cases;
  const auto manifest = nlohmann::json::parse(Slurp(out / "sweep.json"));
  for (const auto& m : manifest.at("cases")) {
    const fs::path file = out / "cases" / (m.at("id").get<std::string>() + ".json");
    const auto j = nlohmann::json::parse(Slurp(file));
    EXPECT_EQ(j.at("status"), "ok") << file;
    cases.push_back({m.at("params"), j.at("summary")});
  }
  return cases;
}

fs::path TempDir(const std::string& tag) {
  const fs::path dir =
      fs::temp_directory_path() / ("ahcsim_supmc_" + tag + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

std::string Alarms(const nlohmann::json& summary) {
  std::string out;
  for (const auto& e : summary.at("events"))
    if (e.at("type") == "fault_detected")
      out += "\n  t = " + e.at("time_s").dump() + ": " + e.at("detail").get<std::string>();
  return out;
}

struct FaultFree {
  const char* set;
  const char* base;
  const char* controller;
  int count;
  double duration_s;
};

void PrintTo(const FaultFree& c, std::ostream* out) {
  *out << c.set << "_" << c.controller;
}

class SupervisorMonteCarlo : public ::testing::TestWithParam<FaultFree> {};

// Zero alarms on fault-free samples. Before the uncertainty-aware valve checks
// (docs/faults.md §3.2) the 1-DOF sine set raised valve_not_responding on 2 of 40 PID samples
// within 12 s, and crane_realistic_sine tripped valve_flow_mismatch at 1.59 s with PID.
TEST_P(SupervisorMonteCarlo, FaultFreeSamplesRaiseNoAlarm) {
  const FaultFree& c = GetParam();
  const fs::path dir = TempDir(std::string(c.set) + "_" + c.controller);
  const auto cases = RunSweep(dir, {c.set, c.base, c.count,
                                    "controller.type = \"" + std::string(c.controller) +
                                        "\"\nrun.duration_s = " + std::to_string(c.duration_s) +
                                        "\nmetrics.settle_s = 1.0\n",
                                    ""});
  ASSERT_EQ(static_cast<int>(cases.size()), c.count);
  for (const auto& [params, s] : cases) {
    EXPECT_TRUE(s.at("complete").get<bool>());
    EXPECT_EQ(s.at("event_counts").at("fault_detected").get<int>(), 0) << Alarms(s);
    EXPECT_EQ(s.at("event_counts").at("safe_state").get<int>(), 0);
    EXPECT_EQ(s.at("event_counts").at("end_stop").get<int>(), 0);  // issue 17 part 6
  }
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    CutDown, SupervisorMonteCarlo,
    ::testing::Values(
        FaultFree{"montecarlo_realistic_sine", "realistic_sine", "pid", 12, 20.0},
        FaultFree{"montecarlo_realistic_sine", "realistic_sine", "dob_ancc", 12, 20.0},
        FaultFree{"montecarlo_realistic_sine", "realistic_sine", "dob_ancc_plus", 12, 20.0},
        FaultFree{"montecarlo_realistic_sea_state4", "realistic_sea_state4", "pid", 12, 20.0},
        FaultFree{"montecarlo_crane_realistic_sine", "crane_realistic_sine", "pid", 6, 15.0},
        FaultFree{"montecarlo_crane_realistic_sine", "crane_realistic_sine", "dob_ancc", 6, 15.0},
        // The single-chamber flow check (docs/faults.md §3.3) on the crane, every controller.
        FaultFree{"montecarlo_crane_realistic_sine", "crane_realistic_sine", "dob_ancc_plus", 4,
                  15.0},
        FaultFree{"montecarlo_crane_realistic_sea_state4", "crane_realistic_sea_state4", "pid", 3,
                  15.0},
        FaultFree{"montecarlo_crane_realistic_sea_state4", "crane_realistic_sea_state4", "dob_ancc",
                  3, 15.0},
        FaultFree{"montecarlo_crane_realistic_sea_state4", "crane_realistic_sea_state4",
                  "dob_ancc_plus", 3, 15.0}),
    [](const ::testing::TestParamInfo<FaultFree>& p) {
      return std::string(p.param.set).substr(11) + "_" + p.param.controller;
    });

// The crane sea-state set's samples that alarmed or hit a stop in the 30-sample, 60 s study
// (bench/supervisor_montecarlo.sh, docs/faults.md §7.1), each re-run alone from its id up to
// just past the time it failed: PID s0020 raised a false stroke_stale at 31.98 s (the load
// stalls the cylinder at full spool with the piston chamber cavitating, docs/faults.md §3.2),
// and PID s0029 hit the extended stop at 53.9 s after some 80 shaper intervals
// (docs/stroke-management.md §3). About 10 CPU-seconds.
struct FailedSample {
  const char* controller;
  const char* id;  // sample id of the 30-sample set
  double duration_s;
  int max_limited_intervals;
};

void PrintTo(const FailedSample& c, std::ostream* out) {
  *out << c.controller << "_" << c.id;
}

class CraneSeaStateSample : public ::testing::TestWithParam<FailedSample> {};

TEST_P(CraneSeaStateSample, NoAlarmNoEndStopAndFewLimitedIntervals) {
  const FailedSample& c = GetParam();
  const fs::path dir = TempDir(std::string("css_") + c.controller + "_" + c.id);
  const fs::path sweep = WriteSweep(
      dir, {"montecarlo_crane_realistic_sea_state4", "crane_realistic_sea_state4", 30,
            "controller.type = \"" + std::string(c.controller) + "\"\nrun.duration_s = " +
                std::to_string(c.duration_s) + "\nmetrics.settle_s = 1.0\n",
            ""});
  const fs::path out = dir / "out";
  const std::string cmd = std::string(AHCSIM_BINARY) + " sweep " + sweep.string() + " --case " +
                          c.id + " -q -o " + out.string() + " 2>/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const auto j = nlohmann::json::parse(Slurp(out / "cases" / (std::string(c.id) + ".json")));
  const nlohmann::json& s = j.at("summary");
  EXPECT_TRUE(s.at("complete").get<bool>());
  EXPECT_EQ(s.at("event_counts").at("fault_detected").get<int>(), 0) << Alarms(s);
  EXPECT_EQ(s.at("event_counts").at("end_stop").get<int>(), 0);
  // Hysteresis and hold (docs/stroke-management.md §3): s0020 had 38 intervals in 60 s, s0029
  // 83; measured 15 and 34 over these durations (12 and 13 with (S6), (S7) ungated, which
  // held the set-point braked longer; §3's gate gives that back for the σ-efficiency), and 41
  // for s0029 after the same-instant rejoin gap (§3 "Independent of the sample period").
  EXPECT_LE(s.at("stroke_limited").at("count").get<int>(), c.max_limited_intervals);
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Study, CraneSeaStateSample,
                         ::testing::Values(FailedSample{"pid", "s0020-8e8cb2acb917", 33.0, 18},
                                           FailedSample{"pid", "s0029-055079d3941c", 55.0, 48}),
                         [](const ::testing::TestParamInfo<FailedSample>& p) {
                           return std::string(p.param.controller) + "_" +
                                  std::string(p.param.id).substr(0, 5);
                         });

// A fault at a sampled time (uniform 4–12 s, so at every phase of the 10 s sine) in sampled
// plants: detected by a valve or supply detector within the docs/faults.md bound (stuck spool
// 1.5 s, the slowest bound of tests/app/faults_test.cc; supply loss with a 1 s ramp 3.0 s).
struct FaultCase {
  const char* controller;
  const char* fault;  // faults.<fault>
  double bound_s;
};

class SupervisorFaultMonteCarlo : public ::testing::TestWithParam<FaultCase> {};

void PrintTo(const FaultCase& c, std::ostream* out) {
  *out << c.fault << "_" << c.controller;
}

TEST_P(SupervisorFaultMonteCarlo, EveryFaultIsDetectedWithinItsBound) {
  const FaultCase& c = GetParam();
  const std::string key = std::string("faults.") + c.fault + ".start_s";
  const fs::path dir = TempDir(std::string(c.fault) + "_" + c.controller);
  const auto cases = RunSweep(dir, {"montecarlo_realistic_sine", "realistic_sine", 12,
                                    "controller.type = \"" + std::string(c.controller) +
                                        "\"\nrun.duration_s = 16.0\nmetrics.settle_s = 1.0\n",
                                    key + " = { dist = \"uniform\", min = 4.0, max = 12.0 }\n"});
  ASSERT_EQ(cases.size(), 12u);
  for (const auto& [params, s] : cases) {
    const double start = std::stod(params.at(key).get<std::string>());
    double detected = -1.0;
    std::string detector;
    for (const auto& e : s.at("events")) {
      if (e.at("type") != "fault_detected") continue;
      // Nothing before the fault: the first alarm is at or after it.
      EXPECT_GE(e.at("time_s").get<double>(), start) << Alarms(s);
      if (detected < 0.0) {
        detected = e.at("time_s").get<double>();
        const std::string detail = e.at("detail");
        detector = detail.substr(0, detail.find(':'));
      }
    }
    ASSERT_GE(detected, 0.0) << c.fault << " at " << start << " s: not detected";
    const double latency = detected - start;
    std::printf("%s %s at %.3f s: %s after %.3f s\n", c.controller, c.fault, start,
                detector.c_str(), latency);
    EXPECT_LE(latency, c.bound_s) << detector;
    EXPECT_TRUE(detector.rfind("valve_", 0) == 0 || detector == "supply_lost") << detector;
  }
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(CutDown, SupervisorFaultMonteCarlo,
                         ::testing::Values(FaultCase{"pid", "valve_stuck", 1.5},
                                           FaultCase{"dob_ancc_plus", "valve_stuck", 1.5},
                                           FaultCase{"dob_ancc", "supply_loss", 3.0}),
                         [](const ::testing::TestParamInfo<FaultCase>& p) {
                           return std::string(p.param.fault) + "_" + p.param.controller;
                         });

// The sampled parameters of one case of a sweep's manifest (which lists every case, also after
// `--case`), by its index part "sNNNN" (a re-run with other [set] lines lists the
// same values under other hashes).
nlohmann::json CaseParams(const fs::path& out, const std::string& id) {
  const std::string index = id.substr(0, id.find('-'));
  const auto manifest = nlohmann::json::parse(Slurp(out / "sweep.json"));
  for (const auto& c : manifest.at("cases"))
    if (c.at("id").get<std::string>().rfind(index + "-", 0) == 0) return c.at("params");
  ADD_FAILURE() << id << " not in " << out / "sweep.json";
  return nlohmann::json::object();
}

// The crane sine stuck-spool study's slowest samples found by the flow check (COUNT=20
// STUDY=faults bench/supervisor_montecarlo.sh, docs/faults.md §7.1), each re-run alone from its id
// to a little past its detection. On the set before the payload factor moved the gas charge with
// the payload (docs/robustness.md), one chamber cavitated while the spool was stuck open, and
// before the single-chamber flow check (§3.3) every valve check paused there (PID 1.9 s, dob_ancc_plus
// 7.2 s; 0.07 and 5.0 s with it). On the current set, with the equilibrium start and dob_ancc's
// bound: PID s0005 0.408 s, s0019 0.413 s, dob_ancc_plus s0006 1.507 s (the study's slowest,
// just past the 1.5 s bound of docs/faults.md: reported there). Bounds: the measured value plus
// 0.2 s (the latency of a judgement a few samples later). About 4 CPU-seconds.
struct StuckSample {
  const char* controller;
  const char* id;     // sample id of the 20-sample design with the sampled fault time
  double duration_s;  // just past the detection
  double bound_s;     // detection latency bound
};

void PrintTo(const StuckSample& c, std::ostream* out) {
  *out << c.controller << "_" << c.id;
}

class CraneStuckSpoolSample : public ::testing::TestWithParam<StuckSample> {};

TEST_P(CraneStuckSpoolSample, DetectedByTheFlowCheckWithinItsBound) {
  const StuckSample& c = GetParam();
  const std::string key = "faults.valve_stuck.start_s";
  const fs::path dir = TempDir(std::string("stuck_") + c.controller + "_" + c.id);
  const fs::path sweep = WriteSweep(
      dir, {"montecarlo_crane_realistic_sine", "crane_realistic_sine", 20,
            "controller.type = \"" + std::string(c.controller) + "\"\nrun.duration_s = " +
                std::to_string(c.duration_s) + "\nmetrics.settle_s = 1.0\n",
            key + " = { dist = \"uniform\", min = 5, max = 25 }\n"});
  const fs::path out = dir / "out";
  const std::string cmd = std::string(AHCSIM_BINARY) + " sweep " + sweep.string() + " --case " +
                          c.id + " -q -o " + out.string() + " 2>/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const nlohmann::json params = CaseParams(out, c.id);
  const double start = std::stod(params.at(key).get<std::string>());
  const auto j = nlohmann::json::parse(Slurp(out / "cases" / (std::string(c.id) + ".json")));
  const nlohmann::json& s = j.at("summary");
  double detected = -1.0;
  std::string detector;
  for (const auto& e : s.at("events")) {
    if (e.at("type") != "fault_detected") continue;
    detected = e.at("time_s").get<double>();
    const std::string detail = e.at("detail");
    detector = detail.substr(0, detail.find(':'));
    break;
  }
  ASSERT_GE(detected, start) << "not detected, or an alarm before the fault" << Alarms(s);
  std::printf("%s %s: fault at %.3f s, %s after %.3f s\n", c.controller, c.id, start,
              detector.c_str(), detected - start);
  EXPECT_LE(detected - start, c.bound_s);
  EXPECT_EQ(detector, "valve_flow_mismatch");
  EXPECT_EQ(s.at("event_counts").at("end_stop").get<int>(), 0);
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Study, CraneStuckSpoolSample,
                         ::testing::Values(StuckSample{"pid", "s0005-ec42b7312031", 18.6, 0.61},
                                           StuckSample{"pid", "s0019-5fd5a036fe74", 7.7, 0.61},
                                           StuckSample{"dob_ancc_plus", "s0006-db08c90f8647", 16.2,
                                                       1.71}),
                         [](const ::testing::TestParamInfo<StuckSample>& p) {
                           return std::string(p.param.controller) + "_" +
                                  std::string(p.param.id).substr(0, 5);
                         });

// Graceful degradation on the 3 m sine set (issue 17 part 2, docs/robustness.md "Capacity-limited
// samples"): samples whose valve cannot deliver the demanded flow under load (flow margin < 0)
// hit no end stop, open no relief valve after the settle time, and keep their max error within
// the error of a pure flow-saturated compensator from the sample's own shortfall plus the
// controller's own allowance (the 50 mm worst-sample target of the 2.5 m set):
//   ė_sat = |v_d| − v_avail while behind or saturated, e_sat ≥ 0                         (G2)
// with v_d the heave rate (the demanded piston speed) and v_avail the loaded speed limit
// (F1)/(F2) at the delivered force, written out here as an independent reference. The three
// samples with the most negative margins of the first 80 of the 200-sample design (60 s:
// margins −0.043, −0.037, −0.034); 40 s each, metrics over the last 20 s. About 3 CPU-seconds.
struct ShortfallSample {
  const char* id;
};

void PrintTo(const ShortfallSample& c, std::ostream* out) {
  *out << c.id;
}

class CapacityLimitedSample : public ::testing::TestWithParam<ShortfallSample> {};

// (F1)/(F2) of docs/robustness.md with the plant's default areas and tank pressure
// (plugins/hydraulic/README.md: A_i 0.01113 m², A_o 0.0056 m², P_t 0), which the 3 m set keeps.
double LoadedSpeedLimit(double k_v, double P_s_Pa, double F_h_N, bool extending) {
  const double A_i = 0.01113, A_o = 0.0056, P_t = 0.0;
  const double rhs =
      extending ? A_i * P_s_Pa - A_o * P_t - F_h_N : F_h_N + A_o * P_s_Pa - A_i * P_t;
  return k_v * std::sqrt(std::max(rhs, 0.0) / (A_i * A_i * A_i + A_o * A_o * A_o));
}

TEST_P(CapacityLimitedSample, NoStopNoReliefErrorWithinTheShortfall) {
  const fs::path dir = TempDir(std::string("m3_") + GetParam().id);
  fs::create_directories(dir);
  std::string text = Slurp(kSource / "scenarios/montecarlo_realistic_sine_3m.toml");
  Replace(
      &text, "base = \"realistic_sine.toml\"",
      "base = \"" + (kSource / "scenarios/realistic_sine.toml").string() + "\"\ntimeseries = true");
  Replace(&text, "[set]\n", "[set]\nrun.duration_s = 40.0\n");
  const fs::path sweep = dir / "m3.toml";
  std::ofstream(sweep) << text;
  const fs::path out = dir / "out";
  const std::string id = GetParam().id;
  const std::string cmd = std::string(AHCSIM_BINARY) + " sweep " + sweep.string() + " --case " +
                          id + " -q -o " + out.string() + " 2>/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const nlohmann::json params = CaseParams(out, id);
  const double k_v = std::stod(params.at("plant.k_v").get<std::string>());
  const double P_s = std::stod(params.at("plant.P_s_Pa").get<std::string>());
  const auto j = nlohmann::json::parse(Slurp(out / "cases" / (id + ".json")));
  const nlohmann::json& s = j.at("summary");
  EXPECT_LT(j.at("flow").at("margin").get<double>(), 0.0);  // capacity-limited
  EXPECT_EQ(s.at("event_counts").at("end_stop").get<int>(), 0);
  EXPECT_EQ(s.at("event_counts").at("fault_detected").get<int>(), 0) << Alarms(s);
  const double settle_s = s.at("metrics_settle_s").get<double>();
  for (const auto& e : s.at("events"))
    EXPECT_FALSE(e.at("type") == "relief" && e.at("time_s").get<double>() >= settle_s)
        << "relief at " << e.at("time_s");
  const auto cols = ahcsim::cli_test::ReadCsvColumns(out / "cases" / id / "timeseries.csv");
  ASSERT_FALSE(cols.empty()) << "no time series";
  const auto& t = cols.at("time");
  const auto& v_d = cols.at("v_h_m_per_s");
  const auto& F_h = cols.at("F_hydraulic_N");
  double e_sat = 0.0, e_sat_max = 0.0;
  for (std::size_t k = 1; k < t.size(); ++k) {
    if (t[k] < settle_s) continue;
    const double v_avail = LoadedSpeedLimit(k_v, P_s, F_h[k], v_d[k] > 0.0);
    e_sat = std::max(0.0, e_sat + (std::abs(v_d[k]) - v_avail) * (t[k] - t[k - 1]));
    e_sat_max = std::max(e_sat_max, e_sat);
  }
  const double max_error = s.at("max_tracking_error_m").get<double>();
  std::printf("%s: max error %.1f mm, e_sat %.1f mm\n", id.c_str(), max_error * 1e3,
              e_sat_max * 1e3);
  // Measured: s0062 221 mm against e_sat 175 mm (s0050 163 / 140, s0016 158 / 128). No
  // controller beats the valve: a max error well below e_sat would mean the reference or the
  // margin is wrong.
  EXPECT_GT(e_sat_max, 0.02);
  EXPECT_GE(max_error, 0.8 * e_sat_max);
  EXPECT_LE(max_error, e_sat_max + 0.050);
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Study, CapacityLimitedSample,
                         ::testing::Values(ShortfallSample{"s0062-b0ed773d4db4"},
                                           ShortfallSample{"s0050-20bead651c87"},
                                           ShortfallSample{"s0016-29c0180cff99"}),
                         [](const ::testing::TestParamInfo<ShortfallSample>& p) {
                           return std::string(p.param.id).substr(0, 5);
                         });

}  // namespace

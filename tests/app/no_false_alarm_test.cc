// No false alarm (issue 7 part 4): every shipped fault-free scenario that runs a supervised
// controller (scenarios/*.toml, every type but passive and open_loop), every scenario of
// scenarios/faults/ with its fault moved past the end of the run, and the corners of the
// operability sweep's grid run their full duration through the CLI with zero `fault_detected`
// and `safe_state` events and the blocking valves open throughout. The list is globbed, so a
// new scenario is checked without editing this file. The four realistic scenarios also run with
// every other supervised controller type. Every run is shorter than ~6 s of CPU, so none is
// shortened. docs/faults.md §7.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/app/cli_util.h"

namespace {

namespace fs = std::filesystem;

const fs::path kScenarios = fs::path(AHCSIM_TESTDATA_DIR).parent_path().parent_path() / "scenarios";

struct Case {
  std::string name;
  fs::path scenario;
  std::string sets;
};

void PrintTo(const Case& c, std::ostream* out) {
  *out << c.name;
}

// The value of the first `key = "value"` line after the line `section` (TOML table header).
std::string TextAfter(const fs::path& file, const std::string& section, const std::string& key) {
  std::ifstream in(file);
  std::string line;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line.rfind("[", 0) == 0) inside = line.rfind(section, 0) == 0;
    if (!inside || line.rfind(key, 0) != 0) continue;
    const auto open = line.find('"'), close = line.find('"', open + 1);
    if (open != std::string::npos && close != std::string::npos)
      return line.substr(open + 1, close - open - 1);
  }
  return "";
}

// The fault a scenarios/faults/ file switches on: the X of its [faults.X] table.
std::string FaultOf(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  const std::string prefix = "[faults.";
  while (std::getline(in, line))
    if (line.rfind(prefix, 0) == 0)
      return line.substr(prefix.size(), line.find(']') - prefix.size());
  return "";
}

std::vector<fs::path> TomlFiles(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".toml") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::string TestName(std::string s) {
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

std::vector<Case> Cases() {
  std::vector<Case> out;
  for (const fs::path& f : TomlFiles(kScenarios)) {
    // Sweep files (a `base` scenario and a grid) have no [controller] table of their own.
    const std::string type = TextAfter(f, "[controller]", "type");
    if (type.empty() || type == "passive" || type == "open_loop") continue;
    out.push_back({TestName(f.stem().string()), f, ""});
  }
  for (const fs::path& f : TomlFiles(kScenarios / "faults")) {
    const std::string fault = FaultOf(f);
    if (fault.empty()) continue;
    // 1e6 s is the key's upper limit, far past every run's end: the fault never acts.
    out.push_back(
        {"faults_" + TestName(f.stem().string()), f, "--set faults." + fault + ".start_s=1e6"});
  }
  // The realistic impairment scenarios (docs/dob-ancc-plus.md §1) with every other supervised
  // controller type: a supervisor tuned on one controller's signals must hold for all (issue 17:
  // crane_realistic_sine with pid tripped valve_flow_mismatch at 1.59 s, dob_ancc at 1.13 s).
  for (const char* scenario : {"realistic_sine", "realistic_sea_state4", "crane_realistic_sine",
                               "crane_realistic_sea_state4"}) {
    const fs::path f = kScenarios / (std::string(scenario) + ".toml");
    const std::string own = TextAfter(f, "[controller]", "type");
    for (const char* type : {"pid", "dob_ancc", "dob_ancc_plus"})
      if (own != type)
        out.push_back(
            {std::string(scenario) + "_" + type, f, std::string("--set controller.type=") + type});
  }
  // The operability sweep (scenarios/operability_dob_ancc_vs_pid.toml: crane_jonswap, 80 s,
  // Hs 1..6 m x Tp 6..14 s, pid and dob_ancc): its most violent corners, where the valve
  // saturates and the cylinder hits its end stops.
  for (const char* type : {"pid", "dob_ancc"})
    for (const char* tp : {"6", "14"})
      out.push_back({std::string("operability_") + type + "_Hs6_Tp" + tp,
                     kScenarios / "crane_jonswap.toml",
                     std::string("--set run.duration_s=80 --set sea.Hs_m=6 --set sea.Tp_s=") + tp +
                         " --set controller.type=" + type});
  return out;
}

struct RunOutput {
  int status = -1;
  std::string err;
  nlohmann::json summary;
  bool supervised = false;
  double max_blocking = -1.0;
  double min_response_ratio = 1e9;  // valve_not_responding: trips below 0.3
  double max_flow_ratio = 0.0;      // valve_flow_mismatch: trips above 1
};

// Column index of `name` in the CSV header, −1 if absent.
int Column(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

RunOutput RunCase(const Case& c) {
  const fs::path dir = ahcsim::cli_test::FreshDir("nofalse", c.name);
  const ahcsim::cli_test::CliResult cli =
      ahcsim::cli_test::Ahcsim("run " + c.scenario.string() + " -q --set output.plots=false " +
                               c.sets + " -o " + dir.string());
  RunOutput r;
  r.status = cli.status;
  r.err = cli.err;
  if (fs::exists(dir / "summary.json")) std::ifstream(dir / "summary.json") >> r.summary;
  std::ifstream csv(dir / "timeseries.csv");
  std::string line, cell;
  std::getline(csv, line);
  std::vector<std::string> names;
  for (std::stringstream ss(line); std::getline(ss, cell, ',');) names.push_back(cell);
  const int time = Column(names, "time"), blocking = Column(names, "blocking_valve");
  const int response = Column(names, "ctrl_sup_valve_response_ratio");
  const int flow = Column(names, "ctrl_sup_flow_check_ratio");
  r.supervised = Column(names, "ctrl_sup_mode") >= 0 && response >= 0 && flow >= 0;
  while (std::getline(csv, line)) {
    std::vector<double> row;
    for (std::stringstream ss(line); std::getline(ss, cell, ',');) row.push_back(std::stod(cell));
    if (blocking >= 0) r.max_blocking = std::max(r.max_blocking, row[blocking]);
    if (!r.supervised || row[time] < 1.0) continue;  // the valve checks arm at 1 s
    r.min_response_ratio = std::min(r.min_response_ratio, row[response]);
    r.max_flow_ratio = std::max(r.max_flow_ratio, row[flow]);
  }
  fs::remove_all(dir);
  return r;
}

class NoFalseAlarm : public ::testing::TestWithParam<Case> {};

TEST_P(NoFalseAlarm, FullRunWithoutFaultDetectsNothing) {
  const Case& c = GetParam();
  const RunOutput r = RunCase(c);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.summary.at("complete").get<bool>());
  ASSERT_TRUE(r.supervised) << c.name << ": no supervisor columns; the check would be vacuous";
  std::printf(
      "%s: %s s, min valve response ratio %.3f (trips < 0.3), max flow ratio %.3f "
      "(trips > 1)\n",
      c.name.c_str(), r.summary.at("sim_time_s").dump().c_str(), r.min_response_ratio,
      r.max_flow_ratio);
  std::string detected;
  for (const auto& e : r.summary.at("events"))
    if (e.at("type") == "fault_detected")
      detected += "\n  t = " + e.at("time_s").dump() + ": " + e.at("detail").get<std::string>();
  EXPECT_EQ(r.summary.at("event_counts").at("fault_detected").get<int>(), 0) << detected;
  EXPECT_EQ(r.summary.at("event_counts").at("safe_state").get<int>(), 0);
  EXPECT_EQ(r.max_blocking, 0.0) << "the blocking valves closed";
}

INSTANTIATE_TEST_SUITE_P(Shipped, NoFalseAlarm, ::testing::ValuesIn(Cases()),
                         [](const ::testing::TestParamInfo<Case>& p) { return p.param.name; });

// The other side of the same trade: with the realistic sensors (noise, quantised stroke with a
// differentiated rate, 200 Hz, 20 ms MRU delay, 15 Hz spool) the noise-gated valve checks still
// catch a stuck spool, at the moments of the study's fault cases and in the sea. Measured
// (docs/faults.md §6): 0.35–0.68 s in these four cases; bound 1.0 s.
TEST(NoFalseAlarmButDetection, RealisticSensorsStillCatchAStuckValve) {
  struct Stuck {
    const char* scenario;
    const char* start_s;
  };
  for (const Stuck& c :
       {Stuck{"realistic_sine", "21"}, Stuck{"realistic_sine", "25"},
        Stuck{"realistic_sea_state4", "26.8"}, Stuck{"realistic_sea_state4", "60"}}) {
    const double start = std::stod(c.start_s);
    const RunOutput r = RunCase({"stuck_" + std::string(c.scenario) + "_" + TestName(c.start_s),
                                 kScenarios / (std::string(c.scenario) + ".toml"),
                                 "--set faults.valve_stuck.start_s=" + std::string(c.start_s) +
                                     " --set run.duration_s=" + std::to_string(start + 8.0)});
    ASSERT_EQ(r.status, 0) << r.err;
    const auto& f = r.summary.at("faults").at(0);
    ASSERT_FALSE(f.at("detected_s").is_null()) << c.scenario << " at " << c.start_s;
    const std::string detector = f.at("detector").get<std::string>();
    const double latency = f.at("detection_latency_s").get<double>();
    std::printf("stuck valve, %s at %s s: %s after %.3f s\n", c.scenario, c.start_s,
                detector.c_str(), latency);
    EXPECT_TRUE(detector == "valve_not_responding" || detector == "valve_flow_mismatch")
        << detector;
    EXPECT_LE(latency, 1.0) << c.scenario << " at " << c.start_s;
    EXPECT_EQ(r.summary.at("event_counts").at("end_stop").get<int>(), 0);
  }
}

// The glob found the shipped scenarios (the list above cannot silently be empty): 14 supervised
// ones in scenarios/, 7 in scenarios/faults/, 4 sweep corners when this was written.
TEST(NoFalseAlarmList, CoversTheShippedScenarios) {
  const std::vector<Case> cases = Cases();
  EXPECT_GE(cases.size(), 25u);
  const auto has = [&](const std::string& n) {
    return std::any_of(cases.begin(), cases.end(), [&](const Case& c) { return c.name == n; });
  };
  EXPECT_TRUE(has("realistic_sea_state4"));
  EXPECT_TRUE(has("crane_sea_state4"));
  EXPECT_TRUE(has("faults_valve_stuck"));
  EXPECT_FALSE(has("paper_sine_passive"));
  EXPECT_FALSE(has("bench_spool_sine"));
  EXPECT_FALSE(has("operability_dob_ancc_vs_pid"));
}

}  // namespace

// The full-crane Monte Carlo set (scenarios/montecarlo_crane_realistic_sine.toml,
// docs/robustness.md "Full crane: what the tail is made of") cut down for CI: the shipped
// distributions and design seed, 10 samples instead of 200, 40 s runs (metrics over the last 20 s,
// two sine periods). About 25 CPU-seconds. With the gas spring charged for each sample's payload,
// no sample is capacity-limited and the percentiles are pinned, so a change that moves the tail
// shows here.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "cli_util.h"

namespace {

using namespace ahcsim::cli_test;

const fs::path kSource = fs::path(AHCSIM_TESTDATA_DIR).parent_path().parent_path();

// The shipped file with the base as an absolute path, 10 samples and 40 s runs.
fs::path CutDownCraneSweep(const fs::path& dir) {
  std::string text = Slurp(kSource / "scenarios/montecarlo_crane_realistic_sine.toml");
  const auto swap = [&text](const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  };
  swap("base = \"crane_realistic_sine.toml\"",
       "base = \"" + (kSource / "scenarios/crane_realistic_sine.toml").string() + "\"");
  swap("count = 200", "count = 10");
  swap("[set]\n", "[set]\nrun.duration_s = 40.0\n");
  fs::create_directories(dir);
  const fs::path file = dir / "montecarlo_crane_ci.toml";
  std::ofstream(file) << text;
  return file;
}

// percentiles.csv => the row of `column` in the cell "all", by header name.
std::map<std::string, double> Percentiles(const fs::path& csv, const std::string& column) {
  const auto rows = CsvRows(csv);
  for (std::size_t r = 1; r < rows.size(); ++r) {
    if (rows[r].size() < 2 || rows[r][1] != column) continue;
    std::map<std::string, double> out;
    for (std::size_t c = 2; c < rows[0].size() && c < rows[r].size(); ++c)
      out[rows[0][c]] = rows[r][c].empty() ? -1.0 : std::stod(rows[r][c]);
    return out;
  }
  ADD_FAILURE() << "no row for " << column;
  return {};
}

TEST(MonteCarloCraneSet, CutDownSineHoldsItsMeasuredPercentiles) {
  const fs::path dir = FreshDir("mccrane", "sine");
  const fs::path sweep = CutDownCraneSweep(dir);
  const CliResult run = Ahcsim("sweep " + sweep.string() + " -j 2 -q -o " + (dir / "out").string());
  ASSERT_EQ(run.status, 0) << run.err;
  const fs::path table = dir / "out" / "percentiles.csv";
  const auto err = Percentiles(table, "max_tracking_error_m");
  const auto eff = Percentiles(table, "compensation_efficiency_rms");
  EXPECT_EQ(err.at("ok_cases"), 10);
  // Measured on this cut (docs/robustness.md, "CI"): max error P50 20.6 mm, P95 31.6 mm,
  // σ-efficiency P5 0.9925. With the gas pre-charge left at the 50 t value (main before this set
  // change) the same cut of the set gave P95 311 mm: 2 of 10 samples capacity-limited. Bands
  // ±10 % on the errors and ±0.002 on the efficiency: the runs are deterministic, the bands
  // leave room for another compiler's rounding, and a change that moves the tail by more shows.
  EXPECT_NEAR(err.at("p50"), 0.0206, 0.0021);
  EXPECT_NEAR(err.at("p95"), 0.0316, 0.0032);
  EXPECT_NEAR(eff.at("p5"), 0.9925, 0.002);
  // Every sample within the valve's loaded capacity (flow margin > 0; min 0.061 measured) and
  // the valve (almost) never saturated: the error left is the controller's, not the plant's limit.
  EXPECT_GT(Percentiles(table, "flow_margin").at("min"), 0.0);
  EXPECT_LT(Percentiles(table, "valve_saturation_fraction").at("max"), 1e-3);  // measured 0
  // No false alarm and no end stop on this fault-free set.
  EXPECT_EQ(Percentiles(table, "fault_detected_events").at("max"), 0);
  EXPECT_EQ(Percentiles(table, "end_stop_events_after_settle").at("max"), 0);
  fs::remove_all(dir);
}

}  // namespace

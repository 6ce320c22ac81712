// The source study's claims as regression targets (issue 3), run end to end through the CLI on
// the shipped scenarios. Values are asserted as measured; the targets are the study's.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/app/cli_util.h"

namespace {

namespace fs = std::filesystem;

struct ScenarioOutput {
  nlohmann::json summary;
  std::map<std::string, std::vector<double>> columns;
};

// Runs a scenario (with --set overrides) and loads summary.json and timeseries.csv.
ScenarioOutput RunScenario(const std::string& scenario, const std::string& sets = "") {
  static int counter = 0;
  const fs::path dir = ahcsim::cli_test::FreshDir("paper", std::to_string(counter++));
  const std::string args = "run scenarios/" + scenario + ".toml -q " + sets + " -o " + dir.string();
  const ahcsim::cli_test::CliResult cli = ahcsim::cli_test::Ahcsim(args);
  EXPECT_EQ(cli.status, 0) << args << "\n" << cli.err;
  ScenarioOutput r;
  std::ifstream(dir / "summary.json") >> r.summary;
  r.columns = ahcsim::cli_test::ReadCsvColumns(dir / "timeseries.csv");
  fs::remove_all(dir);
  return r;
}

double Metric(const ScenarioOutput& r, const char* key) {
  return r.summary.at(key).get<double>();
}

// Pressures stay physical: above the vapour-pressure floor (the anti-cavitation valve feeds
// below 0.1 MPa, so a small undershoot is possible, never a large negative) and below the relief
// setting plus the relief valve's pressure override (25 MPa + 2 MPa). Any relief or makeup flow
// in the record must appear in `events`.
void ExpectPhysicalPressures(const ScenarioOutput& r, const std::string& name) {
  for (const char* col : {"P_i_Pa", "P_o_Pa"}) {
    const auto& p = r.columns.at(col);
    EXPECT_GT(*std::min_element(p.begin(), p.end()), -0.1e6) << name << " " << col;
    EXPECT_LT(*std::max_element(p.begin(), p.end()), 27e6) << name << " " << col;
  }
  const auto& counts = r.summary.at("event_counts");
  const auto& relief = r.columns.at("Q_relief_m3_per_s");
  const auto& makeup = r.columns.at("Q_anticav_m3_per_s");
  if (*std::max_element(relief.begin(), relief.end()) > 0) {
    EXPECT_GT(counts.at("relief").get<int>(), 0) << name;
  }
  if (*std::max_element(makeup.begin(), makeup.end()) > 0) {
    EXPECT_GT(counts.at("cavitation").get<int>(), 0) << name;
  }
}

TEST(PaperTargets, SineDobAnccMeetsEfficiencyAndErrorAndPidIsAtLeastTwiceWorse) {
  const ScenarioOutput dob = RunScenario("paper_sine_dob_ancc");
  const ScenarioOutput pid = RunScenario("paper_sine_pid");
  EXPECT_GE(Metric(dob, "compensation_efficiency"), 0.95);
  EXPECT_LE(Metric(dob, "max_tracking_error_m"), 0.035);
  EXPECT_GE(Metric(pid, "max_tracking_error_m"), 2.0 * Metric(dob, "max_tracking_error_m"));
  std::printf("sine: DOB-ANCC eff %.4f max err %.4f m; PID eff %.4f max err %.4f m\n",
              Metric(dob, "compensation_efficiency"), Metric(dob, "max_tracking_error_m"),
              Metric(pid, "compensation_efficiency"), Metric(pid, "max_tracking_error_m"));
  ExpectPhysicalPressures(dob, "paper_sine_dob_ancc");
  ExpectPhysicalPressures(pid, "paper_sine_pid");
}

TEST(PaperTargets, RandomDobAnccMeetsBothEfficiencies) {
  const ScenarioOutput dob = RunScenario("paper_random_dob_ancc");
  EXPECT_GE(Metric(dob, "compensation_efficiency"), 0.90);
  EXPECT_GE(Metric(dob, "compensation_efficiency_rms"), 0.90);
  ExpectPhysicalPressures(dob, "paper_random_dob_ancc");
  const ScenarioOutput pid = RunScenario("paper_random_pid");
  ExpectPhysicalPressures(pid, "paper_random_pid");
}

TEST(PaperTargets, PassivePayloadFollowsTheVessel) {
  const ScenarioOutput passive = RunScenario("paper_sine_passive");
  // About zero: the payload heaves with the vessel (within 5% of the tip's peak-to-peak).
  EXPECT_NEAR(Metric(passive, "compensation_efficiency"), 0.0, 0.05);
  ExpectPhysicalPressures(passive, "paper_sine_passive");
}

// Mean over the last `window_s` (whole wave cycles) of a column: b̂1 swings within each cycle
// (adaptation time constant m/(√η1 |ẋ_p|) ≈ 0.4 s, docs/dob-ancc.md §7), so cycle means are
// what moves toward the truth.
double TailMean(const ScenarioOutput& r, const char* column, double window_s) {
  const auto& t = r.columns.at("time");
  const auto& v = r.columns.at(column);
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] > t.back() - window_s) sum += v[i], ++n;
  return sum / n;
}

TEST(PaperTargets, AdaptiveViscousEstimateMovesTowardTheTruePlantFromBothSides) {
  // True b1 = 5000 N·s/m; estimates start at 0 and at 20000. The cycle mean also carries the
  // Coulomb friction's projection on the velocity regressor, 4F_c/(π·ẋ_max) ≈ 1350 N·s/m.
  // The observer is off here: with it on, b̂1 and Δ̂ share a neutral direction (Δ̂ absorbs any
  // b̂1 error) and the pair drifts (measured: from 0 the mean ends at 9763) — see the README.
  const double b1_true = 5000.0;
  for (const double start : {0.0, 20000.0}) {
    const ScenarioOutput r = RunScenario(
        "paper_sine_dob_ancc",
        "--set controller.dob_ancc.observer=false --set controller.dob_ancc.b1_initial_N_s_per_m=" +
            std::to_string(start));
    const double mean = TailMean(r, "ctrl_b1_hat_N_s_per_m", 20.0);
    EXPECT_LT(std::abs(mean - b1_true), 0.7 * std::abs(start - b1_true)) << "start " << start;
    std::printf("b1_hat from %.0f: last-20-s mean %.0f (true %.0f)\n", start, mean, b1_true);
  }
}

TEST(PaperTargets, ObserverOffWorsensTrackingWithStribeckFriction) {
  const ScenarioOutput on = RunScenario("paper_sine_dob_ancc");
  const ScenarioOutput off =
      RunScenario("paper_sine_dob_ancc", "--set controller.dob_ancc.observer=false");
  // "Measurably": at least 20% larger RMS error without the observer.
  EXPECT_GT(Metric(off, "rms_tracking_error_m"), 1.2 * Metric(on, "rms_tracking_error_m"));
  std::printf("observer on: rms %.5f m, max %.5f m; off: rms %.5f m, max %.5f m\n",
              Metric(on, "rms_tracking_error_m"), Metric(on, "max_tracking_error_m"),
              Metric(off, "rms_tracking_error_m"), Metric(off, "max_tracking_error_m"));
}

}  // namespace

// A run that diverges (issue 7): exit status 3, one line with the time and the cause, and the
// outputs so far kept: summary.json "complete": false with the events leading up to it, and a
// timeseries.csv that reads back whole.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "../render/render_test_util.h"
#include "tests/app/cli_expect.h"

namespace ahcsim::render_test {
namespace {

TEST(Divergence, StopsWithStatus3AndKeepsReadableOutputs) {
  const fs::path dir = FreshDir("divergence");
  // A huge valve flow gain wide open, tiny dead volumes and no relief or makeup valves: the step
  // passes the load-time check at mid-stroke, then the piston reaches the end of its stroke, the
  // oil spring stiffens without bound and the pressures run away within a second.
  const CliResult r = Ahcsim(
      "run scenarios/bench_spool_sine.toml -q --set controller.open_loop.amplitude=1"
      " --set plant.k_v=1 --set plant.V_o_dead_m3=1e-7 --set plant.V_i_dead_m3=1e-7"
      " --set plant.relief_enabled=0 --set plant.anticav_enabled=0 -o " +
      dir.string());
  cli_test::ExpectOneLineExit(r, 3, "diverged at t = ");
  EXPECT_NE(r.err.find(" Pa is beyond 1e9 Pa"), std::string::npos) << r.err;  // the cause

  const auto summary = cli_test::StoppedRunSummary(dir, false, 10.0);
  const double t_s = summary.at("sim_time_s").get<double>();
  const auto& events = summary.at("events");
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.back().at("type"), "divergence");
  EXPECT_NEAR(events.back().at("time_s").get<double>(), t_s, 1e-12);
  // On the way the pressures left their physical bounds: recorded before the stop.
  EXPECT_GE(summary.at("event_counts").at("pressure_bound").get<int>(), 1);
  EXPECT_EQ(summary.at("event_counts").at("divergence").get<int>(), 1);

  // Every row has the header's width and finite numbers, and the rows end at the stop.
  std::ifstream csv(dir / "timeseries.csv");
  std::string header;
  std::getline(csv, header);
  const auto columns = std::count(header.begin(), header.end(), ',') + 1;
  int rows = 0;
  double last_time_s = -1;
  for (std::string line; std::getline(csv, line); ++rows) {
    ASSERT_EQ(std::count(line.begin(), line.end(), ',') + 1, columns) << "row " << rows;
    std::stringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');)
      ASSERT_TRUE(std::isfinite(std::stod(f))) << "row " << rows << ": " << f;
    last_time_s = std::stod(line.substr(0, line.find(',')));
  }
  EXPECT_GT(rows, 1);
  EXPECT_LE(last_time_s, t_s);
  EXPECT_GT(last_time_s, t_s - 0.01 - 1e-9);  // the last 100 Hz row before the stop
  EXPECT_FALSE(fs::exists(dir / "timeseries.csv.partial"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ahcsim::render_test

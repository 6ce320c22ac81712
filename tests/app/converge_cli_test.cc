// `ahcsim converge` end to end (docs/convergence.md): the order it reports on a case whose order
// is known, its outputs, the rates it holds, and its exit statuses.
#include <gtest/gtest.h>
#include <lodepng.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "app/build.h"
#include "converge/levels.h"
#include "tests/app/cli_expect.h"
#include "tests/app/cli_util.h"

namespace {

namespace fs = std::filesystem;
using namespace ahcsim::cli_test;  // Ahcsim, CliResult, Slurp

fs::path FreshDir(const std::string& name) {
  return ahcsim::cli_test::FreshDir("converge", name);
}
using Json = nlohmann::json;

const Json* Metric(const Json& converge, const std::string& name) {
  for (const Json& m : converge["metrics"])
    if (m["name"] == name) return &m;
  return nullptr;
}

// The AHC-1DOF locked-valve benchmark (valve closed, the payload on the oil column, vessel heave
// -cos, 20 s): MuJoCo's semi-implicit Euler is first order in dt, and so is the metrics' sum over
// the macro steps (a rectangle rule over a window that includes both ends), so the RMS error and
// the sigma efficiency converge at p = 1. Measured: 1.00 for both triples.
TEST(ConvergeCli, RecoversFirstOrderOnTheLockedValveBenchmark) {
  const fs::path dir = FreshDir("order");
  const CliResult r =
      Ahcsim("converge scenarios/bench_locked_valve.toml --factors 1,2,4,8 -o " + dir.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const Json j = Json::parse(Slurp(dir / "converge.json"));
  EXPECT_EQ(j["verdict"], "converged");
  for (const char* name : {"rms_tracking_error_m", "compensation_efficiency_rms"}) {
    const Json* m = Metric(j, name);
    ASSERT_NE(m, nullptr) << name;
    ASSERT_EQ((*m)["orders"].size(), 2u) << name;
    for (const Json& o : (*m)["orders"]) {
      ASSERT_TRUE(o["order"].is_number()) << name << ": " << o["note"];
      EXPECT_NEAR(o["order"].get<double>(), 1.0, 0.2) << name;
    }
    // Richardson removes the first-order term: the values extrapolated from (dt, dt/2, dt/4) and
    // from (dt/2, dt/4, dt/8) agree far better than the two finest levels do.
    const double e1 = (*m)["orders"][0]["extrapolated"].get<double>();
    const double e2 = (*m)["orders"][1]["extrapolated"].get<double>();
    const double finest_change = std::fabs((*m)["changes"][2].get<double>());
    EXPECT_GT(finest_change, 0) << name;
    EXPECT_LT(std::fabs(e1 - e2), 0.1 * finest_change) << name;
  }
  // The printed table has the metric with its order.
  EXPECT_NE(r.out.find("rms_tracking_error_m"), std::string::npos) << r.out;
  // Every metric the run writes has a stated tolerance, not the default.
  for (const Json& m : j["metrics"])
    EXPECT_EQ(m["tolerance"]["reason"].get<std::string>().find("not in the tolerance table"),
              std::string::npos)
        << m["name"];
  // Each level ran at its step, in its own folder.
  ASSERT_EQ(j["levels"].size(), 4u);
  const double dt[] = {1e-3, 5e-4, 2.5e-4, 1.25e-4};
  for (int i = 0; i < 4; ++i) {
    EXPECT_DOUBLE_EQ(j["levels"][i]["timestep_s"].get<double>(), dt[i]);
    const Json level = Json::parse(
        Slurp(dir / ahcsim::converge::LevelFolder(j["levels"][i]["factor"]) / "summary.json"));
    EXPECT_EQ(level["steps"].get<long>(), std::lround(20.0 / dt[i]) + 1);
  }
  // The plot: two stacked 900 x 380 charts.
  std::vector<unsigned char> rgb;
  unsigned w = 0, h = 0;
  ASSERT_EQ(lodepng::decode(rgb, w, h, (dir / "converge.png").string(), LCT_RGB, 8), 0u);
  EXPECT_EQ(w, 900u);
  EXPECT_EQ(h, 760u);
}

// A case that does not converge at 1 ms: the study's sine with DOB-ANCC. Its tracking error is
// millimetres, and the first-order integration error of semi-implicit Euler (the stroke lags
// its reference by about v·dt/2, ~1 mm at the sine's 1.9 m/s) moves the max error by about
// 1 mm between dt and dt/4, twice its tolerance (5% + 0.2 mm). The step is pinned so that a
// finer default cannot make the case pass.
TEST(ConvergeCli, ExitsWith4WhenAMetricMovesBeyondItsTolerance) {
  const fs::path dir = FreshDir("exceeds");
  const CliResult r = Ahcsim(
      "converge scenarios/paper_sine_dob_ancc.toml --factors 1,4 --quiet --set "
      "run.timestep_s=0.001 --set run.duration_s=40 -o " +
      dir.string());
  ASSERT_EQ(r.status, 4) << r.err;
  EXPECT_NE(r.err.find("max_tracking_error_m: changes by"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("not converged"), std::string::npos) << r.err;
  const Json j = Json::parse(Slurp(dir / "converge.json"));
  EXPECT_EQ(j["verdict"], "not converged");
  EXPECT_EQ(j["exit_status"], 4);
  const Json* max_error = Metric(j, "max_tracking_error_m");
  ASSERT_NE(max_error, nullptr);
  EXPECT_FALSE((*max_error)["within_tolerance"].get<bool>());
  const double change = std::fabs((*max_error)["changes"][0].get<double>());
  EXPECT_GT(change, 1.5 * (*max_error)["tolerance"]["allowed"].get<double>());
  EXPECT_LT(change, 2e-3);  // an integration error of the order v·dt, not a different motion
  // The plot is still drawn for a failing study.
  EXPECT_TRUE(fs::exists(dir / "converge.png"));
}

// A sensor sampled every macro step (rate_hz = 0) stays at the base level's rate; explicit rates
// and the controller's are absolute already and pass unchanged.
TEST(ConvergeLevels, SensorsSampledEveryStepKeepTheBaseRate) {
  const ahcsim::Scenario base =
      ahcsim::LoadScenarioFile("scenarios/bench_locked_valve.toml", {"sensors.stroke.rate_hz=500"});
  std::vector<std::string> sets{"sensors.stroke.rate_hz=500"};
  for (const std::string& s : ahcsim::converge::LevelOverrides(base, 4)) sets.push_back(s);
  const ahcsim::Scenario level =
      ahcsim::LoadScenarioFile("scenarios/bench_locked_valve.toml", sets);
  EXPECT_DOUBLE_EQ(level.Number("run.timestep_s"), 2.5e-4);
  EXPECT_DOUBLE_EQ(level.Number("sensors.mru.rate_hz"), 1000);
  EXPECT_DOUBLE_EQ(level.Number("sensors.pressure.rate_hz"), 1000);
  EXPECT_DOUBLE_EQ(level.Number("sensors.stroke.rate_hz"), 500);
  EXPECT_DOUBLE_EQ(level.Number("controller.rate_hz"), 1000);
  EXPECT_FALSE(level.Flag("output.plots"));
  const ahcsim::SimulationConfig c = ahcsim::BuildSimulationConfig(level);
  EXPECT_DOUBLE_EQ(c.sensors.mru.rate_hz, 1000);
  EXPECT_DOUBLE_EQ(c.timestep_s, 2.5e-4);
}

TEST(ConvergeLevels, FactorsAreIncreasingWholeNumbers) {
  std::string error;
  EXPECT_EQ(ahcsim::converge::ParseFactors("1,2,4", &error), (std::vector<int>{1, 2, 4}));
  EXPECT_EQ(ahcsim::converge::ParseFactors("2,3", &error), (std::vector<int>{2, 3}));
  for (const char* bad : {"1", "1,1", "4,2", "1,x", "1,2.5", "0,1", "1,,2", "", "1,2000"}) {
    error.clear();
    EXPECT_TRUE(ahcsim::converge::ParseFactors(bad, &error).empty()) << bad;
    EXPECT_NE(error.find("--factors"), std::string::npos) << bad;
    EXPECT_NE(error.find("valid:"), std::string::npos) << bad;
  }
}

using BadConverge = BadCommand;

class ConvergeRefuses : public ::testing::TestWithParam<BadConverge> {};

TEST_P(ConvergeRefuses, WithStatus2OneLineAndNoOutput) {
  ExpectRefusedWritingNothing("converge " + GetParam().args, GetParam().expected, FreshDir("bad"));
}

INSTANTIATE_TEST_SUITE_P(
    BadInputs, ConvergeRefuses,
    ::testing::Values(
        BadConverge{"scenarios/bench_locked_valve.toml --factors 1,x",
                    "--factors: '1,x': 'x' is not a whole number (valid: 2 to 8"},
        BadConverge{"scenarios/bench_locked_valve.toml --set plant.beta_Pa=-1",
                    "plant.beta_Pa: -1 is out of range (0, 1e11]"},
        BadConverge{"scenarios/does_not_exist.toml", "does_not_exist.toml"},
        // 300 Hz divides no step of 1 ms: refused at the first level, before anything runs.
        BadConverge{"scenarios/bench_locked_valve.toml --set output.rate_hz=300",
                    "output.rate_hz: 300 Hz must divide the step rate 1000 Hz into a whole number "
                    "of steps (converge level dt)"}),
    [](const ::testing::TestParamInfo<BadConverge>& param_info) {
      return "Case" + std::to_string(param_info.index);
    });

}  // namespace

// End-to-end: the ahcsim binary as a user runs it. Outputs, determinism and refusals.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/app/cli_expect.h"
#include "tests/app/cli_util.h"

namespace {

namespace fs = std::filesystem;
using namespace ahcsim::cli_test;  // Ahcsim, CliResult, Slurp

fs::path FreshDir(const std::string& name) {
  return ahcsim::cli_test::FreshDir("cli", name);
}

TEST(Cli, RunWritesTimeseriesAndSummaryWithContractColumns) {
  const fs::path dir = FreshDir("columns");
  const CliResult r = Ahcsim("run scenarios/bench_spool_sine.toml --quiet -o " + dir.string());
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream csv(dir / "timeseries.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("time,", 0), 0u);
  for (const char* col :
       {"x_p_m", "v_p_m_per_s", "P_i_Pa", "P_o_Pa", "x_v", "x_h_m", "payload_z_m"})
    EXPECT_NE(header.find(std::string(",") + col + ","), std::string::npos) << col;
  // 10 s at 100 Hz: rows at t = 0, 0.01, ..., 10.
  int rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_EQ(rows, 1001);
  const std::string summary = Slurp(dir / "summary.json");
  for (const char* key : {"\"compensation_efficiency\"", "\"peak_pressure_Pa\"",
                          "\"realtime_factor\"", "\"events\"", "\"complete\": true"})
    EXPECT_NE(summary.find(key), std::string::npos) << key;
  EXPECT_FALSE(fs::exists(dir / "timeseries.csv.partial"));
}

TEST(Cli, SameScenarioTwiceGivesByteIdenticalTimeseries) {
  const fs::path a = FreshDir("det_a"), b = FreshDir("det_b");
  ASSERT_EQ(Ahcsim("run scenarios/bench_locked_valve.toml -q -o " + a.string()).status, 0);
  ASSERT_EQ(Ahcsim("run scenarios/bench_locked_valve.toml -q -o " + b.string()).status, 0);
  const std::string ca = Slurp(a / "timeseries.csv");
  EXPECT_GT(ca.size(), 1000u);
  EXPECT_EQ(ca, Slurp(b / "timeseries.csv"));
}

TEST(Cli, OutputRateSetsTheRowCount) {
  const fs::path dir = FreshDir("rate");
  ASSERT_EQ(
      Ahcsim("run scenarios/bench_spool_sine.toml -q --set output.rate_hz=10 -o " + dir.string())
          .status,
      0);
  std::ifstream csv(dir / "timeseries.csv");
  int lines = 0;
  for (std::string line; std::getline(csv, line);) ++lines;
  EXPECT_EQ(lines, 1 + 101);
}

using BadInput = BadCommand;

class CliRefuses : public ::testing::TestWithParam<BadInput> {};

TEST_P(CliRefuses, WithStatus2TheKeyNamedAndNoOutput) {
  ExpectRefusedWritingNothing(GetParam().args, GetParam().expected, FreshDir("bad"));
}

INSTANTIATE_TEST_SUITE_P(
    BadInputs, CliRefuses,
    ::testing::Values(
        BadInput{"run scenarios/bench_spool_sine.toml --set plant.beta_Pa=-1",
                 "plant.beta_Pa: -1 is out of range (0, 1e11]"},
        BadInput{"run scenarios/bench_spool_sine.toml --set controller.tpye=pid",
                 "did you mean controller.type?"},
        BadInput{"run scenarios/bench_spool_sine.toml --set run.duration_s=abc", "run.duration_s"},
        BadInput{"run scenarios/bench_spool_sine.toml --set plant.A_o_m2=0.05", "A_o_m2"},
        BadInput{"run scenarios/bench_spool_sine.toml --set controller.rate_hz=300",
                 "controller.rate_hz"},
        BadInput{"run scenarios/bench_spool_sine.toml --set output.rate_hz=300", "output.rate_hz"},
        BadInput{"run scenarios/bench_spool_sine.toml --set run.model=nosuch.xml", "nosuch.xml"},
        BadInput{"run scenarios/does_not_exist.toml", "does_not_exist.toml"}),
    [](const ::testing::TestParamInfo<BadInput>& param_info) {
      // A readable test name from the offending key or file.
      std::string name;
      for (char c : param_info.param.expected.substr(0, 24))
        name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
      return name + "_" + std::to_string(param_info.index);
    });

TEST(Cli, InfoListsThePluginAndItsAttributes) {
  const fs::path out =
      fs::temp_directory_path() / ("ahcsim_info_" + std::to_string(::getpid()) + ".txt");
  ASSERT_EQ(std::system((std::string(AHCSIM_BINARY) + " info > " + out.string()).c_str()), 0);
  const std::string info = Slurp(out);
  EXPECT_NE(info.find("hydraulic.cylinder"), std::string::npos);
  EXPECT_NE(info.find("beta_Pa"), std::string::npos);
  EXPECT_NE(info.find("MuJoCo 2.2.2"), std::string::npos);
}

}  // namespace

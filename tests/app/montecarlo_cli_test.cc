// End-to-end Monte Carlo sweeps (docs/sweep.md, "Monte Carlo"): the percentile and sensitivity
// tables against an independent computation from results.csv, the CDF and sensitivity plots,
// one sample re-run from its id, and shards merged equal to the unsharded run.
#include <gtest/gtest.h>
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
#include <vector>

#include "tests/app/cli_util.h"

namespace {

namespace fs = std::filesystem;
using ahcsim::cli_test::CsvRows;
using ahcsim::cli_test::Slurp;

// The exit status only (stderr not shown).
int Ahcsim(const std::string& args) {
  return ahcsim::cli_test::Ahcsim(args).status;
}

fs::path FreshDir(const std::string& name) {
  return ahcsim::cli_test::FreshDir("mc", name);
}

const std::string kSweep = std::string(AHCSIM_TESTDATA_DIR) + "/sweep/montecarlo_small.toml";

std::size_t Column(const std::vector<std::string>& header, const std::string& name) {
  const auto it = std::find(header.begin(), header.end(), name);
  EXPECT_NE(it, header.end()) << name;
  return static_cast<std::size_t>(it - header.begin());
}

// Hyndman–Fan type 7, written again here from its definition.
double Type7(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const double h = (static_cast<double>(v.size()) - 1) * p;
  const std::size_t i = static_cast<std::size_t>(h);
  return i + 1 < v.size() ? v[i] + (h - static_cast<double>(i)) * (v[i + 1] - v[i]) : v.back();
}

class MonteCarloCli : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    whole_ = new fs::path(FreshDir("whole"));
    status_ = Ahcsim("sweep " + kSweep + " -j 2 -q -o " + whole_->string());
  }
  static void TearDownTestSuite() {
    fs::remove_all(*whole_);
    delete whole_;
  }
  static fs::path* whole_;
  static int status_;
};
fs::path* MonteCarloCli::whole_ = nullptr;
int MonteCarloCli::status_ = -1;

TEST_F(MonteCarloCli, PercentilesMatchAnIndependentComputationFromResultsCsv) {
  ASSERT_EQ(status_, 0);
  const auto rows = CsvRows(*whole_ / "results.csv");
  ASSERT_EQ(rows.size(), 13u);  // 2 controllers × 6 samples
  const std::size_t ctrl = Column(rows[0], "controller.type"),
                    err = Column(rows[0], "max_tracking_error_m"),
                    margin = Column(rows[0], "flow_margin"), kv = Column(rows[0], "plant.k_v"),
                    status = Column(rows[0], "status");
  std::vector<double> pid_err;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i][status], "ok") << i;
    EXPECT_FALSE(rows[i][margin].empty()) << "flow margin of row " << i;
    EXPECT_FALSE(rows[i][kv].empty());
    if (rows[i][ctrl] == "pid") pid_err.push_back(std::stod(rows[i][err]));
  }
  ASSERT_EQ(pid_err.size(), 6u);
  const auto p = CsvRows(*whole_ / "percentiles.csv");
  ASSERT_GT(p.size(), 2u);
  const std::size_t cell = Column(p[0], "cell"), column = Column(p[0], "column"),
                    p5 = Column(p[0], "p5"), p50 = Column(p[0], "p50"), p95 = Column(p[0], "p95"),
                    max = Column(p[0], "max"), n = Column(p[0], "n");
  bool found = false;
  for (const auto& row : p) {
    if (row[cell] != "controller.type=pid" || row[column] != "max_tracking_error_m") continue;
    found = true;
    EXPECT_EQ(row[n], "6");
    EXPECT_NEAR(std::stod(row[p5]), Type7(pid_err, 0.05), 1e-15);
    EXPECT_NEAR(std::stod(row[p50]), Type7(pid_err, 0.50), 1e-15);
    EXPECT_NEAR(std::stod(row[p95]), Type7(pid_err, 0.95), 1e-15);
    EXPECT_EQ(std::stod(row[max]), *std::max_element(pid_err.begin(), pid_err.end()));
  }
  EXPECT_TRUE(found);
  // Sensitivity: a row per cell, column and numeric sampled key (k_v, P_s, seed, Hs).
  const auto s = CsvRows(*whole_ / "sensitivity.csv");
  std::size_t pid_rows = 0;
  for (const auto& row : s)
    if (row[0] == "controller.type=pid" && row[1] == "max_tracking_error_m") ++pid_rows;
  EXPECT_EQ(pid_rows, 4u);
  const auto j = nlohmann::json::parse(Slurp(*whole_ / "montecarlo.json"));
  EXPECT_EQ(j["cells"].size(), 2u);
  const auto& ranked = j["cells"][0]["sensitivity"]["max_tracking_error_m"];
  ASSERT_EQ(ranked.size(), 4u);
  for (std::size_t i = 1; i < ranked.size(); ++i)
    EXPECT_GE(std::abs(ranked[i - 1]["rho"].get<double>()),
              std::abs(ranked[i]["rho"].get<double>()));
  for (const char* png : {"cdf_max_tracking_error_m.png", "cdf_flow_margin.png",
                          "sensitivity_max_tracking_error_m.png"})
    EXPECT_GT(fs::file_size(*whole_ / png), 2000u) << png;
}

TEST_F(MonteCarloCli, OneSampleRerunFromItsIdEqualsThatCaseOfTheFullSweep) {
  ASSERT_EQ(status_, 0);
  const auto rows = CsvRows(*whole_ / "results.csv");
  const std::string id = rows[9][1];  // dob_ancc, sample 2
  ASSERT_EQ(id.rfind("s0002_dob_ancc-", 0), 0u) << id;
  const fs::path one = FreshDir("one");
  ASSERT_EQ(Ahcsim("sweep " + kSweep + " -q --case " + id + " -o " + one.string()), 0);
  auto a = nlohmann::json::parse(Slurp(*whole_ / "cases" / (id + ".json")));
  auto b = nlohmann::json::parse(Slurp(one / "cases" / (id + ".json")));
  for (auto* j : {&a, &b}) {  // wall-clock figures differ run to run
    (*j)["summary"].erase("timing");
    (*j)["summary"].erase("wall_time_s");
    (*j)["summary"].erase("realtime_factor");
  }
  EXPECT_EQ(a, b);
  EXPECT_EQ(std::distance(fs::directory_iterator(one / "cases"), fs::directory_iterator{}), 1);
  EXPECT_EQ(Ahcsim("sweep " + kSweep + " -q --case s9999-000000000000 -o " + one.string()), 2);
  fs::remove_all(one);
}

TEST_F(MonteCarloCli, ShardsMergedGiveTheUnshardedTables) {
  ASSERT_EQ(status_, 0);
  const fs::path s1 = FreshDir("s1"), s2 = FreshDir("s2"), merged = FreshDir("merged");
  ASSERT_EQ(Ahcsim("sweep " + kSweep + " -q -j 2 --shard 1/2 -o " + s1.string()), 0);
  ASSERT_EQ(Ahcsim("sweep " + kSweep + " -q -j 2 --shard 2/2 -o " + s2.string()), 0);
  EXPECT_FALSE(fs::exists(s1 / "percentiles.csv"));  // a shard holds only some samples
  ASSERT_EQ(Ahcsim("merge -q " + s1.string() + " " + s2.string() + " -o " + merged.string()), 0);
  for (const char* f : {"results.csv", "percentiles.csv", "sensitivity.csv", "montecarlo.json"}) {
    EXPECT_GT(Slurp(*whole_ / f).size(), 100u) << f;
    EXPECT_EQ(Slurp(*whole_ / f), Slurp(merged / f)) << f;
  }
  for (const auto& d : {s1, s2, merged}) fs::remove_all(d);
}

}  // namespace

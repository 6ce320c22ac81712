// `ahcsim regress` end to end, as a user's CI runs it: bless a baseline, pass, catch a
// deliberately perturbed plant (bulk modulus x0.5) naming the case and the column in the table
// and in the JUnit report, refuse --update under CI, and refuse bad suites with exit status 2.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/app/cli_util.h"
#include "tests/regress/xml_checker.h"

namespace {

namespace fs = std::filesystem;
using Result = ahcsim::cli_test::CliResult;
using ahcsim::cli_test::Slurp;
using ahcsim::testing::XmlChecker;
using ahcsim::testing::XmlElement;

// Runs `<env> ahcsim regress <args>` in `dir`; stdout and stderr captured.
Result Regress(const fs::path& dir, const std::string& args, const std::string& env = "env -u CI") {
  const std::string cmd = "cd " + dir.string() + " && " + env + " " + AHCSIM_BINARY + " regress " +
                          args + " >stdout.txt 2>stderr.txt";
  const int raw = std::system(cmd.c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, Slurp(dir / "stdout.txt"),
          Slurp(dir / "stderr.txt")};
}

// The table row of `case_name` whose check starts with `check`.
std::string Row(const std::string& table, const std::string& case_name, const std::string& check) {
  std::istringstream in(table);
  for (std::string line; std::getline(in, line);)
    if (line.rfind(case_name + " ", 0) == 0 && line.find(" " + check) != std::string::npos)
      return line;
  return {};
}

// A short open-loop spool run (0.3 s wall) with three golden columns: x_p_m and P_i_Pa respond
// to the bulk modulus, the vessel heave x_h_m (calm sea) does not.
std::string SuiteText(const std::string& extra_set) {
  const std::string scenario =
      (fs::path(AHCSIM_SOURCE_DIR) / "scenarios" / "bench_spool_sine.toml").string();
  return R"([suite]
name = "t"

[[case]]
name = "spool"
scenario = ")" +
         scenario + R"("
set = ["run.duration_s=3")" +
         extra_set + R"(]
[case.metrics]
peak_pressure_Pa = { rel = 1e-9 }
"event_counts.divergence" = { max = 0 }
[case.golden]
rate_hz = 20
columns.x_p_m = { rms_of_range = 1e-6, max_of_range = 1e-5 }
columns.P_i_Pa = { max_of_range = 1e-5 }
columns.x_h_m = { max_abs = 0 }

[[case]]
name = "locked"
scenario = ")" +
         (fs::path(AHCSIM_SOURCE_DIR) / "scenarios" / "bench_locked_valve.toml").string() +
         R"("
set = ["run.duration_s=3"]
[case.metrics]
payload_heave_p2p_m = { rel = 1e-9 }
)";
}

class RegressCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("ahcsim_regress_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  void Write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
  }
  fs::path dir_;
};

TEST_F(RegressCli, UpdateThenPlainRunPassesAndPerturbedPlantFailsNamingCaseAndColumn) {
  Write("suite.toml", SuiteText(""));
  const Result blessed = Regress(dir_, "suite.toml -j 2 -o out --update");
  ASSERT_EQ(blessed.status, 0) << blessed.out << blessed.err;
  EXPECT_NE(blessed.out.find("spool.peak_pressure_Pa: (new)"), std::string::npos) << blessed.out;
  EXPECT_NE(blessed.out.find("golden/spool.csv: (new) 61 rows of x_p_m, P_i_Pa, x_h_m"),
            std::string::npos)
      << blessed.out;
  EXPECT_TRUE(fs::exists(dir_ / "suite.expected.toml"));
  EXPECT_LT(fs::file_size(dir_ / "golden" / "spool.csv"), 10000u);

  const Result plain = Regress(dir_, "suite.toml -j 1 -o out1 --junit out1/junit.xml");
  EXPECT_EQ(plain.status, 0) << plain.out << plain.err;
  EXPECT_NE(plain.out.find("0 failed, 0 errors"), std::string::npos) << plain.out;
  // Two cases on two threads give the same bytes as one after the other.
  for (const char* c : {"spool", "locked"})
    EXPECT_EQ(Slurp(dir_ / "out" / c / "timeseries.csv"),
              Slurp(dir_ / "out1" / c / "timeseries.csv"))
        << c;

  // Bulk modulus x0.5 (1.4e9 -> 0.7e9 Pa): a softer oil column changes stroke and pressure.
  Write("perturbed.toml", SuiteText(", \"plant.beta_Pa=0.7e9\""));
  fs::copy_file(dir_ / "suite.expected.toml", dir_ / "perturbed.expected.toml");
  const Result bad = Regress(dir_, "perturbed.toml -o out_p --junit out_p/junit.xml");
  EXPECT_EQ(bad.status, 1) << bad.out << bad.err;
  EXPECT_NE(Row(bad.out, "spool", "golden x_p_m rms_of_range").find("FAIL"), std::string::npos)
      << bad.out;
  EXPECT_NE(Row(bad.out, "spool", "golden P_i_Pa max_of_range").find("FAIL"), std::string::npos);
  EXPECT_NE(Row(bad.out, "spool", "golden x_h_m max_abs").find("PASS"), std::string::npos);
  EXPECT_NE(Row(bad.out, "locked", "payload_heave_p2p_m").find("PASS"), std::string::npos);
  EXPECT_NE(bad.out.find("worst sample t = "), std::string::npos);
  EXPECT_TRUE(fs::exists(dir_ / "out_p" / "spool" / "failures" / "x_p_m.png"));
  EXPECT_FALSE(fs::exists(dir_ / "out_p" / "spool" / "failures" / "x_h_m.png"));

  std::unique_ptr<XmlElement> root;
  ASSERT_NO_THROW(root = XmlChecker::Parse(Slurp(dir_ / "out_p" / "junit.xml")));
  bool named = false;
  int failures = 0;
  for (const XmlElement* s : root->Children("testsuite"))
    for (const XmlElement* c : s->Children("testcase")) {
      const auto f = c->Children("failure");
      failures += static_cast<int>(f.size());
      if (s->Attr("name") == "t.spool" && c->Attr("name").find("x_p_m") != std::string::npos) {
        ASSERT_EQ(f.size(), 1u);
        EXPECT_NE(f[0]->Attr("message").find("x_p_m"), std::string::npos);
        EXPECT_NE(f[0]->text.find("column x_p_m"), std::string::npos);
        named = true;
      }
      if (s->Attr("name") == "t.locked") {
        EXPECT_TRUE(f.empty());
      }
    }
  EXPECT_TRUE(named);
  EXPECT_EQ(root->Attr("failures"), std::to_string(failures));
  EXPECT_GE(failures, 4);  // peak pressure, x_p_m twice, P_i_Pa
}

TEST_F(RegressCli, UpdateIsRefusedUnderCi) {
  Write("suite.toml", SuiteText(""));
  const Result r = Regress(dir_, "suite.toml -o out --update", "env CI=true");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--update: refused because the CI environment variable is set"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "golden"));
  EXPECT_FALSE(fs::exists(dir_ / "suite.expected.toml"));
  EXPECT_FALSE(fs::exists(dir_ / "out"));  // refused before anything ran
}

TEST_F(RegressCli, BadSuitesAndUnknownNamesExitTwoWithOneLine) {
  Write("typo.toml", "[[case]]\nname = \"a\"\nscenario = \"x.toml\"\nmetric = {}\n");
  Result r = Regress(dir_, "typo.toml -o out");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err,
            "ahcsim: typo.toml:4: case[1].metric: unknown key (valid: name, scenario, set, "
            "description, metrics, golden)\n");

  Write("noscenario.toml", "[[case]]\nname = \"a\"\nscenario = \"missing.toml\"\n");
  r = Regress(dir_, "noscenario.toml -o out");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err.rfind("ahcsim: noscenario.toml:1: case a: ", 0), 0u) << r.err;

  std::string text = SuiteText("");
  text.replace(text.find("peak_pressure_Pa"), 16, "peak_presure_Pa");
  Write("metric.toml", text);
  r = Regress(dir_, "metric.toml -o out --case spool");
  EXPECT_EQ(r.status, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("case spool: metrics.peak_presure_Pa: no such number in summary.json"),
            std::string::npos)
      << r.err;

  r = Regress(dir_, "metric.toml -o out --case nope");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "ahcsim: metric.toml: --case nope: no such case (valid: spool, locked)\n");
}

}  // namespace

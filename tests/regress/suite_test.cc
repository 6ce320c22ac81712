// Suite loading: the format of docs/regress.md, defaults merging, path resolution, and one-line
// refusals naming the file, the line and the key.
#include "regress/suite.h"

#include <gtest/gtest.h>

#include <string>

#include "tests/regress/suite_refusal.h"

namespace ahcsim::regress {
namespace {

const char kSuite[] = R"(
[suite]
name = "demo"
golden_dir = "baselines"

[defaults.metrics]
compensation_efficiency = { abs = 1e-6 }
event_counts = { divergence = { max = 0 } }

[defaults.golden]
rate_hz = 5
columns.x_p_m = { rms_of_range = 1e-5, max_of_range = 1e-4 }

[[case]]
name = "sine"
scenario = "../scenarios/a.toml"
set = ["run.duration_s=30"]
[case.metrics]
compensation_efficiency = { abs = 2e-6, min = 0.95 }
"max_tracking_error_m" = { rel = 1e-5, value = 0.007 }
[case.golden]
start_s = 10
columns.P_i_Pa = { max_abs = 1e3 }

[[case]]
name = "bench"
scenario = "/abs/b.toml"
golden = false
[case.metrics]
event_counts = false
)";

TEST(SuiteLoader, ReadsCasesWithDefaultsMerged) {
  const SuiteSpec s = ParseSuite(kSuite, "tests/regression/suite.toml");
  EXPECT_EQ(s.name, "demo");
  EXPECT_EQ(s.expected_path, "tests/regression/suite.expected.toml");
  ASSERT_EQ(s.cases.size(), 2u);

  const CaseSpec& a = s.cases[0];
  EXPECT_EQ(a.scenario_path, "tests/scenarios/a.toml");
  EXPECT_EQ(a.sets, std::vector<std::string>{"run.duration_s=30"});
  // The case's compensation_efficiency replaces the default in place; new metrics follow.
  ASSERT_EQ(a.metrics.size(), 4u);
  EXPECT_EQ(a.metrics[0].metric, "compensation_efficiency");
  EXPECT_EQ(a.metrics[0].kind, MetricCheckKind::kAbsolute);
  EXPECT_DOUBLE_EQ(a.metrics[0].limit, 2e-6);
  EXPECT_EQ(a.metrics[1].kind, MetricCheckKind::kAtLeast);
  EXPECT_EQ(a.metrics[2].metric, "event_counts.divergence");
  EXPECT_EQ(a.metrics[2].kind, MetricCheckKind::kAtMost);
  EXPECT_EQ(a.metrics[3].kind, MetricCheckKind::kRelative);
  ASSERT_TRUE(a.metrics[3].pinned_expected);
  EXPECT_DOUBLE_EQ(*a.metrics[3].pinned_expected, 0.007);

  ASSERT_TRUE(a.golden);
  EXPECT_EQ(a.golden->path, "tests/regression/baselines/sine.csv");
  EXPECT_DOUBLE_EQ(a.golden->rate_hz, 5);
  EXPECT_DOUBLE_EQ(a.golden->start_s, 10);
  EXPECT_EQ(a.golden->columns, (std::vector<std::string>{"x_p_m", "P_i_Pa"}));
  ASSERT_EQ(a.golden->checks.size(), 3u);
  EXPECT_EQ(DescribeSeriesCheck(a.golden->checks[0]), "rms_of_range 1e-5");
  EXPECT_EQ(DescribeSeriesCheck(a.golden->checks[2]), "max_abs 1000");

  const CaseSpec& b = s.cases[1];
  EXPECT_EQ(b.scenario_path, "/abs/b.toml");
  EXPECT_FALSE(b.golden);
  ASSERT_EQ(b.metrics.size(), 1u);  // event_counts = false dropped the default group
  EXPECT_EQ(b.metrics[0].metric, "compensation_efficiency");
}

// The message of the SuiteError `text` raises.
std::string Refusal(const std::string& text) {
  return SuiteRefusal([&] { ParseSuite(text, "s.toml"); });
}

const char kCaseHead[] = "[[case]]\nname = \"a\"\nscenario = \"a.toml\"\n";

TEST(SuiteLoader, RefusesUnknownKeysNamingFileLineAndKey) {
  EXPECT_EQ(Refusal(std::string(kCaseHead) + "[case.metrics]\nx = { rell = 1 }\n"),
            "s.toml:5: case[1].metrics.x.rell: unknown key (valid: abs, rel, min, max, value)");
  EXPECT_EQ(Refusal(std::string(kCaseHead) + "scenaro = \"b\"\n"),
            "s.toml:4: case[1].scenaro: unknown key (valid: name, scenario, set, description, "
            "metrics, golden)");
  EXPECT_EQ(Refusal("[sweet]\n"), "s.toml:1: sweet: unknown key (valid: suite, defaults, case)");
  EXPECT_NE(Refusal(std::string(kCaseHead) + "[case.golden]\ncolumns.x = { rms = 1 }\n")
                .find("case[1].golden.columns.x.rms: unknown key (valid: rms_abs, max_abs, "
                      "rms_of_range, max_of_range)"),
            std::string::npos);
}

TEST(SuiteLoader, RefusesBadValues) {
  const std::string head = kCaseHead;
  EXPECT_EQ(Refusal(head + "[case.metrics]\nx = { abs = -1 }\n"),
            "s.toml:5: case[1].metrics.x.abs: -1 is negative (valid: [0, inf))");
  EXPECT_EQ(Refusal(head + "[case.metrics]\nx = { min = \"a\" }\n"),
            "s.toml:5: case[1].metrics.x.min: expected a number");
  EXPECT_EQ(Refusal(head + "[case.metrics]\nx = 3\n"),
            "s.toml:5: case[1].metrics.x: expected a table of checks, e.g. { rel = 1e-6 }, or "
            "false (valid keys: abs, rel, min, max, value)");
  EXPECT_EQ(Refusal(head + "[case.metrics]\nx = { value = 3, min = 1 }\n"),
            "s.toml:5: case[1].metrics.x.value: a pinned value needs a tolerance: abs or rel");
  EXPECT_EQ(Refusal(head + "[case.golden]\nrate_hz = 0\ncolumns.x = {}\n"),
            "s.toml:5: case[1].golden.rate_hz: 0 Hz is out of range (0, 1e4]");
  EXPECT_NE(
      Refusal(head + "[case.golden]\nrate_hz = 5\n").find("case[1].golden.columns: no columns"),
      std::string::npos);
  EXPECT_NE(
      Refusal(head + "set = [\"run.duration_s\"]\n").find("case[1].set: expected \"key=value\""),
      std::string::npos);
}

TEST(SuiteLoader, RefusesBadCases) {
  EXPECT_EQ(Refusal("x = 1\n").substr(0, 9), "s.toml:1:");
  EXPECT_EQ(Refusal("[suite]\nname = \"x\"\n"),
            "s.toml: case: no cases (add [[case]] tables with name and scenario)");
  EXPECT_EQ(Refusal("[[case]]\nname = \"a b\"\nscenario = \"a.toml\"\n"),
            "s.toml:2: case[1].name: 'a b' is not a valid case name (valid: letters, digits, _ "
            "and -)");
  EXPECT_EQ(Refusal(std::string(kCaseHead) + kCaseHead),
            "s.toml:5: case[2].name: 'a' is used by an earlier case");
  EXPECT_EQ(Refusal("[[case]]\nname = \"a\"\n"),
            "s.toml:1: case[1].scenario: missing (the scenario TOML, relative to the suite file)");
  EXPECT_EQ(Refusal(std::string(kCaseHead) + "golden = true\n"),
            "s.toml:4: case[1].golden: true needs a [defaults.golden] table to take columns from");
  EXPECT_EQ(
      Refusal("[[case]]\nname = \"a\"\nscenario = \"a.toml\"\n[case.golden]\ncolumns.time = {}\n"),
      "s.toml:5: case[1].golden.columns.time: time is the time base, not a compared column");
}

TEST(SuiteLoader, TomlSyntaxErrorsNameTheLine) {
  const std::string message = Refusal("[[case]]\nname = \n");
  EXPECT_EQ(message.rfind("s.toml:2: ", 0), 0u) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos);
}

TEST(SuiteLoader, MissingFileIsRefused) {
  try {
    LoadSuite("/nonexistent/suite.toml");
    FAIL() << "accepted";
  } catch (const SuiteError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/suite.toml: cannot read the suite file");
  }
}

}  // namespace
}  // namespace ahcsim::regress

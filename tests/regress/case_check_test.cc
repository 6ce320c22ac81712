// One case's checks on its outputs: expected values from the file or pinned in the suite,
// missing baselines fail with a hint, and names the run does not have are bad input.
#include "regress/case_check.h"

#include <gtest/gtest.h>

namespace ahcsim::regress {
namespace {

SuiteSpec OneCase() {
  return ParseSuite(R"(
[[case]]
name = "c"
scenario = "c.toml"
[case.metrics]
compensation_efficiency = { abs = 1e-3, min = 0.9 }
pinned = { rel = 0.1, value = 10 }
[case.golden]
columns.x = { max_abs = 0.5 }
)",
                    "s.toml");
}

TEST(CaseCheck, SummaryIsFlattenedWithBooleansAsNumbers) {
  const SummaryNumbers s = ParseSummaryNumbers(
      R"({"a": 1.5, "complete": true, "event_counts": {"relief": 2}, "name": "x", "events": []})",
      "summary.json");
  EXPECT_EQ(s, (SummaryNumbers{{"a", 1.5}, {"complete", 1}, {"event_counts.relief", 2}}));
  EXPECT_THROW(ParseSummaryNumbers("{", "summary.json"), SuiteError);
}

TEST(CaseCheck, EvaluatesMetricsAndSeries) {
  const SuiteSpec s = OneCase();
  const SummaryNumbers summary{{"compensation_efficiency", 0.95}, {"pinned", 10.5}};
  SeriesTable run, golden;
  run.columns = golden.columns = {"x"};
  run.time_s = {0, 1, 2};
  run.values = {{0, 1, 2}};
  golden.time_s = {0, 2};
  golden.values = {{0, 2.6}};  // off by 0.6 at t = 2 s
  const std::map<std::string, double> expected{{"compensation_efficiency", 0.9505}};
  const auto rows = EvaluateCase(s, s.cases[0], {&summary, &run, &golden, &expected});
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].check, "compensation_efficiency abs 0.001");
  EXPECT_EQ(rows[0].status, CheckStatus::kPass);  // |0.95 - 0.9505| = 5e-4
  EXPECT_EQ(rows[1].check, "compensation_efficiency >= 0.9");
  EXPECT_EQ(rows[1].status, CheckStatus::kPass);
  EXPECT_EQ(rows[2].status, CheckStatus::kPass);  // pinned 10, 5 % off, 10 % allowed
  EXPECT_EQ(rows[2].expected, "10");
  EXPECT_EQ(rows[3].check, "golden x max_abs 0.5");
  EXPECT_EQ(rows[3].status, CheckStatus::kFail);
  EXPECT_NE(rows[3].message.find("worst sample t = 2 s: x expected 2.6, measured 2"),
            std::string::npos)
      << rows[3].message;
}

TEST(CaseCheck, MissingBaselinesFailWithAHint) {
  const SuiteSpec s = OneCase();
  const SummaryNumbers summary{{"compensation_efficiency", 0.95}, {"pinned", 10}};
  SeriesTable run;
  run.columns = {"x"};
  run.time_s = {0};
  run.values = {{0}};
  const auto rows = EvaluateCase(s, s.cases[0], {&summary, &run, nullptr, nullptr});
  EXPECT_EQ(rows[0].status, CheckStatus::kFail);
  EXPECT_NE(rows[0].message.find("--update"), std::string::npos);
  EXPECT_EQ(rows[3].status, CheckStatus::kFail);
  EXPECT_NE(rows[3].message.find("no golden file golden/c.csv"), std::string::npos);
  EXPECT_FALSE(rows[3].bad_input);
}

TEST(CaseCheck, NamesTheRunDoesNotHaveAreBadInput) {
  const SuiteSpec s = OneCase();
  const SummaryNumbers summary{{"pinned", 10}};
  SeriesTable run;
  run.columns = {"y"};
  run.time_s = {0};
  run.values = {{0}};
  const auto rows = EvaluateCase(s, s.cases[0], {&summary, &run, nullptr, nullptr});
  EXPECT_TRUE(rows[0].bad_input);
  EXPECT_EQ(rows[0].message,
            "s.toml:2: case c: metrics.compensation_efficiency: no such number in summary.json "
            "(valid: pinned)");
  EXPECT_TRUE(rows[3].bad_input);
  EXPECT_EQ(rows[3].status, CheckStatus::kError);
}

}  // namespace
}  // namespace ahcsim::regress

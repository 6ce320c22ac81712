// The generated expected-values file: written in suite order, read back to the same doubles,
// and the --update diff names every change.
#include "regress/expected_values.h"

#include <gtest/gtest.h>

#include "regress/baseline_diff.h"

namespace ahcsim::regress {
namespace {

SuiteSpec TwoCases() {
  return ParseSuite(R"(
[[case]]
name = "b"
scenario = "b.toml"
[case.metrics]
peak_pressure_Pa = { rel = 1e-6 }
event_counts = { relief = { abs = 0 } }
compensation_efficiency = { min = 0.9 }
pinned = { abs = 1, value = 2 }
[[case]]
name = "a"
scenario = "a.toml"
metrics = { x = { abs = 1 } }
)",
                    "dir/suite.toml");
}

TEST(ExpectedValues, OnlyTolerancedUnpinnedMetricsAreBlessed) {
  const SuiteSpec s = TwoCases();
  EXPECT_EQ(MetricsToBless(s.cases[0]),
            (std::vector<std::string>{"peak_pressure_Pa", "event_counts.relief"}));
}

TEST(ExpectedValues, RoundTripsExactlyInSuiteOrder) {
  const SuiteSpec s = TwoCases();
  ExpectedValues v;
  v["a"]["x"] = 0.1 + 0.2;  // 0.30000000000000004: needs all 17 digits
  v["b"]["peak_pressure_Pa"] = 18852210.433552455;
  v["b"]["event_counts.relief"] = 3;
  const std::string text = FormatExpectedValues(s, v, "ahcsim test");
  EXPECT_NE(text.find("# ahcsim test\n"), std::string::npos);
  EXPECT_LT(text.find("[b]"), text.find("[a]"));
  EXPECT_NE(text.find("\"event_counts.relief\" = 3\n"), std::string::npos);
  EXPECT_EQ(ParseExpectedValues(text, "e.toml"), v);
}

TEST(ExpectedValues, MissingFileIsEmptyBadFileIsRefused) {
  EXPECT_TRUE(LoadExpectedValues("/nonexistent/e.toml").empty());
  try {
    ParseExpectedValues("[a]\nx = \"high\"\n", "e.toml");
    FAIL() << "accepted";
  } catch (const SuiteError& e) {
    EXPECT_STREQ(e.what(), "e.toml:2: x: expected a number");
  }
}

TEST(BaselineDiff, NamesChangedAddedAndRemovedValues) {
  ExpectedValues before, after;
  before["a"]["x"] = 2.0;
  before["a"]["gone"] = 1.0;
  before["old"]["y"] = 1.0;
  after["a"]["x"] = 2.5;
  after["a"]["new"] = 7.0;
  const std::string d = DiffExpectedValues(before, after);
  EXPECT_NE(d.find("  a.x: 2 -> 2.5 (+0.5, 25 %)\n"), std::string::npos) << d;
  EXPECT_NE(d.find("  a.new: (new) 7\n"), std::string::npos) << d;
  EXPECT_NE(d.find("  a.gone: (removed)\n"), std::string::npos) << d;
  EXPECT_NE(d.find("  old: (case removed)\n"), std::string::npos) << d;
  EXPECT_EQ(DiffExpectedValues(after, after), "");
}

TEST(BaselineDiff, GoldenChangeNamesColumnSizeAndPlace) {
  SeriesTable before;
  before.columns = {"x", "y"};
  before.time_s = {0, 1, 2};
  before.values = {{0, 1, 2}, {5, 5, 5}};
  SeriesTable after = before;
  after.values[0][2] = 2.5;
  const std::string d = DiffGolden("g.csv", &before, after);
  EXPECT_NE(d.find("  g.csv:\n    x: max |change| 0.5 (0.2 of range) at t = 2 s: 2 -> 2.5\n"),
            std::string::npos)
      << d;
  EXPECT_EQ(d.find("    y:"), std::string::npos) << d;
  EXPECT_EQ(DiffGolden("g.csv", &before, before), "");
  EXPECT_EQ(DiffGolden("g.csv", nullptr, after), "  g.csv: (new) 3 rows of x, y\n");
}

}  // namespace
}  // namespace ahcsim::regress

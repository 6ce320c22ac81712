// Golden series: CSV reading, decimation onto the golden time base and the golden text format
// (10 significant digits, so a value read back differs by at most 5e-10 of itself).
#include "regress/series.h"

#include <gtest/gtest.h>

#include <cmath>

#include "regress/suite.h"
#include "tests/regress/suite_refusal.h"

namespace ahcsim::regress {
namespace {

TEST(SeriesCsv, ReadsWantedColumnsAndComments) {
  const SeriesTable t =
      ParseSeriesCsv("# a comment\ntime,a,b,c\n0,1,2,3\n0.5,4,5,6\n", "x.csv", {"c", "a"});
  EXPECT_EQ(t.comments, std::vector<std::string>{"a comment"});
  EXPECT_EQ(t.columns, (std::vector<std::string>{"a", "c"}));  // header order
  EXPECT_EQ(t.time_s, (std::vector<double>{0, 0.5}));
  EXPECT_EQ(t.values[1], (std::vector<double>{3, 6}));
  EXPECT_EQ(t.ColumnIndex("b"), -1);
}

std::string Refusal(const std::string& text) {
  return SuiteRefusal([&] { ParseSeriesCsv(text, "x.csv"); });
}

TEST(SeriesCsv, RefusesBadFilesNamingTheLine) {
  EXPECT_EQ(Refusal("t,a\n0,1\n"), "x.csv:1: the first column must be \"time\"");
  EXPECT_EQ(Refusal("time,a\n0,1\n1\n"), "x.csv:3: 1 fields, the header has 2");
  EXPECT_EQ(Refusal("time,a\n0,1\n1,x\n"), "x.csv:3: a: 'x' is not a number");
  EXPECT_EQ(Refusal("time,a\n1,1\n1,2\n"), "x.csv:3: time 1 does not increase");
  EXPECT_EQ(Refusal("# only\n"), "x.csv: no header line (expected \"time,...\")");
}

TEST(Resample, LinearBetweenSamplesNaNOutside) {
  const std::vector<double> t{0, 1, 3}, v{0, 10, 30};
  const std::vector<double> r = ResampleLinear(t, v, {0, 0.25, 1, 2, 3, 3.5});
  EXPECT_DOUBLE_EQ(r[0], 0);
  EXPECT_DOUBLE_EQ(r[1], 2.5);
  EXPECT_DOUBLE_EQ(r[2], 10);
  EXPECT_DOUBLE_EQ(r[3], 20);
  EXPECT_DOUBLE_EQ(r[4], 30);
  EXPECT_TRUE(std::isnan(r[5]));
}

TEST(Golden, DecimatesAndRoundTripsAtTenDigits) {
  SeriesTable run;
  run.columns = {"x", "y"};
  for (int k = 0; k <= 1000; ++k) {  // 100 Hz for 10 s
    const double t = k * 0.01;
    run.time_s.push_back(t);
  }
  run.values.resize(2);
  for (double t : run.time_s) {
    run.values[0].push_back(std::sin(t) * 1e7);
    run.values[1].push_back(t);
  }
  SeriesTable g = DecimateForGolden(run, {"x"}, 5.0, "run");
  ASSERT_EQ(g.time_s.size(), 51u);  // 0, 0.2, ..., 10
  EXPECT_DOUBLE_EQ(g.time_s[3], 0.6);
  EXPECT_NEAR(g.values[0][3], std::sin(0.6) * 1e7, 1e-6);
  g.comments = {"made by a test"};
  const std::string text = FormatGoldenCsv(g);
  EXPECT_EQ(text.substr(0, 26), "# made by a test\ntime,x\n0,");
  const SeriesTable back = ParseSeriesCsv(text, "g.csv");
  ASSERT_EQ(back.time_s, g.time_s);  // times are written exactly
  for (std::size_t k = 0; k < g.time_s.size(); ++k)
    EXPECT_NEAR(back.values[0][k], g.values[0][k], 5e-10 * std::fabs(g.values[0][k]) + 1e-300);
  EXPECT_THROW(DecimateForGolden(run, {"z"}, 5.0, "run"), SuiteError);
}

}  // namespace
}  // namespace ahcsim::regress

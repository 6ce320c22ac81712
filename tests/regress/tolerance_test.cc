// Tolerance semantics (docs/regress.md): every kind of check with one case just inside its limit
// and one just outside. Limits are inclusive; "just" is one part in 1e6 of the limit, far above
// double rounding (1e-16) and far below any tolerance a suite would use.
#include "regress/tolerance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace ahcsim::regress {
namespace {

constexpr double kJust = 1e-6;  // relative step inside/outside a limit

MetricCheck Metric(MetricCheckKind kind, double limit) {
  MetricCheck c;
  c.metric = "m";
  c.kind = kind;
  c.limit = limit;
  return c;
}

TEST(MetricTolerance, AbsoluteJustInsideAndJustOutside) {
  const MetricCheck c = Metric(MetricCheckKind::kAbsolute, 0.01);
  EXPECT_TRUE(EvaluateMetricCheck(c, 2.0, 2.0 + 0.01 * (1 - kJust)).passed);
  EXPECT_TRUE(EvaluateMetricCheck(c, 2.0, 2.0 - 0.01 * (1 - kJust)).passed);
  EXPECT_FALSE(EvaluateMetricCheck(c, 2.0, 2.0 + 0.01 * (1 + kJust)).passed);
  EXPECT_FALSE(EvaluateMetricCheck(c, 2.0, 2.0 - 0.01 * (1 + kJust)).passed);
  const Verdict v = EvaluateMetricCheck(c, 2.0, 2.004);
  EXPECT_NEAR(v.value, 0.004, 1e-15);
  EXPECT_NEAR(v.margin, 0.006, 1e-15);
}

TEST(MetricTolerance, RelativeScalesWithTheExpectedValue) {
  const MetricCheck c = Metric(MetricCheckKind::kRelative, 1e-3);
  // Expected -5e6: the limit is 1e-3 * 5e6 = 5e3 either way.
  EXPECT_TRUE(EvaluateMetricCheck(c, -5e6, -5e6 + 5e3 * (1 - kJust)).passed);
  EXPECT_FALSE(EvaluateMetricCheck(c, -5e6, -5e6 + 5e3 * (1 + kJust)).passed);
  EXPECT_FALSE(EvaluateMetricCheck(c, -5e6, -5e6 - 5e3 * (1 + kJust)).passed);
  EXPECT_DOUBLE_EQ(EvaluateMetricCheck(c, -5e6, -5e6).limit, 5e3);
  // Expected zero: only an exact match passes (use abs for quantities that can be zero).
  EXPECT_TRUE(EvaluateMetricCheck(c, 0.0, 0.0).passed);
  EXPECT_FALSE(EvaluateMetricCheck(c, 0.0, 1e-300).passed);
}

TEST(MetricTolerance, LowerBoundIsInclusive) {
  const MetricCheck c = Metric(MetricCheckKind::kAtLeast, 0.95);
  EXPECT_TRUE(EvaluateMetricCheck(c, std::nullopt, 0.95).passed);
  EXPECT_TRUE(EvaluateMetricCheck(c, std::nullopt, 0.95 * (1 + kJust)).passed);
  EXPECT_FALSE(EvaluateMetricCheck(c, std::nullopt, 0.95 * (1 - kJust)).passed);
  EXPECT_NEAR(EvaluateMetricCheck(c, std::nullopt, 0.97).margin, 0.02, 1e-15);
}

TEST(MetricTolerance, UpperBoundIsInclusive) {
  const MetricCheck c = Metric(MetricCheckKind::kAtMost, 0.035);
  EXPECT_TRUE(EvaluateMetricCheck(c, std::nullopt, 0.035).passed);
  EXPECT_TRUE(EvaluateMetricCheck(c, std::nullopt, 0.035 * (1 - kJust)).passed);
  EXPECT_FALSE(EvaluateMetricCheck(c, std::nullopt, 0.035 * (1 + kJust)).passed);
  EXPECT_NEAR(EvaluateMetricCheck(c, std::nullopt, 0.03).margin, 0.005, 1e-15);
}

TEST(MetricTolerance, MissingExpectedValueAndNaNNeverPass) {
  EXPECT_FALSE(EvaluateMetricCheck(Metric(MetricCheckKind::kAbsolute, 1), std::nullopt, 0).passed);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(EvaluateMetricCheck(Metric(MetricCheckKind::kAbsolute, 1e9), 0.0, nan).passed);
  EXPECT_FALSE(
      EvaluateMetricCheck(Metric(MetricCheckKind::kAtLeast, -1e9), std::nullopt, nan).passed);
  EXPECT_FALSE(
      EvaluateMetricCheck(Metric(MetricCheckKind::kAtMost, 1e9), std::nullopt, nan).passed);
}

// A golden column on 0, 0.1, ..., 1 s: g = 10 t (range 10), and a current series on a finer
// time base (every 0.05 s) equal to the golden line plus `offset` on one golden sample.
struct Series {
  std::vector<double> gt, g, ct, c;
};

Series LineWithBump(double bump_at_s, double bump) {
  Series s;
  for (int k = 0; k <= 10; ++k) s.gt.push_back(k / 10.0), s.g.push_back(k);
  for (int k = 0; k <= 20; ++k) {
    const double t = k / 20.0;
    s.ct.push_back(t);
    s.c.push_back(10 * t + (std::fabs(t - bump_at_s) < 1e-9 ? bump : 0.0));
  }
  return s;
}

SeriesCheck Column(SeriesStatistic stat, SeriesScale scale, double limit) {
  return {"x", stat, scale, limit};
}

SeriesDifference Measure(const Series& s, double start_s = 0) {
  return MeasureDifference(s.gt, s.g, s.ct, s.c, start_s);
}

TEST(SeriesTolerance, DifferenceResamplesOntoTheGoldenTimeBase) {
  // The bump at t = 0.55 s lies between golden samples: it does not reach them.
  EXPECT_LT(Measure(LineWithBump(0.55, 100)).max_abs, 1e-12);
  const SeriesDifference d = Measure(LineWithBump(0.5, -0.3));
  EXPECT_EQ(d.samples, 11u);
  EXPECT_NEAR(d.max_abs, 0.3, 1e-12);
  EXPECT_NEAR(d.rms, 0.3 / std::sqrt(11.0), 1e-12);
  EXPECT_NEAR(d.golden_range, 10.0, 1e-12);
  EXPECT_DOUBLE_EQ(d.worst_time_s, 0.5);
  EXPECT_NEAR(d.worst_expected, 5.0, 1e-12);
  EXPECT_NEAR(d.worst_measured, 4.7, 1e-12);
}

TEST(SeriesTolerance, MaxOfRangeJustInsideAndJustOutside) {
  const SeriesCheck c = Column(SeriesStatistic::kMax, SeriesScale::kOfRange, 0.01);  // 0.1
  EXPECT_TRUE(EvaluateSeriesCheck(c, Measure(LineWithBump(0.3, 0.1 * (1 - kJust)))).passed);
  EXPECT_FALSE(EvaluateSeriesCheck(c, Measure(LineWithBump(0.3, 0.1 * (1 + kJust)))).passed);
  EXPECT_FALSE(EvaluateSeriesCheck(c, Measure(LineWithBump(0.3, -0.1 * (1 + kJust)))).passed);
}

TEST(SeriesTolerance, RmsOfRangeJustInsideAndJustOutside) {
  // One bump b among 11 samples: rms = |b| / sqrt(11). Limit 0.01 * 10 = 0.1.
  const SeriesCheck c = Column(SeriesStatistic::kRms, SeriesScale::kOfRange, 0.01);
  const double at_limit = 0.1 * std::sqrt(11.0);
  EXPECT_TRUE(EvaluateSeriesCheck(c, Measure(LineWithBump(0.7, at_limit * (1 - kJust)))).passed);
  EXPECT_FALSE(EvaluateSeriesCheck(c, Measure(LineWithBump(0.7, at_limit * (1 + kJust)))).passed);
}

TEST(SeriesTolerance, AbsoluteRmsAndMaxJustInsideAndJustOutside) {
  const SeriesCheck max_abs = Column(SeriesStatistic::kMax, SeriesScale::kAbsolute, 0.2);
  EXPECT_TRUE(EvaluateSeriesCheck(max_abs, Measure(LineWithBump(1.0, 0.2 * (1 - kJust)))).passed);
  EXPECT_FALSE(EvaluateSeriesCheck(max_abs, Measure(LineWithBump(1.0, 0.2 * (1 + kJust)))).passed);
  const SeriesCheck rms_abs = Column(SeriesStatistic::kRms, SeriesScale::kAbsolute, 0.2);
  const double at_limit = 0.2 * std::sqrt(11.0);
  EXPECT_TRUE(
      EvaluateSeriesCheck(rms_abs, Measure(LineWithBump(0, at_limit * (1 - kJust)))).passed);
  EXPECT_FALSE(
      EvaluateSeriesCheck(rms_abs, Measure(LineWithBump(0, at_limit * (1 + kJust)))).passed);
}

TEST(SeriesTolerance, StartTimeLeavesEarlierSamplesOut) {
  const Series s = LineWithBump(0.2, 5.0);
  const SeriesCheck c = Column(SeriesStatistic::kMax, SeriesScale::kAbsolute, 1e-9);
  EXPECT_FALSE(EvaluateSeriesCheck(c, Measure(s, 0.0)).passed);
  const SeriesDifference late = Measure(s, 0.25);
  EXPECT_EQ(late.samples, 8u);  // 0.3 .. 1.0
  EXPECT_NEAR(late.golden_range, 7.0, 1e-12);
  EXPECT_TRUE(EvaluateSeriesCheck(c, late).passed);
}

TEST(SeriesTolerance, ARunThatEndsEarlyFails) {
  Series s = LineWithBump(0.0, 0.0);
  s.ct.resize(15), s.c.resize(15);  // current ends at 0.7 s, golden at 1.0 s
  const SeriesDifference d = Measure(s);
  EXPECT_EQ(d.uncovered, 3u);
  EXPECT_DOUBLE_EQ(d.first_uncovered_time_s, 0.8);
  EXPECT_FALSE(
      EvaluateSeriesCheck(Column(SeriesStatistic::kMax, SeriesScale::kAbsolute, 1e9), d).passed);
}

}  // namespace
}  // namespace ahcsim::regress

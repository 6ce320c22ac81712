// The overlay plot of a failing golden column: golden and current on top, the difference with
// its worst sample marked below, written as one PNG of two stacked charts.
#include "app/regress_plots.h"

#include <gtest/gtest.h>

#include "tests/render/render_test_util.h"

namespace ahcsim {
namespace {

struct Tables {
  regress::SeriesTable golden, current;
};

// Golden: 2e7 sin(t) at 10 Hz; current: the same at 100 Hz, 1e5 higher from t = 5 s.
Tables Sample() {
  Tables t;
  t.golden.columns = t.current.columns = {"P_i_Pa"};
  t.golden.values.resize(1);
  t.current.values.resize(1);
  for (int k = 0; k <= 100; ++k) {
    t.golden.time_s.push_back(k / 10.0);
    t.golden.values[0].push_back(2e7 * std::sin(k / 10.0));
  }
  for (int k = 0; k <= 1000; ++k) {
    const double s = k / 100.0;
    t.current.time_s.push_back(s);
    t.current.values[0].push_back(2e7 * std::sin(s) + (s >= 5 ? 1e5 : 0));
  }
  return t;
}

TEST(RegressPlots, ChartsShowGoldenCurrentAndTheDifference) {
  const Tables t = Sample();
  const auto charts = OverlayCharts({"sine", "P_i_Pa", &t.golden, &t.current, 0, 7.5});
  ASSERT_EQ(charts.size(), 2u);
  EXPECT_EQ(charts[0].title, "sine: P_i_Pa, golden and current [x 1e6]");
  ASSERT_EQ(charts[0].series.size(), 2u);
  EXPECT_EQ(charts[0].series[0].name, "golden");
  EXPECT_EQ(charts[0].series[1].name, "current");
  EXPECT_EQ(charts[1].title, "P_i_Pa: current - golden [x 1e3]");
  ASSERT_EQ(charts[1].series.size(), 2u);          // difference and the worst-sample stroke
  EXPECT_LE(charts[1].series[0].x.size(), 1000u);  // mjMAXLINEPNT
  const ChartSeries& worst = charts[1].series[1];
  EXPECT_EQ(worst.x, (std::vector<float>{7.5f, 7.5f}));
  EXPECT_FLOAT_EQ(worst.y[1], 100.0f);  // 1e5 Pa in units of 1e3
}

TEST(RegressPlots, WritesOnePngOfTwoStackedCharts) {
  const Tables t = Sample();
  const render_test::fs::path dir = render_test::FreshDir("regress_plots");
  WriteOverlayPlots({{"sine", "P_i_Pa", &t.golden, &t.current, 0, 7.5}}, dir.string());
  const render_test::Png png = render_test::DecodePng(dir / "P_i_Pa.png");
  ASSERT_EQ(png.error, 0u);
  EXPECT_EQ(png.width, 900u);
  EXPECT_EQ(png.height, 760u);
  EXPECT_GT(render_test::Variance(png.rgb.data(), png.rgb.size()), 100.0);
  render_test::fs::remove_all(dir);
}

}  // namespace
}  // namespace ahcsim

// The charts of converge.png (src/app/converge_plot.h) on hand-made time series.
#include "app/converge_plot.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace ahcsim {
namespace {

// payload_z_m = 5 + sin(t) + offset·t at 100 Hz over 10 s.
regress::SeriesTable Level(double offset_per_s) {
  regress::SeriesTable t;
  t.columns = {"payload_z_m"};
  t.values.resize(1);
  for (int k = 0; k <= 1000; ++k) {
    const double time_s = 0.01 * k;
    t.time_s.push_back(time_s);
    t.values[0].push_back(5.0 + std::sin(time_s) + offset_per_s * time_s);
  }
  return t;
}

TEST(ConvergePlot, OverlaysEveryLevelAndDrawsTheDifferencesFromTheFinest) {
  const regress::SeriesTable dt = Level(3e-6), dt2 = Level(1e-6), dt4 = Level(0);
  const std::vector<LineChart> charts =
      ConvergeCharts("case", {{"dt", &dt}, {"dt/2", &dt2}, {"dt/4", &dt4}});
  ASSERT_EQ(charts.size(), 2u);
  // Finest first (mjr_figure draws line 0 on top).
  ASSERT_EQ(charts[0].series.size(), 3u);
  EXPECT_EQ(charts[0].series[0].name, "dt/4");
  // Heave relative to the start: 5 m removed.
  EXPECT_NEAR(charts[0].series[0].y.front(), 0.0, 1e-6);
  ASSERT_EQ(charts[1].series.size(), 2u);
  EXPECT_EQ(charts[1].series[0].name, "dt/2 - dt/4");
  EXPECT_EQ(charts[1].series[1].name, "dt - dt/4");
  // The differences (at most 30 µm) are scaled by 1e-6 and named so in the title.
  EXPECT_NE(charts[1].title.find("[x 1e-6]"), std::string::npos) << charts[1].title;
  const auto& worst = charts[1].series[1].y;
  EXPECT_NEAR(*std::max_element(worst.begin(), worst.end()), 30.0, 1e-3);
}

}  // namespace
}  // namespace ahcsim

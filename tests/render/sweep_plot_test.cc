// The line chart of a one-dimensional sweep (app/sweep_plot.h): written as DIR/plot.png at the
// size asked for, each line in its own colour, rising where its data rise.
#include "app/sweep_plot.h"

#include <gtest/gtest.h>

#include "render_test_util.h"

namespace ahcsim {
namespace {

using render_test::DecodePng;
using render_test::FreshDir;

// The topmost row in [x0, x1) whose pixel is within 12 levels of `rgb`; -1 if none.
int TopRowOfColour(const render_test::Png& png, unsigned x0, unsigned x1,
                   std::array<float, 3> rgb) {
  for (unsigned y = 0; y < png.height; ++y)
    for (unsigned x = x0; x < x1; ++x) {
      const unsigned char* p = &png.rgb[3 * (y * png.width + x)];
      bool same = true;
      for (int c = 0; c < 3; ++c) same &= std::abs(p[c] - std::lround(rgb[c] * 255)) <= 12;
      if (same) return static_cast<int>(y);
    }
  return -1;
}

TEST(SweepPlot, PngHasTheSizeAndEachLineInItsColour) {
  PlotData data;
  data.title = "significant heave [m]";
  data.x_key = "sea.heading_deg";
  data.lines = {{"tip_heave_significant_m", {0, 90, 180, 270}, {1.0, 2.0, 3.0, 4.0}},
                {"payload_heave_significant_m", {0, 90, 180, 270}, {0.5, 0.5, 0.5, 0.5}}};
  const LineChart chart = SweepLineChart(data);
  ASSERT_EQ(chart.series.size(), 2u);
  EXPECT_EQ(chart.series[0].name, "tip_heave_significant_m");
  EXPECT_EQ(chart.x_label, "sea.heading_deg");
  EXPECT_NE(chart.series[0].rgb, chart.series[1].rgb);

  const auto dir = FreshDir("sweep_plot");
  WriteSweepPlotPng(data, dir.string(), {800, 400});
  const render_test::Png png = DecodePng(dir / "plot.png");
  ASSERT_EQ(png.error, 0u);
  EXPECT_EQ(png.width, 800u);
  EXPECT_EQ(png.height, 400u);
  // The rising line is higher (a smaller row) just left of the middle than in the left quarter.
  // The legend (top right, its names in the lines' colours) starts right of the middle.
  const int left = TopRowOfColour(png, 0, png.width / 4, chart.series[0].rgb);
  const int right = TopRowOfColour(png, png.width / 2 - 40, png.width / 2, chart.series[0].rgb);
  ASSERT_GE(left, 0);
  ASSERT_GE(right, 0);
  EXPECT_LT(right, left);
  EXPECT_GE(TopRowOfColour(png, 0, png.width, chart.series[1].rgb), 0);
}

}  // namespace
}  // namespace ahcsim

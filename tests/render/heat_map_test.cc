// Heat maps: cells land where they should in the colour given, and the operability figure maps
// operable, failing and failed cells to their colours.
#include "render/heat_map.h"

#include <gtest/gtest.h>

#include "app/operability_plot.h"

namespace ahcsim {
namespace {

std::array<int, 3> Pixel(const RgbImage& image, int x, int y) {
  const std::size_t i =
      3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width_px) +
           static_cast<std::size_t>(x));
  return {image.rgb[i], image.rgb[i + 1], image.rgb[i + 2]};
}

// Finds a pixel of exactly `rgb` (to 8-bit rounding) in the column x = `x`, top to bottom.
int FirstRowOfColour(const RgbImage& image, int x, std::array<float, 3> rgb) {
  for (int y = 0; y < image.height_px; ++y) {
    const auto p = Pixel(image, x, y);
    bool same = true;
    for (int c = 0; c < 3; ++c) same &= std::abs(p[c] - std::lround(rgb[c] * 255)) <= 1;
    if (same) return y;
  }
  return -1;
}

TEST(HeatMap, CellsAreDrawnInTheirColoursBottomRowFirst) {
  HeatMap map;
  map.title = "test";
  map.x_title = "Tp [s]";
  map.y_title = "Hs [m]";
  HeatMapPanel panel;
  panel.title = "panel";
  panel.x_labels = {"6", "8"};
  panel.y_labels = {"1", "2"};  // bottom to top
  const std::array<float, 3> red{0.8f, 0.2f, 0.2f}, blue{0.2f, 0.3f, 0.9f};
  panel.cells = {{red, ""}, {red, ""}, {blue, ""}, {blue, ""}};  // row 0 (Hs 1) red
  map.panels = {panel};
  const RgbImage image = RenderHeatMap(map, {400, 300});
  ASSERT_EQ(image.width_px, 400);
  ASSERT_EQ(image.height_px, 300);
  const int x = 300;  // inside the right column of cells
  const int blue_row = FirstRowOfColour(image, x, blue), red_row = FirstRowOfColour(image, x, red);
  ASSERT_GE(blue_row, 0);
  ASSERT_GE(red_row, 0);
  EXPECT_LT(blue_row, red_row);  // Hs 2 (blue) above Hs 1 (red)
}

TEST(HeatMap, MismatchedCellsAreARenderError) {
  HeatMap map;
  HeatMapPanel panel;
  panel.x_labels = {"a"};
  panel.y_labels = {"b"};
  map.panels = {panel};  // no cells for one label pair
  EXPECT_THROW(RenderHeatMap(map, {200, 100}), RenderError);
}

TEST(OperabilityHeatMap, ColoursFollowTheCriterionAndFailures) {
  Manifest m;
  m.name = "t";
  m.parameter_keys = {"sea.Hs_m"};
  OperabilityReport report;
  report.criteria = {"payload_heave_p2p_m <= 0.2"};
  report.period_key = "sea.Tp_s";
  report.shown_column = "payload_heave_p2p_m";
  OperabilityTable t;
  t.label = "all cases";
  t.Hs_m = {1};
  t.period_s = {6, 8, 10, 12};
  t.Tz_s = {4.7, 6.2, 7.8, 9.3};
  OperabilityCell ok, near, bad, failed;
  ok.cases = ok.results = ok.operable = 1;
  ok.shown_value = 0.0;
  near = ok;
  near.shown_value = 0.2;
  bad.cases = bad.results = 1;
  bad.shown_value = 0.5;
  failed.cases = failed.results = failed.failed = 1;
  t.cells = {ok, near, bad, failed};
  report.tables = {t};
  const HeatMap map = OperabilityHeatMap(m, report);
  ASSERT_EQ(map.panels.size(), 1u);
  const auto& cells = map.panels[0].cells;
  ASSERT_EQ(cells.size(), 4u);
  EXPECT_GT(cells[0].rgb[1], cells[0].rgb[0]);  // green: operable, far from the limit
  EXPECT_GT(cells[1].rgb[0], 0.9f);             // yellow at the limit
  EXPECT_GT(cells[1].rgb[1], 0.8f);
  EXPECT_GT(cells[2].rgb[0], 2 * cells[2].rgb[1]);  // red: 2.5x the limit
  EXPECT_EQ(cells[3].text, "failed");
  EXPECT_EQ(cells[2].text, "0.5");
  EXPECT_EQ(map.panels[0].x_labels[1], "8 (6.20)");
}

}  // namespace
}  // namespace ahcsim

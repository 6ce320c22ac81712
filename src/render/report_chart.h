// Line charts drawn on the CPU (render/raster.h, render/font.h) for the report PNGs: the same
// content as MuJoCo's mjr_figure draws for the video overlay (title, pane with grid, tick labels,
// x-axis label, legend top right inside the pane with each name in its line's colour), without
// an OpenGL context.
#pragma once

#include "render/chart.h"
#include "render/font.h"
#include "render/raster.h"

namespace ahcsim {

struct ChartFonts {
  Font text;   // tick labels, axis label, legend
  Font title;  // chart title
  // Sizes for a chart about `height_px` tall (12 px text at 450 px, about mjr_figure's 100 % font).
  static ChartFonts ForHeight(int height_px);
};

// Where DrawReportChart puts the data pane inside `area` (for tests and overlays).
PixelRect ChartPane(const LineChart& chart, const ChartFonts& fonts, PixelRect area);

// Draws `chart` into `area` of `raster`. Series are drawn last to first, so series 0 is on top.
void DrawReportChart(Raster* raster, const LineChart& chart, const ChartStyle& style,
                     PixelRect area, const ChartFonts& fonts);

}  // namespace ahcsim

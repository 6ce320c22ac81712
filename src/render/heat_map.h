// Heat-map figures (the operability table of a sweep): one or more panels of coloured cells with
// a value in each, axis labels, a legend and notes, drawn on the CPU (render/raster.h and
// render/font.h, as the run plots are) and written as a PNG. Text is printable ASCII only.
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "render/image.h"

namespace ahcsim {

struct HeatMapCell {
  std::array<float, 3> rgb{0.9f, 0.9f, 0.9f};
  std::string text;  // centred in the cell; may be empty
};

struct HeatMapPanel {
  std::string title;
  std::vector<std::string> x_labels;  // columns, left to right
  std::vector<std::string> y_labels;  // rows, bottom to top
  std::vector<HeatMapCell> cells;     // cells[row * x_labels.size() + column]
};

struct HeatMap {
  std::string title;
  std::string x_title, y_title;
  std::vector<HeatMapPanel> panels;  // side by side
  std::vector<std::pair<std::array<float, 3>, std::string>> legend;
  std::vector<std::string> notes;  // lines below the legend
};

struct HeatMapSize {
  int width_px = 1400;
  int height_px = 720;
};

// Throws RenderError (no font, or a panel whose cells do not match its labels).
RgbImage RenderHeatMap(const HeatMap& map, HeatMapSize size = {});
// Renders and writes atomically. Throws RenderError.
void WriteHeatMapPng(const HeatMap& map, const std::string& path, HeatMapSize size = {});

}  // namespace ahcsim

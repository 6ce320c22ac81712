// The data of a sweep's [plot] (sweep/sweep_file.h): one line per y column against x, built only
// from DIR/sweep.json and the case results, like the tables.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sweep/case_result.h"
#include "sweep/manifest.h"

namespace ahcsim {

struct PlotLine {
  std::string column;        // the results.csv column
  std::vector<double> x, y;  // ascending x; cases without a value are left out
};

struct PlotData {
  std::string title;
  std::string x_key;
  std::vector<PlotLine> lines;  // in plot.y order
};

// Nothing without a [plot], or before every case of the sweep has a result (a shard's folder
// holds only some points; the merged folder draws them all).
std::optional<PlotData> BuildPlotData(const Manifest& m,
                                      const std::map<std::size_t, CaseResult>& results);

}  // namespace ahcsim

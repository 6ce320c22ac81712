// DIR/converge.png of `ahcsim converge`: the payload heave z - z(0) of every level overlaid, and
// below it each coarser level's difference from the finest, which shrinks with dt at the
// integrator's order. Drawn on the CPU (render/report_chart.h).
#pragma once

#include <string>
#include <vector>

#include "regress/series.h"
#include "render/chart.h"

namespace ahcsim {

struct ConvergePlotLevel {
  std::string name;                   // "dt/2"
  const regress::SeriesTable* table;  // its timeseries.csv (payload_z_m at least)
};

// The two charts (also for tests); levels coarse to fine, at least one.
std::vector<LineChart> ConvergeCharts(const std::string& scenario_name,
                                      const std::vector<ConvergePlotLevel>& levels);

// Writes dir/converge.png. Throws RenderError.
void WriteConvergePlot(const std::string& scenario_name,
                       const std::vector<ConvergePlotLevel>& levels, const std::string& dir);

}  // namespace ahcsim

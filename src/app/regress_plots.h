// The overlay plot a failing golden column explains itself with (docs/regress.md): one PNG per
// column, golden and current on top, the difference current - golden below, drawn with the
// project's CPU chart renderer (render/report_chart.h); no GL context.
#pragma once

#include <string>
#include <vector>

#include "regress/series.h"
#include "render/chart.h"

namespace ahcsim {

struct OverlayPlotRequest {
  std::string case_name;
  std::string column;
  const regress::SeriesTable* golden = nullptr;
  const regress::SeriesTable* current = nullptr;
  double start_s = 0;       // where the comparison begins (named in the title)
  double worst_time_s = 0;  // the worst sample, marked on the difference chart
};

// The two charts of one request (also for tests). Values are scaled by a power of 1000 named in
// the title, so tick labels stay short.
std::vector<LineChart> OverlayCharts(const OverlayPlotRequest& request);

// Writes dir/<column>.png for every request. Throws RenderError.
void WriteOverlayPlots(const std::vector<OverlayPlotRequest>& requests, const std::string& dir);

}  // namespace ahcsim

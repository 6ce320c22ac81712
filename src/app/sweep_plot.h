// The line chart of a one-dimensional sweep (DIR/plot.png, from the sweep file's [plot]): each
// y column against x, drawn with the run plots' chart renderer (render/chart.h).
#pragma once

#include <string>

#include "render/chart.h"
#include "render/run_plots.h"
#include "sweep/plot_data.h"

namespace ahcsim {

LineChart SweepLineChart(const PlotData& data);

// Throws RenderError.
void WriteSweepPlotPng(const PlotData& data, const std::string& dir, PlotSize size = {900, 500});

}  // namespace ahcsim

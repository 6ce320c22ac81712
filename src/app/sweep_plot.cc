#include "app/sweep_plot.h"

#include <array>

namespace ahcsim {

namespace {

constexpr double kLegendHeadroom = 0.3;

}  // namespace

LineChart SweepLineChart(const PlotData& data) {
  LineChart chart;
  chart.title = data.title;
  chart.x_label = data.x_key;
  chart.legend_headroom = kLegendHeadroom;
  for (std::size_t i = 0; i < data.lines.size(); ++i) {
    const PlotLine& line = data.lines[i];
    ChartSeries s{line.column, kSeriesColours[i % kSeriesColours.size()], {}, {}};
    s.x.assign(line.x.begin(), line.x.end());
    s.y.assign(line.y.begin(), line.y.end());
    chart.series.push_back(std::move(s));
  }
  return chart;
}

void WriteSweepPlotPng(const PlotData& data, const std::string& dir, PlotSize size) {
  WriteChartPngs({{"plot.png", SweepLineChart(data)}}, dir, size);
}

}  // namespace ahcsim

#include "app/sweep_plot.h"

#include <array>

namespace ahcsim {

namespace {

// Distinct on white and on the dark legend box (kMaxPlotLines in sweep/sweep_file.cc).
constexpr std::array<std::array<float, 3>, 6> kColours = {{{0.16f, 0.5f, 1.0f},
                                                           {1.0f, 0.56f, 0.1f},
                                                           {0.3f, 0.75f, 0.35f},
                                                           {0.9f, 0.3f, 0.3f},
                                                           {0.65f, 0.45f, 0.9f},
                                                           {0.6f, 0.6f, 0.62f}}};
constexpr double kLegendHeadroom = 0.3;

}  // namespace

LineChart SweepLineChart(const PlotData& data) {
  LineChart chart;
  chart.title = data.title;
  chart.x_label = data.x_key;
  chart.legend_headroom = kLegendHeadroom;
  for (std::size_t i = 0; i < data.lines.size(); ++i) {
    const PlotLine& line = data.lines[i];
    ChartSeries s{line.column, kColours[i % kColours.size()], {}, {}};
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

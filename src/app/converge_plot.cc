#include "app/converge_plot.h"

#include <algorithm>
#include <cmath>

#include "render/run_plots.h"

namespace ahcsim {

namespace {

constexpr int kBins = 450;  // 900 points per series, below mjMAXLINEPNT
constexpr const char* kColumn = "payload_z_m";
constexpr std::array<float, 3> kFinest{0.16f, 0.5f, 1.0f};
// Coarse to fine: orange, green, then grey.
constexpr std::array<std::array<float, 3>, 3> kCoarser{
    {{1.0f, 0.56f, 0.1f}, {0.2f, 0.7f, 0.3f}, {0.5f, 0.5f, 0.55f}}};

std::array<float, 3> Colour(std::size_t i, std::size_t n) {
  return i + 1 == n ? kFinest : kCoarser[std::min<std::size_t>(i, kCoarser.size() - 1)];
}

std::vector<double> Heave(const regress::SeriesTable& t) {
  const int c = t.ColumnIndex(kColumn);
  if (c < 0 || t.values[static_cast<std::size_t>(c)].empty()) return {};
  std::vector<double> v = t.values[static_cast<std::size_t>(c)];
  const double z0 = v.front();
  for (double& x : v) x -= z0;
  return v;
}

}  // namespace

std::vector<LineChart> ConvergeCharts(const std::string& scenario_name,
                                      const std::vector<ConvergePlotLevel>& levels) {
  const regress::SeriesTable& finest = *levels.back().table;
  const double t0 = finest.time_s.empty() ? 0 : finest.time_s.front();
  const double t1 = finest.time_s.empty() ? 1 : finest.time_s.back();
  const std::vector<double> finest_heave = Heave(finest);
  LineChart overlay;
  overlay.title = scenario_name + ": payload heave z - z(0) [m], every level";
  overlay.x_label = "time [s]";
  overlay.legend_headroom = 0.3;
  LineChart difference;
  difference.x_label = "time [s]";
  difference.legend_headroom = 0.3;
  std::vector<std::vector<double>> diffs;
  double diff_max = 0;
  for (std::size_t i = 0; i + 1 < levels.size(); ++i) {
    const regress::SeriesTable& t = *levels[i].table;
    std::vector<double> at_finest = regress::ResampleLinear(t.time_s, Heave(t), finest.time_s);
    for (std::size_t k = 0; k < at_finest.size() && k < finest_heave.size(); ++k)
      at_finest[k] -= finest_heave[k];
    diff_max = std::max(diff_max, MaxAbsFinite(at_finest));
    diffs.push_back(std::move(at_finest));
  }
  const double scale = EngineeringScale(diff_max);
  difference.title = "payload heave minus the finest level's (" + levels.back().name + ") [m]" +
                     EngineeringScaleText(scale);
  // mjr_figure draws line 0 last: the finest level first, on top.
  for (std::size_t i = levels.size(); i-- > 0;) {
    const regress::SeriesTable& t = *levels[i].table;
    overlay.series.push_back(EnvelopeSeries(levels[i].name, Colour(i, levels.size()), t.time_s,
                                            Heave(t), t0, t1, 1.0, kBins));
    if (i + 1 < levels.size())
      difference.series.push_back(EnvelopeSeries(levels[i].name + " - " + levels.back().name,
                                                 Colour(i, levels.size()), finest.time_s, diffs[i],
                                                 t0, t1, scale, kBins));
  }
  return {overlay, difference};
}

void WriteConvergePlot(const std::string& scenario_name,
                       const std::vector<ConvergePlotLevel>& levels, const std::string& dir) {
  WriteStackedChartPngs({{"converge.png", ConvergeCharts(scenario_name, levels)}}, dir,
                        PlotSize{900, 380});
}

}  // namespace ahcsim

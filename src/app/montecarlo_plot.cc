#include "app/montecarlo_plot.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace ahcsim {

namespace {

constexpr std::size_t kMaxCdfLines = 6;
// Bars use the lower part of the plot; the legend (mjr_figure draws it top right) the rest.
constexpr double kBarShare = 0.45;

// MuJoCo's chart fonts are ASCII only.
std::string Ascii(const std::string& text) {
  std::string out;
  for (const char c : text) out += (c >= ' ' && c <= '~') ? c : '?';
  return out;
}

}  // namespace

LineChart CdfChart(const std::vector<MonteCarloCell>& cells, const std::string& column) {
  LineChart chart;
  chart.title = "CDF of " + column;
  chart.x_label = column;
  chart.y_lo = 0;
  chart.y_hi = 1.5;  // room for the legend above F = 1
  chart.y_ticks = 3;
  for (std::size_t k = 0; k < cells.size() && k < kMaxCdfLines; ++k) {
    const auto it = cells[k].values.find(column);
    if (it == cells[k].values.end() || it->second.empty()) continue;
    const std::vector<double>& v = it->second;  // sorted
    ChartSeries s{Ascii(cells[k].label), kSeriesColours[k % kSeriesColours.size()], {}, {}};
    const double n = static_cast<double>(v.size());
    for (std::size_t i = 0; i < v.size() && s.x.size() + 2 <= mjMAXLINEPNT; ++i) {
      s.x.push_back(static_cast<float>(v[i]));
      s.y.push_back(static_cast<float>(static_cast<double>(i) / n));
      s.x.push_back(static_cast<float>(v[i]));
      s.y.push_back(static_cast<float>(static_cast<double>(i + 1) / n));
    }
    chart.series.push_back(std::move(s));
  }
  return chart;
}

LineChart SensitivityChart(const MonteCarloCell& cell, const std::string& column) {
  std::vector<const SensitivityRow*> rows;
  for (const auto& s : cell.sensitivity)
    if (s.column == column && std::isfinite(s.rho)) rows.push_back(&s);
  std::stable_sort(rows.begin(), rows.end(), [](const auto* a, const auto* b) {
    return std::abs(a->rho) < std::abs(b->rho);
  });
  LineChart chart;
  chart.title = "Spearman rank correlation with " + column + " (" + Ascii(cell.label) + ")";
  chart.x_label = "rho";
  chart.x_lo = -1;
  chart.x_hi = 1;
  chart.x_ticks = 4;  // grid lines at -1, -0.5, 0, 0.5, 1
  chart.y_lo = 0;
  chart.y_hi = static_cast<double>(rows.size() + 1) / kBarShare;
  for (std::size_t i = 0; i < rows.size() && i < mjMAXLINE; ++i) {
    char name[160];
    std::snprintf(name, sizeof name, "%s %+.2f", rows[i]->parameter.c_str(), rows[i]->rho);
    ChartSeries s{Ascii(name), kSeriesColours[i % kSeriesColours.size()], {}, {}};
    const float y = static_cast<float>(i + 1);
    s.x = {static_cast<float>(std::min(0.0, rows[i]->rho)),
           static_cast<float>(std::max(0.0, rows[i]->rho))};  // x ascending
    s.y = {y, y};
    chart.series.push_back(std::move(s));
  }
  std::reverse(chart.series.begin(), chart.series.end());  // legend: largest |ρ| first
  return chart;
}

void WriteMonteCarloPngs(const MonteCarloSpec& spec, const std::vector<MonteCarloCell>& cells,
                         const std::string& dir, PlotSize size) {
  std::vector<std::pair<std::string, LineChart>> charts;
  for (const auto& column : spec.cdf) {
    charts.emplace_back("cdf_" + column + ".png", CdfChart(cells, column));
    if (!cells.empty())
      charts.emplace_back("sensitivity_" + column + ".png",
                          SensitivityChart(cells.front(), column));
  }
  WriteChartPngs(charts, dir, size);
}

}  // namespace ahcsim

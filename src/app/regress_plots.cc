#include "app/regress_plots.h"

#include <algorithm>
#include <cmath>

#include "io/number_format.h"
#include "regress/tolerance.h"
#include "render/run_plots.h"

namespace ahcsim {
namespace {

constexpr int kBins = 450;  // 900 points per series, below mjMAXLINEPNT
constexpr std::array<float, 3> kGolden{0.16f, 0.5f, 1.0f};
constexpr std::array<float, 3> kCurrent{1.0f, 0.56f, 0.1f};
constexpr std::array<float, 3> kDifference{0.85f, 0.2f, 0.2f};
constexpr std::array<float, 3> kWorst{0.6f, 0.6f, 0.64f};

}  // namespace

std::vector<LineChart> OverlayCharts(const OverlayPlotRequest& r) {
  const regress::SeriesTable& g = *r.golden;
  const regress::SeriesTable& c = *r.current;
  const std::vector<double>& gv = g.values[g.ColumnIndex(r.column)];
  const std::vector<double>& cv = c.values[c.ColumnIndex(r.column)];
  const double t0 = g.time_s.empty() ? 0 : g.time_s.front();
  const double t1 = g.time_s.empty() ? 1 : g.time_s.back();
  const std::vector<double> at_golden = regress::ResampleLinear(c.time_s, cv, g.time_s);
  std::vector<double> diff(g.time_s.size());
  for (std::size_t k = 0; k < diff.size(); ++k) diff[k] = at_golden[k] - gv[k];

  const double scale = EngineeringScale(std::max(MaxAbsFinite(gv), MaxAbsFinite(cv)));
  LineChart overlay;
  overlay.title =
      r.case_name + ": " + r.column + ", golden and current" + EngineeringScaleText(scale);
  overlay.x_label = "time [s]";
  overlay.legend_headroom = 0.3;
  // mjr_figure draws line 0 last: the golden series on top of the current one.
  overlay.series = {EnvelopeSeries("golden", kGolden, g.time_s, gv, t0, t1, scale, kBins),
                    EnvelopeSeries("current", kCurrent, c.time_s, cv, t0, t1, scale, kBins)};

  const double diff_scale = EngineeringScale(MaxAbsFinite(diff));
  LineChart difference;
  difference.title =
      r.column + ": current - golden" + EngineeringScaleText(diff_scale) +
      (r.start_s > t0 ? ", compared from t = " + FormatNumber(r.start_s) + " s" : "");
  difference.x_label = "time [s]";
  difference.legend_headroom = 0.3;
  difference.series = {
      EnvelopeSeries("current - golden", kDifference, g.time_s, diff, t0, t1, diff_scale, kBins)};
  // The worst sample: a vertical stroke from zero to the largest difference.
  for (std::size_t k = 0; k < diff.size(); ++k)
    if (g.time_s[k] == r.worst_time_s) {
      const auto t = static_cast<float>(r.worst_time_s);
      difference.series.push_back(
          {"worst sample", kWorst, {t, t}, {0.0f, static_cast<float>(diff[k] / diff_scale)}});
      break;
    }
  return {overlay, difference};
}

void WriteOverlayPlots(const std::vector<OverlayPlotRequest>& requests, const std::string& dir) {
  std::vector<std::pair<std::string, std::vector<LineChart>>> pages;
  for (const auto& r : requests) pages.emplace_back(r.column + ".png", OverlayCharts(r));
  WriteStackedChartPngs(pages, dir, PlotSize{900, 380});
}

}  // namespace ahcsim

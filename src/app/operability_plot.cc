#include "app/operability_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sweep/results_table.h"

namespace ahcsim {

namespace {

using Rgb = std::array<float, 3>;
constexpr Rgb kGreen{0.36f, 0.74f, 0.40f};
constexpr Rgb kYellow{0.96f, 0.86f, 0.36f};
constexpr Rgb kOrange{0.97f, 0.60f, 0.32f};
constexpr Rgb kRed{0.84f, 0.22f, 0.20f};
constexpr Rgb kFailed{0.55f, 0.55f, 0.58f};
constexpr Rgb kEmpty{0.92f, 0.92f, 0.92f};

Rgb Mix(Rgb a, Rgb b, double t) {
  const auto f = static_cast<float>(std::clamp(t, 0.0, 1.0));
  return {a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2])};
}

std::string Fixed(double v, int digits) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// Short, ASCII: "6", "8.5", "12.25".
std::string Short(double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string PeriodName(const std::string& period_key) {
  if (period_key == "sea.Tp_s") return "Tp";
  if (period_key == "sea.T1_s") return "T1";
  return period_key;
}

}  // namespace

HeatMap OperabilityHeatMap(const Manifest& m, const OperabilityReport& report) {
  const Criterion first =
      ParseCriterion(report.criteria.front(), CriterionColumns(m.parameter_keys));
  // The metric's share of its limit (1 at the limit), when the limit is a positive number.
  const auto utilisation = [&first](double v) -> std::optional<double> {
    if (!first.rhs_value || !(*first.rhs_value > 0)) return std::nullopt;
    return v / *first.rhs_value;
  };
  HeatMap map;
  map.title = "Operability: " + m.name;
  const std::string period = PeriodName(report.period_key);
  map.x_title = period + " [s]   (Tz [s])";
  map.y_title = "Hs [m]";
  for (const auto& t : report.tables) {
    HeatMapPanel panel;
    panel.title = t.label;
    if (t.scatter_operable)
      panel.title += ": " + Fixed(100 * *t.scatter_operable, 1) + "% operable";
    for (std::size_t j = 0; j < t.period_s.size(); ++j)
      panel.x_labels.push_back(Short(t.period_s[j]) + " (" + Fixed(t.Tz_s[j], 2) + ")");
    for (const double hs : t.Hs_m) panel.y_labels.push_back(Short(hs));
    for (std::size_t i = 0; i < t.Hs_m.size(); ++i)
      for (std::size_t j = 0; j < t.period_s.size(); ++j) {
        const OperabilityCell& c = t.At(i, j);
        HeatMapCell cell;
        const std::optional<double> u = c.shown_value ? utilisation(*c.shown_value) : std::nullopt;
        if (c.cases == 0) {
          cell.rgb = kEmpty;
        } else if (c.failed > 0) {
          cell.rgb = kFailed;
          cell.text = "failed";
        } else if (c.Operable()) {
          cell.rgb = Mix(kGreen, kYellow, u.value_or(0.0));
        } else {
          cell.rgb = Mix(kOrange, kRed, u ? *u - 1.0 : 1.0);
        }
        if (c.failed == 0 && c.shown_value)
          cell.text = Short(std::round(*c.shown_value * 1000) / 1000);
        panel.cells.push_back(cell);
      }
    map.panels.push_back(std::move(panel));
  }
  map.legend = {{kGreen, "operable"},
                {kYellow, "operable, near the limit"},
                {kRed, "not operable"},
                {kFailed, "run failed"}};
  std::string criteria;
  for (const auto& c : report.criteria) criteria += (criteria.empty() ? "" : " and ") + c;
  map.notes.push_back("Operable: " + criteria + ". Cells show " + report.shown_column +
                      " (worst case).");
  if (!report.scatter_name.empty()) {
    std::string coverage;
    for (const auto& t : report.tables)
      if (t.scatter_assessed) {
        coverage = Fixed(100 * *t.scatter_assessed, 1);
        break;
      }
    map.notes.push_back("% operable: share of the " + report.scatter_name +
                        " scatter diagram's sea states (Hs-Tz); the grid covers " + coverage +
                        "% of them, the rest count as not operable.");
  }
  return map;
}

void WriteOperabilityPng(const Manifest& m, const OperabilityReport& report,
                         const std::string& path) {
  HeatMapSize size;
  size.width_px = std::max<int>(900, 700 * static_cast<int>(report.tables.size()));
  WriteHeatMapPng(OperabilityHeatMap(m, report), path, size);
}

}  // namespace ahcsim

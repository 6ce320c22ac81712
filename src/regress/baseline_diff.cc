#include "regress/baseline_diff.h"

#include <cmath>

#include "io/number_format.h"
#include "regress/case_check.h"
#include "regress/tolerance.h"

namespace ahcsim::regress {
namespace {

std::string Change(double before, double after) {
  const double change = after - before;
  std::string text = change >= 0 ? "(+" : "(";
  text += FormatNumber(change);
  if (before != 0) text += ", " + FormatNumber(100.0 * change / std::fabs(before)) + " %";
  return text + ")";
}

}  // namespace

std::string DiffExpectedValues(const ExpectedValues& before, const ExpectedValues& after) {
  std::string out;
  for (const auto& [name, metrics] : after) {
    const auto old_case = before.find(name);
    for (const auto& [metric, v] : metrics) {
      const std::string key = "  " + name + "." + metric + ": ";
      if (old_case == before.end() || !old_case->second.count(metric)) {
        out += key + "(new) " + TableNumber(v) + "\n";
        continue;
      }
      const double old = old_case->second.at(metric);
      if (old != v && !(std::isnan(old) && std::isnan(v)))
        out += key + TableNumber(old) + " -> " + TableNumber(v) + " " + Change(old, v) + "\n";
    }
    if (old_case != before.end())
      for (const auto& [metric, v] : old_case->second)
        if (!metrics.count(metric)) out += "  " + name + "." + metric + ": (removed)\n";
  }
  for (const auto& [name, metrics] : before)
    if (!after.count(name)) out += "  " + name + ": (case removed)\n";
  return out;
}

std::string DiffGolden(const std::string& path, const SeriesTable* before,
                       const SeriesTable& after) {
  if (!before) {
    std::string cols;
    for (const auto& c : after.columns) cols += (cols.empty() ? "" : ", ") + c;
    return "  " + path + ": (new) " + std::to_string(after.time_s.size()) + " rows of " + cols +
           "\n";
  }
  std::string out;
  if (before->time_s.size() != after.time_s.size() ||
      (!after.time_s.empty() && before->time_s.back() != after.time_s.back()))
    out += "    time base: " + std::to_string(before->time_s.size()) + " -> " +
           std::to_string(after.time_s.size()) + " rows\n";
  for (std::size_t c = 0; c < after.columns.size(); ++c) {
    const std::string& name = after.columns[c];
    const int old = before->ColumnIndex(name);
    if (old < 0) {
      out += "    " + name + ": (new column)\n";
      continue;
    }
    const SeriesDifference d =
        MeasureDifference(after.time_s, after.values[c], before->time_s, before->values[old], 0.0);
    if (d.max_abs == 0 && d.uncovered == 0) continue;
    out += "    " + name + ": max |change| " + FormatNumber(d.max_abs);
    if (d.golden_range > 0) out += " (" + FormatNumber(d.max_abs / d.golden_range) + " of range)";
    out += " at t = " + FormatNumber(d.worst_time_s) + " s: " + TableNumber(d.worst_measured) +
           " -> " + TableNumber(d.worst_expected) + "\n";
  }
  for (const auto& name : before->columns)
    if (after.ColumnIndex(name) < 0) out += "    " + name + ": (column removed)\n";
  return out.empty() ? "" : "  " + path + ":\n" + out;
}

}  // namespace ahcsim::regress

#include "regress/tolerance.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "regress/series.h"

namespace ahcsim::regress {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Verdict Compare(double value, double limit) {
  Verdict v;
  v.value = value;
  v.limit = limit;
  v.margin = limit - value;
  v.passed = value <= limit;  // false for NaN
  return v;
}

}  // namespace

Verdict EvaluateMetricCheck(const MetricCheck& check, std::optional<double> expected,
                            double measured) {
  switch (check.kind) {
    case MetricCheckKind::kAbsolute:
    case MetricCheckKind::kRelative: {
      if (!expected) return {false, kNaN, kNaN, kNaN};
      const double error = std::fabs(measured - *expected);
      const double limit = check.kind == MetricCheckKind::kAbsolute
                               ? check.limit
                               : check.limit * std::fabs(*expected);
      return Compare(error, limit);
    }
    case MetricCheckKind::kAtLeast: {
      Verdict v{measured >= check.limit, measured, check.limit, measured - check.limit};
      return v;
    }
    case MetricCheckKind::kAtMost: {
      Verdict v{measured <= check.limit, measured, check.limit, check.limit - measured};
      return v;
    }
  }
  return {false, kNaN, kNaN, kNaN};
}

SeriesDifference MeasureDifference(const std::vector<double>& golden_t_s,
                                   const std::vector<double>& golden,
                                   const std::vector<double>& current_t_s,
                                   const std::vector<double>& current, double start_s) {
  SeriesDifference d;
  std::vector<double> t, g;
  for (std::size_t k = 0; k < golden_t_s.size(); ++k)
    if (golden_t_s[k] >= start_s) t.push_back(golden_t_s[k]), g.push_back(golden[k]);
  const std::vector<double> c = ResampleLinear(current_t_s, current, t);
  double sum_sq = 0, lo = 0, hi = 0;
  bool have_worst = false;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (!std::isfinite(c[k]) || !std::isfinite(g[k])) {
      if (d.uncovered++ == 0) d.first_uncovered_time_s = t[k];
      continue;
    }
    const double diff = c[k] - g[k];
    sum_sq += diff * diff;
    lo = d.samples == 0 ? g[k] : std::min(lo, g[k]);
    hi = d.samples == 0 ? g[k] : std::max(hi, g[k]);
    ++d.samples;
    if (!have_worst || std::fabs(diff) > d.max_abs) {
      have_worst = true;
      d.max_abs = std::fabs(diff);
      d.worst_time_s = t[k];
      d.worst_expected = g[k];
      d.worst_measured = c[k];
    }
  }
  d.rms = d.samples > 0 ? std::sqrt(sum_sq / static_cast<double>(d.samples)) : kNaN;
  d.golden_range = hi - lo;
  return d;
}

Verdict EvaluateSeriesCheck(const SeriesCheck& check, const SeriesDifference& d) {
  const double value = check.statistic == SeriesStatistic::kRms ? d.rms : d.max_abs;
  const double limit =
      check.scale == SeriesScale::kOfRange ? check.limit * d.golden_range : check.limit;
  Verdict v = Compare(d.samples > 0 ? value : kNaN, limit);
  if (d.uncovered > 0) v.passed = false;
  return v;
}

}  // namespace ahcsim::regress

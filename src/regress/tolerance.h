// Tolerance semantics (docs/regress.md): (check, expected, measured) => pass/fail with the value
// compared, the limit it is compared against, and the margin limit - value (>= 0 passes).
// Every comparison is inclusive: a value exactly at its limit passes. NaN never passes.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "regress/suite.h"

namespace ahcsim::regress {

struct Verdict {
  bool passed = false;
  double value = 0;   // what is compared: |error|, rms, max |d|, or the measured metric (bounds)
  double limit = 0;   // what it is compared against (tolerance in the metric's unit, or bound)
  double margin = 0;  // room left, in the metric's unit: positive passes, negative fails
};

// Metric checks. `expected` is needed for abs and rel (missing: fails with NaN margin).
//   abs: value = |m - e|, limit = tol            rel: value = |m - e|, limit = tol * |e|
//   min: value = m, margin = m - bound           max: value = m, margin = bound - m
Verdict EvaluateMetricCheck(const MetricCheck& check, std::optional<double> expected,
                            double measured);

// The differences of one column against its golden samples.
struct SeriesDifference {
  std::size_t samples = 0;  // golden samples compared (t >= start_s)
  double rms = 0;           // sqrt(mean d_k^2)
  double max_abs = 0;       // max |d_k|
  double golden_range = 0;  // max - min of the compared golden samples
  // The worst sample (largest |d_k|): where and what.
  double worst_time_s = 0, worst_expected = 0, worst_measured = 0;
  // Golden samples that the current run does not cover (it ended early) or that are NaN.
  std::size_t uncovered = 0;
  double first_uncovered_time_s = 0;
};

// d_k = current(t_k) - golden_k at golden samples t_k >= start_s, the current series linearly
// interpolated onto the golden time base. Times ascend in both.
SeriesDifference MeasureDifference(const std::vector<double>& golden_t_s,
                                   const std::vector<double>& golden,
                                   const std::vector<double>& current_t_s,
                                   const std::vector<double>& current, double start_s);

// rms/max against limit (absolute) or limit * golden_range (of range). Uncovered samples or no
// samples at all fail.
Verdict EvaluateSeriesCheck(const SeriesCheck& check, const SeriesDifference& difference);

}  // namespace ahcsim::regress

// One case's checks evaluated on its run outputs: (case spec, summary numbers, run series,
// golden series, expected values) => one result row per check, in suite order, metrics first.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "regress/series.h"
#include "regress/suite.h"
#include "regress/tolerance.h"

namespace ahcsim::regress {

// summary.json flattened to dotted keys ("event_counts.relief"); numbers, and booleans as 0/1.
using SummaryNumbers = std::map<std::string, double>;
SummaryNumbers ParseSummaryNumbers(const std::string& json_text, const std::string& source);
SummaryNumbers ReadSummaryNumbers(const std::string& path);  // throws SuiteError

enum class CheckStatus { kPass, kFail, kError, kSkipped };

struct CheckResult {
  std::string check;    // e.g. "compensation_efficiency rel 1e-6", "golden x_p_m rms_abs 1e-4"
  std::string subject;  // the metric or column checked ("run" for the run itself)
  bool series = false;  // a golden-column check
  CheckStatus status = CheckStatus::kPass;
  std::string expected, measured, margin;  // as the table shows them
  std::string message;                     // one line saying why it failed
  bool bad_input = false;  // the suite names something the run does not have (exit status 2)
  std::optional<SeriesDifference> difference;  // series checks
};

struct CaseData {
  const SummaryNumbers* summary = nullptr;
  const SeriesTable* run = nullptr;     // timeseries.csv, at least the golden columns
  const SeriesTable* golden = nullptr;  // null: no golden file yet
  const std::map<std::string, double>* expected = nullptr;  // null: nothing blessed yet
};

// The checks of `c` against `data`; the run is assumed complete (see RunCheck).
std::vector<CheckResult> EvaluateCase(const SuiteSpec& suite, const CaseSpec& c,
                                      const CaseData& data);

// The row for the run itself: passes on exit status 0.
CheckResult RunCheck(int exit_status, const std::string& detail);

// Rows for checks not evaluated (after a failed run), marked skipped.
std::vector<CheckResult> SkippedChecks(const CaseSpec& c, const std::string& reason);

// Compact number text for tables: 9 significant digits.
std::string TableNumber(double v);

}  // namespace ahcsim::regress

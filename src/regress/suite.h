// Physics regression suites (docs/regress.md): a TOML file of cases, each a scenario with --set
// overrides, checks on its summary metrics and, optionally, a golden time series with per-column
// tolerances. The loader validates the whole file and refuses it with one line naming the file,
// the line, the key and the valid choices.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace ahcsim::regress {

// Bad suite or baseline input; what() is the one-line message the CLI prints (exit status 2).
class SuiteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A check on one summary.json number (docs/regress.md, "Metric checks").
enum class MetricCheckKind {
  kAbsolute,  // |measured - expected| <= limit
  kRelative,  // |measured - expected| <= limit * |expected|
  kAtLeast,   // measured >= limit
  kAtMost,    // measured <= limit
};

struct MetricCheck {
  std::string metric;  // dotted path in summary.json, e.g. "event_counts.relief"
  MetricCheckKind kind = MetricCheckKind::kAbsolute;
  double limit = 0;  // the tolerance (absolute, relative) or the bound (at least, at most)
  // `value = ...` in the suite: a hand-pinned expected value that --update leaves alone. Without
  // it the expected value comes from the generated expected file.
  std::optional<double> pinned_expected;
  bool NeedsExpected() const {
    return kind == MetricCheckKind::kAbsolute || kind == MetricCheckKind::kRelative;
  }
};

// A check on one golden column, on the differences d_k = current(t_k) - golden_k at the golden
// samples t_k >= start_s (docs/regress.md, "Golden series checks").
enum class SeriesStatistic { kRms, kMax };  // sqrt(mean d_k^2) or max |d_k|
enum class SeriesScale {
  kAbsolute,  // the limit is in the column's unit
  kOfRange,   // the limit is a fraction of the golden column's range (max - min)
};

struct SeriesCheck {
  std::string column;
  SeriesStatistic statistic = SeriesStatistic::kRms;
  SeriesScale scale = SeriesScale::kAbsolute;
  double limit = 0;
};

struct GoldenSpec {
  std::string path;                  // the golden CSV, resolved against the suite's folder
  double rate_hz = 10;               // decimation rate --update writes
  double start_s = 0;                // samples before this time are not compared
  std::vector<std::string> columns;  // stored columns (after "time"), in suite order
  std::vector<SeriesCheck> checks;
};

struct CaseSpec {
  std::string name;               // [A-Za-z0-9_-]+, unique: names the golden file and output folder
  std::string scenario_path;      // resolved against the suite's folder
  std::vector<std::string> sets;  // --set overrides, "key=value"
  std::string description;
  std::vector<MetricCheck> metrics;
  std::optional<GoldenSpec> golden;
  int line = 0;  // of the [[case]] header in the suite file
};

struct SuiteSpec {
  std::string path;           // the suite file as given
  std::string name;           // [suite] name, default: the file stem
  std::string expected_path;  // generated expected values, default <folder>/<stem>.expected.toml
  std::vector<CaseSpec> cases;
};

// Keys a check table may hold (metrics and golden columns); for messages and docs.
std::string MetricCheckKeys();  // "abs, rel, min, max, value"
std::string SeriesCheckKeys();  // "rms_abs, max_abs, rms_of_range, max_of_range"

// One-line name of a check as the table and the JUnit file show it, e.g. "rel 1e-6",
// ">= 0.95", "rms_of_range 1e-5".
std::string DescribeMetricCheck(const MetricCheck& check);
std::string DescribeSeriesCheck(const SeriesCheck& check);

// Reads and validates `path`. Throws SuiteError.
SuiteSpec LoadSuite(const std::string& path);
// The same from text in memory; relative paths resolve against the folder of `path`.
SuiteSpec ParseSuite(const std::string& toml_text, const std::string& path);

}  // namespace ahcsim::regress

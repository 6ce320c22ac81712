#include "regress/case_check.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "io/number_format.h"
#include "io/number_format_as.h"
#include "io/read_file.h"

namespace ahcsim::regress {
namespace {

void Flatten(const nlohmann::json& j, const std::string& prefix, SummaryNumbers* out) {
  for (const auto& [k, v] : j.items()) {
    const std::string key = prefix + k;
    if (v.is_object())
      Flatten(v, key + ".", out);
    else if (v.is_boolean())
      (*out)[key] = v.get<bool>() ? 1.0 : 0.0;
    else if (v.is_number())
      (*out)[key] = v.get<double>();
  }
}

std::string Keys(const SummaryNumbers& s) {
  std::string out;
  for (const auto& [k, v] : s) out += (out.empty() ? "" : ", ") + k;
  return out;
}

std::string Where(const SuiteSpec& suite, const CaseSpec& c) {
  return suite.path + ":" + std::to_string(c.line) + ": case " + c.name + ": ";
}

CheckResult MetricRow(const SuiteSpec& suite, const CaseSpec& c, const MetricCheck& m,
                      const CaseData& data) {
  CheckResult r;
  r.check = m.metric + " " + DescribeMetricCheck(m);
  r.subject = m.metric;
  const auto found = data.summary->find(m.metric);
  if (found == data.summary->end()) {
    r.status = CheckStatus::kError;
    r.bad_input = true;
    r.message = Where(suite, c) + "metrics." + m.metric +
                ": no such number in summary.json (valid: " + Keys(*data.summary) + ")";
    return r;
  }
  const double measured = found->second;
  std::optional<double> expected = m.pinned_expected;
  if (m.NeedsExpected() && !expected && data.expected) {
    const auto e = data.expected->find(m.metric);
    if (e != data.expected->end()) expected = e->second;
  }
  const Verdict v = EvaluateMetricCheck(m, expected, measured);
  r.measured = TableNumber(measured);
  r.margin = TableNumber(v.margin);
  r.status = v.passed ? CheckStatus::kPass : CheckStatus::kFail;
  if (m.NeedsExpected()) {
    if (!expected) {
      r.expected = "(none)";
      r.margin = "-";
      r.message = "no expected value for " + m.metric + " in " + suite.expected_path +
                  ": bless one with `ahcsim regress " + suite.path + " --update`";
      return r;
    }
    r.expected = TableNumber(*expected);
    if (!v.passed)
      r.message = m.metric + ": |measured - expected| = " + FormatNumber(v.value) +
                  " exceeds the tolerance " + FormatNumber(v.limit) + " (expected " +
                  TableNumber(*expected) + ", measured " + TableNumber(measured) + ")";
  } else {
    r.expected = DescribeMetricCheck(m);
    if (!v.passed)
      r.message = m.metric + " = " + TableNumber(measured) + " violates the bound " +
                  DescribeMetricCheck(m);
  }
  return r;
}

std::vector<CheckResult> SeriesRows(const SuiteSpec& suite, const CaseSpec& c,
                                    const CaseData& data) {
  const GoldenSpec& g = *c.golden;
  std::vector<CheckResult> rows;
  for (const SeriesCheck& s : g.checks) {
    CheckResult r;
    r.check = "golden " + s.column + " " + DescribeSeriesCheck(s);
    r.subject = s.column;
    r.series = true;
    const int run_col = data.run->ColumnIndex(s.column);
    if (run_col < 0) {
      r.status = CheckStatus::kError;
      r.bad_input = true;
      r.message =
          Where(suite, c) + "golden.columns." + s.column + ": no such column in timeseries.csv";
      rows.push_back(r);
      continue;
    }
    const int golden_col = data.golden ? data.golden->ColumnIndex(s.column) : -1;
    if (golden_col < 0) {
      r.status = CheckStatus::kFail;
      r.expected = "(none)";
      r.margin = "-";
      r.message =
          (data.golden ? g.path + " has no column " + s.column : "no golden file " + g.path) +
          ": bless it with `ahcsim regress " + suite.path + " --update`";
      rows.push_back(r);
      continue;
    }
    const SeriesDifference d =
        MeasureDifference(data.golden->time_s, data.golden->values[golden_col], data.run->time_s,
                          data.run->values[run_col], g.start_s);
    const Verdict v = EvaluateSeriesCheck(s, d);
    const std::string stat = s.statistic == SeriesStatistic::kRms ? "rms " : "max ";
    r.expected = stat + "<= " + TableNumber(v.limit);
    r.measured = stat + TableNumber(v.value);
    r.margin = TableNumber(v.margin);
    r.status = v.passed ? CheckStatus::kPass : CheckStatus::kFail;
    r.difference = d;
    if (d.uncovered > 0) {
      r.message = s.column + ": the run does not cover " + std::to_string(d.uncovered) +
                  " golden samples from t = " + FormatNumber(d.first_uncovered_time_s) + " s";
    } else if (d.samples == 0) {
      r.message = s.column + ": no golden samples at t >= " + FormatNumber(g.start_s) + " s";
    } else if (!v.passed) {
      r.message = s.column + ": " + stat + "|current - golden| = " + FormatNumber(v.value) +
                  " exceeds " + FormatNumber(v.limit) +
                  (s.scale == SeriesScale::kOfRange
                       ? " (" + FormatNumber(s.limit) + " of the golden range " +
                             FormatNumber(d.golden_range) + ")"
                       : "") +
                  "; worst sample t = " + FormatNumber(d.worst_time_s) + " s: " + s.column +
                  " expected " + TableNumber(d.worst_expected) + ", measured " +
                  TableNumber(d.worst_measured);
    }
    rows.push_back(r);
  }
  return rows;
}

}  // namespace

SummaryNumbers ParseSummaryNumbers(const std::string& json_text, const std::string& source) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(json_text);
  } catch (const nlohmann::json::exception& e) {
    throw SuiteError(source + ": not valid JSON: " + e.what());
  }
  if (!j.is_object()) throw SuiteError(source + ": expected a JSON object");
  SummaryNumbers out;
  Flatten(j, "", &out);
  return out;
}

SummaryNumbers ReadSummaryNumbers(const std::string& path) {
  const std::optional<std::string> text = ReadFileText(path);
  if (!text) throw SuiteError(path + ": cannot read the file");
  return ParseSummaryNumbers(*text, path);
}

std::string TableNumber(double v) {
  return FormatNumberAs(v, "%.9g");
}

std::vector<CheckResult> EvaluateCase(const SuiteSpec& suite, const CaseSpec& c,
                                      const CaseData& data) {
  std::vector<CheckResult> rows;
  for (const MetricCheck& m : c.metrics) rows.push_back(MetricRow(suite, c, m, data));
  if (c.golden) {
    std::vector<CheckResult> series = SeriesRows(suite, c, data);
    rows.insert(rows.end(), series.begin(), series.end());
  }
  return rows;
}

CheckResult RunCheck(int exit_status, const std::string& detail) {
  CheckResult r;
  r.check = "run";
  r.subject = "run";
  r.expected = "exit 0";
  r.measured = "exit " + std::to_string(exit_status);
  r.margin = "-";
  r.status = exit_status == 0 ? CheckStatus::kPass : CheckStatus::kError;
  if (exit_status != 0) r.message = detail;
  return r;
}

std::vector<CheckResult> SkippedChecks(const CaseSpec& c, const std::string& reason) {
  std::vector<CheckResult> rows;
  for (const MetricCheck& m : c.metrics) {
    CheckResult r;
    r.check = m.metric + " " + DescribeMetricCheck(m);
    r.subject = m.metric;
    r.status = CheckStatus::kSkipped;
    r.expected = r.measured = r.margin = "-";
    r.message = reason;
    rows.push_back(r);
  }
  if (c.golden)
    for (const SeriesCheck& s : c.golden->checks) {
      CheckResult r;
      r.check = "golden " + s.column + " " + DescribeSeriesCheck(s);
      r.subject = s.column;
      r.series = true;
      r.status = CheckStatus::kSkipped;
      r.expected = r.measured = r.margin = "-";
      r.message = reason;
      rows.push_back(r);
    }
  return rows;
}

}  // namespace ahcsim::regress

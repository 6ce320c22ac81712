#include "regress/report.h"

#include <algorithm>
#include <array>

#include "io/number_format.h"

namespace ahcsim::regress {

Tally Count(const std::vector<CaseReport>& cases) {
  Tally t;
  for (const auto& c : cases) {
    bool case_failed = false;
    for (const auto& r : c.checks) {
      ++t.checks;
      t.passed += r.status == CheckStatus::kPass;
      t.failed += r.status == CheckStatus::kFail;
      t.errors += r.status == CheckStatus::kError;
      t.skipped += r.status == CheckStatus::kSkipped;
      case_failed =
          case_failed || r.status == CheckStatus::kFail || r.status == CheckStatus::kError;
      t.bad_input = t.bad_input || r.bad_input;
    }
    t.failed_cases += case_failed;
  }
  return t;
}

std::string ResultWord(CheckStatus status) {
  switch (status) {
    case CheckStatus::kPass:
      return "PASS";
    case CheckStatus::kFail:
      return "FAIL";
    case CheckStatus::kError:
      return "ERROR";
    case CheckStatus::kSkipped:
      return "SKIP";
  }
  return {};
}

std::string FormatTable(const std::vector<CaseReport>& cases) {
  using Row = std::array<std::string, 6>;
  std::vector<Row> rows{{"case", "check", "expected", "measured", "margin", "result"}};
  for (const auto& c : cases)
    for (const auto& r : c.checks)
      rows.push_back({c.name, r.check, r.expected, r.measured, r.margin, ResultWord(r.status)});
  std::array<std::size_t, 6> width{};
  for (const auto& row : rows)
    for (std::size_t i = 0; i < row.size(); ++i) width[i] = std::max(width[i], row[i].size());
  std::string out;
  const auto line = [&](const Row& row) {
    std::string text;
    for (std::size_t i = 0; i < row.size(); ++i) {
      text += row[i];
      if (i + 1 < row.size()) text += std::string(width[i] - row[i].size() + 2, ' ');
    }
    out += text + "\n";
  };
  line(rows[0]);
  std::string rule;
  for (std::size_t i = 0; i < width.size(); ++i)
    rule += std::string(width[i], '-') + (i + 1 < width.size() ? "  " : "");
  out += rule + "\n";
  for (std::size_t i = 1; i < rows.size(); ++i) line(rows[i]);
  return out;
}

std::string FormatFailures(const std::vector<CaseReport>& cases) {
  std::string out;
  for (const auto& c : cases)
    for (const auto& r : c.checks) {
      if (r.status != CheckStatus::kFail && r.status != CheckStatus::kError) continue;
      out += ResultWord(r.status) + " " + c.name + ": " + r.check + "\n  " + r.message + "\n";
      if (r.series)
        if (const auto p = c.plots.find(r.subject); p != c.plots.end())
          out += "  plot: " + p->second + "\n";
    }
  return out;
}

std::vector<JUnitSuite> ToJUnit(const std::string& suite_name,
                                const std::vector<CaseReport>& cases) {
  std::vector<JUnitSuite> out;
  for (const auto& c : cases) {
    JUnitSuite s;
    s.name = suite_name + "." + c.name;
    s.time_s = c.wall_time_s;
    s.properties.emplace_back("scenario", c.scenario_path);
    std::string sets;
    for (const auto& x : c.sets) sets += (sets.empty() ? "" : " ") + x;
    if (!sets.empty()) s.properties.emplace_back("set", sets);
    s.properties.emplace_back("output_dir", c.output_dir);
    for (const auto& r : c.checks) {
      JUnitCase t;
      t.classname = s.name;
      t.name = r.check;
      if (r.check == "run") t.time_s = c.wall_time_s;
      switch (r.status) {
        case CheckStatus::kPass:
          t.outcome = JUnitCase::Outcome::kPassed;
          break;
        case CheckStatus::kFail:
          t.outcome = JUnitCase::Outcome::kFailure;
          break;
        case CheckStatus::kError:
          t.outcome = JUnitCase::Outcome::kError;
          break;
        case CheckStatus::kSkipped:
          t.outcome = JUnitCase::Outcome::kSkipped;
          break;
      }
      t.message = r.message;
      if (t.outcome == JUnitCase::Outcome::kFailure || t.outcome == JUnitCase::Outcome::kError) {
        t.details = "case " + c.name + ", " + (r.series ? "column " : "check ") + r.subject +
                    "\nexpected: " + r.expected + "\nmeasured: " + r.measured +
                    "\nmargin: " + r.margin + "\n";
        if (r.difference && r.difference->samples > 0)
          t.details += "worst sample: t = " + FormatNumber(r.difference->worst_time_s) +
                       " s, column " + r.subject + ", expected " +
                       TableNumber(r.difference->worst_expected) + ", measured " +
                       TableNumber(r.difference->worst_measured) + "\n";
        if (const auto p = c.plots.find(r.subject); r.series && p != c.plots.end())
          t.details += "plot: " + p->second + "\n";
      }
      s.cases.push_back(t);
    }
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace ahcsim::regress

// The results of a regression run, as a text table (case, check, expected, measured, margin,
// result), the failure explanations below it, and the JUnit report (one <testsuite> per case,
// one <testcase> per check).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "regress/case_check.h"
#include "regress/junit.h"

namespace ahcsim::regress {

struct CaseReport {
  std::string name;
  std::string scenario_path;
  std::vector<std::string> sets;
  std::string output_dir;  // where the run wrote timeseries.csv and summary.json
  double wall_time_s = 0;
  std::vector<CheckResult> checks;           // the "run" row first
  std::map<std::string, std::string> plots;  // failing column => overlay PNG
};

struct Tally {
  int checks = 0, passed = 0, failed = 0, errors = 0, skipped = 0, failed_cases = 0;
  bool bad_input = false;
};
Tally Count(const std::vector<CaseReport>& cases);

std::string ResultWord(CheckStatus status);  // PASS, FAIL, ERROR, SKIP

// Aligned table, one row per check.
std::string FormatTable(const std::vector<CaseReport>& cases);
// One block per failing check: its message and, for series, the plot.
std::string FormatFailures(const std::vector<CaseReport>& cases);

std::vector<JUnitSuite> ToJUnit(const std::string& suite_name,
                                const std::vector<CaseReport>& cases);

}  // namespace ahcsim::regress

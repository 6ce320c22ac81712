// `ahcsim regress SUITE.toml [-j N] [--junit FILE] [--update] [-o DIR] [--case NAME]...`:
// runs a physics regression suite (docs/regress.md). Cases run in parallel, each through
// RunScenarioCommand into DIR/<case>/; their summary metrics and golden columns are checked,
// a table goes to stdout, failing golden columns get an overlay plot, and --junit writes a
// JUnit XML report. --update blesses the current results as the new baselines (refused when
// the CI environment variable is set).
#pragma once

#include <string>
#include <vector>

namespace ahcsim {

struct RegressOptions {
  std::string suite_path;
  int jobs = 0;                         // parallel cases; <= 0: std::thread::hardware_concurrency()
  std::string junit_path;               // empty: no JUnit report
  bool update = false;                  // rewrite golden files and expected values from this run
  std::string output_dir;               // empty: renders/regress/<suite name>/
  std::vector<std::string> only_cases;  // empty: every case
};

// Exit status: 0 every check passed; 1 a check failed or a run failed (diverged, rendering);
// 2 bad input: the suite, a scenario or a baseline file is invalid, a check names a metric or
// column the run does not have, or --update under CI. Messages go to stderr, one line each.
int RegressCommand(const RegressOptions& options);

}  // namespace ahcsim

#include "app/regress_command.h"

#include <mujoco/mujoco.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

#include "app/build.h"
#include "app/exit_with_error.h"
#include "app/regress_plots.h"
#include "app/run.h"
#include "io/atomic_file.h"
#include "io/number_format.h"
#include "io/read_file.h"
#include "regress/baseline_diff.h"
#include "regress/case_check.h"
#include "regress/expected_values.h"
#include "regress/report.h"
#include "regress/series.h"
#include "regress/suite.h"
#include "render/image.h"

namespace ahcsim {
namespace {

namespace fs = std::filesystem;
using regress::CaseSpec;
using regress::SuiteError;
using regress::SuiteSpec;

// A case with its scenario loaded and its folder chosen.
struct PreparedCase {
  const CaseSpec* spec = nullptr;
  std::optional<Scenario> scenario;
  std::string dir;
};

// What one run left behind, read on the worker thread.
struct RunOutput {
  int status = -1;
  double wall_time_s = 0;
  regress::SummaryNumbers summary;
  regress::SeriesTable series;  // the golden columns of timeseries.csv
  std::string read_error;       // outputs missing or unreadable
};

std::string Versions() {
  return std::string("ahcsim ") + AHCSIM_VERSION + ", MuJoCo " + mj_versionString();
}

// Now in UTC as ISO 8601 without a zone, the JUnit timestamp form: "2024-05-01T12:00:00".
std::string UtcTimestamp() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &utc);
  return buf;
}

std::string HostName() {
  char buf[256] = "";
  if (gethostname(buf, sizeof buf - 1) != 0) return {};
  return buf;
}

// "1 case", "3 cases".
std::string CountText(std::size_t n, const std::string& noun) {
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

std::string Seconds(double t_s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f s", t_s);
  return buf;
}

// The file's text; empty when it cannot be read (then it differs from what is to be written).
std::string ReadText(const std::string& path) {
  return ReadFileText(path).value_or("");
}

std::string RunFailureText(int status) {
  switch (status) {
    case 2:
      return "exit status 2: the scenario was refused (message above)";
    case 3:
      return "exit status 3: the run diverged (summary.json events)";
    case 4:
      return "exit status 4: rendering failed";
    default:
      return "exit status " + std::to_string(status);
  }
}

RunOutput RunOne(const PreparedCase& c) {
  RunOutput out;
  std::error_code ec;
  fs::remove_all(fs::path(c.dir) / "failures", ec);  // plots of an earlier run
  const auto wall0 = std::chrono::steady_clock::now();
  out.status = RunScenarioCommand(*c.scenario, {c.dir, /*quiet=*/true, /*video=*/false});
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  if (out.status != 0) return out;
  try {
    out.summary = regress::ReadSummaryNumbers(c.dir + "/summary.json");
    if (c.spec->golden)
      out.series = regress::ReadSeriesCsv(c.dir + "/timeseries.csv", c.spec->golden->columns);
  } catch (const SuiteError& e) {
    out.read_error = e.what();
  }
  return out;
}

// Runs every case on a pool of `jobs` threads; a line per finished case on stderr.
std::vector<RunOutput> RunAll(const std::vector<PreparedCase>& cases, int jobs) {
  std::vector<RunOutput> outputs(cases.size());
  std::atomic<std::size_t> next{0};
  std::mutex print;
  std::size_t done = 0;
  const auto worker = [&] {
    for (std::size_t i = next++; i < cases.size(); i = next++) {
      outputs[i] = RunOne(cases[i]);
      const std::lock_guard<std::mutex> lock(print);
      ++done;
      std::cerr << "regress: [" << done << "/" << cases.size() << "] " << cases[i].spec->name
                << ": " << (outputs[i].status == 0 ? "ran" : RunFailureText(outputs[i].status))
                << " in " << Seconds(outputs[i].wall_time_s) << "\n";
    }
  };
  const int n = std::max(1, std::min<int>(jobs, static_cast<int>(cases.size())));
  std::vector<std::thread> pool;
  for (int k = 0; k < n; ++k) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  return outputs;
}

// The scenario path relative to the suite's folder, as the suite names it.
std::string ScenarioAsWritten(const SuiteSpec& suite, const CaseSpec& c) {
  if (fs::path(c.scenario_path).is_absolute()) return c.scenario_path;
  std::error_code ec;
  const fs::path dir = fs::absolute(fs::path(suite.path), ec).parent_path();
  const fs::path rel = fs::absolute(c.scenario_path, ec).lexically_relative(dir);
  return rel.empty() ? c.scenario_path : rel.generic_string();
}

std::string GoldenText(const SuiteSpec& suite, const CaseSpec& c, const regress::SeriesTable& run,
                       regress::SeriesTable* parsed) {
  regress::SeriesTable g =
      regress::DecimateForGolden(run, c.golden->columns, c.golden->rate_hz, c.name);
  std::string sets;
  for (const auto& s : c.sets) sets += " --set " + s;
  g.comments = {
      "ahcsim regress golden series: case " + c.name + " of " +
          fs::path(suite.path).filename().string(),
      "scenario " + ScenarioAsWritten(suite, c) + sets,
      FormatNumber(c.golden->rate_hz) +
          " Hz, linearly interpolated from the run's timeseries.csv; 10 significant digits",
      "written by `ahcsim regress --update` (" + Versions() + "); do not edit by hand"};
  const std::string text = regress::FormatGoldenCsv(g);
  *parsed = regress::ParseSeriesCsv(text, c.golden->path);
  return text;
}

// --update blesses only a complete run: false (message printed) if a case failed or its outputs
// could not be read.
bool EveryCaseRan(const std::vector<PreparedCase>& cases, const std::vector<RunOutput>& outputs) {
  for (std::size_t i = 0; i < cases.size(); ++i)
    if (outputs[i].status != 0 || !outputs[i].read_error.empty()) {
      std::cerr << "ahcsim: regress --update: case " << cases[i].spec->name << ": "
                << (outputs[i].status != 0 ? RunFailureText(outputs[i].status)
                                           : outputs[i].read_error)
                << "; nothing was updated\n";
      return false;
    }
  return true;
}

// (path, text) pairs, each written atomically (its folder made); false (message printed) at the
// first that fails.
bool WriteBlessedFiles(const std::vector<std::pair<std::string, std::string>>& files) {
  for (const auto& [path, text] : files) {
    const fs::path parent = fs::path(path).parent_path();
    std::error_code ec;
    if (!parent.empty()) fs::create_directories(parent, ec);
    try {
      WriteFileAtomically(path, text);
    } catch (const std::exception& e) {
      std::cerr << "ahcsim: regress --update: " << e.what() << "\n";
      return false;
    }
    std::cout << "regress --update: wrote " << path << " (" << text.size() << " bytes)\n";
  }
  return true;
}

// --update: new expected values and golden files from `outputs`, the diff, then the files.
// Returns false (message printed) if nothing could be blessed.
bool Bless(const SuiteSpec& suite, const std::vector<PreparedCase>& cases,
           const std::vector<RunOutput>& outputs, regress::ExpectedValues* expected,
           std::vector<std::optional<regress::SeriesTable>>* goldens, bool* bad_input) {
  if (!EveryCaseRan(cases, outputs)) return false;
  regress::ExpectedValues after;
  for (const auto& [name, values] : *expected)  // cases not run this time keep their values
    for (const auto& c : suite.cases)
      if (c.name == name) after[name] = values;
  std::vector<std::pair<std::string, std::string>> files;  // path, text
  std::string golden_diff;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const CaseSpec& c = *cases[i].spec;
    std::map<std::string, double> values;
    for (const auto& metric : regress::MetricsToBless(c)) {
      const auto v = outputs[i].summary.find(metric);
      if (v == outputs[i].summary.end()) {
        std::cerr << "ahcsim: " << suite.path << ":" << c.line << ": case " << c.name
                  << ": metrics." << metric << ": no such number in summary.json\n";
        *bad_input = true;
        return false;
      }
      values[metric] = v->second;
    }
    if (values.empty())
      after.erase(c.name);
    else
      after[c.name] = values;
    if (!c.golden) continue;
    regress::SeriesTable parsed;
    std::string text;
    try {
      text = GoldenText(suite, c, outputs[i].series, &parsed);
    } catch (const SuiteError& e) {
      std::cerr << "ahcsim: " << suite.path << ":" << c.line << ": case " << c.name
                << ": golden.columns: " << e.what() << " in timeseries.csv\n";
      *bad_input = true;
      return false;
    }
    const regress::SeriesTable* before = (*goldens)[i] ? &*(*goldens)[i] : nullptr;
    if (!before || ReadText(c.golden->path) != text) {
      const std::string diff = regress::DiffGolden(c.golden->path, before, parsed);
      golden_diff += diff.empty() ? "  " + c.golden->path + ": header comment only\n" : diff;
      files.emplace_back(c.golden->path, text);
    }
    (*goldens)[i] = std::move(parsed);
  }
  const std::string expected_text = regress::FormatExpectedValues(suite, after, Versions());
  const std::string expected_diff = regress::DiffExpectedValues(*expected, after);
  if (ReadText(suite.expected_path) != expected_text)
    files.emplace_back(suite.expected_path, expected_text);

  std::cout << "regress --update: expected values (" << suite.expected_path << "):\n"
            << (expected_diff.empty() ? "  no changes\n" : expected_diff);
  std::cout << "regress --update: golden files:\n"
            << (golden_diff.empty() ? "  no changes\n" : golden_diff);
  if (!WriteBlessedFiles(files)) return false;
  *expected = std::move(after);
  return true;
}

// --update under CI is refused before anything runs.
bool UpdateRefusedUnderCi(const RegressOptions& options) {
  const char* ci = std::getenv("CI");
  if (!options.update || !ci || !*ci) return false;
  std::cerr << "ahcsim: regress --update: refused because the CI environment variable is set (CI="
            << ci << "); bless baselines deliberately on a developer machine\n";
  return true;
}

// The cases to run (--case), each with its scenario loaded and its golden file read. False (the
// message printed) on bad input.
bool PrepareCases(const RegressOptions& options, const SuiteSpec& suite,
                  std::vector<PreparedCase>* cases,
                  std::vector<std::optional<regress::SeriesTable>>* goldens) {
  const auto selected = [&](const std::string& name) {
    return options.only_cases.empty() ||
           std::find(options.only_cases.begin(), options.only_cases.end(), name) !=
               options.only_cases.end();
  };
  for (const auto& name : options.only_cases)
    if (std::none_of(suite.cases.begin(), suite.cases.end(),
                     [&](const CaseSpec& c) { return c.name == name; })) {
      std::string valid;
      for (const auto& c : suite.cases) valid += (valid.empty() ? "" : ", ") + c.name;
      std::cerr << "ahcsim: " << suite.path << ": --case " << name
                << ": no such case (valid: " << valid << ")\n";
      return false;
    }
  const std::string out_dir =
      options.output_dir.empty() ? "renders/regress/" + suite.name : options.output_dir;
  for (const auto& c : suite.cases) {
    if (!selected(c.name)) continue;
    PreparedCase p;
    p.spec = &c;
    p.dir = (fs::path(out_dir) / c.name).string();
    std::vector<std::string> sets = c.sets;
    // Regression needs the numbers only: no plots, no video.
    sets.insert(sets.end(), {"output.plots=false", "output.video=false"});
    try {
      p.scenario.emplace(LoadScenarioFile(c.scenario_path, sets));
      if (c.golden && fs::exists(c.golden->path))
        goldens->emplace_back(regress::ReadSeriesCsv(c.golden->path));
      else
        goldens->emplace_back();
    } catch (const ScenarioError& e) {
      std::cerr << "ahcsim: " << suite.path << ":" << c.line << ": case " << c.name << ": "
                << e.what() << "\n";
      return false;
    } catch (const SuiteError& e) {
      std::cerr << "ahcsim: " << e.what() << "\n";
      return false;
    }
    cases->push_back(std::move(p));
  }
  return true;
}

// One case's report: the run row, then its checks (skipped if the run failed). Failing golden
// columns add a plot request.
regress::CaseReport ReportCase(const SuiteSpec& suite, const PreparedCase& p, const RunOutput& o,
                               const regress::SeriesTable* golden,
                               const regress::ExpectedValues& expected,
                               std::vector<OverlayPlotRequest>* plots) {
  const CaseSpec& c = *p.spec;
  regress::CaseReport r;
  r.name = c.name;
  r.scenario_path = c.scenario_path;
  r.sets = c.sets;
  r.output_dir = p.dir;
  r.wall_time_s = o.wall_time_s;
  if (o.status != 0 || !o.read_error.empty()) {
    const std::string why = o.status != 0 ? RunFailureText(o.status) : o.read_error;
    r.checks.push_back(regress::RunCheck(o.status != 0 ? o.status : 1, why));
    const auto skipped = regress::SkippedChecks(c, "not evaluated: the run failed");
    r.checks.insert(r.checks.end(), skipped.begin(), skipped.end());
    return r;
  }
  r.checks.push_back(regress::RunCheck(0, ""));
  const auto e = expected.find(c.name);
  regress::CaseData data;
  data.summary = &o.summary;
  data.run = &o.series;
  data.golden = golden;
  data.expected = e != expected.end() ? &e->second : nullptr;
  const auto checks = regress::EvaluateCase(suite, c, data);
  r.checks.insert(r.checks.end(), checks.begin(), checks.end());
  for (const auto& check : checks) {
    if (!check.series || check.status != regress::CheckStatus::kFail || !check.difference ||
        check.difference->samples == 0 || r.plots.count(check.subject))
      continue;
    r.plots[check.subject] = (fs::path(p.dir) / "failures" / (check.subject + ".png")).string();
    plots->push_back({c.name, check.subject, golden, &o.series, c.golden->start_s,
                      check.difference->worst_time_s});
  }
  return r;
}

// Plots on this thread, after the runs (drawn on the CPU). A plot that cannot be drawn
// is a warning; the failure it illustrates is reported anyway.
void DrawPlots(const std::vector<PreparedCase>& cases,
               const std::vector<std::vector<OverlayPlotRequest>>& requests,
               std::vector<regress::CaseReport>* reports) {
  for (std::size_t i = 0; i < cases.size(); ++i) {
    if (requests[i].empty()) continue;
    try {
      WriteOverlayPlots(requests[i], (fs::path(cases[i].dir) / "failures").string());
    } catch (const RenderError& e) {
      std::cerr << "ahcsim: regress: case " << cases[i].spec->name
                << ": cannot draw the overlay plots: " << e.what() << "\n";
      (*reports)[i].plots.clear();
    }
  }
}

void PrintReport(const SuiteSpec& suite, const std::vector<regress::CaseReport>& reports,
                 const regress::Tally& tally) {
  std::cout << regress::FormatTable(reports);
  const std::string failures = regress::FormatFailures(reports);
  if (!failures.empty()) std::cout << "\n" << failures;
  std::cout << "\nregress: " << suite.name << ": " << CountText(reports.size(), "case") << ", "
            << tally.checks << " checks: " << tally.passed << " passed, " << tally.failed
            << " failed, " << tally.errors << " errors, " << tally.skipped << " skipped";
  if (tally.failed_cases > 0)
    std::cout << " (" << CountText(static_cast<std::size_t>(tally.failed_cases), "case")
              << " failing)";
  std::cout << "\n";
  for (const auto& r : reports)
    for (const auto& check : r.checks)
      if (check.bad_input) std::cerr << "ahcsim: " << check.message << "\n";
}

bool WriteJUnit(const std::string& path, const SuiteSpec& suite,
                const std::vector<regress::CaseReport>& reports, const std::string& started) {
  const fs::path parent = fs::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty()) fs::create_directories(parent, ec);
  try {
    std::vector<regress::JUnitSuite> junit = regress::ToJUnit(suite.name, reports);
    const std::string host = HostName();
    for (auto& s : junit) s.timestamp = started, s.hostname = host;
    WriteFileAtomically(path, regress::FormatJUnit(suite.name, junit));
  } catch (const std::exception& e) {
    std::cerr << "ahcsim: regress: --junit: " << e.what() << "\n";
    return false;
  }
  std::cout << "regress: JUnit report: " << fs::absolute(path).string() << "\n";
  return true;
}

}  // namespace

int RegressCommand(const RegressOptions& options) {
  if (UpdateRefusedUnderCi(options)) return 2;
  SuiteSpec suite;
  regress::ExpectedValues expected;
  try {
    suite = regress::LoadSuite(options.suite_path);
    expected = regress::LoadExpectedValues(suite.expected_path);
  } catch (const SuiteError& e) {
    return ExitWithError(e, 2);
  }
  std::vector<PreparedCase> cases;
  std::vector<std::optional<regress::SeriesTable>> goldens;
  if (!PrepareCases(options, suite, &cases, &goldens)) return 2;

  const std::string started = UtcTimestamp();
  const int jobs = options.jobs > 0
                       ? options.jobs
                       : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const std::vector<RunOutput> outputs = RunAll(cases, jobs);
  if (options.update) {
    bool bad_input = false;
    if (!Bless(suite, cases, outputs, &expected, &goldens, &bad_input)) return bad_input ? 2 : 1;
  }

  std::vector<regress::CaseReport> reports;
  std::vector<std::vector<OverlayPlotRequest>> plots(cases.size());
  for (std::size_t i = 0; i < cases.size(); ++i)
    reports.push_back(ReportCase(suite, cases[i], outputs[i], goldens[i] ? &*goldens[i] : nullptr,
                                 expected, &plots[i]));
  DrawPlots(cases, plots, &reports);
  const regress::Tally tally = regress::Count(reports);
  PrintReport(suite, reports, tally);
  if (!options.junit_path.empty() && !WriteJUnit(options.junit_path, suite, reports, started))
    return 2;
  if (tally.bad_input) return 2;
  return tally.failed + tally.errors > 0 ? 1 : 0;
}

}  // namespace ahcsim

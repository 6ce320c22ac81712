// End-to-end: `ahcsim sweep` and `ahcsim merge` as a user (or a Slurm job) runs them. Tables,
// determinism across -j and shards, resume after a SIGKILL, failing cases and refusals.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <lodepng.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/app/cli_util.h"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using namespace ahcsim::cli_test;  // Ahcsim, CliResult, Slurp

fs::path FreshDir(const std::string& name) {
  return ahcsim::cli_test::FreshDir("sweep", name);
}

const std::string kData = std::string(AHCSIM_TESTDATA_DIR) + "/sweep/";

std::size_t Column(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  ADD_FAILURE() << "no column " << name;
  return 0;
}

std::map<std::string, std::string> CaseFiles(const fs::path& dir) {
  std::map<std::string, std::string> files;
  if (!fs::exists(dir / "cases")) return files;
  for (const auto& e : fs::directory_iterator(dir / "cases"))
    if (e.path().extension() == ".json") files[e.path().filename().string()] = Slurp(e.path());
  return files;
}

TEST(SweepCli, TwoByTwoGridGivesFourRowsWithTheirParameters) {
  const fs::path dir = FreshDir("2x2");
  const CliResult r = Ahcsim("sweep " + kData + "grid_2x2.toml -j 2 -q -o " + dir.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = CsvRows(dir / "results.csv");
  ASSERT_EQ(rows.size(), 5u);
  const auto& h = rows[0];
  EXPECT_EQ(h[0], "case_index");
  const std::size_t hs = Column(h, "sea.Hs_m"), ctrl = Column(h, "controller.type"),
                    status = Column(h, "status"), p2p = Column(h, "payload_heave_p2p_m");
  const char* want_hs[] = {"1", "1", "2.5", "2.5"};
  const char* want_ctrl[] = {"pid", "dob_ancc", "pid", "dob_ancc"};
  for (std::size_t i = 0; i < 4; ++i) {
    const auto& row = rows[i + 1];
    ASSERT_EQ(row.size(), h.size()) << i;
    EXPECT_EQ(row[0], std::to_string(i));
    EXPECT_EQ(row[hs], want_hs[i]);
    EXPECT_EQ(row[ctrl], want_ctrl[i]);
    EXPECT_EQ(row[status], "ok");
    EXPECT_GT(std::stod(row[p2p]), 0.0);
  }
  EXPECT_EQ(CaseFiles(dir).size(), 4u);
  EXPECT_TRUE(fs::exists(dir / "sweep.json"));
  EXPECT_FALSE(fs::exists(dir / "operability.csv"));  // no criterion in this sweep
  for (const auto& e : fs::recursive_directory_iterator(dir))
    EXPECT_NE(e.path().extension(), ".partial") << e.path();
}

TEST(SweepCli, OneAndTwoJobsGiveByteIdenticalTables) {
  const fs::path a = FreshDir("j1"), b = FreshDir("j2");
  ASSERT_EQ(Ahcsim("sweep " + kData + "grid_8.toml -j 1 -q -o " + a.string()).status, 0);
  ASSERT_EQ(Ahcsim("sweep " + kData + "grid_8.toml -j 2 -q -o " + b.string()).status, 0);
  const std::string csv = Slurp(a / "results.csv");
  EXPECT_EQ(CsvRows(a / "results.csv").size(), 9u);
  EXPECT_EQ(csv, Slurp(b / "results.csv"));
  for (const char* f : {"operability.csv", "operability.json"}) {
    EXPECT_GT(Slurp(a / f).size(), 100u) << f;
    EXPECT_EQ(Slurp(a / f), Slurp(b / f)) << f;
  }
  EXPECT_TRUE(fs::exists(a / "operability.png"));
}

TEST(SweepCli, ShardsMergedGiveTheUnshardedTable) {
  const fs::path whole = FreshDir("whole"), s1 = FreshDir("shard1"), s2 = FreshDir("shard2"),
                 merged = FreshDir("merged");
  const std::string sweep = "sweep " + kData + "grid_8.toml -q -j 2 ";
  ASSERT_EQ(Ahcsim(sweep + "-o " + whole.string()).status, 0);
  ASSERT_EQ(Ahcsim(sweep + "--shard 1/2 -o " + s1.string()).status, 0);
  ASSERT_EQ(Ahcsim(sweep + "--shard 2/2 -o " + s2.string()).status, 0);
  EXPECT_EQ(CsvRows(s1 / "results.csv").size(), 5u);  // cases 0, 2, 4, 6
  EXPECT_EQ(CsvRows(s2 / "results.csv").size(), 5u);
  EXPECT_FALSE(fs::exists(s1 / "operability.csv"));  // a shard alone is not the whole grid
  // A merge of one shard is refused: the other half has no results.
  const CliResult partial = Ahcsim("merge " + s1.string() + " -q -o " + merged.string());
  EXPECT_EQ(partial.status, 2);
  EXPECT_NE(partial.err.find("4 of 8 cases have no result"), std::string::npos) << partial.err;
  const CliResult r =
      Ahcsim("merge " + s2.string() + " " + s1.string() + " -q -o " + merged.string());
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* f : {"results.csv", "operability.csv", "operability.json"})
    EXPECT_EQ(Slurp(merged / f), Slurp(whole / f)) << f;
  EXPECT_TRUE(fs::exists(merged / "operability.png"));
  EXPECT_EQ(CaseFiles(merged).size(), 8u);
}

// Starts `ahcsim sweep SWEEP -j 1 -q -o OUT` and returns once `cases` case files are in DIR (or
// after 120 s); -1 when the process could not be started.
pid_t SpawnSweepOnceCasesAreRecorded(const std::string& sweep, const std::string& out,
                                     const fs::path& dir, std::size_t cases) {
  const std::string binary = AHCSIM_BINARY;
  std::vector<char*> argv = {const_cast<char*>(binary.c_str()),
                             const_cast<char*>("sweep"),
                             const_cast<char*>(sweep.c_str()),
                             const_cast<char*>("-j"),
                             const_cast<char*>("1"),
                             const_cast<char*>("-q"),
                             const_cast<char*>("-o"),
                             const_cast<char*>(out.c_str()),
                             nullptr};
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, binary.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return -1;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (CaseFiles(dir).size() < cases && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  return pid;
}

// The wait status of `ahcsim sweep SWEEP -j 1 -q -o OUT` sent `signal` once `cases` case files
// are in DIR; none when the process could not be started or waited for.
std::optional<int> SignalledSweepStatus(const std::string& sweep, const std::string& out,
                                        const fs::path& dir, std::size_t cases, int signal) {
  const pid_t pid = SpawnSweepOnceCasesAreRecorded(sweep, out, dir, cases);
  if (pid <= 0) return std::nullopt;
  EXPECT_EQ(::kill(pid, signal), 0);
  int wstatus = 0;
  if (::waitpid(pid, &wstatus, 0) != pid) return std::nullopt;
  return wstatus;
}

// The sweep run again in OUT: it reports the `before` cases recorded by the stopped run as done
// and ends with the reference run's table.
void ExpectResumedToTheReference(const std::string& sweep, const std::string& out,
                                 const fs::path& reference, std::size_t before) {
  const CliResult r = Ahcsim("sweep " + sweep + " -j 2 -o " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find(std::to_string(before) + " done before"), std::string::npos) << r.err;
  EXPECT_EQ(Slurp(fs::path(out) / "results.csv"), Slurp(reference / "results.csv"));
}

TEST(SweepCli, KilledSweepRestartedFinishesWithTheSameTable) {
  const fs::path reference = FreshDir("kill_ref"), dir = FreshDir("kill");
  ASSERT_EQ(Ahcsim("sweep " + kData + "grid_8.toml -j 2 -q -o " + reference.string()).status, 0);

  // A real process, killed with SIGKILL (no handler runs) once two cases are recorded.
  const std::string sweep = kData + "grid_8.toml", out = dir.string();
  const std::optional<int> wstatus = SignalledSweepStatus(sweep, out, dir, 2, SIGKILL);
  ASSERT_TRUE(wstatus.has_value());
  ASSERT_TRUE(WIFSIGNALED(*wstatus)) << "the sweep finished before it was killed";
  const auto before = CaseFiles(dir);
  ASSERT_GE(before.size(), 2u);
  ASSERT_LT(before.size(), 8u);
  EXPECT_FALSE(fs::exists(dir / "results.csv"));

  ExpectResumedToTheReference(sweep, out, reference, before.size());
  EXPECT_EQ(Slurp(dir / "operability.json"), Slurp(reference / "operability.json"));
  // Finished cases were not run again: their files (wall time included) are untouched.
  const auto after = CaseFiles(dir);
  for (const auto& [name, text] : before) EXPECT_EQ(after.at(name), text) << name;
  // A third run has nothing left to do.
  const CliResult again = Ahcsim("sweep " + sweep + " -o " + out);
  EXPECT_NE(again.err.find("0 run now, 8 done before"), std::string::npos) << again.err;
}

// SIGTERM is what Slurm sends on scancel or at the time limit: the running case finishes or is
// dropped, no new one starts, the finished ones are kept, and the status says which signal.
TEST(SweepCli, TerminatedSweepExitsWithTheSignalStatusAndResumes) {
  const fs::path reference = FreshDir("term_ref"), dir = FreshDir("term");
  ASSERT_EQ(Ahcsim("sweep " + kData + "grid_8.toml -j 2 -q -o " + reference.string()).status, 0);
  const std::string sweep = kData + "grid_8.toml", out = dir.string();
  const std::optional<int> wstatus = SignalledSweepStatus(sweep, out, dir, 1, SIGTERM);
  ASSERT_TRUE(wstatus.has_value());
  ASSERT_TRUE(WIFEXITED(*wstatus)) << "the sweep did not handle SIGTERM";
  EXPECT_EQ(WEXITSTATUS(*wstatus), 128 + SIGTERM);
  const auto before = CaseFiles(dir);
  ASSERT_GE(before.size(), 1u);
  ASSERT_LT(before.size(), 8u) << "the sweep finished before the signal";

  ExpectResumedToTheReference(sweep, out, reference, before.size());
}

TEST(SweepCli, FailingCaseIsRecordedAndTheOthersFinish) {
  const fs::path dir = FreshDir("failing");
  const CliResult r = Ahcsim("sweep " + kData + "with_failing_case.toml -j 2 -o " + dir.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("1 failed"), std::string::npos) << r.err;
  const auto rows = CsvRows(dir / "results.csv");
  ASSERT_EQ(rows.size(), 4u);
  const std::size_t status = Column(rows[0], "status"),
                    eff = Column(rows[0], "compensation_efficiency");
  EXPECT_EQ(rows[1][status], "ok");
  EXPECT_EQ(rows[2][status], "bad_input");
  EXPECT_EQ(rows[3][status], "ok");
  EXPECT_EQ(rows[2][eff], "");
  EXPECT_GT(std::stod(rows[3][eff]), 0.0);
  // The error is the last column.
  EXPECT_NE(rows[2].back().find("sea.omega_max_rad_per_s: must exceed sea.omega_min_rad_per_s"),
            std::string::npos)
      << rows[2].back();
}

TEST(SweepCli, PerCaseTimeSeriesWhenAsked) {
  const fs::path dir = FreshDir("ts");
  fs::create_directories(dir);
  std::ofstream(dir / "ts.toml") << "base = \"" << kData << "base_1dof.toml\"\ntimeseries = true\n"
                                 << "[grid]\nseed = [1, 2]\n";
  ASSERT_EQ(
      Ahcsim("sweep " + (dir / "ts.toml").string() + " -q -o " + (dir / "out").string()).status, 0);
  int series = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir / "out" / "cases"))
    if (e.path().filename() == "timeseries.csv") {
      ++series;
      EXPECT_EQ(Slurp(e.path()).rfind("time,", 0), 0u);
    }
  EXPECT_EQ(series, 2);
}

// [plot]: DIR/plot.png (900 x 500) once every case has a result: not in a shard's folder, in the
// merged one. The significant heaves are results.csv columns.
TEST(SweepCli, OneDimensionalSweepWritesItsPlot) {
  const fs::path whole = FreshDir("plot"), s1 = FreshDir("plot_shard1"),
                 s2 = FreshDir("plot_shard2"), merged = FreshDir("plot_merged");
  const std::string sweep = "sweep " + kData + "plot_1d.toml -q -j 2 ";
  ASSERT_EQ(Ahcsim(sweep + "-o " + whole.string()).status, 0);
  std::vector<unsigned char> rgb;
  unsigned width = 0, height = 0;
  ASSERT_EQ(lodepng::decode(rgb, width, height, (whole / "plot.png").string(), LCT_RGB, 8), 0u);
  EXPECT_EQ(width, 900u);
  EXPECT_EQ(height, 500u);
  const auto rows = CsvRows(whole / "results.csv");
  ASSERT_EQ(rows.size(), 4u);
  const std::size_t tip = Column(rows[0], "tip_heave_significant_m"),
                    payload = Column(rows[0], "payload_heave_significant_m");
  for (std::size_t i = 1; i < rows.size(); ++i) {
    EXPECT_GT(std::stod(rows[i][tip]), 0.0) << i;
    EXPECT_GT(std::stod(rows[i][payload]), 0.0) << i;
  }
  ASSERT_EQ(Ahcsim(sweep + "--shard 1/2 -o " + s1.string()).status, 0);
  ASSERT_EQ(Ahcsim(sweep + "--shard 2/2 -o " + s2.string()).status, 0);
  EXPECT_FALSE(fs::exists(s1 / "plot.png"));
  ASSERT_EQ(Ahcsim("merge " + s1.string() + " " + s2.string() + " -q -o " + merged.string()).status,
            0);
  EXPECT_EQ(Slurp(merged / "plot.png"), Slurp(whole / "plot.png"));
}

TEST(SweepCli, BadInputExitsTwoWithOneLineAndWritesNothing) {
  const fs::path dir = FreshDir("bad");
  struct Case {
    std::string args, message;
  };
  const Case cases[] = {
      {"sweep " + kData + "bad_grid_key.toml -o " + dir.string(),
       "bad_grid_key.toml: grid.sea.Hs: unknown scenario key (did you mean sea.Hs_m?)"},
      {"sweep " + kData + "bad_plot_column.toml -o " + dir.string(),
       "bad_plot_column.toml: plot.y[0]: unknown column \"tip_heave_significant\" (did you mean "
       "tip_heave_significant_m?)"},
      {"sweep " + kData + "no_such_sweep.toml -o " + dir.string(), "cannot read sweep"},
      {"sweep " + kData + "grid_2x2.toml --shard 3/2 -o " + dir.string(),
       "--shard: \"3/2\" is out of range"},
      {"sweep " + kData + "grid_2x2.toml -j 0 -o " + dir.string(), "jobs"},
      {"merge " + kData + " -o " + dir.string(), "sweep.json: cannot read"},
  };
  for (const auto& c : cases) {
    const CliResult r = Ahcsim(c.args);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_FALSE(fs::exists(dir)) << c.args;
  }
  const CliResult one_line = Ahcsim(cases[0].args);
  EXPECT_EQ(std::count(one_line.err.begin(), one_line.err.end(), '\n'), 1) << one_line.err;
}

}  // namespace

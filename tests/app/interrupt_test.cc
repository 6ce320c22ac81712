// SIGINT/SIGTERM during `ahcsim run --video` (src/app/interrupt.h): the first signal ends the run
// after the current step with every output finished (the MP4 decodes to the frames the summary
// lists, the summary says interrupted, the CSV reads back whole) and status 128 + signal; a second
// signal exits at once, leaving only ".partial" files, none that claims to be complete.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <thread>

#include "../render/render_test_util.h"
#include "tests/app/cli_expect.h"

namespace ahcsim::render_test {
namespace {

// A minute of the study's case with a small, fast video: long enough to be interrupted mid-run.
const std::vector<std::string> kRunArgs = {
    "run",   (fs::path(AHCSIM_SOURCE_DIR) / "scenarios/paper_sine_dob_ancc.toml").string(),
    "-q",    "--video",
    "--set", "run.duration_s=60",
    "--set", "output.video_width=320",
    "--set", "output.video_height=180",
    "--set", "output.camera=wide",
};

// The child's environment: this process's, except that under the sanitizer build
// (tests/ci/sanitizers.sh sets ASAN_OPTIONS) LeakSanitizer's exit-time check is turned off for
// the child. Started from this test binary, that check's thread-suspending tracer crashes
// ("Tracer caught signal 11") in the interrupted video run, which turns the child's exit status
// 130 into an abort; the same run started from a shell exits 130 with the check on and no leak
// report. The cause is not found; every other sanitizer check stays on.
std::vector<std::string> ChildEnvironment() {
  std::vector<std::string> env;
  for (char** e = environ; *e != nullptr; ++e) {
    std::string entry = *e;
    if (entry.rfind("ASAN_OPTIONS=", 0) == 0) entry += ":detect_leaks=0";
    env.push_back(entry);
  }
  return env;
}

// Starts `ahcsim <kRunArgs> -o dir` with stderr to `err`; returns the child's pid.
pid_t Start(const fs::path& dir, const fs::path& err) {
  std::vector<std::string> args = kRunArgs;
  args.push_back("-o");
  args.push_back(dir.string());
  std::vector<char*> argv{const_cast<char*>(AHCSIM_BINARY)};
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> env = ChildEnvironment();
  std::vector<char*> envp;
  for (auto& e : env) envp.push_back(e.data());
  envp.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {  // only async-signal-safe calls until exec
    const int fd = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) dup2(fd, STDERR_FILENO);
    execve(AHCSIM_BINARY, argv.data(), envp.data());
    _exit(127);
  }
  return pid;
}

// Mid-run: the video's temporary file has grown past the MP4 header, so frames are being
// encoded (the muxer writes in 32 KiB blocks). False after the timeout.
bool WaitUntilVideoGrows(const fs::path& dir, pid_t pid) {
  const fs::path partial = dir / "video.mp4.partial";
  for (int i = 0; i < 2400; ++i) {  // 120 s: the run is slow under the sanitizers
    std::error_code ec;
    if (fs::exists(partial, ec) && fs::file_size(partial, ec) > 1000) return true;
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return false;  // ended early
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

int WaitForExit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

TEST(Interrupt, FirstSignalFinishesTheOutputsAndMarksTheSummary) {
  const fs::path dir = FreshDir("sigint");
  const fs::path err = FreshDir("sigint.err");
  const pid_t pid = Start(dir, err);
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(WaitUntilVideoGrows(dir, pid)) << Slurp(err);
  ASSERT_EQ(kill(pid, SIGINT), 0);
  EXPECT_EQ(WaitForExit(pid), 130) << Slurp(err);  // 128 + SIGINT
  const std::string message = Slurp(err);
  EXPECT_NE(message.find("interrupted by SIGINT at t = "), std::string::npos) << message;
  EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 1) << message;

  const auto summary = cli_test::StoppedRunSummary(dir, true, 60.0);
  const double sim_time_s = summary.at("sim_time_s").get<double>();
  const int frames = summary.at("video").at("frames").get<int>();
  EXPECT_GT(frames, 0);

  // The MP4 is finalised (index written): it decodes to exactly the frames the run wrote, which
  // are those with t = j/30 s up to the time reached.
  const DecodedVideo video = DecodeMp4(dir / "video.mp4");
  ASSERT_TRUE(video.opened);
  EXPECT_EQ(static_cast<int>(video.luma.size()), frames);
  EXPECT_NEAR(frames, sim_time_s * 30.0, 1.0 + 1e-9);

  // The CSV is whole: a header, then rows of the header's width at 100 Hz up to the time reached.
  std::ifstream csv(dir / "timeseries.csv");
  std::string header;
  std::getline(csv, header);
  const auto columns = std::count(header.begin(), header.end(), ',') + 1;
  ASSERT_GT(columns, 10);
  int rows = 0;
  double last_time_s = -1;
  for (std::string line; std::getline(csv, line); ++rows) {
    ASSERT_EQ(std::count(line.begin(), line.end(), ',') + 1, columns) << "row " << rows;
    last_time_s = std::stod(line.substr(0, line.find(',')));
  }
  EXPECT_GT(rows, 0);
  EXPECT_NEAR(last_time_s, sim_time_s, 0.01 + 1e-9);  // the last 100 Hz row before the stop
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_NE(e.path().extension(), ".partial") << "left a temporary file: " << e.path();
  fs::remove_all(dir);
  fs::remove(err);
}

TEST(Interrupt, SecondSignalExitsAtOnceWithoutCompleteFiles) {
  const fs::path dir = FreshDir("sigterm");
  const fs::path err = FreshDir("sigterm.err");
  const pid_t pid = Start(dir, err);
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(WaitUntilVideoGrows(dir, pid)) << Slurp(err);
  // Two different signals: two of the same kind sent together could merge into one pending.
  ASSERT_EQ(kill(pid, SIGINT), 0);
  ASSERT_EQ(kill(pid, SIGTERM), 0);
  EXPECT_EQ(WaitForExit(pid), 143) << Slurp(err);  // 128 + SIGTERM, from _exit
  // Nothing was renamed into place: no file claims to be complete.
  for (const char* name : {"summary.json", "timeseries.csv", "video.mp4"})
    EXPECT_FALSE(fs::exists(dir / name)) << name;
  EXPECT_TRUE(fs::exists(dir / "video.mp4.partial"));
  EXPECT_TRUE(fs::exists(dir / "timeseries.csv.partial"));
  fs::remove_all(dir);
  fs::remove(err);
}

}  // namespace
}  // namespace ahcsim::render_test

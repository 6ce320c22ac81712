// Shared expectations of the end-to-end tests on a command that stops with an error.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/app/cli_util.h"

namespace ahcsim::cli_test {

// The command exited with `status` and wrote one line on stderr that contains `expected`; r is a
// CliResult or another result with its status and err.
template <typename Result>
void ExpectOneLineExit(const Result& r, int status, const std::string& expected) {
  EXPECT_EQ(r.status, status) << r.err;
  EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
}

// One bad command line of a table-driven refusal test, and what its message must contain.
struct BadCommand {
  std::string args;
  std::string expected;
};

// `ahcsim <args> -q -o <dir>` is refused: exit status 2, one line containing `expected`, and
// nothing written at dir.
inline void ExpectRefusedWritingNothing(const std::string& args, const std::string& expected,
                                        const fs::path& dir) {
  ExpectOneLineExit(Ahcsim(args + " -q -o " + dir.string()), 2, expected);
  EXPECT_FALSE(fs::exists(dir));
}

// The summary.json in dir of a run that stopped before its end: not complete, `interrupted` as
// given, and a time reached in (0, duration_s).
inline nlohmann::json StoppedRunSummary(const fs::path& dir, bool interrupted, double duration_s) {
  const auto summary = nlohmann::json::parse(Slurp(dir / "summary.json"));
  EXPECT_EQ(summary.at("complete"), false);
  EXPECT_EQ(summary.at("interrupted"), interrupted);
  const double sim_time_s = summary.at("sim_time_s").get<double>();
  EXPECT_GT(sim_time_s, 0.0);
  EXPECT_LT(sim_time_s, duration_s);
  return summary;
}

}  // namespace ahcsim::cli_test

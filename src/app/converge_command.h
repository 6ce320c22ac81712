// `ahcsim converge SCENARIO [--set key=value]... [--factors 1,2,4] [-o DIR] [--quiet]`
// (docs/convergence.md): runs the scenario at dt/f for each factor f with the control and sensor
// sample rates of dt, each level through `ahcsim run`'s own command into DIR/dt_over_<f>/, then
// compares the levels' summary.json metrics and events. Writes DIR/converge.json and
// DIR/converge.png; DIR defaults to renders/<scenario>/converge/.
//
// Exit status: 0 converged (every metric within its tolerance and every event matched between
// the two finest levels); 2 bad input (one line naming the file or option, the key and the valid
// range; nothing written); 3 a level diverged (its outputs kept, converge.json written);
// 4 not converged (converge.json lists each failure); 5 the plot could not be rendered;
// 1 an I/O error; 130/143 interrupted.
#pragma once

#include <string>
#include <vector>

namespace ahcsim {

struct ConvergeOptions {
  std::string scenario_path;
  std::vector<std::string> sets;
  std::string factors = "1,2,4";
  std::string output_dir;  // empty: renders/<scenario name>/converge/
  bool quiet = false;      // no level lines and no table; failures still go to stderr
};

inline constexpr int kExitNotConverged = 4;
inline constexpr int kExitPlotFailed = 5;

int ConvergeCommand(const ConvergeOptions& options);

}  // namespace ahcsim

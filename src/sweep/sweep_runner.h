// Runs sweep cases on a pool of threads in one process. Each case builds its own Simulation,
// mjModel and mjData (thread-safe by design: all run state lives in mjData), so cases share
// nothing but the index counter. Workers take cases in index order; results are committed by
// the case function itself (one atomic file per case), so completion order does not matter.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <vector>

namespace ahcsim {

struct SweepProgress {
  std::size_t total = 0;   // cases to run in this invocation
  std::size_t done = 0;    // finished (whatever their status)
  std::size_t failed = 0;  // finished with a status other than ok
  double elapsed_s = 0;
};

struct RunnerOptions {
  int jobs = 1;
  const std::atomic<bool>* stop = nullptr;  // set: no new case starts
  double progress_period_s = 0.2;
  std::function<void(const SweepProgress&)> on_progress;  // on the calling thread
};

// Calls run_case(i) for each i in `todo`; run_case returns true when the case failed (and has
// recorded that itself). The first exception thrown by run_case stops new cases from starting
// and is rethrown here once the running ones finish. Returns the final progress.
SweepProgress RunCasesInParallel(const std::vector<std::size_t>& todo,
                                 const std::function<bool(std::size_t)>& run_case,
                                 const RunnerOptions& options);

}  // namespace ahcsim

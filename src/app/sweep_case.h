// One sweep case, run in memory: scenario => status, one-line error and the summary.json object
// (sweep/case_result.h). No plots and no video; the time series only when asked for. Each call
// makes its own registry, Simulation, mjModel and mjData, so calls on different threads are
// independent.
#pragma once

#include <atomic>
#include <optional>
#include <string>

#include "scenario/scenario.h"
#include "sweep/case_result.h"

namespace ahcsim {

// Status: "ok"; "bad_input" (values valid alone but not together, a model that does not load,
// an output rate that does not divide the step); "diverged" (metrics and events up to the
// divergence are kept); "error" (an I/O or other failure). index, id and fingerprint are left
// for the caller. `timeseries_path` empty: no time series. Returns nullopt when `stop` was set
// before the run finished (nothing is recorded, so a resume runs the case again).
std::optional<CaseResult> RunSweepCase(const Scenario& scenario, const std::string& timeseries_path,
                                       const std::atomic<bool>* stop);

}  // namespace ahcsim

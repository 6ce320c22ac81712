// Scenario faults.* (sensor and plant faults, each with a start time) and the fault supervisor
// controller.supervisor.*: their schema keys, how they reach the simulation, and the summary's
// per-fault report. See docs/faults.md.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cosim/simulation.h"
#include "metrics/metrics.h"
#include "scenario/scenario.h"

namespace ahcsim {

void AddFaultKeys(ScenarioSchema& schema);

// Sensor faults into config->sensors.faults, plant faults into the cylinder's overrides, and the
// controller wrapped in the fault supervisor when controller.supervisor.enabled and the
// controller is a feedback controller (not passive or open_loop). Throws ScenarioError.
void ApplyFaults(const Scenario& scenario, SimulationConfig* config);

struct InjectedFault {
  std::string name;  // e.g. "mru_dropout"
  double start_s = 0;
  std::string detail;  // e.g. "mode nan"
};
std::vector<InjectedFault> InjectedFaults(const Scenario& scenario);

// Per injected fault: its start, the first fault_detected and safe_state events at or after it,
// and the latencies, for summary.json "faults".
struct FaultOutcome {
  InjectedFault fault;
  bool detected = false, safe = false;
  double detected_s = 0, safe_s = 0;
  std::string detector;  // the first detection's detector name
};
std::vector<FaultOutcome> FaultOutcomes(const std::vector<InjectedFault>& faults,
                                        const std::vector<Event>& events);
// The same as JSON: [{fault, start_s, detail, detected_s, detector, detection_latency_s,
// safe_state_s, safe_state_latency_s}], null where nothing was recorded.
nlohmann::ordered_json FaultReportJson(const Scenario& scenario, const std::vector<Event>& events);

}  // namespace ahcsim

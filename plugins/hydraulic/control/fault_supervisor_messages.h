// The text of the fault supervisor's events (docs/faults.md §5): what each detector saw, against
// its threshold, and the response the first one started.
#pragma once

#include <string>

#include "plugins/hydraulic/control/fault_supervisor.h"

namespace ahcsim::supervisor {

// "<detector>: <what it saw> (threshold ...)"; `step`: the command step the response check
// required at the trip.
std::string DescribeTrip(int detector, double value, double step, const FaultSupervisorConfig& c);

// "; response: ..." for the detector that started the response.
std::string DescribeResponse(int detector, const FaultSupervisorConfig& c);

// The safe_state event's text after `first_detector`.
std::string DescribeSafeState(int first_detector);

}  // namespace ahcsim::supervisor

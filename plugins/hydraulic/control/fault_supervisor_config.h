// Validation of a FaultSupervisorConfig (the table of its scenario keys is declared in
// fault_supervisor.h).
#pragma once

#include "plugins/hydraulic/control/fault_supervisor.h"

namespace ahcsim::supervisor {

// Throws std::invalid_argument "<field> = <value>: must be ..." for the first invalid field.
void Validate(const FaultSupervisorConfig& c);

}  // namespace ahcsim::supervisor

// Scenario keys and builder of the dob_ancc_plus controller (issue 9, docs/dob-ancc-plus.md):
// controller.dob_ancc_plus.* (gains, prediction switch, predictor.*) and the extra nominal
// model keys it uses (controller.nominal.* friction, drag and spool). Kept apart from
// scenario_schema.cc and build.cc, which call these.
#pragma once

#include <memory>

#include "control/controller.h"
#include "scenario/scenario.h"

namespace ahcsim {

void AddDobAnccPlusKeys(ScenarioSchema& schema);

// Throws ScenarioError ("<file>: controller.dob_ancc_plus.<field> ...") on an invalid config.
std::shared_ptr<const Controller> BuildDobAnccPlus(const Scenario& scenario);

}  // namespace ahcsim

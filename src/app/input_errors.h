// One-line messages for refused plugin configuration, naming where the value came from.
#pragma once

#include <string>

#include "cosim/simulation.h"
#include "plugin/registry.h"
#include "scenario/scenario.h"

namespace ahcsim {

// A value the scenario gave (plant.<key>, passed to the cylinder instance as an override):
//   "<scenario>: plant.<key>: <problem>"
// A value from the model's <custom> section (or the model's structure):
//   "<scenario>: run.model: <model>: <instance>:<key>: <problem>"
std::string DescribePluginConfigError(const Scenario& scenario, const SimulationConfig& config,
                                      const PluginConfigError& error);

}  // namespace ahcsim

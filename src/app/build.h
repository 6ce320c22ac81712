// Scenario => the objects of one run: plugin registry, heave signal, sensors, controller and the
// Simulation configuration. All scenario interpretation lives here; nothing else reads keys.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "cosim/simulation.h"
#include "plugin/registry.h"
#include "plugins/hydraulic/control/nominal_model.h"
#include "scenario/scenario.h"

namespace ahcsim {

// The plugins ahcsim ships with.
PluginRegistry MakeDefaultRegistry();

// Loads and validates a scenario file with --set overrides against ahcsim's schema.
Scenario LoadScenarioFile(const std::string& path, const std::vector<std::string>& overrides);

// Throws ScenarioError ("<file>: <key>: ...") for values that are valid alone but not together.
SimulationConfig BuildSimulationConfig(const Scenario& scenario);

std::shared_ptr<const HeaveSignal> BuildHeave(const Scenario& scenario);
std::shared_ptr<const Controller> BuildController(const Scenario& scenario);
// The controller's own plant model, controller.nominal.*.
NominalModel BuildNominal(const Scenario& scenario);
SensorLayerConfig BuildSensors(const Scenario& scenario);
// Full crane: wave field, RAO vessel motion, hoist line and payload hydrodynamics.
std::shared_ptr<const SimulationConfig::Crane> BuildCrane(const Scenario& scenario,
                                                          const std::filesystem::path& dir);

}  // namespace ahcsim

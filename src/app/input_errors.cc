#include "app/input_errors.h"

namespace ahcsim {

std::string DescribePluginConfigError(const Scenario& scenario, const SimulationConfig& config,
                                      const PluginConfigError& error) {
  const std::string binding = error.instance() + ":" + error.key();
  if (error.instance() == config.cylinder_instance && config.plugin_overrides.count(binding))
    return scenario.source_file() + ": plant." + error.key() + ": " + error.problem();
  return scenario.source_file() + ": run.model: " + config.model_path + ": " + error.what();
}

}  // namespace ahcsim

// Shared helpers for the sweep-file tests: the shipped scenario schema, a sweep text's refusal
// message and a case's parameter value.
#pragma once

#include <string>

#include "app/scenario_schema.h"
#include "plugins/hydraulic/cylinder_plugin.h"
#include "sweep/sweep_file.h"

namespace ahcsim::sweep_test {

inline const ScenarioSchema& Schema() {
  static const ScenarioSchema schema = BuildScenarioSchema(hydraulic::HydraulicCylinderSpec());
  return schema;
}

// The ScenarioError message of parsing `text` as the sweep file `source_name`, or "" when it
// parses.
inline std::string Refusal(const std::string& text, const std::string& source_name) {
  try {
    ParseSweep(text, source_name, Schema());
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

// The text of case c's parameter `key`, or "<absent>".
inline std::string Param(const SweepCase& c, const std::string& key) {
  for (const auto& p : c.params)
    if (p.key == key) return p.text;
  return "<absent>";
}

}  // namespace ahcsim::sweep_test

// `ahcsim info`: versions, every scenario key and the registered plugins with their attributes.
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>

namespace ahcsim {

void PrintInfo(std::ostream& out);

// `ahcsim info --json`: {ahcsim, mujoco, scenario_keys: [KeySpecJson...],
// plugins: [{name, description, attributes: [KeySpecJson...]}]}.
nlohmann::ordered_json InfoJson();

}  // namespace ahcsim

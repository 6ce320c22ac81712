// The parameter tables as JSON, for `ahcsim info --json` (editors, the Python module, docs).
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "config/param_table.h"

namespace ahcsim {

// {key, type, unit, default, min, max, min_inclusive, max_inclusive, choices, columns,
//  description, table}: default null when the key has none, min/max null when unbounded,
// table null for a key not yet declared in a parameter table.
nlohmann::ordered_json KeySpecJson(const KeySpec& spec);
nlohmann::ordered_json KeySpecsJson(const std::vector<KeySpec>& specs);

const char* KeyTypeName(KeyType type);  // "number", "integer", "bool", "text", "number_table"

}  // namespace ahcsim

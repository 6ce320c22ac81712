#include "config/param_json.h"

namespace ahcsim {
namespace {

constexpr double kUnbounded = 1e300;

bool IsNumeric(KeyType type) {
  return type == KeyType::kNumber || type == KeyType::kInteger;
}

nlohmann::ordered_json DefaultJson(const KeySpec& spec) {
  if (!spec.has_default) return nullptr;
  switch (spec.type) {
    case KeyType::kNumber:
      return spec.default_number;
    case KeyType::kInteger:
      return static_cast<std::int64_t>(spec.default_number);
    case KeyType::kBool:
      return spec.default_bool;
    case KeyType::kText:
      return spec.default_text;
    case KeyType::kNumberTable:
      return nlohmann::ordered_json::array();
  }
  return nullptr;
}

}  // namespace

const char* KeyTypeName(KeyType type) {
  switch (type) {
    case KeyType::kNumber:
      return "number";
    case KeyType::kInteger:
      return "integer";
    case KeyType::kBool:
      return "bool";
    case KeyType::kText:
      return "text";
    case KeyType::kNumberTable:
      return "number_table";
  }
  return "unknown";
}

nlohmann::ordered_json KeySpecJson(const KeySpec& spec) {
  nlohmann::ordered_json j;
  j["key"] = spec.key;
  j["type"] = KeyTypeName(spec.type);
  j["unit"] = spec.unit;
  j["default"] = DefaultJson(spec);
  if (IsNumeric(spec.type) || spec.type == KeyType::kNumberTable) {
    j["min"] = spec.min <= -kUnbounded ? nlohmann::ordered_json(nullptr)
                                       : nlohmann::ordered_json(spec.min);
    j["max"] =
        spec.max >= kUnbounded ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(spec.max);
    j["min_inclusive"] = spec.min_inclusive;
    j["max_inclusive"] = spec.max_inclusive;
  }
  if (!spec.choices.empty()) j["choices"] = spec.choices;
  if (spec.type == KeyType::kNumberTable) j["columns"] = spec.table_columns;
  j["description"] = spec.description;
  j["table"] =
      spec.table.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(spec.table);
  return j;
}

nlohmann::ordered_json KeySpecsJson(const std::vector<KeySpec>& specs) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const KeySpec& spec : specs) list.push_back(KeySpecJson(spec));
  return list;
}

}  // namespace ahcsim

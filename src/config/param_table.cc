#include "config/param_table.h"

#include <cmath>

#include "io/number_format.h"

namespace ahcsim {
namespace {

// Doubles hold integers exactly up to 2^53; larger integer keys would silently round.
constexpr double kMaxExactInteger = 9007199254740992.0;
// Bounds at or beyond this magnitude are shown as unbounded.
constexpr double kUnbounded = 1e300;

}  // namespace

std::string RangeText(const KeySpec& spec) {
  const bool low_unbounded = spec.min <= -kUnbounded;
  std::string text(low_unbounded ? "(-inf" : spec.min_inclusive ? "[" : "(");
  if (!low_unbounded) text.append(FormatNumber(spec.min));
  text.append(", ");
  if (spec.max >= kUnbounded) return text.append("inf)");
  text.append(FormatNumber(spec.max));
  return text.append(spec.max_inclusive ? "]" : ")");
}

bool InRange(const KeySpec& spec, double v) {
  const bool above_min = spec.min_inclusive ? v >= spec.min : v > spec.min;
  const bool below_max = spec.max_inclusive ? v <= spec.max : v < spec.max;
  return above_min && below_max;
}

std::string CheckNumber(const KeySpec& spec, double v) {
  const bool integer = spec.type == KeyType::kInteger;
  const std::string valid =
      " (valid: " + std::string(integer ? "an integer in " : "") + RangeText(spec) + ")";
  if (!std::isfinite(v)) return FormatNumber(v) + " is not a finite number" + valid;
  if (integer && std::trunc(v) != v) return FormatNumber(v) + " is not an integer" + valid;
  if (integer && std::fabs(v) > kMaxExactInteger)
    return FormatNumber(v) + " is too large for an exact integer" + valid;
  if (!InRange(spec, v)) return FormatNumber(v) + " is out of range " + RangeText(spec);
  return {};
}

namespace param_detail {

void SetDefault(KeySpec& spec, const ScenarioValue& value) {
  switch (spec.type) {
    case KeyType::kNumber:
    case KeyType::kInteger:
      spec.default_number = std::get<double>(value);
      break;
    case KeyType::kBool:
      spec.default_bool = std::get<bool>(value);
      break;
    case KeyType::kText:
      spec.default_text = std::get<std::string>(value);
      break;
    case KeyType::kNumberTable:
      break;  // tables start empty
  }
}

}  // namespace param_detail
}  // namespace ahcsim

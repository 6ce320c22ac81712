// One declaration per parameter (docs/parameters.md): a configurable struct's initialiser is its
// single default, and one table next to it names each field's key, unit, range and description.
// The scenario schema, the reading of values, range checks, did-you-mean hints and `ahcsim info`
// are all derived from these tables. This layer depends on nothing else in ahcsim.
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <initializer_list>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace ahcsim {

enum class KeyType { kNumber, kInteger, kBool, kText, kNumberTable };

// One allowed key. Numbers carry a range with open/closed ends; text may carry choices.
// kNumberTable is an array of equal-length number arrays, e.g. [[0, 0], [1, 0.1]].
struct KeySpec {
  std::string key;  // dotted, e.g. "run.duration_s"
  KeyType type = KeyType::kNumber;
  std::string unit;
  std::string description;
  double default_number = 0.0;
  bool default_bool = false;
  std::string default_text;
  double min = -1e300, max = 1e300;
  bool min_inclusive = true, max_inclusive = true;
  std::vector<std::string> choices;
  int table_columns = 2;
  bool has_default = true;  // false: the key is optional and absent unless given
  std::string table;        // the parameter table that declares the key; empty: a literal
};

using TableValue = std::vector<std::vector<double>>;
using ScenarioValue = std::variant<double, bool, std::string, TableValue>;
using ScenarioValues = std::map<std::string, ScenarioValue>;

// "[0, 1e6]", "(0, 10]", "(-inf, inf)".
std::string RangeText(const KeySpec& spec);
bool InRange(const KeySpec& spec, double value);
// Finiteness, integrality (kInteger) and range: empty when valid, else the loader's problem
// text, e.g. "-1 is out of range [0, 1e6]".
std::string CheckNumber(const KeySpec& spec, double value);

// A range of a number field: [min, max] unless an end is marked open.
struct Range {
  double min = -1e300, max = 1e300;
  bool min_inclusive = true, max_inclusive = true;
};
inline Range Closed(double min, double max) {
  return {min, max, true, true};
}
// (0, max]: strictly positive.
inline Range Positive(double max) {
  return {0.0, max, false, true};
}
// (min, max].
inline Range OpenMin(double min, double max) {
  return {min, max, false, true};
}

// One field of a struct S: its key (relative to the table's prefix) and how to read and write it.
template <typename S>
struct Field {
  KeySpec spec;
  std::function<ScenarioValue(const S&)> get;
  std::function<void(S&, const ScenarioValue&)> set;
};

namespace param_detail {
inline KeySpec Spec(std::string key, KeyType type, std::string unit, const Range& range,
                    std::string description) {
  KeySpec k;
  k.key = std::move(key);
  k.type = type;
  k.unit = std::move(unit);
  k.min = range.min;
  k.max = range.max;
  k.min_inclusive = range.min_inclusive;
  k.max_inclusive = range.max_inclusive;
  k.description = std::move(description);
  return k;
}
// Sets the default_* member of `spec` that matches its type.
void SetDefault(KeySpec& spec, const ScenarioValue& value);
}  // namespace param_detail

template <typename S>
Field<S> Number(std::string key, std::string unit, double S::*member, Range range,
                std::string description) {
  return {param_detail::Spec(std::move(key), KeyType::kNumber, std::move(unit), range,
                             std::move(description)),
          [member](const S& s) { return ScenarioValue(s.*member); },
          [member](S& s, const ScenarioValue& v) { s.*member = std::get<double>(v); }};
}

// Element `index` of an array member, e.g. initial_omega_rad_per_s[1].
template <typename S, std::size_t N>
Field<S> Element(std::string key, std::string unit, std::array<double, N> S::*member,
                 std::size_t index, Range range, std::string description) {
  return {
      param_detail::Spec(std::move(key), KeyType::kNumber, std::move(unit), range,
                         std::move(description)),
      [member, index](const S& s) { return ScenarioValue((s.*member)[index]); },
      [member, index](S& s, const ScenarioValue& v) { (s.*member)[index] = std::get<double>(v); }};
}

template <typename S, typename Int>
Field<S> Integer(std::string key, Int S::*member, Range range, std::string description) {
  return {param_detail::Spec(std::move(key), KeyType::kInteger, "1", range, std::move(description)),
          [member](const S& s) { return ScenarioValue(static_cast<double>(s.*member)); },
          [member](S& s, const ScenarioValue& v) {
            s.*member = static_cast<Int>(std::get<double>(v));
          }};
}

template <typename S>
Field<S> Flag(std::string key, bool S::*member, std::string description) {
  return {param_detail::Spec(std::move(key), KeyType::kBool, "", Range{}, std::move(description)),
          [member](const S& s) { return ScenarioValue(s.*member); },
          [member](S& s, const ScenarioValue& v) { s.*member = std::get<bool>(v); }};
}

// A text key whose choices map to values of the member (an enum, a bool, a string).
template <typename S, typename T>
Field<S> Choice(std::string key, T S::*member, std::vector<std::pair<std::string, T>> options,
                std::string description) {
  KeySpec spec =
      param_detail::Spec(std::move(key), KeyType::kText, "", Range{}, std::move(description));
  for (const auto& option : options) spec.choices.push_back(option.first);
  return {std::move(spec),
          [member, options](const S& s) {
            for (const auto& [name, value] : options)
              if (s.*member == value) return ScenarioValue(name);
            throw std::logic_error("parameter table: a default is not among the choices");
          },
          [member, options](S& s, const ScenarioValue& v) {
            for (const auto& [name, value] : options)
              if (std::get<std::string>(v) == name) s.*member = value;
          }};
}

// Rows of two numbers into a vector of pairs, e.g. an open-loop command table [[t_s, x_v], ...].
template <typename S>
Field<S> Rows(std::string key, std::vector<std::pair<double, double>> S::*member,
              std::string description) {
  KeySpec spec = param_detail::Spec(std::move(key), KeyType::kNumberTable, "", Range{},
                                    std::move(description));
  spec.table_columns = 2;
  spec.has_default = false;
  return {std::move(spec),
          [member](const S& s) {
            TableValue rows;
            for (const auto& [a, b] : s.*member) rows.push_back({a, b});
            return ScenarioValue(rows);
          },
          [member](S& s, const ScenarioValue& v) {
            (s.*member).clear();
            for (const auto& row : std::get<TableValue>(v))
              (s.*member).emplace_back(row[0], row[1]);
          }};
}

// The key is absent unless given (the struct's value stands).
template <typename S>
Field<S> Optional(Field<S> field) {
  field.spec.has_default = false;
  return field;
}

// The fields of S. `name` identifies the table in `ahcsim info --json` (e.g. "PidConfig").
template <typename S>
class ParamTable {
 public:
  ParamTable(std::string name, std::vector<Field<S>> fields)
      : name_(std::move(name)), fields_(std::move(fields)) {}

  // The sub-table of member `member`, its keys under `key_prefix` (e.g. "mru."). A unit written
  // "{unit}" in the sub-table becomes `unit` (a sensor channel's unit).
  template <typename Sub>
  static std::vector<Field<S>> Nested(const std::string& key_prefix, Sub S::*member,
                                      const ParamTable<Sub>& sub, const std::string& unit = "") {
    std::vector<Field<S>> out;
    for (const Field<Sub>& f : sub.fields()) {
      Field<S> g;
      g.spec = f.spec;
      g.spec.key = key_prefix + f.spec.key;
      if (g.spec.unit == "{unit}") g.spec.unit = unit;
      g.spec.table = sub.name();
      g.get = [member, get = f.get](const S& s) { return get(s.*member); };
      g.set = [member, set = f.set](S& s, const ScenarioValue& v) { set(s.*member, v); };
      out.push_back(std::move(g));
    }
    return out;
  }

  const std::string& name() const { return name_; }
  const std::vector<Field<S>>& fields() const { return fields_; }

  // The schema keys under `prefix` (e.g. "controller.pid."), defaults taken from `defaults`.
  std::vector<KeySpec> Specs(const std::string& prefix, const S& defaults = S{}) const {
    std::vector<KeySpec> out;
    for (const Field<S>& f : fields_) {
      KeySpec k = f.spec;
      k.key = prefix + k.key;
      if (k.table.empty()) k.table = name_;
      if (k.has_default) param_detail::SetDefault(k, f.get(defaults));
      out.push_back(std::move(k));
    }
    return out;
  }

  // Every field whose key (under `prefix`) is in `values` is set from it; the others keep their
  // value in `out`. The values have been checked against Specs() (types and ranges).
  void Read(const ScenarioValues& values, const std::string& prefix, S* out) const {
    for (const Field<S>& f : fields_) {
      const auto it = values.find(prefix + f.spec.key);
      if (it != values.end()) f.set(*out, it->second);
    }
  }
  S Read(const ScenarioValues& values, const std::string& prefix) const {
    S out{};
    Read(values, prefix, &out);
    return out;
  }

  // The first field of `s` out of its range, as "<prefix><key>: <problem>"; empty when none.
  std::string Check(const S& s, const std::string& prefix) const {
    for (const Field<S>& f : fields_) {
      if (f.spec.type != KeyType::kNumber && f.spec.type != KeyType::kInteger) continue;
      const std::string problem = CheckNumber(f.spec, std::get<double>(f.get(s)));
      if (!problem.empty()) return prefix + f.spec.key + ": " + problem;
    }
    return {};
  }

 private:
  std::string name_;
  std::vector<Field<S>> fields_;
};

// Concatenates field lists (a table built from own fields and nested sub-tables).
template <typename S>
std::vector<Field<S>> Fields(std::initializer_list<std::vector<Field<S>>> parts) {
  std::vector<Field<S>> out;
  for (const auto& part : parts) out.insert(out.end(), part.begin(), part.end());
  return out;
}

}  // namespace ahcsim

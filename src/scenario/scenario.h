// Scenarios are data: a TOML file flattened to dotted keys, validated against a schema.
// Unknown keys, wrong types and out-of-range values are refused with the file and key named.
#pragma once

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "config/param_table.h"

namespace ahcsim {

// Thrown for bad scenario input; what() is the one-line message the CLI prints.
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ScenarioSchema {
 public:
  void Add(KeySpec spec);
  const KeySpec* Find(const std::string& key) const;
  const std::vector<KeySpec>& keys() const { return keys_; }
  // Adds every key of a parameter table (ParamTable::Specs).
  void Add(const std::vector<KeySpec>& specs) {
    for (const KeySpec& spec : specs) Add(spec);
  }

 private:
  std::vector<KeySpec> keys_;
};

class Scenario {
 public:
  const std::string& source_file() const { return source_file_; }
  const std::string& name() const { return name_; }  // file stem, e.g. "bench_spool_sine"
  double Number(const std::string& key) const;
  std::int64_t Integer(const std::string& key) const;
  bool Flag(const std::string& key) const;
  const std::string& Text(const std::string& key) const;
  const TableValue& Table(const std::string& key) const;
  bool Has(const std::string& key) const { return values_.count(key) > 0; }
  // Keys the file or --set gave explicitly (not defaults).
  const std::vector<std::string>& explicit_keys() const { return explicit_keys_; }
  const ScenarioValues& values() const { return values_; }

  // Internal construction; use LoadScenario.
  Scenario(std::string source_file, std::string name, std::map<std::string, ScenarioValue> values,
           std::vector<std::string> explicit_keys)
      : source_file_(std::move(source_file)),
        name_(std::move(name)),
        values_(std::move(values)),
        explicit_keys_(std::move(explicit_keys)) {}

 private:
  const ScenarioValue& Get(const std::string& key) const;
  std::string source_file_;
  std::string name_;
  std::map<std::string, ScenarioValue> values_;
  std::vector<std::string> explicit_keys_;
};

// Parses `path` as TOML, applies `overrides` ("key=value" strings from --set; the value is
// parsed as a TOML value, falling back to a bare string), validates every key against
// `schema` and fills defaults. Errors read "<file>: <key>: <problem> (valid: <range>)".
Scenario LoadScenario(const std::string& path, const ScenarioSchema& schema,
                      const std::vector<std::string>& overrides);

// The same from TOML text already in memory (`source_name` is used in messages).
Scenario ParseScenario(const std::string& toml_text, const std::string& source_name,
                       const ScenarioSchema& schema, const std::vector<std::string>& overrides);

// The candidate a misspelt `given` most likely meant (the loader's "did you mean" rule): the
// closest by edit distance when at most a third of the characters differ, else the only one with
// the same last dotted segment; empty when none fits. For other files that name scenario keys.
std::optional<std::string> SuggestKey(const std::string& given,
                                      const std::vector<std::string>& candidates);

}  // namespace ahcsim

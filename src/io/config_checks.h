// Validation of a configuration struct's fields: each refusal is std::invalid_argument
// "<Owner>.<field>: <rule>", so a factory's error names the field to fix.
#pragma once

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace ahcsim {

class FieldChecker {
 public:
  explicit constexpr FieldChecker(const char* owner) : owner_(owner) {}
  void Require(bool ok, const char* field, const std::string& rule) const {
    if (!ok) throw std::invalid_argument(std::string(owner_) + "." + field + ": " + rule);
  }
  void Positive(double value, const char* field) const {
    Require(std::isfinite(value) && value > 0.0, field,
            "must be finite and > 0 (got " + std::to_string(value) + ")");
  }
  void NonNegative(double value, const char* field) const {
    Require(std::isfinite(value) && value >= 0.0, field,
            "must be finite and >= 0 (got " + std::to_string(value) + ")");
  }

 private:
  const char* owner_;
};

// A value in a refusal, printf "%g" (the controllers' messages).
inline std::string ShortNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// Validation for the controllers' factories: each refusal is std::invalid_argument
// "<prefix><field> = <value><separator><rule>", e.g. "pid: u_limit_V = 0 is invalid: must be
// finite and > 0", so the scenario layer can name the key (app/build.cc).
class ValueChecker {
 public:
  constexpr ValueChecker(const char* prefix, const char* separator)
      : prefix_(prefix), separator_(separator) {}
  void Require(bool ok, const std::string& field, const std::string& rule, double value) const {
    if (!ok)
      throw std::invalid_argument(std::string(prefix_) + field + " = " + ShortNumber(value) +
                                  separator_ + rule);
  }
  void Positive(const std::string& field, double value) const {
    Require(std::isfinite(value) && value > 0.0, field, "must be finite and > 0", value);
  }
  void NonNegative(const std::string& field, double value) const {
    Require(std::isfinite(value) && value >= 0.0, field, "must be finite and >= 0", value);
  }

 private:
  const char* prefix_;
  const char* separator_;
};

}  // namespace ahcsim

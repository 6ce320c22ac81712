// The error types the layers throw and the app turns into exit statuses (docs/robustness.md):
// bad configuration or input (exit status 2) and a run that cannot continue (exit status 3).
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

#include "io/number_format.h"

namespace ahcsim {

// Thrown for any configuration or model error; the message names the file/instance and key.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A refused attribute of one plugin instance; what() is "<instance>:<key>: <problem>". The parts
// let the caller say where the value came from (the model's <custom> or a scenario override).
class PluginConfigError : public ConfigError {
 public:
  PluginConfigError(std::string instance, std::string key, std::string problem)
      : ConfigError(instance + ":" + key + ": " + problem),
        instance_(std::move(instance)),
        key_(std::move(key)),
        problem_(std::move(problem)) {}
  const std::string& instance() const { return instance_; }
  const std::string& key() const { return key_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string instance_, key_, problem_;
};

// A run that cannot continue: non-finite state, a MuJoCo bad-state warning, unphysical pressure.
class DivergenceError : public std::runtime_error {
 public:
  DivergenceError(double time_s, const std::string& cause)
      : std::runtime_error("diverged at t = " + FormatNumber(time_s) + " s: " + cause),
        time_s_(time_s) {}
  double time_s() const { return time_s_; }

 private:
  double time_s_;
};

}  // namespace ahcsim

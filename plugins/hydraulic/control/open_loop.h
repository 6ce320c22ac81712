// Open-loop spool commands and the passive (valve closed) controller.
#pragma once

#include <memory>
#include <vector>

#include "config/param_table.h"
#include "control/controller.h"

namespace ahcsim {

enum class OpenLoopMode { kConstant, kSine, kTable };

struct OpenLoopConfig {
  OpenLoopMode mode = OpenLoopMode::kConstant;
  double value = 0.0;      // constant x_v
  double amplitude = 0.0;  // sine: x_v = a sin(2π f t + φ) for start_s ≤ t < stop_s, else 0
  double frequency_Hz = 0.0;
  double phase_rad = 0.0;
  double start_s = 0.0;
  double stop_s = 1e9;
  std::vector<std::pair<double, double>> table;  // (t, x_v), linear between, held at the ends
};

// controller.open_loop.* (docs/parameters.md).
const ParamTable<OpenLoopConfig>& OpenLoopParams();

// Throws std::invalid_argument naming the field when the config is invalid.
std::unique_ptr<Controller> MakeOpenLoop(const OpenLoopConfig& config);
// x_v = 0 always: the valve stays closed and the passive support carries the load.
std::unique_ptr<Controller> MakePassive();

}  // namespace ahcsim

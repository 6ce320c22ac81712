// The time-step levels of `ahcsim converge`: the --factors list, and the --set overrides that run
// a scenario at dt/factor with its control and sensor sample rates unchanged.
#pragma once

#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace ahcsim::converge {

constexpr int kMaxFactor = 1000;
constexpr std::size_t kMaxLevels = 8;

// "1,2,4" => {1, 2, 4}: 2 to 8 whole numbers in [1, 1000], strictly increasing. Whole numbers
// keep every base-level sample instant on the finer grid. On bad text: empty, *error set to the
// problem and the valid range.
std::vector<int> ParseFactors(const std::string& text, std::string* error);

// A sample rate the levels share: the controller's (an absolute rate already) and each sensor's;
// a sensor sampled every macro step (rate_hz = 0) is pinned to 1/dt of the base level, or it
// would follow the finer step.
struct PinnedRate {
  std::string key;  // "sensors.mru.rate_hz"
  double rate_hz = 0;
  bool every_step = false;  // 0 in the scenario: pinned by converge
};
std::vector<PinnedRate> PinnedRates(const Scenario& base);

// The overrides, after the user's own --set, of the level dt/factor: run.timestep_s, the
// pinned rates, and no plots or video (converge draws its own plot).
std::vector<std::string> LevelOverrides(const Scenario& base, int factor);

// "dt_over_4": the level's run folder inside the converge folder.
std::string LevelFolder(int factor);

}  // namespace ahcsim::converge

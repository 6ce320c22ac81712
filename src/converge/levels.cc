#include "converge/levels.h"

#include <charconv>

#include "io/number_format.h"

namespace ahcsim::converge {

namespace {

const char* const kFactorsRange =
    "valid: 2 to 8 increasing whole numbers in [1, 1000], comma-separated, e.g. 1,2,4";

std::string Problem(const std::string& text, const std::string& what) {
  return "--factors: '" + text + "': " + what + " (" + kFactorsRange + ")";
}

}  // namespace

std::vector<int> ParseFactors(const std::string& text, std::string* error) {
  std::vector<int> factors;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string item =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    int f = 0;
    const auto r = std::from_chars(item.data(), item.data() + item.size(), f);
    if (item.empty() || r.ec != std::errc() || r.ptr != item.data() + item.size()) {
      *error = Problem(text, "'" + item + "' is not a whole number");
      return {};
    }
    if (f < 1 || f > kMaxFactor) {
      *error = Problem(text, item + " is out of range");
      return {};
    }
    if (!factors.empty() && f <= factors.back()) {
      *error = Problem(text, "factors must increase");
      return {};
    }
    factors.push_back(f);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (factors.size() < 2 || factors.size() > kMaxLevels) {
    *error = Problem(text, std::to_string(factors.size()) + " levels");
    return {};
  }
  return factors;
}

std::vector<PinnedRate> PinnedRates(const Scenario& base) {
  const double dt_s = base.Number("run.timestep_s");
  std::vector<PinnedRate> rates{{"controller.rate_hz", base.Number("controller.rate_hz"), false}};
  for (const auto& [key, value] : base.values()) {
    const bool sensor_rate = key.rfind("sensors.", 0) == 0 && key.size() > 8 &&
                             key.compare(key.size() - 8, 8, ".rate_hz") == 0;
    if (!sensor_rate) continue;
    const double hz = base.Number(key);
    rates.push_back({key, hz == 0.0 ? 1.0 / dt_s : hz, hz == 0.0});
  }
  return rates;
}

std::vector<std::string> LevelOverrides(const Scenario& base, int factor) {
  const double dt_s = base.Number("run.timestep_s");
  std::vector<std::string> sets{"run.timestep_s=" +
                                ShortestNumber(dt_s / static_cast<double>(factor))};
  for (const PinnedRate& r : PinnedRates(base))
    if (r.every_step) sets.push_back(r.key + "=" + ShortestNumber(r.rate_hz));
  sets.emplace_back("output.plots=false");
  sets.emplace_back("output.video=false");
  return sets;
}

std::string LevelFolder(int factor) {
  return "dt_over_" + std::to_string(factor);
}

}  // namespace ahcsim::converge

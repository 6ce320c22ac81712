// libFuzzer target: the scenario loader (src/scenario/) with ahcsim's schema, and the build
// stage's checks that need no files (controller, sea, sensors; src/app/build.cc).
// Input: TOML text, then optional --set strings, separated by NUL bytes.
// A finding is a crash, a sanitizer report, or any exception other than ScenarioError: bad input
// must always become that one-line refusal (exit status 2), never an internal error.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "app/build.h"
#include "app/scenario_schema.h"
#include "plugins/hydraulic/cylinder_plugin.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const ahcsim::ScenarioSchema schema =
      ahcsim::BuildScenarioSchema(ahcsim::hydraulic::HydraulicCylinderSpec());
  const std::string input(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> parts;
  for (std::size_t start = 0;;) {
    const std::size_t nul = input.find('\0', start);
    parts.push_back(input.substr(start, nul - start));
    if (nul == std::string::npos) break;
    start = nul + 1;
  }
  const std::vector<std::string> overrides(parts.begin() + 1, parts.end());
  try {
    const ahcsim::Scenario s = ahcsim::ParseScenario(parts[0], "fuzz.toml", schema, overrides);
    ahcsim::BuildController(s);
    ahcsim::BuildSensors(s);
    ahcsim::BuildHeave(s);
  } catch (const ahcsim::ScenarioError&) {
  }
  return 0;
}

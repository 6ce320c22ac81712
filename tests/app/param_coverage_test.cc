// Every scenario key the loader accepts is in `ahcsim info --json`, and the migrated sections'
// keys come from parameter tables (docs/parameters.md).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "app/build.h"
#include "app/scenario_schema.h"
#include "plugins/hydraulic/control/controller_kinds.h"
#include "plugins/hydraulic/control/pid.h"
#include "plugins/hydraulic/cylinder_plugin.h"

namespace ahcsim {
namespace {

namespace fs = std::filesystem;

ScenarioSchema Schema() {
  return BuildScenarioSchema(hydraulic::HydraulicCylinderSpec());
}

nlohmann::json InfoJsonFromTheBinary() {
  const fs::path out =
      fs::temp_directory_path() / ("ahcsim_info_json_" + std::to_string(::getpid()) + ".json");
  const std::string cmd = std::string(AHCSIM_BINARY) + " info --json > " + out.string();
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("ahcsim info --json failed");
  std::ifstream in(out);
  nlohmann::json j = nlohmann::json::parse(in);
  fs::remove(out);
  return j;
}

// Sections declared in parameter tables. The plant's keys come from the cylinder plugin's
// PluginSpec. Not yet migrated (schema literals): run, seed, sea, vessel, crane, line, faults,
// metrics, output, controller.type, controller.rate_hz, controller.nominal.tip_offset_*,
// controller.supervisor.enabled, payload.hydrodynamics, payload.type and the plant's payload_mass_kg,
// payload_weight and initial_stroke_m.
const std::vector<std::string> kMigratedPrefixes = {"controller.nominal.",
                                                    "controller.open_loop.",
                                                    "controller.pid.",
                                                    "controller.dob_ancc.",
                                                    "controller.dob_ancc_plus.",
                                                    "controller.supervisor.",
                                                    "controller.stroke_limit.",
                                                    "sensors.",
                                                    "plant."};
const std::set<std::string> kLiteralsInMigratedSections = {"controller.nominal.tip_offset_x_m",
                                                           "controller.nominal.tip_offset_y_m",
                                                           "controller.nominal.tip_offset_z_m",
                                                           "controller.supervisor.enabled",
                                                           "plant.payload_mass_kg",
                                                           "plant.payload_weight",
                                                           "plant.initial_stroke_m"};

bool Migrated(const std::string& key) {
  for (const std::string& prefix : kMigratedPrefixes)
    if (key.rfind(prefix, 0) == 0) return kLiteralsInMigratedSections.count(key) == 0;
  return false;
}

TEST(ParamCoverage, InfoJsonListsEveryKeyTheLoaderAccepts) {
  const nlohmann::json info = InfoJsonFromTheBinary();
  std::set<std::string> listed;
  for (const auto& k : info["scenario_keys"]) {
    listed.insert(k["key"].get<std::string>());
    EXPECT_TRUE(k.contains("unit") && k.contains("default") && k.contains("description"))
        << k["key"];
  }
  std::set<std::string> accepted;
  const ScenarioSchema schema = Schema();
  for (const KeySpec& spec : schema.keys()) accepted.insert(spec.key);
  EXPECT_EQ(listed, accepted);
  EXPECT_GT(accepted.size(), 150u);
  ASSERT_EQ(info["plugins"].size(), 1u);
  EXPECT_EQ(info["plugins"][0]["name"], "hydraulic.cylinder");
}

TEST(ParamCoverage, MigratedSectionsComeFromTables) {
  int migrated = 0;
  const ScenarioSchema schema = Schema();
  for (const KeySpec& spec : schema.keys()) {
    if (!Migrated(spec.key)) continue;
    ++migrated;
    EXPECT_FALSE(spec.table.empty()) << spec.key << " is a literal in a migrated section";
  }
  EXPECT_GT(migrated, 100);
}

TEST(ParamCoverage, ControllerTypeChoicesAreTheRegisteredKinds) {
  const ScenarioSchema schema = Schema();
  const KeySpec* type = schema.Find("controller.type");
  ASSERT_NE(type, nullptr);
  std::vector<std::string> names;
  for (const ControllerKind& kind : ControllerKinds()) names.push_back(kind.name);
  EXPECT_EQ(type->choices, names);
  EXPECT_EQ(names,
            (std::vector<std::string>{"passive", "open_loop", "pid", "dob_ancc", "dob_ancc_plus"}));
}

TEST(ParamCoverage, EveryKindBuildsFromTheDefaults) {
  for (const ControllerKind& kind : ControllerKinds()) {
    const Scenario s =
        ParseScenario("[controller]\ntype = \"" + kind.name + "\"\n", "k.toml", Schema(), {});
    EXPECT_NE(BuildController(s), nullptr) << kind.name;
  }
}

TEST(ParamCoverage, ScenarioDefaultsAreTheStructInitialisers) {
  const Scenario s = ParseScenario("", "d.toml", Schema(), {});
  const NominalModel read = ReadNominalModel(s.values());
  const NominalModel initial;
  for (const auto& field : NominalModelParams().fields())
    EXPECT_EQ(field.get(read), field.get(initial)) << field.spec.key;
  const NominalLoads loads = ReadNominalLoads(s.values());
  for (const auto& field : NominalLoadsParams().fields())
    EXPECT_EQ(field.get(loads), field.get(NominalLoads{})) << field.spec.key;
}

// A key added to a table is accepted, range-checked and read into the config with no other edit.
TEST(ParamCoverage, ATableRowIsAWholeScenarioKey) {
  const ScenarioSchema schema = Schema();
  const Scenario s = ParseScenario(
      "[controller.pid]\ntracking_time_s = 0.25\nanti_windup = \"back_calculation\"\n", "pid.toml",
      schema, {});
  const PidConfig read = PidParams().Read(s.values(), "controller.pid.");
  EXPECT_EQ(read.tracking_time_s, 0.25);
  EXPECT_EQ(read.anti_windup, "back_calculation");
  EXPECT_EQ(PidParams()
                .Read(ParseScenario("", "pid.toml", schema, {}).values(), "controller.pid.")
                .tracking_time_s,
            PidConfig{}.tracking_time_s);
  try {
    ParseScenario("[controller.pid]\ntracking_time_s = 0\n", "pid.toml", schema, {});
    FAIL() << "accepted tracking_time_s = 0";
  } catch (const ScenarioError& e) {
    EXPECT_STREQ(e.what(), "pid.toml: controller.pid.tracking_time_s: 0 is out of range (0, 1000]");
  }
}

}  // namespace
}  // namespace ahcsim

// The generic parameter table: keys, defaults, reading, range messages, nesting, JSON.
#include "config/param_table.h"

#include <gtest/gtest.h>

#include "config/param_json.h"
#include "scenario/scenario.h"

namespace ahcsim {
namespace {

enum class Shape { kFlat, kRound };

struct Probe {
  double gain_V_per_m = 2.5;
  double noise_std = 0.0;
};

struct Rig {
  double gain_V_per_m = 100.0;
  int samples = 20;
  bool enabled = true;
  Shape shape = Shape::kRound;
  std::array<double, 2> omega_rad_per_s = {0.6, 1.2};
  Probe probe;
};

const ParamTable<Probe>& ProbeParams() {
  static const ParamTable<Probe> table(
      "Probe", {
                   Number("gain_V_per_m", "V/m", &Probe::gain_V_per_m, Positive(10), "probe gain"),
                   Number("noise_std", "{unit}", &Probe::noise_std, Closed(0, 1), "noise"),
               });
  return table;
}

const ParamTable<Rig>& RigParams() {
  using T = ParamTable<Rig>;
  static const T table(
      "Rig", Fields<Rig>({
                 {
                     Number("gain_V_per_m", "V/m", &Rig::gain_V_per_m, Closed(0, 1e6), "gain"),
                     Integer("samples", &Rig::samples, Closed(1, 100), "samples"),
                     Flag("enabled", &Rig::enabled, "on"),
                     Choice("shape", &Rig::shape,
                            {{"flat", Shape::kFlat}, {"round", Shape::kRound}}, "shape"),
                     Element("omega2_rad_per_s", "rad/s", &Rig::omega_rad_per_s, 1, OpenMin(0, 100),
                             "second frequency"),
                 },
                 T::Nested("probe.", &Rig::probe, ProbeParams(), "Pa"),
             }));
  return table;
}

const KeySpec& Find(const std::vector<KeySpec>& specs, const std::string& key) {
  for (const KeySpec& k : specs)
    if (k.key == key) return k;
  throw std::out_of_range(key);
}

TEST(ParamTable, SpecsTakeKeysUnitsRangesAndTheStructDefaults) {
  const std::vector<KeySpec> specs = RigParams().Specs("rig.");
  ASSERT_EQ(specs.size(), 7u);
  const KeySpec& gain = Find(specs, "rig.gain_V_per_m");
  EXPECT_EQ(gain.unit, "V/m");
  EXPECT_EQ(gain.default_number, 100.0);
  EXPECT_EQ(RangeText(gain), "[0, 1e6]");
  EXPECT_EQ(gain.table, "Rig");
  EXPECT_EQ(Find(specs, "rig.samples").type, KeyType::kInteger);
  EXPECT_EQ(Find(specs, "rig.samples").default_number, 20.0);
  EXPECT_TRUE(Find(specs, "rig.enabled").default_bool);
  EXPECT_EQ(Find(specs, "rig.shape").default_text, "round");
  EXPECT_EQ(Find(specs, "rig.shape").choices, (std::vector<std::string>{"flat", "round"}));
  EXPECT_EQ(Find(specs, "rig.omega2_rad_per_s").default_number, 1.2);
  EXPECT_EQ(RangeText(Find(specs, "rig.omega2_rad_per_s")), "(0, 100]");
  // Nested: the sub-table's keys under its prefix, the channel unit filled in, its own name.
  const KeySpec& noise = Find(specs, "rig.probe.noise_std");
  EXPECT_EQ(noise.unit, "Pa");
  EXPECT_EQ(noise.table, "Probe");
  EXPECT_EQ(Find(specs, "rig.probe.gain_V_per_m").default_number, 2.5);
}

TEST(ParamTable, ReadSetsGivenKeysAndKeepsTheRest) {
  ScenarioValues values;
  values["rig.gain_V_per_m"] = 0.1 + 0.2;  // not representable in short text: must stay exact
  values["rig.samples"] = 7.0;
  values["rig.enabled"] = false;
  values["rig.shape"] = std::string("flat");
  values["rig.omega2_rad_per_s"] = 3.0;
  values["rig.probe.noise_std"] = 0.25;
  values["other.gain_V_per_m"] = 9.0;
  const Rig rig = RigParams().Read(values, "rig.");
  EXPECT_EQ(rig.gain_V_per_m, 0.1 + 0.2);
  EXPECT_EQ(rig.samples, 7);
  EXPECT_FALSE(rig.enabled);
  EXPECT_EQ(rig.shape, Shape::kFlat);
  EXPECT_EQ(rig.omega_rad_per_s[0], 0.6);
  EXPECT_EQ(rig.omega_rad_per_s[1], 3.0);
  EXPECT_EQ(rig.probe.noise_std, 0.25);
  EXPECT_EQ(rig.probe.gain_V_per_m, 2.5);
}

TEST(ParamTable, CheckNamesTheKeyWithTheLoadersMessage) {
  Rig rig;
  EXPECT_EQ(RigParams().Check(rig, "rig."), "");
  rig.probe.gain_V_per_m = 0.0;
  EXPECT_EQ(RigParams().Check(rig, "rig."), "rig.probe.gain_V_per_m: 0 is out of range (0, 10]");
  rig.samples = 0;
  EXPECT_EQ(RigParams().Check(rig, "rig."), "rig.samples: 0 is out of range [1, 100]");
}

ScenarioSchema RigSchema() {
  ScenarioSchema schema;
  schema.Add(RigParams().Specs("rig."));
  return schema;
}

TEST(ParamTable, TheLoaderRefusesOutOfRangeValuesNamingTheKey) {
  try {
    ParseScenario("[rig]\ngain_V_per_m = -1\n", "rig.toml", RigSchema(), {});
    FAIL() << "accepted a negative gain";
  } catch (const ScenarioError& e) {
    EXPECT_STREQ(e.what(), "rig.toml: rig.gain_V_per_m: -1 is out of range [0, 1e6]");
  }
}

TEST(ParamTable, TheLoaderSuggestsTheTableKeyForATypo) {
  try {
    ParseScenario("[rig.probe]\ngain_V_per_mm = 1\n", "rig.toml", RigSchema(), {});
    FAIL() << "accepted an unknown key";
  } catch (const ScenarioError& e) {
    EXPECT_STREQ(e.what(),
                 "rig.toml: rig.probe.gain_V_per_mm: unknown key (did you mean "
                 "rig.probe.gain_V_per_m?)");
  }
}

TEST(ParamTable, LoaderDefaultsReadBackAsTheStructInitialisers) {
  const Scenario s = ParseScenario("", "rig.toml", RigSchema(), {});
  Rig changed;
  changed.gain_V_per_m = -5;
  changed.shape = Shape::kFlat;
  changed.probe.noise_std = 0.5;
  RigParams().Read(s.values(), "rig.", &changed);
  const Rig defaults;
  EXPECT_EQ(changed.gain_V_per_m, defaults.gain_V_per_m);
  EXPECT_EQ(changed.shape, defaults.shape);
  EXPECT_EQ(changed.probe.noise_std, defaults.probe.noise_std);
}

TEST(ParamJson, CarriesKeyUnitDefaultRangeAndTable) {
  const auto j = KeySpecsJson(RigParams().Specs("rig."));
  ASSERT_EQ(j.size(), 7u);
  EXPECT_EQ(j[0]["key"], "rig.gain_V_per_m");
  EXPECT_EQ(j[0]["type"], "number");
  EXPECT_EQ(j[0]["unit"], "V/m");
  EXPECT_EQ(j[0]["default"], 100.0);
  EXPECT_EQ(j[0]["min"], 0.0);
  EXPECT_EQ(j[0]["max"], 1e6);
  EXPECT_EQ(j[0]["min_inclusive"], true);
  EXPECT_EQ(j[0]["table"], "Rig");
  EXPECT_EQ(j[1]["type"], "integer");
  EXPECT_EQ(j[1]["default"], 20);
  EXPECT_EQ(j[3]["choices"][0], "flat");
  EXPECT_FALSE(j[3].contains("min"));
  KeySpec unbounded;
  unbounded.key = "free";
  unbounded.has_default = false;
  const auto u = KeySpecJson(unbounded);
  EXPECT_TRUE(u["min"].is_null());
  EXPECT_TRUE(u["max"].is_null());
  EXPECT_TRUE(u["default"].is_null());
  EXPECT_TRUE(u["table"].is_null());
}

}  // namespace
}  // namespace ahcsim

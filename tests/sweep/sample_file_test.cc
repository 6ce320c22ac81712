// [sample] in sweep files: the Monte Carlo cases, their ids and values, the crossing with the
// grid, factors on the base scenario's values, and every refusal with its message.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "sweep/sweep_file.h"
#include "tests/sweep/sweep_parse_util.h"

namespace ahcsim {
namespace {

using sweep_test::Param;
using sweep_test::Schema;

const std::string kData = std::string(AHCSIM_TESTDATA_DIR) + "/sweep/";

SweepDefinition Parse(const std::string& text) {
  return ParseSweep(text, kData + "mc.toml", Schema());
}

std::string Refusal(const std::string& text) {
  return sweep_test::Refusal(text, kData + "mc.toml");
}

const std::string kHead = "base = \"base_1dof.toml\"\n";
const std::string kUniformKv =
    "[sample.keys]\nplant.k_v = { dist = \"uniform\", min = 6.57e-6, max = 8.03e-6 }\n";

TEST(SampleFile, SamplesCrossTheGridWithSamplesFastestAndTheSameDrawsInEveryCell) {
  const SweepDefinition s =
      Parse(kHead + "[grid]\ncontroller.type = [\"pid\", \"dob_ancc\"]\n[sample]\ncount = 5\n" +
            "seed = 3\n" + kUniformKv);
  ASSERT_TRUE(s.sample.has_value());
  EXPECT_EQ(s.parameter_keys, (std::vector<std::string>{"controller.type", "plant.k_v"}));
  ASSERT_EQ(s.cases.size(), 10u);
  std::set<std::string> ids;
  for (std::size_t i = 0; i < 10; ++i) {
    const SweepCase& c = s.cases[i];
    EXPECT_EQ(c.sample, i % 5);
    EXPECT_EQ(Param(c, "controller.type"), i < 5 ? "pid" : "dob_ancc");
    EXPECT_EQ(Param(c, "plant.k_v"), Param(s.cases[i % 5], "plant.k_v"));  // common draws
    const double kv = std::stod(Param(c, "plant.k_v"));
    EXPECT_GE(kv, 6.57e-6);
    EXPECT_LE(kv, 8.03e-6);
    // "s<sample>_<cell>-<hash>"
    char prefix[32];
    std::snprintf(prefix, sizeof prefix, "s%04zu_%s-", i % 5, i < 5 ? "pid" : "dob_ancc");
    EXPECT_EQ(c.id.rfind(prefix, 0), 0u) << c.id;
    ids.insert(c.id);
  }
  EXPECT_EQ(ids.size(), 10u);
}

TEST(SampleFile, TheSeedFixesIdsAndValuesAndAnotherSeedChangesThem) {
  const std::string text = kHead + "[sample]\ncount = 4\nseed = 9\n" + kUniformKv;
  const SweepDefinition a = Parse(text), b = Parse(text);
  ASSERT_EQ(a.cases.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(a.cases[i].id, b.cases[i].id);
    EXPECT_EQ(Param(a.cases[i], "plant.k_v"), Param(b.cases[i], "plant.k_v"));
  }
  const SweepDefinition c = Parse(kHead + "[sample]\ncount = 4\nseed = 10\n" + kUniformKv);
  EXPECT_NE(Param(a.cases[0], "plant.k_v"), Param(c.cases[0], "plant.k_v"));
  EXPECT_NE(a.cases[0].id, c.cases[0].id);
  EXPECT_EQ(a.cases[0].id.rfind("s0000-", 0), 0u) << a.cases[0].id;
}

TEST(SampleFile, FactorsScaleTheBaseValueAndChoicesPickListedValues) {
  const SweepDefinition s = Parse(
      kHead +
      "[sample]\ncount = 6\nseed = 1\n[sample.keys]\nseed = { dist = \"choice\", values = [4, "
      "5, 6] }\n[sample.factors]\nheight = { dist = \"uniform\", min = 0.5, max = 2.0, keys = "
      "[\"sea.Hs_m\", \"sea.T1_s\"] }\n");
  EXPECT_EQ(s.parameter_keys, (std::vector<std::string>{"seed", "sea.Hs_m", "sea.T1_s"}));
  std::multiset<std::string> seeds;
  for (const SweepCase& c : s.cases) {
    seeds.insert(Param(c, "seed"));
    const double hs = std::stod(Param(c, "sea.Hs_m")), t1 = std::stod(Param(c, "sea.T1_s"));
    // base_1dof.toml: Hs 2.5 m, T1 8.8 s; one factor scales both.
    EXPECT_NEAR(hs / 2.5, t1 / 8.8, 1e-12);
    EXPECT_GE(hs, 1.25);
    EXPECT_LE(hs, 5.0);
  }
  // Latin hypercube over 3 choices and 6 samples: each value exactly twice.
  EXPECT_EQ(seeds, (std::multiset<std::string>{"4", "4", "5", "5", "6", "6"}));
}

TEST(SampleFile, RefusalsNameTheKeyAndTheProblem) {
  const std::string head = kHead + "[sample]\ncount = 3\nseed = 1\n";
  EXPECT_NE(Refusal(kHead + "[sample]\nseed = 1\n" + kUniformKv).find("sample.count"),
            std::string::npos);
  EXPECT_NE(Refusal(kHead + "[sample]\ncount = 3\n" + kUniformKv).find("sample.seed"),
            std::string::npos);
  EXPECT_NE(Refusal(head + "method = \"sobol\"\n" + kUniformKv).find("sample.method"),
            std::string::npos);
  EXPECT_NE(Refusal(head).find("no sampled parameters"), std::string::npos);
  const std::string unknown =
      Refusal(head + "[sample.keys]\nplant.k_v = { dist = \"unifrom\", min = 1, max = 2 }\n");
  EXPECT_NE(unknown.find("did you mean uniform?"), std::string::npos) << unknown;
  EXPECT_NE(Refusal(head + "[sample.keys]\nplant.k_v = { dist = \"uniform\", min = 2, max = 1 "
                           "}\n")
                .find("sample.keys.plant.k_v.max: must be greater than min"),
            std::string::npos);
  EXPECT_NE(Refusal(head + "[sample.keys]\nplant.k_v = { dist = \"normal\", mean = 1, sd = 0 }\n")
                .find(".sd: must be positive"),
            std::string::npos);
  EXPECT_NE(Refusal(head + "[sample.keys]\nplant.k_v = { dist = \"uniform\", min = 1, max = 2, "
                           "sd = 1 }\n")
                .find("unknown field"),
            std::string::npos);
  // Out of the scenario key's range: the scenario loader's message, with the sample named.
  const std::string range =
      Refusal(head + "[sample.keys]\nsea.Hs_m = { dist = \"uniform\", min = 40, max = 50 }\n");
  EXPECT_NE(range.find("sample.keys.sea.Hs_m: "), std::string::npos) << range;
  EXPECT_NE(range.find("out of range"), std::string::npos) << range;
  EXPECT_NE(range.find("(sample 0)"), std::string::npos) << range;
  EXPECT_NE(
      Refusal(kHead + "[grid]\nplant.k_v = [7e-6]\n[sample]\ncount = 3\nseed = 1\n" + kUniformKv)
          .find("also a grid or case key"),
      std::string::npos);
  EXPECT_NE(Refusal(head + "pool = [\"seed\"]\n" + kUniformKv).find("sample.pool[0]"),
            std::string::npos);
  EXPECT_NE(Refusal(head + "cdf = [\"max_error\"]\n" + kUniformKv).find("sample.cdf[0]"),
            std::string::npos);
  // A factor needs a value to scale.
  const std::string factor =
      Refusal(head +
              "[sample.factors]\nf = { dist = \"uniform\", min = 1, max = 2, keys = "
              "[\"plant.k_v\"] }\n");
  EXPECT_NE(factor.find("has no value to scale"), std::string::npos) << factor;
}

}  // namespace
}  // namespace ahcsim

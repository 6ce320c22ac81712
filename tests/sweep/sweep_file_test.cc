// Sweep files: the grid product and case list, stable ids, and every refusal with its message.
#include "sweep/sweep_file.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "sweep/case_id.h"
#include "tests/sweep/sweep_parse_util.h"

namespace ahcsim {
namespace {

using sweep_test::Param;
using sweep_test::Schema;

SweepDefinition Parse(const std::string& text) {
  return ParseSweep(text, "sweeps/s.toml", Schema());
}

std::string Refusal(const std::string& text) {
  return sweep_test::Refusal(text, "sweeps/s.toml");
}

TEST(SweepFile, TwoByTwoGridGivesFourCasesFirstKeySlowest) {
  const SweepDefinition s = Parse(
      "base = \"base.toml\"\n[grid]\nsea.Hs_m = [1.0, 2.5]\ncontroller.type = [\"pid\", "
      "\"dob_ancc\"]\n");
  EXPECT_EQ(s.base_file, "sweeps/base.toml");
  EXPECT_EQ(s.name, "s");
  ASSERT_EQ(s.parameter_keys, (std::vector<std::string>{"sea.Hs_m", "controller.type"}));
  ASSERT_EQ(s.cases.size(), 4u);
  const char* hs[] = {"1", "1", "2.5", "2.5"};
  const char* ctrl[] = {"pid", "dob_ancc", "pid", "dob_ancc"};
  std::set<std::string> ids;
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(s.cases[i].index, i);
    EXPECT_EQ(Param(s.cases[i], "sea.Hs_m"), hs[i]) << i;
    EXPECT_EQ(Param(s.cases[i], "controller.type"), ctrl[i]) << i;
    ids.insert(s.cases[i].id);
  }
  EXPECT_EQ(ids.size(), 4u);
  EXPECT_EQ(s.cases[2].id.rfind("pid_2.5-", 0), 0u) << s.cases[2].id;  // values in key order
  // Overrides for the scenario loader: strings quoted, numbers exact.
  EXPECT_EQ(CaseOverrides(s, s.cases[3]),
            (std::vector<std::string>{"sea.Hs_m=2.5", "controller.type=\"dob_ancc\""}));
}

TEST(SweepFile, IdsDependOnParametersNotOnOrderOrNeighbours) {
  const SweepDefinition a = Parse("base = \"b.toml\"\n[grid]\nsea.Hs_m = [1, 2]\nseed = [3, 4]\n");
  const SweepDefinition b =
      Parse("base = \"b.toml\"\n[grid]\nseed = [4, 3, 5]\nsea.Hs_m = [2.0, 1.0]\n");
  std::set<std::string> ids_a, ids_b;
  for (const auto& c : a.cases) ids_a.insert(c.id);
  for (const auto& c : b.cases) ids_b.insert(c.id);
  // b has a's four cases (1 and 1.0 are the same value) and two more.
  for (const auto& id : ids_a) EXPECT_TRUE(ids_b.count(id)) << id;
  EXPECT_EQ(ids_b.size(), 6u);
}

TEST(SweepFile, ExplicitCasesAreCrossedWithTheGridAndSetAppliesToAll) {
  const SweepDefinition s = Parse(
      "base = \"b.toml\"\n[set]\nrun.duration_s = 5\n[grid]\nsea.Hs_m = [1, 2]\n"
      "[[cases]]\ncontroller.type = \"pid\"\ncontroller.pid.Kp_V_per_m = 200\n"
      "[[cases]]\ncontroller.type = \"dob_ancc\"\n");
  ASSERT_EQ(s.cases.size(), 4u);
  EXPECT_EQ(s.parameter_keys,
            (std::vector<std::string>{"sea.Hs_m", "controller.type", "controller.pid.Kp_V_per_m"}));
  EXPECT_EQ(Param(s.cases[0], "controller.pid.Kp_V_per_m"), "200");
  EXPECT_EQ(Param(s.cases[1], "controller.pid.Kp_V_per_m"), "<absent>");
  EXPECT_EQ(Param(s.cases[3], "sea.Hs_m"), "2");
  EXPECT_EQ(s.set_overrides, (std::vector<std::string>{"run.duration_s=5"}));
}

TEST(SweepFile, NoGridAndNoCasesIsTheBaseScenarioAlone) {
  const SweepDefinition s = Parse("base = \"b.toml\"\ntimeseries = true\n");
  ASSERT_EQ(s.cases.size(), 1u);
  EXPECT_TRUE(s.cases[0].params.empty());
  EXPECT_TRUE(s.timeseries);
  EXPECT_EQ(s.cases[0].id.rfind("base-", 0), 0u);
}

TEST(SweepFile, OperabilitySectionIsParsed) {
  const SweepDefinition s = Parse(
      "base = \"b.toml\"\n[grid]\nsea.Hs_m = [1, 2]\nseed = [1, 2]\n[operability]\n"
      "criteria = [\"payload_heave_p2p_m <= 0.2\", \"peak_pressure_Pa < relief_pressure_Pa\"]\n"
      "combine = [\"seed\"]\nscatter = \"../data/x.csv\"\n");
  ASSERT_TRUE(s.operability);
  EXPECT_EQ(s.operability->criteria.size(), 2u);
  EXPECT_EQ(s.operability->combine_keys, (std::vector<std::string>{"seed"}));
  EXPECT_EQ(s.operability->scatter_path, "data/x.csv");
}

TEST(SweepFile, PlotSectionIsParsed) {
  const SweepDefinition s = Parse(
      "base = \"b.toml\"\n[grid]\nsea.heading_deg = [0, 30]\n[plot]\nx = \"sea.heading_deg\"\n"
      "y = [\"tip_heave_significant_m\", \"payload_heave_significant_m\"]\ntitle = \"Hs [m]\"\n");
  ASSERT_TRUE(s.plot);
  EXPECT_EQ(s.plot->x, "sea.heading_deg");
  EXPECT_EQ(s.plot->y,
            (std::vector<std::string>{"tip_heave_significant_m", "payload_heave_significant_m"}));
  EXPECT_EQ(s.plot->title, "Hs [m]");
  EXPECT_FALSE(Parse("base = \"b.toml\"\n").plot);
}

TEST(SweepFile, RefusesBadPlotSectionNamingFileAndKey) {
  const std::string base = "base = \"b.toml\"\n[grid]\nsea.heading_deg = [0, 30]\n";
  const std::string y = "y = [\"tip_heave_significant_m\"]\n";
  struct Case {
    std::string text, message;
  };
  const Case cases[] = {
      {base + "[plot]\nx = \"sea.heading_deg\"\n" + y + "colour = 1\n",
       "sweeps/s.toml: plot.colour: unknown key (valid: x, y, title)"},
      {base + "[plot]\n" + y, "sweeps/s.toml: plot.x: missing"},
      {base + "[plot]\nx = \"sea.heading\"\n" + y,
       "sweeps/s.toml: plot.x: \"sea.heading\" is not a grid or case key (did you mean "
       "sea.heading_deg?)"},
      {base + "seed = [1, 2]\n[plot]\nx = \"sea.heading_deg\"\n" + y,
       "sweeps/s.toml: plot.x: a plot needs a one-dimensional sweep, but this one varies "
       "sea.heading_deg, seed"},
      {"base = \"b.toml\"\n[grid]\ncontroller.type = [\"pid\"]\n[plot]\nx = "
       "\"controller.type\"\n" +
           y,
       "sweeps/s.toml: plot.x: \"controller.type\" = \"pid\" is not a number"},
      {base + "[plot]\nx = \"sea.heading_deg\"\n",
       "sweeps/s.toml: plot.y: missing: an array of results.csv columns"},
      {base + "[plot]\nx = \"sea.heading_deg\"\ny = []\n",
       "sweeps/s.toml: plot.y: expected 1 to 6 columns, got 0"},
      {base + "[plot]\nx = \"sea.heading_deg\"\ny = [\"steps\", \"tip_heave_significant\"]\n",
       "sweeps/s.toml: plot.y[1]: unknown column \"tip_heave_significant\" (did you mean "
       "tip_heave_significant_m?)"},
      {base + "[plot]\nx = \"sea.heading_deg\"\ny = [\"steps\", \"steps\"]\n",
       "sweeps/s.toml: plot.y[1]: \"steps\" given twice"},
      {base + "[plot]\nx = \"sea.heading_deg\"\ny = [1]\n",
       "sweeps/s.toml: plot.y[0]: expected a string"},
      {base + "[plot]\nx = \"sea.heading_deg\"\n" + y + "title = \"\u00b0\"\n",
       "sweeps/s.toml: plot.title: expected a string of printable ASCII characters"},
      {"base = \"b.toml\"\nplot = 1\n", "sweeps/s.toml: plot: expected a table"},
  };
  for (const auto& c : cases) {
    const std::string message = Refusal(c.text);
    EXPECT_EQ(message.rfind(c.message, 0), 0u) << "input:\n" << c.text << "\nmessage: " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(SweepFile, RefusesBadInputNamingFileKeyAndRange) {
  const std::string base = "base = \"b.toml\"\n";
  struct Case {
    std::string text, message;
  };
  const Case cases[] = {
      {base + "[grid]\nsea.Hs = [1, 2]\n",
       "sweeps/s.toml: grid.sea.Hs: unknown scenario key (did you mean sea.Hs_m?)"},
      {base + "[grid]\nsea.Hs_m = [1, 40]\n",
       "sweeps/s.toml: grid.sea.Hs_m: 40 is out of range [0, 30]"},
      {base + "[grid]\ncontroller.type = [\"pid\", \"dob_anc\"]\n",
       "sweeps/s.toml: grid.controller.type: \"dob_anc\" is not a valid choice, did you mean "
       "\"dob_ancc\"? (valid: passive, open_loop, pid, dob_ancc, "
       "dob_ancc_plus)"},
      {base + "[grid]\nsea.Hs_m = 2\n",
       "sweeps/s.toml: grid.sea.Hs_m: expected a non-empty array of values (e.g. [1.0, 2.0])"},
      {base + "[grid]\nsea.Hs_m = []\n",
       "sweeps/s.toml: grid.sea.Hs_m: expected a non-empty array of values (e.g. [1.0, 2.0])"},
      {base + "[grid]\nsea.Hs_m = [1, \"2\"]\n",
       "sweeps/s.toml: grid.sea.Hs_m: expected a number, got a string"},
      {base + "[grid]\nsea.Hs_m = [1, 1.0]\n", "sweeps/s.toml: grid.sea.Hs_m: value 1 given twice"},
      {base + "[set]\nsea.Hs_m = 1\n[grid]\nsea.Hs_m = [1, 2]\n",
       "sweeps/s.toml: grid.sea.Hs_m: also given in [set]"},
      {base + "[grid]\nsea.Hs_m = [1]\n[[cases]]\nsea.Hs_m = 2\n",
       "sweeps/s.toml: cases[0].sea.Hs_m: also a grid key (a case may not override the grid)"},
      {base + "[[cases]]\nseed = 1\n[[cases]]\nseed = 1\n",
       "sweeps/s.toml: cases[1]: case 1 has the same parameters as case 0"},
      {base + "[set]\nrun.duration_s = -1\n",
       "sweeps/s.toml: set.run.duration_s: -1 is out of range (0, "},
      {base + "gird = 1\n", "sweeps/s.toml: gird: unknown sweep key (did you mean grid?)"},
      {"[grid]\nseed = [1]\n", "sweeps/s.toml: base: missing"},
      {base + "timeseries = \"yes\"\n",
       "sweeps/s.toml: timeseries: expected a boolean (true or false)"},
      {base + "[operability]\ncriteria = [\"payload_heave_p2p <= 0.2\"]\n",
       "sweeps/s.toml: operability.criteria[0]: unknown column \"payload_heave_p2p\" (did you "
       "mean payload_heave_p2p_m?)"},
      {base + "[operability]\ncriteria = [\"payload_heave_p2p_m 0.2\"]\n",
       "sweeps/s.toml: operability.criteria[0]: \"payload_heave_p2p_m 0.2\" is not <column> <op>"},
      {base + "[grid]\nseed = [1]\n[operability]\ncriteria = [\"steps > 0\"]\ncombine = "
              "[\"sede\"]\n",
       "sweeps/s.toml: operability.combine[0]: \"sede\" is not a grid or case key (did you mean "
       "seed?)"},
      {base + "[grid\n", "sweeps/s.toml:2:"},
  };
  for (const auto& c : cases) {
    const std::string message = Refusal(c.text);
    EXPECT_EQ(message.rfind(c.message, 0), 0u) << "input:\n" << c.text << "\nmessage: " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(CaseId, StableFileSafeAndCut) {
  const std::vector<SweepParameter> p = {{"sea.Hs_m", "2.5", "2.5"},
                                         {"controller.type", "dob ancc/x", "\"dob ancc/x\""}};
  const std::string id = CaseId(p);
  EXPECT_EQ(id, CaseId(p));
  EXPECT_EQ(id.rfind("dob-ancc-x_2.5-", 0), 0u) << id;
  EXPECT_EQ(id.size(), std::string("dob-ancc-x_2.5-").size() + 12);
  // Everything is in key order, so the order the parameters come in does not change the id.
  EXPECT_EQ(CaseId({p[1], p[0]}), id);
  const std::vector<SweepParameter> long_text = {{"k", std::string(100, 'a'), ""}};
  EXPECT_EQ(CaseId(long_text).size(), 40u + 1 + 12);
}

}  // namespace
}  // namespace ahcsim

// The shipped heading study (scenarios/heading_study.toml, docs/heading-study.md): the sweep file
// loads with its 24 headings and its plot, and the effect it documents holds. Waves from the
// crane's side (starboard: travelling to 150 deg) give more crane-tip heave than their mirror
// image from port (210 deg).
#include <gtest/gtest.h>

#include "app/build.h"
#include "app/scenario_schema.h"
#include "app/sweep_case.h"
#include "plugins/hydraulic/cylinder_plugin.h"
#include "sweep/sweep_file.h"

namespace ahcsim {
namespace {

const char kStudy[] = "scenarios/heading_study.toml";

SweepDefinition Study() {
  return LoadSweepFile(kStudy, BuildScenarioSchema(hydraulic::HydraulicCylinderSpec()));
}

TEST(HeadingStudy, SweepFileHasEveryFifteenDegreesAndThePlot) {
  const SweepDefinition s = Study();
  EXPECT_EQ(s.base_file, "scenarios/crane_sea_state4.toml");
  ASSERT_EQ(s.parameter_keys, std::vector<std::string>{"sea.heading_deg"});
  ASSERT_EQ(s.cases.size(), 24u);
  for (std::size_t i = 0; i < s.cases.size(); ++i)
    EXPECT_EQ(s.cases[i].params.at(0).text, std::to_string(15 * i));
  ASSERT_TRUE(s.plot);
  EXPECT_EQ(s.plot->x, "sea.heading_deg");
  EXPECT_EQ(s.plot->y,
            (std::vector<std::string>{"tip_heave_significant_m", "payload_heave_significant_m"}));
}

// Mirror headings (β and 360° − β) give the same heave, pitch and roll amplitudes; only the
// sign of roll flips (docs/vessel.md, "Symmetry"), so the tip's heave differs by the sign of
// the roll–heave cross term alone. Measured 4σ tip heave, 150° against 210°: 3.96 / 2.21 m
// (ratio 1.79) over the study's 600 s, 2.90 / 1.82 m (1.60) over the 200 s run here, cut
// to keep the test at a few seconds. The bound 1.3 leaves room for a short record's sampling
// spread and fails if the cross term vanished (ratio near 1) or changed sign (below 1).
TEST(HeadingStudy, WavesFromTheCraneSideGiveMoreTipHeaveThanTheirMirrorImage) {
  const SweepDefinition s = Study();
  const auto tip_heave_significant_m = [&](std::size_t case_index) {
    std::vector<std::string> sets = CaseOverrides(s, s.cases.at(case_index));
    sets.push_back("run.duration_s=200");
    const std::optional<CaseResult> r =
        RunSweepCase(LoadScenarioFile(s.base_file, sets), "", nullptr);
    EXPECT_TRUE(r && r->status == "ok");
    return r ? r->summary.at("tip_heave_significant_m").get<double>() : 0.0;
  };
  const double crane_side = tip_heave_significant_m(10);  // 150°
  const double far_side = tip_heave_significant_m(14);    // 210°
  EXPECT_GT(crane_side, 1.3 * far_side) << crane_side << " m against " << far_side << " m";
}

}  // namespace
}  // namespace ahcsim

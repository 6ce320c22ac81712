// Pressures that stay physical (docs/hydraulics.md "Pressures near vapour"): a rod-end impact on
// the full crane at about 2 m/s, valve wide open into either end stop, never takes a chamber
// below 0 Pa absolute at any pressure substep (summary.json run_min_pressure_Pa is the minimum
// over every substep of every step, not the 100 Hz CSV), and the makeup valves and the air hold
// it above the oil's vapour pressure: the floor at P_vap is not what keeps it positive.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "../render/render_test_util.h"

namespace ahcsim::render_test {
namespace {

struct ImpactCase {
  const char* name;
  const char* spool;  // open-loop spool command: +1 drives to the extended stop, −1 retracted
  const char* air_fraction;
};

class RodEndImpact : public ::testing::TestWithParam<ImpactCase> {};

TEST_P(RodEndImpact, NoChamberBelowZeroAbsoluteAtAnySubstep) {
  const fs::path dir = FreshDir(std::string("rod_end_impact_") + GetParam().name);
  const CliResult r = Ahcsim(
      std::string("run scenarios/crane_sea_state4.toml -q --set controller.type=open_loop") +
      " --set controller.open_loop.value=" + GetParam().spool +
      " --set plant.air_fraction=" + GetParam().air_fraction +
      " --set run.duration_s=8 --set metrics.settle_s=0 -o " + dir.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto s = nlohmann::json::parse(Slurp(dir / "summary.json"));
  // The stop was really hit hard: at least one impact, the first above 1.5 m/s.
  ASSERT_GE(s.at("event_counts").at("end_stop").get<int>(), 1);
  double first_impact_m_per_s = 0;
  for (const auto& e : s.at("events"))
    if (e.at("type") == "end_stop") {
      const std::string detail = e.at("detail");
      first_impact_m_per_s = std::stod(detail.substr(detail.find(" at ") + 4));
      break;
    }
  EXPECT_GT(first_impact_m_per_s, 1.5);
  const double P_min = s.at("run_min_pressure_Pa").get<double>();
  std::printf("%s: first impact %.2f m/s, minimum chamber pressure %.0f Pa absolute\n",
              GetParam().name, first_impact_m_per_s, P_min);
  EXPECT_GT(P_min, 0.0);
  EXPECT_GT(P_min, 2e3);  // above the vapour floor (plant.vapour_pressure_Pa default)
  EXPECT_EQ(s.at("event_counts").at("pressure_bound").get<int>(), 0);
}

INSTANTIATE_TEST_SUITE_P(Crane, RodEndImpact,
                         ::testing::Values(ImpactCase{"extended_aerated", "1", "0.005"},
                                           ImpactCase{"retracted_aerated", "-1", "0.005"},
                                           ImpactCase{"extended_constant_beta", "1", "0"},
                                           ImpactCase{"retracted_constant_beta", "-1", "0"}),
                         [](const auto& test) { return std::string(test.param.name); });

}  // namespace
}  // namespace ahcsim::render_test

// The boom-deflection compensation on the full crane (docs/crane.md "Compensating the boom's
// deflection", issue 16 part 2): the flexible boom's tip sags under its own inertia by
// m_eq ẍ_tip / k_tip, which the MRU at the crane base does not see. With the compensation (the
// crane scenarios' default) the flexible crane's tracking error comes back to the rigid
// crane's; without it (controller.nominal.tip_stiffness_N_per_m = 0) the gap of the README's
// table reappears. 120 s runs, about 1.5 s of CPU each; the bands are ±0.5 mm around the values
// measured (the runs are deterministic: the band only absorbs libm differences across builds).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/app/run_summary.h"

namespace {

namespace fs = std::filesystem;

nlohmann::json Run(const std::string& scenario, const std::string& sets) {
  return ahcsim::cli_test::RunSummary(scenario, sets, "boom");
}

double MaxError_mm(const nlohmann::json& s) {
  return 1e3 * s.at("max_tracking_error_m").get<double>();
}
double SigmaEfficiency(const nlohmann::json& s) {
  return s.at("compensation_efficiency_rms").get<double>();
}

const char kUncompensated[] = " --set controller.nominal.tip_stiffness_N_per_m=0";

struct Row {
  nlohmann::json rigid, flexible_before, flexible_after;
};

Row RunRow(const std::string& scenario, const std::string& sets) {
  return {Run(scenario, sets + " --set crane.structure=rigid" + kUncompensated),
          Run(scenario, sets + kUncompensated), Run(scenario, sets)};
}

TEST(BoomDeflectionCrane, DobAnccOnTheSineClosesTheFlexibleGap) {
  const Row r = RunRow("scenarios/crane_sine.toml", "");
  // With dob_ancc's observer bound (docs/dob-ancc.md §11, on by default) and the equilibrium
  // start (docs/crane.md); before both: 25.90, 36.89, 25.96 mm and σ 0.99205.
  EXPECT_NEAR(MaxError_mm(r.rigid), 24.11, 0.5);
  EXPECT_NEAR(MaxError_mm(r.flexible_before), 34.22, 0.5);
  EXPECT_NEAR(MaxError_mm(r.flexible_after), 23.39, 0.5);
  // The gap rigid → flexible (10.1 mm) shrinks to under a tenth (measured −0.72 mm).
  EXPECT_LT(MaxError_mm(r.flexible_after) - MaxError_mm(r.rigid),
            0.1 * (MaxError_mm(r.flexible_before) - MaxError_mm(r.rigid)));
  EXPECT_NEAR(SigmaEfficiency(r.flexible_after), 0.99374, 2e-4);
  EXPECT_GT(SigmaEfficiency(r.flexible_after), SigmaEfficiency(r.flexible_before));
}

TEST(BoomDeflectionCrane, DobAnccPlusMeetsTheTargetsWithMarginOnTheRealisticSine) {
  const Row r = RunRow("scenarios/crane_realistic_sine.toml", "");
  // Rigid 11.72 mm with the valve identification (docs/dob-ancc-plus.md §10; 10.76 without).
  EXPECT_NEAR(MaxError_mm(r.rigid), 11.72, 0.5);
  EXPECT_NEAR(MaxError_mm(r.flexible_before), 18.76, 0.5);
  EXPECT_NEAR(MaxError_mm(r.flexible_after), 10.63, 0.5);
  // The 8.0 mm gap closes: the flexible crane tracks as well as the rigid one (10.63 mm).
  EXPECT_LE(MaxError_mm(r.flexible_after), MaxError_mm(r.rigid) + 0.5);
  EXPECT_NEAR(SigmaEfficiency(r.flexible_after), 0.99706, 2e-4);
  for (const auto* s : {&r.rigid, &r.flexible_before, &r.flexible_after}) {
    EXPECT_EQ(s->at("event_counts").at("end_stop").get<int>(), 0);
    EXPECT_EQ(s->at("event_counts").at("fault_detected").get<int>(), 0);
  }
}

// The realistic PID in sea state 4 (docs/crane.md "Damping the axial mode"): its error on the
// flexible crane was the first axial mode (0.43 Hz) ringing, which the load cell's damping term
// (BD3, controller.pid.axial_*) removes. Measured with the stroke shaper's hysteresis, hold and
// gated braking (docs/stroke-management.md §3) and its same-instant rejoin gap ("Independent of
// the sample period") and the equilibrium start (docs/crane.md): flexible without it 236.7 mm;
// with it flexible 168.4, rigid 155.6: the flexible crane 8.2 % above the rigid one (before the
// equilibrium start 255.4, 165.9 and 157.3 mm; before the same-instant gap 232.2, 167.8 and
// 152.4 mm, 10.1 %; before the hysteresis 166.9 against 155.7 mm), asserted as within 12 %.
TEST(BoomDeflectionCrane, AxialDampingBringsTheRealisticPidInSeaState4WithinTwelvePercentOfRigid) {
  const std::string scenario = "scenarios/crane_realistic_sea_state4.toml";
  const std::string pid = " --set controller.type=pid";
  const char kNoDamping[] = " --set controller.pid.axial_damping_N_s_per_m=0";
  const nlohmann::json rigid =
      ::Run(scenario, pid + " --set crane.structure=rigid" + kUncompensated);
  const nlohmann::json before = ::Run(scenario, pid + kNoDamping);
  const nlohmann::json after = ::Run(scenario, pid);
  EXPECT_NEAR(MaxError_mm(rigid), 155.57, 0.5);
  EXPECT_NEAR(MaxError_mm(before), 236.72, 0.5);
  EXPECT_NEAR(MaxError_mm(after), 168.37, 0.5);
  EXPECT_LT(MaxError_mm(after), 1.12 * MaxError_mm(rigid));
  EXPECT_NEAR(SigmaEfficiency(after), 0.90003, 2e-4);
  EXPECT_GT(SigmaEfficiency(after), SigmaEfficiency(before) + 0.05);
  EXPECT_EQ(after.at("event_counts").at("end_stop").get<int>(), 0);
}

// The splash-zone lowering (docs/hydro.md "Why the flexible crane's submerged and hold errors
// are larger"): the compensation with the load cell behind a 2 s low-pass removes the buoyancy's
// unloading of the boom (a −40 mm mean) and its inertial flexure. Submerged and hold RMS errors
// 46.0 and 42.1 mm without it, 21.5 and 18.2 with it (rigid crane 8.9 and 5.8), ±0.5 mm.
TEST(BoomDeflectionCrane, SplashZoneLoweringHalvesTheSubmergedAndHoldErrors) {
  const std::string scenario = "scenarios/crane_splash_zone.toml";
  auto rms_mm = [](const nlohmann::json& s, const char* phase) {
    return 1e3 * s.at("phases").at(phase).at("rms_tracking_error_m").get<double>();
  };
  const nlohmann::json before = ::Run(scenario, kUncompensated);
  const nlohmann::json after = ::Run(scenario, "");
  EXPECT_NEAR(rms_mm(before, "submerged"), 45.99, 0.5);
  EXPECT_NEAR(rms_mm(before, "hold"), 42.08, 0.5);
  EXPECT_NEAR(rms_mm(after, "submerged"), 21.48, 0.5);
  EXPECT_NEAR(rms_mm(after, "hold"), 18.16, 0.5);
  EXPECT_NEAR(after.at("compensation_efficiency").get<double>(), 0.94384, 2e-4);
  EXPECT_EQ(after.at("event_counts").at("slack_sling").get<int>(), 0);
  EXPECT_EQ(after.at("event_counts").at("snap_load").get<int>(), 0);
}

}  // namespace

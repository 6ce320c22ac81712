// Stroke management end to end (issue 17 part 6, docs/stroke-management.md): crane_sea_state4
// pinned at heading 150°, seed 1, 600 s, where the tip's largest wave group (6.96 m p2p against
// the 7 m stroke) drove DOB-ANCC into its end stop. With the shaper (the default) there is no
// end-stop event on the rigid or the flexible crane; with it switched off the stop is hit. The
// stroke_limited intervals are in summary.json: their events carry start, end and the payload
// heave, and the summary's totals agree with them. About 4 s of CPU per run.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/app/run_summary.h"

namespace {

namespace fs = std::filesystem;

const char kPinned[] =
    "--set sea.heading_deg=150 --set seed=1 --set run.duration_s=600 --set sea.Hs_m=2.5 "
    "--set controller.type=dob_ancc ";

nlohmann::json RunScenario(const std::string& scenario, const std::string& sets) {
  return ahcsim::cli_test::RunSummary(scenario, sets, "stroke");
}

nlohmann::json RunPinned(const std::string& sets) {
  return RunScenario("scenarios/crane_sea_state4.toml", kPinned + sets);
}

int Count(const nlohmann::json& s, const char* type) {
  return s.at("event_counts").at(type).get<int>();
}

TEST(StrokeLimit, NoEndStopOnThePinnedSeaState4AndTheStopWithoutIt) {
  const nlohmann::json rigid = RunPinned("--set crane.structure=rigid");
  const nlohmann::json flexible = RunPinned("--set crane.structure=flexible");
  const nlohmann::json off =
      RunPinned("--set crane.structure=rigid --set controller.stroke_limit.enabled=false");
  for (const auto* s : {&rigid, &flexible, &off}) ASSERT_TRUE(s->at("complete").get<bool>());
  EXPECT_EQ(Count(rigid, "end_stop"), 0);
  EXPECT_EQ(Count(flexible, "end_stop"), 0);
  EXPECT_GE(Count(off, "end_stop"), 1);  // the case needs it: 1 hit without the shaper
  EXPECT_EQ(Count(off, "stroke_limited"), 0);
  EXPECT_EQ(off.at("stroke_limited").at("count").get<int>(), 0);
  // The trade, bounded: measured 0.9283 (0.9339 with the stop hit), max error 0.386 m
  // (0.312 m); the payload moves at most 0.5 m p2p while limited.
  EXPECT_GT(rigid.at("compensation_efficiency").get<double>(), 0.92);
  EXPECT_LT(rigid.at("max_tracking_error_m").get<double>(), 0.45);
  for (const auto* s : {&rigid, &flexible}) {
    const nlohmann::json& totals = s->at("stroke_limited");
    EXPECT_GE(totals.at("count").get<int>(), 1);
    EXPECT_EQ(totals.at("count").get<int>(), Count(*s, "stroke_limited"));
    double sum_s = 0, p2p_max = 0;
    int listed = 0;
    for (const nlohmann::json& e : s->at("events")) {
      if (e.at("type") != "stroke_limited") continue;
      ++listed;
      const double start = e.at("time_s").get<double>(), end = e.at("end_s").get<double>();
      EXPECT_GT(end, start);
      EXPECT_FALSE(e.at("open").get<bool>());
      EXPECT_NEAR(e.at("duration_s").get<double>(), end - start, 1e-9);
      sum_s += end - start;
      const double p2p = e.at("payload_heave_p2p_m").get<double>();
      EXPECT_GE(p2p, 0.0);
      EXPECT_LE(p2p, 2.0 * e.at("payload_heave_max_abs_m").get<double>() + 1e-12);
      p2p_max = std::max(p2p_max, p2p);
    }
    EXPECT_EQ(listed, totals.at("count").get<int>());
    // Each interval's total counts its steps (dt = 1 ms); the event spans first to last step.
    EXPECT_NEAR(totals.at("total_s").get<double>(), sum_s, 2e-3 * listed);
    EXPECT_GE(totals.at("payload_heave_p2p_m").get<double>(), p2p_max - 1e-12);
    EXPECT_LT(totals.at("payload_heave_p2p_m").get<double>(), 1.0);
    EXPECT_GT(totals.at("total_s").get<double>(), 1.0);
    EXPECT_LT(totals.at("total_s").get<double>(), 20.0);
  }
}

// The realistic crane sine (3 m, 10 s, docs/stroke-management.md §3), a capacity-limited case
// whose demand passes the 1 m/s² stopping point of the soft limits on every half cycle while it
// stays inside them. The braking from the measured stroke (S6, S7) without the demand's overrun
// gate took the lagging PID's error away there: over 120 s PID rigid 0.489 → 0.877 m max error,
// σ-efficiency 0.919 → 0.825, 75 of 120 s limited. Cut to 60 s (metrics from 20 s), each value
// in a band of ±4 % (max error) and ±0.004 (σ-efficiency) about the measured one; with the gate
// let through (overrun_decel_m_per_s2 = 0.5) PID rigid measures 0.786 m and 0.820, ten times
// outside. About 2 s of CPU per run. Re-measured 2026-12-22 after the same-instant rejoin gap
// (docs/stroke-management.md "Independent of the sample period"): dob_ancc flexible moved from
// 0.816 m, 0.8643 to 0.969 m, 0.9077 (shorter intervals: 18.0 s limited of 60 -> 12.0 s), the
// others by less than their bands. Re-measured again after the equilibrium start (docs/crane.md):
// dob_ancc rigid 0.639 m, 0.9053 -> 0.624 m, 0.9053 and flexible 0.969 m, 0.9077 -> 0.829 m,
// 0.8636, PID within 3 %. With dob_ancc's observer bound (docs/dob-ancc.md §11, off by default)
// dob_ancc measures 0.179 m, 0.9675 (rigid) and 0.188 m, 0.9612 (flexible).
struct SineCase {
  const char* controller;
  const char* structure;
  double max_error_m, efficiency_rms;  // measured (60 s)
};

TEST(StrokeLimit, RealisticCraneSineKeepsItsTracking) {
  for (const SineCase& c :
       {SineCase{"pid", "rigid", 0.2982, 0.9302}, SineCase{"pid", "flexible", 0.2575, 0.9403},
        SineCase{"dob_ancc", "rigid", 0.6243, 0.9053},
        SineCase{"dob_ancc", "flexible", 0.8293, 0.8636}}) {
    SCOPED_TRACE(std::string(c.controller) + " " + c.structure);
    const nlohmann::json s =
        RunScenario("scenarios/crane_realistic_sine.toml",
                    std::string("--set run.duration_s=60 --set controller.type=") + c.controller +
                        " --set crane.structure=" + c.structure);
    ASSERT_TRUE(s.at("complete").get<bool>());
    EXPECT_EQ(Count(s, "end_stop"), 0);
    EXPECT_EQ(Count(s, "fault_detected"), 0);
    EXPECT_NEAR(s.at("max_tracking_error_m").get<double>(), c.max_error_m, 0.04 * c.max_error_m);
    EXPECT_NEAR(s.at("compensation_efficiency_rms").get<double>(), c.efficiency_rms, 0.004);
    std::printf("%s %s: max error %.4f m, efficiency (rms) %.4f, limited %d intervals %.1f s\n",
                c.controller, c.structure, s.at("max_tracking_error_m").get<double>(),
                s.at("compensation_efficiency_rms").get<double>(),
                s.at("stroke_limited").at("count").get<int>(),
                s.at("stroke_limited").at("total_s").get<double>());
  }
}

}  // namespace

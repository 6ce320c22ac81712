// Significant heave (src/metrics/metrics.h): 4σ of the crane-tip and the payload heave over the
// metrics window, about the window mean.
#include <gtest/gtest.h>

#include <cmath>

#include "app/build.h"
#include "app/sweep_case.h"
#include "metrics/metrics.h"

namespace {

using ahcsim::StepRecord;

constexpr double kPi = 3.14159265358979323846;

class SignificantHeave : public ::testing::Test {
 protected:
  SignificantHeave()
      : registry_(ahcsim::MakeDefaultRegistry()),
        sim_(registry_, ahcsim::BuildSimulationConfig(
                            ahcsim::LoadScenarioFile("scenarios/bench_spool_sine.toml", {}))) {}

  StepRecord Record(double t_s, double tip_m, double payload_m) const {
    StepRecord r;
    r.time_s = t_s;
    r.heave.x_m = tip_m;
    r.payload_z_m = payload_m;
    r.plugin_signals.assign(sim_.plugin_signal_specs().size(), 0.0);
    r.plugin_signals[sim_.signal_index("P_i_Pa")] = 5e6;
    r.plugin_signals[sim_.signal_index("P_o_Pa")] = 5e6;
    return r;
  }

  ahcsim::PluginRegistry registry_;
  ahcsim::Simulation sim_;
};

// Over whole periods sampled evenly, Σ sin² = N/2 exactly, so 4σ = 4a/√2 = 2√2·a up to
// round-off; the offsets (a tip 12 m up, a payload 30 m deep) must not enter. Samples before
// metrics.settle_s, here 10× larger, must not count either.
TEST_F(SignificantHeave, SineOfAmplitudeAIsTwoRootTwoA) {
  constexpr double kSettle_s = 1.0, kDt_s = 0.001, kTip_m = 3.0, kPayload_m = 0.25;
  constexpr int kPerPeriod = 1000, kPeriods = 5;
  ahcsim::MetricsAccumulator metrics(sim_, kSettle_s, 1.0);
  for (int i = 0; i < 1000; ++i) metrics.Add(Record(i * kDt_s, 30.0 * (i % 2), -300.0 * (i % 2)));
  for (int i = 0; i < kPerPeriod * kPeriods; ++i) {
    const double phase = 2 * kPi * i / kPerPeriod;
    metrics.Add(Record(kSettle_s + i * kDt_s, 12.0 + kTip_m * std::sin(phase),
                       -30.0 + kPayload_m * std::cos(phase + 0.3)));
  }
  const ahcsim::Metrics m = metrics.Result();
  ASSERT_EQ(m.samples, kPerPeriod * kPeriods);
  EXPECT_NEAR(m.tip_heave_significant_m, 2 * std::sqrt(2.0) * kTip_m, 1e-12 * kTip_m);
  EXPECT_NEAR(m.payload_heave_significant_m, 2 * std::sqrt(2.0) * kPayload_m, 1e-11 * kPayload_m);
}

TEST_F(SignificantHeave, ConstantHeaveIsZero) {
  ahcsim::MetricsAccumulator metrics(sim_, 0.0, 1.0);
  for (int i = 0; i < 100; ++i) metrics.Add(Record(i * 0.001, 7.5, -30.0));
  const ahcsim::Metrics m = metrics.Result();
  EXPECT_EQ(m.tip_heave_significant_m, 0.0);
  EXPECT_EQ(m.payload_heave_significant_m, 0.0);
}

// The study's 1-DOF sine (3 m, 10 s) through a whole run: summary.json carries both values. The
// window t = 20..40 s is two periods sampled at 1 kHz, plus the sample at 40 s (the window's
// both ends count), which moves σ² by at most a²/N, N = 20 001: σ within 1/(2N) = 2.5e-5
// relative, tolerance 5e-5. The σ-efficiency is 1 − Hs_payload / Hs_tip by definition.
TEST(SignificantHeaveRun, PaperSineTipHeaveIsTwoRootTwoTimesThreeMetres) {
  const ahcsim::Scenario s =
      ahcsim::LoadScenarioFile("scenarios/paper_sine_dob_ancc.toml", {"run.duration_s=40"});
  const std::optional<ahcsim::CaseResult> r = ahcsim::RunSweepCase(s, "", nullptr);
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, "ok") << r->error;
  const double tip = r->summary.at("tip_heave_significant_m").get<double>();
  const double payload = r->summary.at("payload_heave_significant_m").get<double>();
  const double expected = 2 * std::sqrt(2.0) * 3.0;
  EXPECT_NEAR(tip, expected, 5e-5 * expected);
  // DOB-ANCC keeps the payload within about 12 mm peak to peak here (README): 4σ well below it.
  EXPECT_GT(payload, 0.0);
  EXPECT_LT(payload, r->summary.at("payload_heave_p2p_m").get<double>() * 2.0);
  EXPECT_NEAR(r->summary.at("compensation_efficiency_rms").get<double>(), 1.0 - payload / tip,
              1e-12);
}

}  // namespace

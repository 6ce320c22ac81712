// The load-time time-step limits of plugins/hydraulic/timestep_limit.h: the oil spring's
// natural frequency against closed form, and which limit a too-coarse step crosses.
#include "plugins/hydraulic/timestep_limit.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/plugins/hydraulic/benchmark_params.h"

namespace ahcsim::hydraulic {
namespace {

// Benchmark parameters (docs/benchmark.md §3), second-order spool at 15 Hz / ζ = 0.7.
CylinderParams Benchmark() {
  CylinderParams p = BenchmarkGeometry();
  p.C_ip_m3_per_s_Pa = 2.5e-12;
  p.spool = SpoolDynamics::kSecondOrder;
  p.spool_natural_frequency_rad_per_s = 2 * M_PI * 15;
  p.spool_damping_ratio = 0.7;
  p.spool_time_constant_s = 0.01;
  return p;
}

TEST(TimestepLimit, OilSpringFrequencyIsTheClosedForm) {
  const CylinderParams p = Benchmark();
  // Mid-stroke: V_i = 1.15e-2 + 1.113e-2·3.5, V_o = 0.57e-3 + 5.6e-3·3.5 (eq. C2.2).
  const double V_i = 1.15e-2 + 1.113e-2 * 3.5, V_o = 0.57e-3 + 5.6e-3 * 3.5;
  const double k_h = 1.4e9 * (1.113e-2 * 1.113e-2 / V_i + 5.6e-3 * 5.6e-3 / V_o);
  // Same arithmetic in another order: equal to rounding.
  EXPECT_NEAR(OilSpringFrequency_rad_per_s(p, 0.0, 5e4), std::sqrt(k_h / 5e4), 1e-12);
  EXPECT_NEAR(OilSpringFrequency_rad_per_s(p, 0.0, 5e4), 10.60, 0.01);  // the 50 t benchmark
}

TEST(TimestepLimit, TheBenchmarkAtTheLargestAllowedStepIsAccepted) {
  // 50 t at 10 ms: ω_h·dt = 0.106, spool λ·dt = 1.6 within 200 substeps.
  EXPECT_EQ(TimestepProblem(Benchmark(), 0.0, 5e4, 0.01), "");
}

TEST(TimestepLimit, ALightMassCrossesTheOilSpringLimit) {
  const CylinderParams p = Benchmark();
  const double dt_max = MaxStableTimestep_s(p, 0.0, 1.0);
  EXPECT_NEAR(dt_max * OilSpringFrequency_rad_per_s(p, 0.0, 1.0), kMaxOilSpringPhase, 1e-12);
  EXPECT_EQ(TimestepProblem(p, 0.0, 1.0, 0.999 * dt_max), "");
  const std::string problem = TimestepProblem(p, 0.0, 1.0, 1.001 * dt_max);
  EXPECT_NE(problem.find("oil spring's ω_h·dt"), std::string::npos) << problem;
  EXPECT_NE(problem.find("(valid: (0, "), std::string::npos) << problem;
}

TEST(TimestepLimit, AFastSpoolCrossesTheSubstepLimit) {
  CylinderParams p = Benchmark();
  p.spool_natural_frequency_rad_per_s = 2 * M_PI * 1e4;
  p.max_substeps = 10;
  // λ = ω (ζ + 1) for ζ < 1, as ChooseSubsteps bounds it.
  EXPECT_NEAR(FluidParameterEigenvalue_per_s(p, 0.0), 2 * M_PI * 1e4 * 1.7, 1e-6);
  const std::string problem = TimestepProblem(p, 0.0, 5e4, 1e-3);
  EXPECT_NE(problem.find("max_substeps = 10"), std::string::npos) << problem;
  EXPECT_EQ(TimestepProblem(p, 0.0, 5e4, 0.999 * MaxStableTimestep_s(p, 0.0, 5e4)), "");
}

}  // namespace
}  // namespace ahcsim::hydraulic

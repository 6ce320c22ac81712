// The orifice's regularised square root evaluates (Δ² + δ²)^¼ as √√(Δ² + δ²) instead of
// std::pow: within 4 ulp of the pow form over the whole operating range (two correctly rounded
// square roots against pow's < 1 ulp), and the slope's s^1.25 as s·√√s the same.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "plugins/hydraulic/valve.h"

namespace ahcsim::hydraulic {
namespace {

constexpr double kUlp = std::numeric_limits<double>::epsilon();

TEST(ValvePower, QuarterPowersMatchPowWithin4Ulp) {
  const double delta = 1e4;  // the default valve_laminar_dp_Pa
  double worst = 0;
  for (double dp = -4e7; dp <= 4e7; dp += 9973.0) {
    const double s = dp * dp + delta * delta;
    const double root = dp / std::pow(s, 0.25);
    const double slope = (0.5 * dp * dp + delta * delta) / std::pow(s, 1.25);
    if (root != 0.0)
      worst = std::max(worst, std::abs(RegularisedSqrt(dp, delta) - root) / std::abs(root));
    worst = std::max(worst, std::abs(RegularisedSqrtSlope(dp, delta) - slope) / slope);
  }
  EXPECT_LE(worst, 4 * kUlp);
}

TEST(ValvePower, FlowRatesAreTheFlowsWithoutSlopes) {
  const ValveParams p{21e6, 0.0, 7.3e-6, 1e4};
  for (double x_v : {-0.7, -0.01, 0.0, 0.3, 1.0}) {
    const ValveFlows all = ComputeValveFlows(x_v, 8e6, 5e6, p);
    const ValveFlows rates = ComputeValveFlowRates(x_v, 8e6, 5e6, p);
    EXPECT_EQ(all.Q_i_m3_per_s, rates.Q_i_m3_per_s);
    EXPECT_EQ(all.Q_o_m3_per_s, rates.Q_o_m3_per_s);
    EXPECT_EQ(all.Q_supply_m3_per_s, rates.Q_supply_m3_per_s);
    EXPECT_EQ(rates.dQi_dPi, 0.0);
  }
  // Slopes: ∂Q_i/∂P_i < 0 with the spool open to supply, and by finite differences.
  const double h = 1.0;
  const ValveFlows f = ComputeValveFlows(0.4, 8e6, 5e6, p);
  const double fd = (ComputeValveFlows(0.4, 8e6 + h, 5e6, p).Q_i_m3_per_s -
                     ComputeValveFlows(0.4, 8e6 - h, 5e6, p).Q_i_m3_per_s) /
                    (2 * h);
  EXPECT_LT(f.dQi_dPi, 0.0);
  EXPECT_NEAR(f.dQi_dPi, fd, 1e-6 * std::abs(fd));  // central difference, h = 1 Pa of 13 MPa
}

}  // namespace
}  // namespace ahcsim::hydraulic

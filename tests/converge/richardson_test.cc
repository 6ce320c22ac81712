// Observed order and Richardson extrapolation (src/converge/richardson.h, eqs. C1-C3) on
// sequences m(h) = m* + C·h^p whose order is known exactly.
#include "converge/richardson.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ahcsim::converge {
namespace {

double Model(double h, double p) {
  return 3.0 + 0.5 * std::pow(h, p);
}

TEST(Richardson, RecoversFirstAndSecondOrderAtHalvedSteps) {
  for (const double p : {1.0, 2.0, 4.0}) {
    const double h_a = 0.1, h_b = 0.05, h_c = 0.025;
    const OrderEstimate e =
        EstimateOrder(h_a, h_b, h_c, Model(h_a, p), Model(h_b, p), Model(h_c, p));
    ASSERT_TRUE(e.order) << e.note;
    EXPECT_NEAR(*e.order, p, 1e-6 * p) << p;
    // The extrapolation removes the C·h^p term: m* = 3 to rounding of 3 + 0.5·h^p.
    EXPECT_NEAR(*e.extrapolated, 3.0, 1e-12) << p;
  }
}

TEST(Richardson, RecoversTheOrderForStepRatiosThatAreNotConstant) {
  // Factors 1, 2, 3 (h = 1, 1/2, 1/3): (C1) has no closed form, bisection solves it.
  const double p = 1.5, h_a = 1.0, h_b = 0.5, h_c = 1.0 / 3.0;
  const OrderEstimate e = EstimateOrder(h_a, h_b, h_c, Model(h_a, p), Model(h_b, p), Model(h_c, p));
  ASSERT_TRUE(e.order) << e.note;
  EXPECT_NEAR(*e.order, p, 1e-8);
  EXPECT_NEAR(*e.extrapolated, 3.0, 1e-9);
}

TEST(Richardson, ChangesOfOppositeSignGiveNoOrder) {
  const OrderEstimate e = EstimateOrder(1, 0.5, 0.25, 1.0, 1.1, 1.05);
  EXPECT_FALSE(e.order);
  EXPECT_FALSE(e.extrapolated);
  EXPECT_NE(e.note.find("sign"), std::string::npos) << e.note;
}

TEST(Richardson, AChangeAtRoundingLevelIsConvergedNotAnOrder) {
  const OrderEstimate e = EstimateOrder(1, 0.5, 0.25, 2.0, 2.0 + 1e-9, 2.0 + 1e-9);
  EXPECT_FALSE(e.order);
  EXPECT_EQ(e.note, "converged to rounding");
}

TEST(Richardson, AnOrderBeyondTwentyIsRefused) {
  // (m_a − m_b)/(m_b − m_c) = 2^30 at halved steps: p = 30.
  const OrderEstimate e =
      EstimateOrder(1, 0.5, 0.25, 1.0 + std::pow(2.0, 30) * 1e-6, 1.0 + 1e-6, 1.0);
  EXPECT_FALSE(e.order);
  EXPECT_NE(e.note.find("(0, 20]"), std::string::npos) << e.note;
}

}  // namespace
}  // namespace ahcsim::converge

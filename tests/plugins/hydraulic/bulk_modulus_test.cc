// The effective bulk modulus of oil with entrained air (eq. H7, docs/hydraulics.md "Effective
// bulk modulus"): closed-form limits, and the pressure it lets a sealed chamber reach.
#include <gtest/gtest.h>

#include <cmath>

#include "plugins/hydraulic/cylinder_model.h"

namespace ahcsim::hydraulic {
namespace {

CylinderParams Oil(double air_fraction) {
  CylinderParams p{};
  p.beta_Pa = 1.4e9;
  p.air_fraction = air_fraction;
  p.air_polytropic_n = 1.4;
  p.vapour_pressure_Pa = 2e3;
  return p;
}

TEST(BulkModulus, WithoutAirItIsTheOilsAtEveryPressure) {
  for (double P : {1e3, 1e5, 1e7, 3e7}) EXPECT_EQ(EffectiveBulkModulus_Pa(P, Oil(0.0)), 1.4e9);
}

TEST(BulkModulus, AtAtmosphereItIsTheSeriesOfOilAndAir) {
  // r = 1 at P_atm: 1/β_e = (1 − X)/β_oil + X/(n·P_atm), the Wood/series limit. Rounding only.
  const double X = 0.005, P = 101325.0;
  const double expected = 1.0 / ((1 - X) / 1.4e9 + X / (1.4 * P));
  EXPECT_NEAR(EffectiveBulkModulus_Pa(P, Oil(X)) / expected, 1.0, 1e-12);
}

TEST(BulkModulus, AtLowPressureTheAirsComplianceDominates) {
  // At 5 kPa the air term X·r/(n·P) is 8600× the oil's (1 − X)/β_oil, so
  // β_e = n·P·(1 − X + X·r)/(X·r) to 2e-4, about 1/8000 of β_oil: the chamber is soft and its
  // pressure decays exponentially instead of crossing zero. And β_e/(n·P) → 1 as P → 0.
  const double X = 0.005, n = 1.4;
  for (double P : {5e3, 2e4}) {
    const double r = std::pow(101325.0 / P, 1.0 / n);
    const double air_only = n * P * (1 - X + X * r) / (X * r);
    EXPECT_NEAR(EffectiveBulkModulus_Pa(P, Oil(X)) / air_only, 1.0, 2e-3) << P;
  }
  EXPECT_LT(EffectiveBulkModulus_Pa(5e3, Oil(X)), 1.4e9 / 5000);
  CylinderParams tiny_floor = Oil(X);
  tiny_floor.vapour_pressure_Pa = 1e-6;
  EXPECT_NEAR(EffectiveBulkModulus_Pa(1e-3, tiny_floor) / (n * 1e-3), 1.0, 1e-3);
}

TEST(BulkModulus, AtHighPressureTheAirIsCompressedAway) {
  // 25 MPa: X·r = 0.005·(101325/25e6)^(1/1.4) = 1.0e-4; β_e within 1.5 % of β_oil.
  EXPECT_NEAR(EffectiveBulkModulus_Pa(25e6, Oil(0.005)) / 1.4e9, 1.0, 0.015);
  EXPECT_LT(EffectiveBulkModulus_Pa(25e6, Oil(0.005)), 1.4e9);
}

TEST(BulkModulus, MonotonicInPressure) {
  double previous = 0;
  for (double P = 2e3; P < 4e7; P *= 1.3) {
    const double beta = EffectiveBulkModulus_Pa(P, Oil(0.01));
    EXPECT_GT(beta, previous) << P;
    previous = beta;
  }
}

TEST(BulkModulus, TheStageSeriesMatchesPowToRounding) {
  // The RK4 stages take r from the substep start's by the binomial series (AirRatioNear): its
  // truncation is below 5.6e-17 of r, Horner's rounding a few ulp. Against `pow` over the whole
  // series range of δ, both exponent bounds and four decades of pressure: 1e-15 of r (4.5 ulp;
  // measured up to 2.5 ulp, `pow` itself and the ratio round too), and β_e (which r enters
  // weighted by X < 1) to the same bound. δ = 0 is the anchor's r exactly.
  for (double n : {1.0, 1.4, 2.0}) {
    CylinderParams p = Oil(0.01);
    p.air_polytropic_n = n;
    for (double P0 : {5e3, 1e5, 2.3e6, 3e7}) {
      const AirRatio anchor = AirRatioAt(P0, p);
      EXPECT_EQ(AirRatioNear(P0, anchor, p).r, anchor.r);
      EXPECT_EQ(BulkModulusNear_Pa(P0, anchor, p), EffectiveBulkModulus_Pa(P0, p));
      for (double delta = -kAirSeriesMaxRelChange; delta <= kAirSeriesMaxRelChange;
           delta += kAirSeriesMaxRelChange / 50) {
        const double P = P0 * (1 + delta);
        const double exact = AirRatioAt(P, p).r;
        EXPECT_NEAR(AirRatioNear(P, anchor, p).r / exact, 1.0, 1e-15)
            << n << " " << P0 << " " << delta;
        EXPECT_NEAR(BulkModulusNear_Pa(P, anchor, p) / EffectiveBulkModulus_Pa(P, p), 1.0, 1e-15)
            << n << " " << P0 << " " << delta;
      }
    }
  }
}

TEST(BulkModulus, BeyondTheSeriesRangeItIsPow) {
  // A stage that moved a pressure by more than 1/64 (or to the vapour floor) takes `pow`: the
  // same bits as the direct evaluation.
  const CylinderParams p = Oil(0.005);
  const AirRatio anchor = AirRatioAt(1e6, p);
  for (double P : {1.02e6, 0.97e6, 1e3, 5e7})
    EXPECT_EQ(BulkModulusNear_Pa(P, anchor, p), EffectiveBulkModulus_Pa(P, p)) << P;
}

}  // namespace
}  // namespace ahcsim::hydraulic

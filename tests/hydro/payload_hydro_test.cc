#include "hydro/payload_hydro.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/cosim/zero_crossings.h"

namespace ahcsim::hydro {
namespace {

constexpr double kRho = 1025.0;
constexpr double kG = 9.81;
constexpr double kPi = std::numbers::pi;

WaterState StillWater() {
  return {0.0, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, kRho};
}

PayloadKinematics AtRest(double z_m) {
  return {{1.0, -2.0, z_m}, {0.0, 0.0, 0.0}};
}

// A 4 m × 4 m × 0.4 m box of 3 t (mean density 469 kg/m³): floats at a 0.183 m draft.
PayloadHydroConfig FloatingBox() {
  PayloadHydroConfig c;
  c.mass_kg = 3000.0;
  c.added_mass_coupling = AddedMassCoupling::kCallerAddsMass;  // m_a ≫ m for a floating slab
  // A floating body oscillates about its draft: the entry-impact model (the momentum of the
  // growing added mass, lost on every downstroke) is not a law for it, and the closed-form
  // periods below exclude it.
  c.slamming = false;
  return c;
}

// (f, bracket) => root by bisection to |b − a| < tol.
double Bisect(const std::function<double(double)>& f, double a, double b, double tol) {
  double fa = f(a);
  while (b - a > tol) {
    const double m = 0.5 * (a + b);
    const double fm = f(m);
    if ((fm > 0.0) == (fa > 0.0)) {
      a = m;
      fa = fm;
    } else {
      b = m;
    }
  }
  return 0.5 * (a + b);
}

// (samples, dt) => mean period between upward zero crossings (linear interpolation).
double MeanPeriod(const std::vector<double>& x, double dt_s) {
  return ahcsim::oscillation::MeanPeriod_s(ahcsim::oscillation::UpwardCrossings_s(x, dt_s));
}

TEST(PayloadHydroTest, DefaultsAreTheStudyModule) {
  const PayloadHydro hydro(PayloadHydroConfig{});
  EXPECT_DOUBLE_EQ(hydro.waterplane_area_m2(), 16.0);
  EXPECT_DOUBLE_EQ(hydro.config().projected_area_z_m2, 16.0);
  EXPECT_DOUBLE_EQ(hydro.config().drag_coefficient_z, 1.2);
  // Lagged coupling is admissible: m_a,z = 5.54·1030·6.4 = 36.5 t < 50 t.
  EXPECT_LT(hydro.config().added_mass_coefficient_z * 1030.0 * 6.4, hydro.config().mass_kg);
}

TEST(PayloadHydroTest, BuoyantEquilibriumOfPartlySubmergedBody) {
  const PayloadHydro hydro(FloatingBox());
  const PayloadHydroConfig& c = hydro.config();
  const double weight_N = c.mass_kg * kG;
  // Own hydrostatics: submerged volume of an upright prism = A_wp · wetted height.
  const double a_wp = c.displaced_volume_m3 / c.height_m;
  const auto net_hydrostatic_N = [&](double centre_z_m) {
    const double wetted_m = std::clamp(0.0 - (centre_z_m - 0.5 * c.height_m), 0.0, c.height_m);
    return kRho * kG * a_wp * wetted_m - weight_N;
  };
  const double z_eq = Bisect(net_hydrostatic_N, -c.height_m, c.height_m, 1e-12);
  const double draft_m = 0.5 * c.height_m - z_eq;          // bottom at z_eq − h/2, surface at 0
  EXPECT_NEAR(draft_m, c.mass_kg / (kRho * a_wp), 1e-10);  // 0.1829 m
  std::printf("floating box: draft %.6f m, s = %.4f\n", draft_m, draft_m / c.height_m);

  // The module's net vertical force vanishes there (tolerance 1e-9 of the weight) ...
  const HydroForces f = hydro.Compute(AtRest(z_eq), StillWater());
  EXPECT_NEAR(f.force_N[2] - weight_N, 0.0, 1e-9 * weight_N);
  EXPECT_DOUBLE_EQ(f.force_N[0], 0.0);
  EXPECT_DOUBLE_EQ(f.force_N[1], 0.0);
  EXPECT_NEAR(f.submerged_fraction, draft_m / c.height_m, 1e-12);
  EXPECT_NEAR(f.centre_of_buoyancy_m[2], -0.5 * draft_m, 1e-12);
  // ... and restores around it with the heave stiffness ρ g A_wp (1e-6 relative).
  for (const double dz : {-0.05, -1e-3, 1e-3, 0.05}) {
    const HydroForces g = hydro.Compute(AtRest(z_eq + dz), StillWater());
    const double net_N = g.force_N[2] - weight_N;
    EXPECT_LT(net_N * dz, 0.0) << "dz = " << dz;
    EXPECT_NEAR(net_N, -kRho * kG * a_wp * dz, 1e-6 * kRho * kG * a_wp * std::abs(dz));
  }
}

TEST(PayloadHydroTest, FullySubmergedBuoyancyIsRhoGV) {
  const PayloadHydro hydro(PayloadHydroConfig{});
  const HydroForces f = hydro.Compute(AtRest(-30.0), StillWater());
  EXPECT_DOUBLE_EQ(f.submerged_fraction, 1.0);
  EXPECT_NEAR(f.buoyancy_N, kRho * kG * 6.4, 1e-9 * kRho * kG * 6.4);
  EXPECT_NEAR(f.force_N[2], kRho * kG * 6.4, 1e-9 * kRho * kG * 6.4);
  EXPECT_DOUBLE_EQ(f.centre_of_buoyancy_m[2], -30.0);
  // Exactly at the point of full submergence (top face at the surface).
  EXPECT_DOUBLE_EQ(hydro.SubmergedFraction(-0.2, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(hydro.SubmergedFraction(0.2, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(hydro.SubmergedFraction(0.0, 0.1), 0.75);  // wave crest 0.1 m above MWL
}

TEST(PayloadHydroTest, NoForceOutOfWater) {
  const PayloadHydro hydro(PayloadHydroConfig{});
  const WaterState water{0.5, {1.0, 0.5, -0.8}, {0.3, -0.2, 0.9}, kRho};
  const PayloadKinematics body{{0.0, 0.0, 0.5 + 0.2 + 1e-9}, {0.4, 0.1, -2.0}};
  const double a_prev[3] = {1.0, 2.0, 3.0};
  for (const HydroForces& f :
       {hydro.Compute(body, water), hydro.ComputeWithLaggedAcceleration(body, water, a_prev)}) {
    EXPECT_EQ(f.submerged_fraction, 0.0);
    EXPECT_EQ(f.buoyancy_N, 0.0);
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(f.force_N[i], 0.0);
      EXPECT_EQ(f.drag_N[i], 0.0);
      EXPECT_EQ(f.inertia_N[i], 0.0);
      EXPECT_EQ(f.added_mass_kg[i], 0.0);
    }
  }
}

TEST(PayloadHydroTest, DragSignAndMagnitudeFollowEquation3) {
  PayloadHydroConfig c;
  c.linear_damping_z_N_s_per_m = 2.0e4;
  c.linear_damping_horizontal_N_s_per_m = 5.0e3;
  const PayloadHydro hydro(c);
  const WaterState water{0.0, {0.3, -0.4, 0.25}, {0.0, 0.0, 0.0}, kRho};
  const double area[3] = {1.6, 1.6, 16.0};
  const double cd[3] = {1.0, 1.0, 1.2};
  const double d[3] = {5.0e3, 5.0e3, 2.0e4};
  for (const double s_expected : {1.0, 0.5}) {
    // s = 0.5: centre at the surface.
    const double z = s_expected == 1.0 ? -10.0 : 0.0;
    const PayloadKinematics body{{0.0, 0.0, z}, {-0.5, 0.2, -1.5}};
    const HydroForces f = hydro.Compute(body, water);
    ASSERT_DOUBLE_EQ(f.submerged_fraction, s_expected);
    for (int i = 0; i < 3; ++i) {
      const double u_r = body.velocity_m_per_s[i] - water.velocity_m_per_s[i];
      const double expected =
          s_expected * (-0.5 * kRho * cd[i] * area[i] * std::abs(u_r) * u_r - d[i] * u_r);
      EXPECT_NEAR(f.drag_N[i], expected, 1e-9 * std::abs(expected)) << "axis " << i;
      EXPECT_LT(f.drag_N[i] * u_r, 0.0) << "drag must oppose the relative velocity, axis " << i;
    }
    // Heave: u_r = −1.75 m/s gives +½·1025·1.2·16·1.75² + 2e4·1.75 = 30 135 + 35 000 N (s = 1).
    if (s_expected == 1.0) {
      EXPECT_NEAR(f.drag_N[2], 30135.0 + 35000.0, 1.0);
    }
  }
}

TEST(PayloadHydroTest, AddedMassAndInertiaScaleWithSubmergedFraction) {
  const PayloadHydro hydro(PayloadHydroConfig{});
  const PayloadHydroConfig& c = hydro.config();
  const WaterState water{0.0, {0.0, 0.0, 0.0}, {0.2, -0.1, 0.6}, kRho};
  const double a_body[3] = {-0.3, 0.05, 1.1};
  const double ca[3] = {c.added_mass_coefficient_horizontal, c.added_mass_coefficient_horizontal,
                        c.added_mass_coefficient_z};
  for (const double s : {0.0, 0.1, 0.25, 0.5, 0.75, 1.0}) {
    const double z = 0.2 - s * 0.4;  // bottom at −s·h
    const PayloadKinematics body{{0.0, 0.0, z}, {0.0, 0.0, 0.0}};
    const HydroForces f = hydro.Compute(body, water);
    const HydroForces lagged = hydro.ComputeWithLaggedAcceleration(body, water, a_body);
    ASSERT_NEAR(f.submerged_fraction, s, 1e-12);
    for (int i = 0; i < 3; ++i) {
      const double m_a = ca[i] * kRho * 6.4 * s;
      EXPECT_NEAR(f.added_mass_kg[i], m_a, 1e-9 * (m_a + 1.0));
      const double a_w = water.acceleration_m_per_s2[i];
      // Compute(): Froude–Krylov + added mass on the water acceleration, (1 + C_a) ρ V s a_w.
      EXPECT_NEAR(f.inertia_N[i], (kRho * 6.4 * s + m_a) * a_w, 1e-6);
      // Lagged: the added-mass reaction −m_a a_body on top.
      EXPECT_NEAR(lagged.inertia_N[i] - f.inertia_N[i], -m_a * a_body[i], 1e-6);
    }
  }
  // Full vertical added mass of the default box: C_a ρ V = 5.54·1025·6.4 = 36 342 kg.
  EXPECT_NEAR(hydro.Compute(AtRest(-5.0), StillWater()).added_mass_kg[2], 36342.4, 0.1);
}

TEST(PayloadHydroTest, FreeDecayHeavePeriodOfFloatingBox) {
  const PayloadHydro hydro(FloatingBox());
  const PayloadHydroConfig& c = hydro.config();
  const double a_wp = hydro.waterplane_area_m2();
  const double draft_m = c.mass_kg / (kRho * a_wp);
  const double z_eq = 0.5 * c.height_m - draft_m;
  const double m_a = hydro.Compute(AtRest(z_eq), StillWater()).added_mass_kg[2];
  const double period_expected_s = 2.0 * kPi * std::sqrt((c.mass_kg + m_a) / (kRho * kG * a_wp));

  // Own RK4 on (z, ż) with the added mass in the inertia: (m + m_a(z)) z̈ = F_z − m g.
  const auto accel = [&](double z, double w) {
    const HydroForces f = hydro.Compute({{0.0, 0.0, z}, {0.0, 0.0, w}}, StillWater());
    return (f.force_N[2] - c.mass_kg * kG) / (c.mass_kg + f.added_mass_kg[2]);
  };
  const double dt = 1e-3;
  double z = z_eq + 0.02, w = 0.0;
  std::vector<double> heave;
  for (int k = 0; k < 30000; ++k) {
    const double k1z = w, k1w = accel(z, w);
    const double k2z = w + 0.5 * dt * k1w, k2w = accel(z + 0.5 * dt * k1z, w + 0.5 * dt * k1w);
    const double k3z = w + 0.5 * dt * k2w, k3w = accel(z + 0.5 * dt * k2z, w + 0.5 * dt * k2w);
    const double k4z = w + dt * k3w, k4w = accel(z + dt * k3z, w + dt * k3w);
    z += dt / 6.0 * (k1z + 2.0 * k2z + 2.0 * k3z + k4z);
    w += dt / 6.0 * (k1w + 2.0 * k2w + 2.0 * k3w + k4w);
    heave.push_back(z - z_eq);
  }
  const double period_s = MeanPeriod(heave, dt);
  std::printf("free decay: period %.4f s, expected %.4f s (m_a = %.0f kg), error %.3f%%\n",
              period_s, period_expected_s, m_a, 100.0 * (period_s / period_expected_s - 1.0));
  EXPECT_NEAR(period_s / period_expected_s, 1.0, 0.02);
  // Drag only dissipates.
  EXPECT_LT(std::abs(heave.back()), 0.02);
}

TEST(PayloadHydroTest, LaggedAddedMassIsStableBelowMassRatioOne) {
  // Fully submerged 50 t module on a test spring; symplectic Euler at 1 ms with the previous
  // step's acceleration in the added-mass reaction: period 2π√((m + m_a)/k).
  const PayloadHydro hydro(PayloadHydroConfig{});
  const double m = hydro.config().mass_kg, k = 1.0e6, dt = 1e-3, z0 = -20.0;
  const double m_a = hydro.Compute(AtRest(z0), StillWater()).added_mass_kg[2];
  const double rest_force_N = m * kG - kRho * kG * 6.4;  // spring pre-load at z0
  double z = z0 + 0.1, w = 0.0, a_prev[3] = {0.0, 0.0, 0.0};
  std::vector<double> heave;
  double peak = 0.0;
  for (int n = 0; n < 20000; ++n) {
    const HydroForces f =
        hydro.ComputeWithLaggedAcceleration({{0.0, 0.0, z}, {0.0, 0.0, w}}, StillWater(), a_prev);
    const double a = (f.force_N[2] + rest_force_N - k * (z - z0) - m * kG) / m;
    w += dt * a;
    z += dt * w;
    a_prev[2] = a;
    heave.push_back(z - z0);
    if (n > 10000) peak = std::max(peak, std::abs(z - z0));
  }
  const double expected_s = 2.0 * kPi * std::sqrt((m + m_a) / k);
  const double period_s = MeanPeriod(heave, dt);
  std::printf("lagged added mass: period %.4f s, expected %.4f s, m_a/m = %.3f\n", period_s,
              expected_s, m_a / m);
  EXPECT_NEAR(period_s / expected_s, 1.0, 0.01);
  EXPECT_LT(peak, 0.1);  // decays under drag, never grows
}

TEST(PayloadHydroTest, FactoryRejectsBadFieldsByName) {
  const auto expect_rejects = [](const std::function<void(PayloadHydroConfig&)>& edit,
                                 const std::string& field) {
    PayloadHydroConfig c;
    edit(c);
    try {
      (void)PayloadHydro::Create(c);
      ADD_FAILURE() << "accepted bad " << field;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  expect_rejects([](auto& c) { c.mass_kg = 0.0; }, "mass_kg");
  expect_rejects([](auto& c) { c.displaced_volume_m3 = -1.0; }, "displaced_volume_m3");
  expect_rejects([](auto& c) { c.height_m = 0.0; }, "height_m");
  expect_rejects([](auto& c) { c.projected_area_z_m2 = NAN; }, "projected_area_z_m2");
  expect_rejects([](auto& c) { c.projected_area_horizontal_m2 = -1.0; },
                 "projected_area_horizontal_m2");
  expect_rejects([](auto& c) { c.drag_coefficient_z = -0.1; }, "drag_coefficient_z");
  expect_rejects([](auto& c) { c.drag_coefficient_horizontal = INFINITY; },
                 "drag_coefficient_horizontal");
  expect_rejects([](auto& c) { c.added_mass_coefficient_z = -1.0; }, "added_mass_coefficient_z");
  expect_rejects([](auto& c) { c.linear_damping_z_N_s_per_m = -1.0; },
                 "linear_damping_z_N_s_per_m");
  expect_rejects([](auto& c) { c.linear_damping_horizontal_N_s_per_m = -1.0; },
                 "linear_damping_horizontal_N_s_per_m");
  expect_rejects([](auto& c) { c.gravity_m_per_s2 = -9.81; }, "gravity_m_per_s2");
  expect_rejects([](auto& c) { c.max_water_density_kg_per_m3 = 0.0; },
                 "max_water_density_kg_per_m3");
  // Lagged coupling with m_a ≥ m is unstable and refused; the same body is fine when the caller
  // adds the added mass.
  expect_rejects([](auto& c) { c.mass_kg = 3000.0; }, "added_mass_coefficient_z");
  expect_rejects([](auto& c) { c.added_mass_coefficient_horizontal = 8.0; },
                 "added_mass_coefficient_horizontal");
  EXPECT_NO_THROW(PayloadHydro{FloatingBox()});
}

}  // namespace
}  // namespace ahcsim::hydro

namespace ahcsim::hydro {
namespace {

// A horizontal circular cylinder along x: radius 1 m, length 10 m, C_a = 1 deep (ρπR²L).
PayloadHydroConfig HorizontalCylinder() {
  PayloadHydroConfig c;
  c.shape = PayloadShape::kHorizontalCylinder;
  c.height_m = 2.0;
  c.displaced_volume_m3 = std::numbers::pi * 1.0 * 10.0;
  c.added_mass_coefficient_z = 1.0;
  c.mass_kg = 1e6;  // heavy: the lagged-coupling check is not what this tests
  c.drag_coefficient_z = 0.0;
  c.drag_coefficient_horizontal = 0.0;
  return c;
}

// von Kármán (1929): a cylinder entering calm water at constant speed V meets the flat-plate
// added mass ρπc²/2 per metre of the wetted half-width c = √(2Rh − h²); the momentum theorem
// gives F = d(m_a V)/dt = ρπ(R − h)V² per metre, C_s = π at first contact. Written here from
// the closed form, not from the module: the module computes (dA33/dh)·ḣ² by a finite
// difference of its added-mass law. Over the entry h ∈ (0, R/2] the force must agree within
// 10 % (the task's band; the two agree to the difference's truncation, about 1e-6).
TEST(PayloadHydroSlamming, HorizontalCylinderMatchesVonKarmanOverTheEntry) {
  const PayloadHydro hydro(HorizontalCylinder());
  constexpr double kR = 1.0, kL = 10.0, kV = 2.0, kDt = 1e-3;
  double worst = 0.0;
  int samples = 0;
  // The body descends at V from first contact; sample every ms until h = R/2.
  for (double t = kDt; kV * t <= 0.5 * kR; t += kDt) {
    const double h = kV * t;
    const PayloadKinematics body{{0.0, 0.0, kR - h}, {0.0, 0.0, -kV}};
    const HydroForces f = hydro.Compute(body, StillWater());
    const double von_karman_N = kRho * kPi * (kR - h) * kV * kV * kL;
    worst = std::max(worst, std::abs(f.slamming_N / von_karman_N - 1.0));
    EXPECT_GT(f.force_N[2], f.buoyancy_N);  // slamming pushes up, on top of buoyancy
    ++samples;
  }
  EXPECT_GE(samples, 200);
  EXPECT_LT(worst, 0.10);
  std::printf("von Karman cylinder entry: worst |F/F_vK - 1| = %.2e over %d samples\n", worst,
              samples);
  // The slamming coefficient at first contact, F/(½ρ·2RL·V²) → π.
  const PayloadKinematics first{{0.0, 0.0, kR - 1e-4}, {0.0, 0.0, -kV}};
  const double cs =
      hydro.Compute(first, StillWater()).slamming_N / (0.5 * kRho * 2.0 * kR * kL * kV * kV);
  EXPECT_NEAR(cs, kPi, 0.01);
}

TEST(PayloadHydroSlamming, NoSlammingOnExitInAirOrWhenDisabled) {
  PayloadHydroConfig c = HorizontalCylinder();
  const PayloadHydro hydro(c);
  const PayloadKinematics rising{{0.0, 0.0, 0.5}, {0.0, 0.0, 2.0}};  // h = 0.5 m, leaving
  EXPECT_EQ(hydro.Compute(rising, StillWater()).slamming_N, 0.0);
  const PayloadKinematics in_air{{0.0, 0.0, 3.0}, {0.0, 0.0, -2.0}};
  EXPECT_EQ(hydro.Compute(in_air, StillWater()).slamming_N, 0.0);
  const PayloadKinematics deep{{0.0, 0.0, -5.0}, {0.0, 0.0, -2.0}};
  EXPECT_EQ(hydro.Compute(deep, StillWater()).slamming_N, 0.0);
  c.slamming = false;
  const PayloadKinematics entering{{0.0, 0.0, 0.5}, {0.0, 0.0, -2.0}};
  EXPECT_EQ(PayloadHydro(c).Compute(entering, StillWater()).slamming_N, 0.0);
  // The box (slab): A33 linear in h, so (dA33/dh) = C_a ρ V / H over the whole entry.
  const PayloadHydro slab{PayloadHydroConfig{}};
  const PayloadKinematics slab_entering{{0.0, 0.0, 0.1}, {0.0, 0.0, -1.0}};
  EXPECT_NEAR(slab.Compute(slab_entering, StillWater()).slamming_N, 5.54 * kRho * 6.4 / 0.4,
              1e-6 * 5.54 * kRho * 6.4 / 0.4);
}

// Buoyancy of the cylinder against the segment area computed here by Simpson's rule over the
// chord width 2√(R² − y²) from the keel to the waterline (independent of the module's closed
// form): 1e-6 relative is the quadrature's accuracy with 20 000 intervals (the integrand's
// square-root ends limit it), far below any modelling error.
TEST(PayloadHydroBuoyancy, HorizontalCylinderIsExactToTheSubmergedSegment) {
  const PayloadHydro hydro(HorizontalCylinder());
  constexpr double kR = 1.0, kL = 10.0;
  for (const double h : {0.05, 0.3, 0.7, 1.0, 1.4, 1.9, 2.0}) {
    const int n = 20000;
    const double a = -kR, b = -kR + h, step = (b - a) / n;
    double area = 0.0;
    for (int i = 0; i <= n; ++i) {
      const double y = a + i * step;
      const double w = 2.0 * std::sqrt(std::max(0.0, kR * kR - y * y));
      area += w * (i == 0 || i == n ? 1.0 : (i % 2 ? 4.0 : 2.0));
    }
    area *= step / 3.0;
    const PayloadKinematics body{{0.0, 0.0, kR - h}, {0.0, 0.0, 0.0}};
    const HydroForces f = hydro.Compute(body, StillWater());
    EXPECT_NEAR(f.buoyancy_N / (kRho * kG * kL * area), 1.0, 1e-5) << "h = " << h;
  }
}

// DNV-RP-N103 4.6.3-4.6.4 as the module applies them: the open frame's added mass exceeds its
// mass (the case the lagged coupling cannot carry), the perforation factor falls from 1 and is
// continuous within 3 % at the 34 % seam of its two formulas.
TEST(PayloadHydroOpenFrame, AddedMassExceedsMassAndPerforationReducesIt) {
  const PayloadHydroConfig c = OpenFrameModule();
  const double added_kg = c.added_mass_coefficient_z * kRho * c.displaced_volume_m3;
  EXPECT_GT(added_kg, 2.0 * c.mass_kg);
  EXPECT_LT(added_kg, 2.5 * c.mass_kg);
  EXPECT_EQ(PerforationReductionFactor(0.0), 1.0);
  EXPECT_EQ(PerforationReductionFactor(5.0), 1.0);
  EXPECT_LT(PerforationReductionFactor(20.0), 0.8);
  EXPECT_NEAR(PerforationReductionFactor(33.999) / PerforationReductionFactor(34.0), 1.0, 0.03);
  for (double p = 0; p < 50; p += 1)
    EXPECT_GE(PerforationReductionFactor(p), PerforationReductionFactor(p + 1)) << p;
  // The solid 4 x 4 x 0.4 m slab reproduces the default C_a,z = 5.54 of docs/hydro.md.
  EXPECT_NEAR(SolidBoxHeaveAddedVolume_m3(4, 4, 0.4) / 6.4, 5.54, 0.005);
  // Lagged coupling with m_a > m is refused; the mass-matrix coupling is accepted.
  PayloadHydroConfig lagged = c;
  lagged.added_mass_coupling = AddedMassCoupling::kLaggedAcceleration;
  EXPECT_THROW(PayloadHydro{lagged}, std::invalid_argument);
  EXPECT_NO_THROW(PayloadHydro{c});
}

}  // namespace
}  // namespace ahcsim::hydro

// VesselMotionStepper against the direct evaluation VesselMotion::At.
#include "vessel/vessel_motion_stepper.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "sea/spectrum.h"
#include "sea/wave_field.h"
#include "vessel/rao.h"

namespace ahcsim {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDt = 1e-3;

const RaoTable& GenericRao() {
  static const RaoTable rao =
      RaoTable::Load(std::string(AHCSIM_SOURCE_DIR) + "/models/rao/generic_100m_cv.csv");
  return rao;
}

// The default scenario's sea: ITTC Hs 2.5 m, T1 8.8 s, 256 components, seed 1, to 150°.
VesselMotion SeaState4(int components = 256) {
  DiscretisationOptions options;
  options.n_components = components;
  const WaveField sea(DiscretiseIttc(2.5, 8.8, 1, options), 150.0 * kPi / 180.0);
  return VesselMotion(GenericRao(), sea, 0.0);
}

// Σ_k |C_kj| ω_k^p: the largest value the DOF's p-th derivative can take, the error scale.
std::vector<double> Scale(const VesselMotion& motion, int p) {
  std::vector<double> s(kNumDof, 0.0);
  for (const auto& t : motion.terms())
    for (int j = 0; j < kNumDof; ++j)
      s[j] += std::hypot(t.re[j], t.im[j]) * std::pow(t.omega_rad_per_s, p);
  return s;
}

struct Errors {
  double x = 0, v = 0, a = 0, v_next = 0;  // max |stepper − At| / scale over the steps
};

// Steps [k_begin, k_end) and compares every step with At (or every `every`-th step).
Errors Compare(const VesselMotion& motion, const VesselMotionStepper& stepper,
               std::vector<double>& state, std::int64_t k_begin, std::int64_t k_end,
               std::int64_t every = 1) {
  const auto s0 = Scale(motion, 0), s1 = Scale(motion, 1), s2 = Scale(motion, 2);
  Errors e;
  for (std::int64_t k = k_begin; k < k_end; ++k) {
    VesselPose pose;
    double next_v[kNumDof];
    stepper.Step(k, state, &pose, next_v);
    if ((k - k_begin) % every != 0 && k + 1 != k_end) continue;
    const VesselPose ref = motion.At(static_cast<double>(k) * kDt);
    const VesselPose ref_next = motion.At(static_cast<double>(k + 1) * kDt);
    const double x[kNumDof] = {pose.position_m[0], pose.position_m[1], pose.position_m[2],
                               pose.euler_rad[0],  pose.euler_rad[1],  pose.euler_rad[2]};
    const double x_ref[kNumDof] = {ref.position_m[0], ref.position_m[1], ref.position_m[2],
                                   ref.euler_rad[0],  ref.euler_rad[1],  ref.euler_rad[2]};
    for (int j = 0; j < kNumDof; ++j) {
      e.x = std::max(e.x, std::abs(x[j] - x_ref[j]) / s0[j]);
      e.v = std::max(e.v, std::abs(pose.velocity[j] - ref.velocity[j]) / s1[j]);
      e.a = std::max(e.a, std::abs(pose.acceleration[j] - ref.acceleration[j]) / s2[j]);
      e.v_next = std::max(e.v_next, std::abs(next_v[j] - ref_next.velocity[j]) / s1[j]);
    }
  }
  return e;
}

// Tolerance 1e-12 of the amplitude scale: within one 1000-step resync interval each rotation by
// the rounded R = e^{iω dt} adds at most ~2 ulp to the phasor (≤ 5e-13 after 1000 steps), and At
// itself rounds ωt to an ulp (< 1e-14 rad for t < 30 s).
TEST(VesselMotionStepper, MatchesDirectEvaluationEveryStep) {
  const VesselMotion motion = SeaState4();
  const VesselMotionStepper stepper(motion, kDt);
  std::vector<double> state(static_cast<std::size_t>(stepper.state_size()), 0.0);
  const Errors e = Compare(motion, stepper, state, 0, 5000);
  std::printf("max error / amplitude scale: x %.2g, v %.2g, a %.2g, v(t+dt) %.2g\n", e.x, e.v, e.a,
              e.v_next);
  EXPECT_LT(e.x, 1e-12);
  EXPECT_LT(e.v, 1e-12);
  EXPECT_LT(e.a, 1e-12);
  EXPECT_LT(e.v_next, 1e-12);
}

// The pose at step k depends on k alone: a stepper started cold at a resync step gives the same
// bits as one that stepped there, and a copied state continues identically.
TEST(VesselMotionStepper, DeterministicAtResyncStepsAndFromCopies) {
  const VesselMotion motion = SeaState4(64);
  const VesselMotionStepper stepper(motion, kDt, 100);
  std::vector<double> running(static_cast<std::size_t>(stepper.state_size()), 0.0);
  VesselPose pose, cold_pose;
  double v[kNumDof], cold_v[kNumDof];
  for (std::int64_t k = 0; k < 300; ++k) stepper.Step(k, running, &pose, v);
  std::vector<double> copy = running;
  std::vector<double> cold(running.size(), 0.0);
  stepper.Step(300, running, &pose, v);
  stepper.Step(300, cold, &cold_pose, cold_v);
  for (int j = 0; j < kNumDof; ++j) {
    EXPECT_EQ(pose.velocity[j], cold_pose.velocity[j]);
    EXPECT_EQ(pose.acceleration[j], cold_pose.acceleration[j]);
    EXPECT_EQ(v[j], cold_v[j]);
  }
  for (int j = 0; j < 3; ++j) {
    EXPECT_EQ(pose.position_m[j], cold_pose.position_m[j]);
    EXPECT_EQ(pose.euler_rad[j], cold_pose.euler_rad[j]);
  }
  VesselPose from_copy;
  double v_copy[kNumDof];
  stepper.Step(300, copy, &from_copy, v_copy);
  for (int j = 0; j < kNumDof; ++j) EXPECT_EQ(v[j], v_copy[j]);
  EXPECT_EQ(copy, running);
}

// Without any resync, a 3 h record at 1 ms (1.08e7 rotations): the rounded rotation drifts the
// phasors linearly, ≤ 1.08e7 × ~2e-16 ≈ 2e-9 of the amplitude, and At's own rounding of ωt at
// t = 3 h is ~4e-12 rad. So the recurrence alone is already within 1e-8 after 3 h; the resync
// every 1000 steps keeps the co-simulation at the 1e-12 of the test above.
TEST(VesselMotionStepper, DriftWithoutResyncOverThreeHoursIsBelow1e8) {
  const VesselMotion motion = SeaState4(4);
  const VesselMotionStepper stepper(motion, kDt, std::numeric_limits<int>::max());
  std::vector<double> state(static_cast<std::size_t>(stepper.state_size()), 0.0);
  const std::int64_t three_hours = 3 * 3600 * 1000;
  const Errors e = Compare(motion, stepper, state, 0, three_hours, 1000000);
  std::printf("no resync, 3 h: x %.2g, v %.2g, a %.2g of the amplitude scale\n", e.x, e.v, e.a);
  EXPECT_LT(e.x, 1e-8);
  EXPECT_LT(e.v, 1e-8);
  EXPECT_LT(e.a, 1e-8);
}

// The co-simulation's blocks: the sea state 4 spectrum reaches ω_max = 4 ω_p ≈ 2.2 rad/s, so
// ChooseBlockSteps gives N = 9 at 1 ms (ω_max·N·dt = 0.020) and 4 at the long storm's 2 ms.
TEST(VesselMotionStepper, ChoosesBlocksFromTheHighestFrequency) {
  const VesselMotion motion = SeaState4();
  EXPECT_EQ(VesselMotionStepper::ChooseBlockSteps(motion, kDt), 9);
  EXPECT_EQ(VesselMotionStepper::ChooseBlockSteps(motion, 2 * kDt), 4);
  EXPECT_EQ(VesselMotionStepper::ChooseBlockSteps(motion, 0.25 * kDt), 16);
  EXPECT_EQ(VesselMotionStepper::ChooseBlockSteps(motion, 0.1), 1);
}

// Quintic Hermite on blocks of H = N·dt: for one harmonic of amplitude A the interpolation
// error is at most A (ωH)⁶/46080 in position, and its derivatives lose one power of ωH each
// (velocity ≲ A ω (ωH)⁵/1000, acceleration ≲ A ω² (ωH)⁴/100 for the bound's constants). At
// ωH ≤ 0.02: 1.4e-15, 3e-12 and 2e-9 of the amplitude scales, plus the 1e-12 of the series.
// So position and velocity stay at the exact stepper's 1e-12; the acceleration (which feeds
// the computed torque's target only through (v(t+dt) − v(t))/dt, itself an O(dt) = 1e-3
// approximation of it, and the MRU signals) within 1e-8.
TEST(VesselMotionStepper, BlocksMatchDirectEvaluationEveryStep) {
  const VesselMotion motion = SeaState4();
  const int n = VesselMotionStepper::ChooseBlockSteps(motion, kDt);
  const VesselMotionStepper stepper(motion, kDt, PhasorSeries::kDefaultResyncSteps, n);
  std::vector<double> state(static_cast<std::size_t>(stepper.state_size()), 0.0);
  const Errors e = Compare(motion, stepper, state, 0, 5000);
  std::printf("blocks of %d: x %.2g, v %.2g, a %.2g, v(t+dt) %.2g\n", n, e.x, e.v, e.a, e.v_next);
  EXPECT_LT(e.x, 1e-12);
  EXPECT_LT(e.v, 1e-12);
  EXPECT_LT(e.a, 1e-8);
  EXPECT_LT(e.v_next, 1e-12);
  // The converge tool's dt/4 level: 16 steps of 0.25 ms (4 ms blocks), the same bound.
  const VesselMotionStepper long_blocks(motion, kDt / 4, PhasorSeries::kDefaultResyncSteps, 16);
  std::vector<double> long_state(static_cast<std::size_t>(long_blocks.state_size()), 0.0);
  double worst_a = 0;
  const auto s2 = Scale(motion, 2);
  for (std::int64_t k = 0; k < 2000; ++k) {
    VesselPose pose;
    double v[kNumDof];
    long_blocks.Step(k, long_state, &pose, v);
    const VesselPose ref = motion.At(static_cast<double>(k) * kDt / 4);
    for (int j = 0; j < kNumDof; ++j)
      worst_a = std::max(worst_a, std::abs(pose.acceleration[j] - ref.acceleration[j]) / s2[j]);
  }
  EXPECT_LT(worst_a, 1e-8);
}

// With blocks the pose at step k still depends on k alone: a stepper started cold at the first
// step of a resync block gives the same bits as one that stepped there, a copy continues.
TEST(VesselMotionStepper, BlocksDeterministicAtResyncBlocksAndFromCopies) {
  const VesselMotion motion = SeaState4(64);
  const int n = 8, resync = 96;  // resync every 12 blocks = 96 steps
  const VesselMotionStepper stepper(motion, kDt, resync, n);
  std::vector<double> running(static_cast<std::size_t>(stepper.state_size()), 0.0);
  VesselPose pose, cold_pose;
  double v[kNumDof], cold_v[kNumDof];
  for (std::int64_t k = 0; k < 288; ++k) stepper.Step(k, running, &pose, v);
  std::vector<double> copy = running;
  std::vector<double> cold(running.size(), 0.0);
  for (std::int64_t k = 288; k < 300; ++k) {
    stepper.Step(k, running, &pose, v);
    stepper.Step(k, cold, &cold_pose, cold_v);
    for (int j = 0; j < kNumDof; ++j) {
      EXPECT_EQ(pose.velocity[j], cold_pose.velocity[j]) << k;
      EXPECT_EQ(pose.acceleration[j], cold_pose.acceleration[j]) << k;
      EXPECT_EQ(v[j], cold_v[j]) << k;
    }
    for (int j = 0; j < 3; ++j) {
      EXPECT_EQ(pose.position_m[j], cold_pose.position_m[j]) << k;
      EXPECT_EQ(pose.euler_rad[j], cold_pose.euler_rad[j]) << k;
    }
  }
  VesselPose from_copy;
  double v_copy[kNumDof];
  for (std::int64_t k = 288; k < 300; ++k) stepper.Step(k, copy, &from_copy, v_copy);
  for (int j = 0; j < kNumDof; ++j) EXPECT_EQ(v[j], v_copy[j]);
  EXPECT_EQ(copy, running);
}

TEST(VesselMotionStepper, RefusesBadArguments) {
  const VesselMotion motion = SeaState4(8);
  EXPECT_THROW(VesselMotionStepper(motion, 0.0), std::invalid_argument);
  EXPECT_THROW(VesselMotionStepper(motion, kDt, 0), std::invalid_argument);
  EXPECT_THROW(VesselMotionStepper(motion, kDt, 1000, 0), std::invalid_argument);
  EXPECT_THROW(VesselMotionStepper(motion, kDt, 1000, 17), std::invalid_argument);
  const VesselMotionStepper stepper(motion, kDt);
  std::vector<double> wrong(3, 0.0);
  VesselPose pose;
  double v[kNumDof];
  EXPECT_THROW(stepper.Step(0, wrong, &pose, v), std::invalid_argument);
}

}  // namespace
}  // namespace ahcsim

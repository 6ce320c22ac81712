// Cost per macro step of the sea-driven kinematics of the full crane (crane_sea_state4: ITTC,
// 256 components): the vessel's RAO motion (pose at t, velocity at t + dt) and the water
// kinematics at the payload, by direct evaluation (sin, cos, exp per component, as before the
// recurrences) and by the step-by-step recurrences the co-simulation uses (bench/README.md).
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <vector>

#include "app/build.h"
#include "sea/wave_kinematics_tracker.h"
#include "vessel/vessel_motion_stepper.h"

namespace {

using namespace ahcsim;

constexpr double kDt = 1e-3;

const SimulationConfig& CraneConfig() {
  static const SimulationConfig config = BuildSimulationConfig(
      LoadScenarioFile(std::string(AHCSIM_SOURCE_DIR) + "/scenarios/crane_sea_state4.toml", {}));
  return config;
}

// A payload-like path 30 m deep: slow swing and heave.
void PayloadAt(double t, double* x, double* y, double* z) {
  *x = -15.0 + 0.8 * std::sin(0.21 * t);
  *y = -35.6 + 0.5 * std::cos(0.17 * t);
  *z = -30.0 + 2.5 * std::sin(0.62 * t);
}

void BM_VesselMotion_Direct(benchmark::State& state) {
  const VesselMotion& motion = *CraneConfig().crane->vessel_motion;
  std::int64_t k = 0;
  for (auto _ : state) {
    const double t = static_cast<double>(k++) * kDt;
    benchmark::DoNotOptimize(motion.At(t));
    benchmark::DoNotOptimize(motion.At(t + kDt));
  }
}
BENCHMARK(BM_VesselMotion_Direct);

void BM_VesselMotion_Stepper(benchmark::State& state) {
  const VesselMotionStepper stepper(*CraneConfig().crane->vessel_motion, kDt);
  std::vector<double> cache(static_cast<std::size_t>(stepper.state_size()), 0.0);
  std::int64_t k = 0;
  VesselPose pose;
  double next_velocity[kNumDof];
  for (auto _ : state) {
    stepper.Step(k++, cache, &pose, next_velocity);
    benchmark::DoNotOptimize(pose);
    benchmark::DoNotOptimize(next_velocity);
  }
}
BENCHMARK(BM_VesselMotion_Stepper);

// The co-simulation's stepper: the series on Hermite blocks (ChooseBlockSteps: 9 steps here).
void BM_VesselMotion_Blocks(benchmark::State& state) {
  const VesselMotion& motion = *CraneConfig().crane->vessel_motion;
  const VesselMotionStepper stepper(motion, kDt, PhasorSeries::kDefaultResyncSteps,
                                    VesselMotionStepper::ChooseBlockSteps(motion, kDt));
  std::vector<double> cache(static_cast<std::size_t>(stepper.state_size()), 0.0);
  std::int64_t k = 0;
  VesselPose pose;
  double next_velocity[kNumDof];
  for (auto _ : state) {
    stepper.Step(k++, cache, &pose, next_velocity);
    benchmark::DoNotOptimize(pose);
    benchmark::DoNotOptimize(next_velocity);
  }
  state.counters["block_steps"] = stepper.block_steps();
}
BENCHMARK(BM_VesselMotion_Blocks);

void BM_PayloadWaves_Direct(benchmark::State& state) {
  const WaveField& waves = *CraneConfig().crane->coupling.waves;
  std::int64_t k = 0;
  double x, y, z;
  for (auto _ : state) {
    const double t = static_cast<double>(k++) * kDt;
    PayloadAt(t, &x, &y, &z);
    benchmark::DoNotOptimize(waves.Elevation_m(x, y, t));
    benchmark::DoNotOptimize(waves.Kinematics(x, y, z, t));
  }
}
BENCHMARK(BM_PayloadWaves_Direct);

void BM_PayloadWaves_Tracker(benchmark::State& state) {
  const WaveKinematicsTracker tracker(*CraneConfig().crane->coupling.waves);
  std::vector<double> cache(static_cast<std::size_t>(tracker.state_size()), 0.0);
  std::int64_t k = 0;
  double x, y, z;
  for (auto _ : state) {
    const double t = static_cast<double>(k++) * kDt;
    PayloadAt(t, &x, &y, &z);
    benchmark::DoNotOptimize(tracker.Elevation_m(x, y, t, cache));
    benchmark::DoNotOptimize(tracker.Kinematics(z, cache));
  }
}
BENCHMARK(BM_PayloadWaves_Tracker);

}  // namespace

// Macro-step cost of the co-simulation against bare MuJoCo on the same model, and the real-time
// factor of whole runs with their outputs (bench/README.md).
//
// BM_StepCost/<model>: one benchmark iteration times one batch of kBatchSteps steps of each
// stage below, interleaved, every batch from the same warmed-up snapshot (mj_copyData), so the
// ratios between stages come from one run on one machine load. Stages, each adding to the last:
//   bare        mj_step on the Simulation's own mjModel (the MJCF without its visual-only geoms,
//               cameras and lights, cosim/model_loader.h): no plugin, controller, sensors, vessel
//               prescription, hoist line or wave loads (the vessel joints are left free). This is
//               what the reference numbers ("a bare MuJoCo 2.2.2 step") measure.
//   bare_mjcf   the same on the MJCF as written (reported as bare_mjcf_us only).
//   prescribed  the vessel prescribed as the co-simulation does it: motion at t and t + dt,
//               mj_step1, computed torque, mj_step2 (1-DOF: the heave signal; crane: six RAO
//               DOFs from the wave components).
//   coupled     (crane only) + hoist line and payload hydrodynamics in the wave field.
//   cosim       Simulation::Step without a record: + plugin, controller and sensors.
//   record      Simulation::Step with a StepRecord and the metrics accumulator, as `ahcsim run`
//               does every step (CSV excluded: see BM_Run).
// Batches are timed in thread CPU time (robust against other jobs on a shared machine; equal to
// wall time on an idle one). Counters: <stage>_us (µs per macro step) and <stage>_x (real-time
// factor of that stage alone),
// plus the ratios pcs_overhead = (cosim − coupled or prescribed)/bare (plugin + controller +
// sensors, the issue's ≤ 25% target) and cosim_over_bare = cosim/bare.
//
// BM_Run/<scenario>: `ahcsim run` in-process (RunScenarioCommand, headless, default outputs:
// CSV at output.rate_hz, summary, plots) into a temporary folder. Counters: realtime_x, the
// summary's realtime_factor (the step loop with CSV, metrics and plot sampling, wall time), e2e_x,
// simulated time over the whole command's wall time (model load and plot files included), and
// cpu_x, the same over the CPU time of all the process's threads during the command (what the
// command costs a shared machine).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/build.h"
#include "app/run.h"
#include "cosim/payload_coupling.h"
#include "cosim/simulation.h"
#include "metrics/metrics.h"
#include "vessel/prescribed_motion.h"
#include "vessel/vessel_motion_stepper.h"

namespace {

using namespace ahcsim;
using Clock = std::chrono::steady_clock;

// CPU time of the whole process (every thread: CSV worker, encoder, llvmpipe for the plots).
double ProcessSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// CPU time of the calling thread: on a shared machine other jobs stretch the wall time of a batch
// (descheduling) but hardly its CPU time. The stages are single-threaded.
double ThreadSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

constexpr int kBatchSteps = 1000;     // 1 s of simulated time at the default 1 ms step
constexpr double kWarmUp_s = 30.0;    // past the start transients, into steady operation
constexpr double kRunCrane_s = 60.0;  // BM_Run duration for the crane scenarios

struct ModelCase {
  const char* label;
  const char* scenario;  // relative to the source tree
  std::vector<std::string> overrides;
};

const ModelCase kModels[] = {
    {"1dof", "scenarios/paper_sine_dob_ancc.toml", {}},
    {"crane_massless", "scenarios/crane_sea_state4.toml", {}},
    {"crane_lumped20", "scenarios/crane_sea_state4.toml", {"line.segments=20"}},
    // The fixed yardstick: the rigid crane with the massless line at 1 ms.
    {"crane_rigid", "scenarios/crane_sea_state4.toml", {"crane.structure=rigid"}},
};

std::string SourcePath(const std::string& relative) {
  return std::string(AHCSIM_SOURCE_DIR) + "/" + relative;
}

// The pieces a stage needs besides the Simulation: the same modules, built from its config.
class StageRunner {
 public:
  StageRunner(const PluginRegistry& registry, const ModelCase& c)
      : sim_(registry,
             BuildSimulationConfig(LoadScenarioFile(SourcePath(c.scenario), c.overrides))) {
    const SimulationConfig& config = sim_.config();
    m_ = sim_.model();
    if (config.crane) {
      std::vector<std::string> joints = config.crane->vessel_joints;
      if (config.crane->lock_crane_joints)
        joints.insert(joints.end(), config.crane->crane_joints.begin(),
                      config.crane->crane_joints.end());
      vessel_ = std::make_unique<PrescribedVessel>(m_, joints);
      coupling_ = std::make_unique<PayloadCoupling>(m_, config.crane->coupling);
      const VesselMotion& motion = *config.crane->vessel_motion;
      stepper_ = std::make_unique<VesselMotionStepper>(
          motion, dt(), PhasorSeries::kDefaultResyncSteps,
          VesselMotionStepper::ChooseBlockSteps(motion, dt()));
      stepper_state_.assign(static_cast<std::size_t>(stepper_->state_size()), 0.0);
    } else {
      vessel_ = std::make_unique<PrescribedVessel>(m_, std::vector{config.vessel_joint});
    }
    snapshot_ = sim_.MakeData();
    const auto warm_steps = std::llround(kWarmUp_s / sim_.timestep_s());
    for (long k = 0; k < warm_steps; ++k) sim_.Step(snapshot_, nullptr);
    work_ = mj_makeData(m_);
    full_ = mj_makeData(sim_.render_model());
    // The coupled stage keeps its line state at the start of userdata (unused without the
    // plugin and controller): restart it from the snapshot's geometry.
    coupled_snapshot_ = mj_makeData(m_);
    mj_copyData(coupled_snapshot_, m_, snapshot_);
    if (coupling_) {
      mj_kinematics(m_, coupled_snapshot_);
      coupling_->Reset(m_, coupled_snapshot_, CouplingState(coupled_snapshot_));
      mj_forward(m_, coupled_snapshot_);
    }
  }
  ~StageRunner() {
    mj_deleteData(snapshot_);
    mj_deleteData(coupled_snapshot_);
    mj_deleteData(work_);
    mj_deleteData(full_);
  }
  bool crane() const { return coupling_ != nullptr; }
  double dt() const { return sim_.timestep_s(); }

  // Each returns the wall time of kBatchSteps steps from the snapshot.
  double Bare() {
    mj_copyData(work_, m_, snapshot_);
    const double t0 = ThreadSeconds();
    for (int i = 0; i < kBatchSteps; ++i) mj_step(m_, work_);
    return Seconds(t0);
  }
  // The same bare step on the MJCF as written (with its visual-only geoms, cameras and lights).
  double BareAsWritten() {
    const mjModel* full = sim_.render_model();
    mj_resetData(full, full_);
    mju_copy(full_->qpos, snapshot_->qpos, full->nq);
    mju_copy(full_->qvel, snapshot_->qvel, full->nv);
    full_->time = snapshot_->time;
    const double t0 = ThreadSeconds();
    for (int i = 0; i < kBatchSteps; ++i) mj_step(full, full_);
    return Seconds(t0);
  }
  double Prescribed(bool with_coupling) {
    mj_copyData(work_, m_, with_coupling ? coupled_snapshot_ : snapshot_);
    const std::int64_t k0 = sim_.StepIndex(work_);
    const double t0 = ThreadSeconds();
    for (int i = 0; i < kBatchSteps; ++i) {
      const double t = static_cast<double>(k0 + i) * dt();
      double q[PrescribedVessel::kMaxJoints] = {}, qd[PrescribedVessel::kMaxJoints] = {},
             qacc[PrescribedVessel::kMaxJoints] = {};
      Targets(k0 + i, q, qd, qacc);
      vessel_->SetState(work_, q, qd);
      mju_zero(work_->qfrc_applied, m_->nv);
      mj_step1(m_, work_);
      if (with_coupling) coupling_->Apply(m_, work_, t, CouplingState(work_));
      vessel_->ApplyComputedTorque(m_, work_, qacc);
      mj_step2(m_, work_);
      if (with_coupling) coupling_->AfterStep(m_, work_, CouplingState(work_));
    }
    return Seconds(t0);
  }
  double Cosim(bool record) {
    mj_copyData(work_, m_, snapshot_);
    MetricsAccumulator metrics(sim_, 0.0, 1.0);
    const double t0 = ThreadSeconds();
    for (int i = 0; i < kBatchSteps; ++i) {
      if (record) {
        sim_.Step(work_, &record_);
        metrics.Add(record_);
      } else {
        sim_.Step(work_, nullptr);
      }
    }
    const double s = Seconds(t0);
    benchmark::DoNotOptimize(metrics.Result());
    return s;
  }

 private:
  static double Seconds(double t0) { return ThreadSeconds() - t0; }
  std::span<double> CouplingState(mjData* d) const {
    return {d->userdata, static_cast<std::size_t>(coupling_->state_size())};
  }
  // The vessel targets of step k as Simulation::StepVesselTargets computes them.
  void Targets(std::int64_t k, double* q, double* qd, double* qacc) {
    const SimulationConfig& config = sim_.config();
    if (config.crane) {
      VesselPose now;
      double next_velocity[kNumDof];
      stepper_->Step(k, stepper_state_, &now, next_velocity);
      for (int i = 0; i < 3; ++i) {
        q[i] = now.position_m[i];
        q[3 + i] = now.euler_rad[i];
      }
      for (int i = 0; i < 6; ++i) {
        qd[i] = now.velocity[i];
        qacc[i] = (next_velocity[i] - now.velocity[i]) / dt();
      }
      return;
    }
    const double t = static_cast<double>(k) * dt();
    const HeaveSample now = config.heave->At(t);
    const HeaveSample next = config.heave->At(t + dt());
    q[0] = now.x_m;
    qd[0] = now.v_m_per_s;
    qacc[0] = (next.v_m_per_s - now.v_m_per_s) / dt();
  }

  Simulation sim_;
  const mjModel* m_ = nullptr;
  std::unique_ptr<PrescribedVessel> vessel_;
  std::unique_ptr<PayloadCoupling> coupling_;
  std::unique_ptr<VesselMotionStepper> stepper_;
  std::vector<double> stepper_state_;
  mjData* snapshot_ = nullptr;
  mjData* coupled_snapshot_ = nullptr;
  mjData* work_ = nullptr;
  mjData* full_ = nullptr;
  StepRecord record_;
};

void BM_StepCost(benchmark::State& state) {
  static const PluginRegistry registry = MakeDefaultRegistry();
  const ModelCase& c = kModels[state.range(0)];
  StageRunner runner(registry, c);
  // One untimed round so every stage has run (caches, lazily sized record vectors).
  runner.Bare();
  runner.BareAsWritten();
  runner.Prescribed(false);
  if (runner.crane()) runner.Prescribed(true);
  runner.Cosim(false);
  runner.Cosim(true);
  double bare = 0, bare_as_written = 0, prescribed = 0, coupled = 0, cosim = 0, record = 0;
  for (auto _ : state) {
    bare += runner.Bare();
    bare_as_written += runner.BareAsWritten();
    prescribed += runner.Prescribed(false);
    if (runner.crane()) coupled += runner.Prescribed(true);
    const double one_cosim = runner.Cosim(false);
    cosim += one_cosim;
    record += runner.Cosim(true);
    state.SetIterationTime(one_cosim);
  }
  const double steps = static_cast<double>(state.iterations()) * kBatchSteps;
  const auto per_step_us = [&](double total_s) { return 1e6 * total_s / steps; };
  const auto realtime = [&](double total_s) { return steps * runner.dt() / total_s; };
  auto& k = state.counters;
  k["bare_us"] = per_step_us(bare);
  k["bare_mjcf_us"] = per_step_us(bare_as_written);
  k["prescribed_us"] = per_step_us(prescribed);
  // Every run of a benchmark must carry the same counters (CSV reporter): NaN for the 1-DOF.
  k["coupled_us"] = runner.crane() ? per_step_us(coupled) : std::nan("");
  k["cosim_us"] = per_step_us(cosim);
  k["record_us"] = per_step_us(record);
  k["bare_x"] = realtime(bare);
  k["cosim_x"] = realtime(cosim);
  k["record_x"] = realtime(record);
  const double before_plugin = runner.crane() ? coupled : prescribed;
  k["pcs_overhead"] = (cosim - before_plugin) / bare;
  k["cosim_over_bare"] = cosim / bare;
  state.SetLabel(c.label);
}

BENCHMARK(BM_StepCost)
    ->DenseRange(0, 3)
    ->ArgName("model")
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0);  // of cosim batches; the five stages together take about five times that

struct RunCase {
  const char* label;
  const char* scenario;
  std::vector<std::string> overrides;
};

const RunCase kRuns[] = {
    {"paper_sine_dob_ancc", "scenarios/paper_sine_dob_ancc.toml", {}},
    {"crane_sea_state4",
     "scenarios/crane_sea_state4.toml",
     {"run.duration_s=" + std::to_string(kRunCrane_s)}},
    {"crane_sea_state4_lumped20",
     "scenarios/crane_sea_state4.toml",
     {"run.duration_s=" + std::to_string(kRunCrane_s), "line.segments=20"}},
};

void BM_Run(benchmark::State& state) {
  const RunCase& c = kRuns[state.range(0)];
  const Scenario scenario = LoadScenarioFile(SourcePath(c.scenario), c.overrides);
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("ahcsim_bench_run_" + std::to_string(::getpid()));
  RunOptions options;
  options.output_dir = dir.string();
  options.quiet = true;
  double loop_x = 0, e2e_wall_s = 0, e2e_cpu_s = 0, sim_s = 0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    const double cpu0 = ProcessSeconds();
    const int status = RunScenarioCommand(scenario, options);
    const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
    e2e_cpu_s += ProcessSeconds() - cpu0;
    if (status != 0) {
      state.SkipWithError("ahcsim run failed");
      break;
    }
    std::ifstream in(dir / "summary.json");
    const auto summary = nlohmann::json::parse(in);
    loop_x += summary.at("realtime_factor").get<double>();
    sim_s += summary.at("sim_time_s").get<double>();
    e2e_wall_s += wall;
    state.SetIterationTime(wall);
  }
  std::filesystem::remove_all(dir);
  const auto n = static_cast<double>(state.iterations());
  state.counters["realtime_x"] = loop_x / n;
  state.counters["e2e_x"] = sim_s / e2e_wall_s;
  state.counters["cpu_x"] = sim_s / e2e_cpu_s;
  state.SetLabel(c.label);
}

BENCHMARK(BM_Run)
    ->DenseRange(0, 2)
    ->ArgName("scenario")
    ->UseManualTime()
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

}  // namespace

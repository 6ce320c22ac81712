// Sweep throughput (cases per second) with 1 and 2 jobs: a fixed batch of cases through the
// sweep's thread pool (sweep/sweep_runner.h), each case run by RunSweepCase exactly as
// `ahcsim sweep` runs it: its own registry, model load (mj_loadXML), Simulation and mjData. No
// result files are written (a few kB per case in the real command).
//   ./build/bin/ahcsim_bench --benchmark_filter=BM_Sweep
// Arguments: workload (0: 1-DOF model, paper_random_pid, 16 cases of 3 s; 1: full crane,
// crane_jonswap, 8 cases of 10 s), jobs. Each case has its own seed.
#include <benchmark/benchmark.h>
#include <time.h>

#include <chrono>
#include <string>
#include <vector>

#include "app/build.h"
#include "app/sweep_case.h"
#include "sweep/sweep_runner.h"

namespace {

using namespace ahcsim;

double ProcessCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

std::vector<Scenario> Batch(int workload) {
  const std::string dir = std::string(AHCSIM_SOURCE_DIR) + "/scenarios/";
  const bool crane = workload == 1;
  const std::string file = dir + (crane ? "crane_jonswap.toml" : "paper_random_pid.toml");
  const int cases = crane ? 8 : 16;
  std::vector<Scenario> batch;
  for (int k = 1; k <= cases; ++k)
    batch.push_back(LoadScenarioFile(file, {std::string("run.duration_s=") + (crane ? "10" : "3"),
                                            "seed=" + std::to_string(k)}));
  return batch;
}

void BM_SweepThroughput(benchmark::State& state) {
  const std::vector<Scenario> batch = Batch(static_cast<int>(state.range(0)));
  std::vector<std::size_t> todo(batch.size());
  for (std::size_t i = 0; i < todo.size(); ++i) todo[i] = i;
  RunnerOptions options;
  options.jobs = static_cast<int>(state.range(1));
  const auto run_case = [&batch](std::size_t i) {
    const auto r = RunSweepCase(batch[i], "", nullptr);
    return !r || r->status != "ok";
  };
  RunCasesInParallel({0}, run_case, options);  // warm-up: page in the model and libraries
  double wall_s = 0, cpu_s = 0;
  std::size_t cases = 0, failed = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = ProcessCpuSeconds();
    failed += RunCasesInParallel(todo, run_case, options).failed;
    cpu_s += ProcessCpuSeconds() - c0;
    wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    cases += todo.size();
  }
  if (failed > 0) state.SkipWithError("a benchmark case failed");
  // Counted here, not with kIsRate: that divides by the main thread's CPU time, and the work
  // runs on the pool's threads.
  state.counters["cases_per_s"] = static_cast<double>(cases) / wall_s;
  // CPU seconds per case (all threads): constant across jobs when the threads do not contend;
  // busy cores = CPU time / wall time (2 for -j 2 on an idle 2-core machine).
  state.counters["cpu_s_per_case"] = cpu_s / static_cast<double>(cases);
  state.counters["busy_cores"] = cpu_s / wall_s;
}

BENCHMARK(BM_SweepThroughput)
    ->ArgsProduct({{0, 1}, {1, 2}})
    ->ArgNames({"crane", "jobs"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(2);

}  // namespace

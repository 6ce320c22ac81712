#include "app/sweep_case.h"

#include <chrono>
#include <filesystem>
#include <memory>

#include "app/build.h"
#include "app/run.h"
#include "io/csv_writer.h"
#include "metrics/metrics.h"
#include "sweep/flow_margin.h"

namespace ahcsim {

namespace {

// The run was stopped (SIGINT) before it finished.
struct Interrupted {};

// A sweep case's side of the loop: the valve flow margin after metrics.settle_s, the optional
// time series, and the sweep's stop flag (checked every 1024 steps, before the step).
class CaseObserver : public RunObserver {
 public:
  CaseObserver(const Simulation& sim, const ValveCapacity& capacity, double settle_s,
               CsvWriter* csv, const std::atomic<bool>* stop)
      : capacity_(capacity),
        flow_(capacity),
        settle_s_(settle_s),
        csv_(csv),
        stop_(stop),
        sig_P_i_(sim.signal_index("P_i_Pa")),
        sig_P_o_(sim.signal_index("P_o_Pa")),
        sig_P_s_(sim.signal_index("P_s_Pa")) {}
  void BeforeStep(std::int64_t k, mjData*) override {
    if ((k & 1023) == 0 && stop_ && stop_->load()) throw Interrupted{};
  }
  void AfterStep(std::int64_t, const StepRecord& rec, mjData*) override {
    if (rec.time_s < settle_s_) return;
    const auto& sig = rec.plugin_signals;
    const double F_h_N = capacity_.A_i_m2 * sig[sig_P_i_] - capacity_.A_o_m2 * sig[sig_P_o_];
    flow_.Add(rec.heave.v_m_per_s, sig[sig_P_s_], F_h_N);
  }
  void Row(std::span<const double> row) override { csv_->WriteRow(row); }
  const FlowMarginAccumulator& flow() const { return flow_; }

 private:
  ValveCapacity capacity_;
  FlowMarginAccumulator flow_;
  double settle_s_;
  CsvWriter* csv_;
  const std::atomic<bool>* stop_;
  int sig_P_i_, sig_P_o_, sig_P_s_;
};

CaseResult Failed(const std::string& status, const std::string& error) {
  CaseResult r;
  r.status = status;
  r.error = error;
  return r;
}

}  // namespace

std::optional<CaseResult> RunSweepCase(const Scenario& scenario, const std::string& timeseries_path,
                                       const std::atomic<bool>* stop) {
  const PluginRegistry registry = MakeDefaultRegistry();
  std::string error;
  const std::unique_ptr<Simulation> sim = MakeSimulationOrError(scenario, registry, &error);
  if (!sim) return Failed("bad_input", error);
  std::int64_t out_every = 1;
  if (!timeseries_path.empty()) {
    if (const std::string bad = OutputRateProblem(scenario, sim->timestep_s(), &out_every);
        !bad.empty())
      return Failed("bad_input", bad);
  }
  mjData* d = nullptr;
  try {
    std::unique_ptr<CsvWriter> csv;
    if (!timeseries_path.empty()) {
      std::filesystem::create_directories(std::filesystem::path(timeseries_path).parent_path());
      csv = std::make_unique<CsvWriter>(timeseries_path, CsvColumns(*sim));
    }
    MetricsAccumulator metrics = MakeRunMetrics(scenario, *sim);
    const ValveCapacity capacity{CylinderAttribute(*sim, "k_v").value_or(0),
                                 CylinderAttribute(*sim, "P_t_Pa").value_or(0),
                                 CylinderAttribute(*sim, "A_i_m2").value_or(0),
                                 CylinderAttribute(*sim, "A_o_m2").value_or(0)};
    CaseObserver observer(*sim, capacity, scenario.Number("metrics.settle_s"), csv.get(), stop);
    d = sim->MakeData();
    const auto wall0 = std::chrono::steady_clock::now();
    const RunLoopOutcome outcome =
        RunSteps(*sim, d, RunStepCount(scenario, *sim), csv ? out_every : 0, &metrics, &observer);
    mj_deleteData(d);
    d = nullptr;
    if (csv) csv->Commit();
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    const std::string& failure = outcome.failure;
    CaseResult r;
    r.status = failure.empty() ? "ok" : "diverged";
    r.error = failure.empty() ? "" : scenario.source_file() + ": " + failure;
    r.relief_pressure_Pa = CylinderAttribute(*sim, "relief_pressure_Pa");
    if (const std::optional<FlowMargin> f = observer.flow().Result())
      r.flow = {{"demand_peak_m3_per_s", f->demand_peak_m3_per_s},
                {"available_at_peak_m3_per_s", f->available_at_peak_m3_per_s},
                {"margin", f->margin}};
    r.summary =
        RunSummaryJson(scenario, metrics, failure, outcome.failure_time_s, outcome.steps, wall_s);
    return r;
  } catch (const Interrupted&) {
    mj_deleteData(d);
    return std::nullopt;
  } catch (const std::exception& e) {
    mj_deleteData(d);
    return Failed("error", e.what());
  }
}

}  // namespace ahcsim

#include "app/run.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <thread>

#include "app/build.h"
#include "app/extremes_json.h"
#include "app/fault_config.h"
#include "app/input_errors.h"
#include "app/interrupt.h"
#include "cosim/simulation.h"
#include "io/atomic_file.h"
#include "io/csv_writer.h"
#include "metrics/metrics.h"
#include "render/encoder_thread.h"
#include "render/frame_recorder.h"
#include "render/gl_context.h"
#include "render/png_writer.h"
#include "render/run_plots.h"
#include "vessel/prescribed_motion.h"

namespace ahcsim {

using Json = nlohmann::ordered_json;

std::vector<std::string> CsvColumns(const Simulation& sim) {
  std::vector<std::string> cols{"time"};
  for (const auto& s : sim.plugin_signal_specs()) cols.push_back(s.name);
  for (const char* c :
       {"x_h_m", "v_h_m_per_s", "a_h_m_per_s2", "payload_z_m", "x_d_m", "tracking_error_m",
        "meas_heave_m", "meas_heave_rate_m_per_s", "meas_heave_accel_m_per_s2", "meas_stroke_m",
        "meas_stroke_rate_m_per_s", "meas_P_i_Pa", "meas_P_o_Pa", "F_slam_N"})
    cols.emplace_back(c);
  if (sim.config().crane)
    for (const char* c : {"tip_deflection_m", "line_tension_N", "meas_line_tension_N",
                          "payload_x_m", "payload_y_m"})
      cols.emplace_back(c);
  for (const auto& n : sim.controller_diagnostic_names()) cols.push_back("ctrl_" + n);
  return cols;
}

void FillRow(const StepRecord& r, int sig_x_p, std::vector<double>* row) {
  row->clear();
  row->push_back(r.time_s);
  row->insert(row->end(), r.plugin_signals.begin(), r.plugin_signals.end());
  const Measurements& m = r.measured;
  const double tail[] = {
      r.heave.x_m,   r.heave.v_m_per_s,     r.heave.a_m_per_s2,
      r.payload_z_m, r.tracking_target_m,   r.plugin_signals[sig_x_p] - r.tracking_target_m,
      m.heave_m,     m.heave_rate_m_per_s,  m.heave_accel_m_per_s2,
      m.stroke_m,    m.stroke_rate_m_per_s, m.P_i_Pa,
      m.P_o_Pa,      r.line.slamming_N};
  row->insert(row->end(), std::begin(tail), std::end(tail));
  if (r.full_crane) {
    const double crane[] = {r.tip_deflection_m, r.line.tension_top_N, m.line_tension_N,
                            r.payload_position_m[0], r.payload_position_m[1]};
    row->insert(row->end(), std::begin(crane), std::end(crane));
  }
  row->insert(row->end(), r.controller_diagnostics.begin(), r.controller_diagnostics.end());
}

namespace {

Json MetricsJson(const Metrics& m) {
  Json j;
  j["compensation_efficiency"] = m.compensation_efficiency;
  j["compensation_efficiency_rms"] = m.compensation_efficiency_rms;
  j["max_tracking_error_m"] = m.max_tracking_error_m;
  j["rms_tracking_error_m"] = m.rms_tracking_error_m;
  j["payload_heave_p2p_m"] = m.payload_heave_p2p_m;
  j["tip_heave_p2p_m"] = m.tip_heave_p2p_m;
  j["payload_heave_significant_m"] = m.payload_heave_significant_m;
  j["tip_heave_significant_m"] = m.tip_heave_significant_m;
  j["peak_pressure_Pa"] = m.peak_pressure_Pa;
  j["min_pressure_Pa"] = m.min_pressure_Pa;
  j["run_peak_pressure_Pa"] = m.run_peak_pressure_Pa;
  j["run_min_pressure_Pa"] = m.run_min_pressure_Pa;
  j["valve_saturation_fraction"] = m.valve_saturation_fraction;
  j["hydraulic_energy_J"] = m.hydraulic_energy_J;
  return j;
}

// The actuator's energy account, whole run (docs/hydraulics.md "Energy balance").
Json EnergyBalanceJson(const EnergyLedger& e) {
  Json j;
  j["source_J"] = e.source_J;
  j["delivered_to_mechanism_J"] = e.delivered_J;
  Json dissipated = Json::object(), stored = Json::object();
  for (const auto& t : e.dissipated) dissipated[t.name] = t.energy_J;
  for (const auto& t : e.stored_change) stored[t.name] = t.energy_J;
  j["dissipated"] = dissipated;
  j["stored_change"] = stored;
  j["residual_J"] = e.residual_J();
  j["throughput_J"] = e.throughput_J();
  j["residual_fraction"] = e.residual_fraction();
  return j;
}

Json PhasesJson(const PhaseAccumulator& phases) {
  Json j;
  for (std::size_t i = 0; i < kLiftPhaseNames.size(); ++i) {
    const PhaseStats p = phases.Result(static_cast<LiftPhase>(i));
    j[kLiftPhaseNames[i]] = {{"duration_s", p.duration_s},
                             {"max_tracking_error_m", p.max_tracking_error_m},
                             {"rms_tracking_error_m", p.rms_tracking_error_m},
                             {"payload_heave_p2p_m", p.payload_heave_p2p_m},
                             {"payload_heave_significant_m", p.payload_heave_significant_m},
                             {"min_line_tension_N", p.min_line_tension_N},
                             {"max_line_tension_N", p.max_line_tension_N},
                             {"peak_slamming_force_N", p.peak_slamming_force_N},
                             {"slack_line", p.slack_line},
                             {"snap_load", p.snap_load},
                             {"slack_sling", p.slack_sling},
                             {"snap_events", p.snap_events},
                             {"snap_estimated_peak_N", p.snap_estimated_peak_N},
                             {"snap_simulated_peak_N", p.snap_simulated_peak_N}};
  }
  return j;
}

// Every slack → taut transition: DNV's estimate beside the simulated peak (docs/hydro.md).
Json SnapEventsJson(const PhaseAccumulator& phases) {
  Json j = Json::array();
  for (const SnapEvent& e : phases.snap_events()) {
    j.push_back({{"time_s", e.time_s},
                 {"phase", kLiftPhaseNames[static_cast<std::size_t>(e.group)]},
                 {"snap_velocity_m_per_s", e.snap_velocity_m_per_s},
                 {"stiffness_N_per_m", e.stiffness_N_per_m},
                 {"mass_with_added_mass_kg", e.mass_kg},
                 {"snap_force_N", e.snap_force_N},
                 {"estimated_peak_N", e.estimated_peak_N},
                 {"simulated_peak_N", e.simulated_peak_N}});
  }
  return j;
}

class ProgressLine {
 public:
  explicit ProgressLine(bool enabled) : enabled_(enabled) {}
  void Update(double t_s, double duration_s, double wall_s) {
    if (!enabled_ || wall_s - last_wall_s_ < 0.2) return;
    last_wall_s_ = wall_s;
    std::fprintf(stderr, "\r  t = %7.1f / %.1f s  (%3.0f%%)  %6.0fx real time ", t_s, duration_s,
                 100.0 * t_s / duration_s, wall_s > 0 ? t_s / wall_s : 0.0);
    std::fflush(stderr);
  }
  void Finish() {
    if (enabled_) std::fprintf(stderr, "\r%*s\r", 60, "");
  }

 private:
  bool enabled_;
  double last_wall_s_ = -1.0;
};

constexpr double kGravity_m_per_s2 = 9.81;

// The output.* render keys, checked against each other and the step; message on error.
struct RenderSettings {
  SceneConfig scene;
  RunLabels labels;
  int fps = 30;
  int crf = 23;
};

std::string CheckRenderKeys(const Scenario& s, double dt_s) {
  const std::string file = s.source_file() + ": ";
  for (const char* key : {"output.video_width", "output.video_height"})
    if (s.Integer(key) % 2 != 0)
      return file + key + ": " + std::to_string(s.Integer(key)) +
             " must be even (H.264 yuv420p video)";
  const auto fps = static_cast<double>(s.Integer("output.video_fps"));
  if (fps * dt_s > 1.0 + 1e-9)
    return file + "output.video_fps: " + FormatNumber(fps) + " Hz exceeds the step rate " +
           FormatNumber(1.0 / dt_s) + " Hz (valid: 1 .. " +
           std::to_string(static_cast<long>(std::floor(1.0 / dt_s + 1e-9))) + ")";
  return {};
}

// Deep-water phase speed c = g/ω at the sea's (peak) frequency.
double WavePhaseSpeed_m_per_s(const Scenario& s) {
  const std::string& sea = s.Text("sea.type");
  double omega_rad_per_s = 2 * std::numbers::pi / 10.0;
  if (sea == "regular") omega_rad_per_s = 2 * std::numbers::pi / s.Number("sea.period_s");
  if (sea == "ittc") omega_rad_per_s = 4.85 / s.Number("sea.T1_s");  // ITTC peak: 4.85/T1
  return kGravity_m_per_s2 / omega_rad_per_s;
}

RenderSettings BuildRenderSettings(const Scenario& s, const Simulation& sim) {
  RenderSettings r;
  r.scene.canvas.width_px = static_cast<int>(s.Integer("output.video_width"));
  r.scene.canvas.height_px = static_cast<int>(s.Integer("output.video_height"));
  r.scene.canvas.msaa_samples = static_cast<int>(s.Integer("output.video_msaa"));
  r.scene.layout = ParseCameraLayout(s.Text("output.camera")).value_or(CameraLayout::kSplit);
  r.scene.shadows = s.Flag("output.shadows");
  r.scene.reflections = s.Flag("output.reflections");
  r.scene.overlay = s.Flag("output.overlay");
  r.scene.sea_elevation_m = RenderSeaSurface(s, sim);
  if (sim.config().crane) {  // the hoist line runs from the compensator rod to the lift point
    r.scene.line_top_site = sim.config().crane->coupling.rod_site;
    r.scene.line_bottom_site = sim.config().crane->coupling.lift_site;
    r.scene.sea_waves = sim.config().crane->coupling.waves;
    // A lowering or lift (the winch pays out or in) crosses the splash zone: show it beside
    // the wide view.
    if (s.Number("line.payout_speed_m_per_s") != 0) r.scene.split_second = CameraLayout::kSplash;
  }
  r.fps = static_cast<int>(s.Integer("output.video_fps"));
  r.crf = static_cast<int>(s.Integer("output.video_crf"));
  const std::string& sea = s.Text("sea.type");
  if (sea == "regular")
    r.labels.sea = "regular, A " + FormatNumber(s.Number("sea.amplitude_m")) + " m, T " +
                   FormatNumber(s.Number("sea.period_s")) + " s";
  else if (sea == "ittc")
    r.labels.sea = "ITTC, Hs " + FormatNumber(s.Number("sea.Hs_m")) + " m, T1 " +
                   FormatNumber(s.Number("sea.T1_s")) + " s";
  else
    r.labels.sea = sea;
  r.labels.controller = s.Text("controller.type");
  r.labels.settle_s = s.Number("metrics.settle_s");
  return r;
}

}  // namespace

std::unique_ptr<Simulation> MakeSimulationOrError(const Scenario& scenario,
                                                  const PluginRegistry& registry,
                                                  std::string* error) {
  SimulationConfig config;
  try {
    config = BuildSimulationConfig(scenario);
    return std::make_unique<Simulation>(registry, config);
  } catch (const ScenarioError& e) {
    *error = e.what();
  } catch (const PluginConfigError& e) {
    *error = DescribePluginConfigError(scenario, config, e);
  } catch (const ConfigError& e) {
    *error = scenario.source_file() + ": " + e.what();
  }
  return nullptr;
}

// Builds the run's simulation; on bad input prints the one-line message and returns null.
std::unique_ptr<Simulation> MakeSimulationOrReport(const Scenario& scenario,
                                                   const PluginRegistry& registry) {
  std::string error;
  std::unique_ptr<Simulation> sim = MakeSimulationOrError(scenario, registry, &error);
  if (!sim) std::cerr << "ahcsim: " << error << "\n";
  return sim;
}

bool CreateOutputFolderOrReport(const std::string& folder, const std::string& shown) {
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) {
    std::cerr << "ahcsim: " << shown << ": cannot create output folder: " << ec.message() << "\n";
    return false;
  }
  return true;
}

std::string OutputRateProblem(const Scenario& scenario, double dt_s, std::int64_t* out_every) {
  const double out_steps_f = 1.0 / (scenario.Number("output.rate_hz") * dt_s);
  *out_every = static_cast<std::int64_t>(std::llround(out_steps_f));
  if (*out_every < 1 || std::abs(out_steps_f - static_cast<double>(*out_every)) > 1e-9)
    return scenario.source_file() +
           ": output.rate_hz: " + FormatNumber(scenario.Number("output.rate_hz")) +
           " Hz must divide the step rate " + FormatNumber(1.0 / dt_s) +
           " Hz into a whole number of steps";
  return {};
}

nlohmann::ordered_json RunSummaryJson(const Scenario& scenario, const MetricsAccumulator& metrics,
                                      const std::string& failure, double failure_time_s,
                                      std::int64_t steps, double wall_s, bool interrupted) {
  const Metrics m = metrics.Result();
  const double sim_time = !failure.empty() ? failure_time_s
                          : interrupted
                              ? static_cast<double>(steps) * scenario.Number("run.timestep_s")
                              : scenario.Number("run.duration_s");
  Json j;
  j["scenario"] = scenario.name();
  j["scenario_file"] = scenario.source_file();
  j["controller"] = scenario.Text("controller.type");
  j["seed"] = scenario.Integer("seed");
  j["ahcsim_version"] = AHCSIM_VERSION;
  j["mujoco_version"] = mj_versionString();
  j["complete"] = failure.empty() && !interrupted;
  j["interrupted"] = interrupted;
  j["metrics_settle_s"] = scenario.Number("metrics.settle_s");
  j.update(MetricsJson(m));
  j["sim_time_s"] = sim_time;
  j["wall_time_s"] = wall_s;
  j["realtime_factor"] = wall_s > 0 ? sim_time / wall_s : 0.0;
  j["steps"] = steps;
  Json events = Json::array();
  for (const auto& e : metrics.events()) {
    Json event = {{"time_s", e.time_s}, {"type", e.type}, {"detail", e.detail}};
    if (e.interval) {
      event["end_s"] = e.interval->end_s;
      event["duration_s"] = e.interval->end_s - e.time_s;
      event["open"] = e.interval->open;
      event["payload_heave_p2p_m"] =
          e.interval->payload_heave_max_m - e.interval->payload_heave_min_m;
      event["payload_heave_max_abs_m"] = std::max(std::abs(e.interval->payload_heave_min_m),
                                                  std::abs(e.interval->payload_heave_max_m));
    }
    if (e.valve) {  // relief or makeup: the opening's volume and extreme (docs/convergence.md)
      event["opened_s"] = e.valve->opened_s;
      event["last_flow_s"] = e.valve->last_flow_s;
      event["volume_m3"] = e.valve->volume_m3;
      event["extreme_pressure_Pa"] = e.valve->extreme_pressure_Pa;
    }
    events.push_back(std::move(event));
  }
  j["events"] = events;
  Json counts = Json::object();
  for (const char* type : MetricsAccumulator::kEventTypes)
    counts[type] =
        metrics.event_count(type) + (std::string(type) == "divergence" && !failure.empty());
  j["event_counts"] = counts;
  const StrokeLimitedSummary& limited = metrics.stroke_limited();
  j["stroke_limited"] = {{"count", limited.count},
                         {"total_s", limited.total_s},
                         {"payload_heave_p2p_m", limited.payload_heave_p2p_m},
                         {"payload_heave_max_abs_m", limited.payload_heave_max_abs_m}};
  if (metrics.energy()) j["energy_balance"] = EnergyBalanceJson(*metrics.energy());
  j["extremes"] = ExtremesJson(metrics.Peaks());
  if (const PhaseAccumulator* phases = metrics.phases()) {
    j["phases"] = PhasesJson(*phases);
    j["snap_events"] = SnapEventsJson(*phases);
    const double limit_N = scenario.Number("metrics.swl_N") * scenario.Number("metrics.design_daf");
    j["line_tension"] = {{"max_N", m.max_line_tension_N},
                         {"swl_N", scenario.Number("metrics.swl_N")},
                         {"design_daf", scenario.Number("metrics.design_daf")},
                         {"limit_N", limit_N},
                         {"utilisation", m.max_line_tension_N / limit_N}};
  }
  return j;
}

VesselPrescription RenderVesselPrescription(const Simulation& sim) {
  return [&sim](mjData* d, double t_s) { sim.PrescribeVessel(d, t_s); };
}

std::function<double(double, double, double)> RenderSeaSurface(const Scenario& scenario,
                                                               const Simulation& sim) {
  const SimulationConfig& c = sim.config();
  if (c.crane && c.crane->coupling.waves) {
    std::shared_ptr<const WaveField> waves = c.crane->coupling.waves;
    return
        [waves](double x_m, double y_m, double t_s) { return waves->Elevation_m(x_m, y_m, t_s); };
  }
  const double c_m_per_s = WavePhaseSpeed_m_per_s(scenario);
  std::shared_ptr<const HeaveSignal> heave = c.heave;
  if (!heave) return {};
  return [heave, c_m_per_s](double x_m, double, double t_s) {
    return heave->At(t_s - x_m / c_m_per_s).x_m;
  };
}

RunLoopOutcome RunSteps(const Simulation& sim, mjData* d, std::int64_t n_steps,
                        std::int64_t out_every, MetricsAccumulator* metrics,
                        RunObserver* observer) {
  StepRecord rec;
  std::vector<double> row;
  const int sig_x_p = sim.signal_index("x_p_m");
  RunLoopOutcome outcome;
  std::int64_t k = 0;
  try {
    for (k = 0; k <= n_steps; ++k) {
      observer->BeforeStep(k, d);
      sim.Step(d, &rec);
      observer->AfterStep(k, rec, d);
      if (metrics) metrics->Add(rec);
      if (out_every > 0 && k % out_every == 0) {
        FillRow(rec, sig_x_p, &row);
        observer->Row(row);
      }
      if (observer->StopRequested()) {  // this step is done: stop cleanly
        outcome.interrupted = true;
        ++k;
        break;
      }
    }
  } catch (const DivergenceError& e) {
    outcome.failure = e.what();
    outcome.failure_time_s = e.time_s();
    if (metrics) metrics->AddEvent({e.time_s(), "divergence", e.what()});
  }
  if (EnergyLedger energy; metrics && sim.CylinderEnergy(d, &energy)) metrics->SetEnergy(energy);
  outcome.steps = k;
  return outcome;
}

std::optional<double> CylinderAttribute(const Simulation& sim, const std::string& key) {
  const std::string name = sim.config().cylinder_instance + ":" + key;
  const auto& overrides = sim.config().plugin_overrides;
  if (const auto it = overrides.find(name); it != overrides.end()) {
    double v = 0;
    const std::string& text = it->second;
    const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
    if (r.ec == std::errc()) return v;
  }
  const mjModel* m = sim.model();
  const int id = mj_name2id(m, mjOBJ_NUMERIC, name.c_str());
  if (id >= 0 && m->numeric_size[id] >= 1) return m->numeric_data[m->numeric_adr[id]];
  if (const NumericAttribute* a = sim.cylinder().spec->FindNumeric(key)) return a->default_value;
  return std::nullopt;
}

double CylinderSpoolLimit(const Simulation& sim) {
  return CylinderAttribute(sim, "spool_limit").value_or(kNormalisedSpoolLimit);
}

std::int64_t RunStepCount(const Scenario& scenario, const Simulation& sim) {
  return static_cast<std::int64_t>(
      std::llround(scenario.Number("run.duration_s") / sim.timestep_s()));
}

MetricsAccumulator MakeRunMetrics(const Scenario& scenario, const Simulation& sim) {
  return MetricsAccumulator(sim, scenario.Number("metrics.settle_s"), CylinderSpoolLimit(sim),
                            scenario.Number("metrics.burst_pressure_Pa"));
}

nlohmann::ordered_json RunSummaryWithFaults(const Scenario& scenario,
                                            const MetricsAccumulator& metrics,
                                            const RunLoopOutcome& outcome, double wall_s) {
  Json j = RunSummaryJson(scenario, metrics, outcome.failure, outcome.failure_time_s, outcome.steps,
                          wall_s, outcome.interrupted);
  j["faults"] = FaultReportJson(scenario, metrics.events());
  return j;
}

namespace {

// `ahcsim run`'s side of the loop: video frames, plots, the CSV, the progress line, interrupts.
class CommandObserver : public RunObserver {
 public:
  CommandObserver(FrameRecorder* video, RunPlots* plots, CsvWriter* csv, ProgressLine* progress,
                  double duration_s)
      : video_(video),
        plots_(plots),
        csv_(csv),
        progress_(progress),
        duration_s_(duration_s),
        wall0_(std::chrono::steady_clock::now()) {}
  void BeforeStep(std::int64_t, mjData* d) override {
    if (video_) video_->BeforeStep(d);
  }
  void AfterStep(std::int64_t k, const StepRecord& r, mjData* d) override {
    if (video_) video_->AfterStep(r, d);
    if (plots_) plots_->Add(r);
    if ((k & 1023) == 0) progress_->Update(r.time_s, duration_s_, wall_s());
  }
  void Row(std::span<const double> row) override { csv_->WriteRow(row); }
  bool StopRequested() override { return InterruptRequested(); }
  double wall_s() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0_).count();
  }

 private:
  FrameRecorder* video_;
  RunPlots* plots_;
  CsvWriter* csv_;
  ProgressLine* progress_;
  double duration_s_;
  std::chrono::steady_clock::time_point wall0_;
};

// `ahcsim render --still`'s side of the loop: the one frame; the run ends once it is rendered.
class StillObserver : public RunObserver {
 public:
  explicit StillObserver(FrameRecorder* still) : still_(still) {}
  void BeforeStep(std::int64_t, mjData* d) override { still_->BeforeStep(d); }
  void AfterStep(std::int64_t, const StepRecord& r, mjData* d) override { still_->AfterStep(r, d); }
  bool StopRequested() override { return still_->done(); }

 private:
  FrameRecorder* still_;
};

}  // namespace

namespace {

// A run's settings checked against the step before anything is written; the message, or empty.
std::string RunSettingsProblem(const Scenario& scenario, double dt_s, bool want_video,
                               std::int64_t* out_every) {
  if (std::string bad = OutputRateProblem(scenario, dt_s, out_every); !bad.empty()) return bad;
  if (want_video) return CheckRenderKeys(scenario, dt_s);
  return {};
}

// DIR/video.mp4: frames at t = j/fps, rendered from a copy of the state (the run is unaffected).
struct VideoOutput {
  std::unique_ptr<EncoderThread> encoder;
  std::unique_ptr<FrameRecorder> recorder;
};

// Throws RenderError when there is no GL context or the encoder cannot start.
VideoOutput StartVideo(const Simulation& sim, const RenderSettings& render, const std::string& dir,
                       double duration_s) {
  VideoOutput v;
  Mp4Config mp4;
  mp4.width_px = render.scene.canvas.width_px;
  mp4.height_px = render.scene.canvas.height_px;
  mp4.fps = render.fps;
  mp4.crf = render.crf;
  v.encoder = std::make_unique<EncoderThread>(dir + "/video.mp4", mp4);
  EncoderThread* encoder = v.encoder.get();
  v.recorder = std::make_unique<FrameRecorder>(
      sim, render.scene, RenderVesselPrescription(sim), render.labels,
      FrameTimes::Video(render.fps, duration_s),
      [encoder](const RgbImage& frame, double) { encoder->Push(frame); });
  return v;
}

Json VideoJson(const RenderSettings& render, std::int64_t frames, const std::string& camera) {
  return {{"file", "video.mp4"},
          {"frames", frames},
          {"fps", render.fps},
          {"width_px", render.scene.canvas.width_px},
          {"height_px", render.scene.canvas.height_px},
          {"camera", camera}};
}

// The process's peak resident set so far: /proc/self/status's VmHWM (this image's own high-water
// mark), else getrusage's ru_maxrss, which also counts the parent's pages a fork copied before
// the exec. Both are in KiB.
std::int64_t PeakRssBytes() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::stoll(line.substr(6)) * 1024;
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<std::int64_t>(usage.ru_maxrss) * 1024;
}

int ReportRenderError(const RenderError& e) {
  std::cerr << "ahcsim: " << e.what() << "\n";
  return 4;
}

// The run's last line and exit status: 3 diverged, 130/143 interrupted, else 0.
int ReportRunEnd(const Scenario& scenario, const RunOptions& options, const std::string& dir,
                 const RunLoopOutcome& outcome, const Json& summary, const Metrics& m,
                 double wall_s) {
  if (!outcome.failure.empty()) {
    std::cerr << "ahcsim: " << scenario.source_file() << ": " << outcome.failure << "\n";
    return 3;
  }
  if (outcome.interrupted) {
    std::cerr << "ahcsim: " << scenario.source_file() << ": interrupted by "
              << InterruptSignalName()
              << " at t = " << FormatNumber(summary["sim_time_s"].get<double>())
              << " s; outputs so far kept in " << dir << "/ (\"complete\": false)\n";
    return InterruptExitStatus();
  }
  if (!options.quiet)
    std::cerr << "ahcsim: " << scenario.name() << ": "
              << FormatNumber(scenario.Number("run.duration_s")) << " s in " << FormatNumber(wall_s)
              << " s wall, efficiency " << FormatNumber(m.compensation_efficiency)
              << ", max tracking error " << FormatNumber(m.max_tracking_error_m) << " m -> " << dir
              << "/\n";
  return 0;
}

}  // namespace

int RunScenarioCommand(const Scenario& scenario, const RunOptions& options) {
  const bool want_video = options.video || scenario.Flag("output.video");
  // The video's OSMesa is opened on the other core while the model loads (docs/performance.md,
  // "Start-up and memory"); the thread is joined on every return. Plots need no OpenGL.
  std::jthread gl_preload;
  if (want_video) gl_preload = std::jthread(PreloadOpenGl);
  const PluginRegistry registry = MakeDefaultRegistry();
  const std::unique_ptr<Simulation> sim = MakeSimulationOrReport(scenario, registry);
  if (!sim) return 2;
  const double duration = scenario.Number("run.duration_s");
  std::int64_t out_every = 0;
  if (const std::string bad =
          RunSettingsProblem(scenario, sim->timestep_s(), want_video, &out_every);
      !bad.empty()) {
    std::cerr << "ahcsim: " << bad << "\n";
    return 2;
  }
  const std::string dir =
      options.output_dir.empty() ? "renders/" + scenario.name() : options.output_dir;
  if (!CreateOutputFolderOrReport(dir, dir)) return 2;
  CsvWriter csv(dir + "/timeseries.csv", CsvColumns(*sim));
  MetricsAccumulator metrics = MakeRunMetrics(scenario, *sim);
  std::optional<RunPlots> plots;
  if (scenario.Flag("output.plots")) plots.emplace(*sim, duration);
  const RenderSettings render = BuildRenderSettings(scenario, *sim);
  VideoOutput video;
  try {
    if (want_video) video = StartVideo(*sim, render, dir, duration);
  } catch (const RenderError& e) {
    return ReportRenderError(e);
  }

  mjData* d = sim->MakeData();
  ProgressLine progress(!options.quiet && isatty(STDERR_FILENO));
  CommandObserver observer(video.recorder.get(), plots ? &*plots : nullptr, &csv, &progress,
                           duration);
  RunLoopOutcome outcome;
  try {
    outcome = RunSteps(*sim, d, RunStepCount(scenario, *sim), out_every, &metrics, &observer);
  } catch (const RenderError& e) {
    progress.Finish();
    mj_deleteData(d);
    return ReportRenderError(e);
  }
  progress.Finish();
  mj_deleteData(d);
  const std::int64_t frames = video.recorder ? video.recorder->frames_done() : 0;
  try {
    if (video.encoder) video.encoder->Commit();
  } catch (const RenderError& e) {
    return ReportRenderError(e);
  }
  video.recorder.reset();  // releases the GL context
  csv.Commit();            // waits for the CSV worker's last rows: part of the run's wall time
  const double wall_s = observer.wall_s();

  Json j = RunSummaryWithFaults(scenario, metrics, outcome, wall_s);
  if (want_video) j["video"] = VideoJson(render, frames, scenario.Text("output.camera"));
  const Metrics m = metrics.Result();
  // The plots (drawn on the CPU, no OpenGL) come before summary.json so that its
  // peak_rss_bytes covers them; summary.json is written even when they fail, as before.
  std::optional<RenderError> plot_error;
  try {
    if (plots) plots->Write(dir + "/plots");
  } catch (const RenderError& e) {
    plot_error = e;
  }
  j["peak_rss_bytes"] = PeakRssBytes();
  WriteFileAtomically(dir + "/summary.json", j.dump(2) + "\n");
  if (plot_error) return ReportRenderError(*plot_error);
  return ReportRunEnd(scenario, options, dir, outcome, j, m, wall_s);
}

int RenderStillCommand(const Scenario& scenario, const StillOptions& options) {
  const PluginRegistry registry = MakeDefaultRegistry();
  const std::unique_ptr<Simulation> sim = MakeSimulationOrReport(scenario, registry);
  if (!sim) return 2;
  const double duration = scenario.Number("run.duration_s");
  if (!(options.time_s >= 0 && options.time_s <= duration)) {
    std::cerr << "ahcsim: " << scenario.source_file()
              << ": --still: " << FormatNumber(options.time_s)
              << " s is outside the run (valid: 0 .. run.duration_s = " << FormatNumber(duration)
              << " s)\n";
    return 2;
  }
  if (const std::string bad = CheckRenderKeys(scenario, sim->timestep_s()); !bad.empty()) {
    std::cerr << "ahcsim: " << bad << "\n";
    return 2;
  }
  const std::string path = options.output_path.empty() ? "renders/" + scenario.name() + "/still.png"
                                                       : options.output_path;
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty()) std::filesystem::create_directories(parent, ec);
  if (ec) {
    std::cerr << "ahcsim: " << parent.string() << ": cannot create folder: " << ec.message()
              << "\n";
    return 2;
  }
  const RenderSettings render = BuildRenderSettings(scenario, *sim);
  mjData* d = nullptr;
  RunLoopOutcome outcome;
  try {
    FrameRecorder still(*sim, render.scene, RenderVesselPrescription(*sim), render.labels,
                        FrameTimes::Still(options.time_s), [&path](const RgbImage& frame, double) {
                          WritePng(path, frame, PngRowFilter::kAdaptive);
                        });
    StillObserver observer(&still);
    d = sim->MakeData();
    outcome = RunSteps(*sim, d, RunStepCount(scenario, *sim), 0, nullptr, &observer);
  } catch (const RenderError& e) {
    mj_deleteData(d);
    std::cerr << "ahcsim: " << e.what() << "\n";
    return 4;
  }
  mj_deleteData(d);
  if (!outcome.failure.empty()) {
    std::cerr << "ahcsim: " << scenario.source_file() << ": " << outcome.failure
              << " (before the still time)\n";
    return 3;
  }
  if (!options.quiet)
    std::cerr << "ahcsim: " << scenario.name() << ": t = " << FormatNumber(options.time_s)
              << " s -> " << path << "\n";
  return 0;
}

}  // namespace ahcsim

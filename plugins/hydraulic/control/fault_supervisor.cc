#include "plugins/hydraulic/control/fault_supervisor.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "io/number_format.h"
#include "plugins/hydraulic/control/spool_response.h"

namespace ahcsim {
namespace {

enum Detector : int {
  kMruNonFinite = 0,
  kMruStale,
  kMruRateInconsistent,
  kStrokeNonFinite,
  kStrokeOutOfRange,
  kStrokeStale,
  kStrokeRateInconsistent,
  kPressureNonFinite,
  kPressureOutOfRange,
  kPressureStale,
  kValveFlowMismatch,
  kValveNotResponding,
  kSupplyLost,
  kNumDetectors
};

constexpr std::array<const char*, kNumDetectors> kDetectorNames = {"mru_nonfinite",
                                                                   "mru_stale",
                                                                   "mru_heave_rate_inconsistent",
                                                                   "stroke_nonfinite",
                                                                   "stroke_out_of_range",
                                                                   "stroke_stale",
                                                                   "stroke_rate_inconsistent",
                                                                   "pressure_nonfinite",
                                                                   "pressure_out_of_range",
                                                                   "pressure_stale",
                                                                   "valve_flow_mismatch",
                                                                   "valve_not_responding",
                                                                   "supply_lost"};

// MRU faults leave the plant loop intact (the command was sane when the reference went bad), so
// the spool ramps from its last command to closed; after any other fault the command cannot be
// trusted (wrong pressure or stroke feedback, a valve that does not follow), so spool and
// blocking valves close at once.
bool RampsToSafeState(int detector) {
  return detector <= kMruRateInconsistent;
}

enum Mode : int { kNormal = 0, kRamping = 1, kSafe = 2 };

// Supervisor slots, after the inner controller's state.
enum Slot : int {
  kMode = 0,
  kTripped,        // bit mask of the detectors that have tripped
  kRaised,         // bit mask of the detectors that tripped at the last sample
  kSafeRaised,     // 1 when the last sample reached the safe state
  kFirstDetector,  // the detector that started the response, −1 before
  kDetectTime,
  kRampFrom,  // command at detection
  kCommand,   // the command held since the last sample
  kPrevHeave,
  kPrevHeaveRate,
  kPrevHeaveAccel,
  kMruStaleTime,
  kHeaveIntegral,
  kHeaveResidual,
  kPrevStroke,
  kPrevStrokeRate,
  kStrokeStaleTime,
  kStrokeStaleMotion,
  kStrokeIntegral,
  kStrokeResidual,
  kPrevPi,
  kPrevPo,
  kPiStaleTime,
  kPoStaleTime,
  kPiStaleTravel,
  kPoStaleTravel,
  kFlowResidualI,
  kFlowResidualO,
  kCollapseTime,
  kSeeded,      // 1 once a sample has given every detector its previous values
  kStartTime,   // time of the first sample
  kFlowModelI,  // the chambers' model rates, low-passed like the residuals
  kFlowModelO,
  kFlowMargin,        // min over the chambers of |residual| / threshold (0 when the signs differ)
  kSpoolCommandLow,   // valve response: command and estimated spool, low-passed
  kSpoolEstimateLow,  // (response_filter_s)
  kAnchorCommand,     // ... their values at the anchor sample, and its time (−1: none)
  kAnchorEstimate,
  kAnchorTime,
  kResponseRatio,
  kCommandIntegral,  // ∫u dt since the last new stroke or pressure sample
  kSinceSample,      // time since that sample
  kPredictedRate,    // the valve model's stroke rate at that sample
  kSpoolModelX,      // the datasheet spool driven by the command (position, velocity)
  kSpoolModelV,
  kSpoolIntegral,    // ∫ model spool position dt since the last new sample
  kResponseAge,      // time the response filters have run since their restart (−1: restart)
  kNoiseMeanSquare,  // running mean of the squared sample-to-sample change of x̂ − model
  kNoiseTime,        // time that mean has run (a running mean until response_noise_filter_s)
  kPrevEstimate,     // implied minus model spool position at the previous sample
  kResponseStep,     // the command step the response check currently requires
  kSlowSpoolX,       // the slowest spool of the uncertainty (flow check): position, velocity,
  kSlowSpoolV,
  kSlowSpoolIntegral,  // and ∫ its position dt since the last new sample
  kFlowRestart,        // 1: the flow residuals restart at the next sample in the band
  kSlowCommandLow,     // valve response under the uncertainty: the slowest spool, low-passed,
  kAnchorSlowCommand,  // and at the anchor;
  kCornerLow,          // kCorners slots: the implied spool at each corner of the uncertainty,
  kCornerAnchor = kCornerLow + 2,  // low-passed, and (kCorners slots) at the anchor
  kCornerEnd = kCornerAnchor + 2,
  kTripValue = kCornerEnd,  // kNumDetectors slots: the value each detector tripped on
  kSlots = kTripValue + kNumDetectors
};

constexpr std::array<const char*, 9> kOwnDiagnostics = {"sup_mode",
                                                        "sup_tripped",
                                                        "sup_heave_residual_m",
                                                        "sup_stroke_residual_m",
                                                        "sup_flow_residual_i_m_per_s",
                                                        "sup_flow_residual_o_m_per_s",
                                                        "sup_flow_check_ratio",
                                                        "sup_valve_response_ratio",
                                                        "sup_valve_response_step"};

// The ends of the β uncertainty at which the response check also evaluates the implied spool.
constexpr int kCorners = 2;

// Half a sample of slack when comparing accumulated times with a window.
constexpr double kTimeSlack = 0.5;

bool Finite(std::initializer_list<double> values) {
  for (double v : values)
    if (!std::isfinite(v)) return false;
  return true;
}

double SignedRoot(double x) {
  return std::copysign(std::sqrt(std::abs(x)), x);
}

void RequirePositive(const char* field, double value) {
  if (!(std::isfinite(value) && value > 0.0))
    throw std::invalid_argument(std::string(field) + " = " + FormatNumber(value) +
                                ": must be finite and > 0");
}

void Validate(const FaultSupervisorConfig& c) {
  if (!(std::isfinite(c.ramp_s) && c.ramp_s >= 0.0))
    throw std::invalid_argument("ramp_s = " + FormatNumber(c.ramp_s) + ": must be finite and >= 0");
  RequirePositive("stale_window_s", c.stale_window_s);
  RequirePositive("heave_min_change_m", c.heave_min_change_m);
  RequirePositive("stroke_min_change_m", c.stroke_min_change_m);
  RequirePositive("pressure_stale_window_s", c.pressure_stale_window_s);
  RequirePositive("pressure_min_stroke_travel_m", c.pressure_min_stroke_travel_m);
  RequirePositive("heave_residual_m", c.heave_residual_m);
  RequirePositive("stroke_residual_m", c.stroke_residual_m);
  RequirePositive("integrator_leak_s", c.integrator_leak_s);
  RequirePositive("residual_filter_s", c.residual_filter_s);
  if (!(std::isfinite(c.arming_s) && c.arming_s >= 0.0))
    throw std::invalid_argument("arming_s = " + FormatNumber(c.arming_s) +
                                ": must be finite and >= 0");
  if (!(std::isfinite(c.flow_residual_fraction) && c.flow_residual_fraction >= 0.0))
    throw std::invalid_argument(
        "flow_residual_fraction = " + FormatNumber(c.flow_residual_fraction) +
        ": must be finite and >= 0");
  if (!(std::isfinite(c.stroke_range_margin_m) && c.stroke_range_margin_m >= 0.0))
    throw std::invalid_argument("stroke_range_margin_m = " + FormatNumber(c.stroke_range_margin_m) +
                                ": must be finite and >= 0");
  if (!(std::isfinite(c.pressure_min_Pa) && std::isfinite(c.pressure_max_Pa) &&
        c.pressure_min_Pa < c.pressure_max_Pa))
    throw std::invalid_argument(
        "pressure_max_Pa = " + FormatNumber(c.pressure_max_Pa) +
        ": must be finite and above pressure_min_Pa = " + FormatNumber(c.pressure_min_Pa));
  RequirePositive("flow_residual_m_per_s", c.flow_residual_m_per_s);
  RequirePositive("flow_filter_s", c.flow_filter_s);
  RequirePositive("flow_spool_min_frequency_Hz", c.flow_spool_min_frequency_Hz);
  RequirePositive("beta_min_fraction", c.beta_min_fraction);
  if (!(std::isfinite(c.supply_pressure_fraction) && c.supply_pressure_fraction >= 0.0 &&
        c.supply_pressure_fraction < 1.0))
    throw std::invalid_argument(
        "supply_pressure_fraction = " + FormatNumber(c.supply_pressure_fraction) +
        ": must be finite, >= 0 and < 1");
  if (!(std::isfinite(c.end_stop_margin_m) && c.end_stop_margin_m >= 0.0))
    throw std::invalid_argument("end_stop_margin_m = " + FormatNumber(c.end_stop_margin_m) +
                                ": must be finite and >= 0");
  if (!(std::isfinite(c.beta_max_fraction) && c.beta_max_fraction >= c.beta_min_fraction))
    throw std::invalid_argument(
        "beta_max_fraction = " + FormatNumber(c.beta_max_fraction) +
        ": must be finite and >= beta_min_fraction = " + FormatNumber(c.beta_min_fraction));
  RequirePositive("response_window_s", c.response_window_s);
  RequirePositive("response_command_step", c.response_command_step);
  RequirePositive("response_filter_s", c.response_filter_s);
  RequirePositive("response_min_time_s", c.response_min_time_s);
  RequirePositive("response_noise_sigmas", c.response_noise_sigmas);
  RequirePositive("response_noise_filter_s", c.response_noise_filter_s);
  if (!(std::isfinite(c.response_settle_s) && c.response_settle_s >= 0.0))
    throw std::invalid_argument("response_settle_s = " + FormatNumber(c.response_settle_s) +
                                ": must be finite and >= 0");
  if (c.spool_dynamics) {
    RequirePositive("spool_natural_frequency_Hz", c.spool_natural_frequency_Hz);
    RequirePositive("spool_damping_ratio", c.spool_damping_ratio);
  }
  if (!(std::isfinite(c.response_min_ratio) && c.response_min_ratio < 1.0))
    throw std::invalid_argument("response_min_ratio = " + FormatNumber(c.response_min_ratio) +
                                ": must be finite and < 1");
  if (!(std::isfinite(c.flow_check_min_Pa) && std::isfinite(c.flow_check_max_Pa) &&
        c.flow_check_min_Pa < c.flow_check_max_Pa))
    throw std::invalid_argument(
        "flow_check_max_Pa = " + FormatNumber(c.flow_check_max_Pa) +
        ": must be finite and above flow_check_min_Pa = " + FormatNumber(c.flow_check_min_Pa));
  RequirePositive("supply_collapse_Pa", c.supply_collapse_Pa);
  RequirePositive("supply_collapse_s", c.supply_collapse_s);
  RequirePositive("supply_collapse_min_spool", c.supply_collapse_min_spool);
  RequirePositive("nominal.A_i_m2", c.nominal.A_i_m2);
  RequirePositive("nominal.A_o_m2", c.nominal.A_o_m2);
  RequirePositive("nominal.stroke_m", c.nominal.stroke_m);
  RequirePositive("nominal.V_i_dead_m3", c.nominal.V_i_dead_m3);
  RequirePositive("nominal.V_o_dead_m3", c.nominal.V_o_dead_m3);
  RequirePositive("nominal.beta_Pa", c.nominal.beta_Pa);
  RequirePositive("nominal.k_v", c.nominal.k_v);
}

class FaultSupervisor final : public Controller {
 public:
  FaultSupervisor(std::shared_ptr<const Controller> inner, const FaultSupervisorConfig& c)
      : inner_(std::move(inner)),
        c_(c),
        inner_size_(inner_->state_size()),
        spool_omega_rad_per_s_(2.0 * M_PI * c.spool_natural_frequency_Hz),
        slow_spool_omega_rad_per_s_(2.0 * M_PI * c.flow_spool_min_frequency_Hz) {
    for (const char* n : inner_->DiagnosticNames()) diagnostic_names_.push_back(n);
    inner_diagnostics_ = diagnostic_names_.size();
    diagnostic_names_.insert(diagnostic_names_.end(), kOwnDiagnostics.begin(),
                             kOwnDiagnostics.end());
  }

  std::string name() const override { return inner_->name(); }
  int state_size() const override { return inner_size_ + kSlots; }

  void Reset(const Measurements& first, std::span<double> state) const override {
    inner_->Reset(first, Inner(state));
    std::span<double> s = Own(state);
    std::fill(s.begin(), s.end(), 0.0);
    s[kFirstDetector] = -1.0;
    s[kStartTime] = first.time_s;
    s[kResponseRatio] = 1.0;
    s[kAnchorTime] = -1.0;
    s[kResponseAge] = -1.0;
    s[kResponseStep] = c_.response_command_step;
    // Finite starting points only: a channel that is already broken trips at the first sample.
    const auto seed = [](double v) { return std::isfinite(v) ? v : 0.0; };
    s[kPrevHeave] = s[kHeaveIntegral] = seed(first.heave_m);
    s[kPrevHeaveRate] = seed(first.heave_rate_m_per_s);
    s[kPrevHeaveAccel] = seed(first.heave_accel_m_per_s2);
    s[kPrevStroke] = s[kStrokeIntegral] = seed(first.stroke_m);
    s[kPrevStrokeRate] = seed(first.stroke_rate_m_per_s);
    s[kPrevPi] = seed(first.P_i_Pa);
    s[kPrevPo] = seed(first.P_o_Pa);
  }

  // (measurements, state) => spool command: the inner command while every check passes, then
  // the ramp to closed or closed; advances the detectors by one period dt_s.
  double Command(const Measurements& y, std::span<double> state, double dt_s) const override {
    std::span<double> s = Own(state);
    s[kRaised] = 0.0;
    s[kSafeRaised] = 0.0;
    const std::uint32_t newly = RunDetectors(y, s, dt_s);
    if (newly != 0) {
      s[kTripped] = static_cast<double>(Bits(s[kTripped]) | newly);
      s[kRaised] = static_cast<double>(newly);
      if (static_cast<int>(s[kMode]) == kNormal) {
        StartResponse(newly, y.time_s, s);
      } else if (static_cast<int>(s[kMode]) == kRamping && !AllRamp(newly)) {
        s[kMode] = kSafe;  // a fault that forbids the ramp arrived during it: close now
        s[kSafeRaised] = 1.0;
      }
    }
    double u = 0.0;
    switch (static_cast<int>(s[kMode])) {
      case kNormal:
        u = inner_->Command(y, Inner(state), dt_s);
        break;
      case kRamping: {
        const double elapsed = y.time_s - s[kDetectTime];
        const double f = c_.ramp_s > 0.0 ? 1.0 - elapsed / c_.ramp_s : 0.0;
        if (f <= 1e-12) {
          s[kMode] = kSafe;
          s[kSafeRaised] = 1.0;
        } else {
          u = s[kRampFrom] * f;
        }
        break;
      }
      default:
        break;
    }
    s[kCommand] = u;
    return u;
  }

  bool BlockingValveClosed(std::span<const double> state) const override {
    return static_cast<int>(state[static_cast<std::size_t>(inner_size_) + kMode]) == kSafe;
  }

  void Events(std::span<const double> state, std::vector<ControllerEvent>* out) const override {
    const std::span<const double> s = state.subspan(static_cast<std::size_t>(inner_size_));
    const std::uint32_t raised = Bits(s[kRaised]);
    const int first = static_cast<int>(s[kFirstDetector]);
    for (int d = 0; d < kNumDetectors; ++d) {
      if (!(raised & (1u << d))) continue;
      std::string detail =
          std::string(kDetectorNames[d]) + ": " + Describe(d, s[kTripValue + d], s[kResponseStep]);
      if (d == first) {
        detail += RampsToSafeState(d) && c_.ramp_s > 0.0
                      ? "; response: spool ramps to closed over " + FormatNumber(c_.ramp_s) +
                            " s, then the blocking valves close"
                      : "; response: spool and blocking valves close at once";
      }
      out->push_back({"fault_detected", detail});
    }
    if (s[kSafeRaised] != 0.0) {
      out->push_back({"safe_state",
                      "spool closed, blocking valves closed (hydraulically locked; "
                      "the passive support carries the load) after " +
                          std::string(kDetectorNames[first])});
    }
  }

  std::span<const char* const> DiagnosticNames() const override { return diagnostic_names_; }

  void Diagnostics(std::span<const double> state, std::span<double> out) const override {
    inner_->Diagnostics(state.first(static_cast<std::size_t>(inner_size_)),
                        out.first(std::min(out.size(), inner_diagnostics_)));
    if (out.size() < diagnostic_names_.size()) return;
    const std::span<const double> s = state.subspan(static_cast<std::size_t>(inner_size_));
    const double own[] = {s[kMode],           s[kTripped],       s[kHeaveResidual],
                          s[kStrokeResidual], s[kFlowResidualI], s[kFlowResidualO],
                          s[kFlowMargin],     s[kResponseRatio], s[kResponseStep]};
    std::copy(std::begin(own), std::end(own), out.begin() + static_cast<long>(inner_diagnostics_));
  }

 private:
  std::span<double> Inner(std::span<double> state) const {
    return state.first(static_cast<std::size_t>(inner_size_));
  }
  std::span<double> Own(std::span<double> state) const {
    return state.subspan(static_cast<std::size_t>(inner_size_));
  }
  static std::uint32_t Bits(double v) { return static_cast<std::uint32_t>(v); }

  static bool AllRamp(std::uint32_t detectors) {
    for (int d = 0; d < kNumDetectors; ++d)
      if ((detectors & (1u << d)) && !RampsToSafeState(d)) return false;
    return true;
  }

  // The first trip picks the response; of several at one sample the stricter one (close at once).
  void StartResponse(std::uint32_t newly, double t_s, std::span<double> s) const {
    int chosen = -1;
    for (int d = 0; d < kNumDetectors; ++d) {
      if (!(newly & (1u << d))) continue;
      if (chosen < 0 || (RampsToSafeState(chosen) && !RampsToSafeState(d))) chosen = d;
    }
    s[kFirstDetector] = chosen;
    s[kDetectTime] = t_s;
    s[kRampFrom] = s[kCommand];
    if (RampsToSafeState(chosen) && c_.ramp_s > 0.0 && s[kCommand] != 0.0) {
      s[kMode] = kRamping;
    } else {
      s[kMode] = kSafe;
      s[kSafeRaised] = 1.0;
    }
  }

  // Records a trip (once per detector) with the value that tripped it.
  void Trip(int d, double value, std::span<double> s, std::uint32_t* newly) const {
    if (Bits(s[kTripped]) & (1u << d)) return;
    if (*newly & (1u << d)) return;
    *newly |= 1u << d;
    s[kTripValue + d] = std::isfinite(value) ? value : 0.0;
  }

  // Within end_stop_margin_m of a stroke end the stop, not the valve, may hold the cylinder
  // (the nominal model has no stop): the valve, supply and stroke-stale checks pause there.
  bool AtEndStop(double stroke_m) const {
    return std::abs(stroke_m) > 0.5 * c_.nominal.stroke_m - c_.end_stop_margin_m;
  }

  struct Finiteness {
    bool mru, stroke, pressure;
  };

  // (y, previous samples, command held since the last sample) => newly tripped detectors;
  // updates every detector's filter and memory.
  std::uint32_t RunDetectors(const Measurements& y, std::span<double> s, double dt) const {
    std::uint32_t newly = 0;
    const Finiteness ok = CheckRanges(y, s, &newly);
    // Reset saw the same sample as the first Command: differences and integrals start at the
    // second sample.
    if (s[kSeeded] != 0.0) {
      const double elapsed_s = y.time_s - s[kStartTime];
      // Until armed, the detectors learn (filters, integrators) but do not trip.
      std::uint32_t learning = 0;
      const bool armed = elapsed_s >= c_.arming_s - kTimeSlack * dt;
      std::uint32_t* trips = armed ? &newly : &learning;
      if (ok.mru) CheckMru(y, elapsed_s, s, dt, trips);
      // Once the blocking valves are closed the servo valve is cut off: its checks stop.
      const bool valve_live = static_cast<int>(s[kMode]) != kSafe;
      double predicted_rate_m_per_s = 0.0;
      if (valve_live && ok.stroke && ok.pressure)
        predicted_rate_m_per_s = CheckValve(y, armed, s, dt, trips);
      if (valve_live && ok.pressure) CheckSupply(y, s, dt, trips);
      if (ok.stroke) CheckStroke(y, predicted_rate_m_per_s, elapsed_s, s, dt, trips);
      if (ok.pressure) CheckPressureStale(y, ok.stroke, s, dt, trips);
    }
    s[kSeeded] = 1.0;
    if (ok.mru) {
      s[kPrevHeave] = y.heave_m;
      s[kPrevHeaveRate] = y.heave_rate_m_per_s;
      s[kPrevHeaveAccel] = y.heave_accel_m_per_s2;
    }
    if (ok.stroke) {
      s[kPrevStroke] = y.stroke_m;
      s[kPrevStrokeRate] = y.stroke_rate_m_per_s;
    }
    if (ok.pressure) {
      s[kPrevPi] = y.P_i_Pa;
      s[kPrevPo] = y.P_o_Pa;
    }
    return newly;
  }

  // Instant checks: not a number, outside the range a working sensor reads.
  Finiteness CheckRanges(const Measurements& y, std::span<double> s, std::uint32_t* newly) const {
    const Finiteness ok{Finite({y.heave_m, y.heave_rate_m_per_s, y.heave_accel_m_per_s2, y.roll_rad,
                                y.pitch_rad, y.roll_rate_rad_per_s, y.pitch_rate_rad_per_s,
                                y.roll_accel_rad_per_s2, y.pitch_accel_rad_per_s2}),
                        Finite({y.stroke_m, y.stroke_rate_m_per_s}), Finite({y.P_i_Pa, y.P_o_Pa})};
    if (!ok.mru) Trip(kMruNonFinite, 0.0, s, newly);
    if (!ok.stroke) Trip(kStrokeNonFinite, 0.0, s, newly);
    if (!ok.pressure) Trip(kPressureNonFinite, 0.0, s, newly);
    if (ok.stroke && std::abs(y.stroke_m) > 0.5 * c_.nominal.stroke_m + c_.stroke_range_margin_m)
      Trip(kStrokeOutOfRange, y.stroke_m, s, newly);
    if (ok.pressure)
      for (double p : {y.P_i_Pa, y.P_o_Pa})
        if (p < c_.pressure_min_Pa || p > c_.pressure_max_Pa)
          Trip(kPressureOutOfRange, p, s, newly);
    return ok;
  }

  // The complementary residual of a position z and its rate ż:
  //   ẑ_k = ẑ_{k−1} + dt·(ż_{k−1} + ż_k)/2 + (dt/τ)·(z_{k−1} − ẑ_{k−1}),  e = z − ẑ low-passed,
  // with τ = min(t, integrator_leak_s), t the time since the first sample.
  void UpdateResidual(double z, double z_rate, int prev_z, int prev_rate, int integral,
                      int residual, double elapsed_s, std::span<double> s, double dt) const {
    const double tau_s = std::clamp(elapsed_s, dt, c_.integrator_leak_s);
    s[integral] += 0.5 * dt * (s[prev_rate] + z_rate) + dt / tau_s * (s[prev_z] - s[integral]);
    s[residual] += dt / (c_.residual_filter_s + dt) * ((z - s[integral]) - s[residual]);
  }

  void CheckMru(const Measurements& y, double elapsed_s, std::span<double> s, double dt,
                std::uint32_t* newly) const {
    const bool same = y.heave_m == s[kPrevHeave] && y.heave_rate_m_per_s == s[kPrevHeaveRate] &&
                      y.heave_accel_m_per_s2 == s[kPrevHeaveAccel];
    s[kMruStaleTime] = same ? s[kMruStaleTime] + dt : 0.0;
    const double T = s[kMruStaleTime];
    // The motion the held rate and acceleration imply over the unchanged stretch.
    const double expected_m =
        std::abs(y.heave_rate_m_per_s) * T + 0.5 * std::abs(y.heave_accel_m_per_s2) * T * T;
    if (T >= c_.stale_window_s - kTimeSlack * dt && expected_m > c_.heave_min_change_m)
      Trip(kMruStale, expected_m, s, newly);
    UpdateResidual(y.heave_m, y.heave_rate_m_per_s, kPrevHeave, kPrevHeaveRate, kHeaveIntegral,
                   kHeaveResidual, elapsed_s, s, dt);
    if (std::abs(s[kHeaveResidual]) > c_.heave_residual_m)
      Trip(kMruRateInconsistent, s[kHeaveResidual], s, newly);
  }

  // The nominal valve and chamber model with the held command and the measured pressures =>
  // the stroke rate each chamber's continuity implies (returned: their mean), and the spool
  // position the measured flows imply. Two checks, paused while a pressure is outside the band
  // where a relief or anti-cavitation valve may flow (the model has neither):
  //   valve_flow_mismatch:  measured − implied stroke rate, low-passed, beyond
  //                         flow_residual_m_per_s + flow_residual_fraction·|implied| in both
  //                         chambers with the same sign;
  //   valve_not_responding: the spool position the measured flows imply does not follow the
  //                         datasheet spool driven by the command (CheckResponse).
  double CheckValve(const Measurements& y, bool armed, std::span<double> s, double dt,
                    std::uint32_t* newly) const {
    const NominalModel& n = c_.nominal;
    // The sensors may sample slower than the controller (zero-order hold): the model is
    // evaluated when a new stroke or pressure sample arrives, over the time T since the last
    // one, with the command averaged over it, and the position of the datasheet spool driven
    // by the command held over dt (trapezoidal mean; the command itself without spool
    // dynamics).
    if (c_.spool_dynamics) {
      const double before = s[kSpoolModelX];
      AdvanceSpool(spool_omega_rad_per_s_, c_.spool_damping_ratio, s[kCommand], dt,
                   &s[kSpoolModelX], &s[kSpoolModelV]);
      s[kSpoolIntegral] += 0.5 * (before + s[kSpoolModelX]) * dt;
    } else {
      s[kSpoolIntegral] += s[kCommand] * dt;
    }
    const double slow_before = s[kSlowSpoolX];
    AdvanceSpool(slow_spool_omega_rad_per_s_, c_.spool_damping_ratio, s[kCommand], dt,
                 &s[kSlowSpoolX], &s[kSlowSpoolV]);
    s[kSlowSpoolIntegral] += 0.5 * (slow_before + s[kSlowSpoolX]) * dt;
    s[kCommandIntegral] += s[kCommand] * dt;
    s[kSinceSample] += dt;
    const bool new_sample = y.P_i_Pa != s[kPrevPi] || y.P_o_Pa != s[kPrevPo] ||
                            y.stroke_m != s[kPrevStroke] ||
                            y.stroke_rate_m_per_s != s[kPrevStrokeRate];
    if (!new_sample) return s[kPredictedRate];
    const double T = s[kSinceSample];
    // The flow check uses the command: it compares instantaneous flows, and a spool model that
    // is not the plant's (the datasheet default with an ideal valve) swamps it in a fast swing.
    // The response check judges slow steps, where the model's lag is the honest comparison.
    const double u = s[kCommandIntegral] / T;
    const double u_spool = s[kSpoolIntegral] / T;
    const double u_slow = s[kSlowSpoolIntegral] / T;
    s[kSpoolIntegral] = s[kCommandIntegral] = s[kSlowSpoolIntegral] = s[kSinceSample] = 0.0;
    const double half = 0.5 * n.stroke_m;
    const double x = std::clamp(y.stroke_m, -half, half);
    const double V_i = n.V_i_dead_m3 + n.A_i_m2 * (half + x);
    const double V_o = n.V_o_dead_m3 + n.A_o_m2 * (half - x);
    const double P_i = 0.5 * (y.P_i_Pa + s[kPrevPi]), P_o = 0.5 * (y.P_o_Pa + s[kPrevPo]);
    const double Q_leak = n.C_ip_m3_per_s_Pa * (P_i - P_o);
    const double dPi = (y.P_i_Pa - s[kPrevPi]) / T, dPo = (y.P_o_Pa - s[kPrevPo]) / T;
    // Orifice pressure drops (docs/benchmark.md (B5)): x_v >= 0 feeds i from supply and drains o to
    // tank; x_v < 0 the reverse.
    const auto drop_i = [&](double x_v, double P_s) {
      return x_v >= 0.0 ? P_s - P_i : P_i - n.P_t_Pa;
    };
    const auto drop_o = [&](double x_v, double P_s) {
      return x_v >= 0.0 ? P_o - n.P_t_Pa : P_s - P_o;
    };
    // Continuity (docs/benchmark.md (B4)): A_i ẋ_p = Q_i − Q_leak − (V_i/β) Ṗ_i,
    //                          A_o ẋ_p = Q_o − Q_leak + (V_o/β) Ṗ_o.
    const double beta_soft = c_.beta_min_fraction * n.beta_Pa;
    const double beta_stiff = c_.beta_max_fraction * n.beta_Pa;
    const double P_s_low = (1.0 - c_.supply_pressure_fraction) * n.P_s_Pa;
    const double P_s_high = (1.0 + c_.supply_pressure_fraction) * n.P_s_Pa;
    const auto rate_i = [&](double x_v, double beta, double P_s) {
      return (n.k_v * x_v * SignedRoot(drop_i(x_v, P_s)) - Q_leak - V_i / beta * dPi) / n.A_i_m2;
    };
    const auto rate_o = [&](double x_v, double beta, double P_s) {
      return (n.k_v * x_v * SignedRoot(drop_o(x_v, P_s)) - Q_leak + V_o / beta * dPo) / n.A_o_m2;
    };
    const double v_i = rate_i(u, n.beta_Pa, n.P_s_Pa), v_o = rate_o(u, n.beta_Pa, n.P_s_Pa);
    s[kPredictedRate] = 0.5 * (v_i + v_o);
    const bool in_band = std::min(y.P_i_Pa, y.P_o_Pa) > c_.flow_check_min_Pa &&
                         std::max(y.P_i_Pa, y.P_o_Pa) < c_.flow_check_max_Pa &&
                         !AtEndStop(y.stroke_m);
    if (!in_band) {
      s[kAnchorTime] = -1.0;   // no comparison across a pause,
      s[kResponseAge] = -1.0;  // and the response filters restart after it
      s[kFlowRestart] = 1.0;   // nor does the flow residual carry a relief or makeup stretch
      return s[kPredictedRate];
    }
    if (s[kFlowRestart] != 0.0) {
      s[kFlowResidualI] = s[kFlowResidualO] = s[kFlowModelI] = s[kFlowModelO] = 0.0;
      s[kFlowRestart] = 0.0;
    }

    // The spool position is known only within the span of the spools the uncertainty allows:
    // an ideal one (the command), the datasheet's, and the slowest (flow_spool_min_frequency_Hz);
    // the bulk modulus within [beta_min_fraction, beta_max_fraction]·β, the supply pressure
    // within ±supply_pressure_fraction. Each chamber's rate increases with x_v, is linear in
    // 1/β and monotonic in P_s, so the rates the model allows form the interval spanned by the
    // eight corners, and the residual is the measured rate's distance from it.
    const double x_lo = std::min({u, u_spool, u_slow}), x_hi = std::max({u, u_spool, u_slow});
    const auto span = [&](const auto& rate) {
      double lo = rate(x_lo, beta_soft, P_s_low), hi = lo;
      for (double x_v : {x_lo, x_hi})
        for (double beta : {beta_soft, beta_stiff})
          for (double P_s : {P_s_low, P_s_high}) {
            lo = std::min(lo, rate(x_v, beta, P_s));
            hi = std::max(hi, rate(x_v, beta, P_s));
          }
      return std::pair{lo, hi};
    };
    const auto [lo_i, hi_i] = span(rate_i);
    const auto [lo_o, hi_o] = span(rate_o);
    const double vm = y.stroke_rate_m_per_s;
    const double near_i = std::clamp(vm, lo_i, hi_i), near_o = std::clamp(vm, lo_o, hi_o);
    const double a = T / (c_.flow_filter_s + T);
    // Inside the interval the residual decays geometrically toward 0: flushed below 1e-12 m/s
    // (no physical meaning) so that it never reaches the subnormal range.
    const auto flush = [](double r) { return std::abs(r) < 1e-12 ? 0.0 : r; };
    s[kFlowResidualI] = flush(s[kFlowResidualI] + a * ((vm - near_i) - s[kFlowResidualI]));
    s[kFlowResidualO] = flush(s[kFlowResidualO] + a * ((vm - near_o) - s[kFlowResidualO]));
    s[kFlowModelI] += a * (near_i - s[kFlowModelI]);
    s[kFlowModelO] += a * (near_o - s[kFlowModelO]);
    const double r_i = s[kFlowResidualI], r_o = s[kFlowResidualO];
    const auto threshold = [&](double model) {
      return c_.flow_residual_m_per_s + c_.flow_residual_fraction * std::abs(model);
    };
    s[kFlowMargin] = r_i * r_o > 0.0 ? std::min(std::abs(r_i) / threshold(s[kFlowModelI]),
                                                std::abs(r_o) / threshold(s[kFlowModelO]))
                                     : 0.0;
    if (s[kFlowMargin] > 1.0)
      Trip(kValveFlowMismatch, std::abs(r_i) < std::abs(r_o) ? r_i : r_o, s, newly);

    // The spool position the measured flows imply: Q_i = k_v x̂ √Δp_i and Q_o = k_v x̂ √Δp_o
    // solved for x̂ in least squares, x̂ = (Q_i √Δp_i + Q_o √Δp_o) / (k_v (Δp_i + Δp_o)), so a
    // chamber whose orifice drop is near zero (its flow says nothing about the spool) weighs
    // little. Both flows carry the spool's sign.
    // The supply-side orifice's drop P_s − P is uncertain by the supply pressure's tolerance;
    // while it is within twice that tolerance its flow says nothing reliable about the spool
    // (near saturation a 5 % P_s error halves or doubles √Δp), and it is left out.
    const double supply_tolerance_Pa = 2.0 * c_.supply_pressure_fraction * n.P_s_Pa;
    const auto implied_spool = [&](double beta) {
      const double Q_i = n.A_i_m2 * y.stroke_rate_m_per_s + Q_leak + V_i / beta * dPi;
      const double Q_o = n.A_o_m2 * y.stroke_rate_m_per_s + Q_leak - V_o / beta * dPo;
      const double sign = Q_i + Q_o >= 0.0 ? 1.0 : -1.0;
      double dp_i = std::max(0.0, drop_i(sign, n.P_s_Pa));
      double dp_o = std::max(0.0, drop_o(sign, n.P_s_Pa));
      double& supply_side = sign >= 0.0 ? dp_i : dp_o;
      if (supply_side < supply_tolerance_Pa) supply_side = 0.0;
      return (Q_i * std::sqrt(dp_i) + Q_o * std::sqrt(dp_o)) /
             (n.k_v * std::max(dp_i + dp_o, 0.01 * (n.P_s_Pa - n.P_t_Pa)));
    };
    const SpoolSample sample{u_spool,
                             u_slow,
                             implied_spool(n.beta_Pa),
                             {implied_spool(beta_soft), implied_spool(beta_stiff)}};

    CheckResponse(sample, y.time_s, T, armed, s, newly);
    return s[kPredictedRate];
  }

  // valve_not_responding on the (model) spool position u and the implied one x̂, both
  // low-passed over response_filter_s. Since the anchor the command has moved by Δu; the
  // implied spool must have moved by at least response_min_ratio·Δu in the same direction.
  // Judged once |Δu| reaches the required step, at the earliest response_min_time_s after
  // the anchor (a faster step is within the spool's own lag); re-anchored after each step and
  // after response_window_s without one. The required step is response_command_step or, if
  // larger, the noise gate's. No anchor before arming and while the filters settle.
  // One valve-response sample: the datasheet and the slowest model spool for the command, and
  // the spool the measured flows imply at the nominal β and at both ends of its uncertainty.
  struct SpoolSample {
    double model, slow_model, implied;
    std::array<double, kCorners> corners;
  };

  void CheckResponse(const SpoolSample& x, double t_s, double T, bool armed, std::span<double> s,
                     std::uint32_t* newly) const {
    const double u = x.model, x_hat = x.implied;
    const double a = T / (c_.response_filter_s + T);
    if (s[kResponseAge] < 0.0) {
      s[kSpoolCommandLow] = u;
      s[kSpoolEstimateLow] = x_hat;
      s[kSlowCommandLow] = x.slow_model;
      for (int k = 0; k < kCorners; ++k) s[kCornerLow + k] = x.corners[k];
      s[kResponseAge] = 0.0;
    } else {
      s[kSpoolCommandLow] += a * (u - s[kSpoolCommandLow]);
      s[kSpoolEstimateLow] += a * (x_hat - s[kSpoolEstimateLow]);
      s[kSlowCommandLow] += a * (x.slow_model - s[kSlowCommandLow]);
      for (int k = 0; k < kCorners; ++k)
        s[kCornerLow + k] += a * (x.corners[k] - s[kCornerLow + k]);
      s[kResponseAge] += T;
      // The noise is that of the residual x̂ − u: the spool's own motion, which both follow,
      // is not noise (with slow sensors it dominates x̂'s sample-to-sample change).
      // Running mean at first (weight T/(t + T)), then exponential over the filter time.
      const double change = (x_hat - u) - s[kPrevEstimate];
      s[kNoiseTime] += T;
      const double w = T / (std::min(s[kNoiseTime], c_.response_noise_filter_s) + T);
      s[kNoiseMeanSquare] += w * (change * change - s[kNoiseMeanSquare]);
    }
    s[kPrevEstimate] = x_hat - u;
    // White noise of variance σ² = E[Δr²]/2 (r = x̂ − u) through the first-order filter:
    // a/(2 − a)·σ²; the difference of two filtered values (now and at the anchor): twice that.
    const double sigma_change = std::sqrt(s[kNoiseMeanSquare] * a / (2.0 - a));
    s[kResponseStep] = std::max(c_.response_command_step, c_.response_noise_sigmas * sigma_change /
                                                              (1.0 - c_.response_min_ratio));
    const double step = s[kResponseStep];
    const double du = s[kSpoolCommandLow] - s[kAnchorCommand];
    const double step_time_s = t_s - s[kAnchorTime];
    const bool settled = armed && s[kResponseAge] >= c_.response_settle_s - kTimeSlack * T;
    const bool stale_anchor =
        !settled || s[kAnchorTime] < 0.0 || step_time_s > c_.response_window_s;
    if (!stale_anchor && std::abs(du) >= step && step_time_s >= c_.response_min_time_s) {
      s[kResponseRatio] = MostResponsiveRatio(du, s);
      if (s[kResponseRatio] < c_.response_min_ratio)
        Trip(kValveNotResponding, s[kResponseRatio], s, newly);
    }
    if (stale_anchor || std::abs(du) >= step) {
      s[kAnchorCommand] = s[kSpoolCommandLow];
      s[kAnchorEstimate] = s[kSpoolEstimateLow];
      s[kAnchorSlowCommand] = s[kSlowCommandLow];
      for (int k = 0; k < kCorners; ++k) s[kCornerAnchor + k] = s[kCornerLow + k];
      s[kAnchorTime] = t_s;
    }
  }

  // The ratio (implied spool's move)/(model spool's move) most favourable to the valve over the
  // uncertainty: β nominal and at both ends, the datasheet and the slowest spool (the
  // latter only if it has moved by at least half as much the same way: a ratio over a model
  // that has hardly moved says nothing). A working valve must fail every combination to trip.
  double MostResponsiveRatio(double du, std::span<const double> s) const {
    std::array<double, kCorners + 1> moves{s[kSpoolEstimateLow] - s[kAnchorEstimate]};
    for (int k = 0; k < kCorners; ++k) moves[k + 1] = s[kCornerLow + k] - s[kCornerAnchor + k];
    const double du_slow = s[kSlowCommandLow] - s[kAnchorSlowCommand];
    const bool slow_usable = du_slow * du > 0.0 && std::abs(du_slow) >= 0.5 * std::abs(du);
    double best = moves[0] / du;
    for (double m : moves) {
      best = std::max(best, m / du);
      if (slow_usable) best = std::max(best, m / du_slow);
    }
    return best;
  }

  // With the spool open, both chambers drain toward tank once the supply pressure is gone.
  void CheckSupply(const Measurements& y, std::span<double> s, double dt,
                   std::uint32_t* newly) const {
    const double highest_Pa = std::max(y.P_i_Pa, y.P_o_Pa);
    const bool collapsed = highest_Pa < c_.supply_collapse_Pa &&
                           std::abs(s[kCommand]) > c_.supply_collapse_min_spool &&
                           !AtEndStop(y.stroke_m);
    s[kCollapseTime] = collapsed ? s[kCollapseTime] + dt : 0.0;
    if (s[kCollapseTime] >= c_.supply_collapse_s - kTimeSlack * dt)
      Trip(kSupplyLost, highest_Pa, s, newly);
  }

  void CheckStroke(const Measurements& y, double predicted_rate_m_per_s, double elapsed_s,
                   std::span<double> s, double dt, std::uint32_t* newly) const {
    const bool same = y.stroke_m == s[kPrevStroke] && y.stroke_rate_m_per_s == s[kPrevStrokeRate] &&
                      !AtEndStop(y.stroke_m);
    s[kStrokeStaleTime] = same ? s[kStrokeStaleTime] + dt : 0.0;
    // The travel the valve model predicts over the unchanged stretch, signed: the pressure-rate
    // terms of the model integrate to the pressure change, so their noise does not accumulate
    // (∫|v|dt would add it up and trip on a quantised stroke at rest).
    s[kStrokeStaleMotion] = same ? s[kStrokeStaleMotion] + predicted_rate_m_per_s * dt : 0.0;
    if (s[kStrokeStaleTime] >= c_.stale_window_s - kTimeSlack * dt &&
        std::abs(s[kStrokeStaleMotion]) > c_.stroke_min_change_m)
      Trip(kStrokeStale, std::abs(s[kStrokeStaleMotion]), s, newly);
    UpdateResidual(y.stroke_m, y.stroke_rate_m_per_s, kPrevStroke, kPrevStrokeRate, kStrokeIntegral,
                   kStrokeResidual, elapsed_s, s, dt);
    if (std::abs(s[kStrokeResidual]) > c_.stroke_residual_m)
      Trip(kStrokeRateInconsistent, s[kStrokeResidual], s, newly);
  }

  void CheckPressureStale(const Measurements& y, bool stroke_ok, std::span<double> s, double dt,
                          std::uint32_t* newly) const {
    const double travel_m = stroke_ok ? std::abs(y.stroke_m - s[kPrevStroke]) : 0.0;
    const std::pair<double, std::array<int, 3>> chambers[] = {
        {y.P_i_Pa, {kPrevPi, kPiStaleTime, kPiStaleTravel}},
        {y.P_o_Pa, {kPrevPo, kPoStaleTime, kPoStaleTravel}}};
    for (const auto& [p, slot] : chambers) {
      const bool same = p == s[slot[0]];
      s[slot[1]] = same ? s[slot[1]] + dt : 0.0;
      s[slot[2]] = same ? s[slot[2]] + travel_m : 0.0;
      if (s[slot[1]] >= c_.pressure_stale_window_s - kTimeSlack * dt &&
          s[slot[2]] > c_.pressure_min_stroke_travel_m)
        Trip(kPressureStale, s[slot[2]], s, newly);
    }
  }

  // `step`: the command step the response check required at the trip.
  std::string Describe(int d, double v, double step) const {
    const std::string win = FormatNumber(c_.stale_window_s) + " s";
    switch (d) {
      case kMruNonFinite:
        return "an MRU channel is not a number";
      case kMruStale:
        return "MRU heave, rate and acceleration unchanged for " + win + " while they imply " +
               FormatNumber(v) + " m of motion (threshold " + FormatNumber(c_.heave_min_change_m) +
               " m)";
      case kMruRateInconsistent:
        return "MRU heave departs from its integrated heave rate by " + FormatNumber(v) +
               " m (threshold " + FormatNumber(c_.heave_residual_m) + " m)";
      case kStrokeNonFinite:
        return "the stroke sensor is not a number";
      case kStrokeOutOfRange:
        return "stroke " + FormatNumber(v) + " m is beyond the cylinder (|x| <= " +
               FormatNumber(0.5 * c_.nominal.stroke_m + c_.stroke_range_margin_m) + " m)";
      case kStrokeStale:
        return "stroke unchanged for " + win + " while the valve flow implies " + FormatNumber(v) +
               " m of travel (threshold " + FormatNumber(c_.stroke_min_change_m) + " m)";
      case kStrokeRateInconsistent:
        return "stroke departs from its integrated stroke rate by " + FormatNumber(v) +
               " m (threshold " + FormatNumber(c_.stroke_residual_m) + " m)";
      case kPressureNonFinite:
        return "a pressure transducer is not a number";
      case kPressureOutOfRange:
        return "pressure " + FormatNumber(v) + " Pa outside [" + FormatNumber(c_.pressure_min_Pa) +
               ", " + FormatNumber(c_.pressure_max_Pa) + "] Pa";
      case kPressureStale:
        return "a chamber pressure unchanged for " + FormatNumber(c_.pressure_stale_window_s) +
               " s while the stroke travelled " + FormatNumber(v) + " m (threshold " +
               FormatNumber(c_.pressure_min_stroke_travel_m) + " m)";
      case kValveFlowMismatch:
        return "stroke rate departs from the valve model's rate for the command by " +
               FormatNumber(v) + " m/s in both chambers (threshold " +
               FormatNumber(c_.flow_residual_m_per_s) + " m/s + " +
               FormatNumber(c_.flow_residual_fraction) +
               " x the model rate): stuck spool or lost supply";
      case kValveNotResponding:
        return "the spool position the measured flows imply moved " + FormatNumber(v) +
               " x as far as the command over a step of " + FormatNumber(step) + " (threshold " +
               FormatNumber(c_.response_min_ratio) + "): stuck spool or lost supply";
      case kSupplyLost:
        return "both chamber pressures below " + FormatNumber(c_.supply_collapse_Pa) + " Pa for " +
               FormatNumber(c_.supply_collapse_s) + " s with the spool open (max " +
               FormatNumber(v) + " Pa)";
      default:
        return "";
    }
  }

  std::shared_ptr<const Controller> inner_;
  FaultSupervisorConfig c_;
  int inner_size_;
  double spool_omega_rad_per_s_;
  double slow_spool_omega_rad_per_s_;
  std::vector<const char*> diagnostic_names_;
  std::size_t inner_diagnostics_ = 0;
};

}  // namespace

std::unique_ptr<Controller> MakeFaultSupervisor(std::shared_ptr<const Controller> inner,
                                                const FaultSupervisorConfig& config) {
  if (!inner) throw std::invalid_argument("inner controller: missing");
  Validate(config);
  return std::make_unique<FaultSupervisor>(std::move(inner), config);
}

const ParamTable<FaultSupervisorConfig>& FaultSupervisorParams() {
  using C = FaultSupervisorConfig;
  static const ParamTable<C> table(
      "FaultSupervisorConfig",
      {
          Number("ramp_s", "s", &C::ramp_s, Closed(0, 100),
                 "MRU faults: spool ramp to closed before the blocking valves close"),
          Number("stale_window_s", "s", &C::stale_window_s, OpenMin(0, 100),
                 "a signal unchanged this long while it should move is stale"),
          Number("pressure_stale_window_s", "s", &C::pressure_stale_window_s, OpenMin(0, 100),
                 "a chamber pressure unchanged this long while the stroke moves is stale"),
          Number("heave_residual_m", "m", &C::heave_residual_m, OpenMin(0, 100),
                 "MRU heave against its integrated heave rate"),
          Number("stroke_residual_m", "m", &C::stroke_residual_m, OpenMin(0, 100),
                 "stroke against its integrated stroke rate"),
          Number("flow_residual_m_per_s", "m/s", &C::flow_residual_m_per_s, OpenMin(0, 100),
                 "stroke rate against the valve model's rate, both chambers"),
          Number("pressure_min_Pa", "Pa", &C::pressure_min_Pa, Closed(-1e9, 1e9),
                 "a transducer reading below this is broken"),
          Number("pressure_max_Pa", "Pa", &C::pressure_max_Pa, Closed(-1e9, 1e9),
                 "a transducer reading above this is broken"),
          Number("supply_collapse_Pa", "Pa", &C::supply_collapse_Pa, OpenMin(0, 1e9),
                 "both chambers below this with the spool open: supply lost"),
      });
  return table;
}

}  // namespace ahcsim

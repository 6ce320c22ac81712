#include "plugins/hydraulic/control/fault_supervisor.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "plugins/hydraulic/control/fault_supervisor_config.h"
#include "plugins/hydraulic/control/fault_supervisor_messages.h"
#include "plugins/hydraulic/control/fault_supervisor_sensor_checks.h"
#include "plugins/hydraulic/control/fault_supervisor_state.h"
#include "plugins/hydraulic/control/fault_supervisor_valve_checks.h"

namespace ahcsim {
namespace {

using namespace supervisor;  // NOLINT: this file is the supervisor

constexpr std::array<const char*, 9> kOwnDiagnostics = {"sup_mode",
                                                        "sup_tripped",
                                                        "sup_heave_residual_m",
                                                        "sup_stroke_residual_m",
                                                        "sup_flow_residual_i_m_per_s",
                                                        "sup_flow_residual_o_m_per_s",
                                                        "sup_flow_check_ratio",
                                                        "sup_valve_response_ratio",
                                                        "sup_valve_response_step"};

bool AllRamp(std::uint32_t detectors) {
  for (int d = 0; d < kNumDetectors; ++d)
    if ((detectors & (1u << d)) && !RampsToSafeState(d)) return false;
  return true;
}

// The decorator: runs the detector groups on every sample and, on the first trip, the response
// (docs/faults.md §4). Its state is a SupervisorState after the inner controller's.
class FaultSupervisor final : public Controller {
 public:
  FaultSupervisor(std::shared_ptr<const Controller> inner, const FaultSupervisorConfig& c)
      : inner_(std::move(inner)), c_(c), inner_size_(inner_->state_size()), valve_(c) {
    for (const char* n : inner_->DiagnosticNames()) diagnostic_names_.push_back(n);
    inner_diagnostics_ = diagnostic_names_.size();
    diagnostic_names_.insert(diagnostic_names_.end(), kOwnDiagnostics.begin(),
                             kOwnDiagnostics.end());
  }

  std::string name() const override { return inner_->name(); }
  int state_size() const override { return inner_size_ + kStateDoubles; }

  void Reset(const Measurements& first, std::span<double> state) const override {
    inner_->Reset(first, Inner(state));
    SupervisorState s{};
    s.response.first_detector = -1.0;
    s.response.start_time_s = first.time_s;
    s.valve.response.ratio = 1.0;
    s.valve.response.anchor_time_s = -1.0;
    s.valve.response.age_s = -1.0;
    s.valve.response.step = c_.response_command_step;
    // Finite starting points only: a channel that is already broken trips at the first sample.
    const auto seed = [](double v) { return std::isfinite(v) ? v : 0.0; };
    s.mru.prev_heave_m = s.mru.heave.integral = seed(first.heave_m);
    s.mru.prev_rate_m_per_s = seed(first.heave_rate_m_per_s);
    s.mru.prev_accel_m_per_s2 = seed(first.heave_accel_m_per_s2);
    s.stroke.prev_stroke_m = s.stroke.stroke.integral = seed(first.stroke_m);
    s.stroke.prev_rate_m_per_s = seed(first.stroke_rate_m_per_s);
    s.pressure.prev_Pa = {seed(first.P_i_Pa), seed(first.P_o_Pa)};
    Store(s, Own(state));
  }

  // (measurements, state) => spool command: the inner command while every check passes, then
  // the ramp to closed or closed; advances the detectors by one period dt_s.
  double Command(const Measurements& y, std::span<double> state, double dt_s) const override {
    SupervisorState s = Load(Own(state));
    ResponseState& r = s.response;
    r.raised = 0.0;
    r.safe_raised = 0.0;
    const std::uint32_t newly = RunDetectors(y, dt_s, &s);
    if (newly != 0) {
      r.tripped = static_cast<double>(Bits(r.tripped) | newly);
      r.raised = static_cast<double>(newly);
      if (static_cast<int>(r.mode) == kNormal) {
        StartResponse(newly, y.time_s, &r);
      } else if (static_cast<int>(r.mode) == kRamping && !AllRamp(newly)) {
        r.mode = kSafe;  // a fault that forbids the ramp arrived during it: close now
        r.safe_raised = 1.0;
      }
    }
    double u = 0.0;
    switch (static_cast<int>(r.mode)) {
      case kNormal:
        u = inner_->Command(y, Inner(state), dt_s);
        break;
      case kRamping: {
        const double elapsed = y.time_s - r.detect_time_s;
        const double f = c_.ramp_s > 0.0 ? 1.0 - elapsed / c_.ramp_s : 0.0;
        if (f <= 1e-12) {
          r.mode = kSafe;
          r.safe_raised = 1.0;
        } else {
          u = r.ramp_from * f;
        }
        break;
      }
      default:
        break;
    }
    r.command = u;
    Store(s, Own(state));
    return u;
  }

  bool BlockingValveClosed(std::span<const double> state) const override {
    return static_cast<int>(Load(Own(state)).response.mode) == kSafe;
  }

  void Events(std::span<const double> state, std::vector<ControllerEvent>* out) const override {
    const SupervisorState s = Load(Own(state));
    const std::uint32_t raised = Bits(s.response.raised);
    const int first = static_cast<int>(s.response.first_detector);
    for (int d = 0; d < kNumDetectors; ++d) {
      if (!(raised & (1u << d))) continue;
      std::string detail = DescribeTrip(d, s.response.trip_value[d], s.valve.response.step, c_);
      if (d == first) detail += DescribeResponse(d, c_);
      out->push_back({"fault_detected", detail});
    }
    if (s.response.safe_raised != 0.0) out->push_back({"safe_state", DescribeSafeState(first)});
  }

  std::span<const char* const> DiagnosticNames() const override { return diagnostic_names_; }

  void Diagnostics(std::span<const double> state, std::span<double> out) const override {
    inner_->Diagnostics(state.first(static_cast<std::size_t>(inner_size_)),
                        out.first(std::min(out.size(), inner_diagnostics_)));
    if (out.size() < diagnostic_names_.size()) return;
    const SupervisorState s = Load(Own(state));
    const double own[] = {
        s.response.mode,          s.response.tripped,      s.mru.heave.residual,
        s.stroke.stroke.residual, s.valve.flow.residual_i, s.valve.flow.residual_o,
        s.valve.flow.margin,      s.valve.response.ratio,  s.valve.response.step};
    std::copy(std::begin(own), std::end(own), out.begin() + static_cast<long>(inner_diagnostics_));
  }

 private:
  std::span<double> Inner(std::span<double> state) const {
    return state.first(static_cast<std::size_t>(inner_size_));
  }
  template <typename T>
  std::span<T> Own(std::span<T> state) const {
    return state.subspan(static_cast<std::size_t>(inner_size_));
  }

  // The first trip picks the response; of several at one sample the stricter one (close at once).
  void StartResponse(std::uint32_t newly, double t_s, ResponseState* r) const {
    int chosen = -1;
    for (int d = 0; d < kNumDetectors; ++d) {
      if (!(newly & (1u << d))) continue;
      if (chosen < 0 || (RampsToSafeState(chosen) && !RampsToSafeState(d))) chosen = d;
    }
    r->first_detector = chosen;
    r->detect_time_s = t_s;
    r->ramp_from = r->command;
    if (RampsToSafeState(chosen) && c_.ramp_s > 0.0 && r->command != 0.0) {
      r->mode = kRamping;
    } else {
      r->mode = kSafe;
      r->safe_raised = 1.0;
    }
  }

  // (y, previous samples, command held since the last sample) => newly tripped detectors;
  // updates every detector's filter and memory.
  std::uint32_t RunDetectors(const Measurements& y, double dt, SupervisorState* s) const {
    TripLog trips{Bits(s->response.tripped), 0, &s->response.trip_value};
    const SensorHealth ok = CheckRanges(y, c_, &trips);
    // Reset saw the same sample as the first Command: differences and integrals start at the
    // second sample.
    if (s->response.seeded != 0.0) {
      const double elapsed_s = y.time_s - s->response.start_time_s;
      // Until armed, the detectors learn (filters, integrators) but do not trip.
      std::array<double, kNumDetectors> discarded{};
      TripLog learning{Bits(s->response.tripped), 0, &discarded};
      const bool armed = elapsed_s >= c_.arming_s - kTimeSlack * dt;
      TripLog* log = armed ? &trips : &learning;
      if (ok.mru) CheckMru(y, elapsed_s, dt, c_, &s->mru, log);
      // Once the blocking valves are closed the servo valve is cut off: its checks stop.
      const bool valve_live = static_cast<int>(s->response.mode) != kSafe;
      double predicted_rate_m_per_s = 0.0;
      if (valve_live && ok.stroke && ok.pressure)
        predicted_rate_m_per_s = valve_.Check(y, armed, dt, *s, &s->valve, log);
      if (valve_live && ok.pressure) valve_.CheckSupply(y, s->response.command, dt, &s->valve, log);
      if (ok.stroke) CheckStroke(y, predicted_rate_m_per_s, elapsed_s, dt, c_, &s->stroke, log);
      if (ok.pressure)
        CheckPressureStale(y, ok.stroke, s->stroke.prev_stroke_m, dt, c_, &s->pressure, log);
    }
    s->response.seeded = 1.0;
    RememberSample(y, ok, s);
    return trips.newly;
  }

  std::shared_ptr<const Controller> inner_;
  FaultSupervisorConfig c_;
  int inner_size_;
  ValveChecks valve_;
  std::vector<const char*> diagnostic_names_;
  std::size_t inner_diagnostics_ = 0;
};

}  // namespace

std::unique_ptr<Controller> MakeFaultSupervisor(std::shared_ptr<const Controller> inner,
                                                const FaultSupervisorConfig& config) {
  if (!inner) throw std::invalid_argument("inner controller: missing");
  supervisor::Validate(config);
  return std::make_unique<FaultSupervisor>(std::move(inner), config);
}

}  // namespace ahcsim

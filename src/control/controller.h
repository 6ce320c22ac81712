// Controller interface: Measurements => spool command x_v in [-1, 1].
//
// A controller object holds configuration only. Its integrated state (integrators, adaptive
// estimates, observer states) lives in a span of mjData::userdata handed in by the co-simulation
// master, so mj_copyData and resets stay exact. A controller never sees mjModel/mjData.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "sensors/measurements.h"

namespace ahcsim {

// Something a controller wants in the run's record (summary.json `events`): a detected fault, a
// change of operating mode. The co-simulation master stamps it with the sample's time.
struct ControllerEvent {
  std::string type;  // e.g. "fault_detected", "safe_state"
  std::string detail;
};

class Controller {
 public:
  virtual ~Controller() = default;
  virtual std::string name() const = 0;
  // Number of doubles of integrated state the controller needs.
  virtual int state_size() const = 0;
  // (first measurements) => initial state. Called once at t = 0 before the first Command.
  virtual void Reset(const Measurements& first, std::span<double> state) const = 0;
  // (measurements at a controller sample, state) => spool command in [-1, 1]; advances state
  // by one controller period dt_s.
  virtual double Command(const Measurements& meas, std::span<double> state, double dt_s) const = 0;
  // Named internal values for the CSV (estimates, observer output); may be empty.
  virtual std::span<const char* const> DiagnosticNames() const { return {}; }
  virtual void Diagnostics(std::span<const double> /*state*/, std::span<double> /*out*/) const {}
  // (state after a Command) => the events that Command raised, appended to `out`. Called once
  // after every Command; the default raises none.
  virtual void Events(std::span<const double> /*state*/,
                      std::vector<ControllerEvent>* /*out*/) const {}
  // (state after a Command) => true to close the cylinder's blocking (load-holding) valves, a
  // fail-safe output beside the spool command; held until the next sample. Default: open.
  virtual bool BlockingValveClosed(std::span<const double> /*state*/) const { return false; }
};

}  // namespace ahcsim

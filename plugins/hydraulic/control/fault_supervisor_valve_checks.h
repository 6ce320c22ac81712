// The fault supervisor's valve and supply detectors (docs/faults.md §3, §3.2):
// valve_flow_mismatch, valve_not_responding and supply_lost, from the held command, the
// measured pressures and stroke, and the nominal valve and chamber model with its uncertainty.
#pragma once

#include "control/controller.h"
#include "plugins/hydraulic/control/fault_supervisor.h"
#include "plugins/hydraulic/control/fault_supervisor_state.h"

namespace ahcsim::supervisor {

class ValveChecks {
 public:
  explicit ValveChecks(const FaultSupervisorConfig& c);

  // Advances the model spools by dt with the held command and, at each new stroke or pressure
  // sample, runs the flow and response checks. Returns the nominal model's stroke rate (the
  // stroke-stale check integrates it). `prev` holds the previous samples.
  double Check(const Measurements& y, bool armed, double dt, const SupervisorState& prev,
               ValveState* s, TripLog* trips) const;

  // supply_lost: with the spool open, both chambers drain toward tank once the supply is gone.
  void CheckSupply(const Measurements& y, double command, double dt, ValveState* s,
                   TripLog* trips) const;

 private:
  // One valve-response sample: the datasheet and the slowest model spool for the command, and
  // the spool the measured flows imply at the nominal β and at both ends of its uncertainty.
  struct SpoolSample {
    double model, slow_model, implied;
    std::array<double, kCorners> corners;
  };

  void AdvanceModelSpools(double command, double dt, ValveState* s) const;
  void CheckResponse(const SpoolSample& x, double t_s, double T, bool armed, ResponseCheckState* s,
                     TripLog* trips) const;
  static double MostResponsiveRatio(double du, const ResponseCheckState& s);

  FaultSupervisorConfig c_;
  double spool_omega_rad_per_s_;
  double slow_spool_omega_rad_per_s_;
};

}  // namespace ahcsim::supervisor

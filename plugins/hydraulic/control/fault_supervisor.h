// Fault supervisor: a controller decorator that watches the measurements and the command for
// the signs of a broken sensor or actuator, and on the first sign takes the cylinder to its safe
// state. Like TipReferenced it wraps any controller; in normal operation it passes the inner
// command through unchanged (bit for bit). It reads only Measurements, its own command and the
// controller's nominal model (controller.nominal.*); see docs/faults.md for every detector, its
// threshold and its latency.
//
// Safe state: the spool commanded closed and the blocking (load-holding) valves closed, so the
// cylinder is hydraulically locked, the payload follows the vessel and the passive support
// carries the static load; the payload is not driven toward an end stop.
//   - MRU faults: the feedback loop is intact and the last command was sane, so the spool
//     command ramps linearly from it to closed over ramp_s, then the blocking valves close.
//   - Stroke-sensor faults (the distance to the end stops is unknown), pressure faults (the
//     command was computed from a wrong pressure), a valve that does not respond and a lost
//     supply: spool and blocking valves close at once.
#pragma once

#include <memory>

#include "config/param_table.h"
#include "control/controller.h"
#include "plugins/hydraulic/control/nominal_model.h"

namespace ahcsim {

struct FaultSupervisorConfig {
  NominalModel nominal;  // for the flow model of the valve check and the stroke range
  double ramp_s = 0.5;   // MRU faults: spool ramp to closed
  // Stale signal: bit-identical for stale_window_s while the other measurements say it should
  // have moved by more than the given amount.
  double stale_window_s = 0.2;
  double heave_min_change_m = 0.01;   // MRU: |ż|·T + ½|z̈|·T² from the held rate and accel
  double stroke_min_change_m = 0.02;  // stroke: |∫ predicted stroke rate dt| over the window
  double pressure_stale_window_s = 0.2;
  double pressure_min_stroke_travel_m = 0.05;  // pressure: measured stroke travel in the window
  // Consistency of a position with its integrated rate (complementary residual): the rate is
  // integrated with a leak toward the position (time constant), the difference low-passed.
  // The leak's time constant is min(t, integrator_leak_s) with t the time since the first
  // sample: a running mean at first, so an initial offset between the two (the first sample's
  // noise, a delayed sensor's start-up history) is learnt rather than flagged.
  double heave_residual_m = 0.05;
  double stroke_residual_m = 0.05;
  double integrator_leak_s = 100.0;
  double residual_filter_s = 0.2;
  // The stale, consistency and valve checks arm this long after the first sample (start-up
  // transients); the not-a-number and range checks are armed from the first sample.
  double arming_s = 1.0;
  // Ranges a working transducer reads within.
  double stroke_range_margin_m = 0.1;  // |stroke| <= nominal.stroke_m/2 + margin
  double pressure_min_Pa = -100e6;
  double pressure_max_Pa = 100e6;
  // Valve check: measured stroke rate against the rate the nominal valve model gives for the
  // held command and the measured pressures, per chamber, low-passed; both chambers must exceed
  // flow_residual_m_per_s + flow_residual_fraction·|model rate| with the same sign (the
  // fraction covers the flow-gain uncertainty of the nominal valve).
  double flow_residual_m_per_s = 0.2;
  double flow_residual_fraction = 0.3;
  // Valve response: the spool position the measured flows imply must follow the command: each
  // time the command has moved by response_command_step (within response_window_s), the
  // estimate must have moved by at least response_min_ratio times as much, the same way. Both
  // are low-passed over response_filter_s first (noise); steps faster than response_min_time_s
  // are not judged (the spool's own lag).
  double response_filter_s = 0.05;
  double response_command_step = 0.05;
  double response_min_time_s = 0.25;
  double response_min_ratio = 0.3;
  double response_window_s = 2.0;
  // Noise gate: the step the command must make before it is judged grows with the noise of
  // the implied spool position, to response_noise_sigmas standard deviations of the change
  // of the low-passed estimate divided by (1 − response_min_ratio). The noise is the running
  // mean square of the sample-to-sample change of the residual r = x̂ − (model spool), time
  // constant response_noise_filter_s, taken as white: σ² = E[Δr²]/2.
  double response_noise_sigmas = 4.0;
  double response_noise_filter_s = 1.0;
  // After the first sample and after each pause of the valve checks the response filters
  // restart from the current values; no anchor is taken until they have run this long, and
  // none before arming_s.
  double response_settle_s = 0.25;
  // The datasheet spool (controller.nominal.spool_*, eq. S1 of docs/dob-ancc-plus.md): the
  // response check compares the implied spool with the position this model gives for the
  // command, not with the command (the flow check keeps the command, docs/faults.md §3).
  bool spool_dynamics = true;
  double spool_natural_frequency_Hz = 15.0;
  double spool_damping_ratio = 0.7;
  double flow_filter_s = 0.05;
  // The flow check takes the spool anywhere between the command (an ideal valve) and the
  // slowest spool the uncertainty allows (this bandwidth, the datasheet damping), the datasheet
  // spool included: the plant's bandwidth is known only to 10–25 Hz (docs/robustness.md).
  double flow_spool_min_frequency_Hz = 8.0;
  // Both valve checks take the effective bulk modulus anywhere in
  // [beta_min_fraction, beta_max_fraction]·nominal.beta_Pa (entrained air, hoses: the
  // uncertainty set's 0.7–1.4 GPa around a nominal 1.12 GPa is 0.625–1.25).
  double beta_min_fraction = 0.6;
  double beta_max_fraction = 1.3;
  // ... and the supply pressure within ±supply_pressure_fraction of nominal.P_s_Pa (a
  // pressure-compensated pump and the line loss under flow: the uncertainty set's ±5 %).
  double supply_pressure_fraction = 0.06;
  // Within this of either stroke end the end stop may carry the load: the valve, supply and
  // stroke-stale checks pause (the nominal model has no stop).
  double end_stop_margin_m = 0.05;
  // The valve check pauses while a chamber pressure is outside this band, where the relief or
  // the anti-cavitation valves may be flowing (the nominal model has neither).
  double flow_check_min_Pa = 0.5e6;
  double flow_check_max_Pa = 24e6;
  // While one chamber is outside that band, or is the supply-fed one within twice the supply
  // tolerance of P_s (uninformative), the other still obeys continuity (neither valve flows
  // inside the band) and is judged alone against this multiple of the threshold (1: the same;
  // no fault-free Monte Carlo sample came near it, docs/faults.md §3.3).
  double single_chamber_threshold_factor = 1.0;
  // The pressure-stale check ignores readings in (0, pressure_stale_floor_Pa): below
  // atmospheric a chamber is cavitating, held at the vapour floor while the piston moves.
  double pressure_stale_floor_Pa = 1.0e5;
  // Supply check: both chamber pressures below supply_collapse_Pa for supply_collapse_s while
  // the spool is commanded open by more than supply_collapse_min_spool.
  double supply_collapse_Pa = 2e6;
  double supply_collapse_s = 0.1;
  double supply_collapse_min_spool = 0.05;
};

// controller.supervisor.* (docs/parameters.md): the thresholds a scenario may set.
const ParamTable<FaultSupervisorConfig>& FaultSupervisorParams();

// Throws std::invalid_argument "<field> = <value>: must be ..." for an invalid configuration.
std::unique_ptr<Controller> MakeFaultSupervisor(std::shared_ptr<const Controller> inner,
                                                const FaultSupervisorConfig& config);

}  // namespace ahcsim

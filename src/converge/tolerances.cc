#include "converge/tolerances.h"

#include <cmath>
#include <iterator>

namespace ahcsim::converge {

namespace {

constexpr double kDefaultRelTol = 0.05;

// The README quotes efficiencies to 4 decimals, errors to 0.1 mm, pressures to 0.01 MPa and
// energies to 0.01 MJ; a tolerance is a change that would alter a conclusion drawn from those
// tables, not their last digit.
std::vector<MetricTolerance> SummaryRows() {
  using K = MetricKind;
  return {
      {"compensation_efficiency", K::kExtreme, 2e-3, 0.01,
       "1 - p2p ratio of two sampled extremes: 0.2 percentage points, a tenth of the "
       "DOB-ANCC to PID gap (2.7 points) on the study's sine, plus 1% of the ratio (the payload "
       "p2p's own 2% band, halved): a locked cylinder's ratio near 1 is a payload p2p",
       true},
      {"compensation_efficiency_rms", K::kIntegral, 1e-3, 0.005,
       "1 - sigma ratio, a mean over the window: 0.1 percentage points, half the p2p band (an "
       "integral is smoother than extremes), plus 0.5% of the ratio (a quarter of the payload "
       "sigma's 2% band): with the cylinder locked the ratio is near 1",
       true},
      {"max_tracking_error_m", K::kExtreme, 2e-4, 0.05,
       "one sampled extreme: 5%, plus 0.2 mm (twice the README's 0.1 mm resolution)"},
      {"rms_tracking_error_m", K::kIntegral, 1e-4, 0.02,
       "a mean over the window: 2%, plus 0.1 mm (the README's resolution)"},
      {"payload_heave_p2p_m", K::kExtreme, 1e-3, 0.02,
       "two sampled extremes of the payload: 2% plus 1 mm"},
      {"tip_heave_p2p_m", K::kExtreme, 1e-3, 0.005,
       "the prescribed (1-DOF) or RAO-driven tip: only its sampling moves it, 0.5% plus 1 mm"},
      {"peak_pressure_Pa", K::kExtreme, 1e5, 0.02,
       "one sampled extreme of a stiff state: 2% plus 0.1 MPa (0.4 MPa at the 21 MPa supply)"},
      {"min_pressure_Pa", K::kExtreme, 1e5, 0.05,
       "the lowest chamber pressure, near the makeup setting: 0.1 MPa plus 5%"},
      {"run_peak_pressure_Pa", K::kExtreme, 1e5, 0.02,
       "as peak_pressure_Pa, over the whole run's substeps (start transient included)"},
      {"run_min_pressure_Pa", K::kExtreme, 1e5, 0.05,
       "as min_pressure_Pa, over the whole run's substeps (start transient included)"},
      {"tip_heave_significant_m", K::kIntegral, 1e-3, 0.005,
       "4 sigma of the prescribed or RAO-driven tip: only its sampling moves it, 0.5% plus 1 mm"},
      {"payload_heave_significant_m", K::kIntegral, 1e-3, 0.02,
       "4 sigma of the payload heave, a mean over the window: 2% plus 1 mm"},
      {"valve_saturation_fraction", K::kExtreme, 2e-3, 0.05,
       "a count of samples at the spool limit (a threshold, not smooth): 0.2% of the window "
       "plus 5%"},
      {"hydraulic_energy_J", K::kIntegral, 1e4, 5e-3,
       "the integral of P_s Q_supply: 0.5% plus 0.01 MJ (the README's resolution)"},
  };
}

// The actuator's energy account (docs/hydraulics.md "Energy balance"), whole run.
std::vector<MetricTolerance> EnergyBalanceRows() {
  using K = MetricKind;
  return {
      {"energy_balance.source_J", K::kIntegral, 1e4, 5e-3, "as hydraulic_energy_J"},
      {"energy_balance.throughput_J", K::kIntegral, 1e4, 5e-3, "as hydraulic_energy_J"},
      {"energy_balance.delivered_to_mechanism_J", K::kIntegral, 1e4, 0.02,
       "net work on the joint, a difference of large opposite flows: 2% plus 0.01 MJ"},
      {"energy_balance.dissipated", K::kIntegral, 1e4, 0.02,
       "each loss, an integral over the run: 2% plus 0.01 MJ"},
      {"energy_balance.stored_change", K::kIntegral, 1e4, 0.02,
       "each store's change, end minus start: 2% plus 0.01 MJ"},
      {"energy_balance.residual_J", K::kIntegral, 1e4, 0.5,
       "integration error itself, first order in dt: it may halve per level; 0.01 MJ absolute"},
      {"energy_balance.residual_fraction", K::kIntegral, 1e-3, 0.5,
       "integration error as a share of the throughput: 0.1% absolute"},
  };
}

// The stroke limiter's intervals (docs/stroke-management.md §4), whole run, and the event counts.
std::vector<MetricTolerance> StrokeLimitedAndEventRows() {
  using K = MetricKind;
  return {
      {"stroke_limited.count", K::kEventCount, 0, 0,
       "intervals of the shaped set-point: a count that moves with the step is an artefact"},
      {"stroke_limited.total_s", K::kIntegral, 0.05, 0.02,
       "time spent limited, counted in steps: 2% plus 50 ms (the event window)"},
      {"stroke_limited.payload_heave_p2p_m", K::kExtreme, 1e-3, 0.02,
       "as payload_heave_p2p_m, over the limited intervals"},
      {"stroke_limited.payload_heave_max_abs_m", K::kExtreme, 1e-3, 0.02,
       "as payload_heave_p2p_m, over the limited intervals"},
      {"event_counts", K::kEventCount, 0, 0,
       "an event that appears or disappears with the step is an artefact: counts must be equal"},
  };
}

// The lift's phases (phases.<phase>.<key>, docs/hydro.md) use the rows above for the keys they
// share, and these.
std::vector<MetricTolerance> LiftPhaseRows() {
  using K = MetricKind;
  return {
      {"duration_s", K::kExtreme, 0.02, 0.01,
       "time in a phase, counted in steps of the threshold-crossing submerged fraction: 1% plus "
       "20 ms"},
      {"min_line_tension_N", K::kExtreme, 1e3, 0.02, "one sampled extreme: 2% plus 1 kN"},
      {"max_line_tension_N", K::kExtreme, 1e3, 0.02, "one sampled extreme: 2% plus 1 kN"},
      {"peak_slamming_force_N", K::kExtreme, 1e3, 0.10,
       "the peak of an impact, (dA33/dh)·ḣ² at the sampled first contact: 10% plus 1 kN"},
      {"slack_line", K::kEventCount, 0, 0, "onsets in the phase: counts must be equal"},
      {"snap_load", K::kEventCount, 0, 0, "onsets in the phase: counts must be equal"},
      {"slack_sling", K::kEventCount, 0, 0, "onsets in the phase: counts must be equal"},
      {"line_tension.max_N", K::kExtreme, 1e3, 0.02, "one sampled extreme: 2% plus 1 kN"},
      {"line_tension.utilisation", K::kExtreme, 2e-3, 0.02,
       "the maximum tension over SWL x DAF: as line_tension.max_N"},
  };
}

std::vector<MetricTolerance> BuildMetricTable() {
  std::vector<MetricTolerance> table;
  for (std::vector<MetricTolerance> (*rows)() :
       {SummaryRows, EnergyBalanceRows, StrokeLimitedAndEventRows, LiftPhaseRows}) {
    std::vector<MetricTolerance> group = rows();
    table.insert(table.end(), std::make_move_iterator(group.begin()),
                 std::make_move_iterator(group.end()));
  }
  return table;
}

std::vector<EventTolerance> BuildEventTable() {
  // 50 ms: a first-order time error of the trajectory moves an onset by O(dt) = ms, and the
  // nearest unmatched event is taken, so neighbours 30 ms apart (stop chatter) are not confused
  // unless both move; well below every wave period (8-10 s).
  constexpr double kWindow_s = 0.05;
  const std::string shift = "an onset shifted by more than 50 ms is a different event";
  return {
      {"end_stop", kWindow_s, true, 0.05, 0.10, "m/s",
       shift + "; the impact speed is the stop's load: 10% plus 0.05 m/s"},
      {"relief", kWindow_s, false, 0, 0, "", shift + "; no magnitude is logged"},
      {"cavitation", kWindow_s, false, 0, 0, "", shift + "; no magnitude is logged"},
      {"slack_line", kWindow_s, false, 0, 0, "", shift + "; no magnitude is logged"},
      {"snap_load", kWindow_s, true, 0, 0.10, "N",
       shift + "; the peak tension is the snap load's severity: 10%"},
      {"pressure_bound", kWindow_s, true, 1e5, 0.20, "Pa",
       shift + "; an unphysical pressure, compared loosely (20% plus 0.1 MPa)"},
      {"mujoco_warning", kWindow_s, false, 0, 0, "", shift},
      {"divergence", kWindow_s, false, 0, 0, "", shift},
      {"fault_detected", kWindow_s, false, 0, 0, "",
       shift + "; the controller samples at its own unchanged rate"},
      {"safe_state", kWindow_s, false, 0, 0, "",
       shift + "; the controller samples at its own unchanged rate"},
      {"slack_sling", kWindow_s, true, 1e3, 0.10, "N",
       shift + "; the upward hydrodynamic force at the onset: 10% plus 1 kN"},
      {"stroke_limited", kWindow_s, false, 0, 0, "",
       shift + "; the onset follows the measured demand, sampled at the unchanged rates"},
  };
}

}  // namespace

const char* MetricKindName(MetricKind kind) {
  switch (kind) {
    case MetricKind::kIntegral:
      return "integral";
    case MetricKind::kExtreme:
      return "extreme";
    case MetricKind::kEventCount:
      return "event count";
  }
  return "?";
}

double AllowedChange(const MetricTolerance& tolerance, double finest_value) {
  const double scale = tolerance.of_shortfall ? 1.0 - finest_value : finest_value;
  return tolerance.abs_tol + tolerance.rel_tol * std::fabs(scale);
}

const std::vector<MetricTolerance>& MetricToleranceTable() {
  static const std::vector<MetricTolerance> table = BuildMetricTable();
  return table;
}

MetricTolerance ToleranceFor(const std::string& metric) {
  // Families share one row: event_counts.*, energy_balance.dissipated.*, .stored_change.*.
  std::string key = metric;
  for (const char* family :
       {"event_counts", "energy_balance.dissipated", "energy_balance.stored_change"})
    if (metric.rfind(std::string(family) + ".", 0) == 0) key = family;
  // phases.<phase>.<key>: the key's row.
  if (key.rfind("phases.", 0) == 0) {
    const std::size_t dot = key.find('.', 7);
    if (dot != std::string::npos) key = key.substr(dot + 1);
  }
  for (const MetricTolerance& row : MetricToleranceTable())
    if (row.metric == key) {
      MetricTolerance t = row;
      t.metric = metric;
      return t;
    }
  return {metric, MetricKind::kExtreme, 1e-12, kDefaultRelTol,
          "not in the tolerance table (src/converge/tolerances.cc): the default 5% band"};
}

const std::vector<EventTolerance>& EventToleranceTable() {
  static const std::vector<EventTolerance> table = BuildEventTable();
  return table;
}

EventTolerance EventToleranceFor(const std::string& type) {
  for (const EventTolerance& row : EventToleranceTable())
    if (row.type == type) return row;
  return {type,
          0.05,
          false,
          0,
          0,
          "",
          "not in the event table (src/converge/tolerances.cc): the default 50 ms window"};
}

}  // namespace ahcsim::converge

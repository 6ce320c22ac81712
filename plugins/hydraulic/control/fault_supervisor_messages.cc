#include "plugins/hydraulic/control/fault_supervisor_messages.h"

#include "io/number_format.h"
#include "plugins/hydraulic/control/fault_supervisor_state.h"

namespace ahcsim::supervisor {
namespace {

std::string Threshold(double value, const char* unit) {
  return " (threshold " + FormatNumber(value) + unit + ")";
}

std::string WhatTripped(int d, double v, double step, const FaultSupervisorConfig& c) {
  const std::string win = FormatNumber(c.stale_window_s) + " s";
  switch (d) {
    case kMruNonFinite:
      return "an MRU channel is not a number";
    case kMruStale:
      return "MRU heave, rate and acceleration unchanged for " + win + " while they imply " +
             FormatNumber(v) + " m of motion" + Threshold(c.heave_min_change_m, " m");
    case kMruRateInconsistent:
      return "MRU heave departs from its integrated heave rate by " + FormatNumber(v) + " m" +
             Threshold(c.heave_residual_m, " m");
    case kStrokeNonFinite:
      return "the stroke sensor is not a number";
    case kStrokeOutOfRange:
      return "stroke " + FormatNumber(v) + " m is beyond the cylinder (|x| <= " +
             FormatNumber(0.5 * c.nominal.stroke_m + c.stroke_range_margin_m) + " m)";
    case kStrokeStale:
      return "stroke unchanged for " + win + " while the valve flow implies " + FormatNumber(v) +
             " m of travel" + Threshold(c.stroke_min_change_m, " m");
    case kStrokeRateInconsistent:
      return "stroke departs from its integrated stroke rate by " + FormatNumber(v) + " m" +
             Threshold(c.stroke_residual_m, " m");
    case kPressureNonFinite:
      return "a pressure transducer is not a number";
    case kPressureOutOfRange:
      return "pressure " + FormatNumber(v) + " Pa outside [" + FormatNumber(c.pressure_min_Pa) +
             ", " + FormatNumber(c.pressure_max_Pa) + "] Pa";
    case kPressureStale:
      return "a chamber pressure unchanged for " + FormatNumber(c.pressure_stale_window_s) +
             " s while the stroke travelled " + FormatNumber(v) + " m" +
             Threshold(c.pressure_min_stroke_travel_m, " m");
    case kValveFlowMismatch:
      return "stroke rate departs from the valve model's rate for the command by " +
             FormatNumber(v) + " m/s in both chambers (threshold " +
             FormatNumber(c.flow_residual_m_per_s) + " m/s + " +
             FormatNumber(c.flow_residual_fraction) +
             " x the model rate): stuck spool or lost supply";
    case kValveNotResponding:
      return "the spool position the measured flows imply moved " + FormatNumber(v) +
             " x as far as the command over a step of " + FormatNumber(step) + " (threshold " +
             FormatNumber(c.response_min_ratio) + "): stuck spool or lost supply";
    case kSupplyLost:
      return "both chamber pressures below " + FormatNumber(c.supply_collapse_Pa) + " Pa for " +
             FormatNumber(c.supply_collapse_s) + " s with the spool open (max " + FormatNumber(v) +
             " Pa)";
    default:
      return "";
  }
}

}  // namespace

std::string DescribeTrip(int detector, double value, double step, const FaultSupervisorConfig& c) {
  return std::string(kDetectorNames[detector]) + ": " + WhatTripped(detector, value, step, c);
}

std::string DescribeResponse(int detector, const FaultSupervisorConfig& c) {
  return RampsToSafeState(detector) && c.ramp_s > 0.0
             ? "; response: spool ramps to closed over " + FormatNumber(c.ramp_s) +
                   " s, then the blocking valves close"
             : "; response: spool and blocking valves close at once";
}

std::string DescribeSafeState(int first_detector) {
  return "spool closed, blocking valves closed (hydraulically locked; "
         "the passive support carries the load) after " +
         std::string(kDetectorNames[first_detector]);
}

}  // namespace ahcsim::supervisor

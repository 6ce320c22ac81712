#include "plugins/hydraulic/control/fault_supervisor_config.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "io/number_format.h"

namespace ahcsim {
namespace supervisor {
namespace {

[[noreturn]] void Refuse(const char* field, double value, const std::string& rule) {
  throw std::invalid_argument(std::string(field) + " = " + FormatNumber(value) + ": must be " +
                              rule);
}

void RequirePositive(const char* field, double value) {
  if (!(std::isfinite(value) && value > 0.0)) Refuse(field, value, "finite and > 0");
}

void RequireNonNegative(const char* field, double value) {
  if (!(std::isfinite(value) && value >= 0.0)) Refuse(field, value, "finite and >= 0");
}

// hi must be finite and above lo (or at least lo with `or_equal`).
void RequireAbove(const char* hi_field, double hi, const char* lo_field, double lo,
                  bool or_equal = false) {
  const bool ok = std::isfinite(lo) && std::isfinite(hi) && (or_equal ? hi >= lo : hi > lo);
  if (!ok)
    Refuse(hi_field, hi,
           std::string("finite and ") + (or_equal ? ">= " : "above ") + lo_field + " = " +
               FormatNumber(lo));
}

}  // namespace

void Validate(const FaultSupervisorConfig& c) {
  RequireNonNegative("ramp_s", c.ramp_s);
  for (const auto& [field, value] :
       {std::pair{"stale_window_s", c.stale_window_s},
        {"heave_min_change_m", c.heave_min_change_m},
        {"stroke_min_change_m", c.stroke_min_change_m},
        {"pressure_stale_window_s", c.pressure_stale_window_s},
        {"pressure_min_stroke_travel_m", c.pressure_min_stroke_travel_m},
        {"heave_residual_m", c.heave_residual_m},
        {"stroke_residual_m", c.stroke_residual_m},
        {"integrator_leak_s", c.integrator_leak_s},
        {"residual_filter_s", c.residual_filter_s}})
    RequirePositive(field, value);
  RequireNonNegative("arming_s", c.arming_s);
  RequireNonNegative("flow_residual_fraction", c.flow_residual_fraction);
  if (!(std::isfinite(c.single_chamber_threshold_factor) &&
        c.single_chamber_threshold_factor >= 1.0))
    Refuse("single_chamber_threshold_factor", c.single_chamber_threshold_factor, "finite and >= 1");
  RequireNonNegative("stroke_range_margin_m", c.stroke_range_margin_m);
  RequireAbove("pressure_max_Pa", c.pressure_max_Pa, "pressure_min_Pa", c.pressure_min_Pa);
  RequirePositive("flow_residual_m_per_s", c.flow_residual_m_per_s);
  RequirePositive("flow_filter_s", c.flow_filter_s);
  RequirePositive("flow_spool_min_frequency_Hz", c.flow_spool_min_frequency_Hz);
  RequirePositive("beta_min_fraction", c.beta_min_fraction);
  if (!(std::isfinite(c.supply_pressure_fraction) && c.supply_pressure_fraction >= 0.0 &&
        c.supply_pressure_fraction < 1.0))
    Refuse("supply_pressure_fraction", c.supply_pressure_fraction, "finite, >= 0 and < 1");
  RequireNonNegative("end_stop_margin_m", c.end_stop_margin_m);
  RequireAbove("beta_max_fraction", c.beta_max_fraction, "beta_min_fraction", c.beta_min_fraction,
               /*or_equal=*/true);
  for (const auto& [field, value] : {std::pair{"response_window_s", c.response_window_s},
                                     {"response_command_step", c.response_command_step},
                                     {"response_filter_s", c.response_filter_s},
                                     {"response_min_time_s", c.response_min_time_s},
                                     {"response_noise_sigmas", c.response_noise_sigmas},
                                     {"response_noise_filter_s", c.response_noise_filter_s}})
    RequirePositive(field, value);
  RequireNonNegative("response_settle_s", c.response_settle_s);
  if (c.spool_dynamics) {
    RequirePositive("spool_natural_frequency_Hz", c.spool_natural_frequency_Hz);
    RequirePositive("spool_damping_ratio", c.spool_damping_ratio);
  }
  if (!(std::isfinite(c.response_min_ratio) && c.response_min_ratio < 1.0))
    Refuse("response_min_ratio", c.response_min_ratio, "finite and < 1");
  RequireAbove("flow_check_max_Pa", c.flow_check_max_Pa, "flow_check_min_Pa", c.flow_check_min_Pa);
  for (const auto& [field, value] : {std::pair{"supply_collapse_Pa", c.supply_collapse_Pa},
                                     {"supply_collapse_s", c.supply_collapse_s},
                                     {"supply_collapse_min_spool", c.supply_collapse_min_spool},
                                     {"nominal.A_i_m2", c.nominal.A_i_m2},
                                     {"nominal.A_o_m2", c.nominal.A_o_m2},
                                     {"nominal.stroke_m", c.nominal.stroke_m},
                                     {"nominal.V_i_dead_m3", c.nominal.V_i_dead_m3},
                                     {"nominal.V_o_dead_m3", c.nominal.V_o_dead_m3},
                                     {"nominal.beta_Pa", c.nominal.beta_Pa},
                                     {"nominal.k_v", c.nominal.k_v}})
    RequirePositive(field, value);
}

}  // namespace supervisor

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

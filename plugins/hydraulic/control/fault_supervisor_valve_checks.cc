#include "plugins/hydraulic/control/fault_supervisor_valve_checks.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "plugins/hydraulic/control/fault_supervisor_sensor_checks.h"
#include "plugins/hydraulic/control/spool_response.h"

namespace ahcsim::supervisor {
namespace {

double SignedRoot(double x) {
  return std::copysign(std::sqrt(std::abs(x)), x);
}

}  // namespace

ValveChecks::ValveChecks(const FaultSupervisorConfig& c)
    : c_(c),
      spool_omega_rad_per_s_(2.0 * M_PI * c.spool_natural_frequency_Hz),
      slow_spool_omega_rad_per_s_(2.0 * M_PI * c.flow_spool_min_frequency_Hz) {}

// The position of the datasheet spool driven by the command held over dt (trapezoidal mean;
// the command itself without spool dynamics), and of the slowest spool of the uncertainty.
void ValveChecks::AdvanceModelSpools(double command, double dt, ValveState* s) const {
  if (c_.spool_dynamics) {
    const double before = s->datasheet.x;
    AdvanceSpool(spool_omega_rad_per_s_, c_.spool_damping_ratio, command, dt, &s->datasheet.x,
                 &s->datasheet.v);
    s->datasheet.integral += 0.5 * (before + s->datasheet.x) * dt;
  } else {
    s->datasheet.integral += command * dt;
  }
  const double slow_before = s->slowest.x;
  AdvanceSpool(slow_spool_omega_rad_per_s_, c_.spool_damping_ratio, command, dt, &s->slowest.x,
               &s->slowest.v);
  s->slowest.integral += 0.5 * (slow_before + s->slowest.x) * dt;
  s->command_integral += command * dt;
  s->since_sample_s += dt;
}

// The nominal valve and chamber model with the held command and the measured pressures =>
// the stroke rate each chamber's continuity implies (returned: their mean), and the spool
// position the measured flows imply. Two checks, paused while a pressure is outside the band
// where a relief or anti-cavitation valve may flow (the model has neither) and near the stops:
//   valve_flow_mismatch:  the measured stroke rate's distance from the interval of rates the
//                         uncertainty allows, low-passed, beyond flow_residual_m_per_s +
//                         flow_residual_fraction·|model rate| in both chambers, same sign;
//   valve_not_responding: the spool position the measured flows imply does not follow the
//                         datasheet spool driven by the command (CheckResponse).
double ValveChecks::Check(const Measurements& y, bool armed, double dt, const SupervisorState& prev,
                          ValveState* s, TripLog* trips) const {
  const NominalModel& n = c_.nominal;
  // The sensors may sample slower than the controller (zero-order hold): the model is
  // evaluated when a new stroke or pressure sample arrives, over the time T since the last
  // one, with the command averaged over it.
  AdvanceModelSpools(prev.response.command, dt, s);
  const double prev_Pi = prev.pressure.prev_Pa[0], prev_Po = prev.pressure.prev_Pa[1];
  const bool new_sample = y.P_i_Pa != prev_Pi || y.P_o_Pa != prev_Po ||
                          y.stroke_m != prev.stroke.prev_stroke_m ||
                          y.stroke_rate_m_per_s != prev.stroke.prev_rate_m_per_s;
  if (!new_sample) return s->predicted_rate_m_per_s;
  const double T = s->since_sample_s;
  // The flow check uses the command: it compares instantaneous flows, and a spool model that
  // is not the plant's (the datasheet default with an ideal valve) swamps it in a fast swing.
  // The response check judges slow steps, where the model's lag is the honest comparison.
  const double u = s->command_integral / T;
  const double u_spool = s->datasheet.integral / T;
  const double u_slow = s->slowest.integral / T;
  s->datasheet.integral = s->command_integral = s->slowest.integral = s->since_sample_s = 0.0;
  const double half = 0.5 * n.stroke_m;
  const double x = std::clamp(y.stroke_m, -half, half);
  const double V_i = n.V_i_dead_m3 + n.A_i_m2 * (half + x);
  const double V_o = n.V_o_dead_m3 + n.A_o_m2 * (half - x);
  const double P_i = 0.5 * (y.P_i_Pa + prev_Pi), P_o = 0.5 * (y.P_o_Pa + prev_Po);
  const double Q_leak = n.C_ip_m3_per_s_Pa * (P_i - P_o);
  const double dPi = (y.P_i_Pa - prev_Pi) / T, dPo = (y.P_o_Pa - prev_Po) / T;
  // Orifice pressure drops (docs/benchmark.md (B5)): x_v >= 0 feeds i from supply and drains o
  // to tank; x_v < 0 the reverse.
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
  s->predicted_rate_m_per_s = 0.5 * (v_i + v_o);
  const auto chamber_in_band = [&](double P) {
    return P > c_.flow_check_min_Pa && P < c_.flow_check_max_Pa;
  };
  const bool i_in_band = chamber_in_band(y.P_i_Pa), o_in_band = chamber_in_band(y.P_o_Pa);
  FlowCheckState& f = s->flow;
  if ((!i_in_band && !o_in_band) || AtEndStop(y.stroke_m, c_)) {
    // Nor does the model know the stroke rate there: a cavitating chamber at its makeup
    // pressure, or one against its relief, does not obey continuity, and a stalled cylinder
    // (load at capacity, spool saturated, the rod chamber at supply and the piston chamber
    // cavitating) would otherwise read as travel to stroke_stale (docs/faults.md §3.2).
    s->predicted_rate_m_per_s = 0.0;
    s->response.anchor_time_s = -1.0;  // no comparison across a pause,
    s->response.age_s = -1.0;          // and the response filters restart after it
    f.restart = 1.0;  // nor does the flow residual carry a relief or makeup stretch
    return s->predicted_rate_m_per_s;
  }
  const bool both_in_band = i_in_band && o_in_band;
  if (!both_in_band) {
    // One chamber at its makeup or relief pressure (docs/faults.md §3.3): the model's stroke
    // rate means nothing for stroke_stale and the response check pauses, as above; the other
    // chamber still obeys continuity and the flow check judges it alone (below).
    s->predicted_rate_m_per_s = 0.0;
    s->response.anchor_time_s = -1.0;
    s->response.age_s = -1.0;
  }
  if (f.restart != 0.0) {
    f.residual_i = f.residual_o = f.model_i = f.model_o = 0.0;
    f.restart = 0.0;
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
  // A chamber outside the band restarts from 0 when it returns (as after a pause).
  f.residual_i = i_in_band ? flush(f.residual_i + a * ((vm - near_i) - f.residual_i)) : 0.0;
  f.residual_o = o_in_band ? flush(f.residual_o + a * ((vm - near_o) - f.residual_o)) : 0.0;
  f.model_i = i_in_band ? f.model_i + a * (near_i - f.model_i) : 0.0;
  f.model_o = o_in_band ? f.model_o + a * (near_o - f.model_o) : 0.0;
  const double r_i = f.residual_i, r_o = f.residual_o;
  const auto threshold = [&](double model) {
    return c_.flow_residual_m_per_s + c_.flow_residual_fraction * std::abs(model);
  };
  // The supply-fed chamber's rate is uncertain by the supply pressure's tolerance: while its
  // drop P_s − P is within twice that tolerance the admissible interval spans from little to
  // full flow and the chamber says nothing (as for x̂ below); the tank-fed one is judged alone.
  const double supply_tolerance_Pa = 2.0 * c_.supply_pressure_fraction * n.P_s_Pa;
  const bool i_uninformative = x_lo > 0.0 && n.P_s_Pa - y.P_i_Pa < supply_tolerance_Pa;
  const bool o_uninformative = x_hi < 0.0 && n.P_s_Pa - y.P_o_Pa < supply_tolerance_Pa;
  const bool judge_i = i_in_band && !i_uninformative, judge_o = o_in_band && !o_uninformative;
  if (judge_i && judge_o) {
    f.margin = r_i * r_o > 0.0 ? std::min(std::abs(r_i) / threshold(f.model_i),
                                          std::abs(r_o) / threshold(f.model_o))
                               : 0.0;
    if (f.margin > 1.0) trips->Trip(kValveFlowMismatch, std::abs(r_i) < std::abs(r_o) ? r_i : r_o);
  } else if (judge_i || judge_o) {
    const double r = judge_i ? r_i : r_o;
    f.margin = std::abs(r) /
               (c_.single_chamber_threshold_factor * threshold(judge_i ? f.model_i : f.model_o));
    if (f.margin > 1.0) trips->Trip(kValveFlowMismatch, r);
  } else {
    f.margin = 0.0;
  }
  if (!both_in_band) return s->predicted_rate_m_per_s;

  // The spool position the measured flows imply: Q_i = k_v x̂ √Δp_i and Q_o = k_v x̂ √Δp_o
  // solved for x̂ in least squares, x̂ = (Q_i √Δp_i + Q_o √Δp_o) / (k_v (Δp_i + Δp_o)), so a
  // chamber whose orifice drop is near zero (its flow says nothing about the spool) weighs
  // little. Both flows carry the spool's sign.
  // The supply-side orifice's drop P_s − P is uncertain by the supply pressure's tolerance;
  // while it is within twice that tolerance its flow says nothing reliable about the spool
  // (near saturation a 5 % P_s error halves or doubles √Δp), and it is left out.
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
  CheckResponse(sample, y.time_s, T, armed, &s->response, trips);
  return s->predicted_rate_m_per_s;
}

// valve_not_responding on the (model) spool position u and the implied one x̂, both
// low-passed over response_filter_s. Since the anchor the command has moved by Δu; the
// implied spool must have moved by at least response_min_ratio·Δu in the same direction.
// Judged once |Δu| reaches the required step, at the earliest response_min_time_s after
// the anchor (a faster step is within the spool's own lag); re-anchored after each step and
// after response_window_s without one. The required step is response_command_step or, if
// larger, the noise gate's. No anchor before arming and while the filters settle.
void ValveChecks::CheckResponse(const SpoolSample& x, double t_s, double T, bool armed,
                                ResponseCheckState* s, TripLog* trips) const {
  const double u = x.model, x_hat = x.implied;
  const double a = T / (c_.response_filter_s + T);
  if (s->age_s < 0.0) {
    s->command_low = u;
    s->estimate_low = x_hat;
    s->slow_command_low = x.slow_model;
    s->corner_low = x.corners;
    s->age_s = 0.0;
  } else {
    s->command_low += a * (u - s->command_low);
    s->estimate_low += a * (x_hat - s->estimate_low);
    s->slow_command_low += a * (x.slow_model - s->slow_command_low);
    for (int k = 0; k < kCorners; ++k) s->corner_low[k] += a * (x.corners[k] - s->corner_low[k]);
    s->age_s += T;
    // The noise is that of the residual x̂ − u: the spool's own motion, which both follow,
    // is not noise (with slow sensors it dominates x̂'s sample-to-sample change).
    // Running mean at first (weight T/(t + T)), then exponential over the filter time.
    const double change = (x_hat - u) - s->prev_residual;
    s->noise_time_s += T;
    const double w = T / (std::min(s->noise_time_s, c_.response_noise_filter_s) + T);
    s->noise_mean_square += w * (change * change - s->noise_mean_square);
  }
  s->prev_residual = x_hat - u;
  // White noise of variance σ² = E[Δr²]/2 (r = x̂ − u) through the first-order filter:
  // a/(2 − a)·σ²; the difference of two filtered values (now and at the anchor): twice that.
  const double sigma_change = std::sqrt(s->noise_mean_square * a / (2.0 - a));
  s->step = std::max(c_.response_command_step,
                     c_.response_noise_sigmas * sigma_change / (1.0 - c_.response_min_ratio));
  const double du = s->command_low - s->anchor_command;
  const double step_time_s = t_s - s->anchor_time_s;
  const bool settled = armed && s->age_s >= c_.response_settle_s - kTimeSlack * T;
  const bool stale_anchor =
      !settled || s->anchor_time_s < 0.0 || step_time_s > c_.response_window_s;
  if (!stale_anchor && std::abs(du) >= s->step && step_time_s >= c_.response_min_time_s) {
    s->ratio = MostResponsiveRatio(du, *s);
    if (s->ratio < c_.response_min_ratio) trips->Trip(kValveNotResponding, s->ratio);
  }
  if (stale_anchor || std::abs(du) >= s->step) {
    s->anchor_command = s->command_low;
    s->anchor_estimate = s->estimate_low;
    s->anchor_slow_command = s->slow_command_low;
    s->corner_anchor = s->corner_low;
    s->anchor_time_s = t_s;
  }
}

// The ratio (implied spool's move)/(model spool's move) most favourable to the valve over the
// uncertainty: β nominal and at both ends, the datasheet and the slowest spool (the latter only
// if it has moved by at least half as much the same way: a ratio over a model that has hardly
// moved says nothing). A working valve must fail every combination to trip.
double ValveChecks::MostResponsiveRatio(double du, const ResponseCheckState& s) {
  std::array<double, kCorners + 1> moves{s.estimate_low - s.anchor_estimate};
  for (int k = 0; k < kCorners; ++k) moves[k + 1] = s.corner_low[k] - s.corner_anchor[k];
  const double du_slow = s.slow_command_low - s.anchor_slow_command;
  const bool slow_usable = du_slow * du > 0.0 && std::abs(du_slow) >= 0.5 * std::abs(du);
  double best = moves[0] / du;
  for (double m : moves) {
    best = std::max(best, m / du);
    if (slow_usable) best = std::max(best, m / du_slow);
  }
  return best;
}

void ValveChecks::CheckSupply(const Measurements& y, double command, double dt, ValveState* s,
                              TripLog* trips) const {
  const double highest_Pa = std::max(y.P_i_Pa, y.P_o_Pa);
  // "Open" must hold for every spool the uncertainty allows (docs/faults.md §3.2): the command
  // and the slowest spool both beyond the threshold, the same way. A spool that has only just
  // been commanded open (e.g. a cylinder braked to rest by the stroke limiter, its command
  // crossing zero) may still be shut, and then both chambers sit low with the supply intact.
  const bool open_for_every_spool =
      std::abs(command) > c_.supply_collapse_min_spool &&
      std::abs(s->slowest.x) > c_.supply_collapse_min_spool && command * s->slowest.x > 0.0;
  const bool collapsed = highest_Pa < c_.supply_collapse_Pa && open_for_every_spool &&
                         !AtEndStop(y.stroke_m, c_);
  s->collapse_time_s = collapsed ? s->collapse_time_s + dt : 0.0;
  if (s->collapse_time_s >= c_.supply_collapse_s - kTimeSlack * dt)
    trips->Trip(kSupplyLost, highest_Pa);
}

}  // namespace ahcsim::supervisor

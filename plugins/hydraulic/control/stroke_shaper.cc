#include "plugins/hydraulic/control/stroke_shaper.h"

#include <algorithm>
#include <cmath>

#include "io/config_checks.h"

namespace ahcsim {

namespace {
const ValueChecker kCheck("", " is invalid: ");
}  // namespace

StrokeShaper::StrokeShaper(const StrokeLimitConfig& c)
    : c_(c), soft_limit_m_(0.5 * c.stroke_m - c.soft_margin_m) {
  kCheck.Positive("stroke_limit.max_decel_m_per_s2", c.max_decel_m_per_s2);
  kCheck.Positive("stroke_limit.overrun_decel_m_per_s2", c.overrun_decel_m_per_s2);
  kCheck.Positive("stroke_limit.return_rate_per_s", c.return_rate_per_s);
  kCheck.Positive("stroke_limit.rejoin_tolerance_m", c.rejoin_tolerance_m);
  kCheck.Require(std::isfinite(c.soft_margin_m) && c.soft_margin_m >= 0.0 &&
                     c.soft_margin_m < 0.5 * c.stroke_m,
                 "stroke_limit.soft_margin_m", "must lie in [0, nominal.stroke_m / 2)",
                 c.soft_margin_m);
  kCheck.Require(std::isfinite(c.release_margin_m) && c.release_margin_m >= 0.0 &&
                     c.release_margin_m < soft_limit_m_,
                 "stroke_limit.release_margin_m",
                 "must lie in [0, nominal.stroke_m / 2 - soft_margin_m)", c.release_margin_m);
  kCheck.Require(std::isfinite(c.min_hold_s) && c.min_hold_s >= 0.0, "stroke_limit.min_hold_s",
                 "must be finite and >= 0", c.min_hold_s);
}

double StrokeShaper::BrakingSpeed_m_per_s(double d, double a, double dt) {
  if (d <= 0.0) return 0.0;
  return a * dt * (std::sqrt(0.25 + 2.0 * d / (a * dt * dt)) - 0.5);
}

bool StrokeShaper::StopsBeyond(double limit, double x, double v, double dt_s) const {
  if (std::abs(x) > limit) return true;
  const double left_m = v >= 0.0 ? limit - x : x + limit;
  return std::abs(v) > BrakingSpeed_m_per_s(left_m, c_.max_decel_m_per_s2, dt_s);
}

double StrokeShaper::StoppingPoint_m(double x_m, double v_m_per_s, double decel_m_per_s2) {
  return x_m + v_m_per_s * std::abs(v_m_per_s) / (2.0 * decel_m_per_s2);
}

int StrokeShaper::OverrunLimit(const StrokeSetPoint& demand, double stroke_m,
                               double stroke_rate_m_per_s) const {
  // The side is the measured stopping point's, not the rate's sign: a cylinder at rest past the
  // soft limit overruns it whatever the sign of its noisy, near-zero rate.
  const double stroke_stop_m =
      StoppingPoint_m(stroke_m, stroke_rate_m_per_s, c_.max_decel_m_per_s2);
  const int side = stroke_stop_m > soft_limit_m_ ? 1 : stroke_stop_m < -soft_limit_m_ ? -1 : 0;
  if (side == 0) return 0;
  const double demand_stop_m =
      StoppingPoint_m(demand.x_m, demand.v_m_per_s, c_.overrun_decel_m_per_s2);
  const bool demand_overruns =
      side * demand.x_m > soft_limit_m_ || side * demand_stop_m > soft_limit_m_;
  return demand_overruns ? side : 0;
}

double StrokeShaper::DemandTravel_m(const StrokeSetPoint& demand, double dt_s) {
  return demand.v_m_per_s * dt_s - 0.5 * demand.a_m_per_s2 * dt_s * dt_s;
}

bool StrokeShaper::MayRelease(const StrokeSetPoint& demand, double stroke_m,
                              double stroke_rate_m_per_s, std::span<const double> s,
                              double dt_s) const {
  // Eq. S5: held for min_hold_s (half a step of slack against the accumulated sum), both
  // continuous stopping points release_margin_m inside the soft limits, and the set-point back
  // on the demand at the same instant (the last set-point advanced by the demand's travel over
  // the period, eq. S4a; unadvanced, the gap was biased by v_d·T: docs/stroke-management.md
  // "Independent of the sample period").
  const double inner_m = soft_limit_m_ - c_.release_margin_m;
  const auto inside = [&](double x_m, double v_m_per_s) {
    return std::abs(x_m) <= inner_m &&
           std::abs(StoppingPoint_m(x_m, v_m_per_s, c_.max_decel_m_per_s2)) <= inner_m;
  };
  return s[kHeld] >= c_.min_hold_s - 0.5 * dt_s && inside(demand.x_m, demand.v_m_per_s) &&
         inside(stroke_m, stroke_rate_m_per_s) &&
         std::abs(demand.x_m - (s[kX] + DemandTravel_m(demand, dt_s))) <= c_.rejoin_tolerance_m;
}

void StrokeShaper::Reset(const StrokeSetPoint& demand, std::span<double> s) const {
  s[kX] = demand.x_m;
  s[kV] = demand.v_m_per_s;
  s[kLimited] = 0.0;
  s[kHeld] = 0.0;
}

StrokeSetPoint StrokeShaper::Shape(const StrokeSetPoint& demand, double stroke_m,
                                   double stroke_rate_m_per_s, std::span<double> s,
                                   double dt_s) const {
  if (!c_.enabled) return demand;
  if (Limited(s)) {
    s[kHeld] += dt_s;
    if (MayRelease(demand, stroke_m, stroke_rate_m_per_s, s, dt_s))
      s[kLimited] = 0.0;  // rejoined: transparent again
  } else if (StopsBeyond(soft_limit_m_, demand.x_m, demand.v_m_per_s, dt_s) ||
             StopsBeyond(soft_limit_m_, stroke_m, stroke_rate_m_per_s, dt_s)) {
    s[kLimited] = 1.0;
    s[kHeld] = 0.0;
  }
  if (!Limited(s)) {
    s[kX] = demand.x_m;
    s[kV] = demand.v_m_per_s;
    return demand;
  }
  // Eq. S4: follow the demand and close the gap at k_r, at most at the braking speed of eq. S3
  // toward either soft limit.
  const double a = c_.max_decel_m_per_s2, hi = soft_limit_m_;
  // Eq. S6: a cylinder that lags its set-point and whose own stopping point lies beyond the soft
  // limit it moves to, while the demand truly overruns that limit (a capacity-limited sample
  // catching up at full spool on a set-point held at the limit), would be driven on by the
  // set-point's lead. The set-point is pulled back onto the measured stroke, so the braking of
  // eq. S3 starts from where the cylinder is, not from where the set-point ran ahead to. Never
  // outward past it.
  double x = s[kX];
  const int overrun = OverrunLimit(demand, stroke_m, stroke_rate_m_per_s);  // +1, -1 or 0
  if (overrun * (x - stroke_m) > 0.0) x = stroke_m;
  // Eq. S4a: the gap at the same instant, the last set-point advanced by the demand's travel
  // over the period (its rate and acceleration now), and the rate that keeps that offset.
  const double travel_m = DemandTravel_m(demand, dt_s);
  const double gap_m = demand.x_m - (x + travel_m);
  const double v_wanted = travel_m / dt_s + c_.return_rate_per_s * gap_m;
  // Eq. S7: an overrunning cylinder (as in eq. S6) that leads its set-point toward a limit would
  // come to rest that far beyond the set-point's rest point: the set-point brakes to rest short
  // of the soft limit by the measured lead, so the cylinder, not the set-point, stops on it.
  const double lead_up = overrun > 0 ? std::max(0.0, stroke_m - x) : 0.0;
  const double lead_down = overrun < 0 ? std::max(0.0, x - stroke_m) : 0.0;
  const double v_up = BrakingSpeed_m_per_s(hi - lead_up - x, a, dt_s);
  const double v_down = BrakingSpeed_m_per_s(x + hi - lead_down, a, dt_s);
  double v = std::clamp(v_wanted, -v_down, v_up);
  // The last braking step may end up to a·dt²/8 past the limit: stop on it.
  const double x_next = std::clamp(x + v * dt_s, -hi, hi);
  const bool following = v == v_wanted && x_next == x + v * dt_s;
  v = (x_next - x) / dt_s;
  // Braking: the exact step's deceleration (eq. S3). Following: d/dt of eq. S4, which keeps the
  // measured heave rate's noise out of a finite difference.
  const double accel = following ? demand.a_m_per_s2 + c_.return_rate_per_s * (demand.v_m_per_s - v)
                                 : (v - s[kV]) / dt_s;
  const StrokeSetPoint out{x_next, v, accel};
  s[kX] = x_next;
  s[kV] = v;
  return out;
}

const ParamTable<StrokeLimitConfig>& StrokeLimitParams() {
  using C = StrokeLimitConfig;
  static const ParamTable<C> table(
      "StrokeLimitConfig",
      {
          Flag("enabled", &C::enabled,
               "shape the set-point to stop inside the soft limits (pid, dob_ancc, dob_ancc_plus)"),
          Number("soft_margin_m", "m", &C::soft_margin_m, Closed(0, 50),
                 "soft limits at +-(controller.nominal.stroke_m / 2 - margin)"),
          Number("max_decel_m_per_s2", "m/s^2", &C::max_decel_m_per_s2, Positive(100),
                 "set-point braking deceleration toward a soft limit"),
          Number("overrun_decel_m_per_s2", "m/s^2", &C::overrun_decel_m_per_s2, Positive(100),
                 "braking from the measured stroke (S6, S7) only while the demand braked at this "
                 "deceleration stops past the soft limit"),
          Number("return_rate_per_s", "1/s", &C::return_rate_per_s, Positive(1e3),
                 "rate at which the shaped set-point rejoins the demand"),
          Number("rejoin_tolerance_m", "m", &C::rejoin_tolerance_m, Positive(1),
                 "the set-point counts as rejoined within this distance of the demand"),
          Number("release_margin_m", "m", &C::release_margin_m, Closed(0, 50),
                 "hysteresis: a limited interval ends only with both stopping points this far "
                 "inside the soft limits"),
          Number("min_hold_s", "s", &C::min_hold_s, Closed(0, 1e3),
                 "a limited interval lasts at least this long"),
      });
  return table;
}

}  // namespace ahcsim

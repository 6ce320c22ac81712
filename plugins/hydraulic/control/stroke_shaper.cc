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
  kCheck.Positive("stroke_limit.return_rate_per_s", c.return_rate_per_s);
  kCheck.Positive("stroke_limit.rejoin_tolerance_m", c.rejoin_tolerance_m);
  kCheck.Require(std::isfinite(c.soft_margin_m) && c.soft_margin_m >= 0.0 &&
                     c.soft_margin_m < 0.5 * c.stroke_m,
                 "stroke_limit.soft_margin_m", "must lie in [0, nominal.stroke_m / 2)",
                 c.soft_margin_m);
}

double StrokeShaper::BrakingSpeed_m_per_s(double d, double a, double dt) {
  if (d <= 0.0) return 0.0;
  return a * dt * (std::sqrt(0.25 + 2.0 * d / (a * dt * dt)) - 0.5);
}

bool StrokeShaper::StopsBeyondSoftLimit(double x, double v, double dt_s) const {
  if (std::abs(x) > soft_limit_m_) return true;
  const double left_m = v >= 0.0 ? soft_limit_m_ - x : x + soft_limit_m_;
  return std::abs(v) > BrakingSpeed_m_per_s(left_m, c_.max_decel_m_per_s2, dt_s);
}

void StrokeShaper::Reset(const StrokeSetPoint& demand, std::span<double> s) const {
  s[kX] = demand.x_m;
  s[kV] = demand.v_m_per_s;
  s[kLimited] = 0.0;
}

StrokeSetPoint StrokeShaper::Shape(const StrokeSetPoint& demand, double stroke_m,
                                   double stroke_rate_m_per_s, std::span<double> s,
                                   double dt_s) const {
  if (!c_.enabled) return demand;
  const bool beyond = StopsBeyondSoftLimit(demand.x_m, demand.v_m_per_s, dt_s) ||
                      StopsBeyondSoftLimit(stroke_m, stroke_rate_m_per_s, dt_s);
  if (Limited(s) && !beyond && std::abs(demand.x_m - s[kX]) <= c_.rejoin_tolerance_m)
    s[kLimited] = 0.0;  // rejoined: transparent again
  else if (beyond)
    s[kLimited] = 1.0;
  if (!Limited(s)) {
    s[kX] = demand.x_m;
    s[kV] = demand.v_m_per_s;
    return demand;
  }
  // Eq. S4: follow the demand and close the gap at k_r, at most at the braking speed of eq. S3
  // toward either soft limit.
  const double a = c_.max_decel_m_per_s2, x = s[kX], hi = soft_limit_m_;
  // The gap: where following the demand's rate for this step leaves the set-point from it.
  const double gap_m = demand.x_m - (x + demand.v_m_per_s * dt_s);
  const double v_wanted = demand.v_m_per_s + c_.return_rate_per_s * gap_m;
  const double v_up = BrakingSpeed_m_per_s(hi - x, a, dt_s);
  const double v_down = BrakingSpeed_m_per_s(x + hi, a, dt_s);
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
          Number("return_rate_per_s", "1/s", &C::return_rate_per_s, Positive(1e3),
                 "rate at which the shaped set-point rejoins the demand"),
          Number("rejoin_tolerance_m", "m", &C::rejoin_tolerance_m, Positive(1),
                 "the set-point counts as rejoined within this distance of the demand"),
      });
  return table;
}

}  // namespace ahcsim

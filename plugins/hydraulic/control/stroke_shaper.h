// Stroke management (docs/stroke-management.md): a set-point shaper shared by the stroke
// controllers (pid, dob_ancc, dob_ancc_plus). While the compensation demand stays inside the
// soft limits ±(L/2 − margin) it passes the demand through unchanged. When the demand's stopping
// point at the stated deceleration (eq. S1), or the measured stroke's, lies beyond a soft limit,
// the shaped set-point takes over: it follows the demand at a speed bounded by the discrete
// braking speed of eq. S3, so it comes to rest at the soft limit with deceleration
// max_decel_m_per_s2 and never passes it, and it returns to the demand at return_rate_per_s
// (eq. S4) once the demand turns back. It reads only the demand (built from measurements), the
// measured stroke and stroke rate, and configuration.
#pragma once

#include <span>

#include "config/param_table.h"

namespace ahcsim {

struct StrokeLimitConfig {
  bool enabled = true;
  double stroke_m = 7.0;  // full stroke L, from controller.nominal.stroke_m (not a key here)
  // Soft limits at ±(L/2 − soft_margin_m): room for the tracking error while braking.
  double soft_margin_m = 0.15;
  double max_decel_m_per_s2 = 1.0;  // braking deceleration of the set-point (eq. S3)
  // The braking from the measured stroke (eqs. S6, S7) acts only while the demand, braked at
  // this deceleration (about the cylinder's own braking capacity), would still stop past the
  // soft limit the cylinder moves to: a demand that truly overruns the stroke, whose set-point is
  // held on the soft limit while a lagging cylinder arrives. Not max_decel_m_per_s2: the 3 m,
  // 10 s realistic crane sine's demand passes the 1 m/s² stopping point on every half cycle
  // though it stays 0.35 m inside the soft limits, and there (S6) took the lagging PID's error
  // away (docs/stroke-management.md §3).
  double overrun_decel_m_per_s2 = 2.0;
  double return_rate_per_s = 2.0;  // k_r of eq. S4: how fast the set-point rejoins the demand
  // The set-point rejoins the demand (and stops being limited) within this distance.
  double rejoin_tolerance_m = 1e-3;
  // Hysteresis (docs/stroke-management.md §3): a limited interval ends only once both stopping
  // points (eq. S1) lie this far inside the soft limits, so the measured rate's noise and
  // quantisation (0.02 m/s steps ≈ 0.02 m of stopping distance at 1 m/s, 1 m/s²) cannot end it.
  double release_margin_m = 0.05;
  // Minimum hold: a limited interval lasts at least this long, so a tracking oscillation of
  // 3–5 Hz about the zone's edge does not end and restart it every cycle. Not longer: a held,
  // braked set-point leaves the command still, and a stuck spool is then slower to detect
  // (docs/stroke-management.md §3: 1 s delayed one crane sample's detection from 0.8 to 7.3 s).
  double min_hold_s = 0.3;
};

// controller.stroke_limit.* (docs/parameters.md); stroke_m comes from controller.nominal.
const ParamTable<StrokeLimitConfig>& StrokeLimitParams();

// A set-point: position along the stroke, its rate and acceleration.
struct StrokeSetPoint {
  double x_m = 0, v_m_per_s = 0, a_m_per_s2 = 0;
};

class StrokeShaper {
 public:
  // State slots: shaped position and rate of the last sample, the limited flag (0/1) and the
  // time since the limited interval began.
  static constexpr int kStateSize = 4;

  // Throws std::invalid_argument "stroke_limit.<field>: ..." on an invalid configuration.
  explicit StrokeShaper(const StrokeLimitConfig& config);

  // (first demand) => the state of a transparent shaper at that demand.
  void Reset(const StrokeSetPoint& demand, std::span<double> state) const;
  // (demand, measured stroke and rate, state) => the set-point to track over the coming period
  // dt_s; advances the state. Exactly the demand while not limited.
  StrokeSetPoint Shape(const StrokeSetPoint& demand, double stroke_m, double stroke_rate_m_per_s,
                       std::span<double> state, double dt_s) const;
  // (state after Shape) => true while the set-point is shaped (a stroke_limited interval).
  static bool Limited(std::span<const double> state) { return state[kLimited] > 0.5; }

  double soft_limit_m() const { return soft_limit_m_; }

  // Eq. S3: the largest speed toward a limit `distance_m` away from which braking at `decel` in
  // steps of dt_s (v_{n+1} = v_n − decel·dt, x_{n+1} = x_n + v_{n+1}·dt) comes to rest at it:
  //   v = decel·dt·(√(1/4 + 2·d/(decel·dt²)) − 1/2)   (→ √(2·decel·d) as dt → 0).
  static double BrakingSpeed_m_per_s(double distance_m, double decel_m_per_s2, double dt_s);
  // Eq. S1b: where a motion at x with rate v comes to rest braked at decel in continuous time,
  // x + v·|v|/(2·decel): the quantity the decisions other than the braking itself compare.
  static double StoppingPoint_m(double x_m, double v_m_per_s, double decel_m_per_s2);
  // Eq. S4a: the demand's travel over the period that ends now, from its rate and acceleration
  // now: v_d·T − a_d·T²/2.
  static double DemandTravel_m(const StrokeSetPoint& demand, double dt_s);

 private:
  enum Slot : int { kX = 0, kV, kLimited, kHeld };
  // Eq. S1: a motion at x with rate v, braked at max_decel in steps of dt_s, stops beyond the
  // limit ±limit_m: |v| exceeds the braking speed of eq. S3 for the stroke left ahead of it.
  bool StopsBeyond(double limit_m, double x_m, double v_m_per_s, double dt_s) const;
  // Eqs. S6, S7 apply toward the soft limit +1 or -1 (0: neither): the measured stroke's
  // continuous stopping point (eq. S1b) lies beyond that limit, and so does the demand's braked
  // at overrun_decel_m_per_s2 (or the demand is past it).
  int OverrunLimit(const StrokeSetPoint& demand, double stroke_m, double stroke_rate_m_per_s) const;
  // Eq. S5: the limited interval may end (hysteresis and minimum hold).
  bool MayRelease(const StrokeSetPoint& demand, double stroke_m, double stroke_rate_m_per_s,
                  std::span<const double> state, double dt_s) const;

  StrokeLimitConfig c_;
  double soft_limit_m_;
};

}  // namespace ahcsim

#include "plugins/hydraulic/cylinder_model.h"

#include <algorithm>
#include <cmath>

namespace ahcsim::hydraulic {

namespace {
constexpr double kAtmosphere_Pa = 101325.0;
}  // namespace

namespace {
double BulkModulusOf(const AirRatio& air, const CylinderParams& p) {
  const double X = p.air_fraction, n = p.air_polytropic_n, P = air.P_Pa, r = air.r;
  return ((1.0 - X) + X * r) / ((1.0 - X) / p.beta_Pa + X * r / (n * P));
}
}  // namespace

AirRatio AirRatioAt(double P_Pa, const CylinderParams& p) {
  const double P = std::max(P_Pa, p.vapour_pressure_Pa);
  return {P, std::pow(kAtmosphere_Pa / P, 1.0 / p.air_polytropic_n)};
}

AirRatio AirRatioNear(double P_Pa, const AirRatio& anchor, const CylinderParams& p) {
  const double P = std::max(P_Pa, p.vapour_pressure_Pa);
  const double delta = (P - anchor.P_Pa) / anchor.P_Pa;
  if (!(std::abs(delta) <= kAirSeriesMaxRelChange)) return AirRatioAt(P, p);
  // (1 + δ)^(−a) = 1 + c₁δ(1 + (c₂/c₁)δ(1 + …)), c_k/c_{k−1} = (−a − k + 1)/k, by Horner.
  constexpr int kTerms = 8;
  constexpr double kInverse[kTerms + 1] = {0,       1,       1.0 / 2, 1.0 / 3, 1.0 / 4,
                                           1.0 / 5, 1.0 / 6, 1.0 / 7, 1.0 / 8};
  const double a = 1.0 / p.air_polytropic_n;
  double sum = 1.0;
  for (int k = kTerms; k >= 1; --k) sum = 1.0 + delta * ((-a - (k - 1)) * kInverse[k]) * sum;
  return {P, anchor.r * sum};
}

double EffectiveBulkModulus_Pa(double P_Pa, const CylinderParams& p) {
  if (p.air_fraction <= 0.0) return p.beta_Pa;
  return BulkModulusOf(AirRatioAt(P_Pa, p), p);
}

double BulkModulusNear_Pa(double P_Pa, const AirRatio& anchor, const CylinderParams& p) {
  if (p.air_fraction <= 0.0) return p.beta_Pa;
  return BulkModulusOf(AirRatioNear(P_Pa, anchor, p), p);
}

double PistonVolume_m3(double x_p_m, const CylinderParams& p) {
  return p.V_i_dead_m3 + p.A_i_m2 * (0.5 * p.stroke_m + x_p_m);
}

double RodVolume_m3(double x_p_m, const CylinderParams& p) {
  return p.V_o_dead_m3 + p.A_o_m2 * (0.5 * p.stroke_m - x_p_m);
}

namespace {

// Past an end stop the swept volume would go negative; the chamber never shrinks below a tenth
// of its dead volume, so a penetrating stop cannot produce a singular pressure equation.
double Guarded(double volume_m3, double dead_m3) {
  return std::max(volume_m3, 0.1 * dead_m3);
}

double ClampSpool(double x, const CylinderParams& p) {
  return std::clamp(x, -p.spool_limit, p.spool_limit);
}

}  // namespace

namespace {
// The continuity equations, with or without the relief/anti-cavitation flows; the valve's
// flow slopes (for the stiffness estimate and signals) only when asked for.
enum class Slopes { kSkip, kCompute };
// The power of each FluidEnergy term at one instant, W.
struct FluidPower {
  double source_W = 0, valve_loss_W = 0, leakage_loss_W = 0, relief_loss_W = 0, makeup_loss_W = 0,
         compression_W = 0, piston_W = 0;
};
// Both chambers' air ratios at a substep's start: the anchors of its RK4 stages' β_e.
struct ChamberAirRatios {
  AirRatio i, o;
};
FluidState FluidDerivativeImpl(double x_p, double v_p, const FluidState& s, double command,
                               const CylinderParams& p, FluidFlows* flows_out,
                               bool with_pressure_valves, Slopes slopes = Slopes::kSkip,
                               FluidPower* power_out = nullptr,
                               const ChamberAirRatios* air = nullptr);
// β_e at P, from the anchor's series when there is one, else by `pow`.
double BulkModulus_Pa(double P_Pa, const AirRatio* anchor, const CylinderParams& p) {
  return anchor ? BulkModulusNear_Pa(P_Pa, *anchor, p) : EffectiveBulkModulus_Pa(P_Pa, p);
}
ChamberAirRatios AirRatiosAt(const FluidState& s, const CylinderParams& p) {
  if (p.air_fraction <= 0.0) return {};
  return {AirRatioAt(s.P_i_Pa, p), AirRatioAt(s.P_o_Pa, p)};
}
int ChooseSubstepsImpl(double x_p, const FluidState& s, double command, double dt_s,
                       const CylinderParams& p, double v_p, const ChamberAirRatios* air);
}  // namespace

double EffectiveSpool(const FluidState& s, double command, const CylinderParams& p) {
  if (!p.valve_enabled) return 0.0;
  return p.spool == SpoolDynamics::kNone ? ClampSpool(command, p) : s.x_v;
}

namespace {

// (state, its flows and pressure rates) => the power of each energy term (FluidEnergy).
FluidPower PowerOf(double x_v, double v_p, const FluidState& s, const FluidFlows& f,
                   const FluidState& rate, double V_i, double V_o, double beta_i, double beta_o,
                   const CylinderParams& p) {
  const double P_i = s.P_i_Pa, P_o = s.P_o_Pa, P_t = p.valve.P_t_Pa, P_a = p.anticav_pressure_Pa;
  const double Q_return = x_v >= 0.0 ? f.valve.Q_o_m3_per_s : -f.valve.Q_i_m3_per_s;
  const double valve_source = p.valve.P_s_Pa * f.valve.Q_supply_m3_per_s - P_t * Q_return;
  FluidPower w;
  w.source_W = valve_source - P_t * (f.Q_relief_i_m3_per_s + f.Q_relief_o_m3_per_s) +
               P_a * (f.Q_anticav_i_m3_per_s + f.Q_anticav_o_m3_per_s);
  w.valve_loss_W = valve_source - (P_i * f.valve.Q_i_m3_per_s - P_o * f.valve.Q_o_m3_per_s);
  w.leakage_loss_W = (P_i - P_o) * f.Q_leak_m3_per_s;
  w.relief_loss_W = (P_i - P_t) * f.Q_relief_i_m3_per_s + (P_o - P_t) * f.Q_relief_o_m3_per_s;
  w.makeup_loss_W = (P_a - P_i) * f.Q_anticav_i_m3_per_s + (P_a - P_o) * f.Q_anticav_o_m3_per_s;
  w.compression_W = P_i * V_i / beta_i * rate.P_i_Pa + P_o * V_o / beta_o * rate.P_o_Pa;
  w.piston_W = (p.A_i_m2 * P_i - p.A_o_m2 * P_o) * v_p;
  return w;
}

FluidState FluidDerivativeImpl(double x_p, double v_p, const FluidState& s, double command,
                               const CylinderParams& p, FluidFlows* flows_out,
                               bool with_pressure_valves, Slopes slopes, FluidPower* power_out,
                               const ChamberAirRatios* air) {
  FluidFlows f{};
  const double x_v = p.ports_blocked ? 0.0 : EffectiveSpool(s, command, p);
  f.valve = slopes == Slopes::kCompute ? ComputeValveFlows(x_v, s.P_i_Pa, s.P_o_Pa, p.valve)
                                       : ComputeValveFlowRates(x_v, s.P_i_Pa, s.P_o_Pa, p.valve);
  f.Q_leak_m3_per_s = p.C_ip_m3_per_s_Pa * (s.P_i_Pa - s.P_o_Pa);
  if (p.relief_enabled && with_pressure_valves) {
    f.Q_relief_i_m3_per_s =
        p.relief_gain_m3_per_s_Pa * std::max(0.0, s.P_i_Pa - p.relief_pressure_Pa);
    f.Q_relief_o_m3_per_s =
        p.relief_gain_m3_per_s_Pa * std::max(0.0, s.P_o_Pa - p.relief_pressure_Pa);
  }
  if (p.anticav_enabled && with_pressure_valves) {
    f.Q_anticav_i_m3_per_s =
        p.anticav_gain_m3_per_s_Pa * std::max(0.0, p.anticav_pressure_Pa - s.P_i_Pa);
    f.Q_anticav_o_m3_per_s =
        p.anticav_gain_m3_per_s_Pa * std::max(0.0, p.anticav_pressure_Pa - s.P_o_Pa);
  }
  const double V_i = Guarded(PistonVolume_m3(x_p, p), p.V_i_dead_m3);
  const double V_o = Guarded(RodVolume_m3(x_p, p), p.V_o_dead_m3);
  FluidState d{};
  // Ṗ_i = β/V_i (Q_i − A_i ẋ_p − C_ip (P_i − P_o) − Q_relief,i + Q_anticav,i)
  const double beta_i = BulkModulus_Pa(s.P_i_Pa, air ? &air->i : nullptr, p);
  const double beta_o = BulkModulus_Pa(s.P_o_Pa, air ? &air->o : nullptr, p);
  d.P_i_Pa = beta_i / V_i *
             (f.valve.Q_i_m3_per_s - p.A_i_m2 * v_p - f.Q_leak_m3_per_s - f.Q_relief_i_m3_per_s +
              f.Q_anticav_i_m3_per_s);
  // Ṗ_o = β/V_o (−Q_o + A_o ẋ_p + C_ip (P_i − P_o) − Q_relief,o + Q_anticav,o)
  d.P_o_Pa = beta_o / V_o *
             (-f.valve.Q_o_m3_per_s + p.A_o_m2 * v_p + f.Q_leak_m3_per_s - f.Q_relief_o_m3_per_s +
              f.Q_anticav_o_m3_per_s);
  if (power_out) *power_out = PowerOf(x_v, v_p, s, f, d, V_i, V_o, beta_i, beta_o, p);
  const double target = p.valve_enabled ? ClampSpool(command, p) : 0.0;
  switch (p.spool) {
    case SpoolDynamics::kNone:
      break;
    case SpoolDynamics::kFirstOrder:
      d.x_v = (target - s.x_v) / p.spool_time_constant_s;
      break;
    case SpoolDynamics::kSecondOrder: {
      const double w = p.spool_natural_frequency_rad_per_s;
      d.x_v = s.v_v_per_s;
      d.v_v_per_s = w * w * (target - s.x_v) - 2.0 * p.spool_damping_ratio * w * s.v_v_per_s;
      break;
    }
  }
  if (flows_out) *flows_out = f;
  return d;
}

}  // namespace

FluidState FluidDerivative(double x_p, double v_p, const FluidState& s, double command,
                           const CylinderParams& p, FluidFlows* flows_out) {
  return FluidDerivativeImpl(x_p, v_p, s, command, p, flows_out, true, Slopes::kCompute);
}

int ChooseSubsteps(double x_p, const FluidState& s, double command, double dt_s,
                   const CylinderParams& p, double v_p) {
  return ChooseSubstepsImpl(x_p, s, command, dt_s, p, v_p, nullptr);
}

namespace {

int ChooseSubstepsImpl(double x_p, const FluidState& s, double command, double dt_s,
                       const CylinderParams& p, double v_p, const ChamberAirRatios* air) {
  // One evaluation gives both the valve's slopes (for λ) and the pressure rate with the piston
  // moving (for the pressure-change rule below); the slopes do not depend on ẋ_p.
  FluidFlows f{};
  const FluidState rate =
      FluidDerivativeImpl(x_p, v_p, s, command, p, &f, false, Slopes::kCompute, nullptr, air);
  const double V_i = Guarded(PistonVolume_m3(x_p, p), p.V_i_dead_m3);
  const double V_o = Guarded(RodVolume_m3(x_p, p), p.V_o_dead_m3);
  double conductance_i = std::abs(f.valve.dQi_dPi) + p.C_ip_m3_per_s_Pa;
  double conductance_o = std::abs(f.valve.dQo_dPo) + p.C_ip_m3_per_s_Pa;
  // Relief and anti-cavitation valves are integrated implicitly (ImplicitPressureStep), so
  // their stiff gains do not limit the substep.
  const double beta_i = BulkModulus_Pa(s.P_i_Pa, air ? &air->i : nullptr, p);
  const double beta_o = BulkModulus_Pa(s.P_o_Pa, air ? &air->o : nullptr, p);
  double lambda = std::max(beta_i / V_i * conductance_i, beta_o / V_o * conductance_o);
  if (p.spool == SpoolDynamics::kFirstOrder)
    lambda = std::max(lambda, 1.0 / p.spool_time_constant_s);
  if (p.spool == SpoolDynamics::kSecondOrder) {
    const double w = p.spool_natural_frequency_rad_per_s, z = p.spool_damping_ratio;
    lambda = std::max(lambda, w * (z + std::sqrt(std::max(0.0, z * z - 1.0)) + 1.0));
  }
  // The pressure rate with the piston moving, valve and piston flows together: near the rod end
  // at several m/s the piston term β·A·|ẋ_p|/V alone would swing P_o by tens of MPa in one
  // coarse substep, so no substep may move a pressure by more than
  // substep_max_pressure_change_Pa at the step's starting rate.
  const double pressure_rate_Pa_per_s = std::max(std::abs(rate.P_i_Pa), std::abs(rate.P_o_Pa));
  const double n =
      std::max(std::ceil(lambda * dt_s / p.substep_stiffness_target),
               std::ceil(pressure_rate_Pa_per_s * dt_s / p.substep_max_pressure_change_Pa));
  // A non-finite state or command (a diverging run) gives a NaN λ: one substep; the run's
  // divergence check then stops it. Converting NaN to int would be undefined.
  if (std::isnan(n)) return 1;
  return static_cast<int>(std::clamp(n, 1.0, static_cast<double>(p.max_substeps)));
}

}  // namespace

namespace {

FluidState Axpy(const FluidState& s, double h, const FluidState& d) {
  return {s.P_i_Pa + h * d.P_i_Pa, s.P_o_Pa + h * d.P_o_Pa, s.x_v + h * d.x_v,
          s.v_v_per_s + h * d.v_v_per_s};
}

// The spool stops at its limit: position clamped, outward velocity removed.
void ApplySpoolLimit(FluidState* s, const CylinderParams& p) {
  if (s->x_v > p.spool_limit) {
    s->x_v = p.spool_limit;
    s->v_v_per_s = std::min(0.0, s->v_v_per_s);
  } else if (s->x_v < -p.spool_limit) {
    s->x_v = -p.spool_limit;
    s->v_v_per_s = std::max(0.0, s->v_v_per_s);
  }
}

// Relief (chamber → tank above P_r) and anti-cavitation (makeup → chamber below P_a) valves are
// linear in the chamber pressure and very stiff, and while makeup is active the valve's own
// drain works near Δp → 0 where the orifice slope is steep. A substep in which either valve is
// open (at its start or on the valve-free RK4 path) is therefore redone for the pressures by
// implicit (backward) Euler on the full equations, P1 = P0 + h·f(P1), solved by Newton:
//   (I − h·J(P_k))·ΔP = P0 + h·f(P_k) − P_k,  J = ∂f/∂P by central differences at P_k,
// from P_0 = the substep's start. The valves' state therefore is the one at the substep's end,
// not its start, so a makeup valve that opens inside the substep is seen. It is L-stable,
// conserves oil (every flow is evaluated, none clamped) and has the exact steady state f(P) = 0.
// Substeps with both valves closed keep RK4.
bool PressureValvesOpen(double P_Pa, const CylinderParams& p) {
  return (p.relief_enabled && P_Pa > p.relief_pressure_Pa) ||
         (p.anticav_enabled && P_Pa < p.anticav_pressure_Pa);
}

void ImplicitPressureStep(FluidState* s, const FluidState& start, double x_end, double v_p,
                          double command, double h, const CylinderParams& p) {
  constexpr int kMaxNewtonIterations = 6;
  const auto rates = [&](double P_i, double P_o) {
    FluidState q = *s;  // the spool as RK4 left it at the substep's end
    q.P_i_Pa = P_i;
    q.P_o_Pa = P_o;
    return FluidDerivativeImpl(x_end, v_p, q, command, p, nullptr, true);
  };
  double P_i = start.P_i_Pa, P_o = start.P_o_Pa;
  for (int k = 0; k < kMaxNewtonIterations; ++k) {
    const FluidState f0 = rates(P_i, P_o);
    const double di = std::max(1.0, 1e-6 * std::abs(P_i));
    const double dq = std::max(1.0, 1e-6 * std::abs(P_o));
    const FluidState fi_p = rates(P_i + di, P_o), fi_m = rates(P_i - di, P_o);
    const FluidState fo_p = rates(P_i, P_o + dq), fo_m = rates(P_i, P_o - dq);
    const double J_ii = (fi_p.P_i_Pa - fi_m.P_i_Pa) / (2 * di);
    const double J_oi = (fi_p.P_o_Pa - fi_m.P_o_Pa) / (2 * di);
    const double J_io = (fo_p.P_i_Pa - fo_m.P_i_Pa) / (2 * dq);
    const double J_oo = (fo_p.P_o_Pa - fo_m.P_o_Pa) / (2 * dq);
    const double a = 1 - h * J_ii, b = -h * J_io, c = -h * J_oi, d = 1 - h * J_oo;
    const double det = a * d - b * c;
    const double r_i = start.P_i_Pa + h * f0.P_i_Pa - P_i;
    const double r_o = start.P_o_Pa + h * f0.P_o_Pa - P_o;
    const double dP_i = (d * r_i - b * r_o) / det, dP_o = (a * r_o - c * r_i) / det;
    P_i += dP_i;
    P_o += dP_o;
    // Converged when the update is below rounding of the pressures (1e-9 relative, 1 mPa).
    if (std::abs(dP_i) <= 1e-9 * std::abs(P_i) + 1e-3 &&
        std::abs(dP_o) <= 1e-9 * std::abs(P_o) + 1e-3)
      break;
  }
  s->P_i_Pa = P_i;
  s->P_o_Pa = P_o;
}

// Vapour cavitation: the oil cannot hold tension; below its vapour pressure it boils and the
// chamber holds at P_vap while a vapour cavity takes the missing volume (docs/hydraulics.md).
void ApplyVapourFloor(FluidState* s, const CylinderParams& p) {
  s->P_i_Pa = std::max(s->P_i_Pa, p.vapour_pressure_Pa);
  s->P_o_Pa = std::max(s->P_o_Pa, p.vapour_pressure_Pa);
}

// energy += h·power.
void AddEnergy(FluidEnergy* e, double h, const FluidPower& w) {
  e->source_J += h * w.source_W;
  e->source_abs_J += h * std::abs(w.source_W);
  e->valve_loss_J += h * w.valve_loss_W;
  e->leakage_loss_J += h * w.leakage_loss_W;
  e->relief_loss_J += h * w.relief_loss_W;
  e->makeup_loss_J += h * w.makeup_loss_W;
  e->compression_J += h * w.compression_W;
  e->piston_work_J += h * w.piston_W;
}

// The RK4 weights (1, 2, 2, 1)/6 applied to the stages' powers.
FluidPower Rk4Power(const FluidPower (&w)[4]) {
  const auto mix = [&](double FluidPower::*term) {
    return (w[0].*term + 2.0 * w[1].*term + 2.0 * w[2].*term + w[3].*term) / 6.0;
  };
  FluidPower r;
  for (double FluidPower::*term :
       {&FluidPower::source_W, &FluidPower::valve_loss_W, &FluidPower::leakage_loss_W,
        &FluidPower::relief_loss_W, &FluidPower::makeup_loss_W, &FluidPower::compression_W,
        &FluidPower::piston_W})
    r.*term = mix(term);
  return r;
}

}  // namespace

int AdvanceFluid(FluidState* s, double x_start, double v_p, double command, double dt_s,
                 const CylinderParams& p, PressureExtremes* extremes, FluidEnergy* energy) {
  // β_e at each substep's start by `pow`, at its RK4 stages from that anchor (AirRatioNear).
  ChamberAirRatios air = AirRatiosAt(*s, p);
  const int n = ChooseSubstepsImpl(x_start + 0.5 * dt_s * v_p, *s, command, dt_s, p, v_p, &air);
  const double h = dt_s / n;
  PressureExtremes range{std::min(s->P_i_Pa, s->P_o_Pa), std::max(s->P_i_Pa, s->P_o_Pa)};
  for (int k = 0; k < n; ++k) {
    const FluidState start = *s;
    const double x0 = x_start + v_p * h * k;
    const double xm = x0 + 0.5 * h * v_p, x1 = x0 + h * v_p;
    FluidPower w[4];
    FluidPower* const wp[4] = {energy ? &w[0] : nullptr, energy ? &w[1] : nullptr,
                               energy ? &w[2] : nullptr, energy ? &w[3] : nullptr};
    const Slopes skip = Slopes::kSkip;
    if (k > 0) air = AirRatiosAt(*s, p);
    const FluidState k1 =
        FluidDerivativeImpl(x0, v_p, *s, command, p, nullptr, false, skip, wp[0], &air);
    const FluidState k2 = FluidDerivativeImpl(xm, v_p, Axpy(*s, 0.5 * h, k1), command, p, nullptr,
                                              false, skip, wp[1], &air);
    const FluidState k3 = FluidDerivativeImpl(xm, v_p, Axpy(*s, 0.5 * h, k2), command, p, nullptr,
                                              false, skip, wp[2], &air);
    const FluidState k4 = FluidDerivativeImpl(x1, v_p, Axpy(*s, h, k3), command, p, nullptr, false,
                                              skip, wp[3], &air);
    s->P_i_Pa += h / 6.0 * (k1.P_i_Pa + 2.0 * k2.P_i_Pa + 2.0 * k3.P_i_Pa + k4.P_i_Pa);
    s->P_o_Pa += h / 6.0 * (k1.P_o_Pa + 2.0 * k2.P_o_Pa + 2.0 * k3.P_o_Pa + k4.P_o_Pa);
    s->x_v += h / 6.0 * (k1.x_v + 2.0 * k2.x_v + 2.0 * k3.x_v + k4.x_v);
    s->v_v_per_s +=
        h / 6.0 * (k1.v_v_per_s + 2.0 * k2.v_v_per_s + 2.0 * k3.v_v_per_s + k4.v_v_per_s);
    ApplySpoolLimit(s, p);
    if (PressureValvesOpen(start.P_i_Pa, p) || PressureValvesOpen(start.P_o_Pa, p) ||
        PressureValvesOpen(s->P_i_Pa, p) || PressureValvesOpen(s->P_o_Pa, p)) {
      ImplicitPressureStep(s, start, x1, v_p, command, h, p);
      if (energy) {
        // Backward Euler's own quadrature: the powers at the substep's end, P1 = P0 + h·f(P1).
        FluidPower end;
        FluidDerivativeImpl(x1, v_p, *s, command, p, nullptr, true, skip, &end);
        AddEnergy(energy, h, end);
      }
    } else if (energy) {
      AddEnergy(energy, h, Rk4Power(w));
    }
    ApplyVapourFloor(s, p);
    range.min_Pa = std::min({range.min_Pa, s->P_i_Pa, s->P_o_Pa});
    range.max_Pa = std::max({range.max_Pa, s->P_i_Pa, s->P_o_Pa});
  }
  if (p.spool == SpoolDynamics::kNone) s->x_v = EffectiveSpool(*s, command, p);
  if (extremes) *extremes = range;
  return n;
}

}  // namespace ahcsim::hydraulic

#include "plugins/hydraulic/valve.h"

#include <algorithm>
#include <cmath>

namespace ahcsim::hydraulic {

namespace {
// Below this |Δp| the exact sroot slope is evaluated at the floor, to keep it finite.
constexpr double kSlopeFloor_Pa = 1.0;
}  // namespace

double RegularisedSqrt(double dp_Pa, double laminar_dp_Pa) {
  if (laminar_dp_Pa <= 0.0) return std::copysign(std::sqrt(std::abs(dp_Pa)), dp_Pa);
  return dp_Pa / std::sqrt(std::sqrt(dp_Pa * dp_Pa + laminar_dp_Pa * laminar_dp_Pa));
}

double RegularisedSqrtSlope(double dp_Pa, double laminar_dp_Pa) {
  if (laminar_dp_Pa <= 0.0) return 0.5 / std::sqrt(std::max(std::abs(dp_Pa), kSlopeFloor_Pa));
  const double s = dp_Pa * dp_Pa + laminar_dp_Pa * laminar_dp_Pa;
  // s^1.25 = s·s^¼
  return (0.5 * dp_Pa * dp_Pa + laminar_dp_Pa * laminar_dp_Pa) / (s * std::sqrt(std::sqrt(s)));
}

namespace {

// The orifice pressure drops of the two metering edges for the spool's sign.
struct MeteringDrops {
  double dp_i_Pa, dp_o_Pa;
};

MeteringDrops Drops(double x_v, double P_i_Pa, double P_o_Pa, const ValveParams& p) {
  if (x_v >= 0.0) return {p.P_s_Pa - P_i_Pa, P_o_Pa - p.P_t_Pa};
  return {P_i_Pa - p.P_t_Pa, p.P_s_Pa - P_o_Pa};
}

}  // namespace

ValveFlows ComputeValveFlowRates(double x_v, double P_i_Pa, double P_o_Pa, const ValveParams& p) {
  ValveFlows f{};
  const double g = p.k_v * x_v;
  const MeteringDrops dp = Drops(x_v, P_i_Pa, P_o_Pa, p);
  f.Q_i_m3_per_s = g * RegularisedSqrt(dp.dp_i_Pa, p.laminar_dp_Pa);
  f.Q_o_m3_per_s = g * RegularisedSqrt(dp.dp_o_Pa, p.laminar_dp_Pa);
  f.Q_supply_m3_per_s = x_v >= 0.0 ? f.Q_i_m3_per_s : -f.Q_o_m3_per_s;
  return f;
}

ValveFlows ComputeValveFlows(double x_v, double P_i_Pa, double P_o_Pa, const ValveParams& p) {
  ValveFlows f = ComputeValveFlowRates(x_v, P_i_Pa, P_o_Pa, p);
  const double g = p.k_v * x_v;
  const MeteringDrops dp = Drops(x_v, P_i_Pa, P_o_Pa, p);
  // ∂Q_i/∂P_i and ∂Q_o/∂P_o: each drop moves against (x_v ≥ 0: P_i) or with its pressure.
  const double sign_i = x_v >= 0.0 ? -1.0 : 1.0;
  f.dQi_dPi = sign_i * g * RegularisedSqrtSlope(dp.dp_i_Pa, p.laminar_dp_Pa);
  f.dQo_dPo = -sign_i * g * RegularisedSqrtSlope(dp.dp_o_Pa, p.laminar_dp_Pa);
  return f;
}

}  // namespace ahcsim::hydraulic

#include "plugins/hydraulic/friction.h"

#include <cmath>

namespace ahcsim::hydraulic {

double StribeckForce_N(double v, const FrictionParams& p) {
  const double r = v / p.v_s_m_per_s;
  return (p.F_c_N + (p.F_s_N - p.F_c_N) * std::exp(-r * r)) * std::tanh(v / p.v_eps_m_per_s);
}

double FrictionForce_N(double v, const FrictionParams& p) {
  return p.b1_N_s_per_m * v + StribeckForce_N(v, p);
}

double FrictionSlope_N_s_per_m(double v, const FrictionParams& p) {
  const double r = v / p.v_s_m_per_s;
  const double level = p.F_c_N + (p.F_s_N - p.F_c_N) * std::exp(-r * r);
  const double dlevel = -2.0 * r / p.v_s_m_per_s * (p.F_s_N - p.F_c_N) * std::exp(-r * r);
  const double th = std::tanh(v / p.v_eps_m_per_s);
  const double slope = p.b1_N_s_per_m + dlevel * th + level * (1.0 - th * th) / p.v_eps_m_per_s;
  return slope > 0.0 ? slope : 0.0;
}

}  // namespace ahcsim::hydraulic

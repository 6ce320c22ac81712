// Critically centred 4/3 servo valve with turbulent orifices (study eq. 6, docs/hydraulics.md
// (M3)).
#pragma once

namespace ahcsim::hydraulic {

struct ValveParams {
  double P_s_Pa;         // supply pressure
  double P_t_Pa;         // tank pressure
  double k_v;            // flow gain at x_v = 1, m³/(s·√Pa)
  double laminar_dp_Pa;  // regularisation of sroot near Δp = 0; 0: exact sign(Δ)√|Δ|
};

struct ValveFlows {
  double Q_i_m3_per_s;       // into the piston chamber
  double Q_o_m3_per_s;       // out of the rod chamber (docs/benchmark.md §1 signs)
  double Q_supply_m3_per_s;  // drawn from the supply line
  double dQi_dPi;            // ∂Q_i/∂P_i, for the substep stiffness estimate
  double dQo_dPo;            // ∂Q_o/∂P_o
};

// sroot(Δ) = Δ / (Δ² + δ²)^¼: sign(Δ)·√|Δ| for |Δ| ≫ δ, linear (laminar) through Δ = 0.
// The quarter power is evaluated as √√(·), within 2 ulp of std::pow and a few times faster.
double RegularisedSqrt(double dp_Pa, double laminar_dp_Pa);
double RegularisedSqrtSlope(double dp_Pa, double laminar_dp_Pa);

// (x_v, P_i, P_o) => chamber flows and their slopes. x_v ≥ 0 connects supply→i and o→tank;
// x_v < 0 i→tank and supply→o.
ValveFlows ComputeValveFlows(double x_v, double P_i_Pa, double P_o_Pa, const ValveParams& p);
// The same flows without the slopes (dQi_dPi = dQo_dPo = 0), for the integrator's stages.
ValveFlows ComputeValveFlowRates(double x_v, double P_i_Pa, double P_o_Pa, const ValveParams& p);

}  // namespace ahcsim::hydraulic

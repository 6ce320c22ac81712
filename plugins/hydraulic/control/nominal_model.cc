#include "plugins/hydraulic/control/nominal_model.h"

#include <cmath>

namespace ahcsim {

const ParamTable<NominalModel>& NominalModelParams() {
  using C = NominalModel;
  static const ParamTable<C> table(
      "NominalModel",
      {
          Number("mass_kg", "kg", &C::mass_kg, Positive(1e8), "controller's payload mass"),
          Number("A_i_m2", "m^2", &C::A_i_m2, Positive(10), "controller's piston area"),
          Number("A_o_m2", "m^2", &C::A_o_m2, Positive(10), "controller's annulus area"),
          Number("stroke_m", "m", &C::stroke_m, Positive(100), "controller's stroke"),
          Number("V_i_dead_m3", "m^3", &C::V_i_dead_m3, Positive(100),
                 "controller's piston dead volume"),
          Number("V_o_dead_m3", "m^3", &C::V_o_dead_m3, Positive(100),
                 "controller's rod dead volume"),
          Number("beta_Pa", "Pa", &C::beta_Pa, Positive(1e11), "controller's bulk modulus"),
          Number("C_ip_m3_per_s_Pa", "m^3/(s*Pa)", &C::C_ip_m3_per_s_Pa, Closed(0, 1e-6),
                 "controller's leakage"),
          Number("P_s_Pa", "Pa", &C::P_s_Pa, Positive(1e9), "controller's supply pressure"),
          Number("P_t_Pa", "Pa", &C::P_t_Pa, Closed(0, 1e8), "controller's tank pressure"),
          Number("k_v", "m^3/(s*Pa^0.5)", &C::k_v, Positive(1), "controller's valve flow gain"),
      });
  return table;
}

void CheckNominalModel(const NominalModel& n, const ValueChecker& check) {
  check.Positive("nominal.mass_kg", n.mass_kg);
  check.Positive("nominal.A_i_m2", n.A_i_m2);
  check.Positive("nominal.A_o_m2", n.A_o_m2);
  check.Require(n.A_o_m2 < n.A_i_m2, "nominal.A_o_m2",
                "must be < nominal.A_i_m2 = " + ShortNumber(n.A_i_m2), n.A_o_m2);
  check.Positive("nominal.stroke_m", n.stroke_m);
  check.Positive("nominal.V_i_dead_m3", n.V_i_dead_m3);
  check.Positive("nominal.V_o_dead_m3", n.V_o_dead_m3);
  check.Positive("nominal.beta_Pa", n.beta_Pa);
  check.NonNegative("nominal.C_ip_m3_per_s_Pa", n.C_ip_m3_per_s_Pa);
  check.NonNegative("nominal.P_t_Pa", n.P_t_Pa);
  check.Require(std::isfinite(n.P_s_Pa) && n.P_s_Pa > n.P_t_Pa, "nominal.P_s_Pa",
                "must be finite and > nominal.P_t_Pa = " + ShortNumber(n.P_t_Pa), n.P_s_Pa);
  check.Positive("nominal.k_v", n.k_v);
}

}  // namespace ahcsim

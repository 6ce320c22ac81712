// The controller's own model of the plant (controller.nominal.* in a scenario). It is separate
// from the plant's true parameters and may be wrong on purpose.
#pragma once

#include "config/param_table.h"
#include "io/config_checks.h"

namespace ahcsim {

struct NominalModel {
  double mass_kg = 50000.0;
  double A_i_m2 = 1.113e-2;           // piston-side area
  double A_o_m2 = 5.6e-3;             // rod-side annulus area
  double stroke_m = 7.0;              // full stroke; x_p is measured from mid-stroke
  double V_i_dead_m3 = 1.15e-2;       // piston-side dead volume
  double V_o_dead_m3 = 0.57e-3;       // rod-side dead volume
  double beta_Pa = 1.4e9;             // effective bulk modulus
  double C_ip_m3_per_s_Pa = 2.5e-12;  // internal leakage coefficient
  double P_s_Pa = 21e6;               // supply pressure
  double P_t_Pa = 0.0;                // tank pressure
  double k_v = 7.3e-6;                // valve flow gain, m³/(s·√Pa) at x_v = 1
};

// controller.nominal.* (docs/parameters.md).
const ParamTable<NominalModel>& NominalModelParams();

// The checks every model-based controller makes of its nominal model (fields "nominal.*").
void CheckNominalModel(const NominalModel& n, const ValueChecker& check);

}  // namespace ahcsim

// The benchmark cylinder's geometry and oil (docs/benchmark.md §3) for the plugin's unit tests;
// each test adds the valve, spool, leakage and relief settings it exercises.
#pragma once

#include "plugins/hydraulic/cylinder_model.h"

namespace ahcsim::hydraulic {

inline CylinderParams BenchmarkGeometry() {
  CylinderParams p{};
  p.A_i_m2 = 1.113e-2;
  p.A_o_m2 = 5.6e-3;
  p.stroke_m = 7.0;
  p.V_i_dead_m3 = 1.15e-2;
  p.V_o_dead_m3 = 0.57e-3;
  p.beta_Pa = 1.4e9;
  p.max_substeps = 200;
  p.substep_stiffness_target = 0.5;
  return p;
}

}  // namespace ahcsim::hydraulic

// Substep choice on a non-finite state (found by fuzz/plugin_config_fuzz.cc): NaN must not reach
// the int conversion; one substep, and the run's divergence check reports the NaN.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "plugins/hydraulic/cylinder_model.h"
#include "tests/plugins/hydraulic/benchmark_params.h"

namespace ahcsim::hydraulic {
namespace {

CylinderParams Params() {
  CylinderParams p = BenchmarkGeometry();
  p.valve = {21e6, 0.0, 7.3e-6, 1e4};
  p.valve_enabled = true;
  p.spool = SpoolDynamics::kNone;
  p.spool_limit = 1.0;
  return p;
}

TEST(Substeps, NanCommandGivesOneSubstepAndANanState) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const CylinderParams p = Params();
  FluidState s{5e6, 5e6, 0.0, 0.0};
  EXPECT_EQ(ChooseSubsteps(0.0, s, nan, 1e-3, p), 1);
  EXPECT_EQ(AdvanceFluid(&s, 0.0, 0.0, nan, 1e-3, p), 1);
  EXPECT_TRUE(std::isnan(s.P_i_Pa));  // left for the divergence check, not hidden
}

}  // namespace
}  // namespace ahcsim::hydraulic

// One instant of a vertical motion: position, velocity, acceleration.
#pragma once

namespace ahcsim {

struct HeaveSample {
  double x_m = 0.0;
  double v_m_per_s = 0.0;
  double a_m_per_s2 = 0.0;
};

}  // namespace ahcsim

#pragma once

namespace ahcsim {

// What one step's coupling did, for records and events.
struct CouplingReport {
  double tension_top_N = 0, tension_bottom_N = 0, max_tension_N = 0;
  double unstretched_length_m = 0;
  double submerged_fraction = 0;
  bool slack = false, snap = false;
};

}  // namespace ahcsim

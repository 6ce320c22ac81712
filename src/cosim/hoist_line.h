// Elastic, tension-only hoist line between the compensator rod end A (boom tip) and the payload
// attachment B, integrated in its own module and coupled to MuJoCo only at its end points, as
// MoorDyn is coupled to its hosts. Segment law, discretisation, substeps and the state layout:
// docs/line.md. State in a caller-owned span (e.g. mjData::userdata), state_size() doubles.
#pragma once

#include <span>

namespace ahcsim {

struct HoistLineConfig {
  int segments = 0;                        // N: 0 massless, 1..kMaxSegments lumped mass
  double axial_stiffness_N = 3.0e8;        // EA: ~76 mm 6×36 IWRC wire (A ≈ 2.9e-3 m²)
  double axial_damping_N_s = 1.5e6;        // c: N per unit strain rate = EA × 5 ms
  double mass_per_length_kg_per_m = 23.0;  // ρ_l in air (~76 mm wire rope)
  double unstretched_length_m = 100.0;     // L at Reset
  double min_length_m = 10.0;              // winch bounds on L
  double max_length_m = 500.0;
  double gravity_m_per_s2 = 9.81;  // along −z
  double snap_tension_N = 9.81e5;  // snap event: 2 × the 50 t payload's static load
  double substep_safety = 0.7;     // fraction of the explicit stability limit, (0, 1]
  int max_substeps = 20000;        // per macro step; checked at min_length_m
  double max_macro_step_s = 1e-3;  // largest dt passed to Advance (substep check)
  bool hydrodynamics = true;       // rope buoyancy, drag, added mass below the surface
  double water_surface_z_m = 0.0;  // still-water level (the line sees no waves)
  double water_density_kg_per_m3 = 1025.0;
  double diameter_m = 0.076;                   // hydrodynamic diameter of the rope
  double normal_drag_coefficient = 1.2;        // on d·l
  double tangential_drag_coefficient = 0.008;  // on π·d·l
  double normal_added_mass_coefficient = 1.0;  // on ρ·π d²/4·l
};

struct LineEnds {
  double a_pos_m[3];  // A: rod end at the boom tip, world frame, at the start of the step
  double a_vel_m_per_s[3];
  double b_pos_m[3];  // B: payload attachment
  double b_vel_m_per_s[3];
  double payout_speed_m_per_s = 0.0;  // winch: > 0 pays out (L grows), bounded to [L_min, L_max]
};

struct LineStepResult {
  double force_on_a_N[3];       // line on A at the end of the step (pulls A along the line)
  double force_on_b_N[3];       // line on B at the end of the step (pulls B along the line)
  double mean_force_on_a_N[3];  // impulse on A over the step / dt
  double mean_force_on_b_N[3];  // impulse on B over the step / dt
  double tension_top_N;         // tension of the segment at A, end of step (≥ 0)
  double tension_bottom_N;      // tension of the segment at B, end of step (≥ 0)
  double max_tension_N;         // largest segment tension over the step's substeps
  double unstretched_length_m;  // L at the end of the step
  int substeps;
  bool slack;       // some segment (or the chord) was slack at some substep or at the end
  bool snap;        // max_tension_N ≥ snap_tension_N
  bool non_finite;  // a non-finite input or state: stop the run
};

class HoistLine {
 public:
  static constexpr int kMaxSegments = 100;

  // Validates the configuration; throws std::invalid_argument naming the offending field.
  explicit HoistLine(const HoistLineConfig& config);

  const HoistLineConfig& config() const { return config_; }
  int node_count() const { return config_.segments > 0 ? config_.segments - 1 : 0; }
  int state_size() const { return 6 * node_count() + 1; }

  // (A, B) => state: L = unstretched_length_m, nodes evenly spaced on the chord, at rest.
  // Throws std::invalid_argument if state.size() != state_size().
  void Reset(const double a_m[3], const double b_m[3], std::span<double> state) const;

  // (ends at t, dt, state at t) => state at t + dt, end forces, tensions and events.
  // Throws std::invalid_argument if state.size() != state_size() or dt_s is not in
  // (0, max_macro_step_s]; never allocates.
  LineStepResult Advance(const LineEnds& ends, double dt_s, std::span<double> state) const;

  // (L, dt) => substeps per macro step by the bound h ≤ safety·2/ω_max (1 for N ≤ 1).
  int SubstepsFor(double unstretched_length_m, double dt_s) const;

  // (end mass) => ω_c = √(EA/(l_min·m)), l_min = min_length_m/max(N, 1): the frequency of a body
  // of that mass on the end segment. The explicit macro-step coupling needs ω_c·dt < 2; keep
  // ω_c·dt ≤ 1 (the 50 t payload on the defaults: 0.11 at N = 20, L = 10 m).
  double EndCouplingOmega_rad_per_s(double end_mass_kg) const;

  static double unstretched_length_m(std::span<const double> state) { return state.back(); }

 private:
  HoistLineConfig config_;
};

}  // namespace ahcsim

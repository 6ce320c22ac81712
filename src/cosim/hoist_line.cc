#include "cosim/hoist_line.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "io/config_checks.h"

namespace ahcsim {
namespace {

constexpr double kPi = std::numbers::pi;

constexpr FieldChecker kCheck{"HoistLineConfig"};

double Dot(const double* a, const double* b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

bool AllFinite(const double* x, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(x[i])) return false;
  }
  return true;
}

struct SegmentState {
  double tension_N = 0.0;
  double unit[3] = {0.0, 0.0, 0.0};  // from the upper end (towards A) to the lower end
  bool slack = true;
};

// (end positions and velocities, l, l̇, EA, c) => T = ε > 0 ? max(0, EA ε + c ε̇) : 0 and the
// unit vector p0 → p1; ε̇ is the material strain rate (ℓ̇ − (1 + ε) l̇)/l.
SegmentState Segment(const double* p0, const double* v0, const double* p1, const double* v1,
                     double l_m, double l_dot_m_per_s, double ea_N, double c_N_s) {
  SegmentState s;
  const double d[3] = {p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]};
  const double length_m = std::sqrt(Dot(d, d));
  if (!(length_m > 1e-12 * l_m)) return s;
  for (int k = 0; k < 3; ++k) s.unit[k] = d[k] / length_m;
  const double strain = (length_m - l_m) / l_m;
  if (strain <= 0.0) return s;
  const double dv[3] = {v1[0] - v0[0], v1[1] - v0[1], v1[2] - v0[2]};
  const double strain_rate = (Dot(s.unit, dv) - (1.0 + strain) * l_dot_m_per_s) / l_m;
  const double tension_N = ea_N * strain + c_N_s * strain_rate;
  if (tension_N <= 0.0) return s;
  s.tension_N = tension_N;
  s.slack = false;
  return s;
}

// Winch: L(τ) = clamp(L0 + u·τ, L_min, L_max), and L̇ = u while L can still move that way.
struct Winch {
  double length0_m, speed_m_per_s, min_m, max_m;
  double Length(double tau_s) const {
    return std::clamp(length0_m + speed_m_per_s * tau_s, min_m, max_m);
  }
  double Rate(double tau_s) const {
    const double length_m = Length(tau_s);
    if (speed_m_per_s > 0.0 && length_m < max_m) return speed_m_per_s;
    if (speed_m_per_s < 0.0 && length_m > min_m) return speed_m_per_s;
    return 0.0;
  }
};

void EndPoint(const double* p, const double* v, double tau_s, double* out) {
  for (int k = 0; k < 3; ++k) out[k] = p[k] + v[k] * tau_s;
}

// (config, L, dt) => ceil(dt / h_max), h_max = safety · 2/ω_max: the semi-implicit Euler limit
// h·ω < 2 of the chain's highest axial mode ω_max = (2/l)√(EA/ρ_l), l = L/N. The damper is
// implicit, so it does not restrict h. Only meaningful for N ≥ 2.
double RequiredSubsteps(const HoistLineConfig& c, double length_m, double dt_s) {
  const double l = length_m / c.segments;
  const double omega_max = 2.0 / l * std::sqrt(c.axial_stiffness_N / c.mass_per_length_kg_per_m);
  const double h_max = c.substep_safety * 2.0 / omega_max;
  return std::max(1.0, std::ceil(dt_s / h_max));
}

// Stack scratch for one lumped-mass substep (kMaxSegments segments, kMaxSegments − 1 nodes).
struct LumpedScratch {
  std::array<double, 3 * HoistLine::kMaxSegments> unit;     // segment j: p_j → p_{j+1}
  std::array<double, HoistLine::kMaxSegments> tension_N;    // explicit part of T_j
  std::array<double, HoistLine::kMaxSegments> beta_kg;      // h·c/l if active, else 0
  std::array<bool, HoistLine::kMaxSegments> active;         // taut and not pushing
  std::array<double, 3 * HoistLine::kMaxSegments> load_N;   // gravity, buoyancy, drag per node
  std::array<double, 9 * HoistLine::kMaxSegments> mass_kg;  // node mass matrices (3×3)
  std::array<double, 9 * HoistLine::kMaxSegments> d_inv;    // block-Thomas reduced diagonals⁻¹
  std::array<double, 3 * HoistLine::kMaxSegments> rhs;
  std::array<double, 3 * HoistLine::kMaxSegments> v_new;
};

struct LumpedSubstepInput {
  const HoistLineConfig& c;
  int n_seg;
  double h_s, l_m, l_dot_m_per_s;
  const double *pa, *pb, *va, *vb;  // end points at the substep start, end velocities
};

struct SubstepEnds {
  double force_on_a_N[3];
  double force_on_b_N[3];
  double max_tension_N;
  bool slack;
};

// (3×3 matrix m) => its inverse (adjugate / determinant).
void Inverse3(const double* m, double* out) {
  const double c00 = m[4] * m[8] - m[5] * m[7];
  const double c01 = m[5] * m[6] - m[3] * m[8];
  const double c02 = m[3] * m[7] - m[4] * m[6];
  const double inv_det = 1.0 / (m[0] * c00 + m[1] * c01 + m[2] * c02);
  out[0] = c00 * inv_det;
  out[1] = (m[2] * m[7] - m[1] * m[8]) * inv_det;
  out[2] = (m[1] * m[5] - m[2] * m[4]) * inv_det;
  out[3] = c01 * inv_det;
  out[4] = (m[0] * m[8] - m[2] * m[6]) * inv_det;
  out[5] = (m[2] * m[3] - m[0] * m[5]) * inv_det;
  out[6] = c02 * inv_det;
  out[7] = (m[1] * m[6] - m[0] * m[7]) * inv_det;
  out[8] = (m[0] * m[4] - m[1] * m[3]) * inv_det;
}

// (3×3 matrix m, x) => y = m x.
void MatVec3(const double* m, const double* x, double* y) {
  for (int r = 0; r < 3; ++r) y[r] = m[3 * r] * x[0] + m[3 * r + 1] * x[1] + m[3 * r + 2] * x[2];
}

// Point p of the line at the substep start: 0 is A, 1..N−1 the nodes x, N is B.
const double* LinePoint(const LumpedSubstepInput& in, const double* x, int p) {
  return p == 0 ? in.pa : (p == in.n_seg ? in.pb : x + 3 * (p - 1));
}

// Segments j = 0..N−1 at the substep start: unit vector, whether taut, and the explicit part of
// the tension (spring and the winch part of the damper).
void SegmentTensions(const LumpedSubstepInput& in, const double* x, LumpedScratch& s) {
  const HoistLineConfig& c = in.c;
  const int n_seg = in.n_seg;
  const double l = in.l_m;
  const double ea = c.axial_stiffness_N;
  const auto pos = [&](int p) { return LinePoint(in, x, p); };
  for (int j = 0; j < n_seg; ++j) {
    const double* p0 = pos(j);
    const double* p1 = pos(j + 1);
    double* t = s.unit.data() + 3 * j;
    for (int k = 0; k < 3; ++k) t[k] = p1[k] - p0[k];
    const double length_m = std::sqrt(Dot(t, t));
    const double strain = (length_m - l) / l;
    s.active[j] = length_m > 1e-12 * l && strain > 0.0;
    if (length_m > 1e-12 * l) {
      for (int k = 0; k < 3; ++k) t[k] /= length_m;
    } else {
      t[0] = t[1] = t[2] = 0.0;
    }
    s.tension_N[j] = ea * strain - c.axial_damping_N_s * (1.0 + strain) * in.l_dot_m_per_s / l;
  }
}

// Node loads (gravity, buoyancy, still-water Morison drag) and mass matrices
// M = m I + m_a (I − τ τᵀ) (normal added mass when wet).
void NodeLoadsAndMasses(const LumpedSubstepInput& in, const double* x, const double* v,
                        LumpedScratch& s) {
  const HoistLineConfig& c = in.c;
  const int n_seg = in.n_seg, n = n_seg - 1;
  const double l = in.l_m;
  const double g = c.gravity_m_per_s2, rho = c.water_density_kg_per_m3;
  const double rope_area_m2 = 0.25 * kPi * c.diameter_m * c.diameter_m;
  const auto pos = [&](int p) { return LinePoint(in, x, p); };
  const double node_mass_kg = c.mass_per_length_kg_per_m * l;
  for (int q = 0; q < n; ++q) {
    double* f = s.load_N.data() + 3 * q;
    double* m = s.mass_kg.data() + 9 * q;
    const double* vq = v + 3 * q;
    f[0] = f[1] = 0.0;
    f[2] = -node_mass_kg * g;
    for (int k = 0; k < 9; ++k) m[k] = k % 4 == 0 ? node_mass_kg : 0.0;
    if (!(c.hydrodynamics && x[3 * q + 2] < c.water_surface_z_m)) continue;
    const double* up = pos(q);
    const double* down = pos(q + 2);
    double tau[3] = {down[0] - up[0], down[1] - up[1], down[2] - up[2]};
    const double tau_norm = std::sqrt(Dot(tau, tau));
    if (tau_norm > 0.0) {
      for (double& tk : tau) tk /= tau_norm;
    }
    // Still-water Morison on the node's share l of rope: relative velocity = v_node.
    const double v_t = Dot(vq, tau);
    double v_n[3];
    for (int k = 0; k < 3; ++k) v_n[k] = vq[k] - v_t * tau[k];
    const double drag_n =
        0.5 * rho * c.normal_drag_coefficient * c.diameter_m * l * std::sqrt(Dot(v_n, v_n));
    const double drag_t =
        0.5 * rho * c.tangential_drag_coefficient * kPi * c.diameter_m * l * std::abs(v_t);
    f[2] += rho * g * rope_area_m2 * l;
    for (int k = 0; k < 3; ++k) f[k] -= drag_n * v_n[k] + drag_t * v_t * tau[k];
    const double added_mass_kg = c.normal_added_mass_coefficient * rho * rope_area_m2 * l;
    for (int r = 0; r < 3; ++r) {
      for (int k = 0; k < 3; ++k) {
        m[3 * r + k] += added_mass_kg * ((r == k ? 1.0 : 0.0) - tau[r] * tau[k]);
      }
    }
  }
}

// The implicit velocity update over the active segments: the block-tridiagonal system solved
// by block Thomas (forward sweep, back substitution) into s.v_new.
void SolveNodeVelocities(const LumpedSubstepInput& in, const double* v, LumpedScratch& s) {
  const int n_seg = in.n_seg, n = n_seg - 1;
  const double h = in.h_s;
  const double b = in.c.axial_damping_N_s / in.l_m;
  for (int j = 0; j < n_seg; ++j) s.beta_kg[j] = s.active[j] ? h * b : 0.0;
  // Forward sweep over the nodes p = 1..N−1 (q = p − 1).
  for (int q = 0; q < n; ++q) {
    const int p = q + 1;
    const double* ta = s.unit.data() + 3 * (p - 1);  // segment above the node
    const double* tb = s.unit.data() + 3 * p;        // segment below the node
    const double beta_a = s.beta_kg[p - 1], beta_b = s.beta_kg[p];
    const double t_above = s.active[p - 1] ? s.tension_N[p - 1] : 0.0;
    const double t_below = s.active[p] ? s.tension_N[p] : 0.0;
    double* r = s.rhs.data() + 3 * q;
    MatVec3(s.mass_kg.data() + 9 * q, v + 3 * q, r);
    for (int k = 0; k < 3; ++k) {
      r[k] += h * (s.load_N[3 * q + k] - t_above * ta[k] + t_below * tb[k]);
    }
    double d[9];
    for (int i = 0; i < 3; ++i) {
      for (int k = 0; k < 3; ++k) {
        d[3 * i + k] =
            s.mass_kg[9 * q + 3 * i + k] + beta_a * ta[i] * ta[k] + beta_b * tb[i] * tb[k];
      }
    }
    if (p == 1) {
      const double ta_va = Dot(ta, in.va);  // A's velocity is known
      for (int k = 0; k < 3; ++k) r[k] += beta_a * ta[k] * ta_va;
    } else if (beta_a > 0.0) {
      // Eliminate node p − 1 through the coupling −β t tᵀ.
      const double* d_prev = s.d_inv.data() + 9 * (q - 1);
      double w[3], y[3];
      MatVec3(d_prev, ta, w);
      MatVec3(d_prev, s.rhs.data() + 3 * (q - 1), y);
      const double ta_w = Dot(ta, w), ta_y = Dot(ta, y);
      for (int i = 0; i < 3; ++i) {
        r[i] += beta_a * ta[i] * ta_y;
        for (int k = 0; k < 3; ++k) d[3 * i + k] -= beta_a * beta_a * ta_w * ta[i] * ta[k];
      }
    }
    if (p == n_seg - 1) {
      const double tb_vb = Dot(tb, in.vb);  // B's velocity is known
      for (int k = 0; k < 3; ++k) r[k] += beta_b * tb[k] * tb_vb;
    }
    Inverse3(d, s.d_inv.data() + 9 * q);
  }
  // Back substitution.
  for (int q = n - 1; q >= 0; --q) {
    double r[3] = {s.rhs[3 * q], s.rhs[3 * q + 1], s.rhs[3 * q + 2]};
    if (q < n - 1) {
      const double* tb = s.unit.data() + 3 * (q + 1);
      const double tb_v = Dot(tb, s.v_new.data() + 3 * (q + 1));
      for (int k = 0; k < 3; ++k) r[k] += s.beta_kg[q + 1] * tb[k] * tb_v;
    }
    MatVec3(s.d_inv.data() + 9 * q, r, s.v_new.data() + 3 * q);
  }
}

// Segment j's total tension at the solved velocities v⁺: the explicit part plus the implicit
// damper (c/l) t_jᵀ(v_{j+1}⁺ − v_j⁺), the ends' velocities known.
double TotalTension_N(const LumpedSubstepInput& in, const LumpedScratch& s, int j) {
  const double b = in.c.axial_damping_N_s / in.l_m;
  const double* v0 = j == 0 ? in.va : s.v_new.data() + 3 * (j - 1);
  const double* v1 = j == in.n_seg - 1 ? in.vb : s.v_new.data() + 3 * j;
  const double* t = s.unit.data() + 3 * j;
  const double dv[3] = {v1[0] - v0[0], v1[1] - v0[1], v1[2] - v0[2]};
  return s.tension_N[j] + b * Dot(t, dv);
}

// Total tensions at v⁺: switches segments that would push slack; returns whether any did.
bool SwitchPushingSegmentsSlack(const LumpedSubstepInput& in, LumpedScratch& s) {
  bool changed = false;
  for (int j = 0; j < in.n_seg; ++j) {
    if (!s.active[j]) continue;
    if (TotalTension_N(in, s, j) < 0.0) {
      s.active[j] = false;
      changed = true;
    }
  }
  return changed;
}

// The end forces and largest tension of the solved substep; slack when any segment is.
SubstepEnds SubstepEndForces(const LumpedSubstepInput& in, const LumpedScratch& s) {
  const int n_seg = in.n_seg;
  SubstepEnds out{};
  for (int j = 0; j < n_seg; ++j) {
    if (!s.active[j]) {
      out.slack = true;
      continue;
    }
    const double* t = s.unit.data() + 3 * j;
    const double tension_N = std::max(0.0, TotalTension_N(in, s, j));
    out.max_tension_N = std::max(out.max_tension_N, tension_N);
    for (int k = 0; k < 3; ++k) {
      if (j == 0) out.force_on_a_N[k] = tension_N * t[k];
      if (j == n_seg - 1) out.force_on_b_N[k] = -tension_N * t[k];
    }
  }
  return out;
}

// (nodes x, v at the substep start; ends; l, l̇) => x, v after one substep, end forces.
// Semi-implicit Euler with the axial damper implicit:
//   M_p (v_p⁺ − v_p) = h [F_p − T_{p−1} t_{p−1} + T_p t_p],   x_p⁺ = x_p + h v_p⁺,
//   T_j = EA ε_j − c (1 + ε_j) l̇/l + (c/l) t_jᵀ(v_{j+1}⁺ − v_j⁺)   (segments taut at the start).
// The damper makes a block-tridiagonal SPD system with rank-one couplings −h(c/l) t tᵀ, solved
// by block Thomas in O(N). A segment whose total T⁺ would be negative is switched slack (T = 0)
// and the system re-solved, so no segment ever pushes; the active set only shrinks, so this ends
// after at most N solves (usually one).
SubstepEnds LumpedSubstep(const LumpedSubstepInput& in, double* x, double* v, LumpedScratch& s) {
  const int n = in.n_seg - 1;
  SegmentTensions(in, x, s);
  NodeLoadsAndMasses(in, x, v, s);
  for (int solve = 0; solve <= in.n_seg; ++solve) {
    SolveNodeVelocities(in, v, s);
    if (!SwitchPushingSegmentsSlack(in, s)) break;
  }
  const SubstepEnds out = SubstepEndForces(in, s);
  for (int i = 0; i < 3 * n; ++i) {
    v[i] = s.v_new[i];
    x[i] += in.h_s * v[i];
  }
  return out;
}

// What a macro step's substeps hand the end-of-step forces: the ends' impulses (N·s), the
// largest segment tension, whether any segment went slack.
struct StepTotals {
  double impulse_a[3] = {0.0, 0.0, 0.0}, impulse_b[3] = {0.0, 0.0, 0.0};
  double max_tension_N = 0.0;
  bool slack = false;
};

// Massless chord (N = 0) or one segment (N = 1): mean force by the midpoint rule.
StepTotals ChordStep(const HoistLineConfig& c, const LineEnds& ends, const Winch& winch,
                     double dt_s) {
  const double l_scale = c.segments == 0 ? 1.0 : 1.0 / c.segments;
  double pa[3], pb[3];
  EndPoint(ends.a_pos_m, ends.a_vel_m_per_s, 0.5 * dt_s, pa);
  EndPoint(ends.b_pos_m, ends.b_vel_m_per_s, 0.5 * dt_s, pb);
  const SegmentState mid =
      Segment(pa, ends.a_vel_m_per_s, pb, ends.b_vel_m_per_s, winch.Length(0.5 * dt_s) * l_scale,
              winch.Rate(0.5 * dt_s) * l_scale, c.axial_stiffness_N, c.axial_damping_N_s);
  StepTotals t;
  t.slack = mid.slack;
  t.max_tension_N = mid.tension_N;
  for (int k = 0; k < 3; ++k) {
    t.impulse_a[k] = mid.tension_N * mid.unit[k] * dt_s;
    t.impulse_b[k] = -mid.tension_N * mid.unit[k] * dt_s;
  }
  return t;
}

// N ≥ 2 segments: `substeps` equal substeps of the lumped nodes (x, v updated in place).
StepTotals LumpedStep(const HoistLineConfig& c, const LineEnds& ends, const Winch& winch,
                      double dt_s, int substeps, double* x, double* v) {
  const int n_seg = c.segments;
  const double h = dt_s / substeps;
  LumpedScratch scratch;  // stack only: no allocation in the step
  StepTotals t;
  for (int step = 0; step < substeps; ++step) {
    const double tau = step * h;
    double pa[3], pb[3];
    EndPoint(ends.a_pos_m, ends.a_vel_m_per_s, tau, pa);
    EndPoint(ends.b_pos_m, ends.b_vel_m_per_s, tau, pb);
    const LumpedSubstepInput in{c,
                                n_seg,
                                h,
                                winch.Length(tau) / n_seg,
                                winch.Rate(tau) / n_seg,
                                pa,
                                pb,
                                ends.a_vel_m_per_s,
                                ends.b_vel_m_per_s};
    const SubstepEnds out = LumpedSubstep(in, x, v, scratch);
    t.slack = t.slack || out.slack;
    t.max_tension_N = std::max(t.max_tension_N, out.max_tension_N);
    for (int k = 0; k < 3; ++k) {
      t.impulse_a[k] += out.force_on_a_N[k] * h;
      t.impulse_b[k] += out.force_on_b_N[k] * h;
    }
  }
  return t;
}

// End-of-step forces on A and B from the end segments at t + dt (n nodes x, v), the mean forces
// from the step's impulses, and the end half-segments' weight => *r; the end segments' tension
// and slack join *totals.
void EndOfStepForces(const HoistLineConfig& c, const LineEnds& ends, const Winch& winch,
                     double dt_s, int n, const double* x, const double* v, StepTotals* totals,
                     LineStepResult* r) {
  const int n_seg = c.segments;
  const double ea = c.axial_stiffness_N, damping = c.axial_damping_N_s;
  const double l_scale = n_seg == 0 ? 1.0 : 1.0 / n_seg;
  const double l = winch.Length(dt_s) * l_scale;
  const double l_dot = winch.Rate(dt_s) * l_scale;
  double pa[3], pb[3];
  EndPoint(ends.a_pos_m, ends.a_vel_m_per_s, dt_s, pa);
  EndPoint(ends.b_pos_m, ends.b_vel_m_per_s, dt_s, pb);
  const double* below_a = n > 0 ? x : pb;
  const double* below_a_vel = n > 0 ? v : ends.b_vel_m_per_s;
  const double* above_b = n > 0 ? x + 3 * (n - 1) : pa;
  const double* above_b_vel = n > 0 ? v + 3 * (n - 1) : ends.a_vel_m_per_s;
  const SegmentState top =
      Segment(pa, ends.a_vel_m_per_s, below_a, below_a_vel, l, l_dot, ea, damping);
  const SegmentState bottom =
      Segment(above_b, above_b_vel, pb, ends.b_vel_m_per_s, l, l_dot, ea, damping);
  totals->slack = totals->slack || top.slack || bottom.slack;
  totals->max_tension_N = std::max({totals->max_tension_N, top.tension_N, bottom.tension_N});
  r->tension_top_N = top.tension_N;
  r->tension_bottom_N = bottom.tension_N;
  // The end half-segments' (submerged) weight hangs on A and B (N ≥ 1).
  const auto wet = [&](double z_m) { return c.hydrodynamics && z_m < c.water_surface_z_m; };
  double half_weight_a_N = 0.0, half_weight_b_N = 0.0;
  if (n_seg > 0) {
    const double half_m = 0.5 * l;
    const double rope_area_m2 = 0.25 * kPi * c.diameter_m * c.diameter_m;
    const double buoyancy_per_m = c.water_density_kg_per_m3 * rope_area_m2;
    const double g = c.gravity_m_per_s2;
    half_weight_a_N =
        (c.mass_per_length_kg_per_m - (wet(pa[2]) ? buoyancy_per_m : 0.0)) * g * half_m;
    half_weight_b_N =
        (c.mass_per_length_kg_per_m - (wet(pb[2]) ? buoyancy_per_m : 0.0)) * g * half_m;
  }
  for (int k = 0; k < 3; ++k) {
    r->force_on_a_N[k] = top.tension_N * top.unit[k];
    r->force_on_b_N[k] = -bottom.tension_N * bottom.unit[k];
    r->mean_force_on_a_N[k] = totals->impulse_a[k] / dt_s;
    r->mean_force_on_b_N[k] = totals->impulse_b[k] / dt_s;
  }
  r->force_on_a_N[2] -= half_weight_a_N;
  r->force_on_b_N[2] -= half_weight_b_N;
  r->mean_force_on_a_N[2] -= half_weight_a_N;
  r->mean_force_on_b_N[2] -= half_weight_b_N;
}

}  // namespace

HoistLine::HoistLine(const HoistLineConfig& config) : config_(config) {
  const HoistLineConfig& c = config_;
  kCheck.Require(c.segments >= 0 && c.segments <= kMaxSegments, "segments",
                 "must be in [0, " + std::to_string(kMaxSegments) + "] (got " +
                     std::to_string(c.segments) + ")");
  kCheck.Positive(c.axial_stiffness_N, "axial_stiffness_N");
  kCheck.NonNegative(c.axial_damping_N_s, "axial_damping_N_s");
  kCheck.Positive(c.mass_per_length_kg_per_m, "mass_per_length_kg_per_m");
  kCheck.Positive(c.min_length_m, "min_length_m");
  kCheck.Positive(c.max_length_m, "max_length_m");
  kCheck.Require(c.max_length_m >= c.min_length_m, "max_length_m", "must be >= min_length_m");
  kCheck.Require(std::isfinite(c.unstretched_length_m) &&
                     c.unstretched_length_m >= c.min_length_m &&
                     c.unstretched_length_m <= c.max_length_m,
                 "unstretched_length_m",
                 "must lie in [min_length_m, max_length_m] = [" + std::to_string(c.min_length_m) +
                     ", " + std::to_string(c.max_length_m) + "] (got " +
                     std::to_string(c.unstretched_length_m) + ")");
  kCheck.NonNegative(c.gravity_m_per_s2, "gravity_m_per_s2");
  kCheck.Positive(c.snap_tension_N, "snap_tension_N");
  kCheck.Require(
      std::isfinite(c.substep_safety) && c.substep_safety > 0.0 && c.substep_safety <= 1.0,
      "substep_safety", "must be in (0, 1]");
  kCheck.Require(c.max_substeps >= 1, "max_substeps", "must be >= 1");
  kCheck.Positive(c.max_macro_step_s, "max_macro_step_s");
  kCheck.Require(std::isfinite(c.water_surface_z_m), "water_surface_z_m", "must be finite");
  kCheck.Positive(c.water_density_kg_per_m3, "water_density_kg_per_m3");
  kCheck.Positive(c.diameter_m, "diameter_m");
  kCheck.NonNegative(c.normal_drag_coefficient, "normal_drag_coefficient");
  kCheck.NonNegative(c.tangential_drag_coefficient, "tangential_drag_coefficient");
  kCheck.NonNegative(c.normal_added_mass_coefficient, "normal_added_mass_coefficient");
  // The shortest segments (L = L_min) need the most substeps; refuse at load, not in a step.
  const double n_required =
      node_count() == 0 ? 1.0 : RequiredSubsteps(c, c.min_length_m, c.max_macro_step_s);
  kCheck.Require(
      n_required <= c.max_substeps, "max_substeps",
      "the stability limit needs " + std::to_string(n_required) +
          " substeps per max_macro_step_s at min_length_m; raise max_substeps or use fewer "
          "segments, a longer min_length_m or less axial_damping_N_s");
}

int HoistLine::SubstepsFor(double unstretched_length_m, double dt_s) const {
  // (L, dt) => substeps of the lumped-mass integration (1 without interior nodes).
  if (node_count() == 0) return 1;
  const double n = RequiredSubsteps(config_, unstretched_length_m, dt_s);
  return static_cast<int>(std::min(n, static_cast<double>(config_.max_substeps)));
}

double HoistLine::EndCouplingOmega_rad_per_s(double end_mass_kg) const {
  // (m) => √(EA/(l_min m)).
  const double l_min = config_.min_length_m / std::max(config_.segments, 1);
  return std::sqrt(config_.axial_stiffness_N / (l_min * end_mass_kg));
}

void HoistLine::Reset(const double a_m[3], const double b_m[3], std::span<double> state) const {
  // (A, B) => nodes evenly on the chord, at rest; L = unstretched_length_m.
  if (state.size() != static_cast<std::size_t>(state_size())) {
    throw std::invalid_argument("HoistLine::Reset: state has " + std::to_string(state.size()) +
                                " values, state_size() is " + std::to_string(state_size()));
  }
  const int n = node_count();
  for (int i = 0; i < n; ++i) {
    const double f = static_cast<double>(i + 1) / config_.segments;
    for (int k = 0; k < 3; ++k) {
      state[3 * i + k] = a_m[k] + f * (b_m[k] - a_m[k]);
      state[3 * (n + i) + k] = 0.0;
    }
  }
  state[6 * n] = config_.unstretched_length_m;
}

LineStepResult HoistLine::Advance(const LineEnds& ends, double dt_s,
                                  std::span<double> state) const {
  // (A, Ȧ, B, Ḃ, payout at t; nodes and L at t) => nodes and L at t + dt, end forces, events.
  if (state.size() != static_cast<std::size_t>(state_size())) {
    throw std::invalid_argument("HoistLine::Advance: state has " + std::to_string(state.size()) +
                                " values, state_size() is " + std::to_string(state_size()));
  }
  if (!(dt_s > 0.0 && dt_s <= config_.max_macro_step_s)) {
    throw std::invalid_argument("HoistLine::Advance: dt_s must be in (0, max_macro_step_s = " +
                                std::to_string(config_.max_macro_step_s) + "]");
  }
  const HoistLineConfig& c = config_;
  LineStepResult r{};
  const bool inputs_finite = AllFinite(ends.a_pos_m, 3) && AllFinite(ends.a_vel_m_per_s, 3) &&
                             AllFinite(ends.b_pos_m, 3) && AllFinite(ends.b_vel_m_per_s, 3) &&
                             std::isfinite(ends.payout_speed_m_per_s) &&
                             AllFinite(state.data(), state.size());
  if (!inputs_finite) {
    r.non_finite = true;
    r.unstretched_length_m = state.back();
    return r;
  }

  const int n = node_count();
  const Winch winch{std::clamp(state.back(), c.min_length_m, c.max_length_m),
                    ends.payout_speed_m_per_s, c.min_length_m, c.max_length_m};
  const double length_end_m = winch.Length(dt_s);
  double* x = state.data();          // node positions x_1..x_{N−1}
  double* v = state.data() + 3 * n;  // node velocities
  StepTotals totals;
  if (n == 0) {
    totals = ChordStep(c, ends, winch, dt_s);
    r.substeps = 1;
  } else {
    r.substeps = SubstepsFor(std::min(winch.length0_m, length_end_m), dt_s);
    totals = LumpedStep(c, ends, winch, dt_s, r.substeps, x, v);
  }
  state[6 * n] = length_end_m;
  EndOfStepForces(c, ends, winch, dt_s, n, x, v, &totals, &r);
  r.max_tension_N = totals.max_tension_N;
  r.unstretched_length_m = length_end_m;
  r.slack = totals.slack;
  r.snap = totals.max_tension_N >= c.snap_tension_N;
  r.non_finite = !(AllFinite(r.force_on_a_N, 3) && AllFinite(r.force_on_b_N, 3) &&
                   AllFinite(r.mean_force_on_a_N, 3) && AllFinite(r.mean_force_on_b_N, 3) &&
                   AllFinite(state.data(), state.size()));
  return r;
}

}  // namespace ahcsim

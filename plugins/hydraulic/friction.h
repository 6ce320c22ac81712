// Cylinder friction: viscous b1·v plus the Stribeck curve (docs/hydraulics.md (M6); part of the
// study's Δ).
#pragma once

namespace ahcsim::hydraulic {

struct FrictionParams {
  double b1_N_s_per_m;   // viscous coefficient (study's b1 = b_h)
  double F_c_N;          // Coulomb level
  double F_s_N;          // static (breakaway) level
  double v_s_m_per_s;    // Stribeck velocity
  double v_eps_m_per_s;  // tanh regularisation width around v = 0
};

// F_f(v) = [F_c + (F_s − F_c) exp(−(v/v_s)²)] tanh(v/v_ε)
double StribeckForce_N(double v_m_per_s, const FrictionParams& p);

// (v) => total friction force opposing motion: b1·v + F_f(v).
double FrictionForce_N(double v_m_per_s, const FrictionParams& p);

// (v) => max(0, dF/dv): the friction's damping slope, integrated implicitly by the master
// (docs/hydraulics.md "Stiff elements"). Near v = 0 it is about F_s/v_ε, far above what an
// explicit step on a light joint can carry. The Stribeck drop's negative slope is left explicit.
double FrictionSlope_N_s_per_m(double v_m_per_s, const FrictionParams& p);

}  // namespace ahcsim::hydraulic

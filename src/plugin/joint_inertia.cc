#include "plugin/joint_inertia.h"

namespace ahcsim {

// M = LᵀDL (MuJoCo's sparse factor), so (M⁻¹)_jj = wᵀ D⁻¹ w with w = L⁻ᵀ e_j. Only j and its
// ancestors are non-zero in w; the sweep is the first loop of mj_solveLD (MuJoCo 2.2.2) on e_j.
double JointInverseInertia(const mjModel* m, const mjData* d, int dof) {
  constexpr int kMaxChain = 64;
  int chain[kMaxChain];
  double w[kMaxChain];
  int n = 0;
  for (int i = dof; i >= 0 && n < kMaxChain; i = m->dof_parentid[i]) {
    chain[n] = i;
    w[n++] = i == dof ? 1.0 : 0.0;
  }
  // chain[] runs from dof to the root, indices descending: the order L⁻ᵀ is applied in.
  for (int a = 0; a < n; ++a) {
    const int i = chain[a];
    if (m->dof_simplenum[i] || w[a] == 0.0) continue;
    int adr = m->dof_Madr[i] + 1;
    for (int b = a + 1; b < n; ++b) w[b] -= d->qLD[adr++] * w[a];
  }
  double inverse_inertia = 0.0;
  for (int a = 0; a < n; ++a) inverse_inertia += w[a] * w[a] * d->qLDiagInv[chain[a]];
  return inverse_inertia;
}

}  // namespace ahcsim

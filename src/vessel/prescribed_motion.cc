#include "vessel/prescribed_motion.h"

#include <cmath>

#include "io/errors.h"

namespace ahcsim {

PrescribedVessel::PrescribedVessel(const mjModel* m, const std::vector<std::string>& names) {
  if (names.empty() || names.size() > kMaxJoints)
    throw ConfigError("model: a prescribed vessel needs 1 to 8 joints");
  for (const auto& name : names) {
    const int j = mj_name2id(m, mjOBJ_JOINT, name.c_str());
    if (j < 0) throw ConfigError("model: no vessel joint named '" + name + "'");
    if (m->jnt_type[j] != mjJNT_SLIDE && m->jnt_type[j] != mjJNT_HINGE)
      throw ConfigError("model: vessel joint '" + name + "' must be a slide or hinge joint");
    qpos_adr_[n_] = m->jnt_qposadr[j];
    dof_[n_] = m->jnt_dofadr[j];
    ++n_;
  }
  leading_ = true;
  for (int i = 0; i < n_; ++i) leading_ = leading_ && dof_[i] == i;
  // The leading block's structure, read once: ancestors (parent first) and factor addresses.
  for (int i = 0; leading_ && i < n_; ++i) {
    simple_[i] = m->dof_simplenum[i] != 0;
    madr_[i] = m->dof_Madr[i];
    for (int j = m->dof_parentid[i]; j >= 0; j = m->dof_parentid[j])
      ancestors_[i][ancestor_count_[i]++] = j;
  }
}

// Derivation (M = LᵀDL, L = [L_vv 0; L_cv L_cc] since a vessel DOF has no crane DOF as an
// ancestor): z = L⁻ᵀ(f + [τ; 0]) = [y_v + L_vv⁻ᵀ τ; y_c] with y = L⁻ᵀ f, and qacc_v = L_vv⁻¹
// D_v⁻¹ z_v. Setting qacc_v = a gives L_vv⁻ᵀ τ = D_v L_vv a − y_v. The sweep y = L⁻ᵀ f is the first
// loop of mj_solveLD (MuJoCo 2.2.2, engine_core_smooth.c) over all DOFs; the rest touches the
// leading n×n block only.
void PrescribedVessel::LeadingComputedTorque(const mjModel* m, const mjData* d, double* y,
                                             const double* target, double* tau) const {
  for (int i = m->nv - 1; i >= 0; --i) {  // y ← L⁻ᵀ y: a DOF's entry feeds its ancestors
    const double tmp = y[i];
    if (m->dof_simplenum[i] || tmp == 0.0) continue;
    int adr = m->dof_Madr[i] + 1;
    for (int j = m->dof_parentid[i]; j >= 0; j = m->dof_parentid[j]) y[j] -= d->qLD[adr++] * tmp;
  }
  double w[kMaxJoints];
  for (int i = 0; i < n_; ++i) {  // w = D_v (L_vv a) − y_v; L_ii = 1
    double u = target[i];
    if (!simple_[i]) {
      const double* l = d->qLD + madr_[i] + 1;
      for (int k = 0; k < ancestor_count_[i]; ++k) u += l[k] * target[ancestors_[i][k]];
    }
    w[i] = d->qLD[madr_[i]] * u - y[i];
  }
  for (int i = 0; i < n_; ++i) tau[i] = w[i];
  for (int i = 0; i < n_; ++i) {  // τ = L_vvᵀ w
    if (simple_[i]) continue;
    const double* l = d->qLD + madr_[i] + 1;
    for (int k = 0; k < ancestor_count_[i]; ++k) tau[ancestors_[i][k]] += l[k] * w[i];
  }
}

void PrescribedVessel::SetState(mjData* d, const double* q, const double* qd) const {
  for (int i = 0; i < n_; ++i) {
    d->qpos[qpos_adr_[i]] = q[i];
    d->qvel[dof_[i]] = qd[i];
  }
}

void PrescribedVessel::ApplyComputedTorque(const mjModel* m, mjData* d,
                                           const double* target) const {
  const int nv = m->nv;
  mj_fwdActuation(m, d);
  mjMARKSTACK;  // scratch from mjData's stack: no allocation in the step loop
  mjtNum* f = mj_stackAlloc(d, nv);
  for (int i = 0; i < nv; ++i)
    f[i] = d->qfrc_passive[i] + d->qfrc_actuator[i] + d->qfrc_applied[i] - d->qfrc_bias[i];
  double tau[kMaxJoints];
  if (leading_) {
    LeadingComputedTorque(m, d, f, target, tau);  // f becomes L⁻ᵀ f
  } else {
    // General DOFs: A = (M⁻¹)_vv column by column, b = a − (M⁻¹ f)_v, then A τ = b.
    mjtNum* minv_f = mj_stackAlloc(d, nv);
    mjtNum* e = mj_stackAlloc(d, nv);
    mjtNum* minv_e = mj_stackAlloc(d, nv);
    mj_solveM(m, d, minv_f, f, 1);
    double A[kMaxJoints][kMaxJoints + 1];
    for (int j = 0; j < n_; ++j) {
      for (int i = 0; i < nv; ++i) e[i] = i == dof_[j] ? 1.0 : 0.0;
      mj_solveM(m, d, minv_e, e, 1);
      for (int i = 0; i < n_; ++i) A[i][j] = minv_e[dof_[i]];
    }
    for (int i = 0; i < n_; ++i) A[i][n_] = target[i] - minv_f[dof_[i]];
    // Gaussian elimination with partial pivoting on the small, symmetric positive-definite
    // system.
    for (int c = 0; c < n_; ++c) {
      int pivot = c;
      for (int r = c + 1; r < n_; ++r)
        if (std::abs(A[r][c]) > std::abs(A[pivot][c])) pivot = r;
      for (int k = 0; k <= n_; ++k) std::swap(A[c][k], A[pivot][k]);
      for (int r = c + 1; r < n_; ++r) {
        const double factor = A[r][c] / A[c][c];
        for (int k = c; k <= n_; ++k) A[r][k] -= factor * A[c][k];
      }
    }
    for (int r = n_ - 1; r >= 0; --r) {
      double sum = A[r][n_];
      for (int k = r + 1; k < n_; ++k) sum -= A[r][k] * tau[k];
      tau[r] = sum / A[r][r];
    }
  }
  for (int i = 0; i < n_; ++i) d->qfrc_applied[dof_[i]] += tau[i];
  mjFREESTACK;
}

}  // namespace ahcsim

#include "vessel/prescribed_motion.h"

#include <cmath>

#include "plugin/registry.h"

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

// mj_solveLD (MuJoCo 2.2.2, engine_core_smooth.c) on e_c for c < n, restricted to DOFs < n:
// x ← L⁻ᵀx (only ancestors of nonzero entries change), x ← D⁻¹x, x ← L⁻¹x (row i reads its
// ancestors only). A DOF's ancestors have smaller indices, so DOFs ≥ n never enter.
void PrescribedVessel::LeadingInverseBlock(const mjData* d,
                                           double out[kMaxJoints][kMaxJoints + 1]) const {
  for (int c = 0; c < n_; ++c) {
    double x[kMaxJoints] = {};
    x[c] = 1.0;
    for (int i = c; i >= 0; --i) {  // entries above c stay 0: only ancestors change
      const double tmp = x[i];
      if (simple_[i] || tmp == 0.0) continue;
      const double* l = d->qLD + madr_[i] + 1;
      for (int a = 0; a < ancestor_count_[i]; ++a) x[ancestors_[i][a]] -= l[a] * tmp;
    }
    for (int i = 0; i < n_; ++i) x[i] *= d->qLDiagInv[i];
    for (int i = 0; i < n_; ++i) {
      if (simple_[i]) continue;
      const double* l = d->qLD + madr_[i] + 1;
      double tmp = x[i];
      for (int a = 0; a < ancestor_count_[i]; ++a) tmp -= l[a] * x[ancestors_[i][a]];
      x[i] = tmp;
    }
    for (int i = 0; i < n_; ++i) out[i][c] = x[i];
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
  mjtNum* minv_f = mj_stackAlloc(d, nv);
  mjtNum* e = mj_stackAlloc(d, nv);
  mjtNum* minv_e = mj_stackAlloc(d, nv);
  for (int i = 0; i < nv; ++i)
    f[i] = d->qfrc_passive[i] + d->qfrc_actuator[i] + d->qfrc_applied[i] - d->qfrc_bias[i];
  mj_solveM(m, d, minv_f, f, 1);
  // A = (M⁻¹)_vv (n×n), b = a − (M⁻¹ f)_v.
  double A[kMaxJoints][kMaxJoints + 1];
  if (leading_) {
    LeadingInverseBlock(d, A);
  } else {
    for (int j = 0; j < n_; ++j) {
      for (int i = 0; i < nv; ++i) e[i] = i == dof_[j] ? 1.0 : 0.0;
      mj_solveM(m, d, minv_e, e, 1);
      for (int i = 0; i < n_; ++i) A[i][j] = minv_e[dof_[i]];
    }
  }
  for (int i = 0; i < n_; ++i) A[i][n_] = target[i] - minv_f[dof_[i]];
  // Gaussian elimination with partial pivoting on the small, symmetric positive-definite system.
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
  double tau[kMaxJoints];
  for (int r = n_ - 1; r >= 0; --r) {
    double sum = A[r][n_];
    for (int k = r + 1; k < n_; ++k) sum -= A[r][k] * tau[k];
    tau[r] = sum / A[r][r];
  }
  for (int i = 0; i < n_; ++i) d->qfrc_applied[dof_[i]] += tau[i];
  mjFREESTACK;
}

}  // namespace ahcsim

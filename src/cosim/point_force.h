// A force at a point of a body into generalised forces, as mj_applyFT(m, d, force, zero torque,
// point, body, qfrc) does it (MuJoCo 2.2.2, engine_support.c), bit for bit, but over the body's
// chain of DOFs only: mj_applyFT builds the dense 3×nv point and rotation Jacobians (mj_jac),
// multiplies both transposed by the force and the (zero) torque over all nv columns and adds the
// two results to qfrc. Here each DOF d of the chain gets the same sum in the same order,
//   qfrc_d += Σ_k J_p[k][d] f_k (terms with f_k = 0 skipped, as mju_mulMatTVec skips them),
//   J_p[.][d] = cdof_lin + cdof_ang × (point − subtree_com[root]),
// and every DOF the zero torque's +0.0 (so a −0 entry turns +0 as there). Needs d->cdof and
// d->subtree_com (mj_fwdPosition). tests/cosim/point_force_test.cc compares the bits.
#pragma once

#include <mujoco/mujoco.h>

namespace ahcsim {

void ApplyPointForce(const mjModel* m, const mjData* d, const double force_N[3],
                     const double point_m[3], int body, double* qfrc);

}  // namespace ahcsim

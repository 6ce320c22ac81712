#include "cosim/point_force.h"

namespace ahcsim {

void ApplyPointForce(const mjModel* m, const mjData* d, const double force_N[3],
                     const double point_m[3], int body, double* qfrc) {
  const int nv = m->nv;
  const double* com = d->subtree_com + 3 * m->body_rootid[body];
  const double offset[3] = {point_m[0] - com[0], point_m[1] - com[1], point_m[2] - com[2]};
  while (body && !m->body_dofnum[body]) body = m->body_parentid[body];  // skip fixed bodies
  if (body) {
    for (int da = m->body_dofadr[body] + m->body_dofnum[body] - 1; da >= 0;
         da = m->dof_parentid[da]) {
      const double* cdof = d->cdof + 6 * da;
      // mju_cross(tmp, cdof_ang, offset), then J_p column = cdof_lin + tmp.
      const double tmp[3] = {cdof[1] * offset[2] - cdof[2] * offset[1],
                             cdof[2] * offset[0] - cdof[0] * offset[2],
                             cdof[0] * offset[1] - cdof[1] * offset[0]};
      double sum = 0.0;
      for (int k = 0; k < 3; ++k)
        if (force_N[k] != 0.0) sum += (cdof[3 + k] + tmp[k]) * force_N[k];
      qfrc[da] += sum;
    }
  }
  for (int i = 0; i < nv; ++i) qfrc[i] += 0.0;  // the zero torque's J_rᵀ·0
}

}  // namespace ahcsim

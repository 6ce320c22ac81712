// The inertia a force element on one DOF really acts on (docs/hydraulics.md "Stiff elements").
#pragma once

#include <mujoco/mujoco.h>

namespace ahcsim {

// (model, qLD/qLDiagInv of the current step, dof) => (M⁻¹)_jj in 1/kg (or 1/(kg·m²)).
// 1/(M⁻¹)_jj is the joint's effective inertia: the mass a force on that DOF accelerates when
// every other DOF is free. On the full crane the payload hangs on a force-element line, so it is
// not in M: the compensator's effective inertia is the rod's, not the payload's.
double JointInverseInertia(const mjModel* m, const mjData* d, int dof);

}  // namespace ahcsim

// Vessel motion prescribed on real joints, so bodies carried by the vessel feel the inertial
// coupling (m·ẍ_h and the rotational terms) through MuJoCo's own dynamics (docs/cosim.md
// F4). One joint (the 1-DOF benchmark's heave) or six (surge, sway, heave, roll, pitch, yaw).
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <string>
#include <vector>

namespace ahcsim {

class PrescribedVessel {
 public:
  static constexpr int kMaxJoints = 8;  // six vessel DOFs and two locked crane joints
  // Throws ConfigError if a joint does not exist or is not a slide/hinge joint.
  PrescribedVessel(const mjModel* m, const std::vector<std::string>& joint_names);
  int size() const { return n_; }
  // Before mj_step1: (q(t), q̇(t)) => qpos, qvel of the vessel joints.
  void SetState(mjData* d, const double* q, const double* qd) const;
  // Between mj_step1 and mj_step2, after every other force is in qfrc_applied:
  //   (M, bias, passive, actuator, applied, target accelerations) => vessel joint forces,
  // chosen so that the vessel joints' qacc equal the targets exactly (no constraints act on
  // them): solve (M⁻¹)_vv τ = a − (M⁻¹ f)_v.
  void ApplyComputedTorque(const mjModel* m, mjData* d, const double* target_qacc) const;
  int dof(int i) const { return dof_[i]; }

 private:
  // The leading case (vessel DOFs = the model's DOFs 0..n−1, the root chain): with MuJoCo's
  // factor M = LᵀDL (L unit lower triangular, nonzero only at ancestors), the leading blocks of L
  // and D alone give (M⁻¹)_vv = L_vv⁻¹ D_v⁻¹ L_vv⁻ᵀ, so the torque needs no inverse and no
  // elimination: τ = L_vvᵀ (D_v L_vv a − (L⁻ᵀ f)_v) (docs/performance.md, "computed torque").
  // (f in y, the factor in d, target a) => τ; y is overwritten with L⁻ᵀ f.
  void LeadingComputedTorque(const mjModel* m, const mjData* d, double* y, const double* target,
                             double* tau) const;

  int n_ = 0;
  bool leading_ = false;  // dof_[i] == i for every i
  // For the leading block: per DOF whether it is simple, its qLD address and its ancestors.
  std::array<bool, kMaxJoints> simple_{};
  std::array<int, kMaxJoints> madr_{}, ancestor_count_{};
  std::array<std::array<int, kMaxJoints>, kMaxJoints> ancestors_{};
  std::array<int, kMaxJoints> qpos_adr_{}, dof_{};
};

}  // namespace ahcsim

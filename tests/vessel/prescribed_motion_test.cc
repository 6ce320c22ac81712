// PrescribedVessel's computed torque: the vessel joints reach the target accelerations exactly,
// by the leading-block shortcut (vessel DOFs first in the tree) and by the general path.
#include "vessel/prescribed_motion.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace ahcsim {
namespace {

class PrescribedVesselTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char error[1000] = "";
    const std::string path = std::string(AHCSIM_SOURCE_DIR) + "/models/crane_vessel.xml";
    m_ = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
    ASSERT_NE(m_, nullptr) << error;
    d_ = mj_makeData(m_);
  }
  void TearDown() override {
    mj_deleteData(d_);
    mj_deleteModel(m_);
  }
  // A moving, tilted state with forces on every DOF; returns qacc of `joints` after mj_step2.
  std::vector<double> StepWithTargets(const std::vector<std::string>& joints,
                                      const std::vector<double>& target) {
    mj_resetData(m_, d_);
    for (int i = 0; i < m_->nv; ++i) d_->qvel[i] = 0.05 * std::sin(1.3 * i + 0.2);
    d_->qpos[3] = 0.04;   // roll
    d_->qpos[4] = -0.03;  // pitch
    mj_step1(m_, d_);
    for (int i = 0; i < m_->nv; ++i) d_->qfrc_applied[i] = 1e5 * std::cos(0.7 * i);
    const PrescribedVessel vessel(m_, joints);
    vessel.ApplyComputedTorque(m_, d_, target.data());
    mj_step2(m_, d_);
    std::vector<double> qacc;
    for (int i = 0; i < vessel.size(); ++i) qacc.push_back(d_->qacc[vessel.dof(i)]);
    return qacc;
  }
  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
};

// Tolerance 1e-9 relative: the torque solves a 6×6 (8×8) system with partial pivoting; the
// vessel's 1e7 kg and 6e9 kg·m² against a 50 t payload make it well conditioned to ~1e6.
TEST_F(PrescribedVesselTest, ReachesTargetAccelerationsOnLeadingAndPermutedDofs) {
  const std::vector<std::string> leading = {"vessel_surge", "vessel_sway",  "vessel_heave",
                                            "vessel_roll",  "vessel_pitch", "vessel_yaw",
                                            "slew",         "luff"};
  const std::vector<double> target = {0.3, -0.2, 1.1, 0.02, -0.015, 0.004, 0.0, 0.0};
  const std::vector<double> a = StepWithTargets(leading, target);
  std::vector<std::string> permuted = leading;
  std::swap(permuted[0], permuted[5]);
  std::swap(permuted[2], permuted[7]);
  std::vector<double> permuted_target = target;
  std::swap(permuted_target[0], permuted_target[5]);
  std::swap(permuted_target[2], permuted_target[7]);
  const std::vector<double> b = StepWithTargets(permuted, permuted_target);
  for (std::size_t i = 0; i < target.size(); ++i) {
    EXPECT_NEAR(a[i], target[i], 1e-9 * (1.0 + std::abs(target[i]))) << leading[i];
    EXPECT_NEAR(b[i], permuted_target[i], 1e-9 * (1.0 + std::abs(permuted_target[i])))
        << permuted[i];
  }
}

}  // namespace
}  // namespace ahcsim

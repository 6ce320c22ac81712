// ApplyPointForce gives mj_applyFT's bits (zero torque) on the full crane model: every body,
// forces with and without zero components, onto a qfrc that already holds values (and a −0).
#include "cosim/point_force.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

namespace ahcsim {
namespace {

bool SameBits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

TEST(PointForce, MatchesMjApplyFtBitForBit) {
  char error[1000] = "";
  const std::string path = std::string(AHCSIM_SOURCE_DIR) + "/models/crane_vessel.xml";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
  ASSERT_NE(m, nullptr) << error;
  mjData* d = mj_makeData(m);
  // A moving, tilted state off the model's reference pose.
  for (int i = 0; i < m->nq; ++i) d->qpos[i] += 0.03 * std::sin(2.1 * i + 0.4);
  for (int i = 0; i < m->nv; ++i) d->qvel[i] = 0.05 * std::cos(1.3 * i);
  mj_normalizeQuat(m, d->qpos);
  mj_forward(m, d);
  const double forces[][3] = {{1.5e5, -2.25e3, -4.9e5}, {0.0, 0.0, -4.9e5}, {3.0, 0.0, 7.0}};
  const double torque[3] = {0.0, 0.0, 0.0};
  int compared = 0;
  for (int body = 0; body < m->nbody; ++body)
    for (const auto& f : forces) {
      const double point[3] = {d->xpos[3 * body] + 0.7, d->xpos[3 * body + 1] - 1.3,
                               d->xpos[3 * body + 2] + 2.9};
      std::vector<double> expected(static_cast<std::size_t>(m->nv)), got;
      for (int i = 0; i < m->nv; ++i) expected[static_cast<std::size_t>(i)] = 1e3 * std::cos(i);
      expected[0] = -0.0;
      got = expected;
      mj_applyFT(m, d, f, torque, point, body, expected.data());
      ApplyPointForce(m, d, f, point, body, got.data());
      for (int i = 0; i < m->nv; ++i) {
        EXPECT_TRUE(
            SameBits(got[static_cast<std::size_t>(i)], expected[static_cast<std::size_t>(i)]))
            << "body " << body << " dof " << i << ": " << got[static_cast<std::size_t>(i)] << " vs "
            << expected[static_cast<std::size_t>(i)];
        ++compared;
      }
    }
  EXPECT_GT(compared, 0);
  mj_deleteData(d);
  mj_deleteModel(m);
}

}  // namespace
}  // namespace ahcsim

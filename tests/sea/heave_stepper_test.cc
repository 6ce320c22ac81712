// HeaveStepper against HeaveSignal::At: the phasor recurrence for an irregular record, the
// direct evaluation (bit for bit) for everything else.
#include "sea/heave_stepper.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "sea/spectrum.h"

namespace ahcsim {
namespace {

constexpr double kDt = 1e-3;

// Tolerance 1e-12 of Σ a ω^p: rounding of the exact rotation e^{iω dt} over one 1000-step
// resync interval (≤ ~5e-13) and the direct evaluation's own rounding of ωt (< 1e-14 rad here).
TEST(HeaveStepper, IrregularRecordMatchesDirectEvaluation) {
  DiscretisationOptions options;
  const auto heave = std::make_shared<const IrregularHeave>(DiscretiseIttc(2.5, 8.8, 7, options));
  const HeaveStepper stepper(heave, kDt);
  ASSERT_GT(stepper.state_size(), 0);
  std::vector<double> state(static_cast<std::size_t>(stepper.state_size()), 0.0);
  double s0 = 0, s1 = 0, s2 = 0;
  for (const auto& c : heave->components()) {
    s0 += c.amplitude_m;
    s1 += c.amplitude_m * c.omega_rad_per_s;
    s2 += c.amplitude_m * c.omega_rad_per_s * c.omega_rad_per_s;
  }
  double ex = 0, ev = 0, ea = 0, en = 0;
  for (std::int64_t k = 0; k < 4000; ++k) {
    HeaveSample now;
    double next = 0;
    stepper.Step(k, state, &now, &next);
    const HeaveSample ref = heave->At(static_cast<double>(k) * kDt);
    ex = std::max(ex, std::abs(now.x_m - ref.x_m) / s0);
    ev = std::max(ev, std::abs(now.v_m_per_s - ref.v_m_per_s) / s1);
    ea = std::max(ea, std::abs(now.a_m_per_s2 - ref.a_m_per_s2) / s2);
    en = std::max(en, std::abs(next - heave->At(static_cast<double>(k + 1) * kDt).v_m_per_s) / s1);
  }
  EXPECT_LT(ex, 1e-12);
  EXPECT_LT(ev, 1e-12);
  EXPECT_LT(ea, 1e-12);
  EXPECT_LT(en, 1e-12);
}

TEST(HeaveStepper, RegularSignalIsTheDirectEvaluation) {
  const auto heave = std::make_shared<const RegularHeave>(3.0, 10.0, 0.2);
  const HeaveStepper stepper(heave, kDt);
  EXPECT_EQ(stepper.state_size(), 0);
  for (std::int64_t k : {0, 1, 777, 123456}) {
    HeaveSample now;
    double next = 0;
    stepper.Step(k, {}, &now, &next);
    const double t = static_cast<double>(k) * kDt;
    EXPECT_EQ(now.x_m, heave->At(t).x_m);
    EXPECT_EQ(now.v_m_per_s, heave->At(t).v_m_per_s);
    EXPECT_EQ(now.a_m_per_s2, heave->At(t).a_m_per_s2);
    EXPECT_EQ(next, heave->At(t + kDt).v_m_per_s);
  }
}

}  // namespace
}  // namespace ahcsim

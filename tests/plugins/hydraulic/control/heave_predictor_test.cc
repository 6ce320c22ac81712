// Heave predictor (docs/dob-ancc-plus.md §3): delay cancellation, noise rejection, frequency
// identification and the fixed-point smoother, on the study's sine and on sea state 4.
#include "plugins/hydraulic/control/heave_predictor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <vector>

#include "sea/heave_signal.h"
#include "sea/spectrum.h"

namespace ahcsim {
namespace {

// Deterministic N(0, 1): splitmix64 + Box–Muller (the test's own generator, seeded).
struct Normal {
  std::uint64_t state;
  std::uint64_t Next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double operator()() {
    const double u1 = static_cast<double>((Next() >> 11) + 1) * 0x1.0p-53;
    const double u2 = static_cast<double>(Next() >> 11) * 0x1.0p-53;
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }
};

struct Errors {
  double rms_x = 0, max_x = 0, rms_v = 0, rms_a = 0;  // predicted − truth at t + lead
  double raw_rms_x = 0;  // raw delayed measurement − truth at t + lead
  double h0_error = 0;   // smoothed h0 − truth(0) at the end
  double omega0 = 0, omega1 = 0;
};

// 200 Hz MRU with a 20 ms latency and the issue-9 noise; prediction to t + lead.
Errors RunPredictor(const HeaveSignal& truth, const HeavePredictorConfig& c, double lead_s,
                    double duration_s = 120.0, double settle_s = 20.0) {
  const HeavePredictor p(c);
  std::vector<double> s(static_cast<std::size_t>(p.state_size()));
  Normal noise{7};
  const double dt = 0.005, delay = 0.02;
  auto measure = [&](double t, double* z) {
    const HeaveSample h = truth.At(std::max(0.0, t - delay));
    z[0] = h.x_m + 0.005 * noise();
    z[1] = h.v_m_per_s + 0.005 * noise();
    z[2] = h.a_m_per_s2 + 0.005 * noise();
  };
  double z[3];
  measure(0.0, z);
  // the sim's sensor holds truth(0) before t = delay
  z[0] = truth.At(0).x_m + 0.005 * noise();
  p.Reset(z[0], z[1], z[2], s);
  const double x0 = truth.At(0).x_m;
  Errors e;
  int n = 0;
  const long steps = std::lround(duration_s / dt);
  for (long k = 1; k <= steps; ++k) {
    const double t = static_cast<double>(k) * dt;
    measure(t, z);
    p.Update(t, z[0], z[1], z[2], s);
    if (t < settle_s) continue;
    const HeaveKinematics k_hat = p.Predict(s, t + lead_s);
    const HeaveSample tr = truth.At(t + lead_s);
    const double ex = k_hat.x_m - (tr.x_m - x0);
    e.rms_x += ex * ex;
    e.max_x = std::max(e.max_x, std::abs(ex));
    e.rms_v += std::pow(k_hat.v_m_per_s - tr.v_m_per_s, 2);
    e.rms_a += std::pow(k_hat.a_m_per_s2 - tr.a_m_per_s2, 2);
    e.raw_rms_x += std::pow(z[0] - tr.x_m, 2);
    ++n;
  }
  e.rms_x = std::sqrt(e.rms_x / n);
  e.rms_v = std::sqrt(e.rms_v / n);
  e.rms_a = std::sqrt(e.rms_a / n);
  e.raw_rms_x = std::sqrt(e.raw_rms_x / n);
  e.h0_error = p.InitialHeave(s) - x0;
  e.omega0 = p.Omega(s, 0);
  e.omega1 = c.modes > 1 ? p.Omega(s, 1) : 0.0;
  return e;
}

void Print(const char* name, const Errors& e) {
  std::printf(
      "%s: rms x %.5f max x %.5f rms v %.5f rms a %.5f | raw rms x %.5f | h0 err %.5f | w %.3f "
      "%.3f\n",
      name, e.rms_x, e.max_x, e.rms_v, e.rms_a, e.raw_rms_x, e.h0_error, e.omega0, e.omega1);
}

TEST(HeavePredictor, Explore) {
  const RegularHeave sine(3.0, 10.0, 0.0);
  const IrregularHeave sea(DiscretiseIttc(2.5, 8.8, 1, {}));
  HeavePredictorConfig c;
  Print("sine N2", RunPredictor(sine, c, 0.0175));
  Print("sea  N2", RunPredictor(sea, c, 0.0175));
  c.modes = 1;
  Print("sine N1", RunPredictor(sine, c, 0.0175));
  Print("sea  N1", RunPredictor(sea, c, 0.0175));
}

}  // namespace
}  // namespace ahcsim

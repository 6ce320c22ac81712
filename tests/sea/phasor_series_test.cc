// PhasorSeries: the SSE2 and AVX2 kernels give the same bits; the series matches its definition.
#include "sea/phasor_series.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <random>
#include <vector>

namespace ahcsim {
namespace {

constexpr double kDt = 1e-3;

struct Series {
  std::vector<double> omega;
  std::vector<std::complex<double>> c;
};

// 37 components (not a multiple of the 4-lane blocks), 6 channels.
Series RandomSeries() {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Series s;
  for (int k = 0; k < 37; ++k) {
    s.omega.push_back(0.3 + 1.7 * (u(rng) + 1.0));
    for (int ch = 0; ch < 6; ++ch) s.c.emplace_back(u(rng), u(rng));
  }
  return s;
}

struct Out {
  double x[6], v[6], a[6], v_next[6];
};

std::vector<Out> StepAll(const PhasorSeries& p, int steps) {
  std::vector<double> state(static_cast<std::size_t>(p.state_size()), 0.0);
  std::vector<Out> out(static_cast<std::size_t>(steps));
  for (int k = 0; k < steps; ++k) {
    Out& o = out[static_cast<std::size_t>(k)];
    p.Step(k, state, o.x, o.v, o.a, o.v_next);
  }
  return out;
}

TEST(PhasorSeries, Sse2AndAvx2KernelsAgreeBitForBit) {
  __builtin_cpu_init();
  if (!__builtin_cpu_supports("avx2")) GTEST_SKIP() << "no AVX2 on this CPU";
  const Series s = RandomSeries();
  const PhasorSeries sse2(s.omega, s.c, 6, kDt, 100, PhasorSeries::Kernel::kSse2);
  const PhasorSeries avx2(s.omega, s.c, 6, kDt, 100, PhasorSeries::Kernel::kAvx2);
  const auto a = StepAll(sse2, 350), b = StepAll(avx2, 350);
  for (std::size_t k = 0; k < a.size(); ++k)
    for (int ch = 0; ch < 6; ++ch) {
      EXPECT_EQ(a[k].x[ch], b[k].x[ch]);
      EXPECT_EQ(a[k].v[ch], b[k].v[ch]);
      EXPECT_EQ(a[k].a[ch], b[k].a[ch]);
      EXPECT_EQ(a[k].v_next[ch], b[k].v_next[ch]);
    }
}

// The recurrence written out lane by lane (values and accelerations from z_k, then z ← z·R, then
// the rates from z_{k+1}): four partial sums over blocks of four components, added as
// (l0 + l1) + (l2 + l3). Both kernels must give these bits, so a restructured kernel (a fused
// one-pass variant was tried and measured slower: 18 vector accumulators spill) cannot change
// the physics unnoticed.
std::vector<Out> TwoPassReference(const Series& s, int steps, int resync) {
  constexpr int kLanes = 4;
  const std::size_t n = (s.omega.size() + kLanes - 1) / kLanes * kLanes;
  std::vector<double> w(n, 0.0), cr(6 * n, 0.0), ci(6 * n, 0.0), rr(n, 1.0), ri(n, 0.0);
  for (std::size_t i = 0; i < s.omega.size(); ++i) {
    w[i] = s.omega[i];
    rr[i] = std::cos(w[i] * kDt);
    ri[i] = std::sin(w[i] * kDt);
    for (std::size_t c = 0; c < 6; ++c) {
      cr[6 * i + c] = s.c[6 * i + c].real();
      ci[6 * i + c] = s.c[6 * i + c].imag();
    }
  }
  std::vector<double> zr(n), zi(n);
  const auto exact = [&](int k) {
    const double t = static_cast<double>(k) * kDt;
    for (std::size_t i = 0; i < n; ++i) {
      zr[i] = std::cos(w[i] * t);
      zi[i] = std::sin(w[i] * t);
    }
  };
  const auto total = [](const double* l) { return (l[0] + l[1]) + (l[2] + l[3]); };
  const auto rate = [&](double* out) {
    for (std::size_t c = 0; c < 6; ++c) {
      double l[kLanes] = {};
      for (std::size_t i = 0; i < n; ++i)
        l[i % kLanes] += -w[i] * (cr[6 * i + c] * zi[i] + ci[6 * i + c] * zr[i]);
      out[c] = total(l);
    }
  };
  std::vector<Out> out(static_cast<std::size_t>(steps));
  double v[6];
  exact(0);
  rate(v);
  for (int k = 0; k < steps; ++k) {
    Out& o = out[static_cast<std::size_t>(k)];
    for (std::size_t c = 0; c < 6; ++c) {
      double lx[kLanes] = {}, la[kLanes] = {};
      for (std::size_t i = 0; i < n; ++i) {
        const double re = cr[6 * i + c] * zr[i] - ci[6 * i + c] * zi[i];
        lx[i % kLanes] += re;
        la[i % kLanes] += -(w[i] * w[i]) * re;
      }
      o.x[c] = total(lx);
      o.a[c] = total(la);
      o.v[c] = v[c];
    }
    if ((k + 1) % resync == 0) {
      exact(k + 1);
    } else {
      for (std::size_t i = 0; i < n; ++i) {
        const double r = zr[i] * rr[i] - zi[i] * ri[i];
        zi[i] = zr[i] * ri[i] + zi[i] * rr[i];
        zr[i] = r;
      }
    }
    rate(o.v_next);
    for (int c = 0; c < 6; ++c) v[c] = o.v_next[c];
  }
  return out;
}

TEST(PhasorSeries, KernelsMatchTheLaneByLaneRecurrenceBitForBit) {
  const Series s = RandomSeries();
  const auto expected = TwoPassReference(s, 350, 100);
  __builtin_cpu_init();
  std::vector<PhasorSeries::Kernel> kernels = {PhasorSeries::Kernel::kSse2};
  if (__builtin_cpu_supports("avx2")) kernels.push_back(PhasorSeries::Kernel::kAvx2);
  for (const auto kernel : kernels) {
    const auto got = StepAll(PhasorSeries(s.omega, s.c, 6, kDt, 100, kernel), 350);
    for (std::size_t k = 0; k < got.size(); ++k)
      for (int ch = 0; ch < 6; ++ch) {
        EXPECT_EQ(got[k].x[ch], expected[k].x[ch]) << k;
        EXPECT_EQ(got[k].v[ch], expected[k].v[ch]) << k;
        EXPECT_EQ(got[k].a[ch], expected[k].a[ch]) << k;
        EXPECT_EQ(got[k].v_next[ch], expected[k].v_next[ch]) << k;
      }
  }
}

// s_c = Σ Re(C e^{iωt}), ṡ_c = −Σ ω Im(C e^{iωt}), s̈_c = −Σ ω² Re(C e^{iωt}) evaluated
// directly; tolerance 1e-13 of Σ|C| ω^p (a few hundred rounded rotations, see the header).
TEST(PhasorSeries, MatchesItsDefinition) {
  const Series s = RandomSeries();
  const PhasorSeries p(s.omega, s.c, 6, kDt, 100);
  const auto out = StepAll(p, 350);
  for (int k : {0, 1, 99, 100, 101, 349}) {
    const double t = k * kDt;
    for (int ch = 0; ch < 6; ++ch) {
      double x = 0, v = 0, a = 0, scale0 = 0, scale1 = 0, scale2 = 0;
      for (std::size_t i = 0; i < s.omega.size(); ++i) {
        const double w = s.omega[i];
        const std::complex<double> z =
            s.c[6 * i + static_cast<std::size_t>(ch)] * std::polar(1.0, w * t);
        x += z.real();
        v -= w * z.imag();
        a -= w * w * z.real();
        const double m = std::abs(s.c[6 * i + static_cast<std::size_t>(ch)]);
        scale0 += m;
        scale1 += m * w;
        scale2 += m * w * w;
      }
      const Out& o = out[static_cast<std::size_t>(k)];
      EXPECT_NEAR(o.x[ch], x, 1e-13 * scale0) << k;
      EXPECT_NEAR(o.v[ch], v, 1e-13 * scale1) << k;
      EXPECT_NEAR(o.a[ch], a, 1e-13 * scale2) << k;
    }
  }
}

TEST(PhasorSeries, RefusesBadArguments) {
  const Series s = RandomSeries();
  EXPECT_THROW(PhasorSeries(s.omega, s.c, 7, kDt), std::invalid_argument);
  EXPECT_THROW(PhasorSeries(s.omega, s.c, 5, kDt), std::invalid_argument);  // count mismatch
  EXPECT_THROW(PhasorSeries(s.omega, s.c, 6, -kDt), std::invalid_argument);
  EXPECT_THROW(PhasorSeries(s.omega, s.c, 6, kDt, 0), std::invalid_argument);
}

}  // namespace
}  // namespace ahcsim

#include "converge/richardson.h"

#include <algorithm>
#include <cmath>

namespace ahcsim::converge {

namespace {

constexpr double kMaxOrder = 20.0;
// Changes below this fraction of the value are rounding, not discretisation error.
constexpr double kRoundingFraction = 1e-12;

// (C1)'s right-hand side; increasing in p for h_a > h_b > h_c.
double StepRatio(double h_a, double h_b, double h_c, double p) {
  return (std::pow(h_a, p) - std::pow(h_b, p)) / (std::pow(h_b, p) - std::pow(h_c, p));
}

}  // namespace

OrderEstimate EstimateOrder(double h_a, double h_b, double h_c, double m_a, double m_b,
                            double m_c) {
  OrderEstimate e;
  const double d_coarse = m_a - m_b, d_fine = m_b - m_c;
  const double scale = std::max({std::fabs(m_a), std::fabs(m_b), std::fabs(m_c)});
  if (!std::isfinite(d_coarse) || !std::isfinite(d_fine)) {
    e.note = "non-finite value";
    return e;
  }
  if (std::fabs(d_fine) <= kRoundingFraction * scale || d_fine == 0.0) {
    e.note = "converged to rounding";
    return e;
  }
  if (d_coarse * d_fine <= 0.0) {
    e.note = "changes differ in sign: not in the asymptotic range";
    return e;
  }
  const double ratio = d_coarse / d_fine;
  const double r_ab = h_a / h_b, r_bc = h_b / h_c;
  double p = 0;
  if (std::fabs(r_ab - r_bc) <= 1e-12 * r_bc) {
    p = std::log(ratio) / std::log(r_bc);  // (C2)
  } else {
    // (C1) by bisection; as p → 0 its right-hand side tends to ln(h_a/h_b)/ln(h_b/h_c).
    double lo = 1e-6, hi = kMaxOrder;
    if (ratio < StepRatio(h_a, h_b, h_c, lo) || ratio > StepRatio(h_a, h_b, h_c, hi)) {
      e.note = "no order in (0, 20] fits the changes";
      return e;
    }
    for (int i = 0; i < 200 && hi - lo > 1e-12; ++i) {
      const double mid = 0.5 * (lo + hi);
      (StepRatio(h_a, h_b, h_c, mid) < ratio ? lo : hi) = mid;
    }
    p = 0.5 * (lo + hi);
  }
  if (!(p > 0.0 && p <= kMaxOrder)) {
    e.note = "no order in (0, 20] fits the changes";
    return e;
  }
  e.order = p;
  const double hb_p = std::pow(h_b, p), hc_p = std::pow(h_c, p);
  e.extrapolated = m_c + (m_c - m_b) * hc_p / (hb_p - hc_p);  // (C3)
  return e;
}

}  // namespace ahcsim::converge

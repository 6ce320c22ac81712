// Observed order of convergence and Richardson extrapolation from three step sizes
// (docs/convergence.md, eqs. C1-C3). With m(h) = m* + C·h^p + o(h^p):
//   (m_a − m_b) / (m_b − m_c) = (h_a^p − h_b^p) / (h_b^p − h_c^p)          (C1)
// which for a constant ratio r = h_a/h_b = h_b/h_c is p = log_r((m_a − m_b)/(m_b − m_c)) (C2),
// and m* ≈ m_c + (m_c − m_b)·h_c^p / (h_b^p − h_c^p)                       (C3).
#pragma once

#include <optional>
#include <string>

namespace ahcsim::converge {

struct OrderEstimate {
  std::optional<double> order;         // p; empty when it cannot be estimated
  std::optional<double> extrapolated;  // m*, with p
  std::string note;                    // why there is no order ("" when there is one)
};

// h_a > h_b > h_c > 0 with their metric values. No order when the two changes differ in sign
// (not in the asymptotic range), when the finer change is at rounding level of the value, or
// when (C1) has no root in (0, 20].
OrderEstimate EstimateOrder(double h_a, double h_b, double h_c, double m_a, double m_b, double m_c);

}  // namespace ahcsim::converge

#include "plugins/hydraulic/control/spool_response.h"

#include <cmath>

namespace ahcsim {

void SpoolStepResponse(double w, double z, double t, double* x, double* v) {
  if (z < 1.0) {
    const double wd = w * std::sqrt(1.0 - z * z);
    const double e = std::exp(-z * w * t);
    *x = 1.0 - e * (std::cos(wd * t) + z * w / wd * std::sin(wd * t));
    *v = e * w * w / wd * std::sin(wd * t);
  } else if (z == 1.0) {
    const double e = std::exp(-w * t);
    *x = 1.0 - e * (1.0 + w * t);
    *v = e * w * w * t;
  } else {
    const double r = w * std::sqrt(z * z - 1.0);
    const double s1 = -z * w + r, s2 = -z * w - r;  // real poles
    *x = 1.0 + (s2 * std::exp(s1 * t) - s1 * std::exp(s2 * t)) / (s1 - s2);
    *v = s1 * s2 * (std::exp(s1 * t) - std::exp(s2 * t)) / (s1 - s2);
  }
}

void AdvanceSpool(double w, double z, double u, double dt, double* x, double* v) {
  double xs, vs;
  SpoolStepResponse(w, z, dt, &xs, &vs);
  const double e = *x - u, ev = *v;
  *x = u + (1.0 - xs) * e + vs / (w * w) * ev;
  *v = -vs * e + (1.0 - xs - 2.0 * z * vs / w) * ev;
}

}  // namespace ahcsim

// Test-only writers of an RaoTable in the formats ahcsim reads (docs/vessel.md, "RAO file
// formats"), written from the formats' documentation: the inverse of the readers' conversions.
// Used by tests/vessel/rao_formats_test.cc and tests/app/rao_formats_cli_test.cc.
#pragma once

#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <functional>
#include <numbers>
#include <string>

#include "vessel/rao.h"

namespace ahcsim::test {

constexpr double kPi = std::numbers::pi;
constexpr double kDegPerRad = 180.0 / kPi;

inline std::string Printf(const char* format, auto... args) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, format, args...);
  return buffer;
}

inline bool IsRotation(Dof d) {
  return d >= Dof::kRoll;
}

// ---- writers (the test's own, from the formats' documentation) ------------------------------

// WAMIT .4: PER BETA I MOD PHA RE IM, rotations times ULEN; headings filtered by keep.
inline std::string WriteWamit4(
    const RaoTable& t, double ulen_m, int iperout,
    const std::function<bool(double)>& keep = [](double) { return true; }) {
  std::string out;
  for (const RaoNode& n : t.Nodes()) {
    if (!keep(n.heading_deg)) continue;
    const std::complex<double> x = IsRotation(n.dof) ? n.value * ulen_m : n.value;
    const double per = iperout == 1 ? 2.0 * kPi / n.omega_rad_per_s : n.omega_rad_per_s;
    out += Printf("%.17g %.17g %d %.17g %.17g %.17g %.17g\n", per, n.heading_deg,
                  static_cast<int>(n.dof) + 1, std::abs(x), std::arg(x) * kDegPerRad, x.real(),
                  x.imag());
  }
  return out;
}

struct OrcaFlexStyle {
  bool degrees = true;            // RAOResponseUnits
  std::string by = "period (s)";  // WavesReferredToBy
  bool lags = true;
  bool phase_degrees = true;
  std::string relative_to = "crest";
  bool roll_starboard_up = false;  // RollPositiveStarboard: up flips roll
  std::array<double, 3> rao_origin{0, 0, 0};
  std::array<double, 3> phase_origin{0, 0, 0};  // the RAO origin when phase_origin_tilde
  bool phase_origin_tilde = true;
};

// OrcaFlex vessel type with the table's RAOs in the given conventions: the inverse of the
// reader's conversions (a round trip; the physical anchors below check the conventions).
inline std::string WriteOrcaFlex(const RaoTable& t, const OrcaFlexStyle& s) {
  const double rel = s.relative_to == "crest"                ? 0.0
                     : s.relative_to == "trough"             ? kPi
                     : s.relative_to == "zero down-crossing" ? kPi / 2
                                                             : 1.5 * kPi;
  std::string y = "VesselTypes:\n  - Name: generic\n";
  y += std::string("    RAOResponseUnits: ") + (s.degrees ? "degrees" : "radians") + "\n";
  y += "    RAOWaveUnit: amplitude\n    WavesReferredToBy: " + s.by + "\n";
  y += std::string("    RAOPhaseConvention: ") + (s.lags ? "lags" : "leads") + "\n";
  y += std::string("    RAOPhaseUnitsConvention: ") + (s.phase_degrees ? "degrees" : "radians") +
       "\n";
  y += "    RAOPhaseRelativeToConvention: " + s.relative_to + "\n";
  y += std::string("    RollPositiveStarboard: ") + (s.roll_starboard_up ? "up" : "down") + "\n";
  y += "    Draughts:\n      - Name: operating\n        DisplacementRAOs:\n";
  y += Printf("          RAOOrigin: [%.17g, %.17g, %.17g]\n", s.rao_origin[0], s.rao_origin[1],
              s.rao_origin[2]);
  const std::array<double, 3> q = s.phase_origin_tilde ? s.rao_origin : s.phase_origin;
  y += s.phase_origin_tilde ? "          PhaseOrigin: [~, ~, ~]\n"
                            : Printf("          PhaseOrigin: [%.17g, %.17g, ~]\n", q[0], q[1]);
  y += "          RAOs:\n";
  const auto omegas = t.omegas_rad_per_s();
  const auto headings = t.headings_deg();
  for (std::size_t j = 0; j < headings.size(); ++j) {
    y += Printf("            - RAODirection: %.17g\n", headings[j]);
    y += "              RAOPeriodOrFrequency, RAOSurgeAmp, RAOSurgePhase, RAOSwayAmp, "
         "RAOSwayPhase, RAOHeaveAmp, RAOHeavePhase, RAORollAmp, RAORollPhase, RAOPitchAmp, "
         "RAOPitchPhase, RAOYawAmp, RAOYawPhase:\n";
    const double b = headings[j] / kDegPerRad;
    for (std::size_t i = 0; i < omegas.size(); ++i) {
      const double w = omegas[i];
      std::array<std::complex<double>, kNumDof> h;
      for (int d = 0; d < kNumDof; ++d) h[d] = t.Node(static_cast<Dof>(d), i, j);
      // Motion at the RAO origin p: ξ_p = ξ_o + θ × p; phase relative to the wave at q.
      const auto& p = s.rao_origin;
      const auto r = h;
      h[0] += r[4] * p[2] - r[5] * p[1];
      h[1] += r[5] * p[0] - r[3] * p[2];
      h[2] += r[3] * p[1] - r[4] * p[0];
      const double k = w * w / 9.81;
      const auto shift = std::polar(1.0, k * (q[0] * std::cos(b) + q[1] * std::sin(b)));
      const double x = s.by == "period (s)"       ? 2 * kPi / w
                       : s.by == "frequency (Hz)" ? w / (2 * kPi)
                                                  : w;
      std::string row = Printf("                - [%.17g", x);
      for (int d = 0; d < kNumDof; ++d) {
        std::complex<double> v = h[d] * shift;
        if (d == 3 && s.roll_starboard_up) v = -v;
        const double unit = IsRotation(static_cast<Dof>(d)) && s.degrees ? kDegPerRad : 1.0;
        const double lag = -std::arg(v);
        double phase = (s.lags ? lag - rel : -(lag - rel));
        if (s.phase_degrees) phase *= kDegPerRad;
        row += Printf(", %.17g, %.17g", std::abs(v) * unit, phase);
      }
      y += row + "]\n";
    }
  }
  return y;
}

}  // namespace ahcsim::test

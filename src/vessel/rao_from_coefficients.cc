#include "vessel/rao_from_coefficients.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>

#include "io/errors.h"
#include "vessel/rao_format_util.h"

namespace ahcsim {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
using Complex6 = Eigen::Matrix<std::complex<double>, kNumDof, kNumDof>;

bool IsRotation(int dof) {
  return dof >= static_cast<int>(Dof::kRoll);
}

// One numeric line of a WAMIT file: the numbers, or a ConfigError naming the line and field.
std::vector<double> Numbers(std::string_view line, const RaoFieldError& error,
                            std::initializer_list<std::size_t> counts, std::string_view layout) {
  const std::vector<std::string_view> tokens = Tokens(line);
  if (std::find(counts.begin(), counts.end(), tokens.size()) == counts.end()) {
    error.Throw("expected the fields " + std::string(layout) + ", got " +
                std::to_string(tokens.size()));
  }
  std::vector<double> v;
  for (std::string_view t : tokens) {
    const std::optional<double> x = FortranNumber(t);
    if (!x) error.Throw(RaoQuoted(t) + " is not a number");
    if (!std::isfinite(*x)) error.Throw(std::string(t) + " must be finite");
    v.push_back(*x);
  }
  return v;
}

int Mode(double value, std::string_view field, const RaoFieldError& error) {
  if (value != std::floor(value) || value < 1.0 || value > 6.0) {
    error.Throw(field, RaoNum(value) + " must be a mode 1..6 (one body)");
  }
  return static_cast<int>(value) - 1;
}

int RotationCount(int i, int j) {
  return (IsRotation(i) ? 1 : 0) + (IsRotation(j) ? 1 : 0);
}

// The ω of a positive WAMIT period-column value.
double OmegaOf(double per, const WamitCoefficientOptions& o) {
  return o.iperout == 1 ? kTwoPi / per : per;
}

std::size_t IndexOf(const std::vector<double>& sorted, double v) {
  return static_cast<std::size_t>(std::lower_bound(sorted.begin(), sorted.end(), v) -
                                  sorted.begin());
}

// The .1 file: per frequency, A and B; PER = 0 and PER = −1 carry the ω → 0 and ω → ∞ limits
// of A. Fills c's frequencies (ascending), added mass, damping and the two limits.
void ReadRadiation(const std::string& path_1, const WamitCoefficientOptions& o,
                   HydroCoefficients& c) {
  const double rho = o.water_density_kg_per_m3, L = o.ulen_m;
  std::map<double, std::pair<Matrix6, Matrix6>> per_omega;
  ForEachLine(ReadRaoFile(path_1), [&](int line_number, std::string_view line) {
    if (Tokens(line).empty()) return;
    const RaoFieldError error(path_1, line_number);
    const std::vector<double> v = Numbers(line, error, {4, 5}, "PER I J A B (A only at PER 0, -1)");
    const int i = Mode(v[1], "I", error), j = Mode(v[2], "J", error);
    const double scale = rho * std::pow(L, 3 + RotationCount(i, j));
    if (v[0] == 0.0 || v[0] == -1.0) {
      Matrix6& limit = v[0] == 0.0 ? c.added_mass_zero_frequency : c.added_mass_infinite_frequency;
      (v[0] == 0.0 ? c.has_zero_frequency : c.has_infinite_frequency) = true;
      limit[i][j] = v[3] * scale;
      return;
    }
    if (!(v[0] > 0.0)) {
      error.Throw("PER", RaoNum(v[0]) +
                             " must be > 0, or 0 / -1 (the zero- and infinite-"
                             "frequency limits)");
    }
    if (v.size() != 5) error.Throw("B", "missing (PER > 0 rows give PER I J A B)");
    const double omega = OmegaOf(v[0], o);
    auto& [a, b] = per_omega[omega];
    a[i][j] = v[3] * scale;
    b[i][j] = v[4] * scale * omega;
  });
  if (per_omega.empty()) throw ConfigError(path_1 + ": no rows with PER > 0");
  for (const auto& [omega, ab] : per_omega) {
    c.omegas_rad_per_s.push_back(omega);
    c.added_mass.push_back(ab.first);
    c.damping.push_back(ab.second);
  }
}

// The .hst file: C̄_ij, dimensional in c.stiffness.
void ReadHydrostatics(const std::string& path_hst, const WamitCoefficientOptions& o,
                      HydroCoefficients& c) {
  const double rho = o.water_density_kg_per_m3, g = o.g_m_per_s2, L = o.ulen_m;
  ForEachLine(ReadRaoFile(path_hst), [&](int line_number, std::string_view line) {
    if (Tokens(line).empty()) return;
    const RaoFieldError error(path_hst, line_number);
    const std::vector<double> v = Numbers(line, error, {3}, "I J C");
    const int i = Mode(v[0], "I", error), j = Mode(v[1], "J", error);
    c.stiffness[i][j] = v[2] * rho * g * std::pow(L, 2 + RotationCount(i, j));
  });
}

// One excitation row of the .3 file, dimensional.
struct ExcitationRow {
  double omega_rad_per_s;
  double heading_deg;
  int dof;
  std::complex<double> value;
};

// The .3 file's rows, X̄_i per (PER, BETA), at the frequencies c already holds (from path_1);
// fills c.headings_deg (ascending, unique).
std::vector<ExcitationRow> ReadExcitationRows(const std::string& path_3, const std::string& path_1,
                                              const WamitCoefficientOptions& o,
                                              HydroCoefficients& c) {
  const double rho = o.water_density_kg_per_m3, g = o.g_m_per_s2, L = o.ulen_m;
  std::vector<ExcitationRow> rows;
  ForEachLine(ReadRaoFile(path_3), [&](int line_number, std::string_view line) {
    if (Tokens(line).empty()) return;
    const RaoFieldError error(path_3, line_number);
    const std::vector<double> v = Numbers(line, error, {7}, "PER BETA I MOD PHA RE IM");
    if (!(v[0] > 0.0)) error.Throw("PER", RaoNum(v[0]) + " must be > 0");
    const int i = Mode(v[2], "I", error);
    const double omega = OmegaOf(v[0], o);
    if (!std::binary_search(c.omegas_rad_per_s.begin(), c.omegas_rad_per_s.end(), omega)) {
      error.Throw("PER", RaoNum(v[0]) + " is not a period of " + path_1);
    }
    const double scale = rho * g * std::pow(L, IsRotation(i) ? 3 : 2);
    rows.push_back({omega, WrapHeading_deg(v[1]), i, std::complex<double>(v[5], v[6]) * scale});
    c.headings_deg.push_back(WrapHeading_deg(v[1]));
  });
  std::sort(c.headings_deg.begin(), c.headings_deg.end());
  c.headings_deg.erase(std::unique(c.headings_deg.begin(), c.headings_deg.end()),
                       c.headings_deg.end());
  if (c.headings_deg.empty()) throw ConfigError(path_3 + ": no excitation rows");
  return rows;
}

// Every ω of the .1 file at every heading, and no other: c.excitation from the rows.
void PlaceExcitation(const std::vector<ExcitationRow>& rows, const std::string& path_3,
                     const std::string& path_1, HydroCoefficients& c) {
  c.excitation.assign(c.omegas_rad_per_s.size(),
                      std::vector<std::array<std::complex<double>, kNumDof>>(
                          c.headings_deg.size(), std::array<std::complex<double>, kNumDof>{}));
  std::vector<std::vector<bool>> seen(c.omegas_rad_per_s.size(),
                                      std::vector<bool>(c.headings_deg.size(), false));
  for (const ExcitationRow& row : rows) {
    const std::size_t w = IndexOf(c.omegas_rad_per_s, row.omega_rad_per_s);
    const std::size_t h = IndexOf(c.headings_deg, row.heading_deg);
    c.excitation[w][h][row.dof] = row.value;
    seen[w][h] = true;
  }
  for (std::size_t w = 0; w < seen.size(); ++w) {
    for (std::size_t h = 0; h < seen[w].size(); ++h) {
      if (!seen[w][h]) {
        throw ConfigError(path_3 + ": no excitation for omega " + RaoNum(c.omegas_rad_per_s[w]) +
                          " rad/s at BETA " + RaoNum(c.headings_deg[h]) + " deg (every period of " +
                          path_1 + " at every heading)");
      }
    }
  }
}

}  // namespace

RaoTable SolveRaos(const HydroCoefficients& c, const Matrix6& mass,
                   double extra_roll_damping_N_m_s_per_rad, const std::string& source_name) {
  std::vector<RaoNode> nodes;
  const std::complex<double> i_unit(0.0, 1.0);
  for (std::size_t w = 0; w < c.omegas_rad_per_s.size(); ++w) {
    const double omega = c.omegas_rad_per_s[w];
    Complex6 z;
    for (int r = 0; r < kNumDof; ++r) {
      for (int k = 0; k < kNumDof; ++k) {
        double b = c.damping[w][r][k];
        if (r == k && r == static_cast<int>(Dof::kRoll)) b += extra_roll_damping_N_m_s_per_rad;
        z(r, k) = -omega * omega * (mass[r][k] + c.added_mass[w][r][k]) +
                  static_cast<double>(c.time_sign) * i_unit * omega * b + c.stiffness[r][k];
      }
    }
    const Eigen::FullPivLU<Complex6> lu(z);
    if (!lu.isInvertible()) {
      throw ConfigError(source_name + ": the equation of motion is singular at omega " +
                        RaoNum(omega) + " rad/s (check the mass matrix and the coefficients)");
    }
    for (std::size_t h = 0; h < c.headings_deg.size(); ++h) {
      Eigen::Matrix<std::complex<double>, kNumDof, 1> f;
      for (int d = 0; d < kNumDof; ++d) f(d) = c.excitation[w][h][d];
      const Eigen::Matrix<std::complex<double>, kNumDof, 1> xi = lu.solve(f);
      for (int d = 0; d < kNumDof; ++d) {
        // e^{−iωt} codes: Re(X e^{−iωt}) = Re(conj(X) e^{+iωt}).
        const std::complex<double> h_d = c.time_sign > 0 ? xi(d) : std::conj(xi(d));
        nodes.push_back({omega, c.headings_deg[h], static_cast<Dof>(d), h_d, 0});
      }
    }
  }
  return RaoTable::FromNodes(nodes, source_name);
}

Matrix6 LoadMassMatrix(const std::string& path) {
  const std::string text = ReadRaoFile(path, "mass matrix", "a mass matrix file");
  Matrix6 m{};
  int row = 0;
  ForEachLine(text, [&](int line_number, std::string_view line) {
    const std::size_t hash = line.find('#');
    const std::string_view body = line.substr(0, hash);
    if (Tokens(body).empty()) return;
    const RaoFieldError error(path, line_number);
    if (row == kNumDof) error.Throw("more than 6 rows (a 6 x 6 mass matrix)");
    const std::vector<double> v = Numbers(body, error, {6}, "M_i1 .. M_i6 (kg, kg m, kg m^2)");
    for (int k = 0; k < kNumDof; ++k) m[row][k] = v[k];
    ++row;
  });
  if (row != kNumDof) {
    throw ConfigError(path + ": " + std::to_string(row) + " rows, expected 6 (a 6 x 6 matrix)");
  }
  double largest = 0.0;
  for (const auto& r : m)
    for (double x : r) largest = std::max(largest, std::abs(x));
  Eigen::Matrix<double, kNumDof, kNumDof> e;
  for (int r = 0; r < kNumDof; ++r) {
    for (int k = 0; k < kNumDof; ++k) {
      if (std::abs(m[r][k] - m[k][r]) > 1e-9 * largest) {
        throw ConfigError(path + ": not symmetric: M" + std::to_string(r + 1) +
                          std::to_string(k + 1) + " = " + RaoNum(m[r][k]) + " but M" +
                          std::to_string(k + 1) + std::to_string(r + 1) + " = " + RaoNum(m[k][r]));
      }
      e(r, k) = m[r][k];
    }
  }
  if (Eigen::LLT<Eigen::Matrix<double, kNumDof, kNumDof>>(e).info() != Eigen::Success) {
    throw ConfigError(path + ": not positive definite (a rigid body's mass matrix must be)");
  }
  return m;
}

HydroCoefficients ReadWamitCoefficients(const std::string& path_1,
                                        const WamitCoefficientOptions& o) {
  if (o.iperout != 1 && o.iperout != 2) {
    throw ConfigError(path_1 + ": IPEROUT " + std::to_string(o.iperout) +
                      " is not read: set vessel.wamit_iperout to 1 (period in s) or 2 "
                      "(frequency in rad/s)");
  }
  const std::filesystem::path stem = std::filesystem::path(path_1).replace_extension();
  const std::string path_3 = stem.string() + ".3", path_hst = stem.string() + ".hst";
  HydroCoefficients c;
  c.time_sign = +1;
  ReadRadiation(path_1, o, c);
  ReadHydrostatics(path_hst, o, c);
  PlaceExcitation(ReadExcitationRows(path_3, path_1, o, c), path_3, path_1, c);
  return c;
}

}  // namespace ahcsim

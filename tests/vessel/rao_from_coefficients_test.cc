// RAOs solved from hydrodynamic coefficients (docs/vessel.md, "RAOs from coefficients"): a
// heave-and-roll floating box with given A, B, C and F, written as WAMIT .1/.3/.hst files by the
// test, must reproduce the 1-DOF RAO formula to 1e-9, including the resonance; the e^{−iωt}
// path gives the same motion; the mass matrix is checked.
#include "vessel/rao_from_coefficients.h"

#include <gtest/gtest.h>
#include <netcdf.h>
#include <unistd.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "plugin/registry.h"
#include "vessel/rao_formats.h"

namespace ahcsim {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = std::numbers::pi;
constexpr double kRho = 1025.0, kG = 9.81, kUlen = 2.0;

// The box: 100 × 22 × 6.5 m, heave and roll with given coefficients, other DOFs free.
constexpr double kMass_kg = 14.65e6;
constexpr double kRollInertia_kg_m2 = 14.65e6 * 8.8 * 8.8;
constexpr double kC33_N_per_m = 22.66e6;  // ρ g L B
constexpr double kA33_kg = 12.0e6;        // constant, so ω_n is exact
constexpr double kC44_N_m_per_rad = 3.2e8;
const double kHeaveOmegaN = std::sqrt(kC33_N_per_m / (kMass_kg + kA33_kg));

double B33(double omega) {
  return 2.0e6 * omega;
}
double A44(double omega) {
  return 1.0e8 / (1.0 + omega);
}
double B44(double omega) {
  return 3.0e6 * omega * omega;
}
std::complex<double> F3(double omega, double beta_deg) {
  const double k = omega * omega / kG;
  return kC33_N_per_m * std::exp(-k * 6.5) * std::polar(1.0, 0.1 * std::cos(beta_deg * kPi / 180));
}
std::complex<double> F4(double omega, double beta_deg) {
  return std::complex<double>(0.0, -1.0e7 * omega * std::sin(beta_deg * kPi / 180));
}

std::vector<double> Omegas() {
  std::vector<double> w;
  for (double x = 0.3; x < 1.6; x += 0.1) w.push_back(x);
  w.push_back(kHeaveOmegaN);
  return w;
}
constexpr std::array<double, 4> kHeadings = {0, 90, 180, 270};

std::string Printf(const char* format, auto... args) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, format, args...);
  return buffer;
}

// The test's files live in one folder per process, removed when the binary exits.
const fs::path& TempDir() {
  static const struct Dir {
    fs::path path = fs::temp_directory_path() / ("ahcsim_coeff_" + std::to_string(::getpid()));
    Dir() { fs::create_directories(path); }
    ~Dir() { fs::remove_all(path); }
  } dir;
  return dir.path;
}

// The WAMIT files of the box, nondimensionalised as WAMIT does (ULEN 2 m): returns the .1 path.
fs::path WriteWamitBox(const std::string& name) {
  const fs::path stem = TempDir() / name;
  std::ofstream one(stem.string() + ".1"), three(stem.string() + ".3"), hst(stem.string() + ".hst");
  // The zero- and infinite-frequency limits first, as WAMIT writes them (A only).
  one << Printf("%.17g 3 3 %.17g\n", 0.0, 1.3 * kA33_kg / (kRho * std::pow(kUlen, 3)));
  one << Printf("%.17g 3 3 %.17g\n", -1.0, 0.8 * kA33_kg / (kRho * std::pow(kUlen, 3)));
  for (double w : Omegas()) {
    const double per = 2 * kPi / w;
    one << Printf("%.17g 3 3 %.17g %.17g\n", per, kA33_kg / (kRho * std::pow(kUlen, 3)),
                  B33(w) / (kRho * w * std::pow(kUlen, 3)));
    one << Printf("%.17g 4 4 %.17g %.17g\n", per, A44(w) / (kRho * std::pow(kUlen, 5)),
                  B44(w) / (kRho * w * std::pow(kUlen, 5)));
    for (double beta : kHeadings) {
      const std::complex<double> f3 = F3(w, beta) / (kRho * kG * kUlen * kUlen);
      const std::complex<double> f4 = F4(w, beta) / (kRho * kG * std::pow(kUlen, 3));
      for (int mode = 1; mode <= 6; ++mode) {
        const std::complex<double> x = mode == 3 ? f3 : mode == 4 ? f4 : 0.0;
        three << Printf("%.17g %.17g %d %.17g %.17g %.17g %.17g\n", per, beta, mode, std::abs(x),
                        std::arg(x) * 180 / kPi, x.real(), x.imag());
      }
    }
  }
  hst << Printf("3 3 %.17g\n", kC33_N_per_m / (kRho * kG * kUlen * kUlen));
  hst << Printf("4 4 %.17g\n", kC44_N_m_per_rad / (kRho * kG * std::pow(kUlen, 4)));
  return stem.string() + ".1";
}

Matrix6 BoxMass() {
  Matrix6 m{};
  for (int d = 0; d < 3; ++d) m[d][d] = kMass_kg;
  m[3][3] = kRollInertia_kg_m2;
  m[4][4] = kMass_kg * 25.0 * 25.0;
  m[5][5] = kMass_kg * 26.0 * 26.0;
  return m;
}

fs::path WriteMass(const std::string& name, const Matrix6& m) {
  const fs::path p = TempDir() / (name + ".txt");
  std::ofstream out(p);
  out << "# 6 x 6 mass matrix\n";
  for (const auto& row : m) {
    for (double x : row) out << Printf("%.17g ", x);
    out << "\n";
  }
  return p;
}

RaoImportOptions BoxOptions() {
  RaoImportOptions o;
  o.wamit_ulen_m = kUlen;
  o.water_density_kg_per_m3 = kRho;
  o.mass_matrix_file = WriteMass("box", BoxMass()).string();
  return o;
}

// The 1-DOF formula H = F / (C − ω²(M + A) + iωB) (e^{+iωt}).
std::complex<double> OneDof(double omega, double m, double a, double b, double c,
                            std::complex<double> f) {
  return f / std::complex<double>(c - omega * omega * (m + a), omega * b);
}

// Tolerance 1e-9 relative: the files carry 17 digits and the 6 × 6 LU of a diagonal system
// adds only round-off; a wrong sign of the damping term or of the scaling exponents is O(1).
TEST(RaoFromCoefficients, HeaveAndRollBoxReproduceTheOneDofFormulaIncludingResonance) {
  const fs::path one = WriteWamitBox("box");
  const RaoTable t = LoadRaoTable(one.string(), BoxOptions());
  ASSERT_EQ(t.omegas_rad_per_s().size(), Omegas().size());  // PER 0 and −1 are not frequencies
  for (std::size_t i = 0; i < t.omegas_rad_per_s().size(); ++i) {
    const double w = t.omegas_rad_per_s()[i];
    for (std::size_t j = 0; j < t.headings_deg().size(); ++j) {
      const double beta = t.headings_deg()[j];
      const auto heave = OneDof(w, kMass_kg, kA33_kg, B33(w), kC33_N_per_m, F3(w, beta));
      const auto roll =
          OneDof(w, kRollInertia_kg_m2, A44(w), B44(w), kC44_N_m_per_rad, F4(w, beta));
      EXPECT_LE(std::abs(t.Node(Dof::kHeave, i, j) - heave), 1e-9 * std::abs(heave)) << w;
      EXPECT_LE(std::abs(t.Node(Dof::kRoll, i, j) - roll), 1e-9 * std::abs(roll) + 1e-15) << w;
      EXPECT_EQ(t.Node(Dof::kSurge, i, j), 0.0);
      EXPECT_EQ(t.Node(Dof::kPitch, i, j), 0.0);
    }
  }
  // At ω_n = √(C33/(M33 + A33)) the stiffness and inertia cancel: H/F = 1/(iωB), −90°.
  const auto& omegas = t.omegas_rad_per_s();
  const std::size_t n = static_cast<std::size_t>(
      std::find_if(omegas.begin(), omegas.end(),
                   [](double w) { return std::abs(w - kHeaveOmegaN) < 1e-12; }) -
      omegas.begin());
  ASSERT_LT(n, omegas.size());
  const std::complex<double> ratio = t.Node(Dof::kHeave, n, 0) / F3(omegas[n], 0.0);
  EXPECT_NEAR(std::arg(ratio), -kPi / 2, 1e-9);
  EXPECT_NEAR(std::abs(ratio), 1.0 / (kHeaveOmegaN * B33(kHeaveOmegaN)), 1e-9 * std::abs(ratio));
  // Long waves: heave → F3/C33 = e^{−kT} ≈ 1 at 0° and roll stiffness-dominated.
  EXPECT_NEAR(std::abs(t.Node(Dof::kHeave, 0, 0)), 1.06, 0.05);
}

TEST(RaoFromCoefficients, ZeroAndInfiniteFrequencyRowsAreTheLimits) {
  WamitCoefficientOptions o;
  o.ulen_m = kUlen;
  o.water_density_kg_per_m3 = kRho;
  const HydroCoefficients c = ReadWamitCoefficients(WriteWamitBox("limits").string(), o);
  ASSERT_TRUE(c.has_zero_frequency && c.has_infinite_frequency);
  EXPECT_NEAR(c.added_mass_zero_frequency[2][2], 1.3 * kA33_kg, 1e-6);
  EXPECT_NEAR(c.added_mass_infinite_frequency[2][2], 0.8 * kA33_kg, 1e-6);
  EXPECT_EQ(c.omegas_rad_per_s.size(), Omegas().size());
}

// The same box in Capytaine's e^{−iωt}: F_c = conj(F), and (1) with −iωB. The motion must be the
// same physical motion, so H (in ahcsim's e^{+iωt}) must equal the WAMIT path's.
TEST(RaoFromCoefficients, MinusIOmegaTimeConventionGivesTheSameMotion) {
  WamitCoefficientOptions o;
  o.ulen_m = kUlen;
  o.water_density_kg_per_m3 = kRho;
  HydroCoefficients c = ReadWamitCoefficients(WriteWamitBox("capy").string(), o);
  const RaoTable plus = SolveRaos(c, BoxMass(), 0.0, "plus");
  c.time_sign = -1;
  for (auto& per_heading : c.excitation)
    for (auto& f : per_heading)
      for (auto& v : f) v = std::conj(v);
  const RaoTable minus = SolveRaos(c, BoxMass(), 0.0, "minus");
  for (const RaoNode& n : plus.Nodes()) {
    const auto& w = plus.omegas_rad_per_s();
    const auto& h = plus.headings_deg();
    const std::size_t i = std::find(w.begin(), w.end(), n.omega_rad_per_s) - w.begin();
    const std::size_t j = std::find(h.begin(), h.end(), n.heading_deg) - h.begin();
    EXPECT_LE(std::abs(minus.Node(n.dof, i, j) - n.value), 1e-12 * (std::abs(n.value) + 1e-12));
  }
  // The wrong sign (+iωB with e^{−iωt} data) would give a different motion: guard the test.
  c.time_sign = +1;
  const RaoTable wrong = SolveRaos(c, BoxMass(), 0.0, "wrong");
  EXPECT_GT(std::abs(wrong.Node(Dof::kHeave, 5, 0) - plus.Node(Dof::kHeave, 5, 0)),
            0.1 * std::abs(plus.Node(Dof::kHeave, 5, 0)));
}

TEST(RaoFromCoefficients, ExtraRollDampingAddsToB44) {
  RaoImportOptions o = BoxOptions();
  o.extra_roll_damping_N_m_s_per_rad = 5.0e7;
  const RaoTable t = LoadRaoTable(WriteWamitBox("roll").string(), o);
  for (std::size_t i = 0; i < t.omegas_rad_per_s().size(); ++i) {
    const double w = t.omegas_rad_per_s()[i];
    const auto roll =
        OneDof(w, kRollInertia_kg_m2, A44(w), B44(w) + 5.0e7, kC44_N_m_per_rad, F4(w, 90.0));
    EXPECT_LE(std::abs(t.Node(Dof::kRoll, i, 1) - roll), 1e-9 * std::abs(roll)) << w;
  }
}

std::string MassError(const std::string& name, const std::string& text) {
  const fs::path p = TempDir() / name;
  std::ofstream(p) << text;
  try {
    LoadMassMatrix(p.string());
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind(p.string(), 0), 0u) << m;
    return m.substr(p.string().size());
  }
  ADD_FAILURE() << name << " accepted";
  return "";
}

TEST(RaoFromCoefficients, MassMatrixMustBeSixBySixSymmetricPositiveDefinite) {
  std::string diag;
  for (int r = 0; r < 6; ++r) {
    for (int k = 0; k < 6; ++k) diag += r == k ? "1e6 " : "0 ";
    diag += "\n";
  }
  EXPECT_EQ(MassError("rows.txt", "1 0 0 0 0 0\n"), ": 1 rows, expected 6 (a 6 x 6 matrix)");
  EXPECT_EQ(MassError("short.txt", "1 0 0\n"),
            ":1: expected the fields M_i1 .. M_i6 (kg, kg m, kg m^2), got 3");
  std::string asym = diag;
  asym.replace(asym.find("0 "), 2, "5 ");
  EXPECT_EQ(MassError("asym.txt", asym), ": not symmetric: M12 = 5 but M21 = 0");
  std::string negative = diag;
  negative.replace(0, 3, "-1e6");
  EXPECT_EQ(MassError("neg.txt", negative),
            ": not positive definite (a rigid body's mass matrix must be)");
  EXPECT_EQ(MassError("nan.txt", "nan" + diag.substr(3)), ":1: nan must be finite");

  RaoImportOptions o = BoxOptions();
  o.mass_matrix_file.clear();
  const std::string one = WriteWamitBox("nomass").string();
  try {
    LoadRaoTable(one, o);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              one +
                  ": RAOs from hydrodynamic coefficients need the vessel's mass matrix: set "
                  "vessel.mass_matrix_file (6 x 6, kg, kg m, kg m^2, about the reference point)");
  }
}

// ---- Capytaine: the same box as a NetCDF dataset written through the NetCDF library ----------

void Check(int status) {
  ASSERT_EQ(status, NC_NOERR) << nc_strerror(status);
}

// Capytaine's layout after separate_complex_values: DOFs as string coordinates, here in
// alphabetical order (as Capytaine may reorder them), forces in e^{−iωt} (conj of WAMIT's),
// the excitation split into diffraction and Froude–Krylov parts, wave_direction in radians.
fs::path WriteCapytaineBox(const std::string& name) {
  const fs::path p = TempDir() / (name + ".nc");
  const std::vector<double> omegas = [] {
    std::vector<double> w = Omegas();
    std::sort(w.begin(), w.end());
    return w;
  }();
  const std::array<const char*, 6> dofs = {"Heave", "Pitch", "Roll", "Surge", "Sway", "Yaw"};
  const std::array<int, 6> ahcsim_of = {2, 4, 3, 0, 1, 5};
  int nc = 0;
  nc_create(p.c_str(), NC_NETCDF4 | NC_CLOBBER, &nc);
  int d_w, d_b, d_r, d_i, d_c;
  nc_def_dim(nc, "omega", omegas.size(), &d_w);
  nc_def_dim(nc, "wave_direction", kHeadings.size(), &d_b);
  nc_def_dim(nc, "radiating_dof", 6, &d_r);
  nc_def_dim(nc, "influenced_dof", 6, &d_i);
  nc_def_dim(nc, "complex", 2, &d_c);
  int v_w, v_b, v_r, v_i, v_a, v_bb, v_k, v_fd, v_fk;
  nc_def_var(nc, "omega", NC_DOUBLE, 1, &d_w, &v_w);
  nc_def_var(nc, "wave_direction", NC_DOUBLE, 1, &d_b, &v_b);
  nc_def_var(nc, "radiating_dof", NC_STRING, 1, &d_r, &v_r);
  nc_def_var(nc, "influenced_dof", NC_STRING, 1, &d_i, &v_i);
  const int amd[3] = {d_w, d_r, d_i};
  nc_def_var(nc, "added_mass", NC_DOUBLE, 3, amd, &v_a);
  nc_def_var(nc, "radiation_damping", NC_DOUBLE, 3, amd, &v_bb);
  const int kd[2] = {d_i, d_r};
  nc_def_var(nc, "hydrostatic_stiffness", NC_DOUBLE, 2, kd, &v_k);
  const int fd[4] = {d_w, d_b, d_i, d_c};
  nc_def_var(nc, "diffraction_force", NC_DOUBLE, 4, fd, &v_fd);
  nc_def_var(nc, "Froude_Krylov_force", NC_DOUBLE, 4, fd, &v_fk);
  nc_enddef(nc);
  nc_put_var_double(nc, v_w, omegas.data());
  std::vector<double> beta_rad;
  for (double b : kHeadings) beta_rad.push_back(b * kPi / 180);
  nc_put_var_double(nc, v_b, beta_rad.data());
  std::vector<const char*> names(dofs.begin(), dofs.end());
  nc_put_var_string(nc, v_r, names.data());
  nc_put_var_string(nc, v_i, names.data());
  std::vector<double> a, b, fdiff, ffk;
  for (double w : omegas) {
    for (int j = 0; j < 6; ++j) {
      for (int i = 0; i < 6; ++i) {
        const int r = ahcsim_of[j], c = ahcsim_of[i];
        const bool heave = r == 2 && c == 2, roll = r == 3 && c == 3;
        a.push_back(heave ? kA33_kg : roll ? A44(w) : 0.0);
        b.push_back(heave ? B33(w) : roll ? B44(w) : 0.0);
      }
    }
    for (double beta : kHeadings) {
      for (int i = 0; i < 6; ++i) {
        const int c = ahcsim_of[i];
        const std::complex<double> f = std::conj(c == 2 ? F3(w, beta) : c == 3 ? F4(w, beta) : 0.0);
        const std::complex<double> fk = 0.3 * f;  // any split: the sum is the excitation
        for (const auto& [vec, part] : {std::pair{&fdiff, f - fk}, std::pair{&ffk, fk}}) {
          vec->push_back(part.real());
          vec->push_back(part.imag());
        }
      }
    }
  }
  std::vector<double> k(36, 0.0);
  k[0 * 6 + 0] = kC33_N_per_m;      // Heave, Heave
  k[2 * 6 + 2] = kC44_N_m_per_rad;  // Roll, Roll
  nc_put_var_double(nc, v_a, a.data());
  nc_put_var_double(nc, v_bb, b.data());
  nc_put_var_double(nc, v_k, k.data());
  nc_put_var_double(nc, v_fd, fdiff.data());
  nc_put_var_double(nc, v_fk, ffk.data());
  Check(nc_close(nc));
  return p;
}

// Tolerance 1e-9 against the 1-DOF formula, as for WAMIT: the dataset holds doubles.
TEST(RaoFromCoefficients, CapytaineDatasetReproducesTheSameRaos) {
  const RaoTable capytaine = LoadRaoTable(WriteCapytaineBox("box").string(), BoxOptions());
  const RaoTable wamit = LoadRaoTable(WriteWamitBox("for_capytaine").string(), BoxOptions());
  ASSERT_EQ(capytaine.omegas_rad_per_s().size(), wamit.omegas_rad_per_s().size());
  for (std::size_t i = 0; i < capytaine.omegas_rad_per_s().size(); ++i) {
    const double w = capytaine.omegas_rad_per_s()[i];
    for (std::size_t j = 0; j < capytaine.headings_deg().size(); ++j) {
      const double beta = capytaine.headings_deg()[j];
      EXPECT_NEAR(beta, kHeadings[j], 1e-9);
      const auto heave = OneDof(w, kMass_kg, kA33_kg, B33(w), kC33_N_per_m, F3(w, beta));
      const auto roll =
          OneDof(w, kRollInertia_kg_m2, A44(w), B44(w), kC44_N_m_per_rad, F4(w, beta));
      EXPECT_LE(std::abs(capytaine.Node(Dof::kHeave, i, j) - heave), 1e-9 * std::abs(heave));
      EXPECT_LE(std::abs(capytaine.Node(Dof::kRoll, i, j) - roll), 1e-9 * std::abs(roll) + 1e-15);
      EXPECT_LE(std::abs(capytaine.Node(Dof::kHeave, i, j) - wamit.Node(Dof::kHeave, i, j)),
                1e-9 * std::abs(heave));
    }
  }
}

TEST(RaoFromCoefficients, CapytaineMissingVariableIsNamed) {
  const fs::path p = TempDir() / "empty.nc";
  int nc = 0, d = 0, v = 0;
  nc_create(p.c_str(), NC_NETCDF4 | NC_CLOBBER, &nc);
  nc_def_dim(nc, "omega", 1, &d);
  nc_def_var(nc, "omega", NC_DOUBLE, 1, &d, &v);
  nc_enddef(nc);
  const double w = 0.5;
  nc_put_var_double(nc, v, &w);
  nc_close(nc);
  try {
    LoadRaoTable(p.string(), BoxOptions());
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), p.string() + ": wave_direction: missing variable");
  }
}

}  // namespace
}  // namespace ahcsim

#include "vessel/rao_formats.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>
#include <system_error>
#include <tuple>
#include <vector>

#include "io/errors.h"
#include "vessel/rao_format_util.h"
#include "vessel/rao_from_coefficients.h"

namespace ahcsim {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr int kWamitColumns = 7;  // PER BETA I MOD PHA RE IM

std::string Extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

void CheckIperout(int iperout, const std::string& source_name) {
  if (iperout == 1 || iperout == 2) return;
  std::string what = iperout == 3   ? " (nondimensional infinite-depth wavenumber KL)"
                     : iperout == 4 ? " (nondimensional finite-depth wavenumber)"
                                    : "";
  throw ConfigError(source_name + ": IPEROUT " + std::to_string(iperout) + what +
                    " is not read: the period column must be IPEROUT 1 (period in s) or 2 "
                    "(frequency in rad/s); set vessel.wamit_iperout to 1 or 2, or re-run WAMIT "
                    "with one of them");
}

}  // namespace

// A Fortran number (E or D exponent) => double; nullopt if the token is not one.
std::optional<double> FortranNumber(std::string_view token) {
  std::string s(token);
  for (char& c : s) {
    if (c == 'D' || c == 'd') c = 'E';
  }
  double value = 0.0;
  const char* first = s.data();
  if (!s.empty() && s.front() == '+') ++first;
  const auto [end, ec] = std::from_chars(first, s.data() + s.size(), value);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return value;
}

std::vector<std::string_view> Tokens(std::string_view line) {
  std::vector<std::string_view> tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    const std::size_t start = i;
    while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i > start) tokens.push_back(line.substr(start, i - start));
  }
  return tokens;
}

std::string ReadRaoFile(const std::string& path, const std::string& what,
                        const std::string& expected) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw ConfigError(path + ": is a folder, expected " + expected);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot open " + what);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<RaoNode> MergeWrappedHeadings(std::vector<RaoNode> nodes, std::vector<bool> wrapped,
                                          const std::string& source_name) {
  std::map<std::tuple<double, double, int>, std::size_t> first_of;
  std::vector<RaoNode> merged;
  std::vector<bool> merged_wrapped;
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const RaoNode& r = nodes[k];
    const auto key = std::make_tuple(r.omega_rad_per_s, r.heading_deg, static_cast<int>(r.dof));
    const auto [it, inserted] = first_of.emplace(key, merged.size());
    if (!inserted && (wrapped[k] || merged_wrapped[it->second])) {
      const RaoNode& first = merged[it->second];
      const double scale = std::max({std::abs(first.value), std::abs(r.value), 1e-12});
      if (std::abs(first.value - r.value) > 1e-6 * scale) {
        RaoFieldError(source_name, r.line)
            .Throw("heading", "the same direction modulo 360 deg as line " +
                                  std::to_string(first.line) + " with a different RAO");
      }
      continue;  // e.g. 360° given as well as 0°: the same node
    }
    merged.push_back(r);
    merged_wrapped.push_back(wrapped[k]);
  }
  return merged;
}

double WrapHeading_deg(double heading_deg) {
  double h = std::fmod(heading_deg, 360.0);
  if (h < 0.0) h += 360.0;
  if (h >= 360.0) h -= 360.0;
  return h;
}

namespace {
void RequireMassMatrix(const std::string& path, const RaoImportOptions& options) {
  if (options.mass_matrix_file.empty()) {
    throw ConfigError(path +
                      ": RAOs from hydrodynamic coefficients need the vessel's mass matrix: set "
                      "vessel.mass_matrix_file (6 x 6, kg, kg m, kg m^2, about the reference "
                      "point)");
  }
}
}  // namespace

RaoTable RaosFromWamitCoefficients(const std::string& path_1, const RaoImportOptions& options) {
  RequireMassMatrix(path_1, options);
  WamitCoefficientOptions o;
  o.ulen_m = options.wamit_ulen_m;
  o.iperout = options.wamit_iperout;
  o.water_density_kg_per_m3 = options.water_density_kg_per_m3;
  o.g_m_per_s2 = options.g_m_per_s2;
  const HydroCoefficients c = ReadWamitCoefficients(path_1, o);
  return SolveRaos(c, LoadMassMatrix(options.mass_matrix_file),
                   options.extra_roll_damping_N_m_s_per_rad, path_1);
}

RaoTable RaosFromCapytaine(const std::string& path, const RaoImportOptions& options) {
  RequireMassMatrix(path, options);
  const HydroCoefficients c = ReadCapytaineDataset(path);
  return SolveRaos(c, LoadMassMatrix(options.mass_matrix_file),
                   options.extra_roll_damping_N_m_s_per_rad, path);
}

RaoFormat RaoFormatOf(const std::string& path, const std::string& format) {
  if (format == "csv") return RaoFormat::kCsv;
  if (format == "wamit4") return RaoFormat::kWamit4;
  if (format == "orcaflex_yaml") return RaoFormat::kOrcaFlexYaml;
  if (format == "wamit_coefficients") return RaoFormat::kWamitCoefficients;
  if (format == "capytaine_netcdf") return RaoFormat::kCapytaineNetcdf;
  if (format != "auto") {
    throw ConfigError("RAO format '" + format +
                      "' must be one of auto, csv, wamit4, orcaflex_yaml, wamit_coefficients, "
                      "capytaine_netcdf");
  }
  const std::string ext = Extension(path);
  if (ext == ".csv") return RaoFormat::kCsv;
  if (ext == ".4") return RaoFormat::kWamit4;
  if (ext == ".yml" || ext == ".yaml") return RaoFormat::kOrcaFlexYaml;
  if (ext == ".1") return RaoFormat::kWamitCoefficients;
  if (ext == ".nc") return RaoFormat::kCapytaineNetcdf;
  throw ConfigError(path + ": unknown RAO file extension '" + ext +
                    "' (.csv: ahcsim CSV, .4: WAMIT motions, .yml/.yaml: OrcaFlex vessel type, "
                    ".1: WAMIT coefficients, .nc: Capytaine dataset); set vessel.rao_format to "
                    "csv, wamit4, orcaflex_yaml, wamit_coefficients or capytaine_netcdf");
}

RaoTable LoadRaoTable(const std::string& path, const RaoImportOptions& options) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))  // before the extension: a folder has none
    throw ConfigError(path + ": is a folder, expected an RAO table (CSV file)");
  const RaoFormat format = RaoFormatOf(path, options.format);
  RaoTable table = [&] {
    switch (format) {
      case RaoFormat::kWamit4:
        return ParseWamit4(ReadRaoFile(path), path, options);
      case RaoFormat::kOrcaFlexYaml:
        return ParseOrcaFlexYaml(ReadRaoFile(path), path, options);
      case RaoFormat::kWamitCoefficients:
        return RaosFromWamitCoefficients(path, options);
      case RaoFormat::kCapytaineNetcdf:
        return RaosFromCapytaine(path, options);
      case RaoFormat::kCsv:
        break;
    }
    return RaoTable::Load(path);
  }();
  if (options.mirror_about_centreline) return table.MirroredAboutCentreline();
  const auto headings = table.headings_deg();
  if (format != RaoFormat::kCsv && headings.size() > 1 && headings.back() <= 180.0) {
    throw ConfigError(path + ": headings cover only " + RaoNum(headings.front()) + " to " +
                      RaoNum(headings.back()) +
                      " deg of [0, 360): set vessel.rao_mirror = true for a hull symmetric "
                      "about its centreline, or give the whole circle");
  }
  return table;
}

// WAMIT .4 (WAMIT User Manual, ch. 4 "numeric output files"): one row per period, heading and
// mode. WAMIT's time factor is e^{+iωt} and its phase is taken on the incident wave elevation
// at the body origin, as RaoTable's, so RE + i IM is H up to the ULEN scaling of the rotations.
RaoTable ParseWamit4(std::string_view text, const std::string& source_name,
                     const RaoImportOptions& options) {
  CheckIperout(options.wamit_iperout, source_name);
  if (!(options.wamit_ulen_m > 0.0) || !std::isfinite(options.wamit_ulen_m)) {
    throw ConfigError(source_name + ": ULEN " + RaoNum(options.wamit_ulen_m) +
                      " m must be finite and > 0 (vessel.wamit_ulen_m)");
  }
  std::vector<RaoNode> nodes;
  std::vector<bool> wrapped;
  ForEachLine(text, [&](int line_number, std::string_view line) {
    const std::vector<std::string_view> tokens = Tokens(line);
    if (tokens.empty()) return;
    const RaoFieldError error(source_name, line_number);
    if (tokens.size() != kWamitColumns) {
      error.Throw("expected 7 fields PER BETA I MOD PHA RE IM, got " +
                  std::to_string(tokens.size()));
    }
    static constexpr std::array<std::string_view, kWamitColumns> kNames = {
        "PER", "BETA", "I", "MOD", "PHA", "RE", "IM"};
    std::array<double, kWamitColumns> v{};
    for (int c = 0; c < kWamitColumns; ++c) {
      const std::optional<double> x = FortranNumber(tokens[c]);
      if (!x) error.Throw(kNames[c], RaoQuoted(tokens[c]) + " is not a number");
      if (!std::isfinite(*x)) error.Throw(kNames[c], std::string(tokens[c]) + " must be finite");
      v[c] = *x;
    }
    RaoNode node{};
    node.line = line_number;
    if (!(v[0] > 0.0)) {
      error.Throw("PER", RaoNum(v[0]) +
                             " must be > 0 (PER 0 and -1 are the zero- and infinite-frequency "
                             "limits, which have no motion RAO)");
    }
    node.omega_rad_per_s = options.wamit_iperout == 1 ? kTwoPi / v[0] : v[0];
    node.heading_deg = WrapHeading_deg(v[1]);
    wrapped.push_back(node.heading_deg != v[1]);
    const double mode = v[2];
    if (mode != std::floor(mode) || mode < 1.0 || mode > 6.0) {
      error.Throw("I", std::string(tokens[2]) +
                           " must be a mode 1..6 (surge, sway, heave, roll, pitch, yaw of one "
                           "body)");
    }
    node.dof = static_cast<Dof>(static_cast<int>(mode) - 1);
    if (!(v[3] >= 0.0)) error.Throw("MOD", RaoNum(v[3]) + " must be >= 0");
    const std::complex<double> value(v[5], v[6]);
    const std::complex<double> from_polar = std::polar(v[3], v[4] * std::numbers::pi / 180.0);
    // The columns are printed to about 6 digits: 0.5% of MOD (0.3°) allows for that.
    if (std::abs(from_polar - value) > 5e-3 * v[3] + 1e-6) {
      error.Throw("MOD " + RaoNum(v[3]) + " and PHA " + RaoNum(v[4]) + " deg disagree with RE " +
                  RaoNum(v[5]) + ", IM " + RaoNum(v[6]));
    }
    const bool rotation = node.dof >= Dof::kRoll;
    node.value = rotation ? value / options.wamit_ulen_m : value;
    nodes.push_back(node);
  });
  return RaoTable::FromNodes(
      MergeWrappedHeadings(std::move(nodes), std::move(wrapped), source_name), source_name);
}

}  // namespace ahcsim

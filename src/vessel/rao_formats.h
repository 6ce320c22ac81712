// RAO tables from the files hydrodynamic codes write (docs/vessel.md, "RAO file formats"):
// ahcsim's CSV, WAMIT's .4 motion file and an OrcaFlex vessel type's displacement RAOs in YAML.
// Every reader converts to RaoTable's conventions (vessel/rao.h): H in m/m and rad/m, phase a
// lead on the wave crest at the reference point, heading the direction the waves travel to in
// vessel axes (x bow, y port, z up).
#pragma once

#include <limits>
#include <string>
#include <string_view>

#include "vessel/rao.h"

namespace ahcsim {

enum class RaoFormat { kCsv, kWamit4, kOrcaFlexYaml, kWamitCoefficients, kCapytaineNetcdf };

struct RaoImportOptions {
  // "auto" (by extension: .csv, .4, .yml/.yaml, .1), "csv", "wamit4", "orcaflex_yaml" or
  // "wamit_coefficients" (.1 with .3 and .hst beside it: RAOs solved from the coefficients)
  // or "capytaine_netcdf" (.nc).
  std::string format = "auto";
  // WAMIT: the length ULEN the .4 file is nondimensionalised with (rotations by A/ULEN), and
  // its period column (IPEROUT: 1 period in s, 2 frequency in rad/s; 3 and 4 are refused).
  double wamit_ulen_m = 1.0;
  int wamit_iperout = 1;
  // Complete a 0–180° table by mirroring about the vessel's x–z plane (symmetric hull).
  bool mirror_about_centreline = false;
  // Dispersion used to move an OrcaFlex phase origin to the reference point.
  double water_depth_m = std::numeric_limits<double>::infinity();
  double g_m_per_s2 = 9.81;
  // Coefficient formats: the vessel's 6 × 6 mass matrix file (vessel/rao_from_coefficients.h),
  // the water density that dimensionalises WAMIT's data, and a linear roll damping added to
  // B44 (potential flow under-predicts roll damping).
  std::string mass_matrix_file;
  double water_density_kg_per_m3 = 1025.0;
  double extra_roll_damping_N_m_s_per_rad = 0.0;
};

// (path, "auto" or a format name) => the format. Throws ConfigError naming the file, or the
// valid names, for an unknown extension or name.
RaoFormat RaoFormatOf(const std::string& path, const std::string& format);

// Reads, converts and (optionally) mirrors the table. Throws ConfigError as
// "<file>:<line>: <field>: <problem and valid range>" (or "<file>: ..." without a line).
// A WAMIT or OrcaFlex table whose headings all lie within [0, 180] is refused unless it is
// mirrored: periodic interpolation would otherwise invent the other half of the circle.
RaoTable LoadRaoTable(const std::string& path, const RaoImportOptions& options);

// The readers, on text in memory (source_name stands in for the file in messages).
// WAMIT .4: rows "PER BETA I MOD PHA RE IM"; RE + i IM is used, MOD and PHA are checked
// against it. Nondimensional as WAMIT writes it: ξ_i / A for i = 1..3, ξ_i ULEN / A for 4..6.
RaoTable ParseWamit4(std::string_view text, const std::string& source_name,
                     const RaoImportOptions& options);
// WAMIT .1, .3, .hst (named by the .1 path) and options.mass_matrix_file => RAOs solved from
// the coefficients (vessel/rao_from_coefficients.h).
RaoTable RaosFromWamitCoefficients(const std::string& path_1, const RaoImportOptions& options);
// The same from a Capytaine NetCDF dataset.
RaoTable RaosFromCapytaine(const std::string& path, const RaoImportOptions& options);
// OrcaFlex: a model or vessel-type YAML document; the first vessel type's first draught's
// DisplacementRAOs, transferred from RAOOrigin to the vessel origin and from PhaseOrigin to it.
RaoTable ParseOrcaFlexYaml(std::string_view text, const std::string& source_name,
                           const RaoImportOptions& options);

}  // namespace ahcsim

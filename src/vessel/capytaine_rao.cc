// Capytaine's NetCDF dataset (docs/vessel.md, "Capytaine NetCDF"), read with the NetCDF library:
// added_mass and radiation_damping (omega, radiating_dof, influenced_dof), excitation_force or
// diffraction_force + Froude_Krylov_force (omega, wave_direction, influenced_dof, complex),
// hydrostatic_stiffness (influenced_dof, radiating_dof); the dimensions are found by name, in
// any order; other dimensions must have length 1. Capytaine's time factor is e^{−iωt}.
#include <netcdf.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "io/errors.h"
#include "vessel/rao_format_util.h"
#include "vessel/rao_from_coefficients.h"

namespace ahcsim {
namespace {

constexpr std::array<std::string_view, kNumDof> kCapytaineDofs = {"Surge", "Sway",  "Heave",
                                                                  "Roll",  "Pitch", "Yaw"};

class NcFile {
 public:
  explicit NcFile(const std::string& path) : path_(path) {
    if (nc_open(path.c_str(), NC_NOWRITE, &id_) != NC_NOERR) {
      throw ConfigError(path + ": cannot open as NetCDF (a Capytaine dataset)");
    }
  }
  ~NcFile() { nc_close(id_); }
  NcFile(const NcFile&) = delete;
  NcFile& operator=(const NcFile&) = delete;

  bool Has(const std::string& name) const {
    int var = 0;
    return nc_inq_varid(id_, name.c_str(), &var) == NC_NOERR;
  }

  [[noreturn]] void Fail(const std::string& variable, const std::string& problem) const {
    throw ConfigError(path_ + ": " + variable + ": " + problem);
  }

  // A numeric variable: its dimension names and lengths, and its values (row-major).
  struct Var {
    std::vector<std::string> dims;
    std::vector<std::size_t> lengths;
    std::vector<double> values;
  };
  Var Numeric(const std::string& name) const {
    const int var = VarId(name);
    int ndims = 0;
    nc_inq_varndims(id_, var, &ndims);
    std::vector<int> dimids(static_cast<std::size_t>(ndims));
    nc_inq_vardimid(id_, var, dimids.data());
    Var v;
    std::size_t total = 1;
    for (int d : dimids) {
      char dim_name[NC_MAX_NAME + 1] = {};
      std::size_t length = 0;
      nc_inq_dim(id_, d, dim_name, &length);
      v.dims.emplace_back(dim_name);
      v.lengths.push_back(length);
      total *= length;
    }
    v.values.resize(total);
    if (nc_get_var_double(id_, var, v.values.data()) != NC_NOERR) Fail(name, "is not numeric");
    for (double x : v.values)
      if (!std::isfinite(x)) Fail(name, "holds a non-finite value (NaN or infinity)");
    return v;
  }

  // A string coordinate (NC_STRING, or NC_CHAR with a trailing string-length dimension).
  std::vector<std::string> Strings(const std::string& name) const {
    const int var = VarId(name);
    nc_type type = 0;
    int ndims = 0;
    nc_inq_vartype(id_, var, &type);
    nc_inq_varndims(id_, var, &ndims);
    std::vector<int> dimids(static_cast<std::size_t>(ndims));
    nc_inq_vardimid(id_, var, dimids.data());
    std::vector<std::size_t> lengths;
    for (int d : dimids) {
      std::size_t length = 0;
      nc_inq_dimlen(id_, d, &length);
      lengths.push_back(length);
    }
    std::vector<std::string> out;
    if (type == NC_STRING && ndims == 1) {
      std::vector<char*> p(lengths[0]);
      nc_get_var_string(id_, var, p.data());
      for (char* s : p) out.emplace_back(s ? s : "");
      nc_free_string(p.size(), p.data());
    } else if (type == NC_CHAR && ndims == 2) {
      std::vector<char> text(lengths[0] * lengths[1]);
      nc_get_var_text(id_, var, text.data());
      for (std::size_t i = 0; i < lengths[0]; ++i) {
        std::string s(text.data() + i * lengths[1], lengths[1]);
        out.push_back(s.substr(0, s.find('\0')));
      }
    } else {
      Fail(name, "must be a list of strings (the DOF names)");
    }
    return out;
  }

 private:
  int VarId(const std::string& name) const {
    int var = 0;
    if (nc_inq_varid(id_, name.c_str(), &var) != NC_NOERR) Fail(name, "missing variable");
    return var;
  }
  std::string path_;
  int id_ = 0;
};

// Indexes a variable by named dimensions; every other dimension must have length 1.
class Indexer {
 public:
  Indexer(const NcFile& f, const std::string& name, const NcFile::Var& v,
          std::initializer_list<std::string_view> wanted)
      : v_(v) {
    for (std::string_view w : wanted) {
      const auto it = std::find(v.dims.begin(), v.dims.end(), w);
      if (it == v.dims.end()) f.Fail(name, "has no dimension " + std::string(w));
      axis_.push_back(static_cast<std::size_t>(it - v.dims.begin()));
    }
    for (std::size_t d = 0; d < v.dims.size(); ++d) {
      if (std::find(axis_.begin(), axis_.end(), d) == axis_.end() && v.lengths[d] != 1) {
        f.Fail(name, "dimension " + v.dims[d] + " has length " + std::to_string(v.lengths[d]) +
                         " (only one value is read)");
      }
    }
  }
  double operator()(std::initializer_list<std::size_t> index) const {
    std::vector<std::size_t> full(v_.dims.size(), 0);
    std::size_t k = 0;
    for (std::size_t i : index) full[axis_[k++]] = i;
    std::size_t flat = 0;
    for (std::size_t d = 0; d < full.size(); ++d) flat = flat * v_.lengths[d] + full[d];
    return v_.values[flat];
  }

 private:
  const NcFile::Var& v_;
  std::vector<std::size_t> axis_;
};

// DOF names in the file => ahcsim's index for each file position.
std::vector<int> DofIndex(const NcFile& f, const std::string& coordinate) {
  std::vector<int> index;
  for (const std::string& name : f.Strings(coordinate)) {
    const auto it = std::find(kCapytaineDofs.begin(), kCapytaineDofs.end(), name);
    if (it == kCapytaineDofs.end()) {
      f.Fail(coordinate, RaoQuoted(name) + " must be one of Surge, Sway, Heave, Roll, Pitch, Yaw");
    }
    index.push_back(static_cast<int>(it - kCapytaineDofs.begin()));
  }
  for (int d = 0; d < kNumDof; ++d) {
    if (std::find(index.begin(), index.end(), d) == index.end()) {
      f.Fail(coordinate, "has no " + std::string(kCapytaineDofs[d]) + " (six rigid-body DOFs)");
    }
  }
  return index;
}

void AddExcitation(const NcFile& f, const std::string& name, const std::vector<int>& influenced,
                   HydroCoefficients& c) {
  const NcFile::Var v = f.Numeric(name);
  const Indexer at(f, name, v, {"omega", "wave_direction", "influenced_dof", "complex"});
  const std::size_t complex_axis =
      std::find(v.dims.begin(), v.dims.end(), "complex") - v.dims.begin();
  if (v.lengths[complex_axis] != 2) f.Fail(name, "dimension complex must have length 2 (re, im)");
  for (std::size_t w = 0; w < c.omegas_rad_per_s.size(); ++w)
    for (std::size_t h = 0; h < c.headings_deg.size(); ++h)
      for (std::size_t i = 0; i < influenced.size(); ++i)
        c.excitation[w][h][influenced[i]] +=
            std::complex<double>(at({w, h, i, 0}), at({w, h, i, 1}));
}

}  // namespace

HydroCoefficients ReadCapytaineDataset(const std::string& path) {
  const NcFile f(path);
  HydroCoefficients c;
  c.time_sign = -1;
  const NcFile::Var omega = f.Numeric("omega");
  c.omegas_rad_per_s = omega.values;
  for (std::size_t w = 0; w < c.omegas_rad_per_s.size(); ++w) {
    if (!(c.omegas_rad_per_s[w] > 0.0) ||
        (w > 0 && !(c.omegas_rad_per_s[w] > c.omegas_rad_per_s[w - 1])))
      f.Fail("omega", "must be > 0 and strictly increasing (rad/s); entry " + std::to_string(w) +
                          " is " + RaoNum(c.omegas_rad_per_s[w]));
  }
  const NcFile::Var direction = f.Numeric("wave_direction");
  for (double b : direction.values) {
    c.headings_deg.push_back(WrapHeading_deg(b * 180.0 / std::numbers::pi));
  }
  const std::vector<int> radiating = DofIndex(f, "radiating_dof");
  const std::vector<int> influenced = DofIndex(f, "influenced_dof");
  const std::size_t n_w = c.omegas_rad_per_s.size();
  c.added_mass.assign(n_w, Matrix6{});
  c.damping.assign(n_w, Matrix6{});
  for (const auto& [name, target] :
       {std::pair{"added_mass", &c.added_mass}, std::pair{"radiation_damping", &c.damping}}) {
    const NcFile::Var v = f.Numeric(name);
    const Indexer at(f, name, v, {"omega", "radiating_dof", "influenced_dof"});
    for (std::size_t w = 0; w < n_w; ++w)
      for (std::size_t j = 0; j < radiating.size(); ++j)
        for (std::size_t i = 0; i < influenced.size(); ++i)
          (*target)[w][influenced[i]][radiating[j]] = at({w, j, i});
  }
  const NcFile::Var k = f.Numeric("hydrostatic_stiffness");
  const Indexer k_at(f, "hydrostatic_stiffness", k, {"influenced_dof", "radiating_dof"});
  for (std::size_t i = 0; i < influenced.size(); ++i)
    for (std::size_t j = 0; j < radiating.size(); ++j)
      c.stiffness[influenced[i]][radiating[j]] = k_at({i, j});
  c.excitation.assign(n_w, std::vector<std::array<std::complex<double>, kNumDof>>(
                               c.headings_deg.size(), std::array<std::complex<double>, kNumDof>{}));
  if (f.Has("excitation_force")) {
    AddExcitation(f, "excitation_force", influenced, c);
  } else if (f.Has("diffraction_force") && f.Has("Froude_Krylov_force")) {
    AddExcitation(f, "diffraction_force", influenced, c);
    AddExcitation(f, "Froude_Krylov_force", influenced, c);
  } else {
    f.Fail("excitation_force",
           "missing variable (give excitation_force, or diffraction_force and "
           "Froude_Krylov_force)");
  }
  return c;
}

}  // namespace ahcsim

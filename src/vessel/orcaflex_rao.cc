// OrcaFlex vessel-type displacement RAOs in YAML (docs/vessel.md, "OrcaFlex YAML"): the
// vessel type's conventions (units, period or frequency, phase lead or lag and what it is
// relative to, the sign of each DOF) are read from the file and converted to RaoTable's.
#include <yaml-cpp/yaml.h>

#include <array>
#include <cmath>
#include <complex>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "io/errors.h"
#include "sea/wave_field.h"
#include "vessel/rao_format_util.h"
#include "vessel/rao_formats.h"

namespace ahcsim {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRadPerDeg = kPi / 180.0;

// Column names of a DisplacementRAOs table (the key lists them, comma-separated).
constexpr std::string_view kPeriodColumn = "RAOPeriodOrFrequency";
constexpr std::array<std::string_view, kNumDof> kAmpColumns = {
    "RAOSurgeAmp", "RAOSwayAmp", "RAOHeaveAmp", "RAORollAmp", "RAOPitchAmp", "RAOYawAmp"};
constexpr std::array<std::string_view, kNumDof> kPhaseColumns = {"RAOSurgePhase", "RAOSwayPhase",
                                                                 "RAOHeavePhase", "RAORollPhase",
                                                                 "RAOPitchPhase", "RAOYawPhase"};

int LineOf(const YAML::Node& node) {
  return node.Mark().line >= 0 ? node.Mark().line + 1 : 0;
}

class Reader {
 public:
  Reader(const std::string& source, const RaoImportOptions& options)
      : source_(source), options_(options) {}

  [[noreturn]] void Fail(const YAML::Node& at, std::string_view key,
                         const std::string& problem) const {
    RaoFieldError(source_, LineOf(at)).Throw(key, problem);
  }

  YAML::Node Required(const YAML::Node& map, std::string_view key) const {
    const YAML::Node value = map[std::string(key)];
    if (!value) Fail(map, key, "missing (the vessel type must give it)");
    return value;
  }

  // key => the index of its value among choices; the default's index when the key is absent
  // and a default is given.
  std::size_t Choice(const YAML::Node& map, std::string_view key,
                     std::initializer_list<std::string_view> choices,
                     std::optional<std::size_t> default_index = std::nullopt) const {
    const YAML::Node value = map[std::string(key)];
    if (!value && default_index) return *default_index;
    if (!value) Fail(map, key, "missing (the vessel type must give it)");
    const std::string text = value.IsScalar() ? value.Scalar() : std::string();
    std::size_t i = 0;
    std::string valid;
    for (std::string_view c : choices) {
      if (text == c) return i;
      valid += (i ? ", " : "") + std::string(c);
      ++i;
    }
    Fail(value, key, RaoQuoted(text) + " must be one of: " + valid);
  }

  double Number(const YAML::Node& value, std::string_view key) const {
    double x = 0.0;
    if (!value.IsScalar() || !YAML::convert<double>::decode(value, x)) {
      Fail(value, key, RaoQuoted(value.IsScalar() ? value.Scalar() : "") + " is not a number");
    }
    if (!std::isfinite(x)) Fail(value, key, value.Scalar() + " must be finite");
    return x;
  }

  // [x, y, z]; a '~' component takes fallback's.
  std::array<double, 3> Point(const YAML::Node& map, std::string_view key,
                              const std::array<double, 3>& fallback) const {
    const YAML::Node value = map[std::string(key)];
    if (!value) return fallback;
    if (!value.IsSequence() || value.size() != 3) Fail(value, key, "must be a list [x, y, z] in m");
    std::array<double, 3> p = fallback;
    for (std::size_t i = 0; i < 3; ++i) {
      if (!value[i].IsNull()) p[i] = Number(value[i], key);
    }
    return p;
  }

  const std::string& source() const { return source_; }
  const RaoImportOptions& options() const { return options_; }

 private:
  const std::string& source_;
  const RaoImportOptions& options_;
};

// The vessel type: the document itself, or the first entry of its VesselTypes list.
YAML::Node VesselType(const YAML::Node& root, const Reader& r) {
  if (!root.IsMap())
    r.Fail(root, "document", "must be a YAML map (an OrcaFlex model or vessel type)");
  if (root["Draughts"]) return root;
  const YAML::Node types = root["VesselTypes"];
  if (!types) r.Fail(root, "VesselTypes", "missing (no vessel type with Draughts in the file)");
  if (!types.IsSequence() || types.size() == 0)
    r.Fail(types, "VesselTypes", "must be a non-empty list of vessel types");
  return types[0];
}

struct Conventions {
  bool rotations_in_degrees;
  bool period_s, frequency_hz;  // else rad/s
  bool phase_lags, phase_in_degrees;
  double lag_offset_rad;  // added to the lag: the crest's lag behind the convention's event
  std::array<double, kNumDof> sign;  // +1: the DOF's positive sense is ahcsim's
};

Conventions ReadConventions(const YAML::Node& type, const Reader& r) {
  Conventions c{};
  c.rotations_in_degrees = r.Choice(type, "RAOResponseUnits", {"degrees", "radians"}) == 0;
  r.Choice(type, "RAOWaveUnit", {"amplitude"});  // per unit wave amplitude only
  const std::size_t by =
      r.Choice(type, "WavesReferredToBy", {"period (s)", "frequency (rad/s)", "frequency (Hz)"});
  c.period_s = by == 0;
  c.frequency_hz = by == 2;
  c.phase_lags = r.Choice(type, "RAOPhaseConvention", {"lags", "leads"}) == 0;
  c.phase_in_degrees = r.Choice(type, "RAOPhaseUnitsConvention", {"degrees", "radians"}, 0) == 0;
  // The crest passes the phase origin at ωt = 0; the trough at π, the zero down-crossing at π/2
  // and the zero up-crossing at 3π/2 (η = a cos ωt): a phase relative to those adds that much lag.
  static constexpr std::array<double, 4> kOffset = {0.0, kPi, kPi / 2.0, 1.5 * kPi};
  c.lag_offset_rad =
      kOffset[r.Choice(type, "RAOPhaseRelativeToConvention",
                       {"crest", "trough", "zero down-crossing", "zero up-crossing"})];
  const std::array<std::pair<std::string_view, std::array<std::string_view, 2>>, kNumDof> kSigns = {
      {{"SurgePositive", {"forward", "aft"}},
       {"SwayPositive", {"port", "starboard"}},
       {"HeavePositive", {"up", "down"}},
       {"RollPositiveStarboard", {"down", "up"}},
       {"PitchPositiveBow", {"down", "up"}},
       {"YawPositiveBow", {"port", "starboard"}}}};
  for (int d = 0; d < kNumDof; ++d) {
    const auto& [key, senses] = kSigns[d];
    c.sign[d] = r.Choice(type, key, {senses[0], senses[1]}, 0) == 0 ? 1.0 : -1.0;
  }
  return c;
}

// Column name => index in the table key "RAOPeriodOrFrequency, RAOSurgeAmp, ...".
struct Columns {
  std::size_t period;
  std::array<std::size_t, kNumDof> amp, phase;
  std::size_t count;
};

std::optional<Columns> ParseColumns(const std::string& key) {
  std::vector<std::string> names;
  std::size_t start = 0;
  while (start <= key.size()) {
    const std::size_t comma = std::min(key.find(',', start), key.size());
    std::string name = key.substr(start, comma - start);
    const auto first = name.find_first_not_of(' ');
    const auto last = name.find_last_not_of(' ');
    names.push_back(first == std::string::npos ? "" : name.substr(first, last - first + 1));
    start = comma + 1;
  }
  const auto index = [&](std::string_view n) -> std::optional<std::size_t> {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == n) return i;
    return std::nullopt;
  };
  Columns c{};
  c.count = names.size();
  const auto p = index(kPeriodColumn);
  if (!p) return std::nullopt;
  c.period = *p;
  for (int d = 0; d < kNumDof; ++d) {
    const auto a = index(kAmpColumns[d]), ph = index(kPhaseColumns[d]);
    if (!a || !ph) return std::nullopt;
    c.amp[d] = *a;
    c.phase[d] = *ph;
  }
  return c;
}

std::string ExpectedColumns() {
  std::string s(kPeriodColumn);
  for (int d = 0; d < kNumDof; ++d) {
    s += ", " + std::string(kAmpColumns[d]) + ", " + std::string(kPhaseColumns[d]);
  }
  return s;
}

// The six complex RAOs of one row, in ahcsim's units, signs and phase convention, still at the
// RAO origin and relative to the phase origin.
std::array<std::complex<double>, kNumDof> RowRaos(const YAML::Node& row, const Columns& cols,
                                                  const Conventions& c, const Reader& r) {
  std::array<std::complex<double>, kNumDof> h{};
  for (int d = 0; d < kNumDof; ++d) {
    const double amp = r.Number(row[cols.amp[d]], kAmpColumns[d]);
    if (!(amp >= 0.0)) r.Fail(row[cols.amp[d]], kAmpColumns[d], RaoNum(amp) + " must be >= 0");
    const double phase =
        r.Number(row[cols.phase[d]], kPhaseColumns[d]) * (c.phase_in_degrees ? kRadPerDeg : 1.0);
    const double lag = (c.phase_lags ? phase : -phase) + c.lag_offset_rad;
    const double unit =
        d >= static_cast<int>(Dof::kRoll) && c.rotations_in_degrees ? kRadPerDeg : 1.0;
    h[d] = c.sign[d] * std::polar(amp * unit, -lag);
  }
  return h;
}

// Motion of the point o (the vessel-axes origin) from that of the RAO origin p, small angles:
// ξ_o = ξ_p + θ × (o − p).
void TransferToOrigin(std::array<std::complex<double>, kNumDof>& h,
                      const std::array<double, 3>& p) {
  const std::array<double, 3> r = {-p[0], -p[1], -p[2]};
  const std::complex<double> rx = h[3], ry = h[4], rz = h[5];
  h[0] += ry * r[2] - rz * r[1];
  h[1] += rz * r[0] - rx * r[2];
  h[2] += rx * r[1] - ry * r[0];
}

}  // namespace

RaoTable ParseOrcaFlexYaml(std::string_view text, const std::string& source_name,
                           const RaoImportOptions& options) {
  const Reader r(source_name, options);
  YAML::Node root;
  try {
    root = YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    RaoFieldError(source_name, e.mark.line >= 0 ? e.mark.line + 1 : 0).Throw("YAML: " + e.msg);
  }
  const YAML::Node type = VesselType(root, r);
  const Conventions c = ReadConventions(type, r);
  // OrcaFlex's "xz plane" symmetry: the data give 0-180 deg and the hull mirrors them.
  const bool symmetric_xz = r.Choice(type, "Symmetry", {"None", "xz plane"}, 0) == 1;
  const YAML::Node draughts = r.Required(type, "Draughts");
  if (!draughts.IsSequence() || draughts.size() == 0)
    r.Fail(draughts, "Draughts", "must be a non-empty list");
  const YAML::Node raos_block = r.Required(draughts[0], "DisplacementRAOs");
  const std::array<double, 3> rao_origin = r.Point(raos_block, "RAOOrigin", {0.0, 0.0, 0.0});
  const std::array<double, 3> phase_origin = r.Point(raos_block, "PhaseOrigin", rao_origin);
  const YAML::Node directions = r.Required(raos_block, "RAOs");
  if (!directions.IsSequence() || directions.size() == 0)
    r.Fail(directions, "RAOs", "must be a non-empty list of RAO tables, one per RAODirection");

  std::vector<RaoNode> nodes;
  std::vector<bool> wrapped;
  for (const YAML::Node& direction : directions) {
    if (!direction.IsMap()) r.Fail(direction, "RAOs", "each entry must be a map");
    const double heading_raw = r.Number(r.Required(direction, "RAODirection"), "RAODirection");
    const double heading_deg = WrapHeading_deg(heading_raw);
    std::optional<Columns> cols;
    YAML::Node rows;
    for (const auto& entry : direction) {
      const std::string key = entry.first.as<std::string>();
      if (key.rfind(kPeriodColumn, 0) != 0) continue;
      cols = ParseColumns(key);
      if (!cols) r.Fail(entry.first, key, "columns must include " + ExpectedColumns());
      rows = entry.second;
    }
    if (!cols) r.Fail(direction, kPeriodColumn, "missing table (" + ExpectedColumns() + ")");
    if (!rows.IsSequence() || rows.size() == 0)
      r.Fail(rows, kPeriodColumn, "must be a non-empty list of rows");
    for (const YAML::Node& row : rows) {
      if (!row.IsSequence() || row.size() != cols->count) {
        r.Fail(row, kPeriodColumn,
               "each row must list " + std::to_string(cols->count) + " numbers (" +
                   ExpectedColumns() + ")");
      }
      const double x = r.Number(row[cols->period], kPeriodColumn);
      if (!(x > 0.0)) r.Fail(row[cols->period], kPeriodColumn, RaoNum(x) + " must be > 0");
      const double omega = c.period_s ? 2.0 * kPi / x : c.frequency_hz ? 2.0 * kPi * x : x;
      std::array<std::complex<double>, kNumDof> h = RowRaos(row, *cols, c, r);
      // Phase relative to the wave at the vessel-axes origin instead of at the phase origin q:
      // the wave reaches q with phase −k (q_x cos β + q_y sin β), so H_o = H_q e^{−ik(q·d)}.
      const double k = WaveNumber_rad_per_m(omega, options.water_depth_m, options.g_m_per_s2);
      const double b = heading_deg * kRadPerDeg;
      const std::complex<double> shift =
          std::polar(1.0, -k * (phase_origin[0] * std::cos(b) + phase_origin[1] * std::sin(b)));
      for (auto& v : h) v *= shift;
      TransferToOrigin(h, rao_origin);
      for (int d = 0; d < kNumDof; ++d) {
        nodes.push_back({omega, heading_deg, static_cast<Dof>(d), h[d], LineOf(row)});
        wrapped.push_back(heading_deg != heading_raw);
      }
    }
  }
  RaoTable table = RaoTable::FromNodes(
      MergeWrappedHeadings(std::move(nodes), std::move(wrapped), source_name), source_name);
  const bool half_circle = table.headings_deg().back() <= 180.0;
  if (symmetric_xz && half_circle && !options.mirror_about_centreline) {
    return table.MirroredAboutCentreline();
  }
  return table;
}

}  // namespace ahcsim

// The RAO file formats (docs/vessel.md, "RAO file formats"): the generic vessel's table written
// out as WAMIT .4 and OrcaFlex YAML (no network: the test writes the files) must give the CSV
// path's motion at every step; hand-written files in each format's own convention must give
// the physics (long-wave heave 1 at 0°, pitch following the wave slope); the centreline mirror
// and the bad-input messages.
#include "vessel/rao_formats.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include "plugin/registry.h"
#include "sea/spectrum.h"
#include "sea/wave_field.h"
#include "tests/vessel/rao_writers.h"
#include "vessel/vessel_motion.h"

namespace ahcsim {
namespace {

using test::kDegPerRad;
using test::kPi;
using test::OrcaFlexStyle;
using test::Printf;
using test::WriteOrcaFlex;
using test::WriteWamit4;

const std::string kGenericCsv = std::string(AHCSIM_SOURCE_DIR) + "/models/rao/generic_100m_cv.csv";

// ---- helpers ----------------------------------------------------------------------------------

// The test's files live in one folder per process, removed when the binary exits.
const std::filesystem::path& TempDir() {
  static const struct Dir {
    std::filesystem::path path = std::filesystem::temp_directory_path() /
                                 ("ahcsim_rao_formats_" + std::to_string(::getpid()));
    Dir() { std::filesystem::create_directories(path); }
    ~Dir() { std::filesystem::remove_all(path); }
  } dir;
  return dir.path;
}

std::filesystem::path WriteTemp(const std::string& name, const std::string& text) {
  const auto path = TempDir() / name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// Short-crested ITTC sea state 4 with the components spread over the whole circle, so every
// heading cell of the table takes part.
WaveField AllHeadingsSea() {
  std::vector<WaveComponent> c = DiscretiseIttc(2.5, 8.8, 7, {});
  WaveFieldOptions o;
  for (std::size_t k = 0; k < c.size(); ++k)
    o.component_heading_rad.push_back(0.37 * static_cast<double>(k));
  return WaveField(std::move(c), 0.0, o);
}

double Component(const VesselPose& p, int j) {
  return j < 3 ? p.position_m[j] : p.euler_rad[j - 3];
}

// max over a 60 s run at 0.05 s steps and all six DOFs (and their rates) of |a − b|, relative
// to the largest response.
double MaxRelativeMotionDifference(const RaoTable& a, const RaoTable& b, double heading_rad) {
  const WaveField sea = AllHeadingsSea();
  const VesselMotion ma(a, sea, heading_rad, 30.0, -12.0), mb(b, sea, heading_rad, 30.0, -12.0);
  double max_diff = 0.0, max_value = 0.0;
  for (int step = 0; step <= 1200; ++step) {
    const double t = 0.05 * step;
    const VesselPose pa = ma.At(t), pb = mb.At(t);
    for (int j = 0; j < kNumDof; ++j) {
      max_diff = std::max({max_diff, std::abs(Component(pa, j) - Component(pb, j)),
                           std::abs(pa.velocity[j] - pb.velocity[j])});
      max_value = std::max(max_value, std::abs(Component(pa, j)));
    }
  }
  return max_diff / max_value;
}

// Same table: every node equal to rel_tol of the largest value of its DOF.
void ExpectSameNodes(const RaoTable& expected, const RaoTable& actual, double rel_tol) {
  ASSERT_EQ(expected.omegas_rad_per_s().size(), actual.omegas_rad_per_s().size());
  ASSERT_EQ(expected.headings_deg().size(), actual.headings_deg().size());
  for (std::size_t j = 0; j < expected.headings_deg().size(); ++j)
    EXPECT_NEAR(expected.headings_deg()[j], actual.headings_deg()[j], 1e-9);
  for (int d = 0; d < kNumDof; ++d) {
    double scale = 0.0, worst = 0.0;
    for (const RaoNode& n : expected.Nodes())
      if (static_cast<int>(n.dof) == d) scale = std::max(scale, std::abs(n.value));
    for (std::size_t i = 0; i < expected.omegas_rad_per_s().size(); ++i)
      for (std::size_t j = 0; j < expected.headings_deg().size(); ++j)
        worst = std::max(worst, std::abs(expected.Node(static_cast<Dof>(d), i, j) -
                                         actual.Node(static_cast<Dof>(d), i, j)));
    EXPECT_LE(worst, rel_tol * scale) << DofName(static_cast<Dof>(d));
  }
}

RaoTable LoadText(const std::string& name, const std::string& text, RaoImportOptions o = {}) {
  return LoadRaoTable(WriteTemp(name, text).string(), o);
}

// ---- dispatch -----------------------------------------------------------------------------------

TEST(RaoFormat, ByExtensionOrByName) {
  EXPECT_EQ(RaoFormatOf("a/b.CSV", "auto"), RaoFormat::kCsv);
  EXPECT_EQ(RaoFormatOf("ship.4", "auto"), RaoFormat::kWamit4);
  EXPECT_EQ(RaoFormatOf("ship.yml", "auto"), RaoFormat::kOrcaFlexYaml);
  EXPECT_EQ(RaoFormatOf("ship.yaml", "auto"), RaoFormat::kOrcaFlexYaml);
  EXPECT_EQ(RaoFormatOf("ship.txt", "wamit4"), RaoFormat::kWamit4);
  EXPECT_EQ(RaoFormatOf("ship.dat", "orcaflex_yaml"), RaoFormat::kOrcaFlexYaml);
  EXPECT_EQ(RaoFormatOf("ship.1", "auto"), RaoFormat::kWamitCoefficients);
  EXPECT_EQ(RaoFormatOf("ship.nc", "auto"), RaoFormat::kCapytaineNetcdf);
  try {
    RaoFormatOf("ship.dat", "auto");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(),
                 "ship.dat: unknown RAO file extension '.dat' (.csv: ahcsim CSV, .4: WAMIT "
                 "motions, .yml/.yaml: OrcaFlex vessel type, .1: WAMIT coefficients, .nc: "
                 "Capytaine dataset); set vessel.rao_format to csv, wamit4, orcaflex_yaml, "
                 "wamit_coefficients or capytaine_netcdf");
  }
  EXPECT_THROW(RaoFormatOf("ship.4", "aqwa"), ConfigError);
}

// ---- round trips: every format gives the CSV path's motion ------------------------------------

// Tolerance: the files carry 17 significant digits, so only the conversions' round-off
// remains (2π/PER, ULEN scaling, polar/arg, the phase-origin exponential): 1e-12 of the
// largest response; a convention error would be O(1).
constexpr double kRoundTripTol = 1e-12;

TEST(RaoFormatRoundTrip, Wamit4WithUlenAndBothPeriodColumnsGivesTheCsvMotion) {
  const RaoTable csv = RaoTable::Load(kGenericCsv);
  for (int iperout : {1, 2}) {
    RaoImportOptions o;
    o.wamit_ulen_m = 50.0;
    o.wamit_iperout = iperout;
    const RaoTable wamit = LoadText("generic.4", WriteWamit4(csv, 50.0, iperout), o);
    ExpectSameNodes(csv, wamit, kRoundTripTol);
    EXPECT_LE(MaxRelativeMotionDifference(csv, wamit, 0.4), kRoundTripTol) << iperout;
  }
}

TEST(RaoFormatRoundTrip, OrcaFlexYamlInEveryConventionGivesTheCsvMotion) {
  const RaoTable csv = RaoTable::Load(kGenericCsv);
  OrcaFlexStyle plain;  // OrcaFlex's defaults
  OrcaFlexStyle other;
  other.degrees = false;
  other.by = "frequency (Hz)";
  other.lags = false;
  other.phase_degrees = false;
  other.relative_to = "trough";
  other.roll_starboard_up = true;
  other.rao_origin = {-48.0, 3.0, 9.5};
  other.phase_origin = {12.0, -4.0, 0.0};
  other.phase_origin_tilde = false;
  OrcaFlexStyle rad_s = plain;
  rad_s.by = "frequency (rad/s)";
  rad_s.relative_to = "zero up-crossing";
  rad_s.rao_origin = {10.0, 0.0, -2.0};
  OrcaFlexStyle down = plain;
  down.relative_to = "zero down-crossing";
  down.lags = false;
  for (const OrcaFlexStyle& s : {plain, other, rad_s, down}) {
    const RaoTable yml = LoadText("generic.yml", WriteOrcaFlex(csv, s));
    ExpectSameNodes(csv, yml, kRoundTripTol);
    EXPECT_LE(MaxRelativeMotionDifference(csv, yml, 2.0), kRoundTripTol) << s.relative_to;
  }
}

// ---- physical anchors: hand-written files in each format's own documented convention --------

// Long waves, T = 60 s: k = ω²/g = 1.118e-3 rad/m. The hull follows the surface: heave = η
// (1 at 0°) and pitch = −∂η/∂x (bow down when the surface falls towards the bow). Head seas
// (180°, travelling to −x): η = a cos(ωt + kx), −∂η/∂x = a k sin ωt = a k cos(ωt − 90°): pitch
// leads by −90° (lags by 90°). Following seas: +90°.
constexpr double kLongPeriod_s = 60.0;
const double kLongOmega = 2 * kPi / kLongPeriod_s;
const double kLongK = kLongOmega * kLongOmega / 9.81;

// The same physics at headings 0, 90, 180, 270 (roll = ∂η/∂y in beam seas, as pitch).
std::string HandWrittenWamit4(double ulen) {
  std::string out;
  for (double beta : {0.0, 90.0, 180.0, 270.0}) {
    const double c = std::cos(beta / kDegPerRad), s = std::sin(beta / kDegPerRad);
    for (int mode = 1; mode <= 6; ++mode) {
      // ξ = Re(X e^{iωt}), X per unit A, rotations times ULEN (WAMIT's normalisation).
      std::complex<double> x = 0.0;
      if (mode == 3) x = 1.0;
      if (mode == 5) x = std::complex<double>(0, kLongK * std::round(c) * ulen);   // −∂η/∂x
      if (mode == 4) x = std::complex<double>(0, -kLongK * std::round(s) * ulen);  // ∂η/∂y
      out += Printf("%.8E %.8E %d %.8E %.8E %.8E %.8E\n", kLongPeriod_s, beta, mode, std::abs(x),
                    std::abs(x) > 0 ? std::arg(x) * kDegPerRad : 0.0, x.real(), x.imag());
    }
  }
  return out;
}

std::string HandWrittenOrcaFlex() {
  // OrcaFlex defaults: degrees per unit amplitude, period in s, phase lag after the crest.
  std::string y =
      "RAOResponseUnits: degrees\nRAOWaveUnit: amplitude\nWavesReferredToBy: period (s)\n"
      "RAOPhaseConvention: lags\nRAOPhaseRelativeToConvention: crest\nDraughts:\n"
      "  - DisplacementRAOs:\n      RAOOrigin: [0, 0, 0]\n      PhaseOrigin: [~, ~, ~]\n"
      "      RAOs:\n";
  const double k_deg = kLongK * kDegPerRad;
  for (double beta : {0.0, 90.0, 180.0, 270.0}) {
    const double c = std::round(std::cos(beta / kDegPerRad));
    const double s = std::round(std::sin(beta / kDegPerRad));
    // pitch = −∂η/∂x = −k c sin ωt: lag +90° in head seas (c = −1), −90° in following seas;
    // roll = ∂η/∂y = k s sin ωt: lag +90° for s = 1 (beam seas from starboard), −90° for s = −1.
    y += Printf("        - RAODirection: %g\n", beta);
    y += "          RAOPeriodOrFrequency, RAOSurgeAmp, RAOSurgePhase, RAOSwayAmp, RAOSwayPhase, "
         "RAOHeaveAmp, RAOHeavePhase, RAORollAmp, RAORollPhase, RAOPitchAmp, RAOPitchPhase, "
         "RAOYawAmp, RAOYawPhase:\n";
    y += Printf("            - [%g, 0, 0, 0, 0, 1, 0, %.9g, %g, %.9g, %g, 0, 0]\n", kLongPeriod_s,
                k_deg * std::abs(s), s > 0 ? 90.0 : -90.0, k_deg * std::abs(c),
                c < 0 ? 90.0 : -90.0);
  }
  return y;
}

// In a regular long wave of heading β (relative heading β, vessel heading 0): heave against
// the WaveField's own elevation at the reference point, pitch against −∂η/∂x and roll against
// ∂η/∂y by central differences of that elevation. Tolerance 1e-6 of the amplitude: the files
// carry 9 digits, and the slope's difference quotient errs by (k h)²/6 ~ 1e-8.
void ExpectHullFollowsLongWave(const RaoTable& t) {
  for (double beta_deg : {0.0, 90.0, 180.0, 270.0}) {
    const double b = beta_deg / kDegPerRad;
    const WaveField sea = WaveField::Regular(1.0, kLongPeriod_s, 0.3, b);
    const VesselMotion motion(t, sea, 0.0);
    const double h = 0.5;  // m
    double worst_heave = 0, worst_pitch = 0, worst_roll = 0;
    for (int step = 0; step < 120; ++step) {
      const double time = 0.5 * step;
      const VesselPose p = motion.At(time);
      const double eta = sea.Elevation_m(0, 0, time);
      const double dx = (sea.Elevation_m(h, 0, time) - sea.Elevation_m(-h, 0, time)) / (2 * h);
      const double dy = (sea.Elevation_m(0, h, time) - sea.Elevation_m(0, -h, time)) / (2 * h);
      worst_heave = std::max(worst_heave, std::abs(p.position_m[2] - eta));
      worst_pitch = std::max(worst_pitch, std::abs(p.euler_rad[1] + dx) / kLongK);
      worst_roll = std::max(worst_roll, std::abs(p.euler_rad[0] - dy) / kLongK);
    }
    EXPECT_LT(worst_heave, 1e-6) << beta_deg;
    EXPECT_LT(worst_pitch, 1e-6) << beta_deg;
    EXPECT_LT(worst_roll, 1e-6) << beta_deg;
  }
}

TEST(RaoFormatPhysics, WamitLongWaveHeaveIsOneAtZeroPhaseAndPitchFollowsTheSlope) {
  RaoImportOptions o;
  o.wamit_ulen_m = 20.0;
  const RaoTable t = LoadText("long.4", HandWrittenWamit4(20.0), o);
  EXPECT_NEAR(std::abs(t.Rao(Dof::kHeave, kLongOmega, 0.0)), 1.0, 1e-6);
  EXPECT_NEAR(std::arg(t.Rao(Dof::kPitch, kLongOmega, kPi)) * kDegPerRad, -90.0, 1e-4);
  EXPECT_NEAR(std::arg(t.Rao(Dof::kPitch, kLongOmega, 0.0)) * kDegPerRad, 90.0, 1e-4);
  ExpectHullFollowsLongWave(t);
}

TEST(RaoFormatPhysics, OrcaFlexLongWaveHeaveIsOneAtZeroPhaseAndPitchFollowsTheSlope) {
  const RaoTable t = LoadText("long.yml", HandWrittenOrcaFlex());
  EXPECT_NEAR(std::abs(t.Rao(Dof::kHeave, kLongOmega, 0.0)), 1.0, 1e-6);
  EXPECT_NEAR(std::arg(t.Rao(Dof::kPitch, kLongOmega, kPi)) * kDegPerRad, -90.0, 1e-4);
  EXPECT_NEAR(std::arg(t.Rao(Dof::kPitch, kLongOmega, 0.0)) * kDegPerRad, 90.0, 1e-4);
  ExpectHullFollowsLongWave(t);
}

// ---- half-circle databases ----------------------------------------------------------------------

// The generic hull is symmetric about its centreline: its 0–180° half, mirrored, must give the
// committed 210–330° columns. Tolerance 1e-9 of the DOF's peak: both halves were printed from
// the same symmetric model to 5 digits, so they agree to the printing (the sign flip of sway,
// roll and yaw is exact; a wrong sign would be 2|H|).
TEST(RaoMirror, HalfCircleMirroredGivesTheWholeCircleWithSwayRollYawNegated) {
  const RaoTable csv = RaoTable::Load(kGenericCsv);
  RaoImportOptions o;
  o.mirror_about_centreline = true;
  const RaoTable mirrored =
      LoadText("half.4", WriteWamit4(csv, 1.0, 1, [](double h) { return h <= 180.0; }), o);
  ExpectSameNodes(csv, mirrored, 2e-5);  // 5 printed digits of the committed file
  // And exactly the sign rule on the mirrored nodes themselves.
  const auto headings = mirrored.headings_deg();
  for (std::size_t j = 0; j < headings.size(); ++j) {
    if (headings[j] <= 180.0) continue;
    const std::size_t jm =
        std::find(headings.begin(), headings.end(), 360.0 - headings[j]) - headings.begin();
    ASSERT_LT(jm, headings.size());
    for (std::size_t i = 0; i < mirrored.omegas_rad_per_s().size(); ++i) {
      for (int d = 0; d < kNumDof; ++d) {
        const Dof dof = static_cast<Dof>(d);
        const double sign = dof == Dof::kSway || dof == Dof::kRoll || dof == Dof::kYaw ? -1 : 1;
        EXPECT_EQ(mirrored.Node(dof, i, j), sign * mirrored.Node(dof, i, jm));
      }
    }
  }
}

TEST(RaoMirror, HalfCircleWithoutTheKeyIsRefusedAndAFullCircleCannotBeMirrored) {
  const RaoTable csv = RaoTable::Load(kGenericCsv);
  const std::string half = WriteWamit4(csv, 1.0, 1, [](double h) { return h <= 180.0; });
  try {
    LoadText("half.4", half);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("half.4: headings cover only 0 to 180 deg of [0, 360): "
                                         "set vessel.rao_mirror = true"),
              std::string::npos)
        << e.what();
  }
  RaoImportOptions o;
  o.mirror_about_centreline = true;
  EXPECT_THROW(LoadText("full.4", WriteWamit4(csv, 1.0, 1), o), ConfigError);
}

TEST(RaoMirror, OrcaFlexXzSymmetryMirrorsByItself) {
  const RaoTable csv = RaoTable::Load(kGenericCsv);
  std::string y = WriteOrcaFlex(csv, {});
  // Keep the directions 0..180 only and declare the symmetry.
  const std::size_t cut = y.find("            - RAODirection: 210");
  ASSERT_NE(cut, std::string::npos);
  y = y.substr(0, cut);
  y.insert(y.find("    Draughts:"), "    Symmetry: xz plane\n");
  ExpectSameNodes(csv, LoadText("half.yml", y), 2e-5);
}

// ---- bad input: one message naming the file, the line or key and the valid range ------------

std::string ErrorOf(const std::string& name, const std::string& text, RaoImportOptions o = {}) {
  try {
    LoadText(name, text, o);
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    const std::string prefix = WriteTemp(name, text).string();
    EXPECT_EQ(m.rfind(prefix, 0), 0u) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    return m.substr(prefix.size());
  }
  ADD_FAILURE() << name << " was accepted";
  return "";
}

TEST(RaoFormatBadInput, WamitMessagesNameLineFieldAndRange) {
  const std::string good = "10 0 1 1 0 1 0\n";
  EXPECT_EQ(ErrorOf("a.4", good + "10 0 7 1 0 1 0\n"),
            ":2: I: 7 must be a mode 1..6 (surge, sway, heave, roll, pitch, yaw of one body)");
  EXPECT_EQ(ErrorOf("b.4", "10 0 1 1 0 1\n"),
            ":1: expected 7 fields PER BETA I MOD PHA RE IM, got 6");
  EXPECT_EQ(ErrorOf("c.4", "10 0 3 x 0 1 0\n"), ":1: MOD: 'x' is not a number");
  EXPECT_EQ(ErrorOf("d.4", "-1 0 3 1 0 1 0\n"),
            ":1: PER: -1 must be > 0 (PER 0 and -1 are the zero- and infinite-frequency limits, "
            "which have no motion RAO)");
  EXPECT_EQ(ErrorOf("e.4", "10 0 3 nan 0 1 0\n"), ":1: MOD: nan must be finite");
  EXPECT_EQ(ErrorOf("f.4", "10 0 3 2 0 1 0\n"), ":1: MOD 2 and PHA 0 deg disagree with RE 1, IM 0");
  EXPECT_EQ(ErrorOf("g.4", good),
            ": incomplete grid: no row for omega_rad_per_s 0.628319, heading_deg 0, dof sway "
            "(every dof needs all 1 x 1 omega x heading nodes)");
  RaoImportOptions o;
  o.wamit_iperout = 3;
  EXPECT_EQ(ErrorOf("h.4", good, o),
            ": IPEROUT 3 (nondimensional infinite-depth wavenumber KL) is not read: the period "
            "column must be IPEROUT 1 (period in s) or 2 (frequency in rad/s); set "
            "vessel.wamit_iperout to 1 or 2, or re-run WAMIT with one of them");
  EXPECT_EQ(ErrorOf("i.4", "10 0 1 1 0 1 0\n10 360 1 1 180 -1 0\n"),
            ":2: heading: the same direction modulo 360 deg as line 1 with a different RAO");
}

TEST(RaoFormatBadInput, OrcaFlexMessagesNameLineKeyAndChoices) {
  const std::string y = HandWrittenOrcaFlex();
  const auto replaced = [&](const std::string& from, const std::string& to) {
    std::string s = y;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  EXPECT_EQ(
      ErrorOf("a.yml", replaced("WavesReferredToBy: period (s)", "WavesReferredToBy: wavelength")),
      ":3: WavesReferredToBy: 'wavelength' must be one of: period (s), frequency (rad/s), "
      "frequency (Hz)");
  EXPECT_EQ(ErrorOf("b.yml", replaced("RAOPhaseConvention: lags\n", "")),
            ":1: RAOPhaseConvention: missing (the vessel type must give it)");
  EXPECT_EQ(ErrorOf("c.yml", replaced("RAOWaveUnit: amplitude", "RAOWaveUnit: steepness")),
            ":2: RAOWaveUnit: 'steepness' must be one of: amplitude");
  EXPECT_EQ(ErrorOf("d.yml", replaced("[60, 0, 0, 0, 0, 1,", "[60, 0, 0, 0, 0, -1,")),
            ":13: RAOHeaveAmp: -1 must be >= 0");
  EXPECT_EQ(ErrorOf("e.yml", replaced("[60, 0, 0, 0, 0, 1,", "[60, 0, 0, 0, 1,")),
            ":13: RAOPeriodOrFrequency: each row must list 13 numbers (RAOPeriodOrFrequency, "
            "RAOSurgeAmp, RAOSurgePhase, RAOSwayAmp, RAOSwayPhase, RAOHeaveAmp, RAOHeavePhase, "
            "RAORollAmp, RAORollPhase, RAOPitchAmp, RAOPitchPhase, RAOYawAmp, RAOYawPhase)");
  EXPECT_EQ(ErrorOf("f.yml", "Draughts: [\n"), ":2: YAML: end of sequence flow not found");
}

}  // namespace
}  // namespace ahcsim

// Issue 9 targets, end to end through the CLI on the shipped realistic scenarios: dob_ancc_plus
// holds ±35 mm with real sensors, a real valve and a wrong model. Values are asserted as
// measured (issue 17 part 7), in bands of kBand; the targets are the issue's
// (docs/dob-ancc-plus.md §8 has the numbers). Every comparison first asserts that both runs
// completed their full duration with no fault alarm, so a comparison run cut short or locked by
// a (false) alarm cannot make a "beats" assertion pass vacuously.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/app/run_summary.h"

namespace {

namespace fs = std::filesystem;

// Runs a scenario with --set overrides and returns its summary.json.
nlohmann::json RunScenario(const std::string& scenario, const std::string& sets = "") {
  return ahcsim::cli_test::RunSummary("scenarios/" + scenario + ".toml", sets, "plus");
}

double Get(const nlohmann::json& s, const char* key) {
  return s.at(key).get<double>();
}

void Print(const char* what, const nlohmann::json& s) {
  std::printf("%s: eff %.4f eff_rms %.4f max %.4f m rms %.4f m peak %.2f MPa energy %.2f MJ\n",
              what, Get(s, "compensation_efficiency"), Get(s, "compensation_efficiency_rms"),
              Get(s, "max_tracking_error_m"), Get(s, "rms_tracking_error_m"),
              Get(s, "peak_pressure_Pa") / 1e6, Get(s, "hydraulic_energy_J") / 1e6);
}

const char kPredictionOff[] = "--set controller.dob_ancc_plus.prediction=false";

// Why 1 %: the run is bit-for-bit deterministic on one build, and other compilers move these
// metrics by ~1e-11 relative (tests/regression/suite.toml's measurement), so any change comes
// from a change of the model or the controller. The regression suite (realistic_* cases) flags
// any change at all at 1e-6; here 1 % lets a deliberate, documented retune pass only if it keeps
// the published number, and still catches the 10 %-level losses of issue 17's table.
constexpr double kBand = 0.01;
// An efficiency η = 1 − payload/tip gets the same 1 % on the payload's residual motion 1 − η
// (0.9989 ± 1.1e-5 on the sine).
void ExpectMeasured(const nlohmann::json& s, const char* key, double measured) {
  const bool efficiency = std::string(key).find("efficiency") != std::string::npos;
  const double band = kBand * (efficiency ? 1.0 - measured : std::abs(measured));
  EXPECT_NEAR(Get(s, key), measured, band) << key;
}

// The run reached its full duration (120 s) with no fault alarm, safe state or divergence.
void ExpectCompleteWithoutFault(const nlohmann::json& s, const char* what) {
  EXPECT_TRUE(s.at("complete").get<bool>()) << what;
  EXPECT_DOUBLE_EQ(Get(s, "sim_time_s"), 120.0) << what;
  for (const char* type : {"fault_detected", "safe_state", "divergence"})
    EXPECT_EQ(s.at("event_counts").at(type).get<int>(), 0) << what << ": " << type;
}

TEST(DobAnccPlusTargets, RealisticSineHolds35mmAndBeatsPredictionOffAndDobAncc) {
  const nlohmann::json on = RunScenario("realistic_sine");
  const nlohmann::json off = RunScenario("realistic_sine", kPredictionOff);
  const nlohmann::json dob = RunScenario("realistic_sine", "--set controller.type=dob_ancc");
  Print("realistic_sine dob_ancc_plus", on);
  Print("realistic_sine prediction off", off);
  Print("realistic_sine dob_ancc", dob);
  EXPECT_EQ(on.at("controller").get<std::string>(), "dob_ancc_plus");
  ExpectCompleteWithoutFault(on, "dob_ancc_plus");
  ExpectCompleteWithoutFault(off, "prediction off");
  ExpectCompleteWithoutFault(dob, "dob_ancc");
  EXPECT_LE(Get(on, "max_tracking_error_m"), 0.035);  // the targets
  EXPECT_GE(Get(on, "compensation_efficiency"), 0.985);
  // As measured (README's 1-DOF table), with the valve identification of docs/dob-ancc-plus.md
  // §10 on (without it: 3.500 / 1.159 mm, 0.998925; prediction off 43.36 / 30.15 mm).
  ExpectMeasured(on, "max_tracking_error_m", 7.117e-3);
  ExpectMeasured(on, "rms_tracking_error_m", 1.506e-3);
  ExpectMeasured(on, "compensation_efficiency", 0.998336);
  ExpectMeasured(off, "max_tracking_error_m", 46.16e-3);
  ExpectMeasured(off, "rms_tracking_error_m", 30.27e-3);
  // Without its observer bound (the default; 81.32 / 37.07 mm with it, docs/dob-ancc.md §11).
  ExpectMeasured(dob, "max_tracking_error_m", 71.22e-3);
  ExpectMeasured(dob, "rms_tracking_error_m", 34.26e-3);
  // Off: the 20 ms latency and the valve lag come back (measured 43 mm max, 30 mm RMS against
  // 3.5 and 1.2 mm). "Measurably": at least 3x on both.
  EXPECT_GT(Get(off, "max_tracking_error_m"), 3.0 * Get(on, "max_tracking_error_m"));
  EXPECT_GT(Get(off, "rms_tracking_error_m"), 3.0 * Get(on, "rms_tracking_error_m"));
  EXPECT_LT(Get(off, "compensation_efficiency"), Get(on, "compensation_efficiency"));
  // The paper-faithful controller under the same conditions: the independent estimate
  // is about twice the paper's 35 mm (measured 71 mm, 10x dob_ancc_plus).
  EXPECT_GT(Get(dob, "max_tracking_error_m"), 0.035);
  EXPECT_GT(Get(dob, "max_tracking_error_m"), 5.0 * Get(on, "max_tracking_error_m"));
  EXPECT_LT(Get(dob, "compensation_efficiency"), Get(on, "compensation_efficiency"));
}

TEST(DobAnccPlusTargets, RealisticSeaState4KeepsRmsEfficiencyAndBeatsPredictionOffAndDobAncc) {
  const nlohmann::json on = RunScenario("realistic_sea_state4");
  const nlohmann::json off = RunScenario("realistic_sea_state4", kPredictionOff);
  const nlohmann::json dob = RunScenario("realistic_sea_state4", "--set controller.type=dob_ancc");
  Print("realistic_sea_state4 dob_ancc_plus", on);
  Print("realistic_sea_state4 prediction off", off);
  Print("realistic_sea_state4 dob_ancc", dob);
  ExpectCompleteWithoutFault(on, "dob_ancc_plus");
  ExpectCompleteWithoutFault(off, "prediction off");
  ExpectCompleteWithoutFault(dob, "dob_ancc");
  EXPECT_GE(Get(on, "compensation_efficiency_rms"), 0.97);  // the target
  ExpectMeasured(on, "compensation_efficiency_rms", 0.996461);
  ExpectMeasured(on, "max_tracking_error_m", 6.510e-3);
  ExpectMeasured(on, "rms_tracking_error_m", 1.584e-3);
  ExpectMeasured(off, "rms_tracking_error_m", 9.240e-3);
  ExpectMeasured(dob, "rms_tracking_error_m", 14.53e-3);
  // Measured 9.5 mm RMS off against 1.4 mm on.
  EXPECT_GT(Get(off, "rms_tracking_error_m"), 2.0 * Get(on, "rms_tracking_error_m"));
  EXPECT_LT(Get(off, "compensation_efficiency_rms"), Get(on, "compensation_efficiency_rms"));
  // dob_ancc: measured 14.5 mm RMS, efficiency (σ) 0.965.
  EXPECT_GT(Get(dob, "rms_tracking_error_m"), 3.0 * Get(on, "rms_tracking_error_m"));
  EXPECT_LT(Get(dob, "compensation_efficiency_rms"), Get(on, "compensation_efficiency_rms"));
}

TEST(DobAnccPlusTargets, TruePlantParametersChangeTheResultWithTheControllerFixed) {
  // No cheating: the controller's configuration is the same in every run; only plant.* (the
  // truth) changes. Friction 4x the nominal instead of 2x: the observer must carry twice the
  // error (measured 11.6 mm against 3.5 mm max). A 60 t payload instead of 50 t changes the
  // record too (the controller still assumes 55 t).
  const nlohmann::json base = RunScenario("realistic_sine");
  ExpectCompleteWithoutFault(base, "base");
  const nlohmann::json friction =
      RunScenario("realistic_sine", "--set plant.F_c_N=8000 --set plant.F_s_N=12000");
  const nlohmann::json mass = RunScenario("realistic_sine", "--set plant.payload_mass_kg=60000");
  const nlohmann::json valve =
      RunScenario("realistic_sine", "--set plant.spool_natural_frequency_Hz=10");
  Print("realistic_sine friction 4x nominal", friction);
  Print("realistic_sine payload 60 t", mass);
  Print("realistic_sine 10 Hz spool", valve);
  for (const auto* r : {&friction, &mass, &valve}) ExpectCompleteWithoutFault(*r, "variant");
  EXPECT_GT(Get(friction, "max_tracking_error_m"), 1.5 * Get(base, "max_tracking_error_m"));
  EXPECT_GT(Get(valve, "max_tracking_error_m"), 1.5 * Get(base, "max_tracking_error_m"));
  EXPECT_NE(Get(mass, "rms_tracking_error_m"), Get(base, "rms_tracking_error_m"));
  EXPECT_NE(Get(mass, "hydraulic_energy_J"), Get(base, "hydraulic_energy_J"));
  // Sensor impairments apply as configured: without the MRU noise the record differs.
  const nlohmann::json quiet = RunScenario("realistic_sine", "--set sensors.mru.noise_std=0");
  EXPECT_NE(Get(quiet, "rms_tracking_error_m"), Get(base, "rms_tracking_error_m"));
}

TEST(DobAnccPlusTargets, FullCraneVariantsAsMeasuredAndBeatPredictionOffAndDobAncc) {
  // 120 s each (about 5 s and 13 s of wall time). The crane-tip heave comes from the MRU heave,
  // roll and pitch through the TipReferenced wrapper; metrics use the true tip.
  const nlohmann::json sine = RunScenario("crane_realistic_sine");
  const nlohmann::json sea = RunScenario("crane_realistic_sea_state4");
  // The comparisons on the sine (about 5 s each). dob_ancc with the supervisor off: with it on,
  // this fault-free run raises a false valve_flow_mismatch within 2 s and locks the cylinder
  // (issue 17 part 4, README), which would leave nothing to compare.
  const nlohmann::json off = RunScenario("crane_realistic_sine", kPredictionOff);
  const nlohmann::json dob =
      RunScenario("crane_realistic_sine",
                  "--set controller.type=dob_ancc --set controller.supervisor.enabled=false");
  Print("crane_realistic_sine dob_ancc_plus", sine);
  Print("crane_realistic_sea_state4 dob_ancc_plus", sea);
  Print("crane_realistic_sine prediction off", off);
  Print("crane_realistic_sine dob_ancc, supervisor off", dob);
  ExpectCompleteWithoutFault(sine, "crane sine");
  ExpectCompleteWithoutFault(sea, "crane sea");
  ExpectCompleteWithoutFault(off, "crane sine, prediction off");
  ExpectCompleteWithoutFault(dob, "crane sine, dob_ancc");
  for (const auto* s : {&sine, &sea}) {  // the targets
    EXPECT_GE(Get(*s, "compensation_efficiency"), 0.95);
    EXPECT_GE(Get(*s, "compensation_efficiency_rms"), 0.95);
  }
  // As measured on the flexible crane with the boom-deflection compensation, the scenarios'
  // default (docs/crane.md "Compensating the boom's deflection"; rigid: 10.76 / 5.898 mm,
  // 0.997825 / 0.998469 on the sine, 9.992 / 6.207 mm, 0.983572 / 0.986087 in the sea, 51.77 mm
  // prediction off, 1.1960 m dob_ancc; flexible uncompensated: 18.759 / 11.922 mm on the sine,
  // 14.213 / 6.383 mm in the sea, 46.41 mm prediction off, 0.8351 m dob_ancc; the dob_ancc
  // figures are of its unbounded observer). dob_ancc: 1.1783 m before the stroke
  // shaper's hysteresis and hold (docs/stroke-management.md §3), 0.8185 m before its same-instant
  // rejoin gap (same section, "Independent of the sample period"), 1.2915 m after it and before
  // the equilibrium start (docs/crane.md); 0.19762 m with its observer bounded at the cylinder's
  // capacity (docs/dob-ancc.md §11, off by default).
  ExpectMeasured(sine, "max_tracking_error_m", 10.852e-3);
  ExpectMeasured(sine, "rms_tracking_error_m", 4.549e-3);
  ExpectMeasured(sine, "compensation_efficiency", 0.995624);
  ExpectMeasured(sine, "compensation_efficiency_rms", 0.997104);
  ExpectMeasured(sea, "max_tracking_error_m", 11.874e-3);
  ExpectMeasured(sea, "rms_tracking_error_m", 5.099e-3);
  ExpectMeasured(sea, "compensation_efficiency", 0.978301);
  ExpectMeasured(sea, "compensation_efficiency_rms", 0.983604);
  ExpectMeasured(off, "max_tracking_error_m", 41.75e-3);
  ExpectMeasured(dob, "max_tracking_error_m", 1.0106);
  // The prediction and dob_ancc_plus's other parts are what the efficiency gate cannot see:
  // without them the error is 3.9x (prediction off; 4.8x on the rigid crane) and 93x
  // (dob_ancc) larger.
  EXPECT_GT(Get(off, "max_tracking_error_m"), 2.0 * Get(sine, "max_tracking_error_m"));
  EXPECT_GT(Get(off, "rms_tracking_error_m"), 2.0 * Get(sine, "rms_tracking_error_m"));
  EXPECT_GT(Get(dob, "max_tracking_error_m"), 10.0 * Get(sine, "max_tracking_error_m"));
  EXPECT_LT(Get(dob, "compensation_efficiency"), Get(sine, "compensation_efficiency"));
  // The hoist line's tension peaks are in the extremes (docs/extremes.md): 120 s is too short for
  // a fit, the peaks are there.
  EXPECT_GT(sea.at("extremes").at("line_tension").at("peaks").at("count").get<int>(), 0);
}

TEST(DobAnccPlusTargets, BadPredictorSettingIsRefusedByKey) {
  // id_period_s · omega_max must stay below π: exit status 2 and the key in the message.
  const fs::path err =
      fs::temp_directory_path() / ("ahcsim_plus_err_" + std::to_string(::getpid()) + ".txt");
  const std::string cmd = std::string(AHCSIM_BINARY) +
                          " run scenarios/realistic_sine.toml -q --set "
                          "controller.dob_ancc_plus.predictor.id_period_s=5 -o " +
                          (fs::temp_directory_path() / "ahcsim_plus_never").string() + " 2>" +
                          err.string();
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  std::ifstream in(err);
  std::string message((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(message.find("controller.dob_ancc_plus.predictor.id_period_s"), std::string::npos)
      << message;
  fs::remove(err);
}

}  // namespace

// Issue 9 targets, end to end through the CLI on the shipped realistic scenarios: dob_ancc_plus
// holds ±35 mm with real sensors, a real valve and a wrong model. Values are asserted as
// measured; the targets are the (docs/dob-ancc-plus.md §8 has the numbers).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

namespace {

namespace fs = std::filesystem;

// Runs a scenario with --set overrides and returns its summary.json.
nlohmann::json RunScenario(const std::string& scenario, const std::string& sets = "") {
  static int counter = 0;
  const fs::path dir = fs::temp_directory_path() / ("ahcsim_plus_" + std::to_string(::getpid()) +
                                                    "_" + std::to_string(counter++));
  fs::remove_all(dir);
  const std::string cmd = std::string(AHCSIM_BINARY) + " run scenarios/" + scenario +
                          ".toml -q --set output.plots=false " + sets + " -o " + dir.string();
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  nlohmann::json summary;
  std::ifstream(dir / "summary.json") >> summary;
  fs::remove_all(dir);
  return summary;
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

TEST(DobAnccPlusTargets, RealisticSineHolds35mmAndBeatsPredictionOffAndDobAncc) {
  const nlohmann::json on = RunScenario("realistic_sine");
  const nlohmann::json off = RunScenario("realistic_sine", kPredictionOff);
  const nlohmann::json dob = RunScenario("realistic_sine", "--set controller.type=dob_ancc");
  Print("realistic_sine dob_ancc_plus", on);
  Print("realistic_sine prediction off", off);
  Print("realistic_sine dob_ancc", dob);
  EXPECT_EQ(on.at("controller").get<std::string>(), "dob_ancc_plus");
  EXPECT_LE(Get(on, "max_tracking_error_m"), 0.035);
  EXPECT_GE(Get(on, "compensation_efficiency"), 0.985);
  // Off: the 20 ms latency and the valve lag come back (measured 43 mm max, 30 mm RMS against
  // 3.5 and 1.2 mm). "Measurably": at least 3x on both.
  EXPECT_GT(Get(off, "max_tracking_error_m"), 3.0 * Get(on, "max_tracking_error_m"));
  EXPECT_GT(Get(off, "rms_tracking_error_m"), 3.0 * Get(on, "rms_tracking_error_m"));
  EXPECT_LT(Get(off, "compensation_efficiency"), Get(on, "compensation_efficiency"));
  // The paper-faithful controller under the same conditions: the independent estimate
  // is about twice the paper's 35 mm (measured 71 mm, 20x dob_ancc_plus).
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
  EXPECT_GE(Get(on, "compensation_efficiency_rms"), 0.97);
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
  const nlohmann::json friction =
      RunScenario("realistic_sine", "--set plant.F_c_N=8000 --set plant.F_s_N=12000");
  const nlohmann::json mass = RunScenario("realistic_sine", "--set plant.payload_mass_kg=60000");
  const nlohmann::json valve =
      RunScenario("realistic_sine", "--set plant.spool_natural_frequency_Hz=10");
  Print("realistic_sine friction 4x nominal", friction);
  Print("realistic_sine payload 60 t", mass);
  Print("realistic_sine 10 Hz spool", valve);
  EXPECT_GT(Get(friction, "max_tracking_error_m"), 1.5 * Get(base, "max_tracking_error_m"));
  EXPECT_GT(Get(valve, "max_tracking_error_m"), 1.5 * Get(base, "max_tracking_error_m"));
  EXPECT_NE(Get(mass, "rms_tracking_error_m"), Get(base, "rms_tracking_error_m"));
  EXPECT_NE(Get(mass, "hydraulic_energy_J"), Get(base, "hydraulic_energy_J"));
  // Sensor impairments apply as configured: without the MRU noise the record differs.
  const nlohmann::json quiet = RunScenario("realistic_sine", "--set sensors.mru.noise_std=0");
  EXPECT_NE(Get(quiet, "rms_tracking_error_m"), Get(base, "rms_tracking_error_m"));
}

TEST(DobAnccPlusTargets, FullCraneVariantsKeepEfficiencyAbove95Percent) {
  // 120 s each (about 5 s and 13 s of wall time). The crane-tip heave comes from the MRU heave,
  // roll and pitch through the TipReferenced wrapper; metrics use the true tip.
  const nlohmann::json sine = RunScenario("crane_realistic_sine");
  const nlohmann::json sea = RunScenario("crane_realistic_sea_state4");
  Print("crane_realistic_sine dob_ancc_plus", sine);
  Print("crane_realistic_sea_state4 dob_ancc_plus", sea);
  for (const auto* s : {&sine, &sea}) {
    EXPECT_GE(Get(*s, "compensation_efficiency"), 0.95);
    EXPECT_GE(Get(*s, "compensation_efficiency_rms"), 0.95);
  }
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

#include "app/dob_ancc_plus_keys.h"

#include <stdexcept>
#include <string>

#include "plugins/hydraulic/control/dob_ancc_plus.h"

namespace ahcsim {
namespace {

KeySpec Number(std::string key, std::string unit, double def, double min, double max,
               std::string description, bool min_inclusive = true) {
  KeySpec k;
  k.key = std::move(key);
  k.type = KeyType::kNumber;
  k.unit = std::move(unit);
  k.default_number = def;
  k.min = min;
  k.max = max;
  k.min_inclusive = min_inclusive;
  k.description = std::move(description);
  return k;
}

KeySpec Positive(std::string key, std::string unit, double def, double max, std::string desc) {
  return Number(std::move(key), std::move(unit), def, 0.0, max, std::move(desc), false);
}

KeySpec Flag(std::string key, bool def, std::string description) {
  KeySpec k;
  k.key = std::move(key);
  k.type = KeyType::kBool;
  k.default_bool = def;
  k.description = std::move(description);
  return k;
}

KeySpec Integer(std::string key, double def, double min, double max, std::string description) {
  KeySpec k = Number(std::move(key), "1", def, min, max, std::move(description));
  k.type = KeyType::kInteger;
  return k;
}

const std::string kNominal = "controller.nominal.";
const std::string kPlus = "controller.dob_ancc_plus.";
const std::string kPredictor = "controller.dob_ancc_plus.predictor.";

}  // namespace

void AddDobAnccPlusKeys(ScenarioSchema& s) {
  // The controller's model of the loads and of the spool (dob_ancc_plus only).
  s.Add(Number(kNominal + "b1_N_s_per_m", "N*s/m", 5000, 0, 1e9, "controller's viscous friction"));
  s.Add(Number(kNominal + "F_c_N", "N", 2000, 0, 1e8, "controller's Coulomb friction"));
  s.Add(Number(kNominal + "F_s_N", "N", 3000, 0, 1e8, "controller's static friction"));
  s.Add(Positive(kNominal + "v_s_m_per_s", "m/s", 0.05, 10, "controller's Stribeck velocity"));
  s.Add(Positive(kNominal + "v_eps_m_per_s", "m/s", 0.01, 1,
                 "controller's friction tanh width (wider than the plant's: noise)"));
  s.Add(Number(kNominal + "b2_kg_per_m", "kg/m", 9840, 0, 1e9, "controller's quadratic drag"));
  KeySpec spool;
  spool.key = kNominal + "spool_dynamics";
  spool.type = KeyType::kText;
  spool.default_text = "second_order";
  spool.choices = {"none", "second_order"};
  spool.description = "controller's valve: ideal, or a second-order spool";
  s.Add(spool);
  s.Add(Positive(kNominal + "spool_natural_frequency_Hz", "Hz", 15, 1e4,
                 "controller's spool bandwidth (datasheet)"));
  s.Add(Positive(kNominal + "spool_damping_ratio", "1", 0.7, 10, "controller's spool damping"));

  s.Add(Positive(kPlus + "k11", "1/s", 2, 1e6, "position error gain"));
  s.Add(Positive(kPlus + "k21", "1/s", 8, 1e6, "velocity error gain"));
  s.Add(Positive(kPlus + "k13", "1/s", 20, 1e6, "load-pressure error gain"));
  s.Add(Positive(kPlus + "observer_bandwidth_rad_per_s", "rad/s", 15, 1e4,
                 "extended-state observer bandwidth"));
  s.Add(
      Flag(kPlus + "prediction", true,
           "heave prediction over the MRU latency and the actuation lag; false: raw MRU signals"));
  s.Add(Flag(kPlus + "spool_compensation", true, "spool step (command-filtered backstepping)"));
  s.Add(Number(kPlus + "spool_pole", "1", 0.3, 0, 0.99, "spool step: reference-model pole p"));
  s.Add(Number(kPlus + "actuation_lead_s", "s", -1, -1, 1,
               "prediction lead over the actuation lag; < 0: 2 zeta/omega_v + T/2"));

  s.Add(Integer(kPredictor + "modes", 2, 1, 2, "dominant wave modes in the Kalman filter"));
  s.Add(Positive(kPredictor + "omega1_rad_per_s", "rad/s", 0.6, 100, "initial frequency, mode 1"));
  s.Add(Positive(kPredictor + "omega2_rad_per_s", "rad/s", 1.2, 100, "initial frequency, mode 2"));
  s.Add(Positive(kPredictor + "omega_min_rad_per_s", "rad/s", 0.2, 100, "identified band, low"));
  s.Add(Positive(kPredictor + "omega_max_rad_per_s", "rad/s", 3.0, 100, "identified band, high"));
  s.Add(Number(kPredictor + "mru_delay_s", "s", 0.02, 0, 1, "MRU latency (datasheet)"));
  s.Add(Positive(kPredictor + "heave_noise_std_m", "m", 0.005, 10, "MRU heave noise σ"));
  s.Add(Positive(kPredictor + "rate_noise_std_m_per_s", "m/s", 0.005, 10, "MRU rate noise σ"));
  s.Add(Number(kPredictor + "accel_noise_std_m_per_s2", "m/s^2", 0.005, 0, 10,
               "MRU acceleration noise σ"));
  s.Add(Number(kPredictor + "accel_model_std_m_per_s2", "m/s^2", 0.02, 0, 10,
               "acceleration mismatch of the few-mode model"));
  s.Add(Positive(kPredictor + "mode_psd_m2_per_s3", "m^2/s^3", 1e-2, 1e3,
                 "white acceleration driving each mode"));
  s.Add(Number(kPredictor + "bias_psd_m2_per_s", "m^2/s", 1e-6, 0, 1e3,
               "random walk of the mean heave"));
  s.Add(Flag(kPredictor + "identify", true, "identify the mode frequencies online"));
  s.Add(Positive(kPredictor + "id_period_s", "s", 0.5, 100, "identification decimation period"));
  s.Add(Number(kPredictor + "id_forgetting", "1", 0.99, 0.5, 1, "RLS forgetting factor", false));
  s.Add(Integer(kPredictor + "id_warmup_samples", 20, 0, 100000,
                "decimated samples before the identified frequencies are used"));
}

std::shared_ptr<const Controller> BuildDobAnccPlus(const Scenario& s) {
  DobAnccPlusConfig c;
  NominalModel& n = c.nominal;
  n.mass_kg = s.Number(kNominal + "mass_kg");
  n.A_i_m2 = s.Number(kNominal + "A_i_m2");
  n.A_o_m2 = s.Number(kNominal + "A_o_m2");
  n.stroke_m = s.Number(kNominal + "stroke_m");
  n.V_i_dead_m3 = s.Number(kNominal + "V_i_dead_m3");
  n.V_o_dead_m3 = s.Number(kNominal + "V_o_dead_m3");
  n.beta_Pa = s.Number(kNominal + "beta_Pa");
  n.C_ip_m3_per_s_Pa = s.Number(kNominal + "C_ip_m3_per_s_Pa");
  n.P_s_Pa = s.Number(kNominal + "P_s_Pa");
  n.P_t_Pa = s.Number(kNominal + "P_t_Pa");
  n.k_v = s.Number(kNominal + "k_v");
  NominalLoads& l = c.loads;
  l.b1_N_s_per_m = s.Number(kNominal + "b1_N_s_per_m");
  l.F_c_N = s.Number(kNominal + "F_c_N");
  l.F_s_N = s.Number(kNominal + "F_s_N");
  l.v_s_m_per_s = s.Number(kNominal + "v_s_m_per_s");
  l.v_eps_m_per_s = s.Number(kNominal + "v_eps_m_per_s");
  l.b2_kg_per_m = s.Number(kNominal + "b2_kg_per_m");
  l.spool_dynamics = s.Text(kNominal + "spool_dynamics") == "second_order";
  l.spool_natural_frequency_Hz = s.Number(kNominal + "spool_natural_frequency_Hz");
  l.spool_damping_ratio = s.Number(kNominal + "spool_damping_ratio");
  c.k11 = s.Number(kPlus + "k11");
  c.k21 = s.Number(kPlus + "k21");
  c.k13 = s.Number(kPlus + "k13");
  c.observer_bandwidth_rad_per_s = s.Number(kPlus + "observer_bandwidth_rad_per_s");
  c.predictor_enabled = s.Flag(kPlus + "prediction");
  c.actuation_lead_s = s.Number(kPlus + "actuation_lead_s");
  c.spool_compensation = s.Flag(kPlus + "spool_compensation");
  c.spool_pole = s.Number(kPlus + "spool_pole");
  HeavePredictorConfig& p = c.predictor;
  p.modes = static_cast<int>(s.Integer(kPredictor + "modes"));
  p.initial_omega_rad_per_s = {s.Number(kPredictor + "omega1_rad_per_s"),
                               s.Number(kPredictor + "omega2_rad_per_s")};
  p.omega_min_rad_per_s = s.Number(kPredictor + "omega_min_rad_per_s");
  p.omega_max_rad_per_s = s.Number(kPredictor + "omega_max_rad_per_s");
  p.mru_delay_s = s.Number(kPredictor + "mru_delay_s");
  p.heave_noise_std_m = s.Number(kPredictor + "heave_noise_std_m");
  p.rate_noise_std_m_per_s = s.Number(kPredictor + "rate_noise_std_m_per_s");
  p.accel_noise_std_m_per_s2 = s.Number(kPredictor + "accel_noise_std_m_per_s2");
  p.accel_model_std_m_per_s2 = s.Number(kPredictor + "accel_model_std_m_per_s2");
  p.mode_process_psd_m2_per_s3 = s.Number(kPredictor + "mode_psd_m2_per_s3");
  p.bias_process_psd_m2_per_s = s.Number(kPredictor + "bias_psd_m2_per_s");
  p.identify = s.Flag(kPredictor + "identify");
  p.id_period_s = s.Number(kPredictor + "id_period_s");
  p.id_forgetting = s.Number(kPredictor + "id_forgetting");
  p.id_warmup_samples = static_cast<int>(s.Integer(kPredictor + "id_warmup_samples"));
  try {
    return MakeDobAnccPlus(c);
  } catch (const std::invalid_argument& e) {
    std::string what = e.what();
    const std::string prefix = "dob_ancc_plus: ";
    if (what.rfind(prefix, 0) == 0) what = what.substr(prefix.size());
    const bool nominal = what.rfind("nominal.", 0) == 0;
    throw ScenarioError(s.source_file() + ": " + (nominal ? "controller." : kPlus) + what);
  }
}

}  // namespace ahcsim

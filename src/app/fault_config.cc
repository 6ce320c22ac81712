#include "app/fault_config.h"

#include "app/build.h"
#include "config/schema_literals.h"
#include "io/number_format.h"
#include "plugins/hydraulic/control/controller_kinds.h"
#include "plugins/hydraulic/control/fault_supervisor.h"

namespace ahcsim {
namespace {

using namespace schema_literals;  // NOLINT: the literal keys below

// A fault's start time: optional; giving it switches the fault on.
KeySpec Start(const std::string& fault, const std::string& description) {
  KeySpec k = Number("faults." + fault + ".start_s", "s", 0, 0, 1e6, description, false);
  k.has_default = false;
  return k;
}

constexpr const char* kFaultNames[] = {"mru_dropout",         "mru_bias_drift", "stroke_sensor",
                                       "pressure_transducer", "valve_stuck",    "supply_loss"};

bool On(const Scenario& s, const std::string& fault) {
  return s.Has("faults." + fault + ".start_s");
}

// A [faults.X] table without its start time is a mistake, not a fault switched off.
void RequireStarts(const Scenario& s) {
  for (const std::string& key : s.explicit_keys()) {
    for (const char* fault : kFaultNames) {
      const std::string prefix = std::string("faults.") + fault + ".";
      if (key.rfind(prefix, 0) == 0 && !On(s, fault))
        throw ScenarioError(s.source_file() + ": " + prefix + "start_s: required when any faults." +
                            fault + ".* key is given (valid: (0, 1e6] s)");
    }
  }
}

SignalFault Signal(const Scenario& s, const std::string& fault) {
  SignalFault f;
  f.enabled = On(s, fault);
  if (!f.enabled) return f;
  f.start_s = s.Number("faults." + fault + ".start_s");
  f.mode = ParseSignalFaultMode(s.Text("faults." + fault + ".mode"));
  return f;
}

const std::string kSupervisor = "controller.supervisor.";

FaultSupervisorConfig SupervisorConfig(const Scenario& s) {
  FaultSupervisorConfig c;
  c.nominal = ReadNominalModel(s.values());
  FaultSupervisorParams().Read(s.values(), kSupervisor, &c);
  // The datasheet spool the controllers are told about (controller.nominal.spool_*).
  const NominalLoads loads = ReadNominalLoads(s.values());
  c.spool_dynamics = loads.spool_dynamics;
  c.spool_natural_frequency_Hz = loads.spool_natural_frequency_Hz;
  c.spool_damping_ratio = loads.spool_damping_ratio;
  return c;
}

}  // namespace

void AddFaultKeys(ScenarioSchema& s) {
  s.Add(Start("mru_dropout", "MRU output lost from this time on"));
  s.Add(Choice("faults.mru_dropout.mode", "freeze", {"freeze", "nan"},
               "freeze: every MRU channel holds its last value; nan: reads NaN"));
  s.Add(Start("mru_bias_drift", "MRU heave starts drifting at this time"));
  s.Add(Number("faults.mru_bias_drift.rate_m_per_s", "m/s", 0.01, -10, 10,
               "heave bias growth rate: heave += rate·(t − start_s)"));
  s.Add(Start("stroke_sensor", "stroke sensor (stroke and stroke rate) fails at this time"));
  s.Add(Choice("faults.stroke_sensor.mode", "freeze", {"freeze", "nan", "zero"},
               "freeze: holds the last value; nan: reads NaN; zero: reads 0"));
  s.Add(Start("pressure_transducer", "a chamber pressure transducer fails at this time"));
  s.Add(Choice("faults.pressure_transducer.chamber", "i", {"i", "o"},
               "i: piston chamber; o: rod chamber"));
  s.Add(Choice("faults.pressure_transducer.mode", "freeze", {"freeze", "nan", "zero"},
               "freeze: holds the last value; nan: reads NaN; zero: reads 0 Pa"));
  s.Add(Start("valve_stuck", "the servo-valve spool sticks at its position at this time"));
  s.Add(Start("supply_loss", "supply pressure starts falling to tank pressure at this time"));
  s.Add(Number("faults.supply_loss.ramp_s", "s", 0, 0, 1e6,
               "time for the supply pressure to reach tank; 0: at once"));

  KeySpec enabled;
  enabled.key = kSupervisor + "enabled";
  enabled.type = KeyType::kBool;
  enabled.default_bool = true;
  enabled.description =
      "fault supervisor around every controller but passive and open_loop: detects sensor and "
      "actuator faults from the measurements and goes to the safe state (docs/faults.md)";
  s.Add(enabled);
  s.Add(FaultSupervisorParams().Specs(kSupervisor));
}

void ApplyFaults(const Scenario& s, SimulationConfig* c) {
  RequireStarts(s);
  SensorFaultConfig& f = c->sensors.faults;
  f.mru_dropout = Signal(s, "mru_dropout");
  if (On(s, "mru_bias_drift")) {
    f.mru_bias_drift = true;
    f.mru_bias_drift_start_s = s.Number("faults.mru_bias_drift.start_s");
    f.mru_bias_drift_rate_m_per_s = s.Number("faults.mru_bias_drift.rate_m_per_s");
  }
  f.stroke = Signal(s, "stroke_sensor");
  f.pressure = Signal(s, "pressure_transducer");
  f.pressure_chamber = s.Text("faults.pressure_transducer.chamber") == "o"
                           ? PressureChamber::kRod
                           : PressureChamber::kPiston;
  const std::string cyl = c->cylinder_instance + ":";
  if (On(s, "valve_stuck"))
    c->plugin_overrides[cyl + "fault_valve_stuck_s"] =
        ShortestNumber(s.Number("faults.valve_stuck.start_s"));
  if (On(s, "supply_loss")) {
    c->plugin_overrides[cyl + "fault_supply_loss_s"] =
        ShortestNumber(s.Number("faults.supply_loss.start_s"));
    c->plugin_overrides[cyl + "fault_supply_loss_ramp_s"] =
        ShortestNumber(s.Number("faults.supply_loss.ramp_s"));
  }

  const std::string& type = s.Text("controller.type");
  if (!s.Flag("controller.supervisor.enabled") || type == "passive" || type == "open_loop") return;
  const FaultSupervisorConfig config = SupervisorConfig(s);
  try {
    c->controller = MakeFaultSupervisor(c->controller, config);
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(s.source_file() + ": controller.supervisor." + e.what());
  }
}

std::vector<InjectedFault> InjectedFaults(const Scenario& s) {
  std::vector<InjectedFault> out;
  for (const char* fault : kFaultNames) {
    if (!On(s, fault)) continue;
    const std::string p = std::string("faults.") + fault + ".";
    InjectedFault f{fault, s.Number(p + "start_s"), ""};
    if (s.Has(p + "mode")) f.detail = "mode " + s.Text(p + "mode");
    if (std::string(fault) == "pressure_transducer")
      f.detail += ", chamber " + s.Text(p + "chamber");
    if (std::string(fault) == "mru_bias_drift")
      f.detail = "rate " + FormatNumber(s.Number(p + "rate_m_per_s")) + " m/s";
    if (std::string(fault) == "supply_loss")
      f.detail = "ramp " + FormatNumber(s.Number(p + "ramp_s")) + " s";
    out.push_back(f);
  }
  return out;
}

std::vector<FaultOutcome> FaultOutcomes(const std::vector<InjectedFault>& faults,
                                        const std::vector<Event>& events) {
  constexpr double kSlack_s = 1e-9;
  std::vector<FaultOutcome> out;
  for (const InjectedFault& f : faults) {
    FaultOutcome o;
    o.fault = f;
    for (const Event& e : events) {
      if (e.time_s < f.start_s - kSlack_s) continue;
      if (!o.detected && e.type == "fault_detected") {
        o.detected = true;
        o.detected_s = e.time_s;
        o.detector = e.detail.substr(0, e.detail.find(':'));
      }
      if (!o.safe && e.type == "safe_state") {
        o.safe = true;
        o.safe_s = e.time_s;
      }
    }
    out.push_back(o);
  }
  return out;
}

nlohmann::ordered_json FaultReportJson(const Scenario& scenario, const std::vector<Event>& events) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const FaultOutcome& o : FaultOutcomes(InjectedFaults(scenario), events)) {
    nlohmann::ordered_json j;
    j["fault"] = o.fault.name;
    j["start_s"] = o.fault.start_s;
    j["detail"] = o.fault.detail;
    j["detected_s"] = o.detected ? nlohmann::ordered_json(o.detected_s) : nullptr;
    j["detector"] = o.detected ? nlohmann::ordered_json(o.detector) : nullptr;
    j["detection_latency_s"] =
        o.detected ? nlohmann::ordered_json(o.detected_s - o.fault.start_s) : nullptr;
    j["safe_state_s"] = o.safe ? nlohmann::ordered_json(o.safe_s) : nullptr;
    j["safe_state_latency_s"] =
        o.safe ? nlohmann::ordered_json(o.safe_s - o.fault.start_s) : nullptr;
    list.push_back(j);
  }
  return list;
}

}  // namespace ahcsim

#include "sensors/sensor_faults.h"

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ahcsim {
namespace {

// State layout: frozen MRU channels, frozen stroke and rate, the frozen transducer, then one
// "latched" flag per sensor (1 once the freeze has captured its value).
constexpr int kMruSlot = 0;
constexpr int kMruChannels = 9;
constexpr int kStrokeSlot = kMruSlot + kMruChannels;
constexpr int kPressureSlot = kStrokeSlot + 2;
constexpr int kLatchedMru = kPressureSlot + 1;
constexpr int kLatchedStroke = kLatchedMru + 1;
constexpr int kLatchedPressure = kLatchedStroke + 1;
static_assert(kLatchedPressure + 1 == SensorFaults::kStateSize);

// Measurements are compared against start_s on the exact controller clock k·dt; the slack
// absorbs the rounding of start_s itself (30.0 is not a multiple of 0.001 in binary).
constexpr double kStartSlack_s = 1e-9;

bool Active(const SignalFault& f, double t_s) {
  return f.enabled && t_s >= f.start_s - kStartSlack_s;
}

std::array<double*, kMruChannels> MruFields(Measurements& m) {
  return {&m.heave_m,
          &m.heave_rate_m_per_s,
          &m.heave_accel_m_per_s2,
          &m.roll_rad,
          &m.pitch_rad,
          &m.roll_rate_rad_per_s,
          &m.pitch_rate_rad_per_s,
          &m.roll_accel_rad_per_s2,
          &m.pitch_accel_rad_per_s2};
}

// (mode, fields, their frozen copies in state, latched flag) => fields as the broken sensor
// reads them. The first faulty sample captures the values a freeze then holds.
template <std::size_t N>
void Break(SignalFaultMode mode, const std::array<double*, N>& fields, std::span<double> state,
           int slot, int latched_slot) {
  switch (mode) {
    case SignalFaultMode::kFreeze:
      if (state[latched_slot] == 0.0) {
        for (std::size_t i = 0; i < N; ++i) state[slot + static_cast<int>(i)] = *fields[i];
        state[latched_slot] = 1.0;
      }
      for (std::size_t i = 0; i < N; ++i) *fields[i] = state[slot + static_cast<int>(i)];
      break;
    case SignalFaultMode::kNan:
      for (double* f : fields) *f = std::numeric_limits<double>::quiet_NaN();
      break;
    case SignalFaultMode::kZero:
      for (double* f : fields) *f = 0.0;
      break;
  }
}

void CheckStart(const SignalFault& f, const std::string& key) {
  if (f.enabled && !(std::isfinite(f.start_s) && f.start_s >= 0.0))
    throw std::invalid_argument(key + ".start_s: must be finite and >= 0");
}

}  // namespace

SignalFaultMode ParseSignalFaultMode(const std::string& text) {
  if (text == "freeze") return SignalFaultMode::kFreeze;
  if (text == "nan") return SignalFaultMode::kNan;
  if (text == "zero") return SignalFaultMode::kZero;
  throw std::invalid_argument("mode = \"" + text + "\": must be \"freeze\", \"nan\" or \"zero\"");
}

SensorFaults::SensorFaults(const SensorFaultConfig& config) : config_(config) {
  CheckStart(config.mru_dropout, "faults.mru_dropout");
  if (config.mru_dropout.enabled && config.mru_dropout.mode == SignalFaultMode::kZero)
    throw std::invalid_argument(
        "faults.mru_dropout.mode = \"zero\": must be \"freeze\" or \"nan\"");
  if (config.mru_bias_drift) {
    if (!(std::isfinite(config.mru_bias_drift_start_s) && config.mru_bias_drift_start_s >= 0.0))
      throw std::invalid_argument("faults.mru_bias_drift.start_s: must be finite and >= 0");
    if (!std::isfinite(config.mru_bias_drift_rate_m_per_s))
      throw std::invalid_argument("faults.mru_bias_drift.rate_m_per_s: must be finite");
  }
  CheckStart(config.stroke, "faults.stroke_sensor");
  CheckStart(config.pressure, "faults.pressure_transducer");
}

void SensorFaults::Reset(std::span<double> state) const {
  for (double& v : state) v = 0.0;
}

Measurements SensorFaults::Apply(const Measurements& clean, std::span<double> state) const {
  Measurements m = clean;
  const double t = m.time_s;
  if (config_.mru_bias_drift && t >= config_.mru_bias_drift_start_s - kStartSlack_s)
    m.heave_m += config_.mru_bias_drift_rate_m_per_s * (t - config_.mru_bias_drift_start_s);
  if (Active(config_.mru_dropout, t))
    Break(config_.mru_dropout.mode, MruFields(m), state, kMruSlot, kLatchedMru);
  if (Active(config_.stroke, t))
    Break(config_.stroke.mode, std::array<double*, 2>{&m.stroke_m, &m.stroke_rate_m_per_s}, state,
          kStrokeSlot, kLatchedStroke);
  if (Active(config_.pressure, t)) {
    double* p = config_.pressure_chamber == PressureChamber::kPiston ? &m.P_i_Pa : &m.P_o_Pa;
    Break(config_.pressure.mode, std::array<double*, 1>{p}, state, kPressureSlot, kLatchedPressure);
  }
  return m;
}

}  // namespace ahcsim

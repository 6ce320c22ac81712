// Sensor faults (scenario faults.*): what a broken sensor gives, applied to the sensor layer's
// output after the sensor model (delay, noise, bias, quantisation, hold), so the controller sees
// exactly the broken reading. See docs/faults.md.
//
// Each fault starts at start_s (controller clock, t = k·dt >= start_s) and lasts to the end.
//   freeze: the channels hold the value they had at the first faulty sample
//   nan:    the channels read NaN (a lost message decoded as "no number")
//   zero:   the channels read exactly 0 (a cut cable on a 0-10 V input)
//   drift:  heave += rate·(t − start_s), the heave output only (a drifting MRU heave filter)
// The frozen values live in the sensor layer's userdata span; NaN is produced on output only,
// never stored, so the plugin state stays finite.
#pragma once

#include <span>
#include <string>

#include "sensors/measurements.h"

namespace ahcsim {

enum class SignalFaultMode { kFreeze, kNan, kZero };

struct SignalFault {
  bool enabled = false;
  double start_s = 0.0;
  SignalFaultMode mode = SignalFaultMode::kFreeze;
};

enum class PressureChamber { kPiston, kRod };  // "i" and "o"

struct SensorFaultConfig {
  SignalFault mru_dropout;  // every MRU channel: heave, rate, accel, roll, pitch and their rates
  bool mru_bias_drift = false;
  double mru_bias_drift_start_s = 0.0;
  double mru_bias_drift_rate_m_per_s = 0.0;
  SignalFault stroke;  // the stroke sensor: stroke and stroke rate
  SignalFault pressure;
  PressureChamber pressure_chamber = PressureChamber::kPiston;

  bool any() const {
    return mru_dropout.enabled || mru_bias_drift || stroke.enabled || pressure.enabled;
  }
};

// Parses "freeze" | "nan" | "zero"; throws std::invalid_argument otherwise.
SignalFaultMode ParseSignalFaultMode(const std::string& text);

class SensorFaults {
 public:
  // Throws std::invalid_argument naming the faults.* key for a non-finite start or rate, or a
  // mode the fault does not have (the MRU dropout has no "zero").
  explicit SensorFaults(const SensorFaultConfig& config);
  static constexpr int kStateSize = 15;
  void Reset(std::span<double> state) const;
  // (time t, the sensor model's measurements at t, state) => the faulty measurements.
  Measurements Apply(const Measurements& clean, std::span<double> state) const;

 private:
  SensorFaultConfig config_;
};

}  // namespace ahcsim

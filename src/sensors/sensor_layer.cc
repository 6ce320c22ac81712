#include "sensors/sensor_layer.h"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

#include "io/splitmix64.h"

namespace ahcsim {
namespace {

enum Channel : int {
  kHeave = 0,
  kHeaveRate,
  kHeaveAccel,
  kRoll,  // MRU attitude: roll, pitch and their rates and accelerations
  kPitch,
  kRollRate,
  kPitchRate,
  kRollAccel,
  kPitchAccel,
  kStroke,
  kStrokeRate,
  kPressureIn,
  kPressureOut,
  kLineTension,
};
enum GroupId : int { kMru = 0, kStrokeGroup, kPressure, kLoadCell };
constexpr int kNumGroups = 4;

// State layout: [next step index, held value per channel, previous stroke sample, histories].
constexpr int kStepSlot = 0;
constexpr int kHeldSlot = 1;
constexpr int kPrevStrokeSlot = kHeldSlot + SensorLayer::kNumChannels;
constexpr int kHistorySlot = kPrevStrokeSlot + 1;

constexpr double kMaxDelay_s = 10.0;
constexpr double kMaxDelaySteps = 1e6;
constexpr double kMaxStepsPerSample = 1e9;
// Relative slack when deciding that delay/dt or 1/(rate·dt) is an integer: 0.02/0.001 is
// 20.000000000000004 in doubles.
constexpr double kIntegerTolerance = 1e-9;

std::string Num(double v) {
  std::ostringstream out;
  out.precision(9);
  out << v;
  return out.str();
}

[[noreturn]] void Refuse(const std::string& field, double value, const std::string& range) {
  throw std::invalid_argument("sensors." + field + " = " + Num(value) + ": must be " + range);
}

void CheckNonNegative(const std::string& field, double value) {
  if (!(value >= 0.0) || !std::isfinite(value)) Refuse(field, value, "in [0, inf)");
}

void CheckFinite(const std::string& field, double value) {
  if (!std::isfinite(value)) Refuse(field, value, "finite");
}

// (field, rate, dt) => macro steps per sample; 0 Hz means every step.
int PeriodSteps(const std::string& field, double rate_hz, double dt_s) {
  if (rate_hz == 0.0) return 1;
  const std::string max_rate = Num(1.0 / dt_s) + " Hz at dt = " + Num(dt_s) + " s";
  const std::string range =
      "0 (every macro step) or 1/(n·dt) for an integer n in [1, 1e9], i.e. at most " + max_rate;
  if (!(rate_hz > 0.0) || !std::isfinite(rate_hz)) Refuse(field, rate_hz, range);
  const double steps = 1.0 / (rate_hz * dt_s);
  const double nearest = std::round(steps);
  if (nearest < 1.0 || nearest > kMaxStepsPerSample ||
      std::fabs(steps - nearest) > kIntegerTolerance * steps) {
    Refuse(field, rate_hz, range);
  }
  return static_cast<int>(nearest);
}

// (seed, channel, sample index) => N(0, 1) by Box–Muller on two uniforms from the hash;
// u1 ∈ (0, 1] keeps the log finite.
double StandardNormal(std::uint64_t seed, int channel, std::int64_t sample_index) {
  const std::uint64_t h1 =
      SplitMix64(SplitMix64(SplitMix64(seed) ^ static_cast<std::uint64_t>(channel)) ^
                 static_cast<std::uint64_t>(sample_index));
  const std::uint64_t h2 = SplitMix64(h1);
  const double u1 = static_cast<double>((h1 >> 11) + 1) * 0x1.0p-53;
  const double u2 = static_cast<double>(h2 >> 11) * 0x1.0p-53;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

std::array<double, SensorLayer::kNumChannels> TruthChannels(const PlantTruth& t) {
  return {t.heave_m,
          t.heave_rate_m_per_s,
          t.heave_accel_m_per_s2,
          t.roll_rad,
          t.pitch_rad,
          t.roll_rate_rad_per_s,
          t.pitch_rate_rad_per_s,
          t.roll_accel_rad_per_s2,
          t.pitch_accel_rad_per_s2,
          t.stroke_m,
          t.stroke_rate_m_per_s,
          t.P_i_Pa,
          t.P_o_Pa,
          t.line_tension_N};
}

void CheckSpan(std::span<double> state, int size) {
  if (state.size() != static_cast<std::size_t>(size)) {
    throw std::invalid_argument("SensorLayer: state span has " + std::to_string(state.size()) +
                                " doubles, state_size() is " + std::to_string(size));
  }
}

}  // namespace

SensorLayer::SensorLayer(const SensorLayerConfig& config, double macro_step_s)
    : config_(config), faults_(config.faults), dt_s_(macro_step_s) {
  static_assert(kPrevStrokeSlot == kHeldSlot + kNumChannels);
  if (!(macro_step_s > 0.0) || !std::isfinite(macro_step_s)) {
    throw std::invalid_argument("SensorLayer: macro step = " + Num(macro_step_s) +
                                " s: must be in (0, inf)");
  }
  const SensorImpairment* impairments[kNumGroups] = {&config.mru, &config.stroke, &config.pressure,
                                                     &config.load_cell};
  const char* names[kNumGroups] = {"mru", "stroke", "pressure", "load_cell"};
  const int first[kNumGroups] = {kHeave, kStroke, kPressureIn, kLineTension};
  const int count[kNumGroups] = {kStroke - kHeave, 2, 2, 1};
  int offset = kHistorySlot;
  for (int g = 0; g < kNumGroups; ++g) {
    const SensorImpairment& imp = *impairments[g];
    const std::string name = names[g];
    CheckNonNegative(name + ".noise_std", imp.noise_std);
    CheckFinite(name + ".bias", imp.bias);
    CheckNonNegative(name + ".quantisation", imp.quantisation);
    // The history holds delay/dt macro steps, so the delay is bounded in steps as well.
    const double max_delay_s = std::fmin(kMaxDelay_s, kMaxDelaySteps * dt_s_);
    if (!(imp.delay_s >= 0.0 && imp.delay_s <= max_delay_s)) {
      Refuse(name + ".delay_s", imp.delay_s, "in [0, " + Num(max_delay_s) + "] s");
    }
    Group& group = groups_[g];
    group.first_channel = first[g];
    group.num_channels = count[g];
    group.period_steps = PeriodSteps(name + ".rate_hz", imp.rate_hz, dt_s_);
    // delay = (n + f)·dt; snap to an integer n when within rounding of one.
    const double delay_steps = imp.delay_s / dt_s_;
    const double nearest = std::round(delay_steps);
    if (std::fabs(delay_steps - nearest) <= kIntegerTolerance * std::fmax(1.0, delay_steps)) {
      group.delay_steps = static_cast<int>(nearest);
      group.delay_fraction = 0.0;
    } else {
      group.delay_steps = static_cast<int>(std::floor(delay_steps));
      group.delay_fraction = delay_steps - std::floor(delay_steps);
    }
    // Reading truth at steps k − n and k − n − 1 needs n + 2 slots (n + 1 when f = 0).
    group.history_len = group.delay_steps + (group.delay_fraction > 0.0 ? 2 : 1);
    group.history_offset = offset;
    offset += group.history_len * group.num_channels;
    for (int c = group.first_channel; c < group.first_channel + group.num_channels; ++c) {
      noise_std_[c] = imp.noise_std;
      bias_[c] = imp.bias;
      quantum_[c] = imp.quantisation;
    }
  }
  faults_offset_ = offset;
  state_size_ = offset + SensorFaults::kStateSize;
  CheckNonNegative("mru.rate_noise_std", config.mru_rate_noise_std_m_per_s);
  CheckNonNegative("mru.accel_noise_std", config.mru_accel_noise_std_m_per_s2);
  // MRU bias and quantisation are the heave channel's; rate and accel get delay and own noise.
  noise_std_[kHeaveRate] = config.mru_rate_noise_std_m_per_s;
  noise_std_[kHeaveAccel] = config.mru_accel_noise_std_m_per_s2;
  bias_[kHeaveRate] = bias_[kHeaveAccel] = 0.0;
  quantum_[kHeaveRate] = quantum_[kHeaveAccel] = 0.0;
  // Attitude channels: the MRU's clock and delay, with their own noise, no bias or quantum.
  CheckNonNegative("mru.angle_noise_std", config.mru_angle_noise_std_rad);
  for (int c = kRoll; c <= kPitchAccel; ++c) bias_[c] = quantum_[c] = noise_std_[c] = 0.0;
  noise_std_[kRoll] = noise_std_[kPitch] = config.mru_angle_noise_std_rad;
  // A measured stroke rate gets the stroke sensor's clock and delay only.
  noise_std_[kStrokeRate] = bias_[kStrokeRate] = quantum_[kStrokeRate] = 0.0;
}

int SensorLayer::state_size() const {
  return state_size_;
}

// (channel, sample index, delayed truth) => quantise(delayed + bias + σ·N(seed, channel, j)).
double SensorLayer::Impair(int channel, std::int64_t sample_index, double delayed_value) const {
  double v = delayed_value + bias_[channel];
  if (noise_std_[channel] > 0.0) {
    v += noise_std_[channel] * StandardNormal(config_.seed, channel, sample_index);
  }
  if (quantum_[channel] > 0.0) v = quantum_[channel] * std::round(v / quantum_[channel]);
  return v;
}

// (truth0) => state: every history slot holds truth0, as if the sensors had read it forever;
// held values are the sample j = −1 of that history.
void SensorLayer::Reset(const PlantTruth& truth0, std::span<double> state) const {
  CheckSpan(state, state_size_);
  const std::array<double, kNumChannels> truth = TruthChannels(truth0);
  state[kStepSlot] = 0.0;
  for (const Group& group : groups_) {
    for (int slot = 0; slot < group.history_len; ++slot) {
      for (int i = 0; i < group.num_channels; ++i) {
        state[group.history_offset + slot * group.num_channels + i] =
            truth[group.first_channel + i];
      }
    }
  }
  for (int c = 0; c < kNumChannels; ++c) state[kHeldSlot + c] = Impair(c, -1, truth[c]);
  state[kPrevStrokeSlot] = state[kHeldSlot + kStroke];
  if (config_.stroke_rate_source == StrokeRateSource::kDifferentiated) {
    state[kHeldSlot + kStrokeRate] = 0.0;
  }
  faults_.Reset(state.subspan(static_cast<std::size_t>(faults_offset_), SensorFaults::kStateSize));
}

// (k, truth(k·dt), state) => Measurements at k·dt; writes truth into the ring buffers, then
// each sensor whose clock ticks (k mod period = 0) reads its delayed value and holds it.
Measurements SensorLayer::Measure(std::int64_t step, const PlantTruth& truth,
                                  std::span<double> state) const {
  CheckSpan(state, state_size_);
  if (step < 0 || static_cast<double>(step) != state[kStepSlot]) {
    throw std::logic_error("SensorLayer::Measure: step " + std::to_string(step) +
                           " out of order; expected " + Num(state[kStepSlot]) +
                           " (call Reset, then once per macro step)");
  }
  const std::array<double, kNumChannels> values = TruthChannels(truth);
  for (const Group& group : groups_) {
    const std::int64_t len = group.history_len;
    // Ring-buffer slot of macro step m (m may be negative before the delay has filled).
    const auto slot_of = [&](std::int64_t m) {
      return static_cast<std::size_t>(group.history_offset +
                                      ((m % len + len) % len) * group.num_channels);
    };
    const std::size_t now = slot_of(step);
    for (int i = 0; i < group.num_channels; ++i) {
      state[now + static_cast<std::size_t>(i)] = values[group.first_channel + i];
    }
    if (step % group.period_steps != 0) continue;  // zero-order hold
    const std::int64_t sample_index = step / group.period_steps;
    const std::size_t newer = slot_of(step - group.delay_steps);
    const std::size_t older = slot_of(step - group.delay_steps - 1);
    const double f = group.delay_fraction;
    for (int i = 0; i < group.num_channels; ++i) {
      const int c = group.first_channel + i;
      const auto ui = static_cast<std::size_t>(i);
      // x(t − (n + f)dt) = (1 − f)·x[k − n] + f·x[k − n − 1].
      const double delayed =
          f > 0.0 ? (1.0 - f) * state[newer + ui] + f * state[older + ui] : state[newer + ui];
      state[kHeldSlot + c] = Impair(c, sample_index, delayed);
    }
    if (group.first_channel == kStroke &&
        config_.stroke_rate_source == StrokeRateSource::kDifferentiated) {
      // ṡ_j = (s_j − s_{j−1}) / T with T the stroke sample period.
      const double stroke_now = state[kHeldSlot + kStroke];
      state[kHeldSlot + kStrokeRate] =
          (stroke_now - state[kPrevStrokeSlot]) / (static_cast<double>(group.period_steps) * dt_s_);
      state[kPrevStrokeSlot] = stroke_now;
    }
  }
  state[kStepSlot] = static_cast<double>(step + 1);

  Measurements m;
  m.time_s = static_cast<double>(step) * dt_s_;
  m.heave_m = state[kHeldSlot + kHeave];
  m.heave_rate_m_per_s = state[kHeldSlot + kHeaveRate];
  m.heave_accel_m_per_s2 = state[kHeldSlot + kHeaveAccel];
  m.roll_rad = state[kHeldSlot + kRoll];
  m.pitch_rad = state[kHeldSlot + kPitch];
  m.roll_rate_rad_per_s = state[kHeldSlot + kRollRate];
  m.pitch_rate_rad_per_s = state[kHeldSlot + kPitchRate];
  m.roll_accel_rad_per_s2 = state[kHeldSlot + kRollAccel];
  m.pitch_accel_rad_per_s2 = state[kHeldSlot + kPitchAccel];
  m.stroke_m = state[kHeldSlot + kStroke];
  m.stroke_rate_m_per_s = state[kHeldSlot + kStrokeRate];
  m.P_i_Pa = state[kHeldSlot + kPressureIn];
  m.P_o_Pa = state[kHeldSlot + kPressureOut];
  m.line_tension_N = state[kHeldSlot + kLineTension];
  if (!config_.faults.any()) return m;
  return faults_.Apply(
      m, state.subspan(static_cast<std::size_t>(faults_offset_), SensorFaults::kStateSize));
}

const ParamTable<SensorImpairment>& SensorImpairmentParams() {
  using C = SensorImpairment;
  static const ParamTable<C> table(
      "SensorImpairment",
      {
          Number("rate_hz", "Hz", &C::rate_hz, Closed(0, 1e6), "sample rate; 0 = every macro step"),
          Number("delay_s", "s", &C::delay_s, Closed(0, 10), "transport delay"),
          Number("noise_std", "{unit}", &C::noise_std, Closed(0, 1e9),
                 "white-noise standard deviation"),
          Number("bias", "{unit}", &C::bias, Closed(-1e9, 1e9), "constant bias"),
          Number("quantisation", "{unit}", &C::quantisation, Closed(0, 1e9),
                 "resolution; 0 = none"),
      });
  return table;
}

const ParamTable<SensorLayerConfig>& SensorLayerParams() {
  using C = SensorLayerConfig;
  using T = ParamTable<C>;
  static const T table(
      "SensorLayerConfig",
      Fields<C>({
          T::Nested("mru.", &C::mru, SensorImpairmentParams(), "m"),
          {
              Number("mru.rate_noise_std", "m/s", &C::mru_rate_noise_std_m_per_s, Closed(0, 100),
                     "heave-rate noise σ"),
              Number("mru.accel_noise_std", "m/s^2", &C::mru_accel_noise_std_m_per_s2,
                     Closed(0, 100), "heave-acceleration noise σ"),
              Number("mru.angle_noise_std", "rad", &C::mru_angle_noise_std_rad, Closed(0, 1),
                     "roll and pitch noise σ"),
          },
          T::Nested("stroke.", &C::stroke, SensorImpairmentParams(), "m"),
          {
              Choice("stroke.rate_source", &C::stroke_rate_source,
                     {{"measured", StrokeRateSource::kMeasured},
                      {"differentiated", StrokeRateSource::kDifferentiated}},
                     "stroke rate: a velocity sensor, or the backward difference of the stroke"),
          },
          T::Nested("pressure.", &C::pressure, SensorImpairmentParams(), "Pa"),
          T::Nested("load_cell.", &C::load_cell, SensorImpairmentParams(), "N"),
      }));
  return table;
}

}  // namespace ahcsim

// The fault supervisor's detectors and its typed state (docs/faults.md §3). The state lives in
// the controller's slice of mjData::userdata as plain doubles; SupervisorState is loaded from
// and stored back to that slice whole (memcpy), so each detector group works on named fields.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <span>
#include <type_traits>

namespace ahcsim::supervisor {

enum Detector : int {
  kMruNonFinite = 0,
  kMruStale,
  kMruRateInconsistent,
  kStrokeNonFinite,
  kStrokeOutOfRange,
  kStrokeStale,
  kStrokeRateInconsistent,
  kPressureNonFinite,
  kPressureOutOfRange,
  kPressureStale,
  kValveFlowMismatch,
  kValveNotResponding,
  kSupplyLost,
  kNumDetectors
};

inline constexpr std::array<const char*, kNumDetectors> kDetectorNames = {
    "mru_nonfinite",
    "mru_stale",
    "mru_heave_rate_inconsistent",
    "stroke_nonfinite",
    "stroke_out_of_range",
    "stroke_stale",
    "stroke_rate_inconsistent",
    "pressure_nonfinite",
    "pressure_out_of_range",
    "pressure_stale",
    "valve_flow_mismatch",
    "valve_not_responding",
    "supply_lost"};

// MRU faults leave the plant loop intact (the command was sane when the reference went bad), so
// the spool ramps from its last command to closed; after any other fault the command cannot be
// trusted (wrong pressure or stroke feedback, a valve that does not follow), so spool and
// blocking valves close at once.
inline bool RampsToSafeState(int detector) {
  return detector <= kMruRateInconsistent;
}

// Half a sample of slack when comparing accumulated times with a window.
inline constexpr double kTimeSlack = 0.5;

// The ends of the β uncertainty at which the response check also evaluates the implied spool.
inline constexpr int kCorners = 2;

enum Mode : int { kNormal = 0, kRamping = 1, kSafe = 2 };

// The response: mode, trips and what the events report.
struct ResponseState {
  double mode;
  double tripped;         // bit mask of the detectors that have tripped
  double raised;          // bit mask of the detectors that tripped at the last sample
  double safe_raised;     // 1 when the last sample reached the safe state
  double first_detector;  // the detector that started the response, −1 before
  double detect_time_s;
  double ramp_from;  // command at detection
  double command;    // the command held since the last sample
  double seeded;     // 1 once a sample has given every detector its previous values
  double start_time_s;
  std::array<double, kNumDetectors> trip_value;  // the value each detector tripped on
};

// A position against its integrated rate (complementary residual).
struct ResidualState {
  double integral;
  double residual;
};

struct MruState {
  double prev_heave_m, prev_rate_m_per_s, prev_accel_m_per_s2;
  double stale_time_s;
  ResidualState heave;
};

struct StrokeState {
  double prev_stroke_m, prev_rate_m_per_s;
  double stale_time_s;
  double stale_motion_m;  // the valve model's signed travel over the unchanged stretch
  ResidualState stroke;
};

struct PressureState {
  std::array<double, 2> prev_Pa;  // piston (i), rod (o)
  std::array<double, 2> stale_time_s;
  std::array<double, 2> stale_travel_m;
};

// A model spool driven by the command, and ∫ its position dt since the last new sample.
struct ModelSpoolState {
  double x, v, integral;
};

struct FlowCheckState {
  double residual_i, residual_o;  // m/s, low-passed
  double model_i, model_o;        // the chambers' model rates, low-passed like the residuals
  double margin;   // min over the chambers of |residual| / threshold (0 when the signs differ)
  double restart;  // 1: the residuals restart at the next sample in the band
};

struct ResponseCheckState {
  double command_low, estimate_low;         // datasheet spool and implied spool, low-passed
  double slow_command_low;                  // the slowest spool, low-passed
  std::array<double, kCorners> corner_low;  // the implied spool at each β end, low-passed
  double anchor_command, anchor_estimate, anchor_slow_command;  // ... at the anchor sample,
  std::array<double, kCorners> corner_anchor;
  double anchor_time_s;  // and its time (−1: none)
  double ratio;
  double age_s;              // time the filters have run since their restart (−1: restart)
  double noise_mean_square;  // running mean of the squared sample-to-sample change of x̂ − model
  double noise_time_s;       // time that mean has run (a running mean until the filter time)
  double prev_residual;      // implied minus model spool position at the previous sample
  double step;               // the command step the check currently requires
};

struct ValveState {
  double command_integral;        // ∫u dt since the last new stroke or pressure sample
  double since_sample_s;          // time since that sample
  double predicted_rate_m_per_s;  // the valve model's stroke rate at that sample
  ModelSpoolState datasheet, slowest;
  FlowCheckState flow;
  ResponseCheckState response;
  double collapse_time_s;  // supply check: both chambers low this long
};

struct SupervisorState {
  ResponseState response;
  MruState mru;
  StrokeState stroke;
  PressureState pressure;
  ValveState valve;
};

static_assert(std::is_trivially_copyable_v<SupervisorState> &&
              sizeof(SupervisorState) % sizeof(double) == 0);
inline constexpr int kStateDoubles = static_cast<int>(sizeof(SupervisorState) / sizeof(double));

inline SupervisorState Load(std::span<const double> slots) {
  SupervisorState s;
  std::memcpy(&s, slots.data(), sizeof s);
  return s;
}

inline void Store(const SupervisorState& s, std::span<double> slots) {
  std::memcpy(slots.data(), &s, sizeof s);
}

inline std::uint32_t Bits(double v) {
  return static_cast<std::uint32_t>(v);
}

// The trips of one sample: each detector once, with the value that tripped it. While the
// dynamic checks learn (before arming) their trips go to a log that is thrown away.
struct TripLog {
  std::uint32_t already = 0;  // tripped at an earlier sample: not again
  std::uint32_t newly = 0;
  std::array<double, kNumDetectors>* values = nullptr;

  void Trip(int d, double value) {
    if ((already | newly) & (1u << d)) return;
    newly |= 1u << d;
    (*values)[d] = std::isfinite(value) ? value : 0.0;
  }
};

}  // namespace ahcsim::supervisor

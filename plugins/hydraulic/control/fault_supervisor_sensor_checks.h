// The fault supervisor's sensor detectors (docs/faults.md §3): not a number, out of range, stale,
// and a position inconsistent with its integrated rate, for the MRU, the stroke transducer and
// the chamber pressure transducers.
#pragma once

#include "control/controller.h"
#include "plugins/hydraulic/control/fault_supervisor.h"
#include "plugins/hydraulic/control/fault_supervisor_state.h"

namespace ahcsim::supervisor {

// Which sensor groups read finite values at this sample.
struct SensorHealth {
  bool mru, stroke, pressure;
};

// Instant checks, armed from the first sample: not a number, outside the range a working
// sensor reads.
SensorHealth CheckRanges(const Measurements& y, const FaultSupervisorConfig& c, TripLog* trips);

// Within end_stop_margin_m of a stroke end the stop, not the valve, may hold the cylinder
// (the nominal model has no stop): the valve, supply and stroke-stale checks pause there.
bool AtEndStop(double stroke_m, const FaultSupervisorConfig& c);

// mru_stale and mru_heave_rate_inconsistent; elapsed_s since the first sample.
void CheckMru(const Measurements& y, double elapsed_s, double dt, const FaultSupervisorConfig& c,
              MruState* s, TripLog* trips);

// stroke_stale (against the valve model's predicted rate) and stroke_rate_inconsistent.
void CheckStroke(const Measurements& y, double predicted_rate_m_per_s, double elapsed_s, double dt,
                 const FaultSupervisorConfig& c, StrokeState* s, TripLog* trips);

// pressure_stale: a chamber reading unchanged while the measured stroke travels
// (prev_stroke_m: the previous stroke sample; stroke_ok: this one is finite).
void CheckPressureStale(const Measurements& y, bool stroke_ok, double prev_stroke_m, double dt,
                        const FaultSupervisorConfig& c, PressureState* s, TripLog* trips);

// Stores this sample's finite groups as the previous values of the next.
void RememberSample(const Measurements& y, SensorHealth ok, SupervisorState* s);

}  // namespace ahcsim::supervisor

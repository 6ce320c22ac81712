// Matching the events (summary.json "events") of two time-step levels: an event of the coarse
// level and one of the fine level are the same event when they have the same type, onset times
// within the type's window and magnitudes within its band (converge/tolerances.h). Counting
// alone would pair a stop hit that vanished with one that appeared elsewhere.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace ahcsim::converge {

struct LevelEvent {
  double time_s = 0;
  std::string type;
  std::string detail;
  std::optional<double> magnitude;  // the event's "magnitude", else the first number of detail
};

// The first number written in `text` ("retracted stop hit at 0.64 m/s" => 0.64,
// "P_o = -2.5e+07 Pa, below 0 Pa absolute" => -2.5e7); empty when there is none.
std::optional<double> DetailMagnitude(const std::string& text);

struct EventPair {
  LevelEvent coarse, fine;
};

struct EventMatch {
  std::vector<EventPair> matched;             // type, time and magnitude agree
  std::vector<EventPair> magnitude_mismatch;  // type and time agree, magnitude does not
  std::vector<LevelEvent> unmatched_coarse;   // no event of the fine level fits
  std::vector<LevelEvent> unmatched_fine;     // no event of the coarse level fits
  // A type whose list summary.json cut at MetricsAccumulator::kMaxEventsPerType: events after
  // the earlier cut are not judged (their partners may be unlisted); the counts still are.
  std::vector<std::string> notes;
  bool ok() const {
    return magnitude_mismatch.empty() && unmatched_coarse.empty() && unmatched_fine.empty();
  }
};

// `*_counts`: summary.json event_counts (the number of onsets, listed or not), to find cut lists.
EventMatch MatchEvents(const std::vector<LevelEvent>& coarse, const std::vector<LevelEvent>& fine,
                       const std::map<std::string, std::int64_t>& coarse_counts = {},
                       const std::map<std::string, std::int64_t>& fine_counts = {});

// "end_stop at t = 12.345 s (retracted stop hit at 0.64 m/s)".
std::string DescribeEvent(const LevelEvent& e);

}  // namespace ahcsim::converge

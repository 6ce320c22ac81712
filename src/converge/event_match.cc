#include "converge/event_match.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <set>

#include "converge/tolerances.h"
#include "io/number_format.h"

namespace ahcsim::converge {

namespace {

bool IsDigit(char c) {
  return std::isdigit(static_cast<unsigned char>(c)) != 0;
}

bool MagnitudesAgree(const EventTolerance& tol, const LevelEvent& coarse, const LevelEvent& fine) {
  if (!tol.compare_magnitude || !coarse.magnitude || !fine.magnitude) return true;
  return std::fabs(*coarse.magnitude - *fine.magnitude) <=
         tol.magnitude_abs_tol + tol.magnitude_rel_tol * std::fabs(*fine.magnitude);
}

std::vector<LevelEvent> OfType(const std::vector<LevelEvent>& events, const std::string& type) {
  std::vector<LevelEvent> out;
  for (const LevelEvent& e : events)
    if (e.type == type) out.push_back(e);
  std::stable_sort(out.begin(), out.end(),
                   [](const LevelEvent& a, const LevelEvent& b) { return a.time_s < b.time_s; });
  return out;
}

// The time after which a cut list's events may have unlisted partners: the last listed onset of
// a level whose count exceeds its list; +inf when neither list was cut.
double CutTime(const std::vector<LevelEvent>& listed, const std::string& type,
               const std::map<std::string, std::int64_t>& counts) {
  const auto it = counts.find(type);
  if (it == counts.end() || it->second <= static_cast<std::int64_t>(listed.size()) ||
      listed.empty())
    return std::numeric_limits<double>::infinity();
  return listed.back().time_s;
}

}  // namespace

std::optional<double> DetailMagnitude(const std::string& text) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    const bool starts_number =
        IsDigit(c) || ((c == '-' || c == '+' || c == '.') && i + 1 < text.size() &&
                       (IsDigit(text[i + 1]) ||
                        (text[i + 1] == '.' && i + 2 < text.size() && IsDigit(text[i + 2]))));
    // A digit inside a word ("P2", "x_1") is a name, not a number.
    const bool inside_word =
        i > 0 && (std::isalnum(static_cast<unsigned char>(text[i - 1])) || text[i - 1] == '_');
    if (!starts_number || inside_word) continue;
    char* end = nullptr;
    const double v = std::strtod(text.c_str() + i, &end);
    if (end != text.c_str() + i && std::isfinite(v)) return v;
  }
  return std::nullopt;
}

std::string DescribeEvent(const LevelEvent& e) {
  return e.type + " at t = " + FormatNumber(e.time_s) + " s" +
         (e.detail.empty() ? "" : " (" + e.detail + ")");
}

EventMatch MatchEvents(const std::vector<LevelEvent>& coarse, const std::vector<LevelEvent>& fine,
                       const std::map<std::string, std::int64_t>& coarse_counts,
                       const std::map<std::string, std::int64_t>& fine_counts) {
  std::set<std::string> types;
  for (const auto* list : {&coarse, &fine})
    for (const LevelEvent& e : *list) types.insert(e.type);
  EventMatch result;
  for (const std::string& type : types) {
    const EventTolerance tol = EventToleranceFor(type);
    const std::vector<LevelEvent> c = OfType(coarse, type), f = OfType(fine, type);
    const double cut_s = std::min(CutTime(c, type, coarse_counts), CutTime(f, type, fine_counts));
    std::vector<bool> fine_used(f.size(), false);
    // Greedy in time order: the nearest free fine event whose magnitude agrees, else the
    // nearest free one in the window (a magnitude mismatch).
    for (const LevelEvent& ce : c) {
      int best_agreeing = -1, best_any = -1;
      for (std::size_t j = 0; j < f.size(); ++j) {
        const double gap = std::fabs(f[j].time_s - ce.time_s);
        if (fine_used[j] || gap > tol.time_window_s) continue;
        const auto closer = [&](int k) {
          return k < 0 || gap < std::fabs(f[static_cast<std::size_t>(k)].time_s - ce.time_s);
        };
        if (closer(best_any)) best_any = static_cast<int>(j);
        if (MagnitudesAgree(tol, ce, f[j]) && closer(best_agreeing))
          best_agreeing = static_cast<int>(j);
      }
      if (best_agreeing >= 0) {
        fine_used[static_cast<std::size_t>(best_agreeing)] = true;
        result.matched.push_back({ce, f[static_cast<std::size_t>(best_agreeing)]});
      } else if (best_any >= 0) {
        fine_used[static_cast<std::size_t>(best_any)] = true;
        result.magnitude_mismatch.push_back({ce, f[static_cast<std::size_t>(best_any)]});
      } else if (ce.time_s <= cut_s - tol.time_window_s) {
        result.unmatched_coarse.push_back(ce);
      }
    }
    for (std::size_t j = 0; j < f.size(); ++j)
      if (!fine_used[j] && f[j].time_s <= cut_s - tol.time_window_s)
        result.unmatched_fine.push_back(f[j]);
    if (std::isfinite(cut_s))
      result.notes.push_back(type + ": the event list stops at t = " + FormatNumber(cut_s) +
                             " s (more onsets than listed); later events are judged by count");
  }
  return result;
}

}  // namespace ahcsim::converge

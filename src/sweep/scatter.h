// A wave scatter diagram: occurrences of sea states per (Hs, Tz) class, e.g.
// data/scatter/north_atlantic_dnv_rp_c205.csv (DNV-RP-C205 Table C-2).
//
// File format: '#' comment lines (the source), then a header "Hs_m/Tz_s,<Tz centre>,...", then
// one row per Hs class: "<Hs centre>,<count>,...". Class centres ascend with a constant width.
#pragma once

#include <string>
#include <vector>

namespace ahcsim {

struct ScatterTable {
  std::string name;                 // file stem
  std::vector<std::string> header;  // the comment lines, without '#'
  std::vector<double> Hs_m;         // class centres
  std::vector<double> Tz_s;         // class centres
  std::vector<double> counts;       // counts[i * Tz_s.size() + j]
  double Hs_width_m() const { return Hs_m.size() > 1 ? Hs_m[1] - Hs_m[0] : 1.0; }
  double Total() const;
};

// Throws ScenarioError "<file>: line N: <problem>".
ScatterTable LoadScatterCsv(const std::string& path);

}  // namespace ahcsim

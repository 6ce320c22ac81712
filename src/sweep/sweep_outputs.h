// The tables of a sweep output folder, built only from DIR/sweep.json and DIR/cases/*.json:
//   results.csv       one row per case with a result (sweep/results_table.h)
//   operability.csv   per group, Hs and period: cases, operable cases, the shown metric's worst
//   operability.json  per group: operable cells and the scatter-weighted operability
// The operability files are written only when every case of the sweep has a result (an
// unsharded run, or a merge), since a partial grid would misstate the limits.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sweep/case_result.h"
#include "sweep/manifest.h"
#include "sweep/operability.h"

namespace ahcsim {

struct OperabilityReport {
  std::vector<std::string> criteria;
  std::string period_key;    // "sea.Tp_s" or "sea.T1_s"
  std::string shown_column;  // the first criterion's left-hand column
  std::string scatter_name;  // empty: no scatter table
  std::vector<OperabilityTable> tables;
};

struct SweepTables {
  std::string results_csv;
  std::optional<OperabilityReport> operability;
};

// The results of the manifest's cases present in DIR/cases (missing or unreadable files, and
// results of another scenario fingerprint are left out by the caller's resume logic, not here).
std::map<std::size_t, CaseResult> ReadCaseResults(const std::string& dir, const Manifest& m);

// Empty when the cases can form an operability table; else the problem (every case needs an
// ittc or a jonswap sea, all the same type).
std::string OperabilityAxesProblem(const Manifest& m);

SweepTables BuildSweepTables(const Manifest& m, const std::map<std::size_t, CaseResult>& results);
std::string OperabilityCsv(const OperabilityReport& r);
std::string OperabilityJsonText(const OperabilityReport& r);
// Writes DIR/results.csv and, if present, DIR/operability.{csv,json}, each atomically.
void WriteSweepTables(const std::string& dir, const SweepTables& t);

}  // namespace ahcsim

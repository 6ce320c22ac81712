// Operability: a criterion on each case's results row, the table of operable sea states over
// Hs × period for each group of the other parameters, and the share of a wave scatter diagram's
// sea states that are operable (docs/sweep.md, "Operability").
#pragma once

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sweep/scatter.h"

namespace ahcsim {

enum class CompareOp { kLess, kLessEqual, kGreater, kGreaterEqual, kEqual, kNotEqual };

// "<column> <op> <number or column>", e.g. "payload_heave_p2p_m <= 0.2" or
// "peak_pressure_Pa < relief_pressure_Pa"; op one of < <= > >= == !=.
struct Criterion {
  std::string text;
  std::string lhs;
  CompareOp op = CompareOp::kLessEqual;
  std::optional<double> rhs_value;  // a number, or
  std::string rhs_column;           // a column of the same row
};

// Throws std::invalid_argument with the problem ("unknown column x (did you mean y?)", ...);
// `columns` are the names a criterion may use.
Criterion ParseCriterion(const std::string& text, const std::vector<std::string>& columns);

// "unknown column \"<name>\" (did you mean ...?) (valid: <columns>)".
std::string UnknownColumnProblem(const std::string& name, const std::vector<std::string>& columns);

// The numeric cells of one results row, by column name (a missing or non-numeric cell is absent).
using NumericRow = std::map<std::string, double>;

// False when a column it names is absent from the row.
bool CriterionHolds(const Criterion& c, const NumericRow& row);

// One case as the operability table sees it.
struct OperabilityCase {
  std::vector<std::pair<std::string, std::string>> group;  // parameters other than the axes
  double Hs_m = 0;
  double period_s = 0;  // the scenario's period key (sea.Tp_s or sea.T1_s)
  double Tz_s = 0;      // its mean zero-crossing period (sea/spectral_periods.h)
  bool has_result = false;
  bool ran = false;                   // status "ok" (a failed run is inoperable)
  bool operable = false;              // ran and every criterion holds
  std::optional<double> shown_value;  // the first criterion's left-hand column
};

struct OperabilityCell {
  int cases = 0;    // cases in this cell (more than one with combine keys)
  int results = 0;  // of which have a result
  int failed = 0;   // of which did not run to the end (diverged, bad input, error)
  int operable = 0;
  std::optional<double> shown_value;  // worst over the cell's cases
  bool Operable() const { return cases > 0 && results == cases && operable == cases; }
};

struct OperabilityTable {
  std::string label;  // "controller.type=pid", or "all cases"
  std::vector<double> Hs_m, period_s, Tz_s;
  std::vector<OperabilityCell> cells;  // cells[i * period_s.size() + j]: Hs_m[i], period_s[j]
  // Scatter weighting (when a scatter table is given): the probability of the scatter's sea
  // states that are operable, and of those inside the grid (assessed at all).
  std::optional<double> scatter_operable;
  std::optional<double> scatter_assessed;
  const OperabilityCell& At(std::size_t i, std::size_t j) const {
    return cells[i * period_s.size() + j];
  }
};

// Groups cases by `group`, places each on the (Hs, period) grid of its group and fills cells.
// With a scatter table, weights it: a scatter class (Hs_c, Tz_c) is operable when Tz_c lies
// within the grid's Tz range and the class's upper Hs edge does not exceed the limiting Hs of
// both grid columns around Tz_c; the limiting Hs of a column is the highest grid Hs up to which
// every cell from the lowest is operable (0 if the lowest is not). Classes outside the grid
// count as inoperable; `scatter_assessed` says how much probability the grid covers.
std::vector<OperabilityTable> BuildOperabilityTables(const std::vector<OperabilityCase>& cases,
                                                     bool worst_is_max,
                                                     const ScatterTable* scatter);

}  // namespace ahcsim

// What `ahcsim regress --update` changed, printed before the files are replaced: expected values
// (old -> new, absolute and relative change) and golden files (per column: the largest change,
// as a value and as a fraction of the column's range, and where it is).
#pragma once

#include <string>

#include "regress/expected_values.h"
#include "regress/series.h"

namespace ahcsim::regress {

// Lines "  case.metric: old -> new (change, relative)" for changed, added and removed values;
// empty when nothing changed.
std::string DiffExpectedValues(const ExpectedValues& before, const ExpectedValues& after);

// Lines for one golden file; `before` null: the file is new. Empty when unchanged.
std::string DiffGolden(const std::string& path, const SeriesTable* before,
                       const SeriesTable& after);

}  // namespace ahcsim::regress

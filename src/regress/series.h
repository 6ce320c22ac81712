// Time series for regression: reading timeseries.csv and golden CSV files, linear resampling
// onto another time base, and the compact golden format --update writes (docs/regress.md,
// "Golden files"): '#' comment lines, a header "time,<col>,...", then rows at a fixed rate with
// 10 significant digits.
#pragma once

#include <string>
#include <vector>

namespace ahcsim::regress {

struct SeriesTable {
  std::vector<std::string> columns;         // without "time"
  std::vector<double> time_s;               // ascending
  std::vector<std::vector<double>> values;  // values[column][sample]
  std::vector<std::string> comments;        // '#' lines before the header, without the '#'

  int ColumnIndex(const std::string& name) const;  // -1 if absent
};

// Reads a CSV whose first column is "time". `wanted` non-empty: only those columns are kept
// (absent ones are simply missing from the result). Throws SuiteError naming the file and line
// for unreadable files, bad numbers, ragged rows or a time column that goes backwards.
SeriesTable ReadSeriesCsv(const std::string& path, const std::vector<std::string>& wanted = {});
SeriesTable ParseSeriesCsv(const std::string& text, const std::string& source,
                           const std::vector<std::string>& wanted = {});

// (t, v) sampled at ascending `t`, linearly interpolated at ascending `query` times. Query times
// outside [t.front(), t.back()] (beyond a 1e-9 s slack) give NaN.
std::vector<double> ResampleLinear(const std::vector<double>& t, const std::vector<double>& v,
                                   const std::vector<double>& query);

// The golden table of a run: `columns` of `run` interpolated at t_j = j / rate_hz for
// j = 0, 1, ... while t_j <= the run's last time. Throws SuiteError if a column is missing.
SeriesTable DecimateForGolden(const SeriesTable& run, const std::vector<std::string>& columns,
                              double rate_hz, const std::string& source);

// The golden file text: comment lines, header, rows (time in shortest form, values with 10
// significant digits).
std::string FormatGoldenCsv(const SeriesTable& table);

}  // namespace ahcsim::regress

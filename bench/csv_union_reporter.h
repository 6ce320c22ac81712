// A CSV file reporter for Google Benchmark that keeps every run until the end and then writes one
// table whose counter columns are the union over all runs (a run without a counter leaves its
// cell empty). Otherwise the same columns and number format as the library's CSVReporter
// (Google Benchmark 1.7.1), so bench/summarise.py reads either.
#pragma once

#include <benchmark/benchmark.h>

#include <set>
#include <string>
#include <vector>

namespace ahcsim::bench {

class CsvUnionReporter : public benchmark::BenchmarkReporter {
 public:
  bool ReportContext(const Context& context) override;
  void ReportRuns(const std::vector<Run>& runs) override;
  void Finalize() override;  // writes the table

  // The table for `runs` (header and rows), as Finalize writes it.
  static std::string Table(const std::vector<Run>& runs);

 private:
  std::vector<Run> runs_;
};

}  // namespace ahcsim::bench

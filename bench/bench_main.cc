// main() of ahcsim_bench: Google Benchmark's own, except that `--benchmark_out_format=csv` writes
// through CsvUnionReporter (bench/csv_union_reporter.h) instead of the library's CSVReporter.
// The library's reporter takes its counter columns from the first benchmark it reports and aborts
// (csv_reporter.cc: "All counters must be present in each run") when a later one brings another
// counter: any output file holding two families (BM_StepCost and BM_Run, or all benchmarks), or a
// family whose first reported run failed (a failed run carries no counters).
#include <benchmark/benchmark.h>

#include <cstring>
#include <string_view>

#include "csv_union_reporter.h"

namespace {

// Google Benchmark removes the flags it knows from argv in Initialize, so look first.
bool WantsCsvFile(int argc, char** argv) {
  bool out = false, csv = false;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg.starts_with("--benchmark_out=")) out = true;
    if (arg == "--benchmark_out_format=csv") csv = true;
  }
  return out && csv;
}

}  // namespace

int main(int argc, char** argv) {
  const bool csv_file = WantsCsvFile(argc, argv);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  if (csv_file) {
    ahcsim::bench::CsvUnionReporter file_reporter;
    benchmark::RunSpecifiedBenchmarks(nullptr, &file_reporter);
  } else {
    benchmark::RunSpecifiedBenchmarks();
  }
  benchmark::Shutdown();
  return 0;
}

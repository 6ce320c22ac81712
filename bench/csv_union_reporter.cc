#include "csv_union_reporter.h"

#include <ostream>
#include <sstream>

namespace ahcsim::bench {
namespace {

std::string Quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

bool IsRate(const std::string& name) {
  return name == "bytes_per_second" || name == "items_per_second";
}

const char* TimeUnitName(benchmark::TimeUnit unit) {
  switch (unit) {
    case benchmark::kNanosecond:
      return "ns";
    case benchmark::kMicrosecond:
      return "us";
    case benchmark::kMillisecond:
      return "ms";
    case benchmark::kSecond:
      return "s";
  }
  return "";
}

}  // namespace

bool CsvUnionReporter::ReportContext(const Context& context) {
  PrintBasicContext(&GetErrorStream(), context);  // as CSVReporter: the lines above the table
  return true;
}

void CsvUnionReporter::ReportRuns(const std::vector<Run>& runs) {
  runs_.insert(runs_.end(), runs.begin(), runs.end());
}

void CsvUnionReporter::Finalize() {
  GetOutputStream() << Table(runs_);
}

std::string CsvUnionReporter::Table(const std::vector<Run>& runs) {
  std::set<std::string> counters;
  for (const Run& run : runs)
    for (const auto& [name, value] : run.counters)
      if (!IsRate(name)) counters.insert(name);
  std::ostringstream out;
  out << "name,iterations,real_time,cpu_time,time_unit,bytes_per_second,items_per_second,label,"
         "error_occurred,error_message";
  for (const std::string& name : counters) out << "," << Quoted(name);
  out << "\n";
  for (const Run& run : runs) {
    out << Quoted(run.benchmark_name()) << ",";
    if (run.error_occurred) {
      out << ",,,,,,,true," << Quoted(run.error_message) << std::string(counters.size(), ',')
          << "\n";
      continue;
    }
    if (!run.report_big_o && !run.report_rms) out << run.iterations;
    out << "," << run.GetAdjustedRealTime() << "," << run.GetAdjustedCPUTime() << ",";
    if (!run.report_big_o && !run.report_rms) out << TimeUnitName(run.time_unit);
    out << ",";
    if (const auto it = run.counters.find("bytes_per_second"); it != run.counters.end())
      out << it->second.value;
    out << ",";
    if (const auto it = run.counters.find("items_per_second"); it != run.counters.end())
      out << it->second.value;
    out << ",";
    if (!run.report_label.empty()) out << Quoted(run.report_label);
    out << ",,";
    for (const std::string& name : counters) {
      out << ",";
      if (const auto it = run.counters.find(name); it != run.counters.end())
        out << it->second.value;
    }
    out << "\n";
  }
  return out.str();
}

}  // namespace ahcsim::bench

// The step loop allocates nothing: Simulation::Step with a record, the metrics accumulator and
// the CSV writer's WriteRow, on the calling thread, after the first steps have sized the record;
// only logging an event (at its onset, at most kMaxEventsPerType per type) may allocate its text.
// Counted by replacing the global operator new in this test's own binary, ahcsim_alloc_tests (it
// forwards to malloc and counts only while a thread has counting switched on). Every form is
// replaced, nothrow and aligned included, so that no block allocated by the toolchain's operator
// new (or AddressSanitizer's) is released by free here, or the other way round.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <new>
#include <string>
#include <vector>

#include "app/build.h"
#include "cosim/simulation.h"
#include "io/csv_writer.h"
#include "metrics/metrics.h"

// GCC's -Wmismatched-new-delete does not know that these replacements pair malloc with free.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

namespace {
thread_local bool g_counting = false;
thread_local long g_allocations = 0;
}  // namespace

void* operator new(std::size_t size) {
  if (g_counting) ++g_allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  return operator new(size);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  if (g_counting) ++g_allocations;
  return std::malloc(size ? size : 1);
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept {
  return operator new(size, tag);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}

namespace {
void* AlignedAllocation(std::size_t size, std::align_val_t alignment) noexcept {
  if (g_counting) ++g_allocations;
  const auto a = static_cast<std::size_t>(alignment);
  return std::aligned_alloc(a, (size + a - 1) / a * a);  // size: a multiple of the alignment
}
}  // namespace

void* operator new(std::size_t size, std::align_val_t alignment) {
  if (void* p = AlignedAllocation(size ? size : 1, alignment)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size, std::align_val_t alignment) {
  return operator new(size, alignment);
}
void* operator new(std::size_t size, std::align_val_t alignment, const std::nothrow_t&) noexcept {
  return AlignedAllocation(size ? size : 1, alignment);
}
void* operator new[](std::size_t size, std::align_val_t alignment, const std::nothrow_t&) noexcept {
  return AlignedAllocation(size ? size : 1, alignment);
}
void operator delete(void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  std::free(p);
}

namespace ahcsim {
namespace {

struct Counts {
  long allocations, events;
};

Counts AllocationsInSteps(const std::string& scenario, const std::vector<std::string>& sets) {
  const PluginRegistry registry = MakeDefaultRegistry();
  const Simulation sim(registry, BuildSimulationConfig(LoadScenarioFile(scenario, sets)));
  MetricsAccumulator metrics(sim, 0.0, 1.0);
  const auto path = std::filesystem::temp_directory_path() /
                    ("ahcsim_alloc_" + std::to_string(::getpid()) + ".csv");
  std::vector<std::string> columns{"time"};
  for (const auto& s : sim.plugin_signal_specs()) columns.push_back(s.name);
  CsvWriter csv(path.string(), columns);
  std::vector<double> row(columns.size());
  mjData* d = sim.MakeData();
  StepRecord record;
  const auto step = [&](int k) {
    sim.Step(d, &record);
    metrics.Add(record);
    if (k % 10 == 0) {
      row[0] = record.time_s;
      std::copy(record.plugin_signals.begin(), record.plugin_signals.end(), row.begin() + 1);
      csv.WriteRow(row);
    }
  };
  for (int k = 0; k < 10; ++k) step(k);  // sizes the record's vectors
  const auto events_before = static_cast<long>(metrics.events().size());
  g_counting = true;
  g_allocations = 0;
  for (int k = 10; k < 3000; ++k) step(k);  // crosses two resyncs
  g_counting = false;
  mj_deleteData(d);
  return {g_allocations, static_cast<long>(metrics.events().size()) - events_before};
}

TEST(StepAllocation, StepLoopAllocatesNothing) {
  const struct {
    const char* scenario;
    std::vector<std::string> sets;
  } cases[] = {{"scenarios/paper_sine_dob_ancc.toml", {}},
               {"scenarios/paper_random_dob_ancc.toml", {}},
               {"scenarios/crane_sea_state4.toml", {}},
               {"scenarios/crane_sea_state4.toml", {"line.segments=20"}}};
  for (const auto& c : cases) {
    const Counts n = AllocationsInSteps(c.scenario, c.sets);
    EXPECT_LE(n.allocations, n.events) << c.scenario << " (" << n.events << " events logged)";
  }
}

}  // namespace
}  // namespace ahcsim

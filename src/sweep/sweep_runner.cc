#include "sweep/sweep_runner.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

namespace ahcsim {

SweepProgress RunCasesInParallel(const std::vector<std::size_t>& todo,
                                 const std::function<bool(std::size_t)>& run_case,
                                 const RunnerOptions& options) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  std::mutex mutex;
  std::condition_variable changed;
  SweepProgress progress;
  progress.total = todo.size();
  std::size_t next = 0, finished_workers = 0;
  std::exception_ptr error;

  const auto stopping = [&]() {  // with `mutex` held
    return error || (options.stop && options.stop->load());
  };
  const auto worker = [&]() {
    while (true) {
      std::size_t index = 0;
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (next >= todo.size() || stopping()) break;
        index = todo[next++];
      }
      bool failed = false;
      std::exception_ptr thrown;
      try {
        failed = run_case(index);
      } catch (...) {
        thrown = std::current_exception();
      }
      std::lock_guard<std::mutex> lock(mutex);
      if (thrown) {
        if (!error) error = thrown;
      } else {
        ++progress.done;
        progress.failed += failed;
      }
      changed.notify_all();
    }
    std::lock_guard<std::mutex> lock(mutex);
    ++finished_workers;
    changed.notify_all();
  };

  const std::size_t jobs = std::max<std::size_t>(
      1, std::min<std::size_t>(static_cast<std::size_t>(std::max(1, options.jobs)), todo.size()));
  std::vector<std::thread> threads;
  threads.reserve(jobs);
  for (std::size_t i = 0; i < jobs; ++i) threads.emplace_back(worker);
  {
    std::unique_lock<std::mutex> lock(mutex);
    const auto period = std::chrono::duration<double>(options.progress_period_s);
    while (finished_workers < jobs) {
      changed.wait_for(lock, period);
      progress.elapsed_s = std::chrono::duration<double>(Clock::now() - t0).count();
      if (options.on_progress) {
        const SweepProgress snapshot = progress;
        lock.unlock();
        options.on_progress(snapshot);
        lock.lock();
      }
    }
  }
  for (auto& t : threads) t.join();
  progress.elapsed_s = std::chrono::duration<double>(Clock::now() - t0).count();
  if (error) std::rethrow_exception(error);
  return progress;
}

}  // namespace ahcsim

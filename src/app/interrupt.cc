#include "app/interrupt.h"

#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <mutex>
#include <thread>

namespace ahcsim {

namespace {

std::atomic<int> first_signal{0};
std::atomic<bool> requested{false};

// True when the process was started with `signal_number` ignored.
bool StartedIgnored(int signal_number) {
  struct sigaction current {};
  return sigaction(signal_number, nullptr, &current) == 0 && current.sa_handler == SIG_IGN;
}

}  // namespace

void InstallInterruptHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    sigset_t set;
    sigemptyset(&set);
    for (const int signal_number : {SIGINT, SIGTERM})
      if (!StartedIgnored(signal_number)) sigaddset(&set, signal_number);
    pthread_sigmask(SIG_BLOCK, &set, nullptr);
    std::thread([set] {
      for (;;) {
        int signal_number = 0;
        if (sigwait(&set, &signal_number) != 0) continue;
        if (first_signal.exchange(signal_number) != 0) _exit(128 + signal_number);
        requested.store(true);
      }
    }).detach();
  });
}

bool InterruptRequested() {
  return first_signal.load(std::memory_order_relaxed) != 0;
}

const std::atomic<bool>* InterruptFlag() {
  return &requested;
}

int InterruptSignal() {
  return first_signal.load();
}

int InterruptExitStatus() {
  return 128 + InterruptSignal();
}

const char* InterruptSignalName() {
  switch (InterruptSignal()) {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    default:
      return "";
  }
}

}  // namespace ahcsim

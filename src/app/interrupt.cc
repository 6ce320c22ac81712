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

}  // namespace

void InstallInterruptHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &set, nullptr);
    std::thread([set] {
      for (;;) {
        int signal_number = 0;
        if (sigwait(&set, &signal_number) != 0) continue;
        if (first_signal.exchange(signal_number) != 0) _exit(128 + signal_number);
      }
    }).detach();
  });
}

bool InterruptRequested() {
  return first_signal.load(std::memory_order_relaxed) != 0;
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

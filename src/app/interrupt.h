// SIGINT and SIGTERM during `ahcsim run` and `ahcsim sweep` (docs/robustness.md "Interrupting a
// run"; a sweep stops starting cases, keeps the finished ones and exits the same way).
//  - The first signal only sets a flag: the step loop finishes the current step, then the run
//    flushes the CSV, finalises the MP4 and writes summary.json with "interrupted": true and
//    "complete": false, and exits with status 128 + signal (130 for SIGINT, 143 for SIGTERM).
//  - A second signal ends the process at once with _exit(128 + that signal): files being written
//    keep their temporary ".partial" names, so nothing claims to be complete.
// The signals are blocked in every thread and taken by one thread with sigwait, so they are
// handled in the order they arrive even when the renderer and encoder run threads of their own.
// Signals are process-wide: the flag is the one piece of global state of a run.
#pragma once

#include <atomic>

namespace ahcsim {

// Blocks SIGINT and SIGTERM and starts the thread that takes them. Call before any other thread
// is started (threads inherit the blocked mask); idempotent. A signal the process was started
// with ignored (SIGINT for a background job of a non-interactive shell) stays ignored.
void InstallInterruptHandlers();

// The flag behind InterruptRequested(), for loops that poll a stop flag (the sweep runner).
const std::atomic<bool>* InterruptFlag();

// True once a first SIGINT or SIGTERM has arrived.
bool InterruptRequested();

// The first signal received (SIGINT, SIGTERM), or 0.
int InterruptSignal();

// The exit status of an interrupted run: 128 + the first signal.
int InterruptExitStatus();

// The name of the first signal ("SIGINT", "SIGTERM"), or "".
const char* InterruptSignalName();

}  // namespace ahcsim

// Stopping a run cleanly on Ctrl-C (SIGINT) or SIGTERM.
//
// The command line installs the handlers; the handler only records the
// signal. The study runner, the insertion planner's workers (between angles
// and between sampling attempts) and `compare` (between runs) poll
// interruptRequested() and stop; the thread that started the work then calls
// throwIfInterrupted(), so that nothing half-done is written: the result
// folder is written only after every check has passed.
//
// Threading: interruptRequested() may be called from any thread, at any rate
// (one relaxed atomic load); requestInterrupt() is async-signal-safe.
#pragma once

#include <stdexcept>
#include <string>

namespace narrowgap {

// Records that `signal_number` (SIGINT, SIGTERM) asked the run to stop.
// The first signal is kept. Async-signal-safe.
void requestInterrupt(int signal_number) noexcept;

// Whether a stop was asked for.
bool interruptRequested() noexcept;

// The signal that asked for the stop, 0 if none.
int interruptSignal() noexcept;

// Forgets a recorded stop (tests, and a host that runs again after one).
void clearInterrupt() noexcept;

// Installs handlers for SIGINT and SIGTERM that call requestInterrupt(). The
// handler resets itself: a second Ctrl-C ends the process at once (stale
// scratch folders it may leave are cleaned by the next run). Also starts the
// watchdog: if the process still runs `grace_s` seconds after the signal (a
// plugin call that does not return soon, a mesh still loading), it ends it
// with interruptExitStatus(), once no WriteGuard is alive.
void installInterruptHandlers(double grace_s = 1.0);

// The process is ending by itself (main returns): the watchdog must not end
// it meanwhile. Called by the command line as main() returns.
void disarmInterruptWatchdog() noexcept;

// Held while a result is being put on disk: the watchdog waits for it, so a
// stop never leaves half a result. Nested guards are fine.
class WriteGuard {
 public:
  WriteGuard();
  ~WriteGuard();
  WriteGuard(const WriteGuard&) = delete;
  WriteGuard& operator=(const WriteGuard&) = delete;
};

// "SIGINT", "SIGTERM", or "signal N".
std::string signalName(int signal_number);

// The exit status for a stop by `signal_number`: 128 + the number (130 for
// SIGINT, 143 for SIGTERM), as shells report a process ended by it.
inline int interruptExitStatus(int signal_number) { return 128 + signal_number; }

// What a stop raises where the work was; `what()` says during what, and
// callers higher up may add what was finished.
class Interrupted : public std::runtime_error {
 public:
  Interrupted(int signal_number, const std::string& message) : std::runtime_error(message), signal_(signal_number) {}
  int signalNumber() const { return signal_; }

 private:
  int signal_;
};

// Throws Interrupted("interrupted by SIGINT during <during>") when a stop was
// asked for; does nothing otherwise.
void throwIfInterrupted(const char* during);

}  // namespace narrowgap

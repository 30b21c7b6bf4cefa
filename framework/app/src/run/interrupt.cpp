#include "narrowgap/interrupt.h"

#include <semaphore.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <system_error>
#include <thread>

namespace narrowgap {
namespace {

std::atomic<int> g_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs a lock-free atomic");

std::atomic<bool> g_disarmed{false};

// Never destroyed: the watchdog may still wait on them while the process exits.
sem_t* g_wake = nullptr;
std::recursive_mutex& writeMutex() {
  static auto* mutex = new std::recursive_mutex;
  return *mutex;
}

extern "C" void onInterruptSignal(int signal_number) {
  requestInterrupt(signal_number);
  if (g_wake != nullptr) sem_post(g_wake);  // async-signal-safe
}

void watchdog(double grace_s) {
  while (sem_wait(g_wake) != 0) {
    if (errno != EINTR) return;
  }
  std::this_thread::sleep_for(std::chrono::duration<double>(grace_s));
  writeMutex().lock();  // a result being written is finished first; never unlocked: the process ends here
  while (g_disarmed.load()) std::this_thread::sleep_for(std::chrono::hours(1));  // main() is returning
  const int signal_number = interruptSignal();
  const std::string text = "narrowgap: interrupted by " + signalName(signal_number) +
                           "; the step in progress did not stop within " + std::to_string(grace_s).substr(0, 3) +
                           " s, ended there (nothing half-written was left)\n";
  std::fflush(nullptr);
  [[maybe_unused]] const ssize_t n = write(STDERR_FILENO, text.data(), text.size());
  _exit(interruptExitStatus(signal_number));
}

}  // namespace

void requestInterrupt(int signal_number) noexcept {
  int none = 0;
  g_signal.compare_exchange_strong(none, signal_number, std::memory_order_relaxed);
}

bool interruptRequested() noexcept { return g_signal.load(std::memory_order_relaxed) != 0; }

int interruptSignal() noexcept { return g_signal.load(std::memory_order_relaxed); }

void clearInterrupt() noexcept { g_signal.store(0, std::memory_order_relaxed); }

void installInterruptHandlers(double grace_s) {
  if (g_wake == nullptr) {
    auto* wake = new sem_t;
    if (sem_init(wake, 0, 0) != 0) throw std::system_error(errno, std::generic_category(), "sem_init");
    g_wake = wake;
    std::thread(watchdog, grace_s).detach();
  }
  struct sigaction action;
  std::memset(&action, 0, sizeof action);
  action.sa_handler = onInterruptSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART | SA_RESETHAND;  // a second signal takes the default action: the end
  for (const int signal_number : {SIGINT, SIGTERM}) {
    if (sigaction(signal_number, &action, nullptr) != 0) {
      throw std::system_error(errno, std::generic_category(), "sigaction(" + signalName(signal_number) + ")");
    }
  }
}

void disarmInterruptWatchdog() noexcept { g_disarmed.store(true); }

WriteGuard::WriteGuard() { writeMutex().lock(); }
WriteGuard::~WriteGuard() { writeMutex().unlock(); }

std::string signalName(int signal_number) {
  switch (signal_number) {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    default:
      return "signal " + std::to_string(signal_number);
  }
}

void throwIfInterrupted(const char* during) {
  const int signal_number = interruptSignal();
  if (signal_number == 0) return;
  throw Interrupted(signal_number, "interrupted by " + signalName(signal_number) + " during " + during);
}

}  // namespace narrowgap

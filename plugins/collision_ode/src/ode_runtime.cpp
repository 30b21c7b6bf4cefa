#include "ode_runtime.h"

#include <ode/ode.h>

#include <cstdarg>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace narrowgap::collision_ode {
namespace {

std::string format(int errnum, const char* msg, va_list ap) {
  char text[512];
  std::vsnprintf(text, sizeof text, msg, ap);
  return "ode: ODE error " + std::to_string(errnum) + ": " + text;
}

[[noreturn]] void throwingHandler(int errnum, const char* msg, va_list ap) {
  throw std::runtime_error(format(errnum, msg, ap));
}

void quietHandler(int, const char*, va_list) {}  // ODE's warnings: not for the host's output

void initProcess() {
  if (!dInitODE2(0)) throw std::runtime_error("ode: dInitODE2 failed");
  dSetErrorHandler(throwingHandler);
  dSetDebugHandler(throwingHandler);
  dSetMessageHandler(quietHandler);
}

struct ThreadData {
  ThreadData() {
    if (!dAllocateODEDataForThread(dAllocateMaskAll)) {
      throw std::runtime_error("ode: dAllocateODEDataForThread failed");
    }
  }
  ~ThreadData() { dCleanupODEAllDataForThread(); }
};

}  // namespace

void OdeThread::ensure() {
  static std::once_flag process;
  std::call_once(process, initProcess);
  thread_local ThreadData data;
}

std::mutex& meshLock() {
  static std::mutex lock;
  return lock;
}

}  // namespace narrowgap::collision_ode

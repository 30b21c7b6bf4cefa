// narrowgap: plans how a manikin's hand gets into a narrow gap of an assembly.
// Parses the command line, runs one subcommand and maps its outcome to the
// exit status: 0 plan found, 3 no plan, 4 cut by a time limit (no verdict),
// 2 bad input (and output errors), 1 internal error, 130/143 stopped by
// SIGINT/SIGTERM.
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <iostream>
#include <string>

#include "commands.h"
#include "narrowgap/error.h"
#include "narrowgap/interrupt.h"

namespace {

// A big scene's trees and meshes take hundreds of MB, and first touching them
// page by page is a good share of its setup (measured at a million
// triangles: 1.42 s of setup, 0.88 s with huge pages). glibc gives its large
// allocations transparent huge pages with GLIBC_TUNABLES=glibc.malloc.hugetlb=1,
// a setting it reads only at start: narrowgap sets it and executes itself
// again once, where the kernel gives huge pages on request ("[madvise]"), and
// not when GLIBC_TUNABLES is already set (the user's own, or after the
// re-execution), NARROWGAP_HUGEPAGES=0 asks it not to, or a tool that
// preloads itself (valgrind, heaptrack) or a sanitizer is watching.
void reexecWithHugePages(char** argv) {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  (void)argv;
#else
  if (std::getenv("GLIBC_TUNABLES") != nullptr || std::getenv("LD_PRELOAD") != nullptr) return;
  if (const char* off = std::getenv("NARROWGAP_HUGEPAGES"); off != nullptr && std::strcmp(off, "0") == 0) return;
  std::ifstream policy("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string line;
  if (!std::getline(policy, line) || line.find("[madvise]") == std::string::npos) return;
  if (::setenv("GLIBC_TUNABLES", "glibc.malloc.hugetlb=1", 1) != 0) return;
  ::execv("/proc/self/exe", argv);
  ::unsetenv("GLIBC_TUNABLES");  // no re-execution: go on as we are
#endif
}

}  // namespace

int main(int argc, char** argv) {
  reexecWithHugePages(argv);
  using namespace narrowgap::cli;
  // Once main() returns the process ends by itself: the interrupt watchdog stands down.
  struct Disarm {
    ~Disarm() { narrowgap::disarmInterruptWatchdog(); }
  } disarm;
  CLI::App app{"narrowgap: plan a virtual manikin's hand into a narrow gap of a product assembly", "narrowgap"};
  app.set_version_flag("--version", std::string("narrowgap ") + NARROWGAP_VERSION);
  app.require_subcommand(1);
  app.footer(
      "Exit status: 0 plan found, 3 ran but no plan, 4 a time limit cut the run short (no verdict), 2 bad input\n"
      "or an output folder refused or not writable, 1 internal error, 130 and 143 stopped by Ctrl-C (SIGINT) and\n"
      "SIGTERM.\n"
      "Run `narrowgap <command> --help` for a command's options.");
  const Subcommand commands[] = {addRunCommand(app), addValidateCommand(app), addPluginsCommand(app),
                                 addCompareCommand(app), addBatchCommand(app)};
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints help, the version or the error
    return code == 0 ? kExitPlanFound : kExitBadInput;
  }
  try {
    for (const auto& command : commands) {
      if (command.app->parsed()) return command.run();
    }
    std::cerr << "error: no command given; run `narrowgap --help`\n";
    return kExitBadInput;
  } catch (const narrowgap::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const narrowgap::Interrupted& e) {
    // On a terminal the progress bar's line (and the ^C) is still open.
    std::cerr << (isatty(STDERR_FILENO) ? "\n" : "") << "narrowgap: " << e.what() << "\n";
    return narrowgap::interruptExitStatus(e.signalNumber());
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << "\n";
    return kExitInternalError;
  } catch (...) {
    std::cerr << "internal error: unknown exception\n";
    return kExitInternalError;
  }
}
